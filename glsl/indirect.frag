#version 450 core
#if TEXTURE_BINDLESS
#extension GL_ARB_bindless_texture : require
#endif
// GPU-driven renderer, fragment stage: material from the table, texture from an array or a bindless handle.
#include "frame_block.glsl"
#include "shading.glsl"
#include "shared/gpu_records.h"

layout(std430, binding = kMaterialBinding) readonly buffer Materials { MaterialRecord materials[]; };
#if !TEXTURE_BINDLESS && TEXTURE_ARRAY_COUNT > 0
layout(binding = kBaseColorUnit) uniform sampler2DArray u_arrays[TEXTURE_ARRAY_COUNT];
#endif

in vec3 v_normal;
in vec2 v_uv;
flat in uint v_object;
flat in uint v_material;
flat in uint v_uvFormat;
layout(location = kFragColor) out vec4 o_color;

// dx, dy: UV gradients taken before any branch (implicit ones are undefined in divergent control flow); the
// direct renderer samples with the same textureGrad, so both choose the same mip level.
vec4 sampleBaseColor(MaterialRecord m, vec2 uv, vec2 dx, vec2 dy) {
#if TEXTURE_BINDLESS
    return textureGrad(sampler2D(m.texture.zw), uv, dx, dy);
#elif TEXTURE_ARRAY_COUNT > 0
    vec4 c = vec4(1.0);
    // Constant indices into the sampler array: legal on every driver, whatever the material index is.
    for (int i = 0; i < TEXTURE_ARRAY_COUNT; ++i)
        if (uint(i) == m.texture.x) c = textureGrad(u_arrays[i], vec3(uv, float(m.texture.y)), dx, dy);
    return c;
#else
    return vec4(1.0);
#endif
}

void main() {
    MaterialRecord m = materials[v_material];
    vec4 base = m.baseColor;
    uint flags = m.flags.x;
#if VERTEX_HAS_UV
    vec2 dx = dFdx(v_uv), dy = dFdy(v_uv);
    // A textured material on a mesh without UVs is drawn untextured (the direct renderer's rule).
    if ((flags & kMaterialTextured) != 0u && v_uvFormat != kUvNone) base *= sampleBaseColor(m, v_uv, dx, dy);
#endif
    if ((flags & kMaterialAlphaMask) != 0u && base.a < m.params.x) discard;
    // The blended bucket is drawn without face culling (its objects are one back-to-front sequence, whatever
    // their sidedness), so single-sided blended materials drop back faces here, as face culling would.
    if ((flags & (kMaterialAlphaBlend | kMaterialDoubleSided)) == kMaterialAlphaBlend && !gl_FrontFacing) discard;
    o_color = breachShade(base, v_normal, v_uv, flags, v_object);
    if ((flags & kMaterialAlphaBlend) == 0u) o_color.a = 1.0;
}
