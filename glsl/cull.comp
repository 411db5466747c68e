#version 450 core
// Cull pass 1 of 3: frustum-test every cull slot; rank visible slots inside the workgroup (shared-memory scan)
// and count them per workgroup. In MDI mode (no indirect_parameters) it writes every slot's command directly,
// with instanceCount 0 for culled objects, and passes 2 and 3 are skipped.
// Built a second time with CULL_OCCLUSION 1 for the two occlusion phases (render/occlusion.h): early keeps the
// frustum-visible solid objects that last frame's history says were visible; late tests every frustum-visible
// object against the view's Hi-Z pyramid, writes this frame's history and keeps the visible ones early did not
// draw (blended objects: every visible one, as they are drawn after the solids).
#include "cull_common.glsl"
#ifndef CULL_OCCLUSION
#define CULL_OCCLUSION 0
#endif
#if CULL_OCCLUSION
#include "occlusion.glsl"
#endif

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
#if CULL_OCCLUSION
layout(std430, binding = kHistoryBinding) readonly buffer History { uint history[]; };          // last frame's
layout(std430, binding = kHistoryOutBinding) writeonly buffer HistoryOut { uint historyOut[]; }; // this frame's
layout(location = kLocCullPhase) uniform uint u_phase;          // kCullPhaseEarly or kCullPhaseLate
layout(location = kLocBlendFirstSlot) uniform uint u_blendFirstSlot; // slots from here on are blended objects
layout(location = kLocHizLevels) uniform int u_hizLevels;       // late: the pyramid's levels (0: no pyramid)
layout(binding = kHizPyramidUnit) uniform sampler2D u_pyramid;
shared uint s_occluded;
#endif

shared uint s_scan[kCullGroupSize];
shared uint s_tris[kCullGroupSize];

void main() {
    uint slot = gl_GlobalInvocationID.x;
    uint lid = gl_LocalInvocationID.x;
    uint object = slot < u_slotCount ? cullList[slot] : kNoObject;
#if CULL_OCCLUSION
    if (lid == 0u) s_occluded = 0u;
    barrier();
#endif
    bool visible = false;
    uint tris = 0u, level = 0u;
    uvec2 range = uvec2(0u);
    MeshRecord m;
    if (object != kNoObject) {
        ObjectTransform o = objects[object];
        ObjectInfo info = objectInfos[object];
        m = meshes[info.mesh];
        ObjectSphere b = objectSphere(o, m);
        visible = (info.flags & kObjectSkip) == 0u && m.range.y > 0u && (u_cullEnabled == 0u || objectVisible(o, m, b));
#if CULL_OCCLUSION
        bool blended = slot >= u_blendFirstSlot;
        bool drawnEarly = !blended && history[object] != 0u;
        if (u_phase == kCullPhaseEarly) {
            visible = visible && drawnEarly;
        } else {
            bool hidden = false;
            if (visible && u_hizLevels > 0) {
                vec3 bc = transformPoint(o, 0.5 * (m.aabbMin.xyz + m.aabbMax.xyz), b.rel);
                vec3 h = 0.5 * (m.aabbMax.xyz - m.aabbMin.xyz);
                vec3 e = vec3(dot(abs(o.row0.xyz), h), dot(abs(o.row1.xyz), h), dot(abs(o.row2.xyz), h)) * (1.0 + 1e-5);
                e += 1e-5 * (length(bc) + length(view.eyeFromAnchor.xyz)); // bc's rounding, as the frustum test
                hidden = boxOccluded(bc, e, view.viewProj, ivec2(view.params.zw), u_pyramid, u_hizLevels);
            }
            historyOut[object] = visible && !hidden ? 1u : 0u;
            if (visible && hidden && !drawnEarly) atomicAdd(s_occluded, 1u);
            visible = visible && !hidden && !drawnEarly;
        }
#endif
        if (visible) level = chooseLod(m, b, u_lodErrorPx);
        range = lodRange(m, level);
        tris = visible && m.range.w == kTopologyTriangles ? range.y / 3u : 0u;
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
#if CULL_OCCLUSION
        if (s_occluded != 0u) atomicAdd(stats.occluded, s_occluded);
#endif
    }
}
