// Private to the glTF importer: validation of the parsed tinygltf::Model before anything is converted or trusted.
#pragma once

#include "breach/assets/detail/gltf_guard.h"

#include <string>

namespace tinygltf {
struct Accessor;
}

namespace breach::gltf {

// Every reference in range, every bufferView and accessor inside its storage (overflow-safe), legal enums,
// finite transforms and factors, an acyclic single-parent node graph and a valid default scene.
// Returns the scene to instantiate (-1: no scenes, use every root node).
int validateModel(const tinygltf::Model& model, Warnings& warnings);

// True when the double is finite and stays finite as a float (1e39 does not).
bool finiteAsFloat(double v);

// Bytes of one element (component size x component count), 0 for an unknown componentType or type.
size_t elementSize(const tinygltf::Accessor& accessor);
size_t componentSize(int componentType);

// "array[i]": the JSON path of an element, as every importer message names it.
std::string at(const char* array, size_t i);

} // namespace breach::gltf
