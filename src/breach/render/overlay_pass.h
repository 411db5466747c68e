// The overlay pass both renderers end a view's frame with, when it has anything to show: the shadow atlas debug
// view (--debug shadow-atlas with shadows on) and the view's debug lines (ViewGpu::setDebugLines). Drawn over the
// finished frame, outside the frame's own state; the line program is built on first use.
#pragma once

#include "breach/render/debug_lines.h"
#include "breach/render/shadow_rig.h"
#include "breach/render/view_gpu.h"

namespace breach {

class OverlayPass {
public:
    // Whether view has something to draw over its frame (shadows: the renderer's rig is enabled).
    static bool wanted(const ViewGpu& view, bool shadows);
    // shadows: the view's shadow state, null without shadows.
    void draw(const ViewGpu& view, const PassTarget& target, const ShadowRig& rig, const ViewShadows* shadows);

private:
    DebugLines lines_;
    bool created_ = false, failed_ = false;
};

} // namespace breach
