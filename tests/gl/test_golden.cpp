// Golden images of real and synthetic scenes through the direct (reference) renderer.
// Threshold: RMSE <= 1.0 on the 0..255 scale. llvmpipe is deterministic for one Mesa build (run 1 == run 2 is
// tested bit-exact elsewhere); the margin absorbs rasteriser/LLVM code-generation changes between Mesa point
// releases, while any real regression (a missing object, a wrong colour, a shifted camera) costs far more.
#include "gl_test.h"

using namespace breach;
using namespace breach::test;

namespace {
constexpr double kGoldenRmse = 1.0;

class Golden : public GlTest, public ::testing::WithParamInterface<TestScene> {};
} // namespace

TEST_P(Golden, DirectMatchesGolden) {
    const TestScene& c = GetParam();
    std::string spec = c.locate(c.path);
    if (spec.empty()) GTEST_SKIP() << c.path << " is not on this machine (../shared/scenes or assimp-testmodels)";
    Scene scene = loadOrFail(spec);
    ASSERT_FALSE(scene.objects.empty());
    RenderRequest req;
    req.camera = c.camera;
    RenderResult r = render(scene, req);
    ASSERT_GT(r.counters.drawCalls, 0u);
    expectMatchesGolden(c.name, r.image, kGoldenRmse);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::ValuesIn(goldenScenes()),
                         [](const ::testing::TestParamInfo<TestScene>& i) { return testSceneParamName(i.param); });
