// Monotonic CPU stopwatch for stage times (steady_clock: never jumps with wall-clock changes).
#pragma once

#include <chrono>

namespace breach {

class CpuTimer {
public:
    CpuTimer() : start_(std::chrono::steady_clock::now()) {}
    void reset() { start_ = std::chrono::steady_clock::now(); }
    double ms() const {
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    std::chrono::steady_clock::time_point start_;
};

} // namespace breach
