// KHR_materials_unlit, _ior, _specular and _clearcoat in both renderers, as invariants rather than goldens: an
// extension at values that mean "none" draws the metallic-roughness image bit for bit (its shader path included),
// compiling an extension's code in changes nothing for the materials without it, unlit is the basecolor debug view,
// the extensions change the frame where they should, and direct draws what indirect draws (ClearCoatTest too).
// The importer's side: unit/test_gltf_material_extensions.cpp.
#include "gl_test.h"

#include "breach/gl/shader.h"
#include "shared/constants.h"
#include "shared/gpu_records.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace breach;
using namespace breach::test;

namespace {

class MaterialExtensionsGl : public GlTest, public ::testing::WithParamInterface<const char*> {};

// A 2x2 texture of one RGBA value (linear sampling, no chain).
Texture flatTexture(uint8_t r, uint8_t g, uint8_t b, uint8_t a, bool srgb) {
    Texture t;
    t.name = "flat";
    t.width = t.height = 2;
    std::vector<uint8_t> px;
    for (int i = 0; i < 4; ++i) px.insert(px.end(), {r, g, b, a});
    t.rgba8 = std::move(px);
    t.srgb = srgb;
    t.minFilter = t.magFilter = 9729;
    return t;
}

// A bent strip of 16 x 4 quads (so the view and light angles vary across it) with UVs, facing +Z.
Mesh strip() {
    Mesh m;
    m.name = "strip";
    const int nx = 16, ny = 4;
    for (int y = 0; y <= ny; ++y)
        for (int x = 0; x <= nx; ++x) {
            const float u = float(x) / nx, a = (u - 0.5f) * 2.2f;
            m.positions.push_back(glm::vec3(std::sin(a) * 1.2f, float(y) / ny * 1.6f - 0.8f, std::cos(a) * 1.2f - 1.2f));
            m.normals.push_back(glm::vec3(std::sin(a), 0.0f, std::cos(a)));
            m.uvs.push_back(glm::vec2(u, float(y) / ny));
        }
    for (int y = 0; y < ny; ++y)
        for (int x = 0; x < nx; ++x) {
            const uint32_t a = uint32_t(y * (nx + 1) + x), b = a + 1, c = a + uint32_t(nx + 1), d = c + 1;
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    computeBounds(m);
    return m;
}

Material plainMaterial() {
    Material m;
    m.name = "plain";
    m.baseColor = glm::vec4(0.7f, 0.3f, 0.2f, 1.0f);
    m.metallic = 0.3f;
    m.roughness = 0.35f;
    m.emissive = glm::vec3(0.02f);
    return m;
}

// The strip with `material`, lit by a sun and two point lights (the light loop runs too); with `other`, a second
// object far behind the camera (drawn by no frame, but its material counts for the shaders' defines).
Scene stripScene(const Material& material, const Material* other = nullptr) {
    Scene s;
    s.textures = {flatTexture(255, 255, 255, 255, true), flatTexture(255, 255, 255, 255, false),
                  flatTexture(0, 0, 0, 0, false), flatTexture(255, 128, 64, 90, true)};
    s.materials.push_back(material);
    s.meshes.push_back(strip());
    Object o;
    o.name = "strip";
    s.objects.push_back(o);
    if (other) {
        s.materials.push_back(*other);
        Object far = o;
        far.name = "behind the camera";
        far.material = 1;
        far.world = glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, 50));
        s.objects.push_back(far);
    }
    Light sun;
    sun.direction = glm::normalize(glm::vec3(-0.4f, -0.5f, -1.0f));
    sun.castShadows = false;
    s.lights.push_back(sun);
    for (float x : {-1.0f, 1.0f}) {
        Light p;
        p.type = LightType::Point;
        p.position = glm::dvec3(x, 0.3, 0.6);
        p.intensity = 2.0f;
        p.range = 5.0f;
        p.castShadows = false;
        s.lights.push_back(p);
    }
    return s;
}

RenderRequest view(const char* renderer, DebugView debug = DebugView::None) {
    RenderRequest req;
    req.renderer = renderer;
    req.camera = "eye=0.2,0.3,2.6,target=0,0,-0.4,yfov=50";
    req.width = 160;
    req.height = 120;
    req.debug = debug;
    return req;
}

void expectSame(const Image& a, const Image& b, const std::string& what) {
    EXPECT_EQ(diffImages(a, b).differingPixels, 0u) << what;
}

} // namespace

