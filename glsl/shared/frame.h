// Per-frame and per-view uniforms (std140 UBOs). Every member is 16-byte aligned, so std140 == the C++ layout.
// FrameData is written once per frame by the scene update (what every view of the frame shares); each view has
// its own ViewData (render/view_gpu.h), so a second view in the same frame changes nothing the first one reads.
#pragma once
#include "shared/shim.h"

BREACH_NAMESPACE_BEGIN

struct FrameData {       // kFrameBinding
    vec4 sunDirection;   // xyz: unit direction the light travels (world); w unused
    vec4 sunRadiance;    // rgb: colour * intensity
    vec4 ambient;        // rgb: ambient radiance
    uvec4 params;        // x: object count, y: point/spot light count (LightRecord[]), zw: unused
};

struct ViewData {        // kViewBinding
    mat4 viewProj;       // projection * rotation: camera-relative world -> clip (reversed-Z)
    vec4 eyeFromAnchor;  // xyz: eye - the frame's anchor (see ObjectTransform), small by construction; w unused
    uvec4 params;        // x: debug view (kDebug*), y: frustum plane count, z: viewport width, w: viewport height
    vec4 planes[6];      // frustum in camera-relative world space: inside when dot(xyz, p) + w >= 0
    // LOD selection: x pixels per world unit at distance 1 (perspective: height / 2 * projection[1][1], the
    // focal length in pixels) or everywhere (orthographic: height / 2 * projection[1][1]); y 1 = perspective
    // (divide by distance), 0 = orthographic; z the near distance (perspective), w unused.
    vec4 lod;
};

BREACH_NAMESPACE_END

#ifndef BREACH_GLSL
static_assert(sizeof(breach::gpu::FrameData) == 64, "FrameData must match std140");
static_assert(offsetof(breach::gpu::FrameData, params) == 48, "FrameData.params offset");
static_assert(sizeof(breach::gpu::ViewData) == 208, "ViewData must match std140");
static_assert(offsetof(breach::gpu::ViewData, lod) == 192, "ViewData.lod offset");
static_assert(offsetof(breach::gpu::ViewData, eyeFromAnchor) == 64, "ViewData.eyeFromAnchor offset");
static_assert(offsetof(breach::gpu::ViewData, planes) == 96, "ViewData.planes offset");
#endif
