// Texture upload on a real context: every level of a texture array layer and of a single 2D texture (the direct
// renderer's and the bindless path's) reads back byte for byte as the CPU chain (scene/texture_mips.h), whether the
// scene carried the chain or the upload had to make it; samplers that never read mipmaps get level 0 alone.
#include "gl_test.h"

#include "breach/resources/material_table.h"
#include "breach/resources/texture2d.h"
#include "breach/scene/texture_mips.h"
#include "shared/constants.h"

#include <random>

using namespace breach;
using namespace breach::test;

namespace {

class TextureUpload : public GlTest {};

Texture randomTexture(uint32_t w, uint32_t h, bool srgb, uint32_t seed) {
    Texture t;
    t.width = w;
    t.height = h;
    t.srgb = srgb;
    std::mt19937 rng(seed);
    t.rgba8.resize(size_t(w) * h * 4);
    for (uint8_t& b : t.rgba8.owned()) b = uint8_t(rng());
    return t;
}

// Textures 0 and 1 share an array (same size and sampler; 1 has no chain, so the upload makes it), 2 is a normal
// map in an array of its own, 3 samples level 0 only (LINEAR min filter), 4 clamps and mirrors (another array).
Scene uploadScene() {
    Scene s;
    s.textures = {randomTexture(37, 20, true, 1), randomTexture(37, 20, true, 2), randomTexture(16, 16, false, 3),
                  randomTexture(8, 8, true, 4), randomTexture(33, 64, true, 5)};
    s.textures[3].minFilter = 9729;      // GL_LINEAR
    s.textures[4].wrapS = 33071;         // GL_CLAMP_TO_EDGE
    s.textures[4].wrapT = 33648;         // GL_MIRRORED_REPEAT
    s.textures[4].minFilter = 9984;      // GL_NEAREST_MIPMAP_NEAREST
    Material a;
    a.baseColorTexture = 0;
    a.normalTexture = 2;
    a.alphaMode = AlphaMode::Mask;
    Material b;
    b.baseColorTexture = 1;
    b.emissiveTexture = 3;
    b.alphaMode = AlphaMode::Mask;
    b.alphaCutoff = 0.3f;
    Material c;
    c.baseColorTexture = 4;
    s.materials = {a, b, c};
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.uvs = {{0, 0}, {1, 0}, {0, 1}};
    m.indices = {0, 1, 2};
    computeBounds(m);
    s.meshes = {m};
    for (uint32_t i = 0; i < 3; ++i) s.objects.push_back(Object{"o" + std::to_string(i), 0, i, glm::dmat4(1.0)});
    generateMipChains(s);
    s.textures[1].mips.clear(); // as a scene built in code would have it
    return s;
}

// What the GPU should hold: level 0, then the scene's chain or the one the upload makes with the scene's plan.
std::vector<uint8_t> expectedLevel(const Texture& t, const MipChainPlan& plan, uint32_t level) {
    if (level == 0) return t.rgba8.toVector();
    const std::vector<uint8_t> chain = hasMipChain(t) ? t.mips.toVector() : buildMipChain(t, plan);
    const uint64_t at = mipLevelOffset(t.width, t.height, level);
    const uint64_t bytes = uint64_t(mipLevelSize(t.width, level)) * mipLevelSize(t.height, level) * 4;
    return std::vector<uint8_t>(chain.begin() + ptrdiff_t(at), chain.begin() + ptrdiff_t(at + bytes));
}

GLint immutableLevels(GLuint texture) {
    GLint levels = 0;
    glGetTextureParameteriv(texture, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    return levels;
}

// Every level of layer `layer` (0 for a 2D texture) against the CPU bytes.
void expectLevelsOnGpu(GLuint texture, bool array, uint32_t layer, const Texture& t, const MipChainPlan& plan,
                       const std::string& what) {
    SCOPED_TRACE(what);
    const uint32_t levels = usesMipmaps(t) ? mipLevelCount(t.width, t.height) : 1u;
    EXPECT_EQ(immutableLevels(texture), GLint(levels));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    for (uint32_t l = 0; l < levels; ++l) {
        const uint32_t w = mipLevelSize(t.width, l), h = mipLevelSize(t.height, l);
        std::vector<uint8_t> got(size_t(w) * h * 4, 0xCD);
        if (array)
            glGetTextureSubImage(texture, GLint(l), 0, 0, GLint(layer), GLsizei(w), GLsizei(h), 1, GL_RGBA,
                                 GL_UNSIGNED_BYTE, GLsizei(got.size()), got.data());
        else
            glGetTextureImage(texture, GLint(l), GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(got.size()), got.data());
        const std::vector<uint8_t> want = expectedLevel(t, plan, l);
        size_t differ = 0;
        for (size_t i = 0; i < want.size(); ++i) differ += got[i] != want[i];
        EXPECT_EQ(differ, 0u) << "level " << l << " (" << w << "x" << h << "): " << differ << " of " << want.size()
                              << " bytes differ";
    }
}

TEST_F(TextureUpload, ArrayLayersHoldTheCpuChain) {
    const Scene s = uploadScene();
    const std::vector<MipChainPlan> plans = planMipChains(s);
    ASSERT_EQ(plans[2].usage, TextureUsage::Normal);
    ASSERT_GT(plans[1].alphaCutoff, 0.0f);
    MaterialTable table;
    std::string why;
    ASSERT_TRUE(table.create(s, TexturePath::Arrays, false, why)) << why;
    EXPECT_EQ(table.arrayCount(), 4u); // {0, 1}, {2}, {3}, {4}
    const std::vector<gpu::MaterialRecord>& r = table.records();
    ASSERT_EQ(r.size(), 3u);
    auto check = [&](glm::uvec2 slot, int texture, const std::string& what) {
        ASSERT_NE(slot.x, gpu::kNoTexture) << what;
        expectLevelsOnGpu(table.arrayTexture(slot.x), true, slot.y, s.textures[size_t(texture)],
                          plans[size_t(texture)], what);
    };
    check(glm::uvec2(r[0].textures0.x, r[0].textures0.y), 0, "base colour, chain from the scene");
    check(glm::uvec2(r[1].textures0.x, r[1].textures0.y), 1, "base colour, chain made at upload (alpha-tested)");
    EXPECT_EQ(r[0].textures0.x, r[1].textures0.x) << "same size and sampler: one array";
    check(glm::uvec2(r[0].textures1.x, r[0].textures1.y), 2, "normal map");
    check(glm::uvec2(r[1].textures1.z, r[1].textures1.w), 3, "emissive, LINEAR min filter: one level");
    check(glm::uvec2(r[2].textures0.x, r[2].textures0.y), 4, "clamped and mirrored");
}

TEST_F(TextureUpload, SingleTexturesHoldTheCpuChain) {
    const Scene s = uploadScene();
    const std::vector<MipChainPlan> plans = planMipChains(s);
    for (size_t i = 0; i < s.textures.size(); ++i) {
        gl::Texture t = uploadTexture2D(s.textures[i], plans[i]);
        expectLevelsOnGpu(t.get(), false, 0, s.textures[i], plans[i], "texture " + std::to_string(i));
    }
    // Without the scene's plan the made chain is the texture's own (by its encoding): texture 1, alpha-tested in
    // the scene, differs from the scene's plan only in alpha.
    gl::Texture alone = uploadTexture2D(s.textures[1]);
    expectLevelsOnGpu(alone.get(), false, 0, s.textures[1], planFromEncoding(s.textures[1]), "texture 1 alone");
}

} // namespace
