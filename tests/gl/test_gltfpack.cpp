// What gltfpack (meshoptimizer's glTF packer, npm `gltfpack`) writes, drawn by breach-headless within a bound
// derived from what it quantizes: its default output (KHR_mesh_quantization), -c and -cc (EXT_meshopt_compression,
// -cc with the OCTAHEDRAL filter) of assimp's BoxTextured and the shared CesiumMilkTruck, each against the original
// through one camera, both renderers, in the normals view (geometry and normals; the UVs gltfpack quantizes go through
// KHR_texture_transform, which tests/gl/test_texture_transform.cpp holds).
//
// The bound. gltfpack's default positions are 14-bit integers on one grid over every mesh (-vp 14, -vpi), scaled back
// by the node holding the mesh: a grid step in world units is the largest column length of that node's world matrix,
// and gltfpack rounds each coordinate to the nearest step, so a vertex moves at most sqrt(3)/2 steps. Seen from the
// camera (eye on +Z of the original's bounds, as --camera auto frames them), the nearest geometry is at depth
// dist - h.z or more, so a vertex moves at most d = sqrt(3)/2 * step * f / (dist - h.z) pixels, f = (H/2) / tan(fov/2).
// The test requires d < 1/4 pixel (measured: 0.0081 for the truck, 0.0060 for the box at 160x120): an edge then moves
// by less than a pixel, so a pixel whose coverage changes takes the value of a neighbour across that edge, within
// the 3x3 neighbourhood. Everywhere else the colour is sRGB(0.5 n + 0.5) of a normal quantized to 8 bits a component
// (-vn 8): each component within 0.5/127 before renormalising, so the unit vector moves by at most
// 2 * sqrt(3)/2 / 127 = 0.0136 per component, doubled for the renormalisation of interpolated normals (their length,
// down to ~0.7 across a crease): 0.03, i.e. 0.015 in linear colour. The per-pixel bound is that step through the sRGB
// curve at the pixel's own value, plus one level for rounding: 3 levels at mid-grey, up to ~30 near black. A pixel
// passes when within its bound of the other frame at the same place, or (an edge that moved) of the other frame's 3x3
// range, both ways. The one exception is a sliver thinner than a pixel: the pixel it gains or loses may have no
// sample of it within a pixel. A pixel changes coverage only when an edge passes within d of its centre, so of the
// frame's E edge pixels (a 3x3 neighbour beyond the bound) about 2 d E do; the test allows that many, plus one, to fail
// (an expectation, not a worst case: a decode that drops or moves geometry fails hundreds).
#include "cli_run.h"
#include "gl_test.h"

#include "breach/assets/gltf_import.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace breach;
using namespace breach::test;

