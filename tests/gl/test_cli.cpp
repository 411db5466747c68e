// breach-headless and breach-compare as a user runs them: exit codes, one-line errors, files written or not.
#include "gl_test.h"
#include "cli_run.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace breach;
using namespace breach::test;

namespace {
std::string headless() {
    return std::string(BREACH_HEADLESS_EXE) + " --backend " + context::backendName(testBackend());
}
std::string compare() { return BREACH_COMPARE_EXE; }

size_t lineCount(const std::string& s) {
    size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

// No GL context of the test process is needed; the fixture is used only for the backend choice.
class Cli : public ::testing::Test {};
} // namespace

TEST_F(Cli, RendersAndWritesPngAndReport) {
    std::string png = tempDir() + "/frame.png", json = tempDir() + "/report.json";
    CliRun r = run(headless() + " --scene synthetic:objects=200,meshes=5 --renderer direct --size 160x120 --frames 3 --out " +
                   png + " --report " + json);
    ASSERT_EQ(r.code, 0) << r.err;
    Image img;
    std::string why;
    ASSERT_TRUE(readPng(png, img, why)) << why;
    EXPECT_EQ(img.width, 160u);
    EXPECT_EQ(img.height, 120u);
    auto j = nlohmann::json::parse(slurp(json));
    ASSERT_EQ(j["frames"].size(), 3u);
    for (const char* f : {"package", "upload", "cull", "submit", "cpu_total"}) {
        EXPECT_TRUE(j["frames"][0]["cpu_ms"].contains(f)) << f;
        EXPECT_TRUE(j["summary"]["cpu_ms"][f].contains("p99")) << f;
    }
    for (const char* f : {"gl_calls", "draw_calls", "objects", "visible", "triangles"})
        EXPECT_TRUE(j["frames"][2].contains(f)) << f;
    EXPECT_EQ(j["frames"][0]["objects"], 200);
    EXPECT_EQ(j["run"]["renderer"], "direct");
    EXPECT_NE(r.out.find("cpu cpu_total"), std::string::npos) << r.out;
}

// The defaults are the viewer's (common/defaults.h): the indirect renderer, through the scene's own camera, or framing
// a scene that has none; the same file opens on the same view in both programs.
TEST_F(Cli, DefaultsAreTheIndirectRendererAndTheScenesCamera) {
    const std::string png = tempDir() + "/default.png", ref = tempDir() + "/explicit.png", json = tempDir() + "/default.json";
    const std::string scene = " --scene synthetic:objects=200,meshes=5 --size 160x120 --quiet";
    CliRun r = run(headless() + scene + " --out " + png + " --report " + json);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(json))["run"]["renderer"], "indirect");
    CliRun e = run(headless() + scene + " --renderer indirect --camera gltf --out " + ref);
    ASSERT_EQ(e.code, 0) << e.err;
    EXPECT_EQ(slurp(png), slurp(ref)) << "the default camera is not the scene's own";
    // No camera in the file: framed, as --camera auto frames it (--camera gltf given is an error: see above).
    const std::string bare = " --scene " BREACH_SOURCE_DIR "/tests/corpus/missing_normals.gltf --size 64x48 --quiet";
    CliRun b = run(headless() + bare + " --out " + png);
    ASSERT_EQ(b.code, 0) << b.err;
    CliRun a = run(headless() + bare + " --camera auto --out " + ref);
    ASSERT_EQ(a.code, 0) << a.err;
    EXPECT_EQ(slurp(png), slurp(ref));
}

