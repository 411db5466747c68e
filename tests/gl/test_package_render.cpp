// The .breach package renders as the glTF it came from, bit for bit: glTF -> render equals glTF -> package ->
// loadScene -> render, through the direct and the GPU-driven renderer, and so does the package of the conditioned
// scene (meshoptimizer orders, identical meshes merged, two LOD levels: package/condition_geometry.h, the mesh pool's
// words stored: vertex/vertex_format.h encodePoolVertices); and breach-condition +
// breach-headless --scene x.breach writes the same PNG as breach-headless on the glTF.
#include "gl_test.h"
#include "cli_run.h"

#include "breach/assets/scene_source.h"
#include "breach/package/condition_geometry.h"
#include "breach/package/package.h"
#include "breach/vertex/vertex_format.h"

#include <nlohmann/json.hpp>

using namespace breach;
using namespace breach::test;

namespace {

struct PackageCase {
    const char* name;
    std::string (*locate)(const std::string&); // "" when absent; called by the test, not when the list is made
    const char* path;
    const char* camera;
    const char* lights; // under assets/lights/, or none
};

std::string repoFile(const std::string& relative) { return std::string(BREACH_SOURCE_DIR) + "/" + relative; }

std::vector<PackageCase> packageCases() {
    return {
        {"shadow_box", repoFile, "assets/scenes/shadow-box.gltf", "gltf", "shadow-box.json"},
        {"box_textured", assimpModel, "BoxTextured-glTF/BoxTextured.gltf", "eye=1.6,1.3,2.2,target=0,0,0", nullptr},
        {"2cylinder_engine", assimpModel, "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto", nullptr},
        // KHR_texture_transform on every cell: the package carries each material's transforms.
        {"texture_transform", assimpModel, "textureTransform/TextureTransformTest.gltf", "auto", nullptr},
        // The largest test scene (38 MB, 20 textures with their mip chains) and one whose meshes merge (57 -> 45).
        {"dungeon", sharedScene, "dungeon/level-dungeon.gltf", "auto", nullptr},
    };
}

void PrintTo(const PackageCase& c, std::ostream* os) { *os << c.name; }

class PackageRender : public GlTest, public ::testing::WithParamInterface<PackageCase> {};

} // namespace

