// The shading's light and BRDF code (glsl/brdf.glsl) against an independent double-precision implementation of the
// formulas glTF 2.0 (Appendix B, metallic-roughness) and KHR_lights_punctual give: range window, inverse square,
// spot cone, GGX + Smith height-correlated visibility + Schlick Fresnel, Lambert diffuse weighted by 1 - F.
#include "gl_test.h"

#include "breach/gl/shader.h"
#include "breach/resources/light_table.h"
#include "breach/resources/material_table.h"
#include "shared/constants.h"
#include "shared/gpu_records.h"

#include <cmath>
#include <map>
#include <random>

using namespace breach;
using namespace breach::test;

namespace {

struct ShadeCase {
    gpu::LightRecord light;
    glm::vec4 p, n, v, base, mr;
};
static_assert(sizeof(ShadeCase) == 64 + 5 * 16, "ShadeCase std430");

using dvec3 = glm::dvec3;

// KHR_lights_punctual: intensity / d^2 * window(d, range) * spot, window = clamp(1 - (d/r)^4)^2 (the spec's
// recommended smooth falloff), spot = smoothstep-like clamp(cd * scale + offset)^2.
dvec3 referenceIrradiance(const Light& light, const dvec3& p, dvec3& l) {
    dvec3 to = light.position - p;
    double d = glm::length(to);
    l = to / d;
    double r = effectiveLightRange(light);
    if (d >= r) return dvec3(0.0);
    double q = std::pow(d / r, 4.0);
    double window = std::pow(std::max(0.0, 1.0 - q), 2.0);
    double spot = 1.0;
    if (light.type == LightType::Spot) {
        double cosOuter = std::cos(double(light.outerCone)), cosInner = std::cos(double(light.innerCone));
        double cd = glm::dot(glm::normalize(dvec3(light.direction)), -l);
        double scale = 1.0 / std::max(1e-4, cosInner - cosOuter);
        spot = std::pow(std::clamp(cd * scale - cosOuter * scale, 0.0, 1.0), 2.0);
    }
    return dvec3(light.color) * double(light.intensity) * window * spot / std::max(d * d, 1e-4);
}

dvec3 referenceRadiance(const dvec3& E, const dvec3& l, const dvec3& n, const dvec3& v, const dvec3& base,
                        double metallic, double roughness) {
    double ndl = glm::dot(n, l);
    if (ndl <= 0.0) return dvec3(0.0);
    double ndv = std::max(glm::dot(n, v), 1e-4);
    dvec3 h = glm::normalize(l + v);
    double ndh = std::max(glm::dot(n, h), 0.0), vdh = std::max(glm::dot(v, h), 0.0);
    double r = std::clamp(roughness, 0.045, 1.0), a = r * r, a2 = a * a;
    double D = a2 / (M_PI * std::pow(ndh * ndh * (a2 - 1.0) + 1.0, 2.0));
    double V = 0.5 / (ndl * std::sqrt(ndv * ndv * (1.0 - a2) + a2) + ndv * std::sqrt(ndl * ndl * (1.0 - a2) + a2));
    dvec3 f0 = glm::mix(dvec3(0.04), base, metallic);
    dvec3 F = f0 + (1.0 - f0) * std::pow(1.0 - vdh, 5.0);
    dvec3 diffuse = (1.0 - F) * base * (1.0 - metallic) / M_PI;
    return (diffuse + D * V * F) * E * ndl;
}

double relError(const dvec3& a, const dvec3& b) {
    double scale = std::max({std::abs(b.x), std::abs(b.y), std::abs(b.z), 1e-3});
    return glm::length(a - b) / scale;
}

} // namespace

class Shading : public GlTest {};

