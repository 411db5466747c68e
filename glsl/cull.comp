#version 450 core
// Cull pass 1 of 3: frustum-test every cull slot; rank visible slots inside the workgroup (shared-memory scan)
// and count them per workgroup. In MDI mode (no indirect_parameters) it writes every slot's command directly,
// with instanceCount 0 for culled objects, and passes 2 and 3 are skipped.
#include "cull_common.glsl"

layout(local_size_x = kCullGroupSize) in;
layout(std430, binding = kCullListBinding) readonly buffer CullList { uint cullList[]; };
layout(std430, binding = kSlotPrefixBinding) writeonly buffer SlotRank { uint slotRank[]; };
layout(std430, binding = kGroupCountBinding) writeonly buffer GroupCount { uint groupCount[]; };
layout(std430, binding = kCommandBinding) writeonly buffer Commands { DrawCommand commands[]; };
layout(std430, binding = kStatsBinding) buffer Stats { CullStats stats; };

layout(location = kLocSlotCount) uniform uint u_slotCount;
layout(location = kLocCullEnabled) uniform uint u_cullEnabled;
layout(location = kLocDirectWrite) uniform uint u_directWrite; // 1: MDI rung
layout(location = kLocLodErrorPx) uniform float u_lodErrorPx;  // 0: level 0 always

shared uint s_scan[kCullGroupSize];
shared uint s_tris[kCullGroupSize];

void main() {
    uint slot = gl_GlobalInvocationID.x;
    uint lid = gl_LocalInvocationID.x;
    uint object = slot < u_slotCount ? cullList[slot] : kNoObject;
    bool visible = false;
    uint tris = 0u, level = 0u;
    uvec2 range = uvec2(0u);
    MeshRecord m;
    if (object != kNoObject) {
        ObjectRecord o = objects[object];
        m = meshes[o.ids.x];
        ObjectSphere b = objectSphere(o, m);
        visible = (o.ids.z & kObjectSkip) == 0u && m.range.y > 0u && (u_cullEnabled == 0u || objectVisible(o, m, b));
        if (visible) level = chooseLod(m, b, u_lodErrorPx);
        range = lodRange(m, level);
        tris = visible ? range.y / 3u : 0u;
    }
    if (u_directWrite != 0u && slot < u_slotCount) {
        if (object != kNoObject) commands[slot] = DrawCommand(range.y, visible ? 1u : 0u, range.x, m.range.z, object);
        else commands[slot] = DrawCommand(0u, 0u, 0u, 0u, 0u);
    }
    // Inclusive Hillis-Steele scan of visibility (and a plain sum of triangles) across the workgroup.
    s_scan[lid] = visible ? 1u : 0u;
    s_tris[lid] = tris;
    barrier();
    for (uint off = 1u; off < kCullGroupSize; off <<= 1) {
        uint v = lid >= off ? s_scan[lid - off] : 0u;
        uint t = lid >= off ? s_tris[lid - off] : 0u;
        barrier();
        s_scan[lid] += v;
        s_tris[lid] += t;
        barrier();
    }
    if (slot < u_slotCount) slotRank[slot] = visible ? (s_scan[lid] - 1u) | (level << kRankLodShift) : kNoObject;
    if (lid == kCullGroupSize - 1u) {
        groupCount[gl_WorkGroupID.x] = s_scan[lid];
        atomicAdd(stats.visible, s_scan[lid]);
        atomicAdd(stats.triangles, s_tris[lid]);
    }
}
