// LOD selection in the GPU cull (issue #12, render/gpu_cull.h): the level the cull pass gives each object against an
// independent double-precision reference (never coarser than the exact bound allows, and the same level wherever
// the object is not within a hair of a threshold), off (0 px) = level 0 = the pixels of the scene without chains,
// the drawn triangles falling as the threshold grows, and the image error per threshold on scenes with chains.
#include "gl_test.h"
#include "cli_run.h"

#include "breach/package/condition_geometry.h"
#include "breach/render/indirect_renderer.h"
#include "breach/render/view.h"

#include <cmath>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

using namespace breach;
using namespace breach::test;

namespace {

Scene withChains(Scene s, uint32_t levels = 4) {
    LodOptions o;
    o.levels = levels;
    buildLods(s, o);
    return s;
}

Scene syntheticWithChains() { return withChains(loadOrFail("synthetic:objects=1500,meshes=10,seed=7")); }

// The exact largest singular value of the world matrix's 3x3 (power iteration on L^T L, in double).
double largestSingularValue(const glm::dmat4& world) {
    const glm::dmat3 l(world);
    const glm::dmat3 a = glm::transpose(l) * l;
    glm::dvec3 v(1.0, 0.7, 0.3);
    double lambda = 0.0;
    for (int i = 0; i < 200; ++i) {
        const glm::dvec3 w = a * v;
        const double n = glm::length(w);
        if (n == 0.0) return 0.0;
        lambda = n;
        v = w / n;
    }
    return std::sqrt(lambda);
}

struct ReferenceLevel {
    uint32_t level = 0;
    bool nearThreshold = false; // some level's projected error is within 1e-3 (relative) of the bound
};

// The coarsest level whose object-space error, times the exact stretch of the transform, projected at the nearest
// point of the world bounding sphere, is <= errorPx pixels of view: what the GPU approximates from above.
ReferenceLevel referenceLevel(const View& view, const Mesh& mesh, const glm::dmat4& world, double errorPx) {
    ReferenceLevel r;
    if (mesh.lods.empty() || errorPx <= 0.0) return r;
    const double s = largestSingularValue(world);
    const glm::dvec3 c = glm::dvec3(world * glm::dvec4(glm::dvec3(mesh.sphere.center), 1.0)) - view.eye;
    const double nearest = glm::length(c) - double(mesh.sphere.radius) * s;
    if (nearest <= double(view.znear) || nearest <= 0.0) return r;
    const double pixelsPerUnit = 0.5 * double(view.height) * view.projection[1][1] / nearest;
    for (size_t k = 0; k < mesh.lods.size(); ++k) {
        const double px = double(mesh.lods[k].error) * s * pixelsPerUnit;
        if (std::fabs(px - errorPx) <= 1e-3 * errorPx) r.nearThreshold = true;
        if (!(px <= errorPx)) break;
        r.level = uint32_t(k + 1);
    }
    return r;
}

// The level a draw command draws: 0 when it is the mesh's level 0, else the chain level whose index count it has.
uint32_t commandLevel(const gpu::DrawCommand& c, const Mesh& mesh) {
    if (c.count == mesh.indices.size()) return 0;
    for (size_t k = 0; k < mesh.lods.size(); ++k)
        if (c.count == mesh.lods[k].indices.size()) return uint32_t(k + 1);
    return 0xFFFFFFFFu;
}

RenderRequest indirect(float lodErrorPx, const std::string& camera) {
    RenderRequest r;
    r.renderer = "indirect";
    r.options.lodErrorPx = lodErrorPx;
    r.camera = camera;
    r.width = 480;
    r.height = 270;
    return r;
}

} // namespace

class Lod : public GlTest {};

