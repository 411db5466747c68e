// The pass list (render/pass.h): each renderer builds a view's passes from what the scene, the options and the view
// ask for; the report's `passes` is that list, in order, and every pass in it timed itself under its own GPU scope.
#include "gl_test.h"

#include "breach/assets/synthetic.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/debug_lines.h"
#include "breach/render/frame_loop.h"
#include "breach/render/make_renderer.h"
#include "breach/render/target.h"

#include <set>

using namespace breach;
using namespace breach::test;

namespace {

// Every pipeline bucket (blended ones included); lights > 0: point lights, so Forward+ passes run.
Scene bucketScene(uint32_t lights) {
    SyntheticParams p;
    p.objects = 400;
    p.meshes = 8;
    p.seed = 9;
    p.lights = lights;
    Scene s = makeSyntheticScene(p);
    assignEveryPipelineBucket(s);
    return s;
}

struct Frames {
    std::vector<std::vector<std::string>> passes;        // per frame, as reported
    std::vector<std::map<std::string, double>> gpuScopes; // per frame, once collected
};

// frames frames of renderer on scene; cull[f]: frame f culls (a frozen view draws its last cull's commands);
// lines: debug lines on the view (the overlay pass).
Frames runFrames(const Scene& scene, const char* renderer, CullMode cull, const std::vector<bool>& culls,
              bool lines = false) {
    Frames out;
    std::string why;
    auto r = makeRenderer(renderer, why);
    EXPECT_TRUE(r) << why;
    if (!r) return out;
    World world(scene);
    RenderOptions o;
    o.cull = cull;
    o.shadows = std::string(renderer) != "expand"; // expand draws no shadow maps (capabilities.h)
    if (!r->init(world, o, why)) {
        ADD_FAILURE() << renderer << ": " << why;
        return out;
    }
    RenderTarget target;
    EXPECT_TRUE(target.create(160, 120, why)) << why;
    ViewGpu view("main");
    View v;
    EXPECT_TRUE(makeViewFromArgument("gltf", scene, 160, 120, v, why)) << why;
    view.setView(v);
    if (lines) view.setDebugLines({{frustumEdges(v, 50.0), glm::vec4(1, 1, 0, 1)}});
    GpuTimer timer;
    timer.create();
    FrameLoop loop(*r, timer.enabled() ? &timer : nullptr);
    FrameReport report;
    for (uint32_t f = 0; f < culls.size(); ++f)
        report.add(loop.render(world, f, {{&view, target.passTarget(), BucketMask::all(), culls[f]}}));
    loop.collect(report, {&view}, true);
    for (const FrameRecord& rec : report.frames()) {
        out.passes.push_back(rec.passes);
        out.gpuScopes.push_back(rec.gpuMs);
    }
    return out;
}

// "shadows.main (2 views)" -> "shadows.main": the scope a report entry names.
std::string scopeOf(const std::string& pass) { return pass.substr(0, pass.find(' ')); }

std::vector<std::string> scopes(const std::vector<std::string>& passes) {
    std::vector<std::string> out;
    for (const std::string& p : passes) out.push_back(scopeOf(p));
    return out;
}

using Names = std::vector<std::string>;

class PassList : public GlTest {};

} // namespace

TEST_F(PassList, FollowsTheSceneTheOptionsAndTheView) {
    const Scene unlit = bucketScene(0), lit = bucketScene(12);
    // The synthetic sun casts (shadows first); the bucket scene has blended objects (blend last).
    EXPECT_EQ(scopes(runFrames(unlit, "indirect", CullMode::Frustum, {true, true}).passes.back()),
              (Names{"upload", "cull.main", "shadows.main", "draw.main", "blend.main"}));
    EXPECT_EQ(scopes(runFrames(lit, "indirect", CullMode::Frustum, {true, true}).passes.back()),
              (Names{"upload", "cull.main", "shadows.main", "depth.main", "lights.main", "draw.main", "blend.main"}));
    // Occlusion without a pre-pass: the pyramid from the colour target's depth between the early and late sets.
    EXPECT_EQ(scopes(runFrames(unlit, "indirect", CullMode::Occlusion, {true, true}).passes.back()),
              (Names{"upload", "cull.main", "shadows.main", "draw.main", "hiz.main", "cull-late.main", "draw-late.main",
                     "blend.main"}));
    // With Forward+: from the pre-pass depth, whose late set joins it before the light grid is built.
    EXPECT_EQ(scopes(runFrames(lit, "indirect", CullMode::Occlusion, {true, true}).passes.back()),
              (Names{"upload", "cull.main", "shadows.main", "depth.main", "hiz.main", "cull-late.main",
                     "depth-late.main", "lights.main", "draw.main", "draw-late.main", "blend.main"}));
    // A frozen view: no cull, no pyramid, no late phase; its last cull's late set is drawn again.
    EXPECT_EQ(scopes(runFrames(unlit, "indirect", CullMode::Occlusion, {true, false}).passes.back()),
              (Names{"upload", "shadows.main", "draw.main", "draw-late.main", "blend.main"}));
    // A CPU source's cull is a pass too ("cull.main (cpu)": no GPU work, no timer scope).
    EXPECT_EQ(scopes(runFrames(unlit, "mdi-cpu", CullMode::Frustum, {true, true}).passes.back()),
              (Names{"upload", "cull.main", "shadows.main", "draw.main", "blend.main"}));
    // Debug lines: the overlay pass ends the view's frame, in both renderers.
    EXPECT_EQ(scopes(runFrames(unlit, "indirect", CullMode::Frustum, {true}, true).passes.back()).back(),
              "overlay.main");
    EXPECT_EQ(scopes(runFrames(unlit, "direct", CullMode::Frustum, {true, true}, true).passes.back()),
              (Names{"cull.main", "shadows.main", "draw.main", "blend.main", "overlay.main"}));
}

TEST_F(PassList, EveryPassTimesItselfUnderItsOwnScope) {
    const Scene lit = bucketScene(12);
    for (const char* renderer : {"indirect", "direct", "mdi-cpu", "expand"}) {
        SCOPED_TRACE(renderer);
        const CullMode cull = std::string(renderer) == "indirect" ? CullMode::Occlusion : CullMode::Frustum;
        const Frames frames = runFrames(lit, renderer, cull, {true, true, true}, true);
        for (size_t f = 0; f < frames.passes.size(); ++f) {
            SCOPED_TRACE("frame " + std::to_string(f));
            std::set<std::string> listed, timed;
            for (const std::string& p : frames.passes[f]) {
                if (p.find(" (cpu)") != std::string::npos) continue; // a CPU cull: no GPU work
                EXPECT_TRUE(listed.insert(scopeOf(p)).second) << p << " twice";
            }
            for (const auto& [scope, ms] : frames.gpuScopes[f])
                if (scope != "frame") timed.insert(scope);
            ASSERT_FALSE(timed.empty()) << "no GPU times came back"; // GL 3.3+ has timer queries
            EXPECT_EQ(listed, timed); // one scope per listed pass, none unlisted
        }
    }
}
