// Programmable vertex pulling: the mesh pool's vertices are one uint[] SSBO, decoded here from gl_VertexID
// (which already includes the draw's baseVertex); each mesh's UVs (TEXCOORD_0, TEXCOORD_1) and COLOR_0 are streams
// of their own in a second uint[] SSBO, in the formats its mesh record names. Layouts per
// src/breach/vertex/vertex_format.h and color_stream.h.
#include "shared/constants.h"
#include "shared/gpu_records.h"

#if !defined(VERTEX_STRIDE) || !defined(VERTEX_PACKED) || !defined(VERTEX_HAS_UV) || !defined(VERTEX_HAS_UV1) || \
    !defined(VERTEX_HAS_COLOR)
#error "vertex_fetch.glsl needs VertexLayout::shaderDefines()"
#endif

layout(std430, binding = kVertexBinding) readonly buffer VertexPool { uint vertexWords[]; };
#if VERTEX_HAS_UV || VERTEX_HAS_UV1 || VERTEX_HAS_COLOR
layout(std430, binding = kUvBinding) readonly buffer UvPool { uint uvWords[]; };
#endif

struct PulledVertex {
    vec3 position;
    vec3 normal;
    vec2 uv;
#if VERTEX_HAS_UV1
    vec2 uv1;
#endif
#if VERTEX_HAS_COLOR
    vec4 color;
#endif
};

// `precise` keeps the compiler from reassociating or fusing into fma, so the result matches the C++
// decodeOctahedral operation for operation (the GL test compares them).
vec3 decodeOctahedral(uint word) {
    precise vec2 e = unpackSnorm2x16(word);
    precise float z = 1.0 - abs(e.x) - abs(e.y);
    precise float t = max(-z, 0.0);
    precise float x = e.x + (e.x >= 0.0 ? -t : t);
    precise float y = e.y + (e.y >= 0.0 ? -t : t);
    precise float len2 = x * x + y * y + z * z;
    precise float inv = 1.0 / sqrt(len2);
    return vec3(x * inv, y * inv, z * inv);
}

#if VERTEX_HAS_UV || VERTEX_HAS_UV1
// The UV of the mesh's vertex `local` (0-based within the mesh) in a stream of `format` from word `first`.
// Unorm16: offset + float(code) * step, as the C++ decodeUv; with a power-of-two step and the offset on its grid
// this is exact arithmetic (vertex_format.h), so no driver's rounding or fma can make it differ.
vec2 fetchUvStream(uint format, uint first, vec4 decode, uint local) {
    if (format == kUvUnorm16) {
        uint w = uvWords[first + local];
        precise vec2 scaled = vec2(float(w & 0xFFFFu), float(w >> 16u)) * decode.zw;
        precise vec2 uv = decode.xy + scaled;
        return uv;
    }
    if (format == kUvFloat2) {
        uint base = first + 2u * local;
        return vec2(uintBitsToFloat(uvWords[base]), uintBitsToFloat(uvWords[base + 1u]));
    }
    return vec2(0.0); // kUvNone
}
#endif
#if VERTEX_HAS_UV
vec2 fetchUv(MeshRecord m, uint local) { return fetchUvStream(m.uv.x, m.uv.y, m.uvDecode, local); }
#endif
#if VERTEX_HAS_UV1
vec2 fetchUv1(MeshRecord m, uint local) { return fetchUvStream(m.streams.z, m.streams.w, m.uv1Decode, local); }
#endif
#if VERTEX_HAS_COLOR
// COLOR_0 of the mesh's vertex `local`, as decodeColor in color_stream.cpp (unpackUnorm: code / 255 or / 65535).
vec4 fetchColor(MeshRecord m, uint local) {
    uint format = m.streams.x, first = m.streams.y;
    if (format == kColorUnorm8) return unpackUnorm4x8(uvWords[first + local]);
    if (format == kColorUnorm16) {
        uint base = first + 2u * local;
        return vec4(unpackUnorm2x16(uvWords[base]), unpackUnorm2x16(uvWords[base + 1u]));
    }
    if (format == kColorFloat4) {
        uint base = first + 4u * local;
        return vec4(uintBitsToFloat(uvWords[base]), uintBitsToFloat(uvWords[base + 1u]),
                    uintBitsToFloat(uvWords[base + 2u]), uintBitsToFloat(uvWords[base + 3u]));
    }
    return vec4(1.0); // kColorNone
}
#endif

// vertexIndex: the pool vertex (gl_VertexID of a draw whose baseVertex is m.range.z); m: its mesh's record.
PulledVertex fetchVertex(uint vertexIndex, MeshRecord m) {
    uint base = vertexIndex * uint(VERTEX_STRIDE);
    PulledVertex v;
    v.position = vec3(uintBitsToFloat(vertexWords[base + 0u]), uintBitsToFloat(vertexWords[base + 1u]),
                      uintBitsToFloat(vertexWords[base + 2u]));
#if VERTEX_PACKED
    v.normal = decodeOctahedral(vertexWords[base + 3u]);
#else
    v.normal = vec3(uintBitsToFloat(vertexWords[base + 3u]), uintBitsToFloat(vertexWords[base + 4u]),
                    uintBitsToFloat(vertexWords[base + 5u]));
#endif
#if VERTEX_HAS_UV
    v.uv = fetchUv(m, vertexIndex - m.range.z);
#else
    v.uv = vec2(0.0);
#endif
#if VERTEX_HAS_UV1
    v.uv1 = fetchUv1(m, vertexIndex - m.range.z);
#endif
#if VERTEX_HAS_COLOR
    v.color = fetchColor(m, vertexIndex - m.range.z);
#endif
    return v;
}
