#version 450 core
// GPU-driven renderer, vertex stage. Pulling (the default): no vertex attributes; the object comes from the draw's
// baseInstance (the cull pass put the object index there), its mesh record from the object's info, the vertex is
// pulled from the mesh pool by gl_VertexID (which already includes the command's baseVertex) and its UV from the
// mesh's UV stream. Attribute fetch (VERTEX_FROM_ATTRIBUTES): the same data through one VAO, below.
#if !OBJECT_FROM_ATTRIBUTE && !OBJECT_FROM_LIST && !EXPANDED_INDICES
#extension GL_ARB_shader_draw_parameters : require
#endif
#include "shared/constants.h"
#include "shared/gpu_records.h" // outside the #if below: the include guard would drop it where the branch is off
#if OBJECT_FROM_ATTRIBUTE
layout(location = kAttribObject) in uint a_object; // instanced attribute over 0..N-1: fetched at baseInstance + 0
#define OBJECT_INDEX a_object
#elif OBJECT_FROM_LIST
// The "instanced" comparison variant: one instanced draw per mesh, objects listed by the CPU.
layout(std430, binding = kInstanceListBinding) readonly buffer InstanceList { uint instanceObjects[]; };
layout(location = kLocListOffset) uniform uint u_listOffset;
#define OBJECT_INDEX instanceObjects[u_listOffset + uint(gl_InstanceID)]
#elif EXPANDED_INDICES
// The expand renderer (render/index_expansion.h): one index stream, each index (slot << localBits) | mesh-local
// vertex; the slot's compacted command names the object and the mesh's base vertex.
layout(std430, binding = kCommandBinding) readonly buffer ExpandedCommands { DrawCommand expandCommands[]; };
layout(location = kLocExpandLocalBits) uniform uint u_localBits;
#define OBJECT_INDEX expandCommands[uint(gl_VertexID) >> u_localBits].baseInstance
#else
#define OBJECT_INDEX uint(gl_BaseInstanceARB)
#endif

#include "cull_common.glsl"
#include "vertex_fetch.glsl"

#if VERTEX_FROM_ATTRIBUTES
// Attribute fetch (--vertex-fetch attributes, render/indirect_renderer.h): the same pool, bound as vertex buffers of
// one VAO (gl_VertexID's baseVertex indexes them), and the object's records as instanced attributes at the
// command's baseInstance. The same values as pulling them, so the same image; no storage-buffer read per vertex.
layout(location = kAttribPosition) in vec3 a_position;
layout(location = kAttribNormal) in vec3 a_normal;
#if VERTEX_HAS_UV
layout(location = kAttribUv) in vec2 a_uv;
#endif
#if VERTEX_HAS_UV1
layout(location = kAttribUv1) in vec2 a_uv1;
#endif
#if VERTEX_HAS_COLOR
layout(location = kAttribColor) in vec4 a_color; // 1 for meshes without COLOR_0
#endif
layout(location = kAttribObjectRow0) in vec4 a_row0;
layout(location = kAttribObjectRow0 + 1) in vec4 a_row1;
layout(location = kAttribObjectRow0 + 2) in vec4 a_row2;
layout(location = kAttribObjectInfo) in uvec4 a_info;
#endif

out vec3 v_position; // camera-relative world (the eye at the origin)
out vec3 v_normal;
out vec2 v_uv;
#if VERTEX_HAS_UV1
out vec2 v_uv1;
#endif
#if VERTEX_HAS_COLOR
out vec4 v_color;
#endif
flat out uint v_object;
flat out uint v_material;
flat out uint v_uvFormat; // the mesh's (ObjectInfo.uvFormat): a slot whose set is kUvNone is not sampled (direct too)
flat out uint v_objectFlags; // ObjectInfo.flags: kObjectUnlit

void main() {
    uint object = OBJECT_INDEX;
#if VERTEX_FROM_ATTRIBUTES
    ObjectTransform o = ObjectTransform(a_row0, a_row1, a_row2);
    ObjectInfo info = ObjectInfo(a_info.x, a_info.y, a_info.z, a_info.w);
    PulledVertex v;
    v.position = a_position;
    v.normal = a_normal;
#if VERTEX_HAS_UV
    v.uv = a_uv;
#else
    v.uv = vec2(0.0);
#endif
#if VERTEX_HAS_UV1
    v.uv1 = a_uv1;
#endif
#if VERTEX_HAS_COLOR
    v.color = a_color;
#endif
#else
    ObjectTransform o = objects[object];
    ObjectInfo info = objectInfos[object];
    MeshRecord m = meshes[info.mesh];
#if EXPANDED_INDICES
    uint vertexIndex = expandCommands[uint(gl_VertexID) >> u_localBits].baseVertex +
                       (uint(gl_VertexID) & ((1u << u_localBits) - 1u));
#else
    uint vertexIndex = uint(gl_VertexID);
#endif
    PulledVertex v = fetchVertex(vertexIndex, m);
#endif
    vec3 p = transformPoint(o, v.position, objectRelativeTranslation(o));
    gl_Position = view.viewProj * vec4(p, 1.0);
    v_position = p;
    // Normals by the cofactor matrix (= inverse transpose * determinant): right for non-uniform and negative
    // scale, and no per-object inverse to store. The sign keeps mirrored objects' normals pointing outwards.
    vec3 c0 = vec3(o.row0.x, o.row1.x, o.row2.x), c1 = vec3(o.row0.y, o.row1.y, o.row2.y),
         c2 = vec3(o.row0.z, o.row1.z, o.row2.z);
    mat3 cof = mat3(cross(c1, c2), cross(c2, c0), cross(c0, c1));
    float det = dot(c0, cross(c1, c2));
    v_normal = (det < 0.0 ? -1.0 : 1.0) * (cof * v.normal);
    v_uv = v.uv;
#if VERTEX_HAS_UV1
    v_uv1 = v.uv1;
#endif
#if VERTEX_HAS_COLOR
    v_color = v.color;
#endif
    v_object = object;
    v_material = info.material;
    v_uvFormat = info.uvFormat;
    v_objectFlags = info.flags;
}
