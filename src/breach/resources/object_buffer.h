// Object records on the GPU: a device buffer the cull and vertex shaders read, fed through a persistently mapped,
// fence-guarded upload ring (StreamRing: one slice more than the frames in flight). Only changed objects are
// written: a few changes go as (index, record) pairs that object_scatter.comp moves into place; when (nearly)
// everything changed the whole array is written into the slice and copied on the GPU with one call.
#pragma once

#include "breach/gl/handles.h"
#include "breach/resources/stream_ring.h"
#include "breach/scene/world.h"
#include "shared/gpu_records.h"

#include <vector>

namespace breach {

// The record the shaders read: translation made relative to anchor in double; kObjectSkip when not finite.
gpu::ObjectRecord makeObjectRecord(const glm::dmat4& world, const glm::dvec3& anchor, uint32_t mesh,
                                   uint32_t material);

// The one warning a renderer gives for a scene with objects it cannot draw.
std::string undrawableWarning(size_t objects);

class ObjectBuffer {
public:
    // meshOfObject/materialOfObject: GPU ids per scene object.
    bool create(const World& world, std::vector<uint32_t> meshOfObject, std::vector<uint32_t> materialOfObject,
                std::string& why);
    // Uploads what changed since the last call (everything on the first, or when the anchor moved). Returns the
    // number of records written. Objects with non-finite transforms are flagged kObjectSkip (never drawn); the
    // first upload that finds any raises one warning for the scene.
    uint32_t upload(const World& world, const glm::dvec3& anchor);
    void bind() const;
    uint32_t skippedObjects() const { return skipped_; }
    GLuint buffer() const { return objects_.get(); }
    // Bytes written to the upload ring so far: what the per-frame object update costs in CPU -> GPU traffic.
    uint64_t bytesUploaded() const { return ring_.bytesWritten(); }

private:
    gl::Buffer objects_;
    StreamRing ring_;
    gl::Program scatter_;
    bool first_ = true, warned_ = false;
    glm::dvec3 anchor_{0.0};
    uint32_t count_ = 0, skipped_ = 0;
    std::vector<uint32_t> mesh_, material_;
};

} // namespace breach
