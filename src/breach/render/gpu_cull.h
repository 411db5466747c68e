// GPU culling and draw-command generation for one view: three compute passes over the scene's cull slots
// (test + rank, per-bucket scan, write), DrawElementsIndirectCommand records and one draw count per bucket, all
// in the view's own buffers. Counters come back through a fenced readback ring, a few frames late, never
// stalling, and none is lost: a frame whose slot is needed before its caller collected (the ring full, the layout
// regrown) is read then and kept for the next collect.
#pragma once

#include "breach/gl/handles.h"
#include "breach/resources/gpu_scene.h"
#include "shared/gpu_records.h"

#include <deque>
#include <vector>

namespace breach {

class CullOutputs;

// One phase of the two-phase occlusion cull (render/occlusion.h) for GpuCuller::dispatch.
struct OcclusionPhase {
    bool late = false;          // false: the early phase (last frame's visible solids); true: the late one
    GLuint history = 0;         // uint per object: visible in the view's last frame (read by both phases)
    GLuint historyOut = 0;      // this frame's visibility (written by the late phase)
    GLuint pyramid = 0;         // late: the view's Hi-Z pyramid texture
    uint32_t pyramidLevels = 0; // late: its levels (0: no pyramid, nothing is found occluded)
    uint32_t blendFirstSlot = 0; // slots from here on belong to the blended bucket (the slot count if none)
    const CullOutputs* early = nullptr; // late: the same frame's early outputs, whose counters it adds to
};

struct CullCounters {
    uint64_t frame = 0;
    gpu::CullStats stats{};
};

// A view's cull outputs, sized for a scene's cull layout (regrown when the layout changes).
class CullOutputs {
public:
    // Sized for scene; ownList: the view orders a bucket itself (blended objects back to front from its eye), so
    // it needs its own copy of the scene's slot list.
    void ensure(const GpuScene& scene, bool ownList);
    GLuint commandBuffer() const { return commands_.get(); }
    GLuint drawCountBuffer() const { return drawCounts_.get(); }
    // The slot list the cull reads: the view's own when it has one, else the scene's.
    GLuint list(const GpuScene& scene) const { return ownList_ ? ownList_.get() : scene.cullList(); }
    // Rewrites one bucket's slot order in the view's own list (same objects).
    void reorderBucket(const CullBucket& b, const std::vector<uint32_t>& objects);
    ~CullOutputs();

private:
    friend class GpuCuller;
    const GpuScene* scene_ = nullptr;
    uint32_t slotCount_ = 0;
    gl::Buffer ownList_, slotRank_, groupCount_, groupOffset_, commands_, drawCounts_, stats_, readback_;
    struct Pending {
        uint64_t frame;
        int slot;
        gl::Fence fence;
    };
    static constexpr int kReadbackSlots = 4;
    std::deque<Pending> pending_;
    std::vector<CullCounters> ready_; // read back before the caller collected them (returned by the next collect)
    int nextReadback_ = 0;
    // Waits for every pending readback and keeps its counters in ready_ (before a slot or the ring is reused).
    void drainPending();
    const gpu::CullStats* mapped_ = nullptr;
};

class GpuCuller {
public:
    // directWrite: MDI rung (every slot writes its own command, instanceCount 0 when culled; no draw count).
    // occlusion: also build the two-phase occlusion variant of pass 1.
    bool create(bool directWrite, bool occlusion, std::string& why);
    // Runs the passes into out for frame (scene and view uniforms must be bound). cull=false keeps every object
    // (culling off) but still compacts. lodErrorPx: each visible object draws the coarsest level of its mesh's LOD
    // chain whose projected error stays within this many pixels of the bound view (0: level 0 always).
    // occlusion: one phase of the occlusion cull (culling on): the early phase's counters are not read back, the
    // late phase's are the frame's (early's added in).
    void dispatch(const GpuScene& scene, CullOutputs& out, bool cull, float lodErrorPx, uint64_t frame,
                  const OcclusionPhase* occlusion = nullptr) const;
    // Counters of finished frames, oldest first, each frame once (wait = block for all in flight).
    static std::vector<CullCounters> collect(CullOutputs& out, bool wait);

private:
    bool directWrite_ = false;
    gl::Program cull_, cullOcclusion_, scan_, write_;
};

} // namespace breach