TEST_P(PackageRender, PackageDrawsTheGltfsPixels) {
    const PackageCase& c = GetParam();
    const std::string path = c.locate(c.path);
    if (path.empty()) GTEST_SKIP() << c.path << " is not on this machine (assimp-testmodels or ../shared/scenes)";
    const Scene gltf = loadOrFail(path, c.lights ? std::string(BREACH_SOURCE_DIR) + "/assets/lights/" + c.lights : "");
    ASSERT_FALSE(gltf.objects.empty());
    const std::string pkg = tempDir() + "/" + c.name + ".breach";
    std::string why;
    ASSERT_TRUE(writePackage(gltf, pkg, why)) << why;
    const Scene packaged = loadOrFail(pkg);
    EXPECT_EQ(packaged.source, pkg);
    Scene conditionedScene = gltf;
    const GeometryStats g = conditionGeometry(conditionedScene);
    LodOptions lods;
    lods.levels = 2; // stored and loaded; drawn at level 0 here (LOD off), so the pixels stay the glTF's
    buildLods(conditionedScene, lods);
    encodePoolVertices(conditionedScene, VertexFormat::Float32); // what breach-condition stores: uploaded unconverted
    const std::string conditionedPkg = tempDir() + "/" + c.name + "-conditioned.breach";
    ASSERT_TRUE(writePackage(conditionedScene, conditionedPkg, why)) << why;
    const Scene conditioned = loadOrFail(conditionedPkg);
    for (const char* renderer : {"direct", "indirect"}) {
        SCOPED_TRACE(renderer);
        RenderRequest req;
        req.renderer = renderer;
        req.camera = c.camera;
        req.options.lodErrorPx = 0.0f; // level 0: the chains are stored and loaded (tests/gl/test_lod.cpp draws them)
        const RenderResult a = render(gltf, req), b = render(packaged, req), o = render(conditioned, req);
        ASSERT_GT(a.image.width, 0u);
        ASSERT_GT(contentPixels(a.image), 100u) << "the frame shows the scene";
        EXPECT_EQ(a.image.width, b.image.width);
        EXPECT_TRUE(a.image.rgba == b.image.rgba) << "glTF and package frames differ";
        EXPECT_EQ(a.counters.drawCalls, b.counters.drawCalls);
        EXPECT_EQ(a.counters.triangles, b.counters.triangles);
        // Reordered triangles draw the same pixels unless two triangles of one mesh tie in depth at a pixel.
        ImageDiff d;
        ASSERT_TRUE(compareImages(a.image, o.image, d, nullptr, why)) << why;
        EXPECT_EQ(d.differingPixels, 0u) << "conditioned package: " << d.differingPixels << " pixels differ, by up to "
                                         << d.maxDiff << " (meshes " << g.meshesIn << " -> " << g.meshesOut << ")";
        EXPECT_EQ(a.counters.triangles, o.counters.triangles);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, PackageRender, ::testing::ValuesIn(packageCases()),
                         [](const ::testing::TestParamInfo<PackageCase>& i) { return std::string(i.param.name); });

// As a user runs it: breach-condition, then breach-headless on the package and on the glTF: exit 0, the same PNG.
TEST(PackageCli, HeadlessRendersAConditionedPackageAsTheGltf) {
    const std::string gltf = std::string(BREACH_SOURCE_DIR) + "/assets/scenes/shadow-box.gltf";
    const std::string pkg = tempDir() + "/shadow-box.breach", a = tempDir() + "/gltf.png", b = tempDir() + "/package.png";
    CliRun cond = run(std::string(BREACH_CONDITION_EXE) + " '" + gltf + "' -o " + pkg);
    ASSERT_EQ(cond.code, 0) << cond.err;
    EXPECT_NE(cond.out.find("triangles"), std::string::npos) << cond.out;
    const std::string headless = std::string(BREACH_HEADLESS_EXE) + " --backend " + context::backendName(testBackend()) +
                                 " --camera gltf --size 240x160 --quiet";
    for (const char* renderer : {"direct", "indirect"}) {
        SCOPED_TRACE(renderer);
        CliRun ra = run(headless + " --renderer " + renderer + " --scene '" + gltf + "' --out " + a);
        CliRun rb = run(headless + " --renderer " + renderer + " --scene " + pkg + " --out " + b);
        ASSERT_EQ(ra.code, 0) << ra.err;
        ASSERT_EQ(rb.code, 0) << rb.err;
        Image ia, ib;
        std::string why;
        ASSERT_TRUE(readPng(a, ia, why)) << why;
        ASSERT_TRUE(readPng(b, ib, why)) << why;
        EXPECT_TRUE(ia.rgba == ib.rgba) << "the package's frame differs from the glTF's";
        EXPECT_EQ(slurp(a), slurp(b)) << "the PNG files differ";
    }
    // The report says how the GPU-driven renderer stored the meshes: the package's float32 words as they are, the
    // glTF's encoded; a run in the other format encodes the package's floats and warns that it did.
    Scene packaged;
    ASSERT_TRUE(loadScene(pkg, packaged).ok);
    const uint64_t meshes = packaged.meshes.size();
    const std::string report = tempDir() + "/pool.json";
    auto pool = [&](const std::string& scene, const std::string& args, std::string& err) {
        CliRun r = run(headless + " --renderer indirect --scene '" + scene + "' --out " + a + " --report " + report + " " + args);
        EXPECT_EQ(r.code, 0) << r.err;
        err = r.err;
        const nlohmann::json j = nlohmann::json::parse(slurp(report));
        return std::make_pair(j["startup"]["pool_meshes_stored"].get<uint64_t>(), j["startup"]["pool_meshes_converted"].get<uint64_t>());
    };
    std::string err;
    EXPECT_EQ(pool(pkg, "", err), std::make_pair(meshes, uint64_t(0)));
    EXPECT_EQ(err.find("pool words"), std::string::npos) << err;
    EXPECT_EQ(pool(gltf, "", err).first, 0u);
    EXPECT_EQ(pool(pkg, "--vertex-format packed", err), std::make_pair(uint64_t(0), meshes));
    EXPECT_NE(err.find("warning: " + pkg + ": " + std::to_string(meshes) + " meshes carry pool words in another vertex format"),
              std::string::npos) << err;
    // A damaged package: exit 2, one line naming the file and the section.
    const std::string bad = tempDir() + "/bad.breach";
    { std::FILE* f = std::fopen(bad.c_str(), "wb"); std::fputs("BREACHPK", f); std::fclose(f); }
    CliRun rc = run(headless + " --scene " + bad + " --out " + a + ".never.png");
    EXPECT_EQ(rc.code, 2);
    EXPECT_EQ(rc.err, "error: " + bad + ": file: 8 bytes, shorter than the 24-byte header\n");
    EXPECT_FALSE(fileExists(a + ".never.png"));
}
