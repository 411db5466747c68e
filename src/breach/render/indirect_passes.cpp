// The GPU-driven renderer's passes of a view's draw: the list (viewPasses) and each pass. Every pass times itself:
// CPU into its stage of StageTimes (shadows; cull for the occlusion late phase; submit for the rest), GPU under
// its own scope, and names itself in the frame's passes.
#include "breach/render/indirect_renderer.h"

#include "breach/gl/diagnostics.h"
#include "breach/profile/cpu_timer.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/indirect_view.h"
#include "breach/render/light_grid.h"
#include "shared/constants.h"

#include <stdexcept>

namespace breach {

namespace {
BucketMask solidBuckets(BucketMask mask) {
    BucketMask solid;
    for (Bucket b : kSolidBuckets)
        if (mask.has(b)) solid = solid | BucketMask::of(b);
    return solid;
}
} // namespace

std::vector<IndirectRenderer::Pass> IndirectRenderer::viewPasses() const {
    std::vector<Pass> passes;
    if (shadows_.enabled()) passes.push_back(Pass::Shadows); // a light casts: its maps first
    if (lightsTiled_) {                                      // point/spot lights: Forward+
        passes.push_back(Pass::Depth);
        passes.push_back(Pass::Lights);
    }
    passes.push_back(Pass::Draw);
    return passes;
}

void IndirectRenderer::draw(const World& world, ViewGpu& view, const PassTarget& target, BucketMask buckets,
                            FrameStats& stats) {
    PerView& pv = perView(view);
    // A view drawn before it was ever culled has nothing to draw (its outputs do not exist yet).
    if (!source_->hasCommands(*pv.commands)) return;
    if (scene_.pool().generation() != poolGeneration_) {
        glVertexArrayElementBuffer(vao_.get(), scene_.pool().indexBuffer());
        if (fetch_ == VertexFetch::Attributes) attachPoolAttributes();
        poolGeneration_ = scene_.pool().generation();
    }
    view.updateUniforms(frame_.frame, frame_.anchor);
    for (Pass p : passes_) runPass(p, pv, view, world, target, buckets, stats);
}

void IndirectRenderer::runPass(Pass pass, PerView& pv, ViewGpu& view, const World& world, const PassTarget& target,
                               BucketMask mask, FrameStats& stats) {
    switch (pass) {
    case Pass::Shadows: shadowPasses(pv, view, world, stats); break;
    case Pass::Depth: depthPrepass(pv, view, target, mask, stats); break;
    case Pass::Lights: lightGrid(pv, view, mask, stats); break;
    case Pass::Draw: colorPass(pv, view, target, mask, stats); break;
    }
}

void IndirectRenderer::colorPass(PerView& pv, ViewGpu& view, const PassTarget& target, BucketMask mask,
                                 FrameStats& stats) {
    CpuTimer t;
    GpuScope scope(frame_.timer, view.drawScope().c_str());
    {
        gl::StateScope state;
        beginColorPass(state, pv, view, target);
        const SubmitContext ctx = submitContext(state);
        if (!occlusion_) {
            source_->submit(ctx, scene_, *pv.commands, mask, stats.counters.drawCalls, true);
        } else {
            // Early set (solids visible last frame), then, once its depth is in the target, the late phase and
            // its set (newly visible solids, every visible blended object). With Forward+ the pre-pass ran both.
            gpuCull_->submitOutputs(ctx, scene_, GpuCullSource::outputs(*pv.commands), solidBuckets(mask),
                                    stats.counters.drawCalls);
            drawLateSet(state, pv, view, target, 0, !lightsTiled_ && pv.culledFrame == frame_.frame, mask, scope,
                        view.drawScope(), stats.counters.drawCalls, t, stats);
        }
        if (shadows_.enabled()) shadows_.unbind();
    }
    if (shadows_.enabled()) shadows_.drawDebug(view, target, *pv.shadows);
    scope.end();
    stats.passes.push_back(view.drawScope());
    stats.times.submit += t.ms();
}

void IndirectRenderer::beginColorPass(gl::StateScope& state, PerView& pv, ViewGpu& view, const PassTarget& target) {
    beginPass(state, target);
    setDrawState(state);
    scene_.bindForDraw();
    view.bindUniforms();
    state.useProgram(program_.get());
    if (lightsTiled_) {
        pv.lighting->grid.bindForDraw();
        glUniform2i(gpu::kLocViewportOrigin, target.viewport.x, target.viewport.y);
    }
    if (shadows_.enabled()) shadows_.bindForShading(*pv.shadows);
    state.bindVertexArray(vao_.get());
}

void IndirectRenderer::drawLateSet(gl::StateScope& state, PerView& pv, ViewGpu& view, const PassTarget& target,
                                   GLuint depthTexture, bool runLate, BucketMask mask, GpuScope& scope,
                                   const std::string& scopeName, uint64_t& draws, CpuTimer& passTimer,
                                   FrameStats& stats) {
    const SubmitContext ctx = submitContext(state);
    if (runLate) {
        scope.end(); // the pass's GPU and CPU time resume after the late phase, under the same name
        passTimer.pause();
        occlusionLate(pv, view, target, depthTexture, stats);
        passTimer.resume();
        scene_.bindForDraw(); // the cull bound its own buffers at the shared points
        view.bindUniforms();
        GpuScope late(frame_.timer, scopeName.c_str());
        gpuCull_->submitOutputs(ctx, scene_, pv.occlusion->lateOutputs(), mask, draws);
    } else if (pv.lateReady) {
        gpuCull_->submitOutputs(ctx, scene_, pv.occlusion->lateOutputs(), mask, draws); // a frozen view: its last cull's late set
    }
}

void IndirectRenderer::occlusionLate(PerView& pv, ViewGpu& view, const PassTarget& target, GLuint depthTexture,
                                     FrameStats& stats) {
    ViewOcclusion& occ = *pv.occlusion;
    CpuTimer t;
    {
        GpuScope scope(frame_.timer, view.hizScope().c_str());
        if (depthTexture) {
            occ.buildFromTexture(depthTexture, uint32_t(std::max(1, target.viewport.z)),
                                 uint32_t(std::max(1, target.viewport.w)));
        } else {
            std::string why;
            if (!occ.buildFromTarget(target, why) && !pv.warnedNoPyramid) {
                pv.warnedNoPyramid = true;
                warn("view " + view.name() + ": no occlusion culling (" + why + "); every object in the frustum is drawn");
            }
        }
        stats.passes.push_back(view.hizScope());
    }
    {
        GpuScope scope(frame_.timer, view.cullScope().c_str());
        scene_.bindForCull();
        view.bindUniforms();
        const OcclusionPhase late = occ.late(blendFirstSlot(), GpuCullSource::outputs(*pv.commands));
        gpuCull_->culler().dispatch(scene_, occ.lateOutputs(), true, options_.lodErrorPx, frame_.frame, &late);
        pv.lateReady = true;
    }
    stats.times.cull += t.ms();
}

void IndirectRenderer::depthPrepass(PerView& pv, ViewGpu& view, const PassTarget& target, BucketMask mask,
                                    FrameStats& stats) {
    CpuTimer t;
    if (!pv.lighting) {
        pv.lighting = std::make_unique<PerView::Lighting>();
        std::string why;
        if (!pv.lighting->grid.create(why)) throw std::runtime_error("light grid: " + why); // built at init
    }
    PerView::Lighting& L = *pv.lighting;
    L.resize(glm::ivec2(std::max(1, target.viewport.z), std::max(1, target.viewport.w)));
    GpuScope scope(frame_.timer, view.depthScope().c_str());
    gl::StateScope state;
    PassTarget depthTarget = PassTarget::whole(L.fbo.get(), uint32_t(L.size.x), uint32_t(L.size.y));
    beginPass(state, depthTarget);
    setDrawState(state);
    scene_.bindForDraw();
    view.bindUniforms();
    state.useProgram(depthProgram_.get());
    state.bindVertexArray(vao_.get());
    // Blended objects are not in the depth: they are drawn over what is behind them.
    const BucketMask solid = solidBuckets(mask);
    uint64_t draws = 0;
    source_->submit(submitContext(state), scene_, *pv.commands, solid, draws, false);
    // The pre-pass depth of the early set is the pyramid's source; the late set's depth joins it after.
    if (occlusion_)
        drawLateSet(state, pv, view, depthTarget, L.depth.get(), pv.culledFrame == frame_.frame, solid, scope,
                    view.depthScope(), draws, t, stats);
    stats.counters.drawCalls += draws;
    stats.passes.push_back(view.depthScope());
    stats.times.submit += t.ms();
}

void IndirectRenderer::lightGrid(PerView& pv, ViewGpu& view, BucketMask mask, FrameStats& stats) {
    CpuTimer t;
    GpuScope scope(frame_.timer, view.lightScope().c_str());
    gl::StateScope state;
    scene_.bindForDraw(); // the LightRecords
    view.bindUniforms();
    const bool hasBlend = scene_.findBucket(Bucket::Blend) != nullptr && mask.has(Bucket::Blend);
    pv.lighting->grid.build(pv.lighting->depth.get(), scene_.lights().count(), hasBlend, view.view(), frame_.frame);
    stats.passes.push_back(view.lightScope());
    stats.times.submit += t.ms();
}

void IndirectRenderer::shadowPasses(PerView& pv, ViewGpu& view, const World& world, FrameStats& stats) {
    CpuTimer t;
    GpuScope scope(frame_.timer, view.shadowScope().c_str());
    const ShadowPlan& plan = shadows_.plan(pv.shadows, world, view, frame_);
    ViewShadows& vs = *pv.shadows;
    // Casters: every solid bucket, whatever the view draws (a view of blended objects still receives shadows);
    // blended objects cast none.
    const BucketMask casters = solidBuckets(BucketMask::all());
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
