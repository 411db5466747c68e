#version 450 core
// Index expansion, pass 2 of 2: one workgroup per cull slot copies its command's indices into the bucket's region,
// each as (slot << localBits) | mesh-local vertex, so one indexed draw draws every visible object and the vertex
// shader finds the object (the slot's command) and the vertex from the index alone; equal indices are the same
// vertex of the same object, so the post-transform cache stays correct.
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(local_size_x = 64) in;
layout(std430, binding = kBucketBinding) readonly buffer Buckets { BucketRecord buckets[]; };
layout(std430, binding = kDrawCountBinding) readonly buffer DrawCount { uint drawCount[]; };
layout(std430, binding = kCommandBinding) readonly buffer Commands { DrawCommand commands[]; };
layout(std430, binding = kExpandOffsetBinding) readonly buffer Offsets { uint offsets[]; };
layout(std430, binding = kPoolIndexBinding) readonly buffer PoolIndices { uint poolIndices[]; };
layout(std430, binding = kExpandIndexBinding) writeonly buffer Expanded { uint expanded[]; };
layout(location = kLocSlotCount) uniform uint u_slotCount;
layout(location = kLocBucketCount) uniform uint u_bucketCount;
layout(location = kLocExpandLocalBits) uniform uint u_localBits;
layout(location = kLocExpandRowGroups) uniform uint u_rowGroups;
layout(location = kLocExpandRegions) uniform uvec2 u_regions[kMaxBuckets];

void main() {
    uint slot = gl_WorkGroupID.y * u_rowGroups + gl_WorkGroupID.x;
    if (slot >= u_slotCount) return;
    uint b = 0u;
    for (uint k = 0u; k < u_bucketCount; ++k)
        if (slot >= buckets[k].firstSlot && slot < buckets[k].firstSlot + buckets[k].groupCount * kCullGroupSize) b = k;
    uint local = slot - buckets[b].firstSlot;
    if (local >= min(drawCount[b], buckets[b].capacity)) return;
    DrawCommand c = commands[slot];
    uint at = offsets[slot];
    uvec2 region = u_regions[b];
    for (uint i = gl_LocalInvocationID.x; i < c.count; i += 64u) {
        if (at + i >= region.y) break;
        expanded[region.x + at + i] = (slot << u_localBits) | poolIndices[c.firstIndex + i];
    }
}
