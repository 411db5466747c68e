// Vertex formats of the mesh pool: how one vertex becomes 32-bit words in the vertex SSBO that vertex_fetch.glsl
// pulls from, and how a mesh's UVs become its own stream of words in the UV SSBO. Packed quantizes normals
// (octahedral snorm16) and, per mesh, UVs (unorm16 over the mesh's UV rectangle, where that is precise enough for
// the textures the mesh is drawn with); Float32 is the unquantized reference.
#pragma once

#include "breach/scene/scene.h"
#include "breach/scene/vertex_encoding.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace breach {

// "packed" or "float32"; false on anything else (out is left alone).
bool parseVertexFormat(const std::string& name, VertexFormat& out);
const char* vertexFormatName(VertexFormat format);

// Words per vertex of the vertex stream, in order:
//   Packed:  pos.x pos.y pos.z (float bits), octahedral normal (snorm16x2)   = 4 words
//   Float32: px py pz nx ny nz                                               = 6 words
// Positions stay float in both: quantizing them needs per-mesh ranges and cracks shared edges between meshes.
// UVs are not in this stream: each mesh that has them gets its own UV stream (UvEncoding), found through its mesh
// record, so a mesh without UVs stores none and every mesh gets the precision its own UVs and textures need.
struct VertexLayout {
    VertexFormat format = VertexFormat::Packed;
    bool hasUv = false; // some mesh has UVs: the shaders decode UV streams (else every UV is zero)
    bool hasUv1 = false;   // some mesh has TEXCOORD_1 (else the shaders have no second set)
    bool hasColor = false; // some mesh has COLOR_0 (else the shaders multiply by no vertex colour)
    uint32_t strideWords = 4;

    static VertexLayout make(VertexFormat format, bool hasUv, bool hasUv1 = false, bool hasColor = false);
    // Only attributes the scene has: each stream kind when any mesh has it.
    static VertexLayout forScene(const Scene& scene, VertexFormat format);
    // Whether the shaders declare the streams' SSBO (some mesh has a UV, TEXCOORD_1 or colour stream).
    bool hasStreams() const { return hasUv || hasUv1 || hasColor; }
    // VERTEX_STRIDE, VERTEX_PACKED, VERTEX_HAS_UV, VERTEX_HAS_UV1, VERTEX_HAS_COLOR for vertex_fetch.glsl.
    std::vector<std::pair<std::string, std::string>> shaderDefines() const;
};

// The per-mesh rule. Unorm16 codes over the mesh's own UV rectangle decode to offset + code * step, exactly (step is
// a power of two and the offset on its grid: no float rounding on either side), so a UV is at most step / 2 from
// its decode, and a UV on the step's grid (an integer, a texel corner of a power-of-two texture of up to 1 / step
// texels) decodes to itself. step < 2 * range / 65535; the error in texels is step / 2 * texelsPerUv.
// Packed stores Unorm16 when that is <= kUvMaxErrorTexels on both axes, else Float2: with power-of-two textures,
// Unorm16 exactly when (UV range) x texelsPerUv <= 65535 * 2 * kUvMaxErrorTexels.
// Float32 stores Float2 for every mesh with UVs.
// texelsPerUv: the largest texture dimension (width or height) the mesh is sampled with (meshTexelsPerUv); at
// least kMinTexelsPerUv is assumed, because the UV debug view writes fract(uv) to 8-bit colour.
constexpr float kUvMaxErrorTexels = 1.0f / 64.0f;
constexpr float kMinTexelsPerUv = 256.0f;
constexpr double kMinUvStep = 1.0 / 1099511627776.0; // 2^-40: decodes stay clear of float denormals
// What MeshPool::add assumes when the caller does not say: a 4096-texel texture.
constexpr float kDefaultTexelsPerUv = 4096.0f;
UvEncoding chooseUvEncoding(const Mesh& mesh, VertexFormat format, float texelsPerUv);
// The same rule for TEXCOORD_1 (mesh.uvs1), with the texels of the slots that sample set 1 (meshTexelsPerUv1).
UvEncoding chooseUv1Encoding(const Mesh& mesh, VertexFormat format, float texelsPerUv);

// Per scene mesh: the largest base-colour texture dimension over the materials of the objects that draw it
// (0 when no object samples a texture with it: no UVs, or untextured materials only).
std::vector<float> meshTexelsPerUv(const Scene& scene);
// Per scene mesh: the largest dimension of the textures its objects' materials sample with TEXCOORD_1 (0: none).
std::vector<float> meshTexelsPerUv1(const Scene& scene);

