#version 450 core
// Direct renderer, fragment stage: the material from per-draw uniforms and textures bound per draw; the same
// shading as the GPU-driven renderer (shading.glsl), with every light of the scene in index order.
#include "frame_block.glsl"
#include "shared/gpu_records.h"
#include "shading.glsl"
#include "uv_transform.glsl"

layout(location = kLocBaseColor) uniform vec4 u_baseColor;
layout(location = kLocAlphaCutoff) uniform float u_alphaCutoff;
layout(location = kLocMaterialFlags) uniform uint u_materialFlags;
layout(location = kLocObjectId) uniform uint u_objectId;
layout(location = kLocMetalRough) uniform vec4 u_metalRough; // metallic, roughness, normal scale
layout(location = kLocEmissive) uniform vec3 u_emissive;
#if MATERIAL_UV_TRANSFORMS
layout(location = kLocUvTransform) uniform vec4 u_uvTransform[10]; // MaterialRecord.uvTransform
#endif
#if VERTEX_HAS_UV1
layout(location = kLocUvSets) uniform uint u_uvSets; // MaterialRecord.flags.y: bit k, slot k samples TEXCOORD_1
#endif
#if MATERIAL_OCCLUSION_MAPS
layout(location = kLocOcclusionStrength) uniform float u_occlusionStrength;
layout(binding = kOcclusionUnit) uniform sampler2D u_occlusionTexture;
#endif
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
#if MATERIAL_SPECULAR || MATERIAL_CLEARCOAT
layout(location = kLocMaterialExtFlags) uniform uint u_materialExtFlags; // kMaterialExt*: the extensions' maps
#endif
#if MATERIAL_SPECULAR
layout(location = kLocSpecular) uniform vec4 u_specular; // MaterialExtRecord.specular
layout(binding = kSpecularUnit) uniform sampler2D u_specularTexture;
layout(binding = kSpecularColorUnit) uniform sampler2D u_specularColorTexture;
#endif
#if MATERIAL_CLEARCOAT
layout(location = kLocClearcoat) uniform vec4 u_clearcoat; // MaterialExtRecord.clearcoat
layout(binding = kClearcoatUnit) uniform sampler2D u_clearcoatTexture;
layout(binding = kClearcoatRoughnessUnit) uniform sampler2D u_clearcoatRoughnessTexture;
layout(binding = kClearcoatNormalUnit) uniform sampler2D u_clearcoatNormalTexture;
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
layout(location = kFragColor) out vec4 o_color;

// Texture slot k's coordinates (TextureSlot order), as indirect.frag's slotUv.
SlotUv slotUv(uint flags, uint k, vec2 dx, vec2 dy) {
    SlotUv set = SlotUv(v_uv, dx, dy);
#if VERTEX_HAS_UV1
    if (((u_uvSets >> k) & 1u) != 0u) set = g_uv1;
#endif
#if MATERIAL_UV_TRANSFORMS
    if ((flags & kMaterialUvTransform) != 0u)
        return breachSlotUv(u_uvTransform[2u * k], u_uvTransform[2u * k + 1u], set.uv, set.dx, set.dy);
#endif
    return set;
}

vec4 sampleSlot(sampler2D t, uint flags, uint k, vec2 dx, vec2 dy) {
    SlotUv s = slotUv(flags, k, dx, dy);
    return textureGrad(t, s.uv, s.dx, s.dy);
}

