#version 450 core
// Direct renderer, fragment stage: the material from per-draw uniforms and textures bound per draw; the same
// shading as the GPU-driven renderer (shading.glsl), with every light of the scene in index order.
#include "frame_block.glsl"
#include "shared/gpu_records.h"
#include "shading.glsl"

layout(location = kLocBaseColor) uniform vec4 u_baseColor;
layout(location = kLocAlphaCutoff) uniform float u_alphaCutoff;
layout(location = kLocMaterialFlags) uniform uint u_materialFlags;
layout(location = kLocObjectId) uniform uint u_objectId;
layout(location = kLocMetalRough) uniform vec4 u_metalRough; // metallic, roughness, normal scale
layout(location = kLocEmissive) uniform vec3 u_emissive;
layout(binding = kBaseColorUnit) uniform sampler2D u_baseColorTexture;
#if MATERIAL_METAL_ROUGH_MAPS
layout(binding = kMetalRoughUnit) uniform sampler2D u_metalRoughTexture;
#endif
#if MATERIAL_NORMAL_MAPS
layout(binding = kNormalMapUnit) uniform sampler2D u_normalTexture;
#endif
#if MATERIAL_EMISSIVE_MAPS
layout(binding = kEmissiveUnit) uniform sampler2D u_emissiveTexture;
#endif

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
layout(location = kFragColor) out vec4 o_color;

void main() {
    vec4 base = u_baseColor;
    uint flags = u_materialFlags;
    // Explicit gradients, as the GPU-driven renderer samples (same mip selection, same image).
    vec2 dx = dFdx(v_uv), dy = dFdy(v_uv);
#if MATERIAL_NORMAL_MAPS
    vec3 dpdx = dFdx(v_position), dpdy = dFdy(v_position);
#endif
    if ((flags & kMaterialTextured) != 0u) base *= textureGrad(u_baseColorTexture, v_uv, dx, dy);
    if ((flags & kMaterialAlphaMask) != 0u && base.a < u_alphaCutoff) discard;
    BreachSurface s;
    s.baseColor = base;
    s.position = v_position;
    s.metallic = u_metalRough.x;
    s.roughness = u_metalRough.y;
    s.emissive = u_emissive;
    s.normal = normalize(v_normal);
    s.geometricNormal = s.normal;
#if MATERIAL_METAL_ROUGH_MAPS
    if ((flags & kMaterialHasMetalRough) != 0u) {
        vec4 mr = textureGrad(u_metalRoughTexture, v_uv, dx, dy);
        s.metallic *= mr.b;
        s.roughness *= mr.g;
    }
#endif
#if MATERIAL_EMISSIVE_MAPS
    if ((flags & kMaterialHasEmissiveMap) != 0u) s.emissive *= textureGrad(u_emissiveTexture, v_uv, dx, dy).rgb;
#endif
#if MATERIAL_NORMAL_MAPS
    if ((flags & kMaterialHasNormalMap) != 0u) {
        vec3 t = textureGrad(u_normalTexture, v_uv, dx, dy).xyz * 2.0 - 1.0;
        t.xy *= u_metalRough.z;
        s.normal = breachPerturbNormal(s.normal, dpdx, dpdy, dx, dy, t);
    }
#endif
    o_color = breachShade(s, v_uv, flags, u_objectId);
    if ((flags & kMaterialAlphaBlend) == 0u) o_color.a = 1.0;
}
