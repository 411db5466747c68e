// Private to the glTF importer: glTF primitives -> breach::Mesh, reading only accessors that validateModel accepted.
#pragma once

#include "breach/assets/detail/gltf_guard.h"
#include "breach/scene/scene.h"

#include <optional>

namespace tinygltf {
struct Primitive;
}

namespace breach::gltf {

// Converts one primitive (triangles, strips and fans become a triangle list); nullopt when it is skipped with a
// warning (points, lines, no POSITION). Throws on illegal attribute types, non-finite values or indices out of range.
std::optional<Mesh> convertPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive, const std::string& path,
                                     Warnings& warnings);

} // namespace breach::gltf
