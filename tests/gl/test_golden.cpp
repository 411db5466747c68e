// Golden images of real and synthetic scenes through the direct (reference) renderer.
// Bounds (tests/README.md has the measurements): RMSE <= 1.0 and at most 2 pixels differing by more than 2
// levels. Measured on llvmpipe: 0 pixels differ on OSMesa and EGL against goldens approved from this code. When
// the goldens predated a shader change (explicit texture gradients) the drift was 1 level on up to 44% of the
// pixels and more than 2 levels on 2 pixels (milk truck): T = 2 absorbs such rounding, N = 2 its outliers,
// while a missing object of 3 pixels or more, of any contrast above 2 levels, fails (RMSE alone let it through).
#include "gl_test.h"

using namespace breach;
using namespace breach::test;

namespace {
constexpr double kGoldenRmse = 1.0;
constexpr PixelBound kGoldenBound{2, 2};

class Golden : public GlTest, public ::testing::WithParamInterface<TestScene> {};
} // namespace

TEST_P(Golden, DirectMatchesGolden) {
    const TestScene& c = GetParam();
    std::string spec = c.locate(c.path);
    if (spec.empty()) GTEST_SKIP() << c.path << " is not on this machine (../shared/scenes or assimp-testmodels)";
    Scene scene = loadOrFail(spec, testSceneLights(c));
    ASSERT_FALSE(scene.objects.empty());
    RenderRequest req;
    req.camera = c.camera;
    RenderResult r = render(scene, req);
    ASSERT_GT(r.counters.drawCalls, 0u);
    expectMatchesGolden(c.name, r.image, kGoldenRmse, kGoldenBound);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::ValuesIn(goldenScenes()),
                         [](const ::testing::TestParamInfo<TestScene>& i) { return testSceneParamName(i.param); });
