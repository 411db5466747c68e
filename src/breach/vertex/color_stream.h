// COLOR_0 as a per-mesh stream of the mesh pool (beside the UV streams, in the same SSBO): the format chosen per
// mesh, its words, and the decode vertex_fetch.glsl's fetchColor does. GL-free, so the CPU tests and
// breach-condition use the same code as the upload.
#pragma once

#include "breach/scene/scene.h"
#include "breach/scene/vertex_encoding.h"

#include <cstdint>
#include <string>
#include <vector>

namespace breach {

// The per-mesh rule, lossless where it can be:
// - Unorm8 (1 word) where every component is exactly float(q) / 255 for a code q: a normalized UNSIGNED_BYTE
//   source (the importer's float(q / 255.0) is that float for every q), or floats on that grid. Both formats.
// - Packed only: Unorm16 (2 words) where every component is in [0, 1]. The error is at most 1 / 131070
//   (7.6e-6, or exactly 0 for a normalized UNSIGNED_SHORT source, which decodes to itself); the smallest step of
//   the 8-bit sRGB output is 1 / (255 * 12.92) = 3.0e-4 in linear light (at black), 40 times larger.
// - Else Float4 (4 words, exact); Float32 stores Float4 wherever Unorm8 is not exact.
ColorFormat chooseColorFormat(const Mesh& mesh, VertexFormat format);

// Appends positions.size() * colorWordsPerVertex(format) words (nothing for None or a mesh without colours).
void appendColors(const Mesh& mesh, ColorFormat format, std::vector<uint32_t>& out);
// Decodes one vertex's colour from its first word, as fetchColor in vertex_fetch.glsl (None: 1).
glm::vec4 decodeColor(ColorFormat format, const uint32_t* vertexWords);

// "" when the words draw the mesh's colours: a stream exactly when the mesh has colours, the size, Float4 bit for
// bit, Unorm8 decoding to the same float, Unorm16 within half a step. What the package reader requires.
std::string checkColorWords(const Mesh& mesh, ColorFormat format, const Bytes& words);

} // namespace breach
