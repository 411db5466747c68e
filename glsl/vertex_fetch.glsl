// Programmable vertex pulling: the mesh pool's vertices are one uint[] SSBO, decoded here from gl_VertexID
// (which already includes the draw's baseVertex). Layout per src/breach/resources/vertex_format.h.
#include "shared/constants.h"

#ifndef VERTEX_UV_UNORM
#define VERTEX_UV_UNORM 0
#endif
#if !defined(VERTEX_STRIDE) || !defined(VERTEX_PACKED) || !defined(VERTEX_HAS_UV)
#error "vertex_fetch.glsl needs VertexLayout::shaderDefines()"
#endif

layout(std430, binding = kVertexBinding) readonly buffer VertexPool { uint vertexWords[]; };

struct PulledVertex {
    vec3 position;
    vec3 normal;
    vec2 uv;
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

PulledVertex fetchVertex(uint vertexIndex) {
    uint base = vertexIndex * uint(VERTEX_STRIDE);
    PulledVertex v;
    v.position = vec3(uintBitsToFloat(vertexWords[base + 0u]), uintBitsToFloat(vertexWords[base + 1u]),
                      uintBitsToFloat(vertexWords[base + 2u]));
#if VERTEX_PACKED
    v.normal = decodeOctahedral(vertexWords[base + 3u]);
#if VERTEX_HAS_UV
#if VERTEX_UV_UNORM
    v.uv = unpackUnorm2x16(vertexWords[base + 4u]);
#else
    v.uv = unpackHalf2x16(vertexWords[base + 4u]);
#endif
#else
    v.uv = vec2(0.0);
#endif
#else
    v.normal = vec3(uintBitsToFloat(vertexWords[base + 3u]), uintBitsToFloat(vertexWords[base + 4u]),
                    uintBitsToFloat(vertexWords[base + 5u]));
#if VERTEX_HAS_UV
    v.uv = vec2(uintBitsToFloat(vertexWords[base + 6u]), uintBitsToFloat(vertexWords[base + 7u]));
#else
    v.uv = vec2(0.0);
#endif
#endif
    return v;
}
