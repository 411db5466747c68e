// Private to the glTF importer: a workaround for tinygltf 2.7 that draco files need. After parsing, tinygltf fails
// every primitive whose indices accessor has no bufferView ("accessor[i] invalid bufferView"), and the indices
// accessor of a draco primitive has none: its indices live in the compressed stream. So where draco is compiled in,
// such primitives' `indices` are taken out of the JSON that tinygltf parses and put back into the parsed model.
#pragma once

#include "breach/assets/detail/gltf_guard.h"

#include <nlohmann/json.hpp>

namespace breach::gltf {

struct DetachedIndices {
    size_t mesh = 0, primitive = 0;
    int accessor = -1;
};

// What tinygltf parses: the caller's bytes when nothing was detached, else the document re-serialized (as text, or
// as a GLB around the same BIN chunk), held in `storage`.
struct TinygltfInput {
    const uint8_t* data = nullptr;
    size_t size = 0;
    std::vector<uint8_t> storage;
    std::vector<DetachedIndices> detached;
};

// Removes `indices` from each KHR_draco_mesh_compression primitive of `doc` (checked by checkSchema and
// checkTinygltfPreconditions) and returns the bytes to parse. glb: the checked container of a binary file, or null.
TinygltfInput detachDracoIndices(nlohmann::json& doc, const uint8_t* data, size_t size, const GlbChunks* glb);

// Puts the detached indices back into the parsed model, before validateModel checks them like any other.
void restoreDracoIndices(tinygltf::Model& model, const std::vector<DetachedIndices>& detached);

} // namespace breach::gltf
