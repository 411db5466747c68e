#version 450 core
// Index expansion (the expand renderer, the thesis's draw method), pass 1 of 2: per bucket (one workgroup each),
// the exclusive prefix sum of its compacted commands' index counts, so each command knows where its indices go in
// the bucket's region, and the bucket's one indexed draw over them (clamped to the region; the excess counted).
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(local_size_x = kCullGroupSize) in;
layout(std430, binding = kBucketBinding) readonly buffer Buckets { BucketRecord buckets[]; };
layout(std430, binding = kDrawCountBinding) readonly buffer DrawCount { uint drawCount[]; };
layout(std430, binding = kCommandBinding) readonly buffer Commands { DrawCommand commands[]; };
layout(std430, binding = kExpandOffsetBinding) writeonly buffer Offsets { uint offsets[]; };
layout(std430, binding = kExpandDrawBinding) writeonly buffer Draws { DrawCommand draws[]; };
layout(location = kLocExpandRegions) uniform uvec2 u_regions[kMaxBuckets];

shared uint s_scan[kCullGroupSize];
shared uint s_carry;

void main() {
    uint b = gl_WorkGroupID.x, lid = gl_LocalInvocationID.x;
    uint first = buckets[b].firstSlot, count = min(drawCount[b], buckets[b].capacity);
    if (lid == 0u) s_carry = 0u;
    barrier();
    for (uint base = 0u; base < count; base += kCullGroupSize) {
        uint i = base + lid;
        uint v = i < count ? commands[first + i].count : 0u;
        s_scan[lid] = v;
        barrier();
        for (uint off = 1u; off < kCullGroupSize; off <<= 1) {
            uint t = lid >= off ? s_scan[lid - off] : 0u;
            barrier();
            s_scan[lid] += t;
            barrier();
        }
        if (i < count) offsets[first + i] = s_carry + s_scan[lid] - v;
        barrier();
        if (lid == kCullGroupSize - 1u) s_carry += s_scan[lid];
        barrier();
    }
    if (lid == 0u) {
        uvec2 region = u_regions[b];
        uint n = min(s_carry, region.y);
        draws[b] = DrawCommand(n, 1u, region.x, 0u, 0u);
    }
}
