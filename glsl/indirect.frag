#version 450 core
#if TEXTURE_BINDLESS
#extension GL_ARB_bindless_texture : require
#endif
// GPU-driven renderer, fragment stage: material from the table, textures from arrays or bindless handles.
#include "frame_block.glsl"
#include "shared/gpu_records.h"
#include "shading.glsl"
#include "uv_transform.glsl"
#include "texture_slots.glsl"

layout(std430, binding = kMaterialBinding) readonly buffer Materials { MaterialRecord materials[]; };
#if MATERIAL_SPECULAR || MATERIAL_CLEARCOAT
layout(std430, binding = kMaterialExtBinding) readonly buffer MaterialExts { MaterialExtRecord materialExts[]; };
#endif
#if !TEXTURE_BINDLESS && TEXTURE_ARRAY_COUNT > 0
layout(binding = kBaseColorUnit) uniform sampler2DArray u_arrays[TEXTURE_ARRAY_COUNT];
#endif

in vec3 v_position;
in vec3 v_normal;
in vec2 v_uv;
#if VERTEX_HAS_UV1
in vec2 v_uv1;
SlotUv g_uv1 = SlotUv(vec2(0.0), vec2(0.0), vec2(0.0)); // TEXCOORD_1 and its gradients, set in main before any branch
#endif
#if VERTEX_HAS_COLOR
in vec4 v_color;
#endif
flat in uint v_object;
flat in uint v_material;
flat in uint v_uvFormat;
flat in uint v_objectFlags;
layout(location = kFragColor) out vec4 o_color;

// dx, dy: UV gradients taken before any branch (implicit ones are undefined in divergent control flow); the
// direct renderer samples with the same textureGrad, so both choose the same mip level.
vec4 sampleTexture(uvec2 slot, vec2 uv, vec2 dx, vec2 dy) {
#if TEXTURE_BINDLESS
    return textureGrad(sampler2D(slot), uv, dx, dy);
#elif TEXTURE_ARRAY_COUNT > 0
    vec4 c = vec4(1.0);
    // Constant indices into the sampler array: legal on every driver, whatever the material index is.
    for (int i = 0; i < TEXTURE_ARRAY_COUNT; ++i)
        if (uint(i) == slot.x) c = textureGrad(u_arrays[i], vec3(uv, float(slot.y)), dx, dy);
    return c;
#else
    return vec4(1.0);
#endif
}

// Texture slot k's coordinates (TextureSlot order): the set it names (TEXCOORD_0, or TEXCOORD_1 where its bit of
// flags.y says so), through the slot's KHR_texture_transform where the material has any.
SlotUv slotUv(MaterialRecord m, uint flags, uint k, vec2 dx, vec2 dy) {
    SlotUv set = SlotUv(v_uv, dx, dy);
#if VERTEX_HAS_UV1
    if (((m.flags.y >> k) & 1u) != 0u) set = g_uv1;
#endif
#if MATERIAL_UV_TRANSFORMS
    if ((flags & kMaterialUvTransform) != 0u)
        return breachSlotUv(m.uvTransform[2u * k], m.uvTransform[2u * k + 1u], set.uv, set.dx, set.dy);
#endif
    return set;
}

vec4 sampleSlot(MaterialRecord m, uint flags, uint k, uvec2 texture, vec2 dx, vec2 dy) {
    SlotUv s = slotUv(m, flags, k, dx, dy);
    return sampleTexture(texture, s.uv, s.dx, s.dy);
}