// One test per renderer (each GL test is a process per backend in CI: the invariants share the plain frame).
TEST_P(MaterialExtensionsGl, InvariantsOfUnlitSpecularAndClearcoat) {
    const Image plain = render(stripScene(plainMaterial()), view(GetParam())).image;
    ASSERT_GT(contentPixels(plain), uint64_t(160 * 120 / 4));
    {
        SCOPED_TRACE("at their neutral values, the extensions draw the metallic-roughness image bit for bit");
        // IOR 1.5, strength 1, white colour, through both textures (A 1, RGB 1): the flag is set, so the specular
        // path runs; its F0 is 0.04f exactly (dielectricF0) and every term reduces to the model's.
        Material spec = plainMaterial();
        spec.ext.ior = 1.5f;
        spec.ext.specularTexture = 1;
        spec.ext.specularColorTexture = 0;
        expectSame(render(stripScene(spec), view(GetParam())).image, plain, "specular 1, white, ior 1.5");
        // A coat of factor 1 whose texture says 0 (R): the coat path runs with weight 0.
        Material coat = plainMaterial();
        coat.ext.clearcoat = 1.0f;
        coat.ext.clearcoatRoughness = 0.2f;
        coat.ext.clearcoatTexture = 2;
        expectSame(render(stripScene(coat), view(GetParam())).image, plain, "clearcoat 1 x a texture of 0");
    }
    Material unlit = plainMaterial(), spec = plainMaterial(), coat = plainMaterial(), none = plainMaterial(),
             tinted = plainMaterial();
    unlit.ext.unlit = true;
    spec.ext.specular = 0.5f;
    spec.ext.specularColor = glm::vec3(1.0f, 0.5f, 0.25f);
    coat.ext.clearcoat = 1.0f;
    coat.ext.clearcoatRoughness = 0.05f;
    none.ext.specular = 0.0f; // a dielectric without a specular lobe: no highlights, a brighter diffuse
    tinted.ext.ior = 0.0f;    // F0 1 x a blue colour (the specular-glossiness conversion)
    tinted.ext.specularColor = glm::vec3(0.05f, 0.1f, 0.4f);
    {
        SCOPED_TRACE("compiling an extension in changes nothing for the materials without it");
        for (const Material* other : {&unlit, &spec, &coat})
            expectSame(render(stripScene(plainMaterial(), other), view(GetParam())).image, plain,
                       "a material behind the camera compiles its extension in");
    }
    {
        SCOPED_TRACE("the extensions change the frame");
        for (const Material* m : {&spec, &coat, &none, &tinted})
            EXPECT_GT(diffImages(render(stripScene(*m), view(GetParam())).image, plain).pixelsOver(4), uint64_t(500));
    }
    {
        SCOPED_TRACE("unlit is the basecolor debug view");
        Material textured = plainMaterial();
        textured.baseColorTexture = 3; // colours and alpha of a texture, the base colour factor times it
        textured.normalTexture = 1;    // ignored by unlit, as the extension says, like the emissive map
        textured.emissiveTexture = 0;
        Material texturedUnlit = textured;
        texturedUnlit.ext.unlit = true;
        const Image drawn = render(stripScene(texturedUnlit), view(GetParam())).image;
        expectSame(drawn, render(stripScene(textured), view(GetParam(), DebugView::BaseColor)).image,
                   "unlit vs basecolor debug view");
        EXPECT_GT(diffImages(drawn, plain).pixelsOver(8), uint64_t(1000));
    }
}

namespace {

struct SpecularCase {
    glm::vec4 n, v, l, base, specular, rough;
};

// brdf.glsl's specular path in double: the lobe with F0 = mix(d0, base, metallic) and F90 = mix(strength, 1, metallic)
// (the spec's mix of the dielectric and metal BRDFs), the diffuse with 1 - F of the grey F0 max(d0) (the spec's
// split for a dielectric), d0 = colour x strength (unit/test_gltf_material_extensions.cpp checks these against the
// spec's own formulas).
glm::dvec3 referenceSpecular(const SpecularCase& c) {
    using glm::dvec3;
    const dvec3 n(c.n), v(c.v), l(c.l), base(c.base);
    const double m = c.base.w, w = c.specular.w;
    const double ndl = glm::dot(n, l);
    if (ndl <= 0.0) return dvec3(0.0);
    const double ndv = std::max(glm::dot(n, v), 1e-4);
    const dvec3 h = glm::normalize(l + v);
    const double ndh = std::max(glm::dot(n, h), 0.0), vdh = std::max(glm::dot(v, h), 0.0);
    const double r = std::clamp(double(c.rough.x), 0.045, 1.0), a2 = r * r * r * r;
    const double D = a2 / (M_PI * std::pow(ndh * ndh * (a2 - 1.0) + 1.0, 2.0));
    const double V = 0.5 / (ndl * std::sqrt(ndv * ndv * (1.0 - a2) + a2) + ndv * std::sqrt(ndl * ndl * (1.0 - a2) + a2));
    const dvec3 d0 = dvec3(c.specular) * w;
    const double fw = std::pow(1.0 - vdh, 5.0), f90 = w + (1.0 - w) * m;
    const dvec3 f0 = glm::mix(d0, base, m), f0d = glm::mix(dvec3(std::max({d0.x, d0.y, d0.z})), base, m);
    const dvec3 F = f0 + (f90 - f0) * fw, Fd = f0d + (f90 - f0d) * fw;
    return ((1.0 - Fd) * base * (1.0 - m) / M_PI + D * V * F) * ndl;
}

} // namespace

