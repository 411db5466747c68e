// Frustum test of one object, conservative in float: the CPU double-precision reference
// (render/cull_reference.cpp) never finds a visible object that this culls. Margins cover float rounding of the
// camera-relative centre (made from the object's and the eye's float positions relative to the anchor, so relative
// to the larger of |c| and |eye - anchor|) and of the planes (~1e-7 relative each; 1e-5 leaves a wide safety
// factor).
#include "frame_block.glsl"
#include "shared/gpu_records.h"
#include "mesh_lod.glsl"

layout(std430, binding = kObjectBinding) readonly buffer Objects { ObjectTransform objects[]; };
layout(std430, binding = kObjectInfoBinding) readonly buffer ObjectInfos { ObjectInfo objectInfos[]; };
layout(std430, binding = kMeshBinding) readonly buffer Meshes { MeshRecord meshes[]; };

vec3 objectRelativeTranslation(ObjectTransform o) { return vec3(o.row0.w, o.row1.w, o.row2.w) - view.eyeFromAnchor.xyz; }

vec3 transformPoint(ObjectTransform o, vec3 p, vec3 rel) {
    return vec3(dot(o.row0.xyz, p), dot(o.row1.xyz, p), dot(o.row2.xyz, p)) + rel;
}

// An upper bound of the largest singular value of the object's 3x3 (Gershgorin on L^T L): how much it can stretch
// a length. The largest column length alone is too small when the columns are not orthogonal (a sheared transform).
float maxScale(ObjectTransform o) {
    vec3 col0 = vec3(o.row0.x, o.row1.x, o.row2.x), col1 = vec3(o.row0.y, o.row1.y, o.row2.y),
         col2 = vec3(o.row0.z, o.row1.z, o.row2.z);
    float d01 = abs(dot(col0, col1)), d02 = abs(dot(col0, col2)), d12 = abs(dot(col1, col2));
    return sqrt(max(dot(col0, col0) + d01 + d02, max(dot(col1, col1) + d01 + d12, dot(col2, col2) + d02 + d12)));
}

// An object's bounding sphere in camera-relative world space: centre c (from the translation relative to the eye,
// rel) and the transform's stretch bound s (maxScale); computed once per object and read by both tests below.
struct ObjectSphere {
    vec3 rel;
    vec3 c;
    float s;
};

ObjectSphere objectSphere(ObjectTransform o, MeshRecord m) {
    ObjectSphere b;
    b.rel = objectRelativeTranslation(o);
    b.c = transformPoint(o, m.sphere.xyz, b.rel);
    b.s = maxScale(o);
    return b;
}

// The coarsest level of m whose object-space error, stretched by the transform (b.s) and projected at the
// nearest point of the object's bounding sphere, stays within errorPx pixels of this view; 0 (full detail) when
// LOD is off (errorPx 0), the mesh has no chain, or the camera is inside the sphere. Errors are non-decreasing
// along the chain, so the first level over the bound ends the search.
uint chooseLod(MeshRecord m, ObjectSphere b, float errorPx) {
    uint levels = m.lod.y;
    if (levels == 0u || !(errorPx > 0.0)) return 0u;
    float pixelsPerUnit = view.lod.x;
    if (view.lod.y != 0.0) {
        float nearest = length(b.c) - m.sphere.w * b.s * (1.0 + 1e-5);
        if (!(nearest > view.lod.z) || !(nearest > 0.0)) return 0u;
        pixelsPerUnit /= nearest;
    }
    uint chosen = 0u;
    for (uint k = 0u; k < levels; ++k) {
        if (!(meshLods[m.lod.x + k].error * b.s * pixelsPerUnit <= errorPx)) break;
        chosen = k + 1u;
    }
    return chosen;
}

bool objectVisible(ObjectTransform o, MeshRecord m, ObjectSphere b) {
    vec3 rel = b.rel, c = b.c;
    float s = b.s;
    // c is rounded from two float positions relative to the anchor (the object's and the eye's): their size sets
    // its error, not |c|.
    float anchorTerm = length(view.eyeFromAnchor.xyz);
    float margin = 1e-5 * (length(c) + anchorTerm);
    float r = m.sphere.w * s * (1.0 + 1e-5) + margin;
    uint planeCount = view.params.y;
    bool straddles = false;
    for (uint i = 0u; i < planeCount; ++i) {
        float d = dot(view.planes[i].xyz, c) + view.planes[i].w;
        if (d < -r) return false;
        straddles = straddles || d < r;
    }
    if (!straddles) return true;
    // The sphere touches a plane: the world-space box (centre + |L| * half extent) is often tighter.
    vec3 bc = transformPoint(o, 0.5 * (m.aabbMin.xyz + m.aabbMax.xyz), rel);
    vec3 h = 0.5 * (m.aabbMax.xyz - m.aabbMin.xyz);
    vec3 e = vec3(dot(abs(o.row0.xyz), h), dot(abs(o.row1.xyz), h), dot(abs(o.row2.xyz), h)) * (1.0 + 1e-5);
    float bmargin = 1e-5 * (length(bc) + anchorTerm);
    for (uint i = 0u; i < planeCount; ++i) {
        vec3 n = view.planes[i].xyz;
        if (dot(n, bc) + view.planes[i].w < -(dot(abs(n), e) + bmargin)) return false;
    }
    return true;
}
