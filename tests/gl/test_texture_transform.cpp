// KHR_texture_transform in both renderers: a slot's transform applied in the shader draws what the same mesh draws
// with its UVs transformed on the CPU in double (the invariant), on the base colour, the alpha-masked cut-out (its
// depth and shadow passes too) and the emissive slot. The importer's side: unit/test_gltf_materials.cpp.
#include "gl_test.h"

#include <cmath>

using namespace breach;
using namespace breach::test;

namespace {

class TextureTransform : public GlTest, public ::testing::WithParamInterface<const char*> {};

// A 32x32 texture of smooth colour gradients with an alpha hole pattern: linear sampling, so two UVs a rounding
// apart sample colours a rounding apart (no texel edge to flip across).
Texture gradientTexture() {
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
    t.minFilter = 9729; // GL_LINEAR: no mip chain, so the two scenes' UV gradients cannot pick different levels
    t.magFilter = 9729;
    return t;
}

// A quad of 8x8 cells facing +Z with UVs over [0, 1]; with `transform` the material's slot transforms them, else
// the UVs are the transform's image computed here in double.
Scene quadScene(const UvTransform& transform, bool inShader, AlphaMode alpha) {
    Scene s;
    s.textures.push_back(gradientTexture());
    Material m;
    m.name = "transformed";
    m.baseColorTexture = 0;
    m.emissiveTexture = 0;
    m.emissive = glm::vec3(0.3f);
    m.alphaMode = alpha;
    m.alphaCutoff = 0.5f;
    m.metallic = 0.0f;
    m.roughness = 0.6f;
    if (inShader) {
        m.uvTransforms[size_t(TextureSlot::BaseColor)] = transform;
        m.uvTransforms[size_t(TextureSlot::Emissive)] = transform;
    }
    s.materials.push_back(m);
    Mesh mesh;
    mesh.name = "quad";
    const std::array<glm::vec3, 2> rows = transform.rows(); // rounded as the GPU gets them
    const int n = 8;
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            const glm::dvec2 uv(double(x) / n, double(y) / n);
            mesh.positions.push_back(glm::vec3(float(x) / n * 2 - 1, float(y) / n * 2 - 1, 0.0f));
            mesh.normals.push_back(glm::vec3(0, 0, 1));
            mesh.uvs.push_back(inShader ? glm::vec2(uv)
                                        : glm::vec2(double(rows[0].x) * uv.x + double(rows[0].y) * uv.y + double(rows[0].z),
                                                    double(rows[1].x) * uv.x + double(rows[1].y) * uv.y + double(rows[1].z)));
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

RenderRequest closeUp(const char* renderer) {
    RenderRequest req;
    req.renderer = renderer;
    req.camera = "eye=0.1,0.2,2.4,target=0,0,0,yfov=50";
    req.width = 160;
    req.height = 120;
    return req;
}

} // namespace

TEST_P(TextureTransform, InTheShaderEqualsUvsTransformedOnTheCpu) {
    UvTransform t;
    t.offset = glm::vec2(0.31f, -0.27f);
    t.rotation = 0.7f;
    t.scale = glm::vec2(2.5f, 1.5f);
    for (AlphaMode alpha : {AlphaMode::Opaque, AlphaMode::Mask}) {
        SCOPED_TRACE(alpha == AlphaMode::Mask ? "masked" : "opaque");
        const RenderResult shader = render(quadScene(t, true, alpha), closeUp(GetParam()));
        const RenderResult cpu = render(quadScene(t, false, alpha), closeUp(GetParam()));
        const RenderResult plain = render(quadScene(UvTransform{}, true, alpha), closeUp(GetParam()));
        // The shader's float map against the CPU's double one: sampling positions a few ulps apart, colours at
        // most a level apart (and a masked edge pixel where the alpha is within a rounding of the cutoff).
        expectWithin(diffImages(shader.image, cpu.image), PixelBound{1, 4}, "transform in the shader vs on the CPU");
        // And the transform changed the frame: most of the quad's pixels.
        EXPECT_GT(diffImages(shader.image, plain.image).pixelsOver(16), uint64_t(160 * 120 / 4));
    }
}

INSTANTIATE_TEST_SUITE_P(Renderers, TextureTransform, ::testing::Values("direct", "indirect", "mdi-cpu"),
                         rendererParamName);
