// Private to the glTF importer: EXT_meshopt_compression. Each compressed bufferView is decoded into the bytes it
// stands for before any accessor is read, so everything after (validation, accessors, indices) sees plain glTF.
// The extension's objects are checked on the JSON before tinygltf loads a buffer; buffers that hold no data (the
// spec's fallback buffers, when the extension is required) are given to tinygltf as a 1-byte data: buffer and filled
// by the decoder.
#pragma once

#include "breach/assets/detail/gltf_guard.h"
#include "breach/assets/detail/meshopt_decode.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <utility>
#include <vector>

namespace breach::gltf {

// A bufferView's EXT_meshopt_compression object, checked against the spec's rules and the document.
struct MeshoptView {
    size_t view = 0;   // bufferViews[view] receives count * byteStride decoded bytes
    size_t source = 0; // the extension's buffer, holding the stream
    uint64_t sourceOffset = 0, sourceLength = 0;
    MeshoptLayout layout;
};

struct MeshoptPlan {
    std::vector<MeshoptView> views;
    std::vector<std::pair<size_t, uint64_t>> placeholders; // (buffer, byteLength) with no data of their own
};

// Checks every EXT_meshopt_compression object of the document (bufferViews, buffers) and the decoded bytes against
// limits.maxMeshoptBytes, before anything is loaded or allocated; throws ImportFailure naming the object. An empty plan
// when the file does not use the extension, or uses it with its uncompressed data present and this build cannot decode.
MeshoptPlan planMeshopt(const nlohmann::json& doc, bool binary, const ImportLimits& limits);

// buffers[index] has no data of its own: no uri, not a GLB's BIN chunk, and EXT_meshopt_compression is required (the
// spec's condition for a fallback buffer to omit its data). checkSources lets such a buffer pass.
bool isMeshoptPlaceholder(const nlohmann::json& doc, size_t index, bool binary);

// What tinygltf is given to load: the document with each placeholder a 1-byte data: buffer (tinygltf 2.7 refuses a
// buffer without uri in a .gltf and takes it for the BIN chunk in a GLB), in a new GLB container when glb is set.
// Empty when the plan has no placeholder: the file's bytes are loaded as they are.
std::vector<uint8_t> documentForTinygltf(const nlohmann::json& doc, const MeshoptPlan& plan, const GlbChunks* glb);

// After tinygltf: every placeholder becomes byteLength zero bytes, then each view is decoded into its bufferView's
// range. A stream that does not decode throws, naming "bufferViews[i].extensions.EXT_meshopt_compression".
void decodeMeshoptViews(const MeshoptPlan& plan, tinygltf::Model& model);

} // namespace breach::gltf
