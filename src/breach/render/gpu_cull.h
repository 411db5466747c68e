// GPU culling and draw-command generation: cull slots grouped by pipeline bucket (each padded to the workgroup
// size), three compute passes (test + rank, per-bucket scan, write), DrawElementsIndirectCommand records and
// one draw count per bucket. Counters come back through a fenced readback ring, a few frames late, never stalling.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/draw_order.h"
#include "breach/render/renderer.h"
#include "shared/gpu_records.h"

#include <array>
#include <deque>
#include <vector>

namespace breach {

struct CullBucket {
    Bucket bucket;
    uint32_t firstSlot = 0;   // multiple of kCullGroupSize; also the bucket's first command
    uint32_t slotCount = 0;   // padded
    uint32_t objectCount = 0; // real objects (the draw's maxdrawcount)
};

struct CullCounters {
    uint64_t frame = 0;
    gpu::CullStats stats{};
};

class GpuCuller {
public:
    // directWrite: MDI rung (every slot writes its own command, instanceCount 0 when culled; no draw count).
    bool create(const std::array<std::vector<uint32_t>, kBucketCount>& bucketObjects, bool directWrite,
                std::string& why);
    // Rewrites one bucket's slot order (same objects; used for back-to-front blended objects each frame).
    void reorderBucket(Bucket b, const std::vector<uint32_t>& objects);
    // Runs the passes for this frame (object, mesh and frame buffers must be bound). cull=false keeps every
    // object (culling off) but still compacts.
    void dispatch(bool cull, uint64_t frame);
    const std::vector<CullBucket>& buckets() const { return buckets_; }
    GLuint commandBuffer() const { return commands_.get(); }
    GLuint drawCountBuffer() const { return drawCounts_.get(); }
    // Counters of finished frames (wait = block for all in flight).
    std::vector<CullCounters> collect(bool wait);
    ~GpuCuller();

private:
    std::vector<CullBucket> buckets_;
    uint32_t slotCount_ = 0, groupCount_ = 0;
    bool directWrite_ = false;
    gl::Program cull_, scan_, write_;
    gl::Buffer cullList_, slotRank_, groupCount_buf_, groupOffset_, commands_, drawCounts_, stats_, readback_;
    struct Pending {
        uint64_t frame;
        int slot;
        gl::Fence fence;
    };
    static constexpr int kReadbackSlots = 4;
    std::deque<Pending> pending_;
    int nextReadback_ = 0;
    const gpu::CullStats* mapped_ = nullptr;
};

} // namespace breach
