// GL test fixture implementation.
#include "gl_test.h"

#include "breach/assets/lights_json.h"
#include "breach/assets/synthetic.h"
#include "breach/package/condition_geometry.h"
#include "breach/assets/scene_source.h"
#include "breach/gl/debug.h"
#include "breach/render/frame_loop.h"
#include "breach/render/make_renderer.h"
#include "breach/render/target.h"
#include "breach/scene/world.h"


#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

namespace breach::test {

namespace {
std::unique_ptr<context::HeadlessContext> g_context;
std::string g_contextError;

bool exists(const std::string& p) {
    struct stat st{};
    return stat(p.c_str(), &st) == 0;
}
} // namespace

context::Backend testBackend() {
    const char* b = std::getenv("BREACH_TEST_BACKEND");
    context::Backend out = context::Backend::OSMesa;
    if (b && *b) context::parseBackend(b, out);
    return out;
}

void GlTest::SetUp() {
    if (!g_context && g_contextError.empty()) {
        g_context = context::createHeadlessContext(backend(), true, g_contextError);
        if (g_context) {
            gl::installDebugOutput([](const gl::DebugMessage& m) {
                if (m.isError) ADD_FAILURE() << "GL error: " << m.text;
            });
        }
    }
    ASSERT_TRUE(g_context) << "no " << context::backendName(backend()) << " context: " << g_contextError;
    errorsAtStart_ = gl::debugErrorCount();
}

void GlTest::TearDown() {
    if (g_context) {
        EXPECT_EQ(gl::debugErrorCount(), errorsAtStart_) << "last GL error: " << gl::lastDebugError();
    }
}

std::string rendererParamName(const ::testing::TestParamInfo<const char*>& info) {
    std::string n = info.param;
    for (char& c : n)
        if (c == '-') c = '_';
    return n;
}

Scene everyBucketScene(uint32_t objects, uint32_t seed, uint32_t lodLevels) {
    SyntheticParams p;
    p.objects = objects;
    p.meshes = 10;
    p.seed = seed;
    Scene s = makeSyntheticScene(p);
    assignEveryPipelineBucket(s);
    if (lodLevels > 0) {
        LodOptions lods;
        lods.levels = lodLevels;
        buildLods(s, lods);
    }
    return s;
}

void assignEveryPipelineBucket(Scene& s) {
    for (size_t m = 0; m < s.materials.size(); ++m) {
        Material& mat = s.materials[m];
        if (m % 4 == 1) mat.doubleSided = true;
        if (m % 4 == 2) {
            mat.alphaMode = AlphaMode::Blend;
            mat.baseColor.a = 0.45f;
            mat.doubleSided = m % 8 == 2;
        }
        if (m % 4 == 3) {
            mat.alphaMode = AlphaMode::Mask;
            mat.baseColor.a = m % 8 == 3 ? 0.2f : 0.9f;
            mat.alphaCutoff = 0.5f;
        }
    }
}

Scene loadOrFail(const std::string& spec, const std::string& lights) {
    Scene s;
    ImportResult r = loadScene(spec, s);
    EXPECT_TRUE(r.ok) << r.error;
    if (r.ok && !lights.empty()) {
        ImportResult l = addLightsFile(lights, s);
        EXPECT_TRUE(l.ok) << l.error;
    }
    return s;
}

RenderResult render(const Scene& scene, const RenderRequest& req) {
    RenderResult out;
    std::string why;
    View view;
    if (!makeViewFromArgument(req.camera, scene, req.width, req.height, view, why)) {
        ADD_FAILURE() << "camera: " << why;
        return out;
    }
    auto renderer = makeRenderer(req.renderer, why);
    if (!renderer) {
        ADD_FAILURE() << why;
        return out;
    }
    RenderTarget target;
    if (!target.create(req.width, req.height, why)) {
        ADD_FAILURE() << why;
        return out;
    }
    World world(scene);
    if (!renderer->init(world, req.options, why)) {
        ADD_FAILURE() << "init: " << why;
        return out;
    }
    ViewGpu mainView("main", req.debug);
    mainView.setView(view);
    FrameLoop loop(*renderer);
    FrameReport report;
    for (uint32_t f = 0; f < req.frames; ++f) {
        if (req.animate) world.animate(double(f) / 60.0);
        if (req.beforeFrame) req.beforeFrame(world, f);
        report.add(loop.render(world, f, {{&mainView, target.passTarget()}}));
    }
    out.image = target.readColor();
    EXPECT_EQ(loop.collect(report, {&mainView}, true), 0u) << "draw commands overflowed";
    out.counters = report.frames().back().counters;
    out.times = report.frames().back().cpu;
    if (auto v = report.frames().back().views.find("main"); v != report.frames().back().views.end()) out.main = v->second;
    if (req.inspect) req.inspect(*renderer, mainView);
    return out;
}

std::string assimpModel(const std::string& relative) {
    std::string p = "/usr/share/assimp/models/glTF2/" + relative;
    return exists(p) ? p : std::string();
}

namespace {
std::string syntheticSpec(const std::string& spec) { return spec; }
// Small generated scenes kept in the repository (tests/scenes/make_scenes.py).
std::string repoScene(const std::string& relative) {
    std::string p = std::string(BREACH_SOURCE_DIR) + "/tests/scenes/" + relative;
    return exists(p) ? p : std::string();
}
// Hand-made scenes shipped with the project (assets/scenes/).
std::string assetScene(const std::string& relative) {
    std::string p = std::string(BREACH_SOURCE_DIR) + "/assets/scenes/" + relative;
    return exists(p) ? p : std::string();
}
} // namespace

const std::vector<TestScene>& testScenes() {
    static const std::vector<TestScene> scenes = {
        {"synthetic-2000x10", syntheticSpec, "synthetic:objects=2000,meshes=10,seed=1", "gltf", true},
        {"synthetic-20-lights", syntheticSpec, "synthetic:objects=2000,meshes=10,seed=1,lights=20", "gltf", true},
        {"box-textured", assimpModel, "BoxTextured-glTF/BoxTextured.gltf", "eye=1.6,1.3,2.2,target=0,0,0", true},
        {"2cylinder-engine", assimpModel, "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto", true},
        {"cesium-milk-truck", sharedScene, "cesium-milk-truck/CesiumMilkTruck.gltf", "eye=4,2.2,6,target=0,1,0", true},
        {"sponza-atrium", sharedScene, "dabrovic-sponza/sponza.gltf", "eye=-12,3,0,target=10,5,0,yfov=60", true},
        {"sponza-20-lights", sharedScene, "dabrovic-sponza/sponza.gltf", "eye=-12,3,0,target=10,5,0,yfov=60", true,
         "dabrovic-sponza.json"},
        {"shadow-box", assetScene, "shadow-box.gltf", "gltf", true, "shadow-box.json"},
        {"fog-culling", sharedScene, "fog-culling/fog_culling.gltf", "eye=-20,12,120,target=20,0,0,yfov=60", true},
        {"reciprocating-saw", sharedScene, "reciprocating-saw/ReciprocatingSaw.gltf", "auto", true},
        {"dungeon", sharedScene, "dungeon/level-dungeon.gltf", "auto", false},
        {"tiled-uvs", repoScene, "tiled_uvs.gltf", "eye=0,1.6,0,target=-3,1.0,-30,yfov=60", false},
        {"mixed-uvs", repoScene, "mixed_uvs.gltf", "eye=6,5,9,target=0,0.5,0,yfov=50", false},
        {"texture-transform", assimpModel, "textureTransform/TextureTransformTest.gltf", "auto", false},
    };
    return scenes;
}

std::vector<TestScene> goldenScenes() {
    std::vector<TestScene> out;
    for (const TestScene& s : testScenes())
        if (s.golden) out.push_back(s);
    return out;
}

std::string testSceneLights(const TestScene& s) {
    return s.lights ? std::string(BREACH_SOURCE_DIR) + "/assets/lights/" + s.lights : std::string();
}

std::string testSceneParamName(const TestScene& s) {
    std::string n = s.name;
    for (char& ch : n)
        if (!std::isalnum((unsigned char)ch)) ch = '_';
    return n;
}

void PrintTo(const TestScene& s, std::ostream* os) { *os << s.name; }

ImageDiff diffImages(const Image& a, const Image& b) {
    ImageDiff d;
    std::string why;
    EXPECT_TRUE(compareImages(a, b, d, nullptr, why)) << why;
    return d;
}

void expectWithin(const ImageDiff& d, PixelBound bound, const std::string& what) {
    EXPECT_TRUE(bound.holds(d)) << what << ": " << d.pixelsOver(bound.threshold) << " pixels differ by more than "
                                << bound.threshold << " (at most " << bound.maxPixels << " may); max_diff " << d.maxDiff
                                << ", rmse " << d.rmse;
}

uint64_t contentPixels(const Image& img) {
    // The clear colour as the sRGB framebuffer stores it: read it from the frame's corner would assume content
    // is absent there, so count pixels that differ from the most frequent colour instead.
    std::map<uint32_t, uint64_t> counts;
    for (size_t i = 0; i + 3 < img.rgba.size(); i += 4)
        ++counts[uint32_t(img.rgba[i]) | uint32_t(img.rgba[i + 1]) << 8 | uint32_t(img.rgba[i + 2]) << 16];
    uint64_t most = 0;
    for (auto& [c, n] : counts) most = std::max(most, n);
    return uint64_t(img.width) * img.height - most;
}

void expectMatchesGolden(const std::string& name, const Image& actual, double maxRmse, PixelBound bound) {
    ASSERT_GT(actual.width, 0u);
    std::string golden = std::string(BREACH_SOURCE_DIR) + "/tests/golden/" + name + ".png";
    std::string outDir = std::string(BREACH_BINARY_DIR) + "/golden-out";
    std::filesystem::create_directories(outDir);
    std::string why;
    const char* approve = std::getenv("BREACH_APPROVE_GOLDENS");
    if (approve && std::string(approve) == "1") {
        ASSERT_TRUE(writePng(golden, actual, why)) << why;
        std::printf("approved golden %s\n", golden.c_str());
        return;
    }
    std::string actualPath = outDir + "/" + name + ".actual.png", diffPath = outDir + "/" + name + ".diff.png";
    Image expected;
    if (!readPng(golden, expected, why)) {
        writePng(actualPath, actual, why);
        FAIL() << "no golden " << golden << " (actual frame written to " << actualPath
               << "; look at it, then approve with scripts/approve-goldens)";
    }
    ImageDiff d;
    Image diff;
    ASSERT_TRUE(compareImages(expected, actual, d, &diff, why)) << why;
    if (d.rmse > maxRmse || !bound.holds(d)) {
        writePng(actualPath, actual, why);
        writePng(diffPath, diff, why);
        ADD_FAILURE() << name << ": rmse " << d.rmse << " (at most " << maxRmse << "), " << d.pixelsOver(bound.threshold)
                      << " pixels differ by more than " << bound.threshold << " (at most " << bound.maxPixels
                      << "); psnr " << d.psnr << ", max_diff " << d.maxDiff << ", " << d.differingPixels
                      << " pixels differ; wrote " << actualPath << " and " << diffPath;
    }
    std::printf("golden %s: %llu pixels differ, %llu by more than %d; rmse %.4f\n", name.c_str(),
                (unsigned long long)d.differingPixels, (unsigned long long)d.pixelsOver(bound.threshold),
                bound.threshold, d.rmse);
}

} // namespace breach::test
