#version 450 core
#include "frame_block.glsl"
#include "shading.glsl"

layout(location = kLocBaseColor) uniform vec4 u_baseColor;
layout(location = kLocAlphaCutoff) uniform float u_alphaCutoff;
layout(location = kLocMaterialFlags) uniform uint u_materialFlags;
layout(location = kLocObjectId) uniform uint u_objectId;
layout(binding = kBaseColorUnit) uniform sampler2D u_baseColorTexture;

in vec3 v_normal;
in vec2 v_uv;
layout(location = kFragColor) out vec4 o_color;

void main() {
    vec4 base = u_baseColor;
    // Explicit gradients, as the GPU-driven renderer samples (same mip selection, same image).
    vec2 dx = dFdx(v_uv), dy = dFdy(v_uv);
    if ((u_materialFlags & kMaterialTextured) != 0u) base *= textureGrad(u_baseColorTexture, v_uv, dx, dy);
    if ((u_materialFlags & kMaterialAlphaMask) != 0u && base.a < u_alphaCutoff) discard;
    o_color = breachShade(base, v_normal, v_uv, u_materialFlags, u_objectId);
    if ((u_materialFlags & kMaterialAlphaBlend) == 0u) o_color.a = 1.0;
}
