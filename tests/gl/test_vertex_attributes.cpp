// COLOR_0, TEXCOORD_1 and occlusion textures in every renderer, as invariants rather than goldens: a vertex colour c
// draws what a base colour factor c draws; a texture sampled with TEXCOORD_1 draws what it draws sampled with a
// TEXCOORD_0 holding those UVs; an occlusion texture at strength 0 (or of white texels) draws what no occlusion
// texture draws; and the GPU-driven renderer (attribute fetch, pulling in float32 and packed; the other command
// sources share its vertex stage) draws what the direct one draws. The CPU side (formats, import, package): unit/test_vertex_attributes.cpp.
#include "gl_test.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace breach;
using namespace breach::test;

namespace {

// A 32x32 texture of smooth gradients and an alpha pattern, linear filtering without mips (as the
// texture-transform test: two scenes' gradients cannot choose different levels).
Texture gradientTexture(bool srgb) {
    Texture t;
    t.name = "gradient";
    t.width = t.height = 32;
    std::vector<uint8_t> px(32 * 32 * 4);
    for (uint32_t y = 0; y < 32; ++y)
        for (uint32_t x = 0; x < 32; ++x) {
            uint8_t* p = &px[(y * 32 + x) * 4];
            p[0] = uint8_t(x * 8);
            p[1] = uint8_t(y * 8);
            p[2] = uint8_t(128 + 127 * std::sin(0.4 * double(x + y)));
            p[3] = uint8_t(128 + 127 * std::sin(0.3 * double(x) - 0.5 * double(y)));
        }
    t.rgba8 = std::move(px);
    t.srgb = srgb;
    t.minFilter = 9729;
    t.magFilter = 9729;
    return t;
}

// A quad of 6x6 cells facing +Z, UVs over [0, 1] (rotated a little, so the texture is not axis-aligned); no UVs,
// colours or second set unless the caller adds them.
Scene quadScene() {
    Scene s;
    Material m;
    m.name = "quad";
    m.metallic = 0.0f;
    m.roughness = 0.6f;
    s.materials.push_back(m);
    Mesh mesh;
    mesh.name = "quad";
    const int n = 6;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            mesh.positions.push_back(glm::vec3(float(x) / n * 2 - 1, float(y) / n * 2 - 1, 0.0f));
            mesh.normals.push_back(glm::vec3(0, 0, 1));
        }
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const uint32_t a = uint32_t(y * (n + 1) + x), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
            mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
        }
    computeBounds(mesh);
    mesh.material = 0;
    s.meshes.push_back(std::move(mesh));
    Object o;
    o.name = "quad";
    s.objects.push_back(o);
    Light sun;
    sun.direction = glm::normalize(glm::vec3(-0.3f, -0.4f, -1.0f));
    sun.castShadows = false;
    s.lights.push_back(sun);
    return s;
}

std::vector<glm::vec2> quadUvs(const Mesh& m, float turn) {
    std::vector<glm::vec2> uvs;
    for (const glm::vec3& p : m.positions) {
        const glm::vec2 q(p.x * 0.5f + 0.5f, p.y * 0.5f + 0.5f);
        uvs.push_back(glm::vec2(q.x + turn * q.y, q.y - turn * q.x));
    }
    return uvs;
}

// The renderers and vertex paths that draw it: the direct reference first.
struct Config {
    const char* name;
    const char* renderer;
    VertexFetch fetch;
    VertexFormatChoice format;
};
const Config kConfigs[] = {{"direct", "direct", VertexFetch::Auto, VertexFormatChoice::Float32},
                           {"indirect", "indirect", VertexFetch::Auto, VertexFormatChoice::Float32},
                           {"indirect-pull", "indirect", VertexFetch::Pull, VertexFormatChoice::Float32},
                           {"indirect-packed", "indirect", VertexFetch::Pull, VertexFormatChoice::Packed}};

RenderRequest closeUp(const Config& c) {
    RenderRequest req;
    req.renderer = c.renderer;
    req.options.vertexFetch = c.fetch;
    req.options.vertexFormat = c.format;
    req.camera = "eye=0.1,0.2,2.4,target=0,0,0,yfov=50";
    req.width = 128;
    req.height = 96;
    return req;
}

