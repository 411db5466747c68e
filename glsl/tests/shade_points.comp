#version 450 core
// Test-only (tests/gl/test_shading.cpp): evaluates brdf.glsl for a list of cases, one invocation each, so the CPU can
// compare with its own double-precision implementation of glTF's metallic-roughness BRDF and KHR_lights_punctual.
#include "shared/constants.h"
#include "shared/gpu_records.h"
#include "brdf.glsl"

struct ShadeCase {
    LightRecord light;  // position in the same space as p
    vec4 p;             // xyz surface point
    vec4 n;             // xyz unit normal
    vec4 v;             // xyz unit direction to the viewer
    vec4 base;          // linear base colour
    vec4 mr;            // x metallic, y roughness
};

layout(local_size_x = 64) in;
layout(std430, binding = kTestOutputBinding) buffer Cases { ShadeCase cases[]; };
layout(std430, binding = kTestOutputBinding + 1u) writeonly buffer Results { vec4 results[]; }; // E (rgb), radiance (rgb)
layout(location = kLocTestCount) uniform uint u_count;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    ShadeCase c = cases[i];
    BreachSurface s;
    s.baseColor = c.base;
    s.normal = c.n.xyz;
    s.metallic = c.mr.x;
    s.roughness = c.mr.y;
    s.emissive = vec3(0.0);
    s.position = c.p.xyz;
    vec3 l;
    vec3 E = breachLightIrradiance(c.light, c.light.positionRange.xyz, c.p.xyz, l);
    vec3 L = E.r + E.g + E.b > 0.0 ? breachDirect(breachBrdf(s), s.normal, c.v.xyz, l, E) : vec3(0.0);
    results[2u * i] = vec4(E, 0.0);
    results[2u * i + 1u] = vec4(L, 0.0);
}