void main() {
    vec4 base = u_baseColor;
    uint flags = u_materialFlags;
    // Explicit gradients, as the GPU-driven renderer samples (same mip selection, same image).
    vec2 dx = dFdx(v_uv), dy = dFdy(v_uv);
#if VERTEX_HAS_UV1
    g_uv1 = SlotUv(v_uv1, dFdx(v_uv1), dFdy(v_uv1));
#endif
#if MATERIAL_NORMAL_MAPS || MATERIAL_CLEARCOAT
    vec3 dpdx = dFdx(v_position), dpdy = dFdy(v_position);
#endif
    if ((flags & kMaterialTextured) != 0u) base *= sampleSlot(u_baseColorTexture, flags, 0u, dx, dy);
#if VERTEX_HAS_COLOR
    base *= v_color; // COLOR_0 (1 for meshes without it)
#endif
    if ((flags & kMaterialAlphaMask) != 0u && base.a < u_alphaCutoff) discard;
    BreachSurface s;
    s.baseColor = base;
    s.position = v_position;
    s.metallic = u_metalRough.x;
    s.roughness = u_metalRough.y;
    s.emissive = u_emissive;
    s.normal = normalize(v_normal);
    s.geometricNormal = s.normal;
    s.occlusion = 1.0;
#if MATERIAL_METAL_ROUGH_MAPS
    if ((flags & kMaterialHasMetalRough) != 0u) {
        vec4 mr = sampleSlot(u_metalRoughTexture, flags, 1u, dx, dy);
        s.metallic *= mr.b;
        s.roughness *= mr.g;
    }
#endif
#if MATERIAL_EMISSIVE_MAPS
    if ((flags & kMaterialHasEmissiveMap) != 0u) s.emissive *= sampleSlot(u_emissiveTexture, flags, 3u, dx, dy).rgb;
#endif
#if MATERIAL_OCCLUSION_MAPS
    if ((flags & kMaterialHasOcclusion) != 0u)
        s.occlusion = 1.0 + u_occlusionStrength * (sampleSlot(u_occlusionTexture, flags, 4u, dx, dy).r - 1.0);
#endif
#if MATERIAL_NORMAL_MAPS
    if ((flags & kMaterialHasNormalMap) != 0u) {
        SlotUv n = slotUv(flags, 2u, dx, dy);
        vec3 t = textureGrad(u_normalTexture, n.uv, n.dx, n.dy).xyz * 2.0 - 1.0;
        t.xy *= u_metalRough.z;
        s.normal = breachPerturbNormal(s.normal, dpdx, dpdy, n.dx, n.dy, t);
    }
#endif
    breachSurfaceLayerDefaults(s);
    // The extensions' maps read TEXCOORD_0 untransformed (the importer warns of a transform on one).
#if MATERIAL_SPECULAR
    if ((flags & kMaterialSpecular) != 0u) {
        uint e = u_materialExtFlags;
        float strength = (e & kMaterialExtSpecularMap) != 0u ? textureGrad(u_specularTexture, v_uv, dx, dy).a : 1.0;
        vec3 color = (e & kMaterialExtSpecularColorMap) != 0u ? textureGrad(u_specularColorTexture, v_uv, dx, dy).rgb
                                                              : vec3(1.0);
        breachApplySpecular(s, u_specular, strength, color);
    }
#endif
#if MATERIAL_CLEARCOAT
    if ((flags & kMaterialClearcoat) != 0u) {
        uint e = u_materialExtFlags;
        float weight = (e & kMaterialExtClearcoatMap) != 0u ? textureGrad(u_clearcoatTexture, v_uv, dx, dy).r : 1.0;
        float rough = (e & kMaterialExtClearcoatRoughnessMap) != 0u
                          ? textureGrad(u_clearcoatRoughnessTexture, v_uv, dx, dy).g : 1.0;
        vec3 nc = s.geometricNormal;
        if ((e & kMaterialExtClearcoatNormalMap) != 0u) {
            vec3 t = textureGrad(u_clearcoatNormalTexture, v_uv, dx, dy).xyz * 2.0 - 1.0;
            t.xy *= u_clearcoat.z;
            nc = breachPerturbNormal(nc, dpdx, dpdy, dx, dy, t);
        }
        breachApplyClearcoat(s, u_clearcoat, weight, rough, nc);
    }
#endif
    o_color = breachShade(s, v_uv, flags, u_objectId);
    if ((flags & kMaterialAlphaBlend) == 0u) o_color.a = 1.0;
}
