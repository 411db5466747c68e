// Mesh pool: range bookkeeping on the CPU, immutable GL buffers that are replaced (with a GPU-side copy) when full.
#include "breach/resources/mesh_pool.h"

#include "breach/vertex/color_stream.h"

#include "shared/constants.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace breach {

static_assert(uint32_t(Topology::Triangles) == gpu::kTopologyTriangles && uint32_t(Topology::Lines) == gpu::kTopologyLines &&
                  uint32_t(Topology::Points) == gpu::kTopologyPoints,
              "MeshRecord.range.w holds the Topology as it is");

namespace {

constexpr uint64_t kRecordBytes = sizeof(gpu::MeshRecord);
constexpr uint64_t kLodBytes = sizeof(gpu::MeshLodRecord);
constexpr uint64_t kMaxElements = 0x7FFFFFFFu; // baseVertex is a GLint; counts are GLsizei
constexpr uint64_t kInitialRecords = 64;

void require(bool ok, const char* what, uint32_t id) {
    if (ok) return;
    std::fprintf(stderr, "MeshPool: %s (id %u)\n", what, id);
    std::abort();
}

// A new immutable buffer of newBytes holding the first copyBytes of old. Immutable storage (not glNamedBufferData)
// because the driver may then place it once; contents change only through glNamedBufferSubData.
gl::Buffer reallocate(const gl::Buffer& old, uint64_t copyBytes, uint64_t newBytes) {
    gl::Buffer b = gl::createBuffer();
    glNamedBufferStorage(b.get(), GLsizeiptr(newBytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
    if (old && copyBytes) glCopyNamedBufferSubData(old.get(), b.get(), 0, 0, GLsizeiptr(copyBytes));
    return b;
}

// Roughly doubles, so n adds cost O(n) copying in total; never past the limit (fits() checked need <= limit).
uint64_t grownCapacity(uint64_t capacity, uint64_t need, uint64_t limit) {
    return std::min(std::max(capacity * 2, capacity + need), limit);
}

} // namespace

uint64_t MeshPool::PoolStats::bytes() const {
    return (vertexWordsCapacity + uvWordsCapacity + indicesCapacity) * 4 + tableBytes + lodRecordsCapacity * kLodBytes;
}

bool MeshPool::create(const VertexLayout& layout, uint64_t initialVertexCapacity, uint64_t initialIndexCapacity,
                      std::string& why, uint64_t initialUvWordCapacity, uint64_t initialLodCapacity) {
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    const uint64_t vertexBytes = uint64_t(layout.strideWords) * 4;
    const uint64_t maxVertices = std::min<uint64_t>(uint64_t(maxBlock) / vertexBytes, kMaxElements);
    const uint64_t maxUvWords = std::min<uint64_t>(uint64_t(maxBlock) / 4, kMaxElements);
    const uint64_t maxLods = std::min<uint64_t>(uint64_t(maxBlock) / kLodBytes, kMaxElements);
    if (initialVertexCapacity > maxVertices || initialIndexCapacity > kMaxElements ||
        initialUvWordCapacity > maxUvWords || initialLodCapacity > maxLods) {
        why = "mesh pool: " + std::to_string(initialVertexCapacity) + " vertices / " +
              std::to_string(initialIndexCapacity) + " indices / " + std::to_string(initialUvWordCapacity) +
              " UV words exceed the limit of " + std::to_string(maxVertices) +
              " vertices (GL_MAX_SHADER_STORAGE_BLOCK_SIZE " + std::to_string(maxBlock) + " bytes) / " +
              std::to_string(kMaxElements) + " indices / " + std::to_string(maxUvWords) + " UV words (" +
              std::to_string(initialLodCapacity) + " LOD levels, limit " + std::to_string(maxLods) + ")";
        return false;
    }
    const uint64_t generation = generation_; // survives re-creation: the buffers are new either way
    *this = MeshPool();
    generation_ = generation;
    layout_ = layout;
    maxVertices_ = maxVertices;
    maxUvWords_ = maxUvWords;
    maxIndices_ = kMaxElements;
    maxRecords_ = std::max<uint64_t>(uint64_t(maxBlock) / kRecordBytes, 1);
    maxLods_ = maxLods;
    lodRanges_ = RangeAllocator(initialLodCapacity);
    vertexRanges_ = RangeAllocator(initialVertexCapacity);
    uvRanges_ = RangeAllocator(initialUvWordCapacity);
    indexRanges_ = RangeAllocator(initialIndexCapacity);
    tableCapacity_ = std::min(kInitialRecords, maxRecords_);
    // GL rejects zero-sized storage, so an empty part still gets one element.
    vertices_ = reallocate(gl::Buffer(), 0, std::max<uint64_t>(initialVertexCapacity, 1) * vertexBytes);
    uvs_ = reallocate(gl::Buffer(), 0, std::max<uint64_t>(initialUvWordCapacity, 1) * 4);
    indices_ = reallocate(gl::Buffer(), 0, std::max<uint64_t>(initialIndexCapacity, 1) * 4);
    table_ = reallocate(gl::Buffer(), 0, tableCapacity_ * kRecordBytes);
    lods_ = reallocate(gl::Buffer(), 0, std::max<uint64_t>(initialLodCapacity, 1) * kLodBytes);
    ++generation_;
    return true;
}

bool MeshPool::fits(uint64_t vertices, uint64_t indices, uint64_t uvWords, uint64_t records, uint64_t lods) const {
    auto partFits = [](const RangeAllocator& r, uint64_t need, uint64_t limit) {
        return need == 0 || r.largestFreeBlock() >= need || (need <= limit && r.capacity() <= limit - need);
    };
    return partFits(vertexRanges_, vertices, maxVertices_) && partFits(indexRanges_, indices, maxIndices_) &&
           partFits(uvRanges_, uvWords, maxUvWords_) && partFits(lodRanges_, lods, maxLods_) && records <= maxRecords_;
}

void MeshPool::reserve(uint64_t vertices, uint64_t indices, uint64_t uvWords, uint64_t records, uint64_t lods) {
    const uint64_t vertexBytes = uint64_t(layout_.strideWords) * 4;
    if (vertices && vertexRanges_.largestFreeBlock() < vertices) {
        const uint64_t cap = grownCapacity(vertexRanges_.capacity(), vertices, maxVertices_);
        vertices_ = reallocate(vertices_, vertexRanges_.capacity() * vertexBytes, cap * vertexBytes);
        vertexRanges_.grow(cap);
        ++generation_;
    }
    if (uvWords && uvRanges_.largestFreeBlock() < uvWords) {
        const uint64_t cap = grownCapacity(uvRanges_.capacity(), uvWords, maxUvWords_);
        uvs_ = reallocate(uvs_, uvRanges_.capacity() * 4, cap * 4);
        uvRanges_.grow(cap);
        ++generation_;
    }
    if (indices && indexRanges_.largestFreeBlock() < indices) {
        const uint64_t cap = grownCapacity(indexRanges_.capacity(), indices, maxIndices_);
        indices_ = reallocate(indices_, indexRanges_.capacity() * 4, cap * 4);
        indexRanges_.grow(cap);
        ++generation_;
    }
    if (lods && lodRanges_.largestFreeBlock() < lods) {
        const uint64_t cap = grownCapacity(lodRanges_.capacity(), lods, maxLods_);
        lods_ = reallocate(lods_, lodRanges_.capacity() * kLodBytes, cap * kLodBytes);
        lodRanges_.grow(cap);
        ++generation_;
    }
    if (records > tableCapacity_) {
        const uint64_t cap = grownCapacity(tableCapacity_, records - tableCapacity_, maxRecords_);
        table_ = reallocate(table_, records_.size() * kRecordBytes, cap * kRecordBytes);
        tableCapacity_ = cap;
        ++generation_;
    }
}

MeshPool::Streams MeshPool::encodingFor(const Mesh& mesh, float texelsPerUv, float texelsPerUv1) const {
    // Words made offline for this layout are stored as they are, with the streams chosen then.
    if (poolVerticesFit(mesh, layout_))
        return {mesh.poolVertices->uv, mesh.poolVertices->uv1, mesh.poolVertices->color};
    // A layout without a stream kind has shaders that decode none: store none rather than words nothing reads.
    Streams s;
    if (layout_.hasUv) s.uv = chooseUvEncoding(mesh, layout_.format, texelsPerUv);
    if (layout_.hasUv1) s.uv1 = chooseUv1Encoding(mesh, layout_.format, texelsPerUv1);
    if (layout_.hasColor) s.color = chooseColorFormat(mesh, layout_.format);
    return s;
}

void MeshPool::uploadStreams(const Mesh& mesh, const Slot& slot, bool stored) {
    const uint64_t n = slot.vertexCount;
    const Streams& st = slot.streams;
    uint64_t at = slot.uvOffset;
    auto put = [&](const void* data, uint64_t words) {
        if (words) glNamedBufferSubData(uvs_.get(), GLintptr(at * 4), GLsizeiptr(words * 4), data);
        at += words;
    };
    if (stored) {
        put(mesh.poolVertices->uvWords.data(), n * st.uv.wordsPerVertex());
        put(mesh.poolVertices->uv1Words.data(), n * st.uv1.wordsPerVertex());
        put(mesh.poolVertices->colorWords.data(), n * colorWordsPerVertex(st.color));
        return;
    }
    std::vector<uint32_t> words;
    appendUvs(mesh, st.uv, words);
    appendUvs1(mesh, st.uv1, words);
    appendColors(mesh, st.color, words);
    put(words.data(), words.size());
}

uint32_t MeshPool::add(const Mesh& mesh, float texelsPerUv, float texelsPerUv1) {
    require(bool(vertices_), "add before create", 0);
    const uint64_t vcount = mesh.positions.size(), level0 = mesh.indices.size(), lcount = mesh.lods.size();
    uint64_t icount = level0; // level 0, then every LOD level, in one range
    for (const MeshLod& l : mesh.lods) icount += l.indices.size();
    const bool stored = poolVerticesFit(mesh, layout_);
    const Streams streams = encodingFor(mesh, texelsPerUv, texelsPerUv1);
    const UvEncoding& uv = streams.uv;
    const uint64_t uvcount = vcount * streams.wordsPerVertex();
    const uint32_t id = freeIds_.empty() ? uint32_t(records_.size()) : *freeIds_.begin();
    if (!fits(vcount, icount, uvcount, uint64_t(id) + 1, lcount)) return kNoMesh;
    reserve(vcount, icount, uvcount, uint64_t(id) + 1, lcount);

    Slot slot;
    slot.live = true;
    slot.vertexCount = vcount;
    slot.uvCount = uvcount;
    slot.indexCount = icount;
    slot.lodCount = lcount;
    slot.streams = streams;
    // A mesh's pool words are checked against its floats where they come from a file (package reader), so their
    // sizes hold; a mismatch here is a caller that built PoolVertices by hand and broke them.
    require(!stored || (mesh.poolVertices->vertexWords.size() == vcount * layout_.strideWords * 4 &&
                        mesh.poolVertices->uvWords.size() + mesh.poolVertices->uv1Words.size() +
                                mesh.poolVertices->colorWords.size() == uvcount * 4),
            "add of a mesh whose pool words do not match its vertex count", id);
    if (vcount) {
        slot.vertexOffset = *vertexRanges_.allocate(vcount);
        const GLintptr at = GLintptr(slot.vertexOffset * layout_.strideWords * 4);
        if (stored) {
            glNamedBufferSubData(vertices_.get(), at, GLsizeiptr(mesh.poolVertices->vertexWords.size()),
                                 mesh.poolVertices->vertexWords.data());
        } else {
            std::vector<uint32_t> words;
            appendVertices(mesh, layout_, words);
            glNamedBufferSubData(vertices_.get(), at, GLsizeiptr(words.size() * 4), words.data());
        }
    }
    if (uvcount) {
        slot.uvOffset = *uvRanges_.allocate(uvcount);
        uploadStreams(mesh, slot, stored);
    }
    ++(stored ? storedAdds_ : convertedAdds_);
    std::vector<gpu::MeshLodRecord> lodRecords;
    if (icount) {
        slot.indexOffset = *indexRanges_.allocate(icount);
        // Mesh-local indices as they are: the draw's baseVertex (or gl_VertexID with it) adds the vertex offset.
        if (level0)
            glNamedBufferSubData(indices_.get(), GLintptr(slot.indexOffset * 4), GLsizeiptr(level0 * 4),
                                 mesh.indices.data());
        uint64_t at = slot.indexOffset + level0;
        for (const MeshLod& l : mesh.lods) {
            glNamedBufferSubData(indices_.get(), GLintptr(at * 4), GLsizeiptr(l.indices.size() * 4), l.indices.data());
            lodRecords.push_back({uint32_t(at), uint32_t(l.indices.size()), l.error, /*pad=*/0u});
            at += l.indices.size();
        }
        lodIndicesUsed_ += icount - level0;
    }
    if (lcount) {
        slot.lodOffset = *lodRanges_.allocate(lcount);
        glNamedBufferSubData(lods_.get(), GLintptr(slot.lodOffset * kLodBytes), GLsizeiptr(lcount * kLodBytes),
                             lodRecords.data());
    }

    gpu::MeshRecord r{};
    r.range = glm::uvec4(uint32_t(slot.indexOffset), uint32_t(level0), uint32_t(slot.vertexOffset), uint32_t(mesh.topology));
    r.lod = glm::uvec4(uint32_t(slot.lodOffset), uint32_t(lcount), 0u, 0u);
    r.sphere = glm::vec4(mesh.sphere.center, mesh.sphere.radius);
    r.aabbMin = glm::vec4(mesh.bounds.min, 0.0f);
    r.aabbMax = glm::vec4(mesh.bounds.max, 0.0f);
    r.uv = glm::uvec4(uint32_t(uv.format), uint32_t(slot.uvOffset), 0u, 0u);
    if (uv.format == UvFormat::Unorm16) r.uvDecode = glm::vec4(uv.offset, uv.step);
    const uint64_t uv1At = slot.uvOffset + vcount * uv.wordsPerVertex();
    const uint64_t colorAt = uv1At + vcount * streams.uv1.wordsPerVertex();
    r.streams = glm::uvec4(uint32_t(streams.color), streams.color != ColorFormat::None ? uint32_t(colorAt) : 0u,
                           uint32_t(streams.uv1.format), streams.uv1.format != UvFormat::None ? uint32_t(uv1At) : 0u);
    if (streams.uv1.format == UvFormat::Unorm16) r.uv1Decode = glm::vec4(streams.uv1.offset, streams.uv1.step);
    if (id == records_.size()) {
        records_.push_back(r);
        slots_.push_back(slot);
    } else {
        freeIds_.erase(freeIds_.begin());
        records_[id] = r;
        slots_[id] = slot;
    }
    ++liveCount_;
    writeRecord(id);
    return id;
}

void MeshPool::remove(uint32_t id) {
    require(id < slots_.size() && slots_[id].live, "remove of a mesh that is not live", id);
    Slot& s = slots_[id];
    if (s.vertexCount) vertexRanges_.release(s.vertexOffset, s.vertexCount);
    if (s.uvCount) uvRanges_.release(s.uvOffset, s.uvCount);
    if (s.indexCount) indexRanges_.release(s.indexOffset, s.indexCount);
    if (s.lodCount) lodRanges_.release(s.lodOffset, s.lodCount);
    lodIndicesUsed_ -= s.indexCount - records_[id].range.y;
    s = Slot();
    records_[id] = gpu::MeshRecord{};
    records_[id].range = glm::uvec4(0u);
    writeRecord(id);
    freeIds_.insert(id);
    --liveCount_;
}

void MeshPool::writeRecord(uint32_t id) {
    glNamedBufferSubData(table_.get(), GLintptr(id * kRecordBytes), GLsizeiptr(kRecordBytes), &records_[id]);
}

bool MeshPool::uploadScene(const Scene& scene, std::vector<uint32_t>& meshIds, std::string& why) {
    if (!vertices_) {
        why = "mesh pool: uploadScene before create";
        return false;
    }
    const VertexLayout need = VertexLayout::forScene(scene, layout_.format);
    if ((need.hasUv && !layout_.hasUv) || (need.hasUv1 && !layout_.hasUv1) || (need.hasColor && !layout_.hasColor)) {
        why = "mesh pool: the scene has UVs, TEXCOORD_1 or colours but the vertex layout stores none (use "
              "VertexLayout::forScene)";
        return false;
    }
    const std::vector<float> texels = meshTexelsPerUv(scene), texels1 = meshTexelsPerUv1(scene);
    uint64_t totalV = 0, totalI = 0, totalUv = 0, totalLods = 0;
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& m = scene.meshes[i];
        totalV += m.positions.size();
        totalI += m.indices.size();
        for (const MeshLod& l : m.lods) totalI += l.indices.size();
        totalLods += m.lods.size();
        totalUv += m.positions.size() * encodingFor(m, texels[i], texels1[i]).wordsPerVertex();
    }
    const uint64_t records = records_.size() + scene.meshes.size();
    const bool ok = records_.empty() ? totalV <= maxVertices_ && totalI <= maxIndices_ && totalUv <= maxUvWords_ &&
                                           records <= maxRecords_ && totalLods <= maxLods_
                                     : fits(totalV, totalI, totalUv, records, totalLods);
    if (!ok) {
        why = "mesh pool: scene needs " + std::to_string(totalV) + " vertices, " + std::to_string(totalI) +
              " indices, " + std::to_string(totalUv) + " UV words and " + std::to_string(records) +
              " mesh records; the limits are " + std::to_string(maxVertices_) + ", " + std::to_string(maxIndices_) +
              ", " + std::to_string(maxUvWords_) + " and " + std::to_string(maxRecords_) +
              " (GL_MAX_SHADER_STORAGE_BLOCK_SIZE)";
        return false;
    }
    if (records_.empty()) {
        // Empty pool: replace the buffers by exactly sized ones instead of growing (and copying) them.
        const VertexLayout layout = layout_;
        if (!create(layout, totalV, totalI, why, totalUv, totalLods)) return false;
        const uint64_t cap = std::max<uint64_t>(scene.meshes.size(), 1);
        if (cap != tableCapacity_) {
            table_ = reallocate(gl::Buffer(), 0, cap * kRecordBytes);
            tableCapacity_ = cap;
        }
    } else {
        reserve(totalV, totalI, totalUv, records, totalLods);
    }
    const uint64_t generation = generation_;
    meshIds.clear();
    meshIds.reserve(scene.meshes.size());
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        meshIds.push_back(add(scene.meshes[i], texels[i], texels1[i]));
        require(meshIds.back() != kNoMesh && generation_ == generation, "uploadScene did not reserve enough",
                uint32_t(meshIds.size() - 1));
    }
    return true;
}

