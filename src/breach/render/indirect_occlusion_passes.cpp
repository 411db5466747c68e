// The GPU-driven renderer's occlusion passes (--cull occlusion), between a view's early set and its late set: the
// depth pyramid from the early set's depth, then the late cull phase against it. Both time into the cull stage.
#include "breach/render/indirect_renderer.h"

#include "breach/gl/diagnostics.h"
#include "breach/render/indirect_view.h"
#include "breach/render/pass_clock.h"

namespace breach {

// The pyramid's source: the Forward+ pre-pass depth (the viewport's size) where the view has one, else the colour
// target's depth; a target whose depth cannot be read draws every object in the frustum (warned once).
void IndirectRenderer::hizPass(PassRun& run) {
    PassClock clock(frame_.timer, run.view, Pass::Hiz, run.stats, &StageTimes::cull);
    ViewOcclusion& occ = *run.pv.occlusion;
    if (lightsTiled_) {
        occ.buildFromTexture(run.pv.lighting->depth.get(), uint32_t(std::max(1, run.target.viewport.z)),
                             uint32_t(std::max(1, run.target.viewport.w)));
    } else {
        std::string why;
        if (!occ.buildFromTarget(run.target, why) && !run.pv.warnedNoPyramid) {
            run.pv.warnedNoPyramid = true;
            warn("view " + run.view.name() + ": no occlusion culling (" + why +
                 "); every object in the frustum is drawn");
        }
    }
}

// The objects the early phase did not draw, tested against the pyramid, into the late outputs (with every visible
// blended object); they hold the frame's counters, read back late (collectLateCounters).
void IndirectRenderer::lateCullPass(PassRun& run) {
    PassClock clock(frame_.timer, run.view, Pass::LateCull, run.stats, &StageTimes::cull);
    ViewOcclusion& occ = *run.pv.occlusion;
    scene_.bindForCull();
    run.view.bindUniforms();
    const OcclusionPhase late = occ.late(blendFirstSlot(), GpuCullSource::outputs(*run.pv.commands));
    gpuCull_->culler().dispatch(scene_, occ.lateOutputs(), true, options_.lodErrorPx, frame_.frame, &late);
    run.pv.lateReady = true;
    run.rebind = true; // the cull bound its own buffers at the shared points
}

} // namespace breach