void main() {
    MaterialRecord m = materials[v_material];
    vec4 base = m.baseColor;
    uint flags = m.flags.x;
    // A slot is not sampled on a mesh without the coordinate set it names (the direct renderer's rule).
#if VERTEX_HAS_UV1
    flags &= ~breachSlotFlags(breachSlotsWithoutUvs(v_uvFormat, m.flags.y));
#else
    if (v_uvFormat == kUvNone) flags &= ~(kMaterialTextured | kMaterialHasMetalRough | kMaterialHasNormalMap |
                                          kMaterialHasEmissiveMap | kMaterialHasOcclusion);
#endif
    if ((v_objectFlags & kObjectUnlit) != 0u) flags |= kMaterialUnlit;
    BreachSurface s;
    s.position = v_position;
    s.metallic = m.params.y;
    s.roughness = m.params.z;
    s.emissive = m.emissive.rgb;
    s.normal = normalize(v_normal);
    s.geometricNormal = s.normal;
    s.occlusion = 1.0;
#if VERTEX_HAS_UV || VERTEX_HAS_UV1
    vec2 dx = dFdx(v_uv), dy = dFdy(v_uv);
#if VERTEX_HAS_UV1
    g_uv1 = SlotUv(v_uv1, dFdx(v_uv1), dFdy(v_uv1));
#endif
#if MATERIAL_NORMAL_MAPS || MATERIAL_CLEARCOAT
    vec3 dpdx = dFdx(v_position), dpdy = dFdy(v_position);
#endif
    if ((flags & kMaterialTextured) != 0u) base *= sampleSlot(m, flags, 0u, m.textures0.xy, dx, dy);
#endif
#if VERTEX_HAS_COLOR
    base *= v_color; // COLOR_0 (1 for meshes without it)
#endif
    if ((flags & kMaterialAlphaMask) != 0u && base.a < m.params.x) discard;
    // The blended bucket is drawn without face culling (its objects are one back-to-front sequence, whatever
    // their sidedness), so single-sided blended materials drop back faces here, as face culling would.
    if ((flags & (kMaterialAlphaBlend | kMaterialDoubleSided)) == kMaterialAlphaBlend && !gl_FrontFacing) discard;
    s.baseColor = base;
#if VERTEX_HAS_UV || VERTEX_HAS_UV1
#if MATERIAL_METAL_ROUGH_MAPS
    if ((flags & kMaterialHasMetalRough) != 0u) {
        vec4 mr = sampleSlot(m, flags, 1u, m.textures0.zw, dx, dy);
        s.metallic *= mr.b;
        s.roughness *= mr.g;
    }
#endif
#if MATERIAL_EMISSIVE_MAPS
    if ((flags & kMaterialHasEmissiveMap) != 0u) s.emissive *= sampleSlot(m, flags, 3u, m.textures1.zw, dx, dy).rgb;
#endif
#if MATERIAL_OCCLUSION_MAPS
    if ((flags & kMaterialHasOcclusion) != 0u)
        s.occlusion = 1.0 + m.emissive.w * (sampleSlot(m, flags, 4u, m.textures2.xy, dx, dy).r - 1.0);
#endif
#if MATERIAL_NORMAL_MAPS
    if ((flags & kMaterialHasNormalMap) != 0u) {
        SlotUv n = slotUv(m, flags, 2u, dx, dy);
        vec3 t = sampleTexture(m.textures1.xy, n.uv, n.dx, n.dy).xyz * 2.0 - 1.0;
        t.xy *= m.params.w;
        s.normal = breachPerturbNormal(s.normal, dpdx, dpdy, n.dx, n.dy, t);
    }
#endif
#endif
    breachSurfaceLayerDefaults(s);
#if MATERIAL_SPECULAR || MATERIAL_CLEARCOAT
    if ((flags & (kMaterialSpecular | kMaterialClearcoat)) != 0u) {
        MaterialExtRecord x = materialExts[m.flags.z];
        uint e = v_uvFormat == kUvNone ? 0u : x.flags.x; // the extensions' maps read TEXCOORD_0, untransformed
#if !VERTEX_HAS_UV
        e = 0u;
        vec2 dx = vec2(0.0), dy = vec2(0.0);
        vec3 dpdx = vec3(0.0), dpdy = vec3(0.0);
#endif
#if MATERIAL_SPECULAR
        if ((flags & kMaterialSpecular) != 0u) {
            float strength = (e & kMaterialExtSpecularMap) != 0u ? sampleTexture(x.textures0.xy, v_uv, dx, dy).a : 1.0;
            vec3 color = (e & kMaterialExtSpecularColorMap) != 0u ? sampleTexture(x.textures0.zw, v_uv, dx, dy).rgb
                                                                  : vec3(1.0);
            breachApplySpecular(s, x.specular, strength, color);
        }
#endif
#if MATERIAL_CLEARCOAT
        if ((flags & kMaterialClearcoat) != 0u) {
            float weight = (e & kMaterialExtClearcoatMap) != 0u ? sampleTexture(x.textures1.xy, v_uv, dx, dy).r : 1.0;
            float rough = (e & kMaterialExtClearcoatRoughnessMap) != 0u ? sampleTexture(x.textures1.zw, v_uv, dx, dy).g
                                                                        : 1.0;
            vec3 nc = s.geometricNormal;
            if ((e & kMaterialExtClearcoatNormalMap) != 0u) {
                vec3 t = sampleTexture(x.textures2.xy, v_uv, dx, dy).xyz * 2.0 - 1.0;
                t.xy *= x.clearcoat.z;
                nc = breachPerturbNormal(nc, dpdx, dpdy, dx, dy, t);
            }
            breachApplyClearcoat(s, x.clearcoat, weight, rough, nc);
        }
#endif
    }
#endif
    o_color = breachShade(s, v_uv, flags, v_object);
    if ((flags & kMaterialAlphaBlend) == 0u) o_color.a = 1.0;
}