TEST_F(Shading, MatchesTheGltfAndKhrLightsFormulas) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    auto unit = [&] {
        dvec3 d(u(rng) * 2 - 1, u(rng) * 2 - 1, u(rng) * 2 - 1);
        return glm::length(d) > 1e-3 ? glm::normalize(d) : dvec3(0, 0, 1);
    };
    std::vector<Light> lights;
    std::vector<ShadeCase> cases;
    Scene scene;
    const int kCases = 4096;
    for (int i = 0; i < kCases; ++i) {
        Light L;
        L.type = i % 2 ? LightType::Spot : LightType::Point;
        L.color = glm::vec3(float(u(rng)), float(u(rng)), float(u(rng)));
        L.intensity = float(0.1 + 50.0 * u(rng));
        L.range = i % 3 == 0 ? 0.0f : float(0.5 + 20.0 * u(rng)); // a third without range: the cutoff range
        L.position = dvec3(u(rng) * 8 - 4, u(rng) * 8 - 4, u(rng) * 8 - 4);
        L.direction = glm::vec3(unit());
        L.outerCone = float(0.1 + 1.4 * u(rng));
        L.innerCone = float(L.outerCone * u(rng));
        scene.lights = {L};
        ShadeCase c{};
        c.light = makeLightRecords(scene, dvec3(0.0)).at(0);
        dvec3 p(u(rng) * 4 - 2, u(rng) * 4 - 2, u(rng) * 4 - 2);
        // Aim the spot at the point half the time, so the cone's inside and edge are exercised.
        if (L.type == LightType::Spot && i % 4 == 1) {
            L.direction = glm::vec3(glm::normalize(p - L.position + 0.2 * unit()));
            scene.lights = {L};
            c.light = makeLightRecords(scene, dvec3(0.0)).at(0);
        }
        dvec3 n = unit(), v = unit();
        if (glm::dot(n, v) < 0) v = -v;
        c.p = glm::vec4(glm::vec3(p), 0);
        c.n = glm::vec4(glm::vec3(n), 0);
        c.v = glm::vec4(glm::vec3(v), 0);
        c.base = glm::vec4(float(u(rng)), float(u(rng)), float(u(rng)), 1);
        c.mr = glm::vec4(float(u(rng)), float(u(rng)), 0, 0);
        cases.push_back(c);
        lights.push_back(L);
    }
    std::string why;
    gl::Program prog = gl::buildProgram({{GL_COMPUTE_SHADER, "tests/shade_points.comp"}}, {}, why);
    ASSERT_TRUE(prog) << why;
    gl::Buffer in = gl::createBuffer(), out = gl::createBuffer();
    glNamedBufferStorage(in.get(), GLsizeiptr(cases.size() * sizeof(ShadeCase)), cases.data(), 0);
    glNamedBufferStorage(out.get(), GLsizeiptr(cases.size() * 32), nullptr, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestOutputBinding, in.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestOutputBinding + 1, out.get());
    glUseProgram(prog.get());
    glUniform1ui(gpu::kLocTestCount, GLuint(cases.size()));
    glDispatchCompute(GLuint((cases.size() + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> results(cases.size() * 2);
    glGetNamedBufferSubData(out.get(), 0, GLsizeiptr(results.size() * 16), results.data());
    glUseProgram(0);

    int lit = 0, outside = 0, spotsInside = 0;
    double worstE = 0, worstL = 0;
    for (size_t i = 0; i < cases.size(); ++i) {
        const ShadeCase& c = cases[i];
        dvec3 l;
        dvec3 E = referenceIrradiance(lights[i], dvec3(c.p), l);
        dvec3 Lo = referenceRadiance(E, l, dvec3(c.n), dvec3(c.v), dvec3(c.base), c.mr.x, c.mr.y);
        dvec3 gE(results[2 * i]), gL(results[2 * i + 1]);
        if (E == dvec3(0.0)) {
            ++outside;
            EXPECT_EQ(gE, dvec3(0.0)) << "case " << i << ": light beyond its range or cone still lights";
            continue;
        }
        ++lit;
        spotsInside += lights[i].type == LightType::Spot;
        worstE = std::max(worstE, relError(gE, E));
        if (glm::dot(dvec3(c.n), l) > 1e-3) worstL = std::max(worstL, relError(gL, Lo));
    }
    std::printf("shading: %d cases lit (%d spot), %d outside range or cone; worst relative error: irradiance %.2e, "
                "radiance %.2e\n", lit, spotsInside, outside, worstE, worstL);
    EXPECT_GT(lit, kCases / 10);
    EXPECT_GT(outside, kCases / 10);
    EXPECT_LT(worstE, 1e-3);
    EXPECT_LT(worstL, 2e-3);
}

// "Model only what a scene needs": the shader variants follow what the scene's drawn materials use.
TEST_F(Shading, TextureKindsNoMaterialUsesAreNotCompiledIn) {
    auto definesOf = [](const std::string& file) {
        Scene scene = loadOrFail(file);
        MaterialTable table;
        std::string why;
        EXPECT_TRUE(table.create(scene, TexturePath::Arrays, false, why)) << why;
        std::map<std::string, std::string> out;
        for (auto& [k, v] : table.shaderDefines()) out[k] = v;
        return out;
    };
    // Base colour only.
    auto box = definesOf("/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf");
    EXPECT_EQ(box["MATERIAL_NORMAL_MAPS"], "0");
    EXPECT_EQ(box["MATERIAL_METAL_ROUGH_MAPS"], "0");
    EXPECT_EQ(box["MATERIAL_EMISSIVE_MAPS"], "0");
    // Every kind (tests/corpus/pbr_textures.glb: metallic-roughness, normal and emissive textures).
    auto pbr = definesOf(std::string(BREACH_SOURCE_DIR) + "/tests/corpus/pbr_textures.glb");
    EXPECT_EQ(pbr["MATERIAL_NORMAL_MAPS"], "1");
    EXPECT_EQ(pbr["MATERIAL_METAL_ROUGH_MAPS"], "1");
    EXPECT_EQ(pbr["MATERIAL_EMISSIVE_MAPS"], "1");
}