// The camera looks along the slab, so objects from a few units to a few hundred units away take every level.
TEST_F(Lod, GpuPicksTheLevelsOfTheDoubleReference) {
    const Scene s = syntheticWithChains();
    size_t withChain = 0;
    for (const Mesh& m : s.meshes) withChain += !m.lods.empty();
    ASSERT_GE(withChain, 5u) << "the synthetic meshes are dense enough for chains";
    const std::string camera = "eye=-5,3,-5,target=60,0,60,yfov=50";
    for (DrawPath path : {DrawPath::Mdic, DrawPath::Mdi}) {
        for (float px : {0.5f, 1.0f, 4.0f}) {
            SCOPED_TRACE(std::string(path == DrawPath::Mdic ? "mdic" : "mdi") + " at " + std::to_string(px) + " px");
            RenderRequest r = indirect(px, camera);
            r.options.path = path;
            View view;
            std::string why;
            ASSERT_TRUE(makeViewFromArgument(camera, s, r.width, r.height, view, why)) << why;
            IndirectRenderer::CommandDump dump;
            r.inspect = [&](Renderer& rr, ViewGpu& v) { dump = static_cast<IndirectRenderer&>(rr).dumpCommands(v); };
            const RenderResult res = render(s, r);
            std::map<uint32_t, uint64_t> levels;
            uint64_t drawn = 0, same = 0, triangles = 0;
            for (const gpu::DrawCommand& c : dump.commands) {
                if (c.instanceCount == 0) continue;
                ++drawn;
                const Object& o = s.objects[c.baseInstance];
                const Mesh& m = s.meshes[o.mesh];
                const uint32_t gpuLevel = commandLevel(c, m);
                ASSERT_NE(gpuLevel, 0xFFFFFFFFu) << "object " << c.baseInstance << ": a count of no level";
                triangles += c.count / 3;
                ++levels[gpuLevel];
                const ReferenceLevel ref = referenceLevel(view, m, o.world, double(px));
                // Conservative: the GPU's stretch and distance bound the exact ones from the safe side.
                EXPECT_LE(gpuLevel, ref.level) << "object " << c.baseInstance << " is drawn coarser than its bound allows";
                if (!ref.nearThreshold) {
                    EXPECT_EQ(gpuLevel, ref.level) << "object " << c.baseInstance;
                    same += gpuLevel == ref.level;
                }
            }
            EXPECT_EQ(res.counters.triangles, triangles) << "the cull's triangle count is the drawn levels'";
            EXPECT_GT(drawn, 100u);
            EXPECT_GE(levels.size(), 3u) << "the view spans several levels";
            std::printf("lod %.1f px: %llu drawn, %llu as the reference; per level:", double(px), (unsigned long long)drawn,
                        (unsigned long long)same);
            for (auto [l, n] : levels) std::printf(" %u:%llu", l, (unsigned long long)n);
            std::printf("\n");
        }
    }
}

// 0 px: every object draws level 0, and the frame is the frame of the same scene without chains, bit for bit; the
// triangles drawn then fall as the threshold grows.
TEST_F(Lod, OffIsLevelZeroAndTrianglesFallWithTheThreshold) {
    const Scene s = syntheticWithChains();
    Scene plain = s;
    for (Mesh& m : plain.meshes) m.lods.clear();
    const std::string camera = "eye=-5,3,-5,target=60,0,60,yfov=50";
    const RenderResult without = render(plain, indirect(1.0f, camera));
    const RenderResult off = render(s, indirect(0.0f, camera));
    ASSERT_GT(contentPixels(without.image), 1000u);
    EXPECT_TRUE(off.image.rgba == without.image.rgba) << "LOD off draws the pixels of the scene without chains";
    EXPECT_EQ(off.counters.triangles, without.counters.triangles);
    uint64_t previous = off.counters.triangles;
    for (float px : {0.5f, 1.0f, 2.0f, 4.0f}) {
        const RenderResult on = render(s, indirect(px, camera));
        EXPECT_LE(on.counters.triangles, previous) << px << " px";
        EXPECT_EQ(on.counters.visible, off.counters.visible) << "LOD changes what is drawn, not what is visible";
        previous = on.counters.triangles;
    }
    EXPECT_LT(previous * 2, off.counters.triangles) << "4 px draws less than half the triangles of level 0";
}

