#version 450 core
// Forward+ light culling (render/light_grid.h): one workgroup per kLightTileSize^2-pixel tile of the view.
//  1. Depth bounds: every invocation reads one pixel of the view's depth (reversed-Z, 0 = background); shared
//     atomics keep the nearest and farthest surface depth (depth >= 0, so its float bits order as uints).
//  2. The tile's volume: side planes from the rows of viewProj for the tile's NDC rectangle, depth planes from the
//     depth bounds (Gribb-Hartmann: x >= x0 is row0 - x0 * row3 >= 0, and so on; normalised), and the view-space
//     box of the 8 corners of that frustum piece. A light is listed when its sphere is inside or crosses every
//     plane and reaches the box: both hold for any sphere that contains a point of the tile's surfaces.
//  3. Lights in batches of one per invocation; a shared bitmask ranks the hits of a batch in light order and
//     appends them to the tile's list in shared memory, so a list is ascending and the same on every run. One
//     barrier per batch (the masks are triple-buffered): llvmpipe switches between invocations at each one.
//  4. One invocation takes the tile's place in the index list (one atomic per tile); past kMaxLightsPerTile or the
//     global budget the rest are dropped and counted.
// Float margins: a centre made from two positions relative to the anchor is rounded to ~1e-7 of the larger of |c|
// and |eye - anchor|, planes and corners to ~1e-7 of their terms; 1e-5 of those sizes leaves a wide factor (the
// test compares against the double-precision surface points of every pixel: tests/gl/test_light_grid.cpp).
#include "frame_block.glsl"
#include "shared/gpu_records.h"

layout(local_size_x = kLightTileSize, local_size_y = kLightTileSize) in;
layout(std430, binding = kLightBinding) readonly buffer Lights { LightRecord lights[]; };
layout(std430, binding = kLightTileBinding) writeonly buffer LightTiles { uvec2 lightTiles[]; };
layout(std430, binding = kLightIndexBinding) writeonly buffer LightIndices { uint lightIndices[]; };
layout(std430, binding = kLightStatsBinding) buffer LightStats {
    LightGridStats lightStats;
    uint lightRequested; // entries the tiles asked for (after the per-tile limit): the allocation counter
};
layout(binding = kLightDepthUnit) uniform sampler2D u_depth;
layout(location = kLocLightCount) uniform uint u_lightCount;
layout(location = kLocLightNearToFar) uniform uint u_nearToFar;
layout(location = kLocLightBudget) uniform uint u_budget;
layout(location = kLocLightDepthOrigin) uniform ivec2 u_depthOrigin;
layout(location = kLocLightViewFromClip) uniform mat4 u_viewFromClip;
layout(location = kLocLightViewFromWorld) uniform mat4 u_viewFromWorld;

const uint kGroup = kLightTileSize * kLightTileSize;
const uint kWords = kGroup / 32u;
const float kRel = 1e-5;
const uint kInfBits = 0x7F800000u;

shared uint s_nearBits, s_farBits, s_farAllBits; // surface depth max / min; min over every pixel (background = 0)
shared vec4 s_planes[6];
shared vec4 s_boxMin, s_boxMax;                   // view space; w: 1 when the box is finite
shared uint s_mask[3u * kWords];                  // hit bits of a batch, triple-buffered
shared uint s_list[kMaxLightsPerTile];
shared uint s_offset, s_written;

vec4 viewProjRow(int r) {
    return vec4(view.viewProj[0][r], view.viewProj[1][r], view.viewProj[2][r], view.viewProj[3][r]);
}

// A plane that rejects nothing where the combination has no direction (the far plane of an infinite projection).
vec4 normalisedPlane(vec4 p) {
    float len = length(p.xyz);
    return len > 1e-30 ? p / len : vec4(0.0, 0.0, 0.0, 1.0);
}

vec3 corner(float x, float y, float d) {
    vec4 v = u_viewFromClip * vec4(x, y, d, 1.0);
    return v.xyz / v.w;
}

bool sphereInTile(vec3 c, float r) {
    float size = length(c) + length(view.eyeFromAnchor.xyz);
    float rr = r * (1.0 + kRel) + kRel * size;
    for (int i = 0; i < 6; ++i) {
        vec4 p = s_planes[i];
        if (dot(p.xyz, c) + p.w < -(rr + kRel * abs(p.w))) return false;
    }
    if (s_boxMin.w == 0.0) return true;
    vec3 cv = mat3(u_viewFromWorld) * c;
    vec3 q = clamp(cv, s_boxMin.xyz, s_boxMax.xyz) - cv;
    float boxSize = max(max(length(s_boxMin.xyz), length(s_boxMax.xyz)), size);
    float rb = rr + kRel * boxSize;
    return dot(q, q) <= rb * rb;
}

