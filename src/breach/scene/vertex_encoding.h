// What a mesh's vertices look like in the GPU mesh pool, as plain data: the vertex formats, a mesh's UV stream
// format, and PoolVertices, a mesh's vertices already in one of them (a package's: breach-condition --vertex-format).
// Here, below the vertex module that makes and reads these words (vertex/vertex_format.h), because a Mesh carries
// them.
#pragma once

#include "breach/scene/bytes.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace breach {

enum class VertexFormat { Packed, Float32 };

// Words per vertex of the vertex stream (vertex/vertex_format.h has the layout): Packed 4, Float32 6.
constexpr uint32_t strideWords(VertexFormat format) { return format == VertexFormat::Packed ? 4u : 6u; }

// One mesh's UV stream (values are gpu::kUv* of glsl/shared/constants.h, stored in MeshRecord.uv.x).
enum class UvFormat : uint32_t {
    None = 0,    // no UVs: no words
    Unorm16 = 1, // 1 word per vertex: codes qu | qv << 16; uv = offset + float(q) * step, per axis
    Float2 = 2,  // 2 words per vertex: u, v float bits (exact)
};

struct UvEncoding {
    UvFormat format = UvFormat::None;
    glm::vec2 offset{0.0f}; // Unorm16: the mesh's lowest UV, rounded down to a multiple of step
    glm::vec2 step{0.0f};   // Unorm16: a power of two, the smallest whose 65536 codes cover the mesh's UV range
    uint32_t wordsPerVertex() const { return format == UvFormat::Unorm16 ? 1u : format == UvFormat::Float2 ? 2u : 0u; }
};

// One mesh's COLOR_0 stream (values are gpu::kColor* of glsl/shared/constants.h, stored in MeshRecord.streams.x).
enum class ColorFormat : uint32_t {
    None = 0,    // no COLOR_0: no words (the colour is 1)
    Unorm8 = 1,  // 1 word per vertex: r | g << 8 | b << 16 | a << 24, c = float(q) / 255 (GLSL unpackUnorm4x8)
    Unorm16 = 2, // 2 words per vertex: r | g << 16, b | a << 16, c = float(q) / 65535
    Float4 = 3,  // 4 words per vertex: r, g, b, a float bits (exact)
};
constexpr uint32_t colorWordsPerVertex(ColorFormat f) {
    return f == ColorFormat::Unorm8 ? 1u : f == ColorFormat::Unorm16 ? 2u : f == ColorFormat::Float4 ? 4u : 0u;
}

// A mesh's vertices in one pool format, made from its floats by encodePoolVertices (vertex/vertex_format.h) for the
// scene it belongs to (the UV choice depends on the textures its objects sample): the words MeshPool would write,
// so it uploads them as they are when its layout has this format. Little-endian u32 words.
struct PoolVertices {
    VertexFormat format = VertexFormat::Packed;
    UvEncoding uv;     // the mesh's UV stream (None: no words)
    Bytes vertexWords; // positions.size() * strideWords(format) * 4 bytes
    Bytes uvWords;     // positions.size() * uv.wordsPerVertex() * 4 bytes
    UvEncoding uv1;    // the mesh's TEXCOORD_1 stream (None: no words)
    Bytes uv1Words;    // positions.size() * uv1.wordsPerVertex() * 4 bytes
    ColorFormat color = ColorFormat::None; // the mesh's COLOR_0 stream
    Bytes colorWords;  // positions.size() * colorWordsPerVertex(color) * 4 bytes
};

} // namespace breach
