#version 450 core
#if TEXTURE_BINDLESS
#extension GL_ARB_bindless_texture : require
#endif
// GPU-driven renderer, depth pre-pass (Forward+): the same vertex stage and commands as the colour pass, no
// shading. Only alpha-masked materials run code here (their cut-out must be in the depth the light grid reads).
#include "shared/constants.h"
#include "shared/gpu_records.h"
#include "uv_transform.glsl"
#include "texture_slots.glsl"

layout(std430, binding = kMaterialBinding) readonly buffer Materials { MaterialRecord materials[]; };
#if !TEXTURE_BINDLESS && TEXTURE_ARRAY_COUNT > 0
layout(binding = kBaseColorUnit) uniform sampler2DArray u_arrays[TEXTURE_ARRAY_COUNT];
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
flat in uint v_object;
flat in uint v_material;
flat in uint v_uvFormat;

void main() {
    MaterialRecord m = materials[v_material];
    uint flags = m.flags.x;
    if ((flags & kMaterialAlphaMask) == 0u) return;
    float alpha = m.baseColor.a;
#if VERTEX_HAS_UV || VERTEX_HAS_UV1
    SlotUv b = SlotUv(v_uv, dFdx(v_uv), dFdy(v_uv));
#if VERTEX_HAS_UV1
    SlotUv b1 = SlotUv(v_uv1, dFdx(v_uv1), dFdy(v_uv1));
    if ((m.flags.y & 1u) != 0u) b = b1; // the base colour slot samples TEXCOORD_1
    bool sampled = (breachSlotsWithoutUvs(v_uvFormat, m.flags.y) & 1u) == 0u;
#else
    bool sampled = v_uvFormat != kUvNone;
#endif
#if MATERIAL_UV_TRANSFORMS
    if ((flags & kMaterialUvTransform) != 0u) b = breachSlotUv(m.uvTransform[0], m.uvTransform[1], b.uv, b.dx, b.dy);
#endif
    if ((flags & kMaterialTextured) != 0u && sampled) {
#if TEXTURE_BINDLESS
        alpha *= textureGrad(sampler2D(m.textures0.xy), b.uv, b.dx, b.dy).a;
#elif TEXTURE_ARRAY_COUNT > 0
        for (int i = 0; i < TEXTURE_ARRAY_COUNT; ++i)
            if (uint(i) == m.textures0.x) alpha *= textureGrad(u_arrays[i], vec3(b.uv, float(m.textures0.y)), b.dx, b.dy).a;
#endif
    }
#endif
#if VERTEX_HAS_COLOR
    alpha *= v_color.a;
#endif
    if (alpha < m.params.x) discard;
}
