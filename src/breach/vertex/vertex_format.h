// Vertex formats of the mesh pool: how one vertex becomes 32-bit words in the vertex SSBO that vertex_fetch.glsl
// pulls from. Packed quantizes normals (octahedral snorm16) and UVs (half); Float32 is the unquantized reference.
#pragma once

#include "breach/scene/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace breach {

enum class VertexFormat { Packed, Float32 };

// "packed" or "float32"; false on anything else (out is left alone).
bool parseVertexFormat(const std::string& name, VertexFormat& out);
const char* vertexFormatName(VertexFormat format);

// Words per vertex, in order:
//   Packed:  pos.x pos.y pos.z (float bits), octahedral normal (snorm16x2), [uv]           = 4 or 5 words
//            uv is unorm16x2 (1/65535 steps) when every UV of the scene lies in [0, 1], else half2 (UVs that
//            repeat need the range; half resolves 1/2048 near 1, which shifted texels in the milk truck's atlas)
//   Float32: px py pz nx ny nz [u v]                                                        = 6 or 8 words
// Positions stay float in both: quantizing them needs per-mesh ranges and cracks shared edges between meshes.
struct VertexLayout {
    VertexFormat format = VertexFormat::Packed;
    bool hasUv = false;
    bool uvUnorm = false; // Packed only: UVs as unorm16x2 instead of half2
    uint32_t strideWords = 4;

    static VertexLayout make(VertexFormat format, bool hasUv, bool uvUnorm = false);
    // Only attributes the scene has are stored: UVs when any mesh has them (the others then get zero UVs).
    static VertexLayout forScene(const Scene& scene, VertexFormat format);
    // VERTEX_STRIDE, VERTEX_PACKED, VERTEX_HAS_UV, VERTEX_UV_UNORM for vertex_fetch.glsl.
    std::vector<std::pair<std::string, std::string>> shaderDefines() const;
};

// Octahedral normal in two snorm16 (x in the low half, GLSL packSnorm2x16/unpackSnorm2x16 convention). The encode
// tries the 4 neighbouring codes and keeps the one whose decode is closest in angle; zero or non-finite input
// encodes +Z. decodeOctahedral is the same arithmetic, in the same order, as the GLSL decode in vertex_fetch.glsl.
uint32_t encodeOctahedral(glm::vec3 n);
glm::vec3 decodeOctahedral(uint32_t word);

// Two IEEE halves, x in the low half (GLSL packHalf2x16 convention), round to nearest even; overflow gives inf.
uint32_t packHalf2(glm::vec2 v);
glm::vec2 unpackHalf2(uint32_t word); // exact, as GLSL unpackHalf2x16

// Two unorm16 (GLSL packUnorm2x16 convention: round(clamp(v, 0, 1) * 65535), x in the low half).
uint32_t packUnorm2(glm::vec2 v);
glm::vec2 unpackUnorm2(uint32_t word);

// Appends mesh.positions.size() * layout.strideWords words. A mesh without normals gets +Z (as the direct
// renderer does); without UVs, zero UVs when the layout has them.
void appendVertices(const Mesh& mesh, const VertexLayout& layout, std::vector<uint32_t>& out);

} // namespace breach
