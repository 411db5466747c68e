// A pass's own timing, the same for every pass of every renderer: its CPU time into one stage of the frame's
// StageTimes, its GPU timer scope "<pass>.<view>", and its name appended to the frame's passes when it ends.
#pragma once

#include "breach/profile/cpu_timer.h"
#include "breach/profile/frame_stats.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/view_gpu.h"

namespace breach {

class PassClock {
public:
    PassClock(GpuTimer* timer, const ViewGpu& view, Pass pass, FrameStats& stats, double StageTimes::*stage)
        : name_(view.scope(pass)), scope_(timer, name_.c_str()), stats_(stats), stage_(stage) {}
    ~PassClock() {
        scope_.end();
        stats_.passes.push_back(name_);
        stats_.times.*stage_ += cpu_.ms();
    }
    PassClock(const PassClock&) = delete;
    PassClock& operator=(const PassClock&) = delete;

private:
    const std::string& name_; // the view's, which outlives the pass
    CpuTimer cpu_;
    GpuScope scope_;
    FrameStats& stats_;
    double StageTimes::*stage_;
};

} // namespace breach
