#version 450 core
// Test-only (tests/gl/test_occlusion.cpp): projectBox (glsl/occlusion.glsl) for each input box.
#include "shared/constants.h"
#include "occlusion.glsl"

layout(local_size_x = 64) in;
struct Box {
    vec4 c; // xyz: camera-relative centre
    vec4 e; // xyz: half extents
};
layout(std430, binding = kTestInputBinding) readonly buffer Boxes { Box boxes[]; };
layout(std430, binding = kTestOutputBinding) writeonly buffer Out { vec4 result[]; }; // per box: rect, (nearest, ok)
layout(location = kLocTestCount) uniform uint u_count;
layout(location = kLocTestMatrix) uniform mat4 u_viewProj;
layout(location = kLocTestSize) uniform vec2 u_size;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    vec2 lo = vec2(0.0), hi = vec2(0.0);
    float nearest = 0.0;
    bool ok = projectBox(boxes[i].c.xyz, boxes[i].e.xyz, u_viewProj, u_size, lo, hi, nearest);
    result[2u * i] = vec4(lo, hi);
    result[2u * i + 1u] = vec4(nearest, ok ? 1.0 : 0.0, 0.0, 0.0);
}
