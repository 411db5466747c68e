// The frame as data flows through it, in one place for every caller (breach-headless, breach-bench, the tests,
// the viewer): the scene update once (the anchor follows the main view), then each view's cull and draw into
// the target its caller gave, GPU timer scopes per (frame, pass), late counters per (frame, view), and optional
// swap-chain-like pacing.
#pragma once

#include "breach/profile/frame_report.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/renderer.h"

#include <deque>
#include <set>
#include <vector>

namespace breach {

// One view's work in a frame: cull it, then draw the buckets of mask into target. cull = false draws what the
// view's last cull kept, seen from its current camera ("freeze culling" in the viewer: what was culled shows).
struct ViewPass {
    ViewGpu* view = nullptr;
    PassTarget target;
    BucketMask buckets = BucketMask::all();
    bool cull = true;
};

// The object-translation origin of a frame: follows an eye in steps. Once the eye is kRebaseDistance from it,
// the anchor jumps to the eye (and every object record is rewritten once); in between it stays put, so a frame
// costs only the changed records. Float positions within this distance of the anchor resolve ~1e-5 units.
class AnchorTracker {
public:
    static constexpr double kRebaseDistance = 128.0;
    const glm::dvec3& follow(const glm::dvec3& eye);
    const glm::dvec3& anchor() const { return anchor_; }

private:
    glm::dvec3 anchor_{0.0};
    bool set_ = false;
};

// At most n frames queued on the GPU, like a swap chain: the frame after them waits for the oldest's fence.
class FramePacer {
public:
    explicit FramePacer(int framesInFlight) : n_(framesInFlight) {}
    void endFrame();
    void drain();
    ~FramePacer() { drain(); }

private:
    int n_;
    std::deque<gl::Fence> fences_;
    void pop();
};

class FrameLoop {
public:
    // timer: GPU pass times (nullptr: none). framesInFlight > 0 paces frames (see FramePacer).
    explicit FrameLoop(Renderer& renderer, GpuTimer* timer = nullptr, int framesInFlight = 0);

    // Frame `frame` of world: the scene update, then every view in order (views[0] is the main view: its eye
    // moves the anchor, its counters are the frame's). Consumes world's changes (clearChanges). The record has
    // the CPU times and counters; the GPU-driven renderer's visible/triangles come later through collect().
    FrameRecord render(World& world, uint64_t frame, const std::vector<ViewPass>& views);

    // Merges into report what has arrived (GPU times, late counters of views); wait: everything in flight.
    // Returns draw commands that overflowed their bucket (also raised as warnings).
    uint64_t collect(FrameReport& report, const std::vector<ViewGpu*>& views, bool wait);

    const glm::dvec3& anchor() const { return anchor_.anchor(); }

private:
    Renderer& renderer_;
    GpuTimer* timer_;
    std::set<std::string> warnedLightDrops_;
    FramePacer pacer_;
    AnchorTracker anchor_;
};

} // namespace breach
