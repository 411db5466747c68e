// Two-phase Hi-Z occlusion culling, one view's state (the GPU-driven renderer keeps one per view with
// --cull occlusion). A frame of the view:
//   early  cull: frustum-visible solid objects that were visible in the view's last frame (history) -> draw them
//   hiz    the view's depth after that draw (the target's, copied; or the Forward+ pre-pass's own) -> a pyramid
//   late   cull: every frustum-visible object against the pyramid -> this frame's history; draw the visible ones
//          early did not draw, and every visible blended object (blended objects are drawn after the solids)
// The image never depends on the history: the pyramid holds only depth of objects this frame draws, so anything
// in front of it is drawn by one phase or the other; the history only decides how much the early phase draws.
// First frame, camera cuts (a teleport, a resize) and scene changes therefore need no special case to be right
// (they cost one frame of extra late draws); a new object count clears the history (nothing drawn early).
// History is double-buffered (read last frame's, write this frame's), so a view drawn twice in a frame, or
// drawn again without a new cull ("freeze culling"), reads the same history each time.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/depth_pyramid.h"
#include "breach/render/gpu_cull.h"
#include "breach/render/pass_target.h"

#include <string>

namespace breach {

class ViewOcclusion {
public:
    bool create(std::string& why); // the pyramid's program
    // A new frame's cull: swaps the history buffers (this frame reads what the last one wrote); objects: the
    // scene's object count (a change clears both).
    void beginFrame(uint32_t objects);
    // The phase descriptions GpuCuller::dispatch takes. blendFirstSlot: the blended bucket's first slot, or the
    // slot count when the scene has none.
    OcclusionPhase early(uint32_t blendFirstSlot) const;
    OcclusionPhase late(uint32_t blendFirstSlot, const CullOutputs& earlyOutputs) const;

    // The pyramid from a depth texture of the view's size (the Forward+ pre-pass's).
    void buildFromTexture(GLuint depthTexture, uint32_t width, uint32_t height);
    // The pyramid from the depth of target's viewport (copied first). False (and no pyramid: the late phase then
    // finds nothing occluded) where it cannot be copied: no depth buffer, or a multisampled one; why says which.
    bool buildFromTarget(const PassTarget& target, std::string& why);

    CullOutputs& lateOutputs() { return late_; }
    const CullOutputs& lateOutputs() const { return late_; }
    const DepthPyramid& pyramid() const { return pyramid_; }
    bool hasPyramid() const { return pyramidValid_; }
    GLuint historyBuffer(bool current) const { return history_[current ? cur_ : 1 - cur_].get(); }
    uint32_t objects() const { return objects_; }

private:
    DepthPyramid pyramid_;
    bool pyramidValid_ = false;
    CullOutputs late_;
    gl::Buffer history_[2];
    int cur_ = 0;
    uint32_t objects_ = ~0u;
    // The copy of a target's depth (format of the target's depth attachment, the viewport's size).
    gl::Texture depth_;
    gl::Framebuffer depthFbo_;
    GLenum depthFormat_ = 0;
    glm::ivec2 depthSize_{0, 0};
};

} // namespace breach
