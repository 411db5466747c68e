// The passes a view's frame is made of, and their names: a renderer builds each view's list from what the scene
// and options ask for (IndirectRenderer::viewPasses, DirectRenderer::viewPasses) and runs it in order. Each pass
// times itself under the GPU timer scope "<pass>.<view>" (ViewGpu::scope), the name the frame report's `passes`
// lists. A new pass (skinning, environment prefilter, MSAA resolve, tone map, cluster cull) is one more entry.
#pragma once

#include <cstddef>
#include <cstdint>

namespace breach {

enum class Pass : uint8_t {
    Cull,      // the view's cull (with occlusion: its early phase, last frame's visible objects)
    Shadows,   // the shadow views' culls and depth draws into the atlas
    Depth,     // Forward+ depth pre-pass of the solid buckets (with occlusion: the early set)
    Hiz,       // occlusion: the depth pyramid from the early set's depth
    LateCull,  // occlusion: the late cull phase against the pyramid
    LateDepth, // occlusion with Forward+: the late set's solids into the pre-pass depth
    Lights,    // Forward+ light grid from the pre-pass depth
    Draw,      // the solid buckets (with occlusion: the early set)
    LateDraw,  // occlusion: the late set's solids
    Blended,   // the blended bucket, back to front, over the solids
    Overlay,   // debug drawings over the frame: the shadow atlas view, the view's debug lines
};
constexpr size_t kPassCount = size_t(Pass::Overlay) + 1;

// "cull", "shadows", "depth", "hiz", "cull-late", "depth-late", "lights", "draw", "draw-late", "blend", "overlay".
const char* passName(Pass p);

} // namespace breach