void main() {
    uvec2 size = view.params.zw;
    uvec2 tile = gl_WorkGroupID.xy;
    uint lid = gl_LocalInvocationIndex;
    if (lid == 0u) {
        s_nearBits = 0u;
        s_farBits = kInfBits;
        s_farAllBits = kInfBits;
    }
    if (lid < 3u * kWords) s_mask[lid] = 0u;
    barrier();

    uvec2 pixel = tile * kLightTileSize + gl_LocalInvocationID.xy;
    if (all(lessThan(pixel, size))) {
        float d = texelFetch(u_depth, ivec2(pixel) + u_depthOrigin, 0).r;
        uint bits = d > 0.0 ? floatBitsToUint(d) : 0u; // -0.0 and NaN count as background
        atomicMin(s_farAllBits, bits);
        if (bits != 0u) {
            atomicMax(s_nearBits, bits);
            atomicMin(s_farBits, bits);
        }
    }
    barrier();

    bool nearToFar = u_nearToFar != 0u;
    // Without nearToFar a tile with no surface has nothing to light; with it, blended surfaces may lie anywhere in
    // front of the farthest depth (in front of the background too).
    bool tileActive = nearToFar || s_nearBits != 0u;
    float dNear = nearToFar ? 1.0 : uintBitsToFloat(s_nearBits);
    float dFar = nearToFar ? uintBitsToFloat(s_farAllBits) : uintBitsToFloat(s_farBits);
    vec2 lo = vec2(tile * kLightTileSize) / vec2(size) * 2.0 - 1.0;
    vec2 hi = vec2(min((tile + 1u) * kLightTileSize, size)) / vec2(size) * 2.0 - 1.0;
    if (tileActive && lid < 6u) {
        vec4 r3 = viewProjRow(3);
        vec4 p;
        if (lid == 0u) p = viewProjRow(0) - lo.x * r3;
        else if (lid == 1u) p = hi.x * r3 - viewProjRow(0);
        else if (lid == 2u) p = viewProjRow(1) - lo.y * r3;
        else if (lid == 3u) p = hi.y * r3 - viewProjRow(1);
        else if (lid == 4u) p = dNear * r3 - viewProjRow(2); // depth <= dNear
        else p = viewProjRow(2) - dFar * r3;                  // depth >= dFar
        s_planes[lid] = normalisedPlane(p);
    }
    if (tileActive && lid == 6u) {
        // The far corners are at infinity where dFar is 0 with an infinite far plane: no box then.
        vec4 farW = u_viewFromClip * vec4(lo, dFar, 1.0);
        bool finite = abs(farW.w) > 1e-30;
        vec3 mn = vec3(3.4e38), mx = vec3(-3.4e38);
        for (int k = 0; k < 8 && finite; ++k) {
            vec3 v = corner((k & 1) != 0 ? hi.x : lo.x, (k & 2) != 0 ? hi.y : lo.y, (k & 4) != 0 ? dNear : dFar);
            mn = min(mn, v);
            mx = max(mx, v);
        }
        finite = finite && all(lessThan(abs(mn), vec3(1e30))) && all(lessThan(abs(mx), vec3(1e30)));
        s_boxMin = vec4(mn, finite ? 1.0 : 0.0);
        s_boxMax = vec4(mx, 0.0);
    }
    barrier();

    uint count = 0u; // the same in every invocation: lights this tile touches so far
    uint word = lid >> 5u, below = (1u << (lid & 31u)) - 1u;
    if (tileActive) {
        // Batch b ORs its hits into mask b % 3, reads it after the barrier and clears mask (b + 2) % 3, which
        // batch b - 1 read before this barrier and batch b + 2 writes after the next one: one barrier per batch.
        uint buf = 0u;
        for (uint base = 0u; base < u_lightCount; base += kGroup) {
            uint i = base + lid;
            bool hit = false;
            if (i < u_lightCount) {
                vec4 pr = lights[i].positionRange;
                hit = sphereInTile(pr.xyz - view.eyeFromAnchor.xyz, pr.w);
            }
            if (hit) atomicOr(s_mask[buf + word], 1u << (lid & 31u));
            barrier();
            uint total = 0u, rank = uint(bitCount(s_mask[buf + word] & below));
            for (uint w = 0u; w < kWords; ++w) {
                uint n = uint(bitCount(s_mask[buf + w]));
                total += n;
                rank += w < word ? n : 0u;
            }
            if (hit && count + rank < kMaxLightsPerTile) s_list[count + rank] = i;
            count += total;
            uint later = buf == 0u ? 2u * kWords : buf - kWords; // mask (b + 2) % 3
            if (lid < kWords) s_mask[later + lid] = 0u;
            buf = buf == 2u * kWords ? 0u : buf + kWords;
        }
    }
    // count is the same in every invocation, so the allocation needs no barrier; the one below orders the last
    // batch's s_list writes and s_offset before the copy.
    if (lid == 0u) {
        uint n = min(count, kMaxLightsPerTile), offset = 0u, written = 0u;
        if (n > 0u) {
            offset = atomicAdd(lightRequested, n);
            written = offset < u_budget ? min(n, u_budget - offset) : 0u;
        }
        lightTiles[tile.y * gl_NumWorkGroups.x + tile.x] = uvec2(written > 0u ? offset : 0u, written);
        if (written > 0u) atomicAdd(lightStats.indexCount, written);
        if (count > written) atomicAdd(lightStats.droppedLights, count - written);
        if (count > kMaxLightsPerTile) atomicAdd(lightStats.tilesOverLimit, 1u);
        if (count > 0u) atomicMax(lightStats.maxTileLights, count);
        s_offset = offset;
        s_written = written;
    }
    barrier();
    for (uint k = lid; k < s_written; k += kGroup) lightIndices[s_offset + k] = s_list[k];
}
