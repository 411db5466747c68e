// What one frame cost and did: CPU milliseconds per stage and the counters a frame report carries. Renderers add
// into these (a frame with several views sums its passes); the frame loop fills the totals.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace breach {

// Counters of one frame, as the frame report carries them.
struct FrameCounters {
    uint64_t glCalls = 0;     // GL entry points called while rendering the frame (loader-counted)
    uint64_t drawCalls = 0;   // glDraw* / glMultiDraw* calls issued
    uint64_t objects = 0;     // objects in the scene
    uint64_t visible = 0;     // objects that passed culling (main view)
    uint64_t triangles = 0;   // triangles submitted for the visible objects (main view)
    uint64_t occluded = 0;    // --cull occlusion: objects in the main view's frustum found hidden, not drawn
    // visible, triangles and occluded hold this frame's values: set by a CPU cull in the frame, or when the GPU
    // cull's counters of the frame arrived (FrameReport::setLate). False: never counted (a frozen view, counters
    // not yet read back); the report writes null, not 0, and its summary leaves the frame out.
    bool cullCounted = false;
};

// CPU milliseconds per stage (frame report names): package = per-view draw packages (CPU ordering of blended
// objects), upload = the once-per-frame scene update, cull and submit summed over the frame's views.
// shadows: the shadow passes of the frame's views (planning, their culls and submits); not in cull or submit.
struct StageTimes {
    double package = 0, upload = 0, cull = 0, submit = 0, shadows = 0, cpuTotal = 0;
};

// One view's shadow passes in a frame (render/shadow_pass.h); ran = false when the view drew no shadow maps.
struct ShadowCounts {
    bool ran = false;
    uint64_t views = 0;       // shadow views (depth passes into the atlas)
    uint64_t lights = 0;      // lights with a shadow map this frame
    uint64_t dropped = 0;     // casting lights in view that got none (atlas full or past the view budget)
    uint64_t atlasTexels = 0; // atlas texels the tiles cover
    bool hasCasters = false;  // casters known: at once on the CPU, a few frames late from the GPU cull
    uint64_t casters = 0, casterTriangles = 0; // objects (and their triangles) drawn into the maps, all views
};

struct FrameStats {
    FrameCounters counters;
    StageTimes times;
    std::vector<std::string> passes; // the passes that ran, in order (GPU timer scope names: "cull.main", ...)
    ShadowCounts shadows;            // of the view (FrameLoop keeps one per view)
};

} // namespace breach
