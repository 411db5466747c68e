// Surface shading shared by every renderer, so that direct and indirect draw the same image.
// Metallic-roughness as glTF defines it: Lambert diffuse + GGX specular (Smith height-correlated visibility,
// Schlick Fresnel), lit by the sun (FrameData), a uniform ambient (diffuse + the analytic environment BRDF) and the
// scene's point and spot lights (LightRecord[], KHR_lights_punctual attenuation). Debug views on the same path.
//
// The includer defines:
//   SCENE_LIGHTS   1 when the scene has point/spot lights (else no light code is compiled in: the sun only)
//   LIGHTS_TILED   1: the lights of the pixel's Forward+ tile (light_grid.glsl); 0: every light, in index order.
//                  The tile lists are ascending and hold every light that reaches the tile, so both sum the
//                  same non-zero terms in the same order.
//   SCENE_SHADOWS  1 when a light of the scene casts shadows (shadow.glsl: the view's ShadowBlock and the atlas)
//   MATERIAL_OCCLUSION_MAPS  1 when a material has an occlusion texture (BreachSurface.occlusion is read)

#include "brdf.glsl"
#include "material_layers.glsl"

#ifndef SCENE_LIGHTS
#define SCENE_LIGHTS 0
#endif
#ifndef LIGHTS_TILED
#define LIGHTS_TILED 0
#endif
#ifndef SCENE_SHADOWS
#define SCENE_SHADOWS 0
#endif
#ifndef MATERIAL_OCCLUSION_MAPS
#define MATERIAL_OCCLUSION_MAPS 0
#endif
#ifndef MATERIAL_UNLIT
#define MATERIAL_UNLIT 0
#endif
#if SCENE_SHADOWS
#include "shadow.glsl"
#endif

#if SCENE_LIGHTS
#if LIGHTS_TILED
#include "light_grid.glsl" // the LightRecords, the view's tile records and index list
layout(location = kLocViewportOrigin) uniform ivec2 u_viewportOrigin;
ivec2 breachPixelInView() { return ivec2(gl_FragCoord.xy) - u_viewportOrigin; }
uint breachTileLightIndex(uint k) { return lightIndices[k]; }
#else
layout(std430, binding = kLightBinding) readonly buffer Lights { LightRecord lights[]; };
#endif
#endif

vec3 breachObjectColor(uint id) {
    uint h = id * 2654435761u;
    h ^= h >> 15;
    h *= 2246822519u;
    h ^= h >> 13;
    return vec3(float(h & 255u), float((h >> 8) & 255u), float((h >> 16) & 255u)) / 255.0;
}

// Narkowicz's ACES fit: keeps lit white surfaces from clipping to flat white.
vec3 breachToneMap(vec3 x) {
    return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}


// KHR_materials_unlit: the base colour (factor x texture x vertex colour) as it is, no light, no tone map; what
// the basecolor debug view shows. One function, for any kind of surface the renderer draws unlit.
vec4 breachUnlit(BreachSurface s) {
    return s.baseColor;
}

