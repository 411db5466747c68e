// Monotonic CPU stopwatch for stage times (steady_clock: never jumps with wall-clock changes). A pass that runs
// another pass inside it (the occlusion late phase inside a draw) pauses its own stopwatch around it, so each
// stage counts only its own time.
#pragma once

#include <chrono>

namespace breach {

class CpuTimer {
public:
    CpuTimer() : start_(std::chrono::steady_clock::now()) {}
    void reset() {
        start_ = std::chrono::steady_clock::now();
        banked_ = 0.0;
        running_ = true;
    }
    void pause() {
        if (!running_) return;
        banked_ += sinceStart();
        running_ = false;
    }
    void resume() {
        if (running_) return;
        start_ = std::chrono::steady_clock::now();
        running_ = true;
    }
    double ms() const { return banked_ + (running_ ? sinceStart() : 0.0); }

private:
    double sinceStart() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }
    std::chrono::steady_clock::time_point start_;
    double banked_ = 0.0;
    bool running_ = true;
};

} // namespace breach
