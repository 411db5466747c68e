// The GPU cull's counters arrive late (a fenced readback ring per view), and none is lost or invented (issue #30):
// a caller that issues many frames before it collects (a deep queue, as breach-headless on a fast GPU) gets every
// frame's visible / triangles / occluded, equal to a run that waited for each frame; a frame that was never
// counted (a frozen view) is null in the report, and the summary is taken over the frames that have it.
#include "breach/render/frame_loop.h"
#include "breach/render/make_renderer.h"
#include "breach/render/target.h"
#include "breach/render/view.h"
#include "gl_test.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <set>

namespace breach::test {
namespace {

struct Case {
    const char* renderer;
    CullMode cull;
    const char* spec; // the synthetic scene (with lights=N: the light grid's counters join the late ones)
};

// Frame k's camera: a turn around the scene, so each frame sees another set of objects.
View frameView(const Scene& scene, uint32_t k) {
    const View base = makeAutoView(scene, 160, 120, 0.9f);
    const double a = 0.35 * double(k);
    const glm::dvec3 eye(base.eye.z * 0.6 * std::sin(a), base.eye.z * 0.15, base.eye.z * 0.6 * std::cos(a));
    return makeView(eye, glm::dvec3(0.0), glm::dvec3(0, 1, 0), 0.9f, 160, 120);
}

// frames frames; collectEach: wait for every frame's counters after it (a shallow queue), else collect once at
// the end. freeze: frames from which the view draws without culling (none by default).
FrameReport run(const Scene& scene, const Case& c, uint32_t frames, bool collectEach, uint32_t freezeFrom = ~0u) {
    FrameReport report;
    std::string why;
    auto renderer = makeRenderer(c.renderer, why);
    RenderTarget target;
    World world(scene);
    RenderOptions o;
    o.cull = c.cull;
    if (!renderer || !target.create(160, 120, why) || !renderer->init(world, o, why)) {
        ADD_FAILURE() << why;
        return report;
    }
    ViewGpu view("main");
    FrameLoop loop(*renderer);
    for (uint32_t k = 0; k < frames; ++k) {
        view.setView(frameView(scene, k));
        ViewPass pass{&view, target.passTarget()};
        pass.cull = k < freezeFrom;
        report.add(loop.render(world, k, {pass}));
        if (collectEach) loop.collect(report, {&view}, true);
    }
    loop.collect(report, {&view}, true);
    return report;
}

constexpr const char* kPlain = "synthetic:objects=800,meshes=10,seed=4";
constexpr const char* kLit = "synthetic:objects=800,meshes=10,seed=4,lights=12";

class LateCounters : public GlTest, public ::testing::WithParamInterface<Case> {};

TEST_P(LateCounters, EveryFrameOfADeepQueueIsCounted) {
    const Case& c = GetParam();
    Scene scene = loadOrFail(c.spec);
    constexpr uint32_t kFrames = 14; // > 3x the readback ring's 4 slots
    const FrameReport shallow = run(scene, c, kFrames, true), deep = run(scene, c, kFrames, false);
    ASSERT_EQ(deep.frames().size(), kFrames);
    ASSERT_EQ(shallow.frames().size(), kFrames);
    std::set<uint64_t> distinct;
    for (uint32_t k = 0; k < kFrames; ++k) {
        const FrameCounters &d = deep.frames()[k].counters, &s = shallow.frames()[k].counters;
        SCOPED_TRACE("frame " + std::to_string(k));
        EXPECT_TRUE(d.cullCounted) << "the deep queue lost this frame's counters";
        EXPECT_TRUE(s.cullCounted);
        EXPECT_EQ(d.visible, s.visible);
        EXPECT_EQ(d.triangles, s.triangles);
        EXPECT_EQ(d.occluded, s.occluded);
        EXPECT_GT(d.visible, 0u);
        distinct.insert(d.visible);
    }
    EXPECT_GT(distinct.size(), 3u) << "the camera path should see different objects (the test would not tell frames apart)";
    const nlohmann::json j = nlohmann::json::parse(deep.toJson({}));
    for (const auto& f : j["frames"]) {
        EXPECT_TRUE(f["visible"].is_number()) << "frame " << f["frame"];
        EXPECT_TRUE(f["views"]["main"]["triangles"].is_number()) << "frame " << f["frame"];
    }
}

INSTANTIATE_TEST_SUITE_P(Renderers, LateCounters,
                         ::testing::Values(Case{"indirect", CullMode::Frustum, kPlain},
                                           Case{"indirect", CullMode::Occlusion, kPlain},
                                           Case{"indirect", CullMode::Occlusion, kLit},
                                           Case{"direct", CullMode::Frustum, kPlain}),
                         [](const ::testing::TestParamInfo<Case>& i) {
                             return std::string(i.param.renderer) + "_" + cullModeName(i.param.cull) +
                                    (i.param.spec == kLit ? "_lights" : "");
                         });

// A frozen view (ViewPass::cull = false) draws its last cull's objects without counting them: null, not 0.
TEST_F(GlTest, UncountedFramesAreNullAndLeftOutOfTheSummary) {
    Scene scene = loadOrFail("synthetic:objects=800,meshes=10,seed=4");
    for (const char* renderer : {"direct", "indirect"}) {
        SCOPED_TRACE(renderer);
        const FrameReport r = run(scene, Case{renderer, CullMode::Frustum, kPlain}, 6, false, 3);
        ASSERT_EQ(r.frames().size(), 6u);
        const nlohmann::json j = nlohmann::json::parse(r.toJson({}));
        std::vector<double> counted;
        for (uint32_t k = 0; k < 6; ++k) {
            const auto& f = j["frames"][k];
            if (k < 3) {
                ASSERT_TRUE(f["visible"].is_number()) << "frame " << k;
                counted.push_back(f["visible"].get<double>());
            } else {
                EXPECT_TRUE(f["visible"].is_null()) << "frame " << k << " was not culled: " << f["visible"];
                EXPECT_TRUE(f["triangles"].is_null()) << "frame " << k;
                EXPECT_TRUE(f["views"]["main"]["visible"].is_null()) << "frame " << k;
            }
        }
        EXPECT_EQ(r.series("visible").size(), 3u);
        EXPECT_DOUBLE_EQ(j["summary"]["counters"]["visible"]["median"].get<double>(), summarize(counted).median);
        EXPECT_GT(j["summary"]["counters"]["visible"]["min"].get<double>(), 0.0) << "a frozen frame counted as 0";
    }
}

} // namespace
} // namespace breach::test