namespace test_gltfpack_cpp { // named, not anonymous: unity builds put several test files in one unit

const std::string kGltfpack = BREACH_SOURCE_DIR "/tests/reference/node_modules/gltfpack/cli.js";
constexpr uint32_t kWidth = 160, kHeight = 120;
constexpr double kFovDegrees = 45.0;

std::string headless() {
    return std::string(BREACH_HEADLESS_EXE) + " --backend " + context::backendName(testBackend());
}

// "" when gltfpack can run here; else why not (the test skips, saying so).
std::string gltfpackMissing() {
    if (!fileExists(kGltfpack)) return "gltfpack is not installed (tests/reference/install puts the npm packages in tests/reference/node_modules)";
    if (run("node --version").code != 0) return "node is not installed (gltfpack runs on Node)";
    return "";
}

// The camera --camera auto gives the original (render/view.cpp makeAutoView), written out so that the packed file,
// whose bounds differ by the quantization, is drawn through the same one. Also the nearest depth of its bounds.
std::string cameraFor(const Scene& scene, double& nearest) {
    glm::dvec3 mn, mx;
    scene.worldBounds(mn, mx);
    const glm::dvec3 c = 0.5 * (mn + mx), h = 0.5 * (mx - mn);
    const double ty = std::tan(kFovDegrees * M_PI / 360.0), tx = ty * kWidth / kHeight;
    double dist = 0.0;
    for (int i = 0; i < 8; ++i) {
        const glm::dvec3 k((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
        dist = std::max(dist, k.z + std::max(std::abs(k.x) / tx, std::abs(k.y) / ty) * 1.05);
    }
    nearest = dist - h.z;
    char text[256];
    std::snprintf(text, sizeof text, "eye=%.17g,%.17g,%.17g,target=%.17g,%.17g,%.17g,yfov=%g", c.x, c.y, c.z + dist, c.x, c.y,
                  c.z, kFovDegrees);
    return text;
}

// The world size of one grid step of gltfpack's integer positions: the largest column of an object's world matrix.
// Fails when a position is not an integer (not the -vpi storage this bound is derived for).
double gridStep(const Scene& packed) {
    for (const Mesh& m : packed.meshes)
        for (const glm::vec3& p : m.positions)
            for (int k = 0; k < 3; ++k)
                if (p[k] != std::round(p[k])) {
                    ADD_FAILURE() << m.name << ": position " << p[k] << " is not on gltfpack's integer grid";
                    return 0.0;
                }
    double step = 0.0;
    for (const Object& o : packed.objects)
        for (int c = 0; c < 3; ++c) step = std::max(step, glm::length(glm::dvec3(o.world[c])));
    return step;
}

double srgb(double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1.0 / 2.4) - 0.055;
}
double linear(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

// Levels a channel of 8-bit sRGB value v may move when its linear value moves by `delta` (plus one for rounding).
int levelBound(uint8_t v, double delta) {
    const double lo = linear(std::max(0.0, v - 0.5) / 255.0), hi = linear(std::min(255.0, v + 0.5) / 255.0);
    return int(std::ceil(255.0 * std::max(srgb(hi + delta) - srgb(hi), srgb(lo) - srgb(lo - delta)))) + 1;
}

bool withinNeighbourhood(const Image& a, const Image& b, uint32_t x, uint32_t y, double delta) {
    for (int c = 0; c < 3; ++c) {
        const uint8_t v = a.rgba[(size_t(y) * a.width + x) * 4 + size_t(c)];
        int lo = 255, hi = 0;
        for (uint32_t j = y ? y - 1 : 0; j <= std::min(y + 1, a.height - 1); ++j)
            for (uint32_t i = x ? x - 1 : 0; i <= std::min(x + 1, a.width - 1); ++i) {
                const int q = b.rgba[(size_t(j) * b.width + i) * 4 + size_t(c)];
                lo = std::min(lo, q), hi = std::max(hi, q);
            }
        const int bound = levelBound(v, delta);
        if (v < lo - bound || v > hi + bound) return false;
    }
    return true;
}

struct Verdict {
    uint64_t differing = 0, byNeighbourhood = 0, failing = 0, edges = 0;
    int maxDiff = 0;
};

// A pixel of a with a 3x3 neighbour beyond its bound: where an edge runs.
bool isEdge(const Image& a, uint32_t x, uint32_t y, double delta) {
    const size_t p = (size_t(y) * a.width + x) * 4;
    for (uint32_t j = y ? y - 1 : 0; j <= std::min(y + 1, a.height - 1); ++j)
        for (uint32_t i = x ? x - 1 : 0; i <= std::min(x + 1, a.width - 1); ++i)
            for (int c = 0; c < 3; ++c)
                if (std::abs(int(a.rgba[(size_t(j) * a.width + i) * 4 + size_t(c)]) - int(a.rgba[p + size_t(c)])) >
                    levelBound(a.rgba[p + size_t(c)], delta))
                    return true;
    return false;
}

Verdict judge(const Image& a, const Image& b, double delta) {
    Verdict v;
    for (uint32_t y = 0; y < a.height; ++y) {
        for (uint32_t x = 0; x < a.width; ++x) {
            const size_t p = (size_t(y) * a.width + x) * 4;
            bool inPlace = true;
            int diff = 0;
            for (int c = 0; c < 3; ++c) {
                const int d = std::abs(int(a.rgba[p + size_t(c)]) - int(b.rgba[p + size_t(c)]));
                diff = std::max(diff, d);
                inPlace = inPlace && d <= levelBound(a.rgba[p + size_t(c)], delta);
            }
            v.maxDiff = std::max(v.maxDiff, diff);
            v.differing += diff > 0;
            v.edges += isEdge(a, x, y, delta);
            if (inPlace) continue;
            ++v.byNeighbourhood;
            v.failing += !(withinNeighbourhood(a, b, x, y, delta) && withinNeighbourhood(b, a, x, y, delta));
        }
    }
    return v;
}

Image render(const std::string& scene, const std::string& camera, const std::string& renderer, const std::string& png) {
    const CliRun r = run(headless() + " --scene " + scene + " --renderer " + renderer + " --camera " + camera + " --size " +
                         std::to_string(kWidth) + "x" + std::to_string(kHeight) + " --debug normals --quiet --out " + png);
    EXPECT_EQ(r.code, 0) << scene << ": " << r.err;
    Image img;
    std::string why;
    EXPECT_TRUE(readPng(png, img, why)) << why;
    return img;
}

// gltfpack's three variants of `original`, each drawn by both renderers against the original.
void checkPacked(const std::string& name, const std::string& original) {
    Scene source;
    const ImportResult loaded = importGltf(original, source);
    ASSERT_TRUE(loaded.ok) << loaded.error;
    double nearest = 0.0;
    const std::string camera = cameraFor(source, nearest);
    const double f = 0.5 * kHeight / std::tan(kFovDegrees * M_PI / 360.0);
    const std::string dir = tempDir() + "/gltfpack";
    std::filesystem::create_directories(dir);
    for (const char* variant : {"", "-c", "-cc"}) {
        const std::string packed = dir + "/" + name + variant + ".glb";
        // Node is no sanitized program: a sanitizer runtime preloaded into this test (LD_PRELOAD) must not reach it.
        const CliRun pack = run("env -u LD_PRELOAD node " + kGltfpack + " -i " + original + " -o " + packed + " " + variant);
        ASSERT_EQ(pack.code, 0) << pack.out << pack.err;
        Scene scene;
        const ImportResult r = importGltf(packed, scene);
        ASSERT_TRUE(r.ok) << r.error;
        const double moved = std::sqrt(3.0) / 2.0 * gridStep(scene) * f / nearest; // pixels, at most
        ASSERT_LT(moved, 0.25) << name << variant << ": the derivation needs vertices to move by under a pixel";
        for (const char* renderer : {"direct", "indirect"}) {
            const std::string stem = dir + "/" + name + variant + "." + renderer;
            const Image a = render(original, camera, renderer, stem + ".original.png");
            const Image b = render(packed, camera, renderer, stem + ".packed.png");
            ASSERT_EQ(a.width, b.width);
            const Verdict v = judge(a, b, 0.015);
            const uint64_t allowed = uint64_t(2.0 * moved * double(v.edges)) + 1;
            std::printf("%s%s %s: vertices move <= %.4f px; %llu pixels differ (max %d), %llu beyond their bound in place, "
                        "%llu of them unexplained by the neighbourhood (%llu allowed of %llu edge pixels)\n",
                        name.c_str(), variant, renderer, moved, (unsigned long long)v.differing, v.maxDiff,
                        (unsigned long long)v.byNeighbourhood, (unsigned long long)v.failing, (unsigned long long)allowed,
                        (unsigned long long)v.edges);
            EXPECT_LE(v.failing, allowed) << name << variant << " " << renderer << ": frames in " << stem << ".*.png";
        }
    }
}

class Gltfpack : public ::testing::Test {};

TEST_F(Gltfpack, BoxTexturedDrawsWithinTheQuantizationBound) {
    if (const std::string why = gltfpackMissing(); !why.empty()) GTEST_SKIP() << why;
    const std::string box = "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf";
    if (!fileExists(box)) GTEST_SKIP() << box << " is absent (Debian's assimp-testmodels)";
    checkPacked("BoxTextured", box);
}

TEST_F(Gltfpack, CesiumMilkTruckDrawsWithinTheQuantizationBound) {
    if (const std::string why = gltfpackMissing(); !why.empty()) GTEST_SKIP() << why;
    const std::string truck = sharedScene("cesium-milk-truck/CesiumMilkTruck.gltf");
    if (truck.empty()) GTEST_SKIP() << "shared scene cesium-milk-truck is absent";
    checkPacked("CesiumMilkTruck", truck);
}

} // namespace test_gltfpack_cpp
