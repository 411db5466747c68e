// The GPU-driven renderer's shadow passes of a view: its shadow plan, every shadow view's cull, then every
// caster depth draw into the atlas.
#include "breach/render/indirect_renderer.h"

#include "breach/profile/cpu_timer.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/indirect_view.h"

namespace breach {

void IndirectRenderer::shadowPasses(PerView& pv, ViewGpu& view, const World& world, FrameStats& stats) {
    CpuTimer t;
    GpuScope scope(frame_.timer, view.scope(Pass::Shadows).c_str());
    const ShadowPlan& plan = shadows_.plan(pv.shadows, world, view, frame_);
    ViewShadows& vs = *pv.shadows;
    // Casters: every solid bucket, whatever the view draws (a view of blended objects still receives shadows);
    // blended objects cast none.
    BucketMask casters;
    for (Bucket b : kSolidBuckets) casters = casters | BucketMask::of(b);
    uint64_t draws = 0, visible = 0, triangles = 0;
    // Every shadow view's cull first (the scene's cull bindings once), then every depth draw in one state scope:
    // the GL calls per shadow view are its uniforms, its dispatches and its multi-draws.
    if (!plan.views.empty()) source_->beginShadowCulls(scene_);
    for (size_t k = 0; k < plan.views.size(); ++k) {
        ViewGpu& sv = vs.view(k);
        PerView& spv = perView(sv);
        sv.updateUniforms(frame_.frame, frame_.anchor);
        for (const CullCounters& c : source_->collect(*spv.commands, false))
            vs.addCasters(c.frame, c.stats.visible, c.stats.triangles);
        source_->cullShadowView(*spv.commands, scene_, cullRequest(world, sv, spv), visible, triangles);
    }
    if (!plan.views.empty()) {
        gl::StateScope state;
        setDrawState(state);
        ShadowRig::depthBias(state);
        scene_.bindForDraw();
        state.useProgram(depthProgram_.get());
        state.bindVertexArray(vao_.get());
        for (size_t k = 0; k < plan.views.size(); ++k) {
            ViewGpu& sv = vs.view(k);
            beginPass(state, shadows_.tileTarget(plan, k));
            sv.bindUniforms();
            source_->submit(submitContext(state), scene_, *perView(sv).commands, casters, draws, true);
        }
    }
    scope.end();
    // The GPU cull's caster counts come late (collectLateCounters); the CPU sources counted theirs.
    recordShadowPass(plan, view, draws, source_->countsOnCpu(), visible, triangles, t.ms(), stats);
}

} // namespace breach
