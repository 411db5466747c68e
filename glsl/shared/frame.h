// Per-frame uniforms (std140 UBO at kFrameBinding). Every member is 16-byte aligned: std140 == C++ layout.
#pragma once
#include "shared/shim.h"

BREACH_NAMESPACE_BEGIN

struct FrameData {
    mat4 viewProj;       // projection * rotation: camera-relative world -> clip (reversed-Z)
    vec4 sunDirection;   // xyz: unit direction the light travels (world); w unused
    vec4 sunRadiance;    // rgb: colour * intensity
    vec4 ambient;        // rgb: ambient radiance
    uvec4 params;        // x: debug view, y: object count, z: frustum plane count, w: unused
    vec4 eyeFromAnchor;  // xyz: eye - anchor (see ObjectRecord), small by construction
    vec4 unused0;
    vec4 planes[6];      // frustum in camera-relative world space: inside when dot(xyz, p) + w >= 0
};

BREACH_NAMESPACE_END

#ifndef BREACH_GLSL
static_assert(sizeof(breach::gpu::FrameData) == 256, "FrameData must match std140");
static_assert(offsetof(breach::gpu::FrameData, sunDirection) == 64, "FrameData.sunDirection offset");
static_assert(offsetof(breach::gpu::FrameData, params) == 112, "FrameData.params offset");
#endif
