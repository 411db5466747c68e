// Frame reports: every frame's stage times and counters, and a summary (median, p95, p99, min, max) per field.
#pragma once

#include "breach/render/renderer.h"

#include <map>
#include <string>
#include <vector>

namespace breach {

struct FrameRecord {
    StageTimes cpu;
    std::map<std::string, double> gpuMs; // per pass; empty where the driver has no timer queries
    FrameCounters counters;
};

struct Stat {
    double median = 0, p95 = 0, p99 = 0, min = 0, max = 0, mean = 0;
};
// Nearest-rank percentiles of values (empty -> zeros).
Stat summarize(std::vector<double> values);

struct RunInfo {
    std::string scene, renderer, backend, glVersion, glRenderer, cull, path;
    uint32_t width = 0, height = 0;
    bool animate = false;
};

class FrameReport {
public:
    void add(const FrameRecord& r) { frames_.push_back(r); }
    void setGpu(uint64_t frame, const std::map<std::string, double>& passes) {
        // Passes of one frame may arrive in several batches: merge.
        if (frame < frames_.size())
            for (auto& [k, v] : passes) frames_[frame].gpuMs[k] = v;
    }
    // Counters the GPU produced for an earlier frame (GPU-driven renderer), merged in when they arrive.
    void setLate(const Renderer::LateCounters& c) {
        if (c.frame < frames_.size()) {
            frames_[c.frame].counters.visible = c.visible;
            frames_[c.frame].counters.triangles = c.triangles;
        }
    }
    const std::vector<FrameRecord>& frames() const { return frames_; }
    // Field by report name: "package", "upload", "cull", "submit", "cpu_total", "gpu.<pass>", "gl_calls", ...
    std::vector<double> series(const std::string& field) const;
    std::string toJson(const RunInfo& info) const;
    // Human-readable table of the summary.
    std::string toText(const RunInfo& info) const;

private:
    std::vector<FrameRecord> frames_;
};

// Writes text to path atomically (temporary + rename). false + why.
bool writeFileAtomically(const std::string& path, const std::string& text, std::string& why);

} // namespace breach