// The report's startup section (README, "frame report"): every stage, none negative, the first frame's pixels
// took time, and the disjoint stages fit in the total measured around them; the text report has its line.
TEST_F(Cli, ReportHasStartupStagesWithinTotal) {
    const std::string json = tempDir() + "/startup.json";
    CliRun r = run(headless() + " --scene synthetic:objects=20,meshes=2 --size 64x36 --frames 2 --lights " +
                   BREACH_SOURCE_DIR "/assets/lights/shadow-box.json --report " + json);
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(slurp(json));
    ASSERT_TRUE(j.contains("startup")) << j.dump();
    const nlohmann::json& s = j["startup"];
    double stages = 0;
    for (const char* k : {"open_ms", "lights_ms", "lods_ms", "context_ms", "renderer_ms", "first_frame_ms"}) {
        ASSERT_TRUE(s.contains(k) && s[k].is_number()) << k << ": " << s.dump();
        EXPECT_GE(s[k].get<double>(), 0.0) << k;
        stages += s[k].get<double>();
    }
    ASSERT_TRUE(s.contains("total_ms") && s["total_ms"].is_number()) << s.dump();
    EXPECT_EQ(s.size(), 11u) << s.dump();
    // The renderer stage splits into its shader build and the rest; both are parts of it.
    ASSERT_TRUE(s.contains("shaders_ms") && s.contains("upload_ms")) << s.dump();
    EXPECT_GT(s["shaders_ms"].get<double>(), 0.0) << "the renderer builds its programs in init";
    EXPECT_GE(s["upload_ms"].get<double>(), 0.0);
    EXPECT_NEAR(s["shaders_ms"].get<double>() + s["upload_ms"].get<double>(), s["renderer_ms"].get<double>(), 1e-6);
    EXPECT_GT(s["first_frame_ms"].get<double>(), 0.0);
    EXPECT_GT(s["lights_ms"].get<double>(), 0.0); // a lights file was read
    EXPECT_LE(stages, s["total_ms"].get<double>());
    EXPECT_NE(r.out.find("startup ms: open "), std::string::npos) << r.out;
}

TEST_F(Cli, BadArgumentsExitTwoWithOneLine) {
    struct Case {
        const char* args;
        const char* error;
    } cases[] = {
        {"", "error: arguments: --scene is required"},
        {"--scene synthetic:objects=1,meshes=1 --size 0x10", "error: --size: expected WxH with each side 1..16384, got '0x10'"},
        {"--scene synthetic:objects=1,meshes=1 --renderer fancy", "error: --renderer: expected direct, indirect, mdi-cpu, instanced or expand, got 'fancy'"},
        {"--scene synthetic:objects=1,meshes=1 --frames -3", "error: --frames: expected a whole number 1..1000000, got '-3'"},
        {"--scene synthetic:objects=1,meshes=1 --camera eye=1,2,target=0,0,0", "error: --camera: eye and target need three finite numbers each, yfov one"},
        {"--scene " BREACH_SOURCE_DIR "/tests/corpus/missing_normals.gltf --camera gltf", "error: --camera: the scene has no camera"},
        {"--scene synthetic:objects=1,meshes=1 --wat", "error: arguments: unknown argument '--wat'"},
        {"--scene synthetic:objects=1,meshes=1 --renderer direct --cull occlusion", "error: --cull: occlusion culling is a pass of the indirect renderer's GPU cull; direct culls the frustum only"},
        {"--scene synthetic:objects=1,meshes=1 --renderer indirect --lod-error-px -1", "error: --lod-error-px: expected a number of pixels 0..1000, got '-1'"},
        {"--scene synthetic:objects=1,meshes=1 --renderer direct --lod-error-px 1", "error: --lod-error-px: LOD levels are chosen by the GPU cull of the indirect renderer; direct draws level 0"},
        {"--scene synthetic:objects=1", "error: synthetic:objects=1: objects=N and meshes=M are required"},
        {"--scene /nonexistent/x.gltf", "error: /nonexistent/x.gltf: "},
        {"--scene scene.obj", "error: scene.obj: scene: unknown scene type"},
        // Options the chosen renderer cannot honour are refused, never ignored.
        {"--scene synthetic:objects=1,meshes=1 --renderer direct --path mdic", "error: --path: the direct renderer"},
        {"--scene synthetic:objects=1,meshes=1 --renderer direct --path auto", "error: --path: the direct renderer"}, // given, even at its default
        {"--scene synthetic:objects=1,meshes=1 --renderer direct --vertex-format float32", "error: --vertex-format: the direct renderer"},
        {"--scene synthetic:objects=1,meshes=1 --renderer direct --textures arrays", "error: --textures: the direct renderer"},
        {"--scene synthetic:objects=1,meshes=1 --renderer mdi-cpu --path mdic", "error: --path: mdi-cpu writes"},
        {"--scene synthetic:objects=1,meshes=1 --renderer instanced --path mdi", "error: --path: instanced issues"},
        {"--scene synthetic:objects=1,meshes=1 --renderer direct --vertex-fetch pull", "error: --vertex-fetch: the direct renderer"},
        {"--scene synthetic:objects=1,meshes=1 --renderer mdi-cpu --lod-error-px 1", "error: --lod-error-px: LOD levels are chosen by the GPU cull of the indirect renderer; mdi-cpu draws level 0"},
        {"--scene synthetic:objects=1,meshes=1 --renderer indirect --vertex-fetch fast", "error: --vertex-fetch: expected auto, pull or attributes, got 'fast'"},
        {"--scene synthetic:objects=1,meshes=1 --renderer instanced --vertex-fetch attributes", "error: --vertex-fetch: instanced lists"},
        {"--scene synthetic:objects=1,meshes=1 --renderer indirect --vertex-format packed --vertex-fetch attributes", "error: --vertex-fetch: attributes read the float32 pool"},
        {"--scene synthetic:objects=1,meshes=1 --renderer expand", "error: --renderer expand: the scene's lights cast shadows"}, // the synthetic sun casts
        {"--scene synthetic:objects=1,meshes=1 --renderer expand --shadows off --path mdi", "error: --path: expand draws one index stream"},
        {"--scene synthetic:objects=1,meshes=1 --renderer expand --shadows off --vertex-fetch attributes", "error: --vertex-fetch: expand finds"},
        {"--scene synthetic:objects=1,meshes=1 --renderer expand --shadows off --cull occlusion", "error: --cull: occlusion culling is a pass of the indirect renderer's GPU cull; expand culls the frustum only"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args);
        std::string png = tempDir() + "/never.png";
        CliRun r = run(headless() + " " + c.args + " --out " + png);
        EXPECT_EQ(r.code, 2);
        // Exactly one error line (warnings about repairs may come before it), and it says what was expected.
        std::istringstream lines(r.err);
        std::string line, errorLine;
        int errors = 0;
        while (std::getline(lines, line))
            if (line.rfind("error: ", 0) == 0) {
                ++errors;
                errorLine = line;
            }
        EXPECT_EQ(errors, 1) << r.err;
        EXPECT_EQ(errorLine.rfind(c.error, 0), 0u) << r.err;
        EXPECT_FALSE(fileExists(png)) << "a failed run must write nothing";
    }
}

