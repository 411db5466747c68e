// Forward+ light lists for draw shaders: the tile records and index list that render/light_grid.h builds (and
// binds with bindForDraw), the scene's LightRecords, and the light-tiles debug colour. A pixel's lights are
//     uvec2 tl = breachTileLights(ivec2(gl_FragCoord.xy) - viewportOrigin);
//     for (uint k = 0u; k < tl.y; ++k) { LightRecord l = lights[lightIndices[tl.x + k]]; ... }
// in ascending light index, the order a renderer that loops over every light uses. The tile count across comes
// from the view's viewport width (ViewData.params.z); the tiles count from the view's lower-left pixel.
#include "frame_block.glsl"
#include "shared/gpu_records.h"

layout(std430, binding = kLightBinding) readonly buffer Lights { LightRecord lights[]; };
layout(std430, binding = kLightTileBinding) readonly buffer LightTiles { uvec2 lightTiles[]; }; // (offset, count)
layout(std430, binding = kLightIndexBinding) readonly buffer LightIndices { uint lightIndices[]; };

// (offset into lightIndices, count) of the tile that holds pixelInView (pixels from the view's lower-left corner;
// clamped into the view, so a helper invocation just outside it reads its neighbour's tile).
uvec2 breachTileLights(ivec2 pixelInView) {
    uvec2 tiles = (view.params.zw + kLightTileSize - 1u) / kLightTileSize;
    uvec2 t = min(uvec2(max(pixelInView, ivec2(0))) / kLightTileSize, max(tiles, uvec2(1u)) - 1u);
    return lightTiles[t.y * tiles.x + t.x];
}

// Inferno (a perceptually uniform ramp, dark to light), Matt Zucker's degree-6 polynomial fit; sRGB-encoded values.
vec3 breachInferno(float t) {
    const vec3 c0 = vec3(0.0002189403691192265, 0.001651004631001012, -0.01948089843709184);
    const vec3 c1 = vec3(0.1065134194856116, 0.5639564367884091, 3.932712388889277);
    const vec3 c2 = vec3(11.60249308247187, -3.972853965665698, -15.9423941062914);
    const vec3 c3 = vec3(-41.70399613139459, 17.43639888205313, 44.35414519872813);
    const vec3 c4 = vec3(77.162935699427, -33.40235894210092, -81.80730925738993);
    const vec3 c5 = vec3(-71.31942824499214, 32.62606426397723, 73.20951985803202);
    const vec3 c6 = vec3(25.13112622477341, -12.24266895238567, -23.07032500287172);
    return clamp(c0 + t * (c1 + t * (c2 + t * (c3 + t * (c4 + t * (c5 + t * c6))))), 0.0, 1.0);
}

// Light-tiles debug view (kDebugLightTiles): the number of lights in a tile as a colour. 0 is black; 1 to 64
// lights climb the inferno ramp linearly from dark purple (1) to pale yellow (64 and more: it saturates there);
// a tile at the per-tile limit (kMaxLightsPerTile, lights may have been dropped) is cyan, a hue the ramp never
// takes. Returns linear RGB (the sRGB ramp decoded), as the draw shaders' outputs are encoded to sRGB on write.
vec3 breachHeatColor(uint count) {
    if (count == 0u) return vec3(0.0);
    vec3 c = count >= kMaxLightsPerTile ? vec3(0.0, 1.0, 1.0)
                                        : breachInferno(0.15 + 0.85 * float(min(count, 64u) - 1u) / 63.0);
    // sRGB decode (IEC 61966-2-1).
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), greaterThan(c, vec3(0.04045)));
}
