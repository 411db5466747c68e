#version 450 core
// Cull pass 3 of 3: every visible slot writes its draw command at bucket base + group offset + rank, so the
// command buffer is in object order within each bucket and identical run to run.
#include "shared/constants.h"
#include "shared/gpu_records.h"
#include "mesh_lod.glsl"

layout(local_size_x = kCullGroupSize) in;
layout(std430, binding = kObjectInfoBinding) readonly buffer ObjectInfos { ObjectInfo objectInfos[]; };
layout(std430, binding = kMeshBinding) readonly buffer Meshes { MeshRecord meshes[]; };
layout(std430, binding = kBucketBinding) readonly buffer Buckets { BucketRecord buckets[]; };
layout(std430, binding = kCullListBinding) readonly buffer CullList { uint cullList[]; };
layout(std430, binding = kSlotPrefixBinding) readonly buffer SlotRank { uint slotRank[]; };
layout(std430, binding = kGroupOffsetBinding) readonly buffer GroupOffset { uint groupOffset[]; };
layout(std430, binding = kCommandBinding) writeonly buffer Commands { DrawCommand commands[]; };

layout(location = kLocSlotCount) uniform uint u_slotCount;
layout(location = kLocBucketCount) uniform uint u_bucketCount;

void main() {
    uint slot = gl_GlobalInvocationID.x;
    if (slot >= u_slotCount) return;
    uint entry = slotRank[slot];
    if (entry == kNoObject) return;
    uint rank = entry & kRankMask, level = entry >> kRankLodShift; // the level pass 1 chose
    uint group = gl_WorkGroupID.x;
    uint b = 0u;
    for (uint k = 0u; k < u_bucketCount; ++k)
        if (group >= buckets[k].firstGroup && group < buckets[k].firstGroup + buckets[k].groupCount) b = k;
    uint local = groupOffset[group] + rank;
    if (local >= buckets[b].capacity) return; // counted as overflow by pass 2
    uint object = cullList[slot];
    MeshRecord m = meshes[objectInfos[object].mesh];
    uvec2 range = lodRange(m, level);
    commands[buckets[b].firstSlot + local] = DrawCommand(range.y, 1u, range.x, m.range.z, object);
}