// Appends mesh.positions.size() * encoding.wordsPerVertex() words (nothing for UvFormat::None or a mesh without UVs).
void appendUvs(const Mesh& mesh, const UvEncoding& encoding, std::vector<uint32_t>& out);
// The same for TEXCOORD_1 (mesh.uvs1); decodeUv reads both.
void appendUvs1(const Mesh& mesh, const UvEncoding& encoding, std::vector<uint32_t>& out);
// Decodes one vertex's UV from its first UV word, operation for operation as fetchUv in vertex_fetch.glsl.
glm::vec2 decodeUv(const UvEncoding& encoding, const uint32_t* vertexWords);

// Octahedral normal in two snorm16 (x in the low half, GLSL packSnorm2x16/unpackSnorm2x16 convention). The encode
// tries the 4 neighbouring codes and keeps the one whose decode is closest in angle; zero or non-finite input
// encodes +Z. decodeOctahedral is the same arithmetic, in the same order, as the GLSL decode in vertex_fetch.glsl.
uint32_t encodeOctahedral(glm::vec3 n);
glm::vec3 decodeOctahedral(uint32_t word);

// Two IEEE halves, x in the low half (GLSL packHalf2x16 convention), round to nearest even; overflow gives inf.
// (No longer a pool format: half UVs resolved 1/64 at |u| = 16, a texel or more of common textures.)
uint32_t packHalf2(glm::vec2 v);
glm::vec2 unpackHalf2(uint32_t word); // exact, as GLSL unpackHalf2x16

// Two unorm16 (GLSL packUnorm2x16 convention: round(clamp(v, 0, 1) * 65535), x in the low half).
uint32_t packUnorm2(glm::vec2 v);
glm::vec2 unpackUnorm2(uint32_t word);

// What MeshPool::uploadScene stores for a scene in a format, in bytes (its used words, not its capacity): the vertex
// stream (strideWords per vertex), each mesh's UV stream (chosen by chooseUvEncoding with meshTexelsPerUv, none
// where the layout has no UVs) and the u32 indices (level 0 and the LOD levels). GL-free, so breach-condition can print it.
struct PoolBytes {
    uint64_t vertices = 0;                               // vertex count over the scene's meshes (each mesh once)
    uint64_t vertexBytes = 0, uvBytes = 0, indexBytes = 0; // uvBytes: every stream (UV, TEXCOORD_1, colour)
    double perVertex() const { return vertices ? double(vertexBytes + uvBytes) / double(vertices) : 0.0; }
};
PoolBytes poolBytes(const Scene& scene, VertexFormat format);

// Appends mesh.positions.size() * layout.strideWords words (positions and normals). A mesh without normals gets
// +Z (as the direct renderer does). UVs go to the mesh's UV stream (appendUvs).
void appendVertices(const Mesh& mesh, const VertexLayout& layout, std::vector<uint32_t>& out);

// A mesh's pool words (Mesh::poolVertices) for a layout: appendVertices, and appendUvs with the UV stream
// MeshPool::add would choose for texelsPerUv (none where the layout has no UVs), TEXCOORD_1's for texelsPerUv1 and
// the colour stream likewise.
PoolVertices encodePoolVertices(const Mesh& mesh, const VertexLayout& layout, float texelsPerUv,
                                float texelsPerUv1 = kDefaultTexelsPerUv);
// Every mesh's, as MeshPool::uploadScene would write them for this scene (VertexLayout::forScene, meshTexelsPerUv):
// what breach-condition --vertex-format stores.
void encodePoolVertices(Scene& scene, VertexFormat format);
// Whether a pool of this layout uploads mesh.poolVertices as they are (same format; UV, TEXCOORD_1 and colour words
// only where the layout decodes them); else it encodes the floats.
bool poolVerticesFit(const Mesh& mesh, const VertexLayout& layout);
// "" when mesh.poolVertices is absent or agrees with the mesh's floats; else why, without the mesh's path. Sizes;
// positions bit for bit; Float32 normals bit for bit (+Z for a mesh without normals), packed ones within 0.1 degrees
// of a normal of length > 0.5; Float2 UVs bit for bit, Unorm16 ones decoding within half a step, with a finite
// offset and a power-of-two step in [2^-40, 2^64]; a UV stream exactly when the mesh has UVs. What the package
// reader and writer require, so a package's pool words draw what its floats say. TEXCOORD_1 words as UV words;
// colour words as checkColorWords (vertex/color_stream.h).
std::string checkPoolVertices(const Mesh& mesh);

} // namespace breach
