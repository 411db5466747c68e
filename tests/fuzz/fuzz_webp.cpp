// libFuzzer target: a WebP image (EXT_texture_webp) through the whole importer: the input becomes the only image
// of a small GLB, in its BIN chunk, reached through the extension, so the image gate's header read, limits and
// libwebp decode (src/breach/assets/gltf_webp.cpp) run as for a real file. libwebp is Debian's shared library: not
// instrumented (coverage guidance stops at its entry), but its heap is ASan's and a crash is a crash.
#include "breach/assets/gltf_import.h"

#include <cstring>
#include <string>
#include <vector>

namespace {

void putU32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const size_t padded = (size + 3) / 4 * 4;
    const std::string json =
        R"({"asset":{"version":"2.0"},"extensionsUsed":["EXT_texture_webp"],"extensionsRequired":["EXT_texture_webp"],)"
        R"("textures":[{"extensions":{"EXT_texture_webp":{"source":0}}}],)"
        R"("materials":[{"pbrMetallicRoughness":{"baseColorTexture":{"index":0}}}],)"
        R"("images":[{"bufferView":0,"mimeType":"image/webp"}],)"
        R"("bufferViews":[{"buffer":0,"byteLength":)" + std::to_string(size) + R"(}],)"
        R"("buffers":[{"byteLength":)" + std::to_string(padded) + "}]}";
    std::string text = json;
    text.append((4 - text.size() % 4) % 4, ' ');
    std::vector<uint8_t> glb;
    glb.insert(glb.end(), {'g', 'l', 'T', 'F'});
    putU32(glb, 2);
    putU32(glb, uint32_t(28 + text.size() + padded));
    putU32(glb, uint32_t(text.size()));
    putU32(glb, 0x4E4F534Au);
    glb.insert(glb.end(), text.begin(), text.end());
    putU32(glb, uint32_t(padded));
    putU32(glb, 0x004E4942u);
    glb.insert(glb.end(), data, data + size);
    glb.resize(glb.size() + padded - size, 0);

    breach::Scene scene;
    breach::ImportLimits limits;
    limits.maxDecodedImageBytes = 16u << 20; // keep each run fast; the limit logic is the same
    limits.maxTotalImageBytes = 32u << 20;
    breach::importGltfFromMemory(glb.data(), glb.size(), "fuzz.glb", "", true, scene, limits);
    return 0;
}
