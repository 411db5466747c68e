#version 450 core
// Cull pass 2 of 3: exclusive prefix sum of the per-workgroup counts within each bucket (one workgroup walks
// every bucket in chunks of 256), and the draw count of each bucket. Deterministic: no atomics decide order.
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(local_size_x = 256) in;
layout(std430, binding = 7) readonly buffer GroupCount { uint groupCount[]; };   // kGroupCountBinding
layout(std430, binding = 8) writeonly buffer GroupOffset { uint groupOffset[]; }; // kGroupOffsetBinding
layout(std430, binding = 10) writeonly buffer DrawCount { uint drawCount[]; };   // kDrawCountBinding
layout(std430, binding = 11) buffer Stats { CullStats stats; };                  // kStatsBinding

layout(location = 0) uniform uint u_bucketCount;
layout(location = 1) uniform uvec4 u_buckets[8]; // kMaxBuckets: x first group, y group count, z command capacity

shared uint s_scan[256];
shared uint s_carry;

void main() {
    uint lid = gl_LocalInvocationID.x;
    for (uint b = 0u; b < u_bucketCount; ++b) {
        uint first = u_buckets[b].x, count = u_buckets[b].y;
        if (lid == 0u) s_carry = 0u;
        barrier();
        for (uint base = 0u; base < count; base += 256u) {
            uint i = base + lid;
            uint v = i < count ? groupCount[first + i] : 0u;
            s_scan[lid] = v;
            barrier();
            for (uint off = 1u; off < 256u; off <<= 1) {
                uint t = lid >= off ? s_scan[lid - off] : 0u;
                barrier();
                s_scan[lid] += t;
                barrier();
            }
            if (i < count) groupOffset[first + i] = s_carry + s_scan[lid] - v;
            barrier();
            if (lid == 255u) s_carry += s_scan[255];
            barrier();
        }
        if (lid == 0u) {
            uint capacity = u_buckets[b].z;
            drawCount[b] = min(s_carry, capacity);
            if (s_carry > capacity) atomicAdd(stats.overflow, s_carry - capacity);
        }
        barrier();
    }
}
