#version 450 core
// Cull pass 1 of 3: frustum-test every cull slot; rank visible slots inside the workgroup (shared-memory scan)
// and count them per workgroup. In MDI mode (no indirect_parameters) it writes every slot's command directly,
// with instanceCount 0 for culled objects, and passes 2 and 3 are skipped.
#include "cull_common.glsl"

layout(local_size_x = 256) in; // kCullGroupSize
layout(std430, binding = 5) readonly buffer CullList { uint cullList[]; };     // kCullListBinding
layout(std430, binding = 6) writeonly buffer SlotRank { uint slotRank[]; };    // kSlotPrefixBinding
layout(std430, binding = 7) writeonly buffer GroupCount { uint groupCount[]; }; // kGroupCountBinding
layout(std430, binding = 9) writeonly buffer Commands { uint commands[]; };    // kCommandBinding, 5 words each
layout(std430, binding = 11) buffer Stats { CullStats stats; };                // kStatsBinding

layout(location = 0) uniform uint u_slotCount;
layout(location = 1) uniform uint u_cullEnabled;
layout(location = 2) uniform uint u_directWrite; // 1: MDI rung

shared uint s_scan[256];
shared uint s_tris[256];

void writeCommand(uint dst, MeshRecord m, uint instances, uint object) {
    commands[dst * 5u + 0u] = m.range.y;
    commands[dst * 5u + 1u] = instances;
    commands[dst * 5u + 2u] = m.range.x;
    commands[dst * 5u + 3u] = m.range.z;
    commands[dst * 5u + 4u] = object;
}

void main() {
    uint slot = gl_GlobalInvocationID.x;
    uint lid = gl_LocalInvocationID.x;
    uint object = slot < u_slotCount ? cullList[slot] : kNoObject;
    bool visible = false;
    uint tris = 0u;
    MeshRecord m;
    if (object != kNoObject) {
        ObjectRecord o = objects[object];
        m = meshes[o.ids.x];
        visible = (o.ids.z & kObjectSkip) == 0u && m.range.y > 0u && (u_cullEnabled == 0u || objectVisible(o, m));
        tris = visible ? m.range.y / 3u : 0u;
    }
    if (u_directWrite != 0u && slot < u_slotCount) {
        if (object != kNoObject) writeCommand(slot, m, visible ? 1u : 0u, object);
        else for (uint k = 0u; k < 5u; ++k) commands[slot * 5u + k] = 0u;
    }
    // Inclusive Hillis-Steele scan of visibility (and a plain sum of triangles) across the workgroup.
    s_scan[lid] = visible ? 1u : 0u;
    s_tris[lid] = tris;
    barrier();
    for (uint off = 1u; off < 256u; off <<= 1) {
        uint v = lid >= off ? s_scan[lid - off] : 0u;
        uint t = lid >= off ? s_tris[lid - off] : 0u;
        barrier();
        s_scan[lid] += v;
        s_tris[lid] += t;
        barrier();
    }
    if (slot < u_slotCount) slotRank[slot] = visible ? s_scan[lid] - 1u : kNoObject;
    if (lid == 255u) {
        groupCount[gl_WorkGroupID.x] = s_scan[255];
        atomicAdd(stats.visible, s_scan[255]);
        atomicAdd(stats.triangles, s_tris[255]);
    }
}
