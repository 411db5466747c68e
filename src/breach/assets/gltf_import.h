// glTF 2.0 import (.gltf, .glb, embedded) through tinygltf, guarded before parsing and validated after
// (assets/detail/gltf_guard.h, gltf_validate.h); tests/corpus/README.md lists every rule with its crafted file.
// Untrusted input never reaches an assert: every failure is a message, "<file>: <object path>: <why>".
#pragma once

#include "breach/scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace breach {

struct ImportLimits {
    uint64_t maxFileBytes = 512ull << 20;        // the .gltf/.glb itself and every external buffer/image
    uint32_t maxJsonDepth = 64;                  // nesting of the JSON document
    uint32_t maxTextureDimension = 16384;        // GL_MAX_TEXTURE_SIZE of common drivers
    uint64_t maxDecodedImageBytes = 256ull << 20;  // per image, RGBA8
    uint64_t maxTotalImageBytes = 1024ull << 20;   // over all images
    uint64_t maxDecodedGeometryBytes = 1024ull << 20; // compressed geometry (draco) decoded, over all primitives
    uint64_t maxMeshoptBytes = 1024ull << 20;  // EXT_meshopt_compression: the data-less buffers its streams fill, in all
};

struct ImportResult {
    bool ok = false;
    std::string error;                 // one line, "<file>: <object path>: <why>", empty when ok
    std::vector<std::string> warnings; // one line each, repairs made and features skipped
};

// Reads path into out (out is cleared first; on failure it is left empty).
ImportResult importGltf(const std::string& path, Scene& out, const ImportLimits& limits = {});

// Same, from bytes in memory (for fuzzing). baseDir confines external URIs; "" forbids them.
ImportResult importGltfFromMemory(const uint8_t* data, size_t size, const std::string& displayName,
                                  const std::string& baseDir, bool binary, Scene& out,
                                  const ImportLimits& limits = {});

} // namespace breach
