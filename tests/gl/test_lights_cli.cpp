// breach-headless --lights (docs/lights.md) as a user runs it: a bad lights file exits 2 with one line naming the file
// and the object at fault and writes nothing; a good one is applied to the scene that is drawn.
#include "../common/shared_scenes.h"
#include "gl_test.h"
#include "cli_run.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace breach;
using namespace breach::test;

namespace {

std::string headless() {
    return std::string(BREACH_HEADLESS_EXE) + " --backend " + context::backendName(testBackend()) + " --size 64x48";
}

const std::string kCorpus = BREACH_SOURCE_DIR "/tests/corpus/lights/";
const std::string kAssets = BREACH_SOURCE_DIR "/assets/lights/";
const std::string kScene = "synthetic:objects=64,meshes=5"; // the scene assets/lights/shadow-test.json is written for

class LightsCli : public ::testing::Test {};

} // namespace

TEST_F(LightsCli, BadLightsFileExitsTwoWithOneLineAndWritesNothing) {
    struct Case {
        std::string file, error;
    } cases[] = {
        {kCorpus + "position_2_numbers.json", "lights[3].position: expected 3 finite numbers"},
        {kCorpus + "nested_too_deep.json", "json: nested deeper than 8 levels at byte 37"},
        {kCorpus + "unknown_key_control_bytes.json", "lights[0].\\x1b[2J: unknown key (expected name, type, position, "
                                                     "color, intensity, range, direction, innerConeAngle, outerConeAngle, "
                                                     "castShadows)"},
        {kCorpus + "cone_inner_not_below_outer.json", "lights[0]: needs 0 <= innerConeAngle < outerConeAngle <= pi/2, got 0.6 and 0.5"},
        {"/nonexistent/lights.json", "file: cannot open: No such file or directory"},
        {kCorpus, "file: not a regular file"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.file);
        const std::string png = tempDir() + "/never.png", report = tempDir() + "/never.json";
        const CliRun r = run(headless() + " --scene " + kScene + " --lights '" + c.file + "' --out " + png + " --report " + report);
        EXPECT_EQ(r.code, 2);
        EXPECT_EQ(r.err, "error: " + c.file + ": " + c.error + "\n"); // exactly one line, nothing before it
        EXPECT_EQ(r.out, "");
        EXPECT_FALSE(fileExists(png)) << "a failed run must write nothing";
        EXPECT_FALSE(fileExists(report));
    }
    const CliRun missing = run(headless() + " --scene " + kScene + " --lights");
    EXPECT_EQ(missing.code, 2);
    EXPECT_EQ(missing.err, "error: --lights: needs a value\n");
}

TEST_F(LightsCli, LightsFileIsAppliedToTheSceneThatIsDrawn) {
    // shadow-test.json replaces the synthetic sun (2.5 lux, white) by its own (8 lux, warmer, the same direction) and
    // adds a spot light: the frame must change.
    const std::string plain = tempDir() + "/plain.png", lit = tempDir() + "/lit.png";
    const CliRun a = run(headless() + " --scene " + kScene + " --quiet --out " + plain);
    const CliRun b = run(headless() + " --scene " + kScene + " --lights " + kAssets + "shadow-test.json --quiet --out " + lit);
    ASSERT_EQ(a.code, 0) << a.err;
    ASSERT_EQ(b.code, 0) << b.err;
    Image ia, ib;
    std::string why;
    ASSERT_TRUE(readPng(plain, ia, why) && readPng(lit, ib, why)) << why;
    ASSERT_EQ(ia.rgba.size(), ib.rgba.size());
    EXPECT_NE(ia.rgba, ib.rgba) << "the lights file changed nothing in the frame";
    // Two runs with the same file draw the same frame.
    const std::string again = tempDir() + "/again.png";
    ASSERT_EQ(run(headless() + " --scene " + kScene + " --lights " + kAssets + "shadow-test.json --quiet --out " + again).code, 0);
    Image ic;
    ASSERT_TRUE(readPng(again, ic, why)) << why;
    EXPECT_EQ(ib.rgba, ic.rgba);
}

TEST_F(LightsCli, ExampleFilesRunOnTheirScenes) {
    struct Case {
        const char* scene;
        const char* lights;
    } cases[] = {{"dabrovic-sponza/sponza.gltf", "dabrovic-sponza.json"},
                 {"cesium-milk-truck/CesiumMilkTruck.gltf", "cesium-milk-truck.json"},
                 {"@assets/scenes/shadow-box.gltf", "shadow-box.json"}}; // @: in the repository
    int ran = 0;
    for (const Case& c : cases) {
        const std::string scene = c.scene[0] == '@' ? std::string(BREACH_SOURCE_DIR) + "/" + (c.scene + 1)
                                                    : breach::test::sharedScenePath(c.scene);
        if (!fileExists(scene)) {
            std::printf("skipping %s: %s is absent\n", c.lights, scene.c_str());
            continue;
        }
        SCOPED_TRACE(c.lights);
        const std::string png = tempDir() + "/example.png";
        const CliRun r = run(headless() + " --scene " + scene + " --lights " + kAssets + c.lights + " --quiet --out " + png);
        EXPECT_EQ(r.code, 0) << r.err;
        EXPECT_EQ(r.err.find("error:"), std::string::npos) << r.err;
        EXPECT_TRUE(fileExists(png));
        ++ran;
    }
    if (ran == 0) GTEST_SKIP() << "the shared scenes are absent (" << breach::test::sharedScenesDir() << ")";
}