TEST_F(Cli, BrokenFilesExitTwoNamingFileAndObject) {
    std::string corpus = std::string(BREACH_SOURCE_DIR) + "/tests/corpus/";
    struct Case {
        const char* file;
        const char* fragment;
    } cases[] = {
        {"index_past_vertex_count.gltf", "index_past_vertex_count.gltf: meshes[0].primitives[0].indices"},
        {"node_cycle.gltf", "node_cycle.gltf: nodes["},
        {"glb_bin_chunk_past_eof.glb", "glb_bin_chunk_past_eof.glb: "},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        std::string png = tempDir() + "/never.png";
        CliRun r = run(headless() + " --scene " + corpus + c.file + " --out " + png);
        EXPECT_EQ(r.code, 2);
        EXPECT_EQ(lineCount(r.err), 1u) << r.err;
        EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
        EXPECT_NE(r.err.find(c.fragment), std::string::npos) << r.err;
        EXPECT_FALSE(fileExists(png));
    }
}

TEST_F(Cli, CompareReportsMetricsAndThresholds) {
    std::string a = tempDir() + "/a.png", b = tempDir() + "/b.png", d = tempDir() + "/d.png";
    Image ia{4, 4, std::vector<uint8_t>(64, 100)}, ib = ia;
    ib.rgba[0] = 110; // one pixel, one channel, 10 levels
    std::string why;
    ASSERT_TRUE(writePng(a, ia, why) && writePng(b, ib, why)) << why;
    CliRun same = run(compare() + " " + a + " " + a);
    EXPECT_EQ(same.code, 0);
    EXPECT_EQ(same.out, "rmse=0.000000 psnr=inf max_diff=0 differing_pixels=0\n");
    CliRun diff = run(compare() + " " + a + " " + b + " --diff " + d + " --max-rmse 0.5");
    EXPECT_EQ(diff.code, 1) << diff.out << diff.err; // rmse = sqrt(100/48) = 1.44
    EXPECT_NE(diff.out.find("max_diff=10 differing_pixels=1"), std::string::npos) << diff.out;
    EXPECT_TRUE(fileExists(d));
    EXPECT_EQ(run(compare() + " " + a + " " + b + " --min-psnr 40").code, 0);
    EXPECT_EQ(run(compare() + " " + a + " " + b + " --min-psnr 50").code, 1);
    CliRun missing = run(compare() + " " + a + " /nonexistent.png");
    EXPECT_EQ(missing.code, 2);
    EXPECT_EQ(missing.err, "error: /nonexistent.png: not a readable image\n");
    // A PGM named .png (stb_image would parse it; its PNM reader overflows on a long width): refused as not a PNG.
    const std::string pgm = a + ".pgm.png";
    {
        FILE* f = std::fopen(pgm.c_str(), "wb");
        ASSERT_TRUE(f);
        std::fputs(("P5 " + std::string(100, '5') + " 1 255\n").c_str(), f);
        std::fclose(f);
    }
    CliRun notPng = run(compare() + " " + a + " " + pgm);
    EXPECT_EQ(notPng.code, 2);
    EXPECT_EQ(notPng.err, "error: " + pgm + ": not a PNG file\n");
    // Per-pixel bound: at most N pixels may differ by more than T. One pixel by 10: 9:0 fails, 10:0 and 9:1 hold.
    CliRun bound = run(compare() + " " + a + " " + b + " --pixel-bound 9:0");
    EXPECT_EQ(bound.code, 1) << bound.out;
    EXPECT_NE(bound.out.find("pixels_over_9=1"), std::string::npos) << bound.out;
    EXPECT_EQ(run(compare() + " " + a + " " + b + " --pixel-bound 10:0").code, 0);
    EXPECT_EQ(run(compare() + " " + a + " " + b + " --pixel-bound 9:1").code, 0);
    for (const char* bad : {"9", ":1", "9:", "256:0", "-1:0", "x:1", "1:y"}) {
        CliRun r = run(compare() + " " + a + " " + b + " --pixel-bound " + bad);
        EXPECT_EQ(r.code, 2) << bad;
        EXPECT_EQ(lineCount(r.err), 2u) << r.err; // the error line and the usage line
    }
}

