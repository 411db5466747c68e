// Private to the glTF importer: checks on the raw JSON that tinygltf 2.7 does not make (it skips or truncates wrong types).
#pragma once

#include "breach/assets/detail/gltf_guard.h"

#include <nlohmann/json.hpp>

namespace breach::gltf {

// Types and ranges of every property the importer reads; indices must fit tinygltf's int.
void checkSchema(const nlohmann::json& doc);
// Conditions under which tinygltf fails with a message naming no object (componentType, primitive indices).
void checkTinygltfPreconditions(const nlohmann::json& doc);
// extensionsRequired names only extensions this importer implements or may safely ignore.
void checkRequiredExtensions(const nlohmann::json& doc, Warnings& warnings);
// Buffer and image sources: data: URIs tinygltf can decode, files approved by the gate, GLB BIN use in bounds.
void checkSources(const nlohmann::json& doc, FileGate& files, const GlbChunks* glb);

} // namespace breach::gltf
