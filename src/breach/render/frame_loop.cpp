// The frame loop.
#include "breach/render/frame_loop.h"

#include "breach/gl/diagnostics.h"
#include "breach/gl/loader.h"
#include "breach/profile/cpu_timer.h"
#include "breach/resources/stream_ring.h"
#include "shared/constants.h"

namespace breach {

const glm::dvec3& AnchorTracker::follow(const glm::dvec3& eye) {
    if (!set_ || glm::length(eye - anchor_) > kRebaseDistance) {
        anchor_ = eye;
        set_ = true;
    }
    return anchor_;
}

void FramePacer::endFrame() {
    if (n_ <= 0) return;
    gl::Fence f;
    f.insert();
    fences_.push_back(std::move(f));
    while (int(fences_.size()) > n_) pop();
}

void FramePacer::drain() {
    while (!fences_.empty()) pop();
}

void FramePacer::pop() {
    waitFence(fences_.front().get(), StreamRing::kWaitNs, "frame pacing");
    fences_.pop_front();
}

FrameLoop::FrameLoop(Renderer& renderer, GpuTimer* timer, int framesInFlight)
    : renderer_(renderer), timer_(timer && timer->enabled() ? timer : nullptr), pacer_(framesInFlight) {}

FrameRecord FrameLoop::render(World& world, uint64_t frame, const std::vector<ViewPass>& views) {
    FrameRecord rec;
    rec.frame = frame;
    CpuTimer total;
    if (timer_) {
        timer_->beginFrame(frame);
        timer_->begin("frame");
    }
    // GL calls of the passes (their own timer scopes included), not of the frame scope or the pacing.
    const uint64_t calls0 = gl::callCount();
    FrameContext ctx;
    ctx.frame = frame;
    ctx.anchor = views.empty() ? anchor_.anchor() : anchor_.follow(views[0].view->view().eye);
    ctx.timer = timer_;

    FrameStats frameStats;
    renderer_.updateScene(world, ctx, frameStats);
    world.clearChanges(); // uploaded: the next frame starts from no changes
    for (size_t k = 0; k < views.size(); ++k) {
        FrameStats viewStats; // counters per view; times add up over the frame
        if (views[k].cull) renderer_.cull(world, *views[k].view, viewStats);
        renderer_.draw(world, *views[k].view, views[k].target, views[k].buckets, viewStats);
        frameStats.times.package += viewStats.times.package;
        frameStats.times.cull += viewStats.times.cull;
        frameStats.times.submit += viewStats.times.submit;
        frameStats.times.shadows += viewStats.times.shadows;
        frameStats.counters.drawCalls += viewStats.counters.drawCalls;
        frameStats.passes.insert(frameStats.passes.end(), viewStats.passes.begin(), viewStats.passes.end());
        ViewCounts& vc = rec.views[views[k].view->name()];
        vc.visible = viewStats.counters.visible;
        vc.triangles = viewStats.counters.triangles;
        vc.counted = viewStats.counters.cullCounted;
        vc.shadows = viewStats.shadows;
        if (k == 0) {
            rec.mainView = views[k].view->name();
            frameStats.counters.visible = viewStats.counters.visible;
            frameStats.counters.triangles = viewStats.counters.triangles;
            frameStats.counters.cullCounted = viewStats.counters.cullCounted;
        }
    }
    frameStats.counters.glCalls = gl::callCount() - calls0;
    rec.cpu = frameStats.times;
    rec.cpu.cpuTotal = total.ms();
    if (timer_) timer_->end("frame");
    pacer_.endFrame();
    rec.counters = frameStats.counters;
    rec.passes = std::move(frameStats.passes);
    return rec;
}

uint64_t FrameLoop::collect(FrameReport& report, const std::vector<ViewGpu*>& views, bool wait) {
    uint64_t overflow = 0;
    if (timer_)
        for (auto& [frame, passes] : timer_->collect(wait)) report.setGpu(frame, passes);
    for (ViewGpu* v : views)
        for (const LateCounters& c : renderer_.collectLateCounters(*v, wait)) {
            if (c.hasCull) report.setLate(c.frame, c.view, c.visible, c.triangles, c.occluded);
            if (c.hasShadowCasters) report.setLateShadowCasters(c.frame, c.view, c.shadowCasters, c.shadowCasterTriangles);
            if (c.hasLightGrid) {
                report.setLateLights(c.frame, c.view, c.lights);
                // Once per view: a scene whose lights crowd some tiles does so every frame (the report counts each).
                if (c.lights.dropped && warnedLightDrops_.insert(c.view).second)
                    warn("frame " + std::to_string(c.frame) + ", view " + c.view + ": " +
                         std::to_string(c.lights.dropped) + " light(s) reaching a tile were dropped (" +
                         std::to_string(c.lights.tilesOverLimit) + " tiles over the limit of " +
                         std::to_string(gpu::kMaxLightsPerTile) + "; the frame report counts them every frame)");
            }
            if (c.overflow) {
                warn("frame " + std::to_string(c.frame) + ", view " + c.view + ": " + std::to_string(c.overflow) +
                     " draw commands overflowed their bucket");
                overflow += c.overflow;
            }
        }
    return overflow;
}

} // namespace breach
