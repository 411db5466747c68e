#version 450 core
// Test-only (tests/gl/test_material_extensions.cpp): brdf.glsl's KHR_materials_specular path for a list of cases, one
// invocation each, against the test's double-precision reference. Built with MATERIAL_SPECULAR 1.
#include "shared/constants.h"
#include "shared/gpu_records.h"
#include "brdf.glsl"

struct SpecularCase {
    vec4 n;        // xyz unit normal
    vec4 v;        // xyz unit direction to the viewer
    vec4 l;        // xyz unit direction to the light (irradiance 1)
    vec4 base;     // rgb linear base colour, w metallic
    vec4 specular; // rgb the dielectric F0 colour (clamped), w the strength
    vec4 rough;    // x perceptual roughness
};

layout(local_size_x = 64) in;
layout(std430, binding = kTestInputBinding) readonly buffer Cases { SpecularCase cases[]; };
layout(std430, binding = kTestOutputBinding) writeonly buffer Results { vec4 results[]; };
layout(location = kLocTestCount) uniform uint u_count;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    SpecularCase c = cases[i];
    BreachSurface s;
    s.baseColor = vec4(c.base.rgb, 1.0);
    s.normal = c.n.xyz;
    s.metallic = c.base.w;
    s.roughness = c.rough.x;
    s.emissive = vec3(0.0);
    s.position = vec3(0.0);
    s.geometricNormal = c.n.xyz;
    s.specularF0 = c.specular.rgb;
    s.specularWeight = c.specular.w;
    results[i] = vec4(breachDirect(breachBrdf(s), s.normal, c.v.xyz, c.l.xyz, vec3(1.0)), 0.0);
}