void expectSame(const RenderResult& a, const RenderResult& b, const std::string& what) {
    expectWithin(diffImages(a.image, b.image), PixelBound{0, 0}, what);
}

// A GPU-driven frame against the direct renderer's: bit for bit in float32; packed vertices (octahedral normals,
// unorm16 UVs and colours) within a level.
void expectLikeDirect(const Config& cfg, const RenderResult& a, const RenderResult& direct) {
    expectWithin(diffImages(a.image, direct.image), PixelBound{cfg.format == VertexFormatChoice::Packed ? 1 : 0, 0},
                 "the GPU-driven renderer vs the direct one");
}

} // namespace

class VertexAttributesRender : public GlTest {};

TEST_F(VertexAttributesRender, Color0DrawsAsTheBaseColorFactor) {
    // c is on the unorm8 grid (the stream stores its codes) and, as floats off it, a Float4 or Unorm16 stream.
    const glm::vec4 onGrid(float(200 / 255.0), float(90 / 255.0), float(30 / 255.0), 1.0f);
    const glm::vec4 offGrid(0.8f, 0.45f, 0.15f, 0.3f);
    for (AlphaMode alpha : {AlphaMode::Opaque, AlphaMode::Mask})
        for (const glm::vec4& c : {onGrid, offGrid}) {
            if (alpha == AlphaMode::Mask && c == onGrid) continue; // the mask's alpha needs c.a < 1: offGrid
            SCOPED_TRACE(std::string(alpha == AlphaMode::Mask ? "masked" : "opaque") + (c == onGrid ? " unorm8" : " float"));
            Scene colored = quadScene(), factor = quadScene();
            for (Scene* s : {&colored, &factor}) {
                s->textures.push_back(gradientTexture(true));
                s->materials[0].baseColorTexture = 0;
                s->materials[0].alphaMode = alpha;
                s->materials[0].alphaCutoff = 0.2f;
                s->meshes[0].uvs = quadUvs(s->meshes[0], 0.2f);
            }
            colored.meshes[0].colors.assign(colored.meshes[0].positions.size(), c);
            factor.materials[0].baseColor = c;
            RenderResult reference;
            for (const Config& cfg : kConfigs) {
                if (alpha == AlphaMode::Mask && cfg.format == VertexFormatChoice::Packed && c == offGrid) continue;
                SCOPED_TRACE(cfg.name);
                const RenderResult a = render(colored, closeUp(cfg)), b = render(factor, closeUp(cfg));
                if (cfg.format == VertexFormatChoice::Packed && c == offGrid)
                    expectWithin(diffImages(a.image, b.image), PixelBound{1, 0}, "unorm16 colour vs the factor");
                else
                    expectSame(a, b, "COLOR_0 = c vs baseColorFactor = c");
                if (cfg.renderer == std::string("direct")) reference = a;
                else expectLikeDirect(cfg, a, reference);
                EXPECT_GT(contentPixels(a.image), uint64_t(128 * 96 / 8));
            }
        }
}

TEST_F(VertexAttributesRender, VaryingColorsDrawAsTheDirectRenderer) {
    // Per-vertex colours (unorm8 codes, as a normalized UNSIGNED_BYTE source gives them) on one mesh and none on a
    // second mesh of the same scene (drawn white).
    Scene s = quadScene();
    Mesh& m = s.meshes[0];
    for (size_t i = 0; i < m.positions.size(); ++i)
        m.colors.push_back(glm::vec4(float(((i * 37) % 256) / 255.0), float(((i * 91) % 256) / 255.0),
                                     float(((i * 53) % 256) / 255.0), 1.0f));
    Mesh plain = s.meshes[0];
    plain.colors.clear();
    s.meshes.push_back(plain);
    Object o;
    o.mesh = 1;
    o.world = glm::translate(glm::dmat4(1.0), glm::dvec3(0.6, 0.3, -0.8));
    s.objects.push_back(o);
    RenderResult reference;
    for (const Config& cfg : kConfigs) {
        SCOPED_TRACE(cfg.name);
        const RenderResult r = render(s, closeUp(cfg));
        if (cfg.renderer == std::string("direct")) reference = r;
        else expectLikeDirect(cfg, r, reference);
    }
}

