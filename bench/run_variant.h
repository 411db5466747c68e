// Runs one renderer variant on one scene for warmup + measured frames and turns the frames into a result row.
#pragma once

#include "results.h"
#include "sweep.h"

#include "breach/gl/loader.h"
#include "breach/image/image.h"
#include "breach/render/target.h"
#include "breach/render/view.h"
#include "breach/scene/scene.h"

namespace bench {

struct FrameCounts {
    uint32_t frames = 0, warmup = 0;
};

struct VariantResult {
    Row row;            // variant's own columns (the caller adds machine, date, GL strings, psnr)
    bool ok = false;    // rendered every frame; image holds the last one
    breach::Image image;
    double seconds = 0; // wall time of the whole run, init included
    std::vector<breach::gl::CallTime> calls; // VariantSpec::glProfile: per entry point over the measured frames
};

// Frames are paced like a swap chain with kFramesInFlight frames queued (a fence per frame), so frame_ms is the
// throughput a presenting application would see: CPU-bound or GPU-bound, whichever is slower.
constexpr int kFramesInFlight = 3;

VariantResult runVariant(const breach::Scene& scene, const breach::View& view, const CaseSpec& c,
                         const VariantSpec& v, FrameCounts counts, breach::RenderTarget& target);

} // namespace bench
