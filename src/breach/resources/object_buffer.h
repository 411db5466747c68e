// Object records on the GPU, in two device buffers the cull and vertex shaders read: per object a 48-byte transform
// (gpu::ObjectTransform, the part that moves) and a 16-byte ObjectInfo (mesh, material, flags; written at creation,
// its flags again when a transform's finiteness changes). Transforms come through a persistently mapped,
// fence-guarded upload ring (StreamRing: one slice more than the frames in flight). Only changed objects are
// written: a few changes go as (index, flags, transform) updates that object_scatter.comp moves into place; when
// (nearly) everything changed the whole array is written into the slice, sequentially and split over the renderer's
// frame pool (platform::uploadThreads sizes it), and copied on the GPU with one call.
#pragma once

#include "breach/gl/handles.h"
#include "breach/platform/task_pool.h"
#include "breach/resources/stream_ring.h"
#include "breach/scene/world.h"
#include "shared/gpu_records.h"

#include <vector>

namespace breach {

// The record the shaders read for one object: rows of the 3x4 affine, translation made relative to anchor in
// double (what packTransforms writes in bulk). false when it is not finite (the record is then zeros).
bool makeObjectTransform(const AffineTransform& world, const glm::dvec3& anchor, gpu::ObjectTransform& out);

// The one warning a renderer gives for a scene with objects it cannot draw.
std::string undrawableWarning(size_t objects);

class ObjectBuffer {
public:
    // infos: per scene object, its GPU mesh and material ids, its mesh's UV format (kUv*) and the flags that never
    // change (kObjectUnlit); kObjectSkip is this buffer's to set. pool: the renderer's frame pool the full upload
    // is split over (kept; it outlives this buffer), or null: one thread.
    bool create(const World& world, std::vector<gpu::ObjectInfo> infos, platform::TaskPool* pool, std::string& why);
    // Uploads what changed since the last call (everything on the first, or when the anchor moved). Returns the
    // number of records written. Objects with non-finite transforms are flagged kObjectSkip (never drawn); the
    // first upload that finds any raises one warning for the scene.
    uint32_t upload(const World& world, const glm::dvec3& anchor);
    void bind() const;
    // Objects whose transform is not finite now (as the last upload found them).
    uint32_t skippedObjects() const { return skipped_; }
    GLuint buffer() const { return transforms_.get(); }
    GLuint infoBuffer() const { return infos_.get(); } // ObjectInfo[] (tests read the flags back)
    // Bytes written to the upload ring so far: what the per-frame object update costs in CPU -> GPU traffic.
    uint64_t bytesUploaded() const { return ring_.bytesWritten(); }
    // Threads the last full upload ran on.
    unsigned lastThreads() const { return lastThreads_; }

private:
    void writeFlags(uint32_t first, uint32_t end);

    gl::Buffer transforms_, infos_;
    StreamRing ring_;
    gl::Program scatter_;
    platform::TaskPool* pool_ = nullptr; // the renderer's
    unsigned lastThreads_ = 1;
    bool first_ = true, warned_ = false;
    glm::dvec3 anchor_{0.0};
    uint32_t count_ = 0, skipped_ = 0;
    std::vector<gpu::ObjectInfo> info_; // what infos_ holds
    std::vector<uint8_t> finite_;       // per object, 1 = finite: what infos_' flags say
    std::vector<uint8_t> scratch_;      // the full upload's new finiteness, swapped into finite_
};

} // namespace breach
