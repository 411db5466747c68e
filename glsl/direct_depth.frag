#version 450 core
// Direct renderer, shadow depth passes: only alpha-masked materials run code here, cutting out what the colour pass
// cuts out (the GPU-driven renderer's indirect_depth.frag, with per-draw uniforms).
#include "shared/constants.h"
#include "shared/gpu_records.h"
#include "uv_transform.glsl"

layout(location = kLocBaseColor) uniform vec4 u_baseColor;
layout(location = kLocAlphaCutoff) uniform float u_alphaCutoff;
layout(location = kLocMaterialFlags) uniform uint u_materialFlags;
layout(binding = kBaseColorUnit) uniform sampler2D u_baseColorTexture;
#if MATERIAL_UV_TRANSFORMS
layout(location = kLocUvTransform) uniform vec4 u_uvTransform[10]; // MaterialRecord.uvTransform: rows 0, 1 base colour
#endif
#if VERTEX_HAS_UV1
layout(location = kLocUvSets) uniform uint u_uvSets; // bit 0: the base colour slot samples TEXCOORD_1
#endif

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
#if VERTEX_HAS_UV1
in vec2 v_uv1;
#endif
#if VERTEX_HAS_COLOR
in vec4 v_color;
#endif

void main() {
    if ((u_materialFlags & kMaterialAlphaMask) == 0u) return;
    float alpha = u_baseColor.a;
    SlotUv b = SlotUv(v_uv, dFdx(v_uv), dFdy(v_uv));
#if VERTEX_HAS_UV1
    SlotUv b1 = SlotUv(v_uv1, dFdx(v_uv1), dFdy(v_uv1));
    if ((u_uvSets & 1u) != 0u) b = b1;
#endif
#if MATERIAL_UV_TRANSFORMS
    if ((u_materialFlags & kMaterialUvTransform) != 0u) b = breachSlotUv(u_uvTransform[0], u_uvTransform[1], b.uv, b.dx, b.dy);
#endif
    if ((u_materialFlags & kMaterialTextured) != 0u) alpha *= textureGrad(u_baseColorTexture, b.uv, b.dx, b.dy).a;
#if VERTEX_HAS_COLOR
    alpha *= v_color.a;
#endif
    if (alpha < u_alphaCutoff) discard;
}
