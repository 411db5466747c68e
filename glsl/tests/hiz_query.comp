#version 450 core
// Test-only (tests/gl/test_depth_pyramid.cpp): hizFarthest for each input rectangle.
#include "shared/constants.h"
#include "hiz.glsl"

layout(local_size_x = 64) in;
layout(binding = kHizPyramidUnit) uniform sampler2D u_pyramid;
layout(std430, binding = kTestInputBinding) readonly buffer Rects { ivec4 rects[]; }; // xy lo, zw hi
layout(std430, binding = kTestOutputBinding) writeonly buffer Out { float farthest[]; };
layout(location = kLocTestCount) uniform uint u_count;
layout(location = kLocTestLevels) uniform int u_levels;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    farthest[i] = hizFarthest(u_pyramid, rects[i].xy, rects[i].zw, u_levels);
}