// The image error LOD costs, per threshold, against LOD off on scenes with chains (the synthetic slab and, where it
// is on the machine, 2CylinderEngine), with its bound at 1 px. A level's stored
// error counts the measured distance between the surfaces and the normals' deviation as a length
// (package/lod_deviation.h), so what remains is mostly silhouette pixels that flip where an edge moves by up to the
// threshold. Measured at 1 px on llvmpipe: 38.0-85.3 dB, 0-0.37 % of the content pixels over 16; the bound keeps a
// margin for other rasterisers: at least 35 dB, at most 1 % of the content pixels differing by more than 16.
TEST_F(Lod, ImageErrorPerThresholdWithinItsBoundAtOnePixel) {
    struct Case {
        std::string name, spec, camera;
    };
    // (The reciprocating saw is in breach-bench's LOD sweep: measuring its chains costs this test's sanitized CI
    // build more than the rest of it.)
    std::vector<Case> cases = {{"synthetic", "", "eye=-5,3,-5,target=60,0,60,yfov=50"}};
    const std::string engine = assimpModel("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    if (!engine.empty()) cases.push_back({"2cylinder-engine", engine, "auto"});
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const Scene s = c.spec.empty() ? syntheticWithChains() : withChains(loadOrFail(c.spec));
        const RenderResult off = render(s, indirect(0.0f, c.camera));
        const uint64_t content = contentPixels(off.image);
        ASSERT_GT(content, 1000u);
        for (float px : {0.5f, 1.0f, 2.0f, 4.0f}) {
            const RenderResult on = render(s, indirect(px, c.camera));
            ImageDiff d;
            std::string why;
            ASSERT_TRUE(compareImages(off.image, on.image, d, nullptr, why)) << why;
            std::printf("lod %s %.1f px: triangles %llu -> %llu, psnr %.2f dB, %llu of %llu content pixels differ (%llu by > 16)\n",
                        c.name.c_str(), double(px), (unsigned long long)off.counters.triangles,
                        (unsigned long long)on.counters.triangles, d.psnr, (unsigned long long)d.differingPixels,
                        (unsigned long long)content, (unsigned long long)d.pixelsOver(16));
            if (px == 1.0f) {
                EXPECT_GE(d.psnr, 35.0) << "1 px";
                EXPECT_LE(d.pixelsOver(16) * 100, content) << "1 px";
            }
        }
    }
}

// As a user runs it: a package conditioned with --simplify-lods, breach-headless --lod-error-px: fewer triangles at
// 4 px than at 0, the bound in the report's run section; and breach-headless --simplify-lods building the same
// chains at load.
TEST(LodCli, HeadlessDrawsFewerTrianglesWithAHigherBound) {
    const std::string pkg = tempDir() + "/lods.breach";
    CliRun cond = run(std::string(BREACH_CONDITION_EXE) + " synthetic:objects=400,meshes=6,seed=2 -o " + pkg +
                      " --simplify-lods 3 --quiet");
    ASSERT_EQ(cond.code, 0) << cond.err;
    auto triangles = [&](const char* px) {
        const std::string report = tempDir() + "/lod-" + px + ".json";
        CliRun r = run(std::string(BREACH_HEADLESS_EXE) + " --backend " + context::backendName(testBackend()) +
                       " --scene " + pkg + " --renderer indirect --size 160x90 --camera eye=-5,3,-5,target=60,0,60" +
                       " --lod-error-px " + px + " --report " + report + " --quiet");
        EXPECT_EQ(r.code, 0) << r.err;
        const nlohmann::json j = nlohmann::json::parse(slurp(report));
        EXPECT_DOUBLE_EQ(j["run"]["lod_error_px"].get<double>(), std::atof(px));
        return j["frames"][0]["triangles"].get<uint64_t>();
    };
    const uint64_t off = triangles("0"), coarse = triangles("4");
    EXPECT_GT(off, 0u);
    EXPECT_LT(coarse, off);

    // Chains built at load (--simplify-lods N), for a scene that has none: fewer triangles, the time in startup.
    const std::string headless = std::string(BREACH_HEADLESS_EXE) + " --backend " + context::backendName(testBackend()) +
                                 " --scene synthetic:objects=400,meshes=6,seed=2 --renderer indirect --size 160x90" +
                                 " --camera eye=-5,3,-5,target=60,0,60 --quiet";
    auto atLoad = [&](const std::string& args) {
        const std::string report = tempDir() + "/lod-load.json";
        CliRun r = run(headless + " " + args + " --report " + report);
        EXPECT_EQ(r.code, 0) << r.err;
        return nlohmann::json::parse(slurp(report));
    };
    const nlohmann::json plain = atLoad("--lod-error-px 4"), built = atLoad("--lod-error-px 4 --simplify-lods 3");
    EXPECT_EQ(plain["frames"][0]["triangles"].get<uint64_t>(), off) << "a generated scene has no chains of its own";
    // Not the package's count: breach-condition orders the meshes (meshoptimizer) before it simplifies them.
    EXPECT_LT(built["frames"][0]["triangles"].get<uint64_t>(), off);
    EXPECT_EQ(plain["startup"]["lods_ms"].get<double>(), 0.0);
    EXPECT_GT(built["startup"]["lods_ms"].get<double>(), 0.0);
    CliRun bad = run(headless + " --simplify-lods 0");
    EXPECT_EQ(bad.code, 2);
    EXPECT_EQ(bad.err, "error: --simplify-lods: expected a level count 1..16, got '0'\n");
}