TEST_F(Cli, UnusableBackendExitsThree) {
    // An EGL vendor file that names no library leaves EGL without a driver: exit 3, one line.
    CliRun r = run("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json " + std::string(BREACH_HEADLESS_EXE) +
                " --backend egl --scene synthetic:objects=1,meshes=1");
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_EQ(r.err.rfind("error: backend egl: ", 0), 0u) << r.err;
    // WGL is Windows's: here opengl32.dll is not there to load, which the one line says (tests/windows runs it).
    r = run(std::string(BREACH_HEADLESS_EXE) + " --backend wgl --scene synthetic:objects=1,meshes=1");
    EXPECT_EQ(r.code, 3) << r.err;
    EXPECT_EQ(r.err.rfind("error: backend wgl: cannot load opengl32.dll: ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST_F(Cli, PointLightsAreShadedAndExtraSunsAreWarned) {
    // Point lights change the frame, the same way in both renderers, and raise no warning.
    const std::string scene = " --scene synthetic:objects=300,meshes=6,seed=2";
    const std::string common = " --camera gltf --size 160x120 --quiet --out ";
    std::map<std::string, Image> frames;
    for (const char* lights : {"", ",lights=40"})
        for (const char* renderer : {"direct", "indirect"}) {
            const std::string key = std::string(renderer) + lights, png = tempDir() + "/lights.png";
            CliRun r = run(headless() + scene + lights + " --renderer " + renderer + common + png);
            ASSERT_EQ(r.code, 0) << r.err;
            EXPECT_EQ(r.err.find("lights:"), std::string::npos) << r.err;
            std::string why;
            ASSERT_TRUE(readPng(png, frames[key], why)) << why;
        }
    ImageDiff lit, agree;
    std::string why;
    ASSERT_TRUE(compareImages(frames["direct"], frames["direct,lights=40"], lit, nullptr, why)) << why;
    ASSERT_TRUE(compareImages(frames["direct,lights=40"], frames["indirect,lights=40"], agree, nullptr, why)) << why;
    EXPECT_GT(lit.pixelsOver(8), uint64_t(160 * 120 / 20)) << "40 point lights changed too few pixels";
    EXPECT_TRUE((PixelBound{2, 2}.holds(agree))) << agree.pixelsOver(2) << " pixels differ by more than 2";

    // Two directional lights: the second changes nothing, and the warning says so.
    const std::string dir = tempDir() + "/two-suns";
    std::filesystem::create_directories(dir);
    std::ofstream(dir + "/two_suns.gltf") << R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],
      "extensions":{"KHR_lights_punctual":{"lights":[{"type":"directional"},{"type":"directional","intensity":2}]}},
      "scenes":[{"nodes":[0,1,2]}],"scene":0,"nodes":[{"extensions":{"KHR_lights_punctual":{"light":0}}},
      {"extensions":{"KHR_lights_punctual":{"light":1}}},{"mesh":0}],
      "meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],
      "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],
      "bufferViews":[{"buffer":0,"byteLength":36}],
      "buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}]})";
    CliRun two = run(headless() + " --scene " + dir + "/two_suns.gltf --quiet --out " + dir + "/f.png");
    EXPECT_EQ(two.code, 0) << two.err;
    EXPECT_NE(two.err.find("two_suns.gltf: lights: 1 directional light(s) after the first are not shaded by this build"),
              std::string::npos)
        << two.err;
}

TEST_F(Cli, ReportListsThePassesThatRanAndTheLightGrid) {
    auto passesOf = [&](const std::string& spec, nlohmann::json& frame, const std::string& extra = "") {
        const std::string json = tempDir() + "/passes.json";
        CliRun r = run(headless() + " --scene " + spec + " --renderer indirect --camera gltf --size 160x120 --frames 3 "
                       "--quiet" + extra + " --report " + json);
        EXPECT_EQ(r.code, 0) << r.err;
        frame = nlohmann::json::parse(slurp(json))["frames"].back();
        std::vector<std::string> passes;
        for (auto& p : frame["passes"]) passes.push_back(p.get<std::string>());
        return passes;
    };
    nlohmann::json lit, unlit, bare;
    // The synthetic sun casts shadows (docs/lights.md): its cascades are drawn before the view's own passes.
    EXPECT_EQ(passesOf("synthetic:objects=300,meshes=6,seed=2,lights=40", lit),
              (std::vector<std::string>{"upload", "cull.main", "shadows.main (2 views)", "depth.main", "lights.main",
                                        "draw.main"}));
    // No point or spot lights: no pre-pass, no light grid.
    EXPECT_EQ(passesOf("synthetic:objects=300,meshes=6,seed=2", unlit),
              (std::vector<std::string>{"upload", "cull.main", "shadows.main (2 views)", "draw.main"}));
    // Shadows off: no shadow pass either.
    EXPECT_EQ(passesOf("synthetic:objects=300,meshes=6,seed=2", bare, " --shadows off"),
              (std::vector<std::string>{"upload", "cull.main", "draw.main"}));
    ASSERT_TRUE(unlit["views"]["main"].contains("shadows")) << unlit.dump();
    const nlohmann::json& sh = unlit["views"]["main"]["shadows"];
    EXPECT_EQ(sh["views"].get<uint64_t>(), 2u); // cascades: the scene's depth range holds two (kMinCascadeDepthRatio)
    EXPECT_EQ(sh["lights"].get<uint64_t>(), 1u);
    EXPECT_EQ(sh["dropped_lights"].get<uint64_t>(), 0u);
    // The cascades' casters, counted by the GPU cull of each shadow view (late, like the main view's counts).
    ASSERT_TRUE(sh.contains("casters")) << sh.dump();
    EXPECT_GT(sh["casters"].get<uint64_t>(), 0u);
    EXPECT_LE(sh["casters"].get<uint64_t>(), 2u * 300u);
    EXPECT_FALSE(bare["views"]["main"].contains("shadows"));
    ASSERT_TRUE(lit["views"]["main"].contains("light_grid")) << lit.dump();
    EXPECT_GT(lit["views"]["main"]["light_grid"]["listed"].get<uint64_t>(), 0u);
    EXPECT_EQ(lit["views"]["main"]["light_grid"]["dropped"].get<uint64_t>(), 0u);
    EXPECT_LE(lit["views"]["main"]["light_grid"]["max_per_tile"].get<uint64_t>(), 40u);
    EXPECT_FALSE(unlit["views"]["main"].contains("light_grid"));
}

TEST_F(Cli, OsmesaAndEglDrawTheSamePixels) {
    // Both are Mesa's llvmpipe here, so the same frame must come out bit for bit, whatever the backend.
    if (testBackend() != context::Backend::OSMesa) GTEST_SKIP() << "runs both backends itself (in the .osmesa instance)";
    const std::string exe = BREACH_HEADLESS_EXE;
    int compared = 0;
    for (const TestScene& c : goldenScenes()) {
        std::string scene = c.locate(c.path);
        if (scene.empty()) continue; // reported by the golden tests, which skip saying so
        // One renderer (the GPU-driven default): the goldens already hold both renderers to the same image on
        // both backends; this test's point is the backends' bit-for-bit equality, not the renderers'.
        for (const char* renderer : {"indirect"}) {
            SCOPED_TRACE(std::string(c.name) + " " + renderer);
            std::string a = tempDir() + "/osmesa.png", b = tempDir() + "/egl.png";
            std::string common = " --scene '" + scene + "' --camera '" + c.camera + "' --size 320x240 --renderer " +
                                 renderer + " --quiet --out ";
            if (c.lights) common = " --lights '" + testSceneLights(c) + "'" + common;
            CliRun ra = run(exe + " --backend osmesa" + common + a), rb = run(exe + " --backend egl" + common + b);
            ASSERT_EQ(ra.code, 0) << ra.err;
            ASSERT_EQ(rb.code, 0) << rb.err;
            Image ia, ib;
            std::string why;
            ASSERT_TRUE(readPng(a, ia, why) && readPng(b, ib, why)) << why;
            EXPECT_EQ(ia.rgba, ib.rgba) << "OSMesa and EGL frames differ";
            ++compared;
        }
    }
    std::printf("OSMesa == EGL: %d frames compared bit for bit\n", compared);
    EXPECT_GE(compared, 1); // the synthetic scenes are always there
}

// Exit 2 writes nothing, also when the failure comes after the frame: a report path that cannot be written leaves no
// PNG (nor a temporary beside it), an --out that cannot be written leaves no report, and an earlier file of either
// name is kept as it was.
TEST_F(Cli, AnOutputThatCannotBeWrittenLeavesNeither) {
    const std::string dir = tempDir() + "/outputs";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string png = dir + "/ok.png", json = dir + "/ok.json";
    const std::string scene = headless() + " --scene synthetic:objects=10,meshes=2 --size 32x24 --quiet";
    auto leftover = [&] {
        std::vector<std::string> names;
        for (auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    };
    CliRun r = run(scene + " --out " + png + " --report /nonexistent/r.json");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("error: --report: /nonexistent/r.json: cannot write", 0), 0u) << r.err;
    EXPECT_EQ(lineCount(r.err), 1u) << r.err;
    EXPECT_EQ(leftover(), std::vector<std::string>{}) << "a failed run must write nothing";
    r = run(scene + " --out /nonexistent/f.png --report " + json);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(r.err.rfind("error: --out: /nonexistent/f.png: cannot write", 0), 0u) << r.err;
    EXPECT_EQ(leftover(), std::vector<std::string>{});
    // Files from an earlier run are neither replaced nor removed by a failed one.
    std::ofstream(png) << "earlier";
    std::ofstream(json) << "earlier";
    r = run(scene + " --out " + png + " --report /nonexistent/r.json");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(slurp(png), "earlier");
    r = run(scene + " --out /nonexistent/f.png --report " + json);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_EQ(slurp(json), "earlier");
    EXPECT_EQ(leftover(), (std::vector<std::string>{"ok.json", "ok.png"}));
    // Both writable: both written, and nothing else.
    r = run(scene + " --out " + png + " --report " + json);
    ASSERT_EQ(r.code, 0) << r.err;
    Image img;
    std::string why;
    EXPECT_TRUE(readPng(png, img, why)) << why;
    EXPECT_EQ(nlohmann::json::parse(slurp(json))["frames"].size(), 1u);
    EXPECT_EQ(leftover(), (std::vector<std::string>{"ok.json", "ok.png"}));
}
