#version 450 core
// Direct renderer, shadow depth passes: only alpha-masked materials run code here, cutting out what the colour pass
// cuts out (the GPU-driven renderer's indirect_depth.frag, with per-draw uniforms).
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(location = kLocBaseColor) uniform vec4 u_baseColor;
layout(location = kLocAlphaCutoff) uniform float u_alphaCutoff;
layout(location = kLocMaterialFlags) uniform uint u_materialFlags;
layout(binding = kBaseColorUnit) uniform sampler2D u_baseColorTexture;

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;

void main() {
    if ((u_materialFlags & kMaterialAlphaMask) == 0u) return;
    float alpha = u_baseColor.a;
    vec2 dx = dFdx(v_uv), dy = dFdy(v_uv);
    if ((u_materialFlags & kMaterialTextured) != 0u) alpha *= textureGrad(u_baseColorTexture, v_uv, dx, dy).a;
    if (alpha < u_alphaCutoff) discard;
}