TEST_F(GlTest, SpecularBrdfMatchesItsDoubleReference) {
    std::mt19937 rng(31);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    auto unit = [&] {
        glm::vec3 d(u(rng) * 2 - 1, u(rng) * 2 - 1, u(rng) * 2 - 1);
        return glm::length(d) > 1e-3f ? glm::normalize(d) : glm::vec3(0, 0, 1);
    };
    std::vector<SpecularCase> cases(2048);
    for (SpecularCase& c : cases) {
        const glm::vec3 n = unit(), v = unit();
        c.n = glm::vec4(n, 0);
        c.v = glm::vec4(glm::dot(n, v) < 0 ? -v : v, 0);
        c.l = glm::vec4(unit(), 0);
        c.base = glm::vec4(u(rng), u(rng), u(rng), u(rng) < 0.3f ? 0.0f : u(rng));
        c.specular = glm::vec4(u(rng), u(rng) * 0.5f, u(rng) * 0.1f, u(rng)); // coloured F0s, any strength
        c.rough = glm::vec4(u(rng), 0, 0, 0);
    }
    std::string why;
    gl::Program prog = gl::buildProgram({{GL_COMPUTE_SHADER, "tests/shade_specular.comp"}}, {{"MATERIAL_SPECULAR", "1"}}, why);
    ASSERT_TRUE(prog) << why;
    gl::Buffer in = gl::createBuffer(), out = gl::createBuffer();
    glNamedBufferStorage(in.get(), GLsizeiptr(cases.size() * sizeof(SpecularCase)), cases.data(), 0);
    glNamedBufferStorage(out.get(), GLsizeiptr(cases.size() * 16), nullptr, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestInputBinding, in.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestOutputBinding, out.get());
    glUseProgram(prog.get());
    glUniform1ui(gpu::kLocTestCount, GLuint(cases.size()));
    glDispatchCompute(GLuint((cases.size() + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> results(cases.size());
    glGetNamedBufferSubData(out.get(), 0, GLsizeiptr(results.size() * 16), results.data());
    glUseProgram(0);
    double worst = 0;
    int lit = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        if (glm::dot(glm::vec3(cases[i].n), glm::vec3(cases[i].l)) < 1e-3f) continue;
        const glm::dvec3 ref = referenceSpecular(cases[i]), got(results[i]);
        const double scale = std::max({std::abs(ref.x), std::abs(ref.y), std::abs(ref.z), 1e-3});
        worst = std::max(worst, glm::length(got - ref) / scale);
        ++lit;
    }
    EXPECT_GT(lit, 500);
    EXPECT_LT(worst, 2e-3);
}

INSTANTIATE_TEST_SUITE_P(Renderers, MaterialExtensionsGl, ::testing::Values("direct", "indirect"), rendererParamName);

TEST_F(GlTest, MaterialExtensionsDirectEqualsIndirect) {
    // Every extension with every map on one strip each (textures of several values), and ClearCoatTest.
    Material m = plainMaterial();
    m.ext.ior = 1.7f;
    m.ext.specular = 0.8f;
    m.ext.specularColor = glm::vec3(1.5f, 1.0f, 0.5f);
    m.ext.specularTexture = 3;
    m.ext.specularColorTexture = 3;
    m.ext.clearcoat = 0.9f;
    m.ext.clearcoatRoughness = 0.4f;
    m.ext.clearcoatTexture = 3;
    m.ext.clearcoatRoughnessTexture = 3;
    m.ext.clearcoatNormalTexture = 1;
    m.ext.clearcoatNormalScale = 0.5f;
    Material unlit = plainMaterial();
    unlit.ext.unlit = true;
    for (const Scene& s : {stripScene(m), stripScene(unlit)}) {
        const Image d = render(s, view("direct")).image, i = render(s, view("indirect")).image;
        expectWithin(diffImages(d, i), PixelBound{1, 0}, "direct vs indirect");
    }
    const std::string path = assimpModel("ClearCoat-glTF/ClearCoatTest.gltf");
    if (path.empty()) GTEST_SKIP() << "ClearCoatTest is absent (apt-get install assimp-testmodels)";
    const Scene cc = loadOrFail(path);
    RenderRequest req = view("direct");
    req.camera = "auto"; // the file has no camera
    const Image d = render(cc, req).image;
    req.renderer = "indirect";
    expectWithin(diffImages(d, render(cc, req).image), PixelBound{1, 0}, "ClearCoatTest direct vs indirect");
}
