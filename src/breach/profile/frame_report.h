// Frame reports: every frame's stage times and counters, and a summary (median, p95, p99, min, max) per field.
#pragma once

#include "breach/profile/frame_stats.h"

#include <map>
#include <string>
#include <vector>

namespace breach {

// Forward+ light grid of one view (GPU counters, late like the cull counts); absent without point/spot lights.
struct LightGridCounts {
    uint64_t listed = 0;         // light indices written over all tiles
    uint64_t dropped = 0;        // (tile, light) pairs that reached a tile but did not fit its list or the budget
    uint64_t tilesOverLimit = 0; // tiles reached by more lights than one tile's list holds
    uint64_t maxPerTile = 0;     // the most lights that reached one tile
};

struct ViewCounts {
    uint64_t visible = 0, triangles = 0, occluded = 0;
    bool counted = false; // the three above are known for this frame (FrameCounters::cullCounted)
    bool hasLightGrid = false;
    LightGridCounts lights;
    ShadowCounts shadows;
};

struct FrameRecord {
    uint64_t frame = 0;                  // the caller's frame number
    StageTimes cpu;
    std::map<std::string, double> gpuMs; // per pass; empty where the driver has no timer queries
    FrameCounters counters;              // visible/triangles: the main view's
    std::string mainView = "main";
    std::map<std::string, ViewCounts> views; // every view of the frame
    std::vector<std::string> passes;         // the passes that ran, in order
};

struct Stat {
    double median = 0, p95 = 0, p99 = 0, min = 0, max = 0, mean = 0;
};
// Nearest-rank percentiles of values (empty -> zeros).
Stat summarize(std::vector<double> values);

// Process startup of one breach-headless run, ms of a steady clock: what a CI user waits for before the first
// pixel. Stages are disjoint; total also holds what lies between them (arguments, the camera, the timer queries).
struct StartupTimes {
    double open = 0;       // loadScene: import and validation of a glTF, read of a package, or the generator
    double lights = 0;     // the --lights file (0 without one)
    double lods = 0;       // --simplify-lods: LOD chains built at load (0 without)
    double context = 0;    // GL context creation, entry points, debug output
    double renderer = 0;   // render target + Renderer::init, i.e. shader build and scene upload, which init
                           // interleaves (GpuScene::create builds a compute shader between uploads); to glFinish
    double shaders = 0;    // of renderer: the time init spent building programs (gl::programBuildMs)
    double upload = 0;     // of renderer: the rest (target, buffers, textures, the scene's records; to glFinish)
    double firstFrame = 0; // frame 0 through the frame loop, to glFinish (llvmpipe JITs shader variants here)
    double total = 0;      // from the start of main() to the end of the first frame
    // Meshes the GPU-driven renderers' pool uploaded as a package stored them (no conversion) and meshes it encoded
    // from the floats (a glTF, or a package conditioned for the other vertex format); 0 and 0 for direct.
    uint64_t poolMeshesStored = 0, poolMeshesConverted = 0;
};

struct RunInfo {
    std::string scene, renderer, backend, glVersion, glRenderer, cull, path;
    uint32_t width = 0, height = 0;
    bool animate = false;
    float lodErrorPx = 0.0f; // the GPU cull's LOD bound (0: level 0; renderers without a GPU cull draw level 0)
};

class FrameReport {
public:
    void add(const FrameRecord& r) {
        index_[r.frame] = frames_.size();
        frames_.push_back(r);
    }
    // Drops all but the newest n frames (a viewer keeps a window of them, not the whole session).
    void keepLast(size_t n);
    // The run's startup, written as "startup" (JSON) and a line of the text report; absent unless set.
    void setStartup(const StartupTimes& s) {
        startup_ = s;
        hasStartup_ = true;
    }
    // GPU pass times of an earlier frame; passes of one frame may arrive in several batches: merged.
    void setGpu(uint64_t frame, const std::map<std::string, double>& passes);
    // Counters the GPU produced for an earlier frame of one view (GPU-driven renderer), merged in when they arrive.
    void setLate(uint64_t frame, const std::string& view, uint64_t visible, uint64_t triangles, uint64_t occluded = 0);
    void setLateLights(uint64_t frame, const std::string& view, const LightGridCounts& lights);
    void setLateShadowCasters(uint64_t frame, const std::string& view, uint64_t casters, uint64_t triangles);
    const std::vector<FrameRecord>& frames() const { return frames_; }
    // Field by report name: "package", "upload", "cull", "submit", "cpu_total", "gpu.<pass>", "gl_calls", ...
    // over the frames that have it: "visible", "triangles" and "occluded" only where they were counted.
    std::vector<double> series(const std::string& field) const;
    std::string toJson(const RunInfo& info) const;
    // Human-readable table of the summary.
    std::string toText(const RunInfo& info) const;

private:
    std::vector<FrameRecord> frames_;
    std::map<uint64_t, size_t> index_; // frame number -> frames_ index
    StartupTimes startup_;
    bool hasStartup_ = false;
};

// Writes text to path atomically (temporary + rename). false + why.
bool writeFileAtomically(const std::string& path, const std::string& text, std::string& why);

} // namespace breach