const gpu::MeshRecord& MeshPool::record(uint32_t id) const {
    require(id < records_.size(), "record of an id never allocated", id);
    return records_[id];
}

const UvEncoding& MeshPool::uvEncoding(uint32_t id) const {
    require(id < slots_.size() && slots_[id].live, "uvEncoding of a mesh that is not live", id);
    return slots_[id].streams.uv;
}

const UvEncoding& MeshPool::uv1Encoding(uint32_t id) const {
    require(id < slots_.size() && slots_[id].live, "uv1Encoding of a mesh that is not live", id);
    return slots_[id].streams.uv1;
}

ColorFormat MeshPool::colorFormat(uint32_t id) const {
    require(id < slots_.size() && slots_[id].live, "colorFormat of a mesh that is not live", id);
    return slots_[id].streams.color;
}

void MeshPool::bind() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kVertexBinding, vertices_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kUvBinding, uvs_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kMeshBinding, table_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kMeshLodBinding, lods_.get());
}

MeshPool::PoolStats MeshPool::stats() const {
    PoolStats s;
    s.vertexWordsUsed = vertexRanges_.used() * layout_.strideWords;
    s.vertexWordsCapacity = vertexRanges_.capacity() * layout_.strideWords;
    s.uvWordsUsed = uvRanges_.used();
    s.uvWordsCapacity = uvRanges_.capacity();
    s.indicesUsed = indexRanges_.used();
    s.indicesCapacity = indexRanges_.capacity();
    s.vertexFreeBlocks = vertexRanges_.freeBlockCount();
    s.indexFreeBlocks = indexRanges_.freeBlockCount();
    s.vertexFragmentation = vertexRanges_.fragmentation();
    s.indexFragmentation = indexRanges_.fragmentation();
    s.tableBytes = tableCapacity_ * kRecordBytes;
    s.lodIndicesUsed = lodIndicesUsed_;
    s.lodRecordsUsed = lodRanges_.used();
    s.lodRecordsCapacity = lodRanges_.capacity();
    s.meshesStored = storedAdds_;
    s.meshesConverted = convertedAdds_;
    return s;
}

} // namespace breach
