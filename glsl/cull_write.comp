#version 450 core
// Cull pass 3 of 3: every visible slot writes its draw command at bucket base + group offset + rank, so the
// command buffer is in object order within each bucket and identical run to run.
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(local_size_x = 256) in; // kCullGroupSize
layout(std430, binding = 2) readonly buffer Objects { ObjectRecord objects[]; };   // kObjectBinding
layout(std430, binding = 3) readonly buffer Meshes { MeshRecord meshes[]; };       // kMeshBinding
layout(std430, binding = 5) readonly buffer CullList { uint cullList[]; };         // kCullListBinding
layout(std430, binding = 6) readonly buffer SlotRank { uint slotRank[]; };         // kSlotPrefixBinding
layout(std430, binding = 8) readonly buffer GroupOffset { uint groupOffset[]; };   // kGroupOffsetBinding
layout(std430, binding = 9) writeonly buffer Commands { uint commands[]; };        // kCommandBinding

layout(location = 0) uniform uint u_slotCount;
layout(location = 1) uniform uint u_bucketCount;
layout(location = 2) uniform uvec4 u_buckets[8]; // x first group, y group count, z command capacity, w first slot

void main() {
    uint slot = gl_GlobalInvocationID.x;
    if (slot >= u_slotCount) return;
    uint rank = slotRank[slot];
    if (rank == kNoObject) return;
    uint group = gl_WorkGroupID.x;
    uint b = 0u;
    for (uint k = 0u; k < u_bucketCount; ++k)
        if (group >= u_buckets[k].x && group < u_buckets[k].x + u_buckets[k].y) b = k;
    uint local = groupOffset[group] + rank;
    if (local >= u_buckets[b].z) return; // counted as overflow by pass 2
    uint dst = u_buckets[b].w + local;
    uint object = cullList[slot];
    MeshRecord m = meshes[objects[object].ids.x];
    commands[dst * 5u + 0u] = m.range.y;
    commands[dst * 5u + 1u] = 1u;
    commands[dst * 5u + 2u] = m.range.x;
    commands[dst * 5u + 3u] = m.range.z;
    commands[dst * 5u + 4u] = object;
}