// Returns linear RGBA (tone mapped). N: interpolated normal, not yet normalised (normal maps already applied by
// the caller pass their result in s.normal; this function only flips it for double-sided back faces).
vec4 breachShade(BreachSurface s, vec2 uv, uint flags, uint objectId) {
    vec3 n = s.normal;
    if ((flags & kMaterialDoubleSided) != 0u && !gl_FrontFacing) n = -n;
    uint debugView = view.params.x;
    if (debugView == kDebugNormals) return vec4(n * 0.5 + 0.5, 1.0);
    if (debugView == kDebugBaseColor) return vec4(s.baseColor.rgb, 1.0);
    if (debugView == kDebugDepth) return vec4(vec3(pow(gl_FragCoord.z, 0.25)), 1.0);
    if (debugView == kDebugObjectId) return vec4(breachObjectColor(objectId), 1.0);
    if (debugView == kDebugUv) return vec4(fract(uv), 0.0, 1.0);
#if SCENE_LIGHTS && LIGHTS_TILED
    if (debugView == kDebugLightTiles) return vec4(breachHeatColor(breachTileLights(breachPixelInView()).y), 1.0);
#elif SCENE_LIGHTS
    if (debugView == kDebugLightTiles) { // no tiles here: how many lights reach this pixel, white at 64
        uint reach = 0u;
        for (uint i = 0u; i < frame.params.y; ++i) {
            vec3 l;
            vec3 E = breachLightIrradiance(lights[i], lights[i].positionRange.xyz - view.eyeFromAnchor.xyz, s.position, l);
            reach += E.r + E.g + E.b > 0.0 ? 1u : 0u;
        }
        return vec4(vec3(min(float(reach) / 64.0, 1.0)), 1.0);
    }
#else
    if (debugView == kDebugLightTiles) return vec4(0.0, 0.0, 0.0, 1.0); // no point or spot lights
#endif
    // KHR_materials_unlit (MATERIAL_UNLIT) and points or lines without normals (kObjectUnlit, set per draw).
    if ((flags & kMaterialUnlit) != 0u) return breachUnlit(s);
    vec3 v = -s.position * inversesqrt(max(dot(s.position, s.position), 1e-20));
    BreachBrdf b = breachBrdf(s);
#if MATERIAL_OCCLUSION_MAPS
    // glTF's occlusion applies to indirect light only: here the uniform ambient, diffuse and specular.
    vec3 c = s.emissive + breachAmbient(b, s.roughness, max(dot(n, v), 1e-4), frame.ambient.rgb) * s.occlusion;
#else
    vec3 c = s.emissive + breachAmbient(b, s.roughness, max(dot(n, v), 1e-4), frame.ambient.rgb);
#endif
#if MATERIAL_CLEARCOAT
    // The coat's lobe beside the base's, per light; layered over it at the end (material_layers.glsl).
    bool coated = s.clearcoat > 0.0;
    vec3 nc = s.clearcoatNormal;
    if ((flags & kMaterialDoubleSided) != 0u && !gl_FrontFacing) nc = -nc;
    BreachBrdf coat = breachCoatBrdf(s.clearcoatRoughness);
    float ncv = max(dot(nc, v), 1e-4);
    vec3 cc = coated ? breachAmbient(coat, s.clearcoatRoughness, ncv, frame.ambient.rgb) : vec3(0.0);
#endif
#if SCENE_SHADOWS
    vec3 ng = s.geometricNormal;
    if ((flags & kMaterialDoubleSided) != 0u && !gl_FrontFacing) ng = -ng;
    vec3 pAnchor = s.position + view.eyeFromAnchor.xyz;
    vec3 sunL = -frame.sunDirection.xyz;
    if (dot(n, sunL) > 0.0) c += breachDirect(b, n, v, sunL, frame.sunRadiance.rgb * breachSunShadow(pAnchor, ng, sunL));
#if MATERIAL_CLEARCOAT
    if (coated && dot(nc, sunL) > 0.0)
        cc += breachDirect(coat, nc, v, sunL, frame.sunRadiance.rgb * breachSunShadow(pAnchor, ng, sunL));
#endif
#else
    c += breachDirect(b, n, v, -frame.sunDirection.xyz, frame.sunRadiance.rgb);
#if MATERIAL_CLEARCOAT
    if (coated) cc += breachDirect(coat, nc, v, -frame.sunDirection.xyz, frame.sunRadiance.rgb);
#endif
#endif
#if SCENE_LIGHTS
#if LIGHTS_TILED
    uvec2 tile = breachTileLights(breachPixelInView());
    for (uint i = 0u; i < tile.y; ++i) {
        LightRecord L = lights[breachTileLightIndex(tile.x + i)];
#else
    for (uint i = 0u; i < frame.params.y; ++i) {
        LightRecord L = lights[i];
#endif
        vec3 l;
        vec3 E = breachLightIrradiance(L, L.positionRange.xyz - view.eyeFromAnchor.xyz, s.position, l);
#if SCENE_SHADOWS
        if (E.r + E.g + E.b > 0.0) E *= breachLightShadow(L.params.y, L.positionRange.xyz, pAnchor, ng, l);
#endif
        if (E.r + E.g + E.b > 0.0) c += breachDirect(b, n, v, l, E);
#if MATERIAL_CLEARCOAT
        if (coated && E.r + E.g + E.b > 0.0) cc += breachDirect(coat, nc, v, l, E);
#endif
    }
#endif
#if MATERIAL_CLEARCOAT
    if (coated) c = breachCoatLayer(c, cc, s.clearcoat, ncv);
#endif
    return vec4(breachToneMap(c), s.baseColor.a);
}
