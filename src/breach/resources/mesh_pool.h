// Every mesh of a scene in one vertex SSBO (pulled by vertex_fetch.glsl), one UV SSBO (each mesh's UV stream, in
// the format chosen for that mesh: vertex/vertex_format.h) and one index buffer (each mesh's level 0, then its LOD
// levels), sub-allocated, plus the mesh table SSBO of gpu::MeshRecord and the LOD table SSBO of gpu::MeshLodRecord
// (the cull pass picks a level per object). Work happens at load time or on change, never per frame.
#pragma once

#include "breach/gl/handles.h"
#include "breach/resources/range_allocator.h"
#include "breach/vertex/vertex_format.h"
#include "breach/scene/scene.h"
#include "shared/gpu_records.h"

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace breach {

class MeshPool {
public:
    static constexpr uint32_t kNoMesh = 0xFFFFFFFFu;

    struct PoolStats {
        uint64_t vertexWordsUsed = 0, vertexWordsCapacity = 0;
        uint64_t uvWordsUsed = 0, uvWordsCapacity = 0;
        uint64_t indicesUsed = 0, indicesCapacity = 0; // level 0 and LOD levels
        uint64_t lodIndicesUsed = 0;                   // of indicesUsed: the LOD levels'
        uint64_t lodRecordsUsed = 0, lodRecordsCapacity = 0;
        uint32_t vertexFreeBlocks = 0, indexFreeBlocks = 0;
        double vertexFragmentation = 0.0, indexFragmentation = 0.0;
        uint64_t tableBytes = 0;  // mesh table capacity in bytes
        // Adds so far whose vertices were uploaded as the mesh carried them (Mesh::poolVertices in this layout's
        // format: a package conditioned for it) and adds that encoded the floats.
        uint64_t meshesStored = 0, meshesConverted = 0;
        uint64_t bytes() const;   // GPU memory of all five buffers
    };

    MeshPool() = default;
    MeshPool(MeshPool&&) noexcept = default;
    MeshPool& operator=(MeshPool&&) noexcept = default;
    MeshPool(const MeshPool&) = delete;
    MeshPool& operator=(const MeshPool&) = delete;

    // Capacities in vertices, indices and UV words (0 is allowed: the buffers then start at one element). false +
    // why when they exceed what the context can bind as one SSBO (GL_MAX_SHADER_STORAGE_BLOCK_SIZE) or 2^31 elements.
    bool create(const VertexLayout& layout, uint64_t initialVertexCapacity, uint64_t initialIndexCapacity,
                std::string& why, uint64_t initialUvWordCapacity = 0, uint64_t initialLodCapacity = 0);

    // Sizes the buffers for the whole scene in one allocation (no growth while adding) and adds every mesh in
    // order: meshIds[i] is the id of scene.meshes[i], its UVs encoded for the textures the scene's objects draw it
    // with (meshTexelsPerUv). false + why when the scene does not fit the limits above or has UVs the layout lacks.
    bool uploadScene(const Scene& scene, std::vector<uint32_t>& meshIds, std::string& why);

    // Uploads one mesh and returns its id (the lowest free one: ids of removed meshes are reused). A full buffer
    // is reallocated at about twice the size with its contents copied, so earlier meshes keep their offsets.
    // texelsPerUv: the largest texture dimension the mesh is drawn with, which chooses its UV format
    // (chooseUvEncoding); a layout without UVs stores none. A mesh with pool words that fit the layout
    // (poolVerticesFit: a package conditioned for this format) is uploaded as those words, with their UV stream,
    // without conversion. kNoMesh when the mesh cannot fit under the limits above (nothing changes then).
    // texelsPerUv1 does the same for TEXCOORD_1; the colour stream's format follows chooseColorFormat.
    uint32_t add(const Mesh& mesh, float texelsPerUv = kDefaultTexelsPerUv, float texelsPerUv1 = kDefaultTexelsPerUv);
    // Frees the mesh's ranges and zeroes its record (indexCount 0), so a stale draw draws nothing. The id must be
    // live: anything else is a caller bug and aborts.
    void remove(uint32_t id);

    const gpu::MeshRecord& record(uint32_t id) const;
    // Vertices of mesh id in the vertex buffer (from record(id).range.z on); 0 for an id that is not live.
    uint64_t vertexCount(uint32_t id) const { return id < slots_.size() && slots_[id].live ? slots_[id].vertexCount : 0; }
    // Vertices the vertex buffer holds room for.
    uint64_t vertexCapacity() const { return vertexRanges_.capacity(); }
    // The UV stream format of a live mesh (also in its record: uv.x, uvDecode).
    const UvEncoding& uvEncoding(uint32_t id) const;
    // Its TEXCOORD_1 stream format (record: streams.z, uv1Decode) and colour stream format (streams.x).
    const UvEncoding& uv1Encoding(uint32_t id) const;
    ColorFormat colorFormat(uint32_t id) const;
    uint32_t meshCount() const { return liveCount_; }
    uint32_t tableSize() const { return uint32_t(records_.size()); }
    const VertexLayout& layout() const { return layout_; }

    // Vertex SSBO at kVertexBinding, UV SSBO at kUvBinding, mesh table at kMeshBinding, LOD table at
    // kMeshLodBinding. The index buffer goes on the renderer's VAO.
    void bind() const;
    GLuint indexBuffer() const { return indices_.get(); }
    GLuint vertexBuffer() const { return vertices_.get(); }
    GLuint uvBuffer() const { return uvs_.get(); }
    GLuint meshTable() const { return table_.get(); }
    GLuint lodTable() const { return lods_.get(); }
    // Bumped whenever any of the five buffers is replaced: the renderer then re-attaches the element buffer.
    uint64_t generation() const { return generation_; }

    PoolStats stats() const;

private:
    // A mesh's streams in the UV buffer, one range in this order: TEXCOORD_0, TEXCOORD_1, COLOR_0.
    struct Streams {
        UvEncoding uv, uv1;
        ColorFormat color = ColorFormat::None;
        uint64_t wordsPerVertex() const { return uv.wordsPerVertex() + uv1.wordsPerVertex() + colorWordsPerVertex(color); }
    };
    struct Slot {
        uint64_t vertexOffset = 0, vertexCount = 0;
        uint64_t uvOffset = 0, uvCount = 0; // in words: every stream of the mesh
        uint64_t indexOffset = 0, indexCount = 0; // level 0 and the LOD levels after it
        uint64_t lodOffset = 0, lodCount = 0;     // MeshLodRecords
        Streams streams;
        bool live = false;
    };

    // Grows each part so that the given extra counts fit without another reallocation; false if over a limit.
    bool fits(uint64_t vertices, uint64_t indices, uint64_t uvWords, uint64_t records, uint64_t lods) const;
    void reserve(uint64_t vertices, uint64_t indices, uint64_t uvWords, uint64_t records, uint64_t lods);
    Streams encodingFor(const Mesh& mesh, float texelsPerUv, float texelsPerUv1) const;
    void uploadStreams(const Mesh& mesh, const Slot& slot, bool stored);
    void writeRecord(uint32_t id);

    VertexLayout layout_;
    gl::Buffer vertices_, uvs_, indices_, table_, lods_;
    RangeAllocator vertexRanges_, uvRanges_, indexRanges_, lodRanges_; // in vertices, words, indices, LOD records
    uint64_t tableCapacity_ = 0;                // records
    uint64_t maxVertices_ = 0, maxUvWords_ = 0, maxIndices_ = 0, maxRecords_ = 0, maxLods_ = 0;
    uint64_t lodIndicesUsed_ = 0;
    std::vector<gpu::MeshRecord> records_;      // CPU copy of the table, one per id
    std::vector<Slot> slots_;
    std::set<uint32_t> freeIds_;
    uint32_t liveCount_ = 0;
    uint64_t generation_ = 0;
    uint64_t storedAdds_ = 0, convertedAdds_ = 0;
};

} // namespace breach