TEST_F(VertexAttributesRender, Texcoord1DrawsAsTexcoord0HoldingItsUvs) {
    // Base colour and emissive sample set 1 (emissive through a transform, KHR_texture_transform's texCoord case);
    // the same scene with those UVs as TEXCOORD_0 draws the same; the set matters (sampling set 0 differs).
    UvTransform t;
    t.offset = glm::vec2(0.2f, -0.1f);
    t.rotation = 0.4f;
    auto scene = [&](bool set1) {
        Scene s = quadScene();
        s.textures.push_back(gradientTexture(true));
        Material& m = s.materials[0];
        m.baseColorTexture = m.emissiveTexture = 0;
        m.emissive = glm::vec3(0.4f);
        m.uvTransforms[size_t(TextureSlot::Emissive)] = t;
        Mesh& mesh = s.meshes[0];
        const std::vector<glm::vec2> uvs = quadUvs(mesh, 0.3f);
        if (set1) {
            mesh.uvs = quadUvs(mesh, -0.5f); // another mapping on set 0, which nothing samples here
            mesh.uvs1 = uvs;
            m.texCoords[size_t(TextureSlot::BaseColor)] = m.texCoords[size_t(TextureSlot::Emissive)] = 1;
        } else {
            mesh.uvs = uvs;
        }
        return s;
    };
    const Scene set1 = scene(true), set0 = scene(false);
    Scene wrongSet = set1;
    wrongSet.materials[0].texCoords = {};
    RenderResult reference;
    for (const Config& cfg : kConfigs) {
        SCOPED_TRACE(cfg.name);
        const RenderResult a = render(set1, closeUp(cfg)), b = render(set0, closeUp(cfg));
        expectSame(a, b, "TEXCOORD_1 vs TEXCOORD_0 holding the same UVs");
        if (cfg.renderer == std::string("direct")) {
            reference = a;
            EXPECT_GT(diffImages(a.image, render(wrongSet, closeUp(cfg)).image).pixelsOver(16), uint64_t(128 * 96 / 8));
        } else {
            expectLikeDirect(cfg, a, reference);
        }
    }
}

TEST_F(VertexAttributesRender, OcclusionAtStrengthZeroOrWhiteDrawsAsNone) {
    auto scene = [](int texture, float strength, uint8_t white) {
        Scene s = quadScene();
        s.textures.push_back(gradientTexture(false));
        if (white) std::fill(s.textures[0].rgba8.owned().begin(), s.textures[0].rgba8.owned().end(), white);
        s.meshes[0].uvs = quadUvs(s.meshes[0], 0.1f);
        s.materials[0].occlusionTexture = texture;
        s.materials[0].occlusionStrength = strength;
        return s;
    };
    const Scene none = scene(-1, 1.0f, 0), zero = scene(0, 0.0f, 0), white = scene(0, 1.0f, 255),
                full = scene(0, 1.0f, 0);
    RenderResult reference;
    for (const Config& cfg : kConfigs) {
        SCOPED_TRACE(cfg.name);
        const RenderResult a = render(none, closeUp(cfg));
        expectSame(render(zero, closeUp(cfg)), a, "strength 0 vs no occlusion texture");
        expectSame(render(white, closeUp(cfg)), a, "white occlusion texels vs no occlusion texture");
        const RenderResult occluded = render(full, closeUp(cfg));
        // Only the ambient term darkens: everywhere a little, nowhere brighter.
        const ImageDiff d = diffImages(occluded.image, a.image);
        EXPECT_GT(d.differingPixels, uint64_t(128 * 96 / 8));
        if (cfg.renderer == std::string("direct")) reference = occluded;
        else expectLikeDirect(cfg, occluded, reference);
    }
}
