#version 450 core
// Cull pass 2 of 3: exclusive prefix sum of the per-workgroup counts within each bucket (one workgroup walks
// every bucket in chunks of kCullGroupSize), and the draw count of each bucket. Deterministic: no atomics decide
// order.
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(local_size_x = kCullGroupSize) in;
layout(std430, binding = kBucketBinding) readonly buffer Buckets { BucketRecord buckets[]; };
layout(std430, binding = kGroupCountBinding) readonly buffer GroupCount { uint groupCount[]; };
layout(std430, binding = kGroupOffsetBinding) writeonly buffer GroupOffset { uint groupOffset[]; };
layout(std430, binding = kDrawCountBinding) writeonly buffer DrawCount { uint drawCount[]; };
layout(std430, binding = kStatsBinding) buffer Stats { CullStats stats; };

layout(location = kLocBucketCount) uniform uint u_bucketCount;

shared uint s_scan[kCullGroupSize];
shared uint s_carry;

void main() {
    uint lid = gl_LocalInvocationID.x;
    for (uint b = 0u; b < u_bucketCount; ++b) {
        uint first = buckets[b].firstGroup, count = buckets[b].groupCount;
        if (lid == 0u) s_carry = 0u;
        barrier();
        for (uint base = 0u; base < count; base += kCullGroupSize) {
            uint i = base + lid;
            uint v = i < count ? groupCount[first + i] : 0u;
            s_scan[lid] = v;
            barrier();
            for (uint off = 1u; off < kCullGroupSize; off <<= 1) {
                uint t = lid >= off ? s_scan[lid - off] : 0u;
                barrier();
                s_scan[lid] += t;
                barrier();
            }
            if (i < count) groupOffset[first + i] = s_carry + s_scan[lid] - v;
            barrier();
            if (lid == kCullGroupSize - 1u) s_carry += s_scan[lid];
            barrier();
        }
        if (lid == 0u) {
            uint capacity = buckets[b].capacity;
            drawCount[b] = min(s_carry, capacity);
            if (s_carry > capacity) atomicAdd(stats.overflow, s_carry - capacity);
        }
        barrier();
    }
}
