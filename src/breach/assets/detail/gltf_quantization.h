// Private to the glTF importer: the storage formats a vertex attribute may have (glTF 2.0's table, widened by
// KHR_mesh_quantization's) and the conversion of one stored component to a number, as the specifications define it.
#pragma once

#include "breach/assets/detail/gltf_guard.h"

#include <cstdint>
#include <string>

namespace tinygltf {
class Model;
struct Accessor;
}

namespace breach::gltf {

// True when the file declares KHR_mesh_quantization (extensionsUsed; the spec also requires it in
// extensionsRequired, which implies used): then integer attribute storage is legal.
bool usesMeshQuantization(const tinygltf::Model& model);

// Throws ImportFailure(path, "must be <formats>, got <format>") unless `a` stores attribute `name` legally. Checked:
// POSITION, NORMAL, TANGENT, TEXCOORD_n and COLOR_n (unchanged by the extension); other attributes (JOINTS_n, ...) are
// not in these tables.
// Without `quantized`, a format only KHR_mesh_quantization allows says so in the message.
void requireAttributeFormat(const std::string& name, const tinygltf::Accessor& a, bool quantized, const std::string& path);

// One stored component as a number: FLOAT as is; normalized integers by the glTF / KHR_mesh_quantization formulas
// (UNSIGNED_BYTE c / 255, UNSIGNED_SHORT c / 65535, BYTE max(c / 127, -1), SHORT max(c / 32767, -1)); other
// integers as their value (quantized positions and UVs then scale by a node or texture transform). p holds the
// component's bytes, little-endian; an unknown componentType reads 0 (validated before anything is read).
double readStoredComponent(const uint8_t* p, int componentType, bool normalized);

// "BYTE", "UNSIGNED_SHORT", ... for messages ("?" for anything else).
const char* componentTypeName(int componentType);

} // namespace breach::gltf
