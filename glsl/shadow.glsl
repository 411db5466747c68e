// Shadow lookups for the draw shaders (both renderers): the view's ShadowBlock and the atlas through its comparison
// sampler (render/shadow_pass.h binds both). Positions are relative to the frame's anchor, as the records' are.
// Filtering: 3 x 3 bilinear comparison taps one texel apart (a smooth 4 x 4 texel kernel), clamped inside the tile
// so no tap reads a neighbouring light's map. Bias: the depth passes' slope-scaled polygon offset, and here a
// normal offset of 0.5 texel facing the light growing to 1.5 texels at grazing light (texel size at the receiver).
#include "shadow_block.glsl"

layout(binding = kShadowAtlasUnit) uniform sampler2DShadow u_shadowAtlas;

// Visibility (0 in shadow .. 1 lit) of p in shadow view k. n: unit geometric normal as drawn, l: unit direction to
// the light. A point outside the view's tile is lit (nothing of this view can shadow it).
float breachShadowView(uint k, vec3 p, vec3 n, vec3 l) {
    ShadowRecord r = shadowViews[k];
    vec3 rel = p - r.eyeFromAnchor.xyz;
    float texel = r.eyeFromAnchor.w * (r.params.x == kShadowOrthographic ? 1.0 : length(rel));
    float c = clamp(dot(n, l), 0.0, 1.0);
    rel += n * (texel * (0.5 + sqrt(1.0 - c * c)));
    vec4 h = r.atlasMatrix * vec4(rel, 1.0);
    if (h.w <= 0.0) return 1.0;
    vec3 q = h.xyz / h.w;
    if (any(lessThan(q.xy, r.rect.xy)) || any(greaterThan(q.xy, r.rect.zw))) return 1.0;
    // Past the far plane: only what was drawn can shadow it (an empty texel stores 0, the far plane).
    q.z = clamp(q.z, 0.0, 1.0);
    float t = 1.0 / float(shadowHeader.z);
    vec2 lo = r.rect.xy + vec2(1.5 * t), hi = r.rect.zw - vec2(1.5 * t);
    float sum = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x)
            sum += textureLod(u_shadowAtlas, vec3(clamp(q.xy + vec2(float(x), float(y)) * t, lo, hi), q.z), 0.0);
    return sum * (1.0 / 9.0);
}

// The sun: the first cascade whose slice sphere holds p (nearest first); lit past the last one.
float breachSunShadow(vec3 p, vec3 n, vec3 l) {
    uint first = shadowHeader.x;
    if (first == kNoShadow) return 1.0;
    for (uint i = 0u; i < shadowHeader.y; ++i) {
        vec4 sphere = shadowViews[first + i].sphere;
        // Inside by 4 texels: the normal offset (1.5) and the kernel (1 + 1 bilinear) stay within the tile, whose
        // border holds 2 more (ShadowSettings::cascadeBorderTexels).
        float r = sphere.w - 4.0 * shadowViews[first + i].eyeFromAnchor.w;
        vec3 d = p - sphere.xyz;
        if (dot(d, d) < r * r) return breachShadowView(first + i, p, n, l);
    }
    return 1.0;
}

// A point or spot light (sceneLight: its Scene::lights index, LightRecord.params.y; lightPos relative to the anchor).
// Six views: the cube face of p - lightPos (render/shadow_plan.h cubeFaceOf: largest axis, ties x, y, z).
float breachLightShadow(uint sceneLight, vec3 lightPos, vec3 p, vec3 n, vec3 l) {
    uint e = lightShadows[sceneLight];
    if (e == kNoShadow) return 1.0;
    uint first = e & 0xFFFFu;
    if ((e >> 16) == 6u) {
        vec3 d = p - lightPos, a = abs(d);
        uint face = (a.x >= a.y && a.x >= a.z) ? (d.x >= 0.0 ? 0u : 1u) : (a.y >= a.z ? (d.y >= 0.0 ? 2u : 3u)
                                                                                      : (d.z >= 0.0 ? 4u : 5u));
        first += face;
    }
    return breachShadowView(first, p, n, l);
}
