// libFuzzer target: the .gltf (JSON) path of the importer, from memory, with no file access.
#include "breach/assets/gltf_import.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    breach::Scene scene;
    breach::ImportLimits limits;
    limits.maxDecodedImageBytes = 16u << 20; // keep each run fast; the limit logic is the same
    limits.maxTotalImageBytes = 32u << 20;
    breach::importGltfFromMemory(data, size, "fuzz.gltf", "", false, scene, limits);
    return 0;
}
