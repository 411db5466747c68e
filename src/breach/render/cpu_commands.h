// The CPU-side comparison variants of the GPU-driven renderer (same GpuScene, same shaders): "mdi-cpu" culls on
// the CPU and writes DrawElementsIndirectCommands into a persistently mapped ring for one
// glMultiDrawElementsIndirect per bucket (AZDO style); "instanced" culls on the CPU and issues one instanced draw
// per (bucket, mesh) with the CPU's object list (what a careful conventional renderer does). One CpuCommands per
// view. Blended objects keep their back-to-front order: in "instanced" each is its own one-instance draw.
#pragma once

#include "breach/render/view.h"
#include "breach/resources/gpu_scene.h"
#include "breach/resources/stream_ring.h"
#include "breach/scene/world.h"
#include "shared/gpu_records.h"

#include <vector>

namespace breach {

class CpuCommands {
public:
    struct Draw {            // "instanced": one draw
        uint32_t mesh;       // pool mesh id
        uint32_t listOffset; // first entry in the instance list
        uint32_t instances;
    };
    struct BucketDraws {
        uint64_t commandOffset = 0; // "mdi-cpu": byte offset of the bucket's first command in the ring buffer
        uint32_t commandCount = 0;
        std::vector<Draw> draws;    // "instanced"
    };

    // Culls (unless cull is false) and writes this frame's commands or instance lists for the scene's buckets.
    // order: the slot order of each bucket (blended ones sorted for this view). Returns visible objects and
    // their triangles.
    void build(const World& world, const View& view, const GpuScene& scene,
               const std::array<std::vector<uint32_t>, kBucketCount>& order, bool instanced, bool cull,
               uint64_t& visible, uint64_t& triangles);
    // Call after the draws that read this frame's slice were issued.
    void finish() { ring_.end(written_); }
    const BucketDraws& bucket(size_t k) const { return draws_[k]; }
    bool built() const { return !draws_.empty(); }
    GLuint buffer() const { return ring_.buffer(); }
    size_t sliceOffset() const { return ring_.sliceOffset(); }
    size_t sliceBytes() const { return ring_.sliceBytes(); }

private:
    std::vector<BucketDraws> draws_;
    std::vector<std::vector<uint32_t>> perMesh_;
    std::vector<uint32_t> touchedMeshes_;
    StreamRing ring_;
    size_t written_ = 0;
};

} // namespace breach
