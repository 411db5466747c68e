// GL test fixture: one headless context per test process (backend from BREACH_TEST_BACKEND: osmesa or egl),
// a KHR_debug callback that fails the running test on any GL error, and rendering/golden helpers.
#pragma once

#include "../common/shared_scenes.h"
#include "breach/gl/diagnostics.h"
#include "breach/image/image.h"
#include "breach/context/context.h"
#include "breach/render/renderer.h"
#include "breach/scene/world.h"
#include "breach/scene/scene.h"

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace breach::test {

// Counts the library's warnings while alive, and keeps them off stderr.
class WarningCapture {
public:
    WarningCapture() {
        previous_ = setWarningHandler([this](const std::string& w) { warnings.push_back(w); });
    }
    ~WarningCapture() { setWarningHandler(previous_); }
    std::vector<std::string> warnings;

private:
    WarningHandler previous_;
};

// BREACH_TEST_BACKEND: osmesa (default) or egl.
context::Backend testBackend();

class GlTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    static context::Backend backend() { return testBackend(); }

    uint64_t errorsAtStart_ = 0;
};

struct RenderRequest {
    std::string renderer = "direct";
    RenderOptions options;
    DebugView debug = DebugView::None;
    uint32_t width = 320, height = 240;
    uint32_t frames = 1;
    bool animate = false;
    std::string camera = "auto";
    // Called before each frame (after animate), to change the world (moving a few objects, say).
    std::function<void(World&, uint32_t frame)> beforeFrame;
    // Called after the last frame, with the renderer and its view still alive (command-buffer checks).
    std::function<void(Renderer&, ViewGpu&)> inspect;
};

struct RenderResult {
    Image image;
    FrameCounters counters; // of the last frame
    StageTimes times;
    ViewCounts main;        // the main view's counts of the last frame (shadows: its shadow passes)
};

// Renders scene as the CLI would (render/frame_loop.h, one view "main"); fails the test (and returns an empty
// image) on any error.
RenderResult render(const Scene& scene, const RenderRequest& req);

// Gives the scene's materials every pipeline bucket in turn: opaque, double-sided, blended (half of them
// double-sided) and alpha-masked (half of them discarded entirely), so buckets, face culling and back-to-front
// order are all exercised.
void assignEveryPipelineBucket(Scene& s);

// A synthetic scene (10 meshes) with every pipeline bucket (assignEveryPipelineBucket) and, when lodLevels > 0,
// LOD chains of that many levels built at load.
Scene everyBucketScene(uint32_t objects, uint32_t seed, uint32_t lodLevels);

// Test names for suites parameterised by renderer name ("mdi-cpu" -> "mdi_cpu").
std::string rendererParamName(const ::testing::TestParamInfo<const char*>& info);

// Loads a scene from a spec (file or synthetic:); fails the test on error.
Scene loadOrFail(const std::string& spec, const std::string& lights = "");

// sharedScene(relative): tests/common/shared_scenes.h ("" when absent: the test then skips, saying so).
std::string assimpModel(const std::string& relative);

// The real and synthetic scenes the GL tests render, with the camera each is seen from. locate returns "" when
// the file is not on this machine (the test then skips, saying so). golden: has tests/golden/<name>.png.
struct TestScene {
    const char* name;
    std::string (*locate)(const std::string&);
    const char* path; // relative to its collection, or a synthetic: spec
    const char* camera;
    bool golden;
    const char* lights = nullptr; // a scene-lights file under assets/lights/ added to the scene, or none
};
const std::vector<TestScene>& testScenes();
std::vector<TestScene> goldenScenes();
// gtest parameter name: the scene name with every non-alphanumeric character replaced by '_'.
std::string testSceneParamName(const TestScene& s);
// The scene-lights file of s (absolute path under assets/lights/), or "" when it has none.
std::string testSceneLights(const TestScene& s);
void PrintTo(const TestScene& s, std::ostream* os);

// Compares with tests/golden/<name>.png: RMSE <= maxRmse and the per-pixel bound (at most bound.maxPixels
// pixels differ by more than bound.threshold); on failure writes <name>.actual.png and <name>.diff.png under the
// build tree and says where. BREACH_APPROVE_GOLDENS=1 writes the golden instead.
void expectMatchesGolden(const std::string& name, const Image& actual, double maxRmse, PixelBound bound);

// Image metrics helper for invariant tests.
ImageDiff diffImages(const Image& a, const Image& b);
// Fails the test (naming what) when d breaks bound; says how many pixels are over it.
void expectWithin(const ImageDiff& d, PixelBound bound, const std::string& what);
// Pixels that are not the background clear colour: a frame with content has many.
uint64_t contentPixels(const Image& img);

} // namespace breach::test
