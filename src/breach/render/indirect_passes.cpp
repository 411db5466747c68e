// The GPU-driven renderer's draw of a view: its pass list (viewPasses), the runner, the targets its passes share,
// and the passes that draw (depth, colour, blended), the light grid and the overlay. The occlusion passes are in
// indirect_occlusion_passes.cpp, the shadow passes in indirect_shadow_passes.cpp. Every pass times itself: CPU
// into its stage of StageTimes (shadows; cull for the occlusion passes; submit for the rest), GPU under its own
// scope, and names itself in the frame's passes.
#include "breach/render/indirect_renderer.h"

#include "breach/render/indirect_view.h"
#include "breach/render/light_grid.h"
#include "breach/render/pass_clock.h"
#include "shared/constants.h"

#include <stdexcept>

namespace breach {

namespace {
template <size_t N>
BucketMask within(BucketMask mask, const Bucket (&buckets)[N]) {
    BucketMask out;
    for (Bucket b : buckets)
        if (mask.has(b)) out = out | BucketMask::of(b);
    return out;
}
// What the depth passes draw: the triangles that write depth.
BucketMask solidBuckets(BucketMask mask) { return within(mask, kSolidBuckets); }
// What Draw and LateDraw draw: those, then lines and points.
BucketMask opaqueBuckets(BucketMask mask) { return within(mask, kOpaqueBuckets); }
} // namespace

std::vector<Pass> IndirectRenderer::viewPasses(const PerView& pv, const ViewGpu& view, BucketMask mask) const {
    // With occlusion, the late phase runs where the view was culled this frame; a frozen view draws its last
    // cull's late set (none before its first late phase).
    const bool late = occlusion_ && pv.culledFrame == frame_.frame;
    const bool lateSet = occlusion_ && (late || pv.lateReady);
    const bool blended = mask.has(Bucket::Blend) && scene_.findBucket(Bucket::Blend) && (!occlusion_ || lateSet);
    std::vector<Pass> passes;
    if (shadows_.enabled()) passes.push_back(Pass::Shadows); // a light casts: its maps first
    if (lightsTiled_) {                                      // point/spot lights: Forward+
        passes.push_back(Pass::Depth);
        if (late) passes.insert(passes.end(), {Pass::Hiz, Pass::LateCull});
        if (lateSet) passes.push_back(Pass::LateDepth);
        passes.push_back(Pass::Lights);
    }
    passes.push_back(Pass::Draw);
    if (late && !lightsTiled_) passes.insert(passes.end(), {Pass::Hiz, Pass::LateCull});
    if (lateSet) passes.push_back(Pass::LateDraw);
    if (blended) passes.push_back(Pass::Blended);
    if (OverlayPass::wanted(view, shadows_.enabled())) passes.push_back(Pass::Overlay);
    return passes;
}

void IndirectRenderer::draw(const World& world, ViewGpu& view, const PassTarget& target, BucketMask buckets,
                            FrameStats& stats) {
    PerView& pv = perView(view);
    // A view drawn before it was ever culled has nothing to draw (its outputs do not exist yet).
    if (!source_->hasCommands(*pv.commands)) return;
    if (scene_.pool().generation() != poolGeneration_) {
        glVertexArrayElementBuffer(vao_.get(), scene_.pool().indexBuffer());
        if (fetch_ == VertexFetch::Attributes) attachPoolAttributes(world.scene());
        poolGeneration_ = scene_.pool().generation();
    }
    view.updateUniforms(frame_.frame, frame_.anchor);
    PassRun run{pv, view, world, target, buckets, stats, viewPasses(pv, view, buckets), PassRun::Open::None, {}, false};
    for (Pass p : run.passes) runPass(p, run);
    closeTarget(run);
}

void IndirectRenderer::runPass(Pass pass, PassRun& run) {
    switch (pass) {
    case Pass::Shadows: closeTarget(run); shadowPasses(run.pv, run.view, run.world, run.stats); break;
    case Pass::Depth: case Pass::LateDepth: depthPass(run, pass); break;
    case Pass::Hiz: hizPass(run); break;
    case Pass::LateCull: lateCullPass(run); break;
    case Pass::Lights: closeTarget(run); lightGridPass(run); break;
    case Pass::Draw: case Pass::LateDraw: case Pass::Blended: colorPass(run, pass); break;
    case Pass::Overlay: closeTarget(run); overlayPass(run); break;
    case Pass::Cull: break; // the view's cull ran before its draw (cull)
    }
}

gl::StateScope& IndirectRenderer::openDepth(PassRun& run) {
    if (run.open == PassRun::Open::Depth) return *run.state;
    closeTarget(run);
    PerView& pv = run.pv;
    if (!pv.lighting) {
        pv.lighting = std::make_unique<PerView::Lighting>();
        std::string why;
        if (!pv.lighting->grid.create(why)) throw std::runtime_error("light grid: " + why); // built at init
    }
    pv.lighting->resize(glm::ivec2(std::max(1, run.target.viewport.z), std::max(1, run.target.viewport.w)));
    gl::StateScope& state = run.state.emplace();
    const glm::ivec2 size = pv.lighting->size;
    beginPass(state, PassTarget::whole(pv.lighting->fbo.get(), uint32_t(size.x), uint32_t(size.y)));
    setDrawState(state);
    scene_.bindForDraw();
    run.view.bindUniforms();
    state.useProgram(depthProgram_.get());
    state.bindVertexArray(vao_.get());
    run.open = PassRun::Open::Depth;
    run.rebind = false;
    return state;
}

gl::StateScope& IndirectRenderer::openColor(PassRun& run) {
    if (run.open == PassRun::Open::Color) return *run.state;
    closeTarget(run);
    gl::StateScope& state = run.state.emplace();
    beginPass(state, run.target);
    setDrawState(state);
    scene_.bindForDraw();
    run.view.bindUniforms();
    state.useProgram(program_.get());
    if (lightsTiled_) {
        run.pv.lighting->grid.bindForDraw();
        glUniform2i(gpu::kLocViewportOrigin, run.target.viewport.x, run.target.viewport.y);
    }
    if (shadows_.enabled()) shadows_.bindForShading(*run.pv.shadows);
    state.bindVertexArray(vao_.get());
    run.open = PassRun::Open::Color;
    run.rebind = false;
    return state;
}

void IndirectRenderer::closeTarget(PassRun& run) {
    if (run.open == PassRun::Open::Color && shadows_.enabled()) shadows_.unbind();
    run.state.reset();
    run.open = PassRun::Open::None;
}

void IndirectRenderer::rebindForDraw(PassRun& run) {
    if (!run.rebind) return;
    scene_.bindForDraw();
    run.view.bindUniforms();
    run.rebind = false;
}

// The pre-pass depth of the solid buckets (blended objects are drawn over what is behind them, not in the depth):
// Depth, the view's commands (with occlusion: the early set, the pyramid's source); LateDepth, the late set.
void IndirectRenderer::depthPass(PassRun& run, Pass pass) {
    PassClock clock(frame_.timer, run.view, pass, run.stats, &StageTimes::submit);
    gl::StateScope& state = openDepth(run);
    rebindForDraw(run);
    const BucketMask solid = solidBuckets(run.mask);
    if (pass == Pass::Depth)
        source_->submit(submitContext(state), scene_, *run.pv.commands, solid, run.stats.counters.drawCalls, false);
    else
        gpuCull_->submitOutputs(submitContext(state), scene_, run.pv.occlusion->lateOutputs(), solid,
                                run.stats.counters.drawCalls);
}

void IndirectRenderer::lightGridPass(PassRun& run) {
    PassClock clock(frame_.timer, run.view, Pass::Lights, run.stats, &StageTimes::submit);
    scene_.bindForDraw(); // the LightRecords
    run.view.bindUniforms();
    const bool hasBlend = scene_.findBucket(Bucket::Blend) != nullptr && run.mask.has(Bucket::Blend);
    run.pv.lighting->grid.build(run.pv.lighting->depth.get(), scene_.lights().count(), hasBlend, run.view.view(),
                                frame_.frame);
}

// Draw: the view's commands for the solid buckets, lines and points (with occlusion: the early set); LateDraw: the
// late set's; Blended: the blended bucket, from the view's commands or (occlusion) the late set, which holds every
// visible blended object.
void IndirectRenderer::colorPass(PassRun& run, Pass pass) {
    PassClock clock(frame_.timer, run.view, pass, run.stats, &StageTimes::submit);
    gl::StateScope& state = openColor(run);
    rebindForDraw(run);
    const SubmitContext ctx = submitContext(state);
    uint64_t& draws = run.stats.counters.drawCalls;
    const BucketMask mask = pass == Pass::Blended ? BucketMask::of(Bucket::Blend) : opaqueBuckets(run.mask);
    const bool fromLateSet = pass == Pass::LateDraw || (pass == Pass::Blended && occlusion_);
    if (fromLateSet)
        gpuCull_->submitOutputs(ctx, scene_, run.pv.occlusion->lateOutputs(), mask, draws);
    else // finish: the view's last submission this frame
        source_->submit(ctx, scene_, *run.pv.commands, mask, draws, pass == Pass::Blended || !run.has(Pass::Blended));
}

void IndirectRenderer::overlayPass(PassRun& run) {
    PassClock clock(frame_.timer, run.view, Pass::Overlay, run.stats, &StageTimes::submit);
    overlay_.draw(run.view, run.target, shadows_, shadows_.enabled() ? run.pv.shadows.get() : nullptr);
}

} // namespace breach
