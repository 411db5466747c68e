#version 450 core
// Test-only (tests/gl/test_light_grid.cpp): light_grid.glsl as a draw shader includes it. Per pixel of the view
// (index y * width + x, from the lower left), breachTileLights and the first light index of the tile (~0 when
// none), 3 words; after them breachHeatColor for counts 0, 1, ... as float bits, 3 words each.
#include "light_grid.glsl"

layout(local_size_x = 64) in;
layout(std430, binding = kTestOutputBinding) writeonly buffer Lookup { uint words[]; };
layout(location = kLocTestCount) uniform uint u_pixels;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i < u_pixels) {
        uint w = view.params.z;
        uvec2 tl = breachTileLights(ivec2(i % w, i / w));
        words[3u * i] = tl.x;
        words[3u * i + 1u] = tl.y;
        words[3u * i + 2u] = tl.y > 0u ? lightIndices[tl.x] : 0xFFFFFFFFu;
    } else {
        uint n = i - u_pixels;
        vec3 c = breachHeatColor(n);
        uint o = 3u * (u_pixels + n);
        if (o + 2u >= uint(words.length())) return;
        words[o] = floatBitsToUint(c.r);
        words[o + 1u] = floatBitsToUint(c.g);
        words[o + 2u] = floatBitsToUint(c.b);
    }
}
