// EXT_texture_webp (src/breach/assets/gltf_webp.cpp and the image gate): an image encoded here by libwebp lossless
// comes back bit for bit; the corpus texture with a PNG fallback samples its WebP image (the fallback rule); a
// WebP image goes through the same size limits as PNG. Without libwebp compiled in, the refusals are tested.
#include "breach/assets/gltf_import.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#if BREACH_HAVE_WEBP
#include <webp/encode.h>
#endif

#include <cstring>

namespace {

const std::string kWebpCorpus = BREACH_SOURCE_DIR "/tests/corpus/";

TEST(GltfWebp, TextureWithPngFallbackSamplesTheWebpImage) {
    const std::string path = kWebpCorpus + "webp_texture.gltf";
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(path, scene);
    if (!BREACH_HAVE_WEBP) {
        // The PNG fallback would do, but tinygltf hands every image to the gate, which cannot decode this one.
        EXPECT_EQ(r.error, path + ": images[0]: WebP image, and this build has no WebP decoder (EXT_texture_webp needs libwebp)");
        return;
    }
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(scene.textures.size(), 1u);
    const breach::Texture& t = scene.textures[0];
    ASSERT_EQ(t.width, 16u);
    ASSERT_EQ(t.height, 16u);
    // make_compressed_corpus.py's checkerboard of (200, 30, 60) and (10, 220, 90), never the fallback's green.
    const uint8_t a[4] = {200, 30, 60, 255}, b[4] = {10, 220, 90, 255};
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x)
            ASSERT_EQ(std::memcmp(t.rgba8.data() + (y * 16 + x) * 4, (x + y) % 2 ? b : a, 4), 0) << x << "," << y;
    for (const std::string& w : r.warnings) EXPECT_EQ(w.find("EXT_texture_webp"), std::string::npos) << w;
}

#if BREACH_HAVE_WEBP

// A textured quad's glTF with `image` (WebP bytes) in its BIN chunk, reached only through EXT_texture_webp.
std::vector<uint8_t> webpGlb(const std::vector<uint8_t>& image) {
    const float geometry[] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1};
    std::vector<uint8_t> bin(sizeof(geometry));
    std::memcpy(bin.data(), geometry, sizeof(geometry));
    bin.insert(bin.end(), image.begin(), image.end());
    bin.resize((bin.size() + 3) / 4 * 4, 0);
    nlohmann::json doc = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"EXT_texture_webp"}},
        {"extensionsRequired", {"EXT_texture_webp"}},
        {"scene", 0}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"material", 0}}}}}}},
        {"materials", {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}},
        {"textures", {{{"extensions", {{"EXT_texture_webp", {{"source", 0}}}}}}}},
        {"images", {{{"bufferView", 2}, {"mimeType", "image/webp"}}}},
        {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}},
                       {{"bufferView", 1}, {"componentType", 5126}, {"count", 3}, {"type", "VEC2"}}}},
        {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}, {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 24}},
                         {{"buffer", 0}, {"byteOffset", 60}, {"byteLength", image.size()}}}},
        {"buffers", {{{"byteLength", bin.size()}}}},
    };
    std::string text = doc.dump();
    text.append((4 - text.size() % 4) % 4, ' ');
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
    };
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(uint32_t(28 + text.size() + bin.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534Au);
    out.insert(out.end(), text.begin(), text.end());
    u32(uint32_t(bin.size()));
    u32(0x004E4942u);
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
}

TEST(GltfWebp, LosslessImageDecodesBitExact) {
    // Odd sizes, every channel varying, alpha never 0 (libwebp's lossless encoder may rewrite the colour under fully
    // transparent pixels unless told to keep it exact).
    const int width = 37, height = 23;
    std::vector<uint8_t> rgba(size_t(width) * height * 4);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            uint8_t* p = &rgba[(size_t(y) * width + x) * 4];
            p[0] = uint8_t(x * 7 + y), p[1] = uint8_t(y * 11), p[2] = uint8_t((x ^ y) * 5), p[3] = uint8_t(1 + (x * y) % 255);
        }
    uint8_t* encoded = nullptr;
    const size_t size = WebPEncodeLosslessRGBA(rgba.data(), width, height, width * 4, &encoded);
    ASSERT_GT(size, 0u);
    const std::vector<uint8_t> glb = webpGlb(std::vector<uint8_t>(encoded, encoded + size));
    WebPFree(encoded);
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltfFromMemory(glb.data(), glb.size(), "webp.glb", "", true, scene);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(scene.textures.size(), 1u);
    EXPECT_EQ(scene.textures[0].width, uint32_t(width));
    EXPECT_EQ(scene.textures[0].height, uint32_t(height));
    EXPECT_TRUE(scene.textures[0].rgba8 == rgba) << "decoded pixels differ from the encoded ones";
}

TEST(GltfWebp, DimensionsAreCheckedAgainstTheLimitsFromTheHeader) {
    std::vector<uint8_t> rgba(64 * 32 * 4, 200);
    uint8_t* encoded = nullptr;
    const size_t size = WebPEncodeLosslessRGBA(rgba.data(), 64, 32, 64 * 4, &encoded);
    ASSERT_GT(size, 0u);
    const std::vector<uint8_t> glb = webpGlb(std::vector<uint8_t>(encoded, encoded + size));
    WebPFree(encoded);
    breach::ImportLimits limits;
    limits.maxTextureDimension = 48;
    breach::Scene scene;
    breach::ImportResult r = breach::importGltfFromMemory(glb.data(), glb.size(), "webp.glb", "", true, scene, limits);
    EXPECT_EQ(r.error, "webp.glb: images[0]: 64x32 exceeds the texture size limit 48");
    limits = {};
    limits.maxDecodedImageBytes = 64 * 32 * 4 - 1;
    r = breach::importGltfFromMemory(glb.data(), glb.size(), "webp.glb", "", true, scene, limits);
    EXPECT_EQ(r.error, "webp.glb: images[0]: 64x32 decodes to 8192 bytes, over the limit of 8191");
}

#endif

} // namespace
