// Mesh pool on a real context: buffer contents (vertices, per-mesh UV streams, indices, records) read back against
// the CPU packing, hole and id reuse, growth that keeps earlier meshes bit-exact, and the GLSL fetchVertex decode
// against the C++ decode on every UV format.
#include "gl_test.h"

#include "breach/assets/synthetic.h"
#include "breach/gl/shader.h"
#include "breach/resources/mesh_pool.h"
#include "shared/constants.h"

#include <cmath>
#include <cstring>

using namespace breach;
using namespace breach::test;

namespace {

// The synthetic meshes have no UVs; give every other one UVs in [-4, 4] (glTF UVs repeat) so both cases occur.
// Mesh 4's are halved (to stay under the packed rule's bound at 256 texels) and moved far from 0, where the float
// UVs are coarser than the unorm16 step.
Scene poolScene() {
    SyntheticParams p;
    p.objects = 10;
    p.meshes = 6;
    p.seed = 5;
    Scene s = makeSyntheticScene(p);
    for (size_t i = 0; i < s.meshes.size(); i += 2) {
        Mesh& m = s.meshes[i];
        const glm::vec2 shift = i == 4 ? glm::vec2(5000.37f, -3000.11f) : glm::vec2(0.0f);
        const float scale = i == 4 ? 0.5f : 1.0f;
        for (const glm::vec3& q : m.positions)
            m.uvs.push_back(glm::clamp(glm::vec2(q.x, q.y) * 1.7f, glm::vec2(-4.0f), glm::vec2(4.0f)) * scale + shift);
    }
    return s;
}

template <typename T>
std::vector<T> readBack(GLuint buffer, uint64_t firstElement, uint64_t count) {
    std::vector<T> out(count);
    if (count)
        glGetNamedBufferSubData(buffer, GLintptr(firstElement * sizeof(T)), GLsizeiptr(count * sizeof(T)), out.data());
    return out;
}

// The GPU copy of one mesh equals what the CPU packs, and its record says where it is.
void expectMeshOnGpu(const MeshPool& pool, uint32_t id, const Mesh& mesh) {
    SCOPED_TRACE("mesh id " + std::to_string(id) + " (" + mesh.name + ")");
    const gpu::MeshRecord& r = pool.record(id);
    EXPECT_EQ(r.range.y, mesh.indices.size());
    EXPECT_EQ(glm::vec4(r.sphere), glm::vec4(mesh.sphere.center, mesh.sphere.radius));
    EXPECT_EQ(glm::vec3(r.aabbMin), mesh.bounds.min);
    EXPECT_EQ(glm::vec3(r.aabbMax), mesh.bounds.max);
    const auto table = readBack<gpu::MeshRecord>(pool.meshTable(), id, 1);
    EXPECT_EQ(std::memcmp(&table[0], &r, sizeof(r)), 0) << "GPU mesh table differs from record()";

    std::vector<uint32_t> words;
    appendVertices(mesh, pool.layout(), words);
    const uint32_t stride = pool.layout().strideWords;
    EXPECT_EQ(readBack<uint32_t>(pool.vertexBuffer(), uint64_t(r.range.z) * stride, words.size()), words);
    EXPECT_EQ(readBack<uint32_t>(pool.indexBuffer(), r.range.x, r.range.y), mesh.indices);

    // Its UV stream: only where the mesh (and the layout) has UVs, in the format its record names.
    const UvEncoding& uv = pool.uvEncoding(id);
    EXPECT_EQ(uv.format == UvFormat::None, !(mesh.hasUvs() && pool.layout().hasUv));
    if (pool.layout().format == VertexFormat::Float32 && mesh.hasUvs()) {
        EXPECT_EQ(uv.format, UvFormat::Float2);
    }
    EXPECT_EQ(r.uv.x, uint32_t(uv.format));
    EXPECT_EQ(glm::vec4(r.uvDecode), uv.format == UvFormat::Unorm16 ? glm::vec4(uv.offset, uv.step) : glm::vec4(0.0f));
    std::vector<uint32_t> uvWords;
    appendUvs(mesh, uv, uvWords);
    EXPECT_EQ(uvWords.size(), mesh.positions.size() * uv.wordsPerVertex());
    EXPECT_EQ(readBack<uint32_t>(pool.uvBuffer(), r.uv.y, uvWords.size()), uvWords);
}

// Texels per UV unit for add(): alternating so that packed pools hold both Unorm16 (UVs within [-4, 4] at 64 texels,
// 256 assumed: under the rule's 2048 texels) and Float2 (at 4096 texels) streams beside meshes without UVs.
float texelsFor(size_t i) { return i % 4 == 0 ? 64.0f : 4096.0f; }

void expectRangesDisjoint(const MeshPool& pool, const std::vector<uint32_t>& ids, const Scene& s,
                          const std::vector<size_t>& meshOf) {
    for (size_t a = 0; a < ids.size(); ++a)
        for (size_t b = a + 1; b < ids.size(); ++b) {
            const auto &ra = pool.record(ids[a]).range, &rb = pool.record(ids[b]).range;
            const uint64_t va = s.meshes[meshOf[a]].positions.size(), vb = s.meshes[meshOf[b]].positions.size();
            EXPECT_TRUE(ra.x + ra.y <= rb.x || rb.x + rb.y <= ra.x) << "index ranges overlap";
            EXPECT_TRUE(ra.z + va <= rb.z || rb.z + vb <= ra.z) << "vertex ranges overlap";
        }
}

uint32_t ulpDistance(float a, float b) {
    int32_t ia, ib;
    std::memcpy(&ia, &a, 4);
    std::memcpy(&ib, &b, 4);
    if ((ia < 0) != (ib < 0)) return a == b ? 0 : 0xFFFFFFFFu; // +0 / -0, or different signs
    return uint32_t(std::abs(int64_t(ia) - int64_t(ib)));
}

} // namespace

class MeshPoolTest : public GlTest {};

TEST_F(MeshPoolTest, AddedMeshesReadBackAsTheCpuPacking) {
    const Scene s = poolScene();
    for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
        SCOPED_TRACE(vertexFormatName(f));
        MeshPool pool;
        std::string why;
        const VertexLayout layout = VertexLayout::forScene(s, f);
        ASSERT_TRUE(layout.hasUv);
        ASSERT_TRUE(pool.create(layout, 1 << 16, 1 << 18, why)) << why;
        std::vector<uint32_t> ids;
        std::vector<size_t> meshOf;
        uint32_t formats[3] = {0, 0, 0};
        for (size_t i = 0; i < s.meshes.size(); ++i) {
            ids.push_back(pool.add(s.meshes[i], texelsFor(i)));
            meshOf.push_back(i);
            EXPECT_EQ(ids.back(), i);
            ++formats[uint32_t(pool.uvEncoding(ids.back()).format)];
        }
        EXPECT_GT(formats[0], 0u) << "meshes without UVs";
        EXPECT_GT(formats[2], 0u) << "float2 UV streams";
        if (f == VertexFormat::Packed) {
            EXPECT_GT(formats[1], 0u) << "unorm16 UV streams";
        }
        if (f == VertexFormat::Float32) {
            EXPECT_EQ(formats[1], 0u) << "float32 quantises nothing";
        }
        EXPECT_EQ(pool.meshCount(), s.meshes.size());
        EXPECT_EQ(pool.tableSize(), s.meshes.size());
        for (size_t i = 0; i < ids.size(); ++i) expectMeshOnGpu(pool, ids[i], s.meshes[i]);
        expectRangesDisjoint(pool, ids, s, meshOf);
        const MeshPool::PoolStats st = pool.stats();
        uint64_t v = 0, n = 0, uvWords = 0;
        for (size_t i = 0; i < s.meshes.size(); ++i) {
            v += s.meshes[i].positions.size(), n += s.meshes[i].indices.size();
            uvWords += s.meshes[i].positions.size() * pool.uvEncoding(ids[i]).wordsPerVertex();
        }
        EXPECT_EQ(st.vertexWordsUsed, v * layout.strideWords);
        EXPECT_EQ(st.uvWordsUsed, uvWords);
        EXPECT_EQ(st.indicesUsed, n);
        EXPECT_EQ(st.vertexFreeBlocks, 1u);
        EXPECT_EQ(st.bytes(), (st.vertexWordsCapacity + st.uvWordsCapacity + st.indicesCapacity) * 4 + st.tableBytes);
    }
}

TEST_F(MeshPoolTest, RemoveFreesTheRecordAndTheHoleIsReused) {
    const Scene s = poolScene();
    MeshPool pool;
    std::string why;
    ASSERT_TRUE(pool.create(VertexLayout::forScene(s, VertexFormat::Packed), 1 << 16, 1 << 18, why)) << why;
    std::vector<uint32_t> ids;
    for (const Mesh& m : s.meshes) ids.push_back(pool.add(m));
    const gpu::MeshRecord removed = pool.record(2);
    pool.remove(2);
    EXPECT_EQ(pool.meshCount(), s.meshes.size() - 1);
    EXPECT_EQ(pool.tableSize(), s.meshes.size());
    EXPECT_EQ(pool.record(2).range.y, 0u);
    EXPECT_EQ(readBack<gpu::MeshRecord>(pool.meshTable(), 2, 1)[0].range, glm::uvec4(0u)); // a stale draw draws nothing
    EXPECT_EQ(pool.stats().vertexFreeBlocks, 2u);

    // A different, smaller mesh: the best fit is the hole mesh 2 left, not the pool's free tail.
    Mesh small;
    small.name = "small";
    for (uint32_t i = 0; i < 30; ++i) {
        small.positions.emplace_back(float(i), float(i % 7), -float(i));
        small.normals.push_back(glm::normalize(glm::vec3(1.0f, float(i), 2.0f)));
        small.uvs.emplace_back(float(i) * 0.1f - 2.0f, 0.5f);
    }
    for (uint32_t i = 0; i + 2 < 30; ++i) small.indices.insert(small.indices.end(), {i, i + 1, i + 2});
    computeBounds(small);
    ASSERT_LT(small.positions.size(), s.meshes[2].positions.size());
    ASSERT_LT(small.indices.size(), s.meshes[2].indices.size());
    const uint64_t generation = pool.generation();
    EXPECT_EQ(pool.add(small), 2u);
    EXPECT_EQ(pool.record(2).range.z, removed.range.z);
    EXPECT_EQ(pool.record(2).range.x, removed.range.x);
    EXPECT_EQ(pool.generation(), generation);
    expectMeshOnGpu(pool, 2, small);
    for (uint32_t i : {0u, 1u, 3u, 4u, 5u}) expectMeshOnGpu(pool, i, s.meshes[i]);

    // With no hole left, the next id is past the end again.
    EXPECT_EQ(pool.add(s.meshes[2]), uint32_t(s.meshes.size()));
    expectMeshOnGpu(pool, uint32_t(s.meshes.size()), s.meshes[2]);
}

TEST_F(MeshPoolTest, GrowthKeepsEarlierMeshesBitExact) {
    const Scene s = poolScene();
    for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
        SCOPED_TRACE(vertexFormatName(f));
        MeshPool pool;
        std::string why;
        ASSERT_TRUE(pool.create(VertexLayout::forScene(s, f), 8, 8, why)) << why; // far too small
        std::vector<gpu::MeshRecord> before;
        uint64_t reallocations = 0;
        // Add the scene three times so the table (64 records at first) does not grow, but the buffers do often.
        std::vector<size_t> meshOf;
        std::vector<uint32_t> ids;
        for (int round = 0; round < 3; ++round)
            for (size_t i = 0; i < s.meshes.size(); ++i) {
                const uint64_t g = pool.generation();
                const GLuint vb = pool.vertexBuffer(), ib = pool.indexBuffer();
                const GLuint ub = pool.uvBuffer();
                ids.push_back(pool.add(s.meshes[i], texelsFor(i + size_t(round))));
                meshOf.push_back(i);
                ASSERT_NE(ids.back(), MeshPool::kNoMesh);
                const bool replaced = pool.vertexBuffer() != vb || pool.indexBuffer() != ib || pool.uvBuffer() != ub;
                EXPECT_EQ(replaced, pool.generation() != g);
                reallocations += pool.generation() - g;
                for (size_t k = 0; k < before.size(); ++k) // earlier meshes keep their offsets
                    EXPECT_EQ(std::memcmp(&pool.record(ids[k]), &before[k], sizeof(gpu::MeshRecord)), 0);
                before.push_back(pool.record(ids.back()));
            }
        EXPECT_GT(reallocations, 4u);
        for (size_t k = 0; k < ids.size(); ++k) expectMeshOnGpu(pool, ids[k], s.meshes[meshOf[k]]);
        expectRangesDisjoint(pool, ids, s, meshOf);
        const MeshPool::PoolStats st = pool.stats();
        std::printf("%s: %llu reallocations, %llu of %llu vertex words, %llu of %llu indices, %.2f MiB\n",
                    vertexFormatName(f), (unsigned long long)reallocations, (unsigned long long)st.vertexWordsUsed,
                    (unsigned long long)st.vertexWordsCapacity, (unsigned long long)st.indicesUsed,
                    (unsigned long long)st.indicesCapacity, double(st.bytes()) / (1 << 20));
        EXPECT_LE(st.vertexWordsCapacity, 4 * st.vertexWordsUsed); // ~2x growth, not per-add reallocation
    }
}

TEST_F(MeshPoolTest, UploadSceneAllocatesOnceAndExactly) {
    const Scene s = poolScene();
    MeshPool pool;
    std::string why;
    ASSERT_TRUE(pool.create(VertexLayout::forScene(s, VertexFormat::Packed), 0, 0, why)) << why;
    std::vector<uint32_t> ids;
    ASSERT_TRUE(pool.uploadScene(s, ids, why)) << why;
    ASSERT_EQ(ids.size(), s.meshes.size());
    for (size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(ids[i], i);
        expectMeshOnGpu(pool, ids[i], s.meshes[i]);
    }
    const MeshPool::PoolStats st = pool.stats();
    EXPECT_EQ(st.vertexWordsUsed, st.vertexWordsCapacity);
    EXPECT_EQ(st.uvWordsUsed, st.uvWordsCapacity);
    EXPECT_GT(st.uvWordsUsed, 0u);
    EXPECT_EQ(st.indicesUsed, st.indicesCapacity);
    EXPECT_EQ(st.tableBytes, s.meshes.size() * sizeof(gpu::MeshRecord));
    EXPECT_EQ(st.vertexFragmentation, 0.0);

    // A second upload into a non-empty pool grows each buffer once, then adds without further reallocation.
    const uint64_t g = pool.generation();
    ASSERT_TRUE(pool.uploadScene(s, ids, why)) << why;
    EXPECT_LE(pool.generation() - g, 4u); // vertices, UVs, indices, table
    for (size_t i = 0; i < ids.size(); ++i) expectMeshOnGpu(pool, ids[i], s.meshes[i]);
    for (size_t i = 0; i < ids.size(); ++i) expectMeshOnGpu(pool, uint32_t(i), s.meshes[i]);
}

// poolBytes (vertex/vertex_format.h, what breach-condition prints) is what uploadScene stores, in both formats, on
// the pool scene and on real scenes whose meshes mix UV encodings (the milk truck's atlas, BoxTextured).
TEST_F(MeshPoolTest, PoolBytesIsWhatUploadSceneStores) {
    std::vector<Scene> scenes;
    scenes.push_back(poolScene());
    for (const std::string& path : {assimpModel("BoxTextured-glTF/BoxTextured.gltf"),
                                    sharedScene("cesium-milk-truck/CesiumMilkTruck.gltf")}) {
        if (!path.empty()) scenes.push_back(loadOrFail(path));
    }
    for (const Scene& s : scenes) {
        SCOPED_TRACE(s.source);
        for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
            MeshPool pool;
            std::string why;
            ASSERT_TRUE(pool.create(VertexLayout::forScene(s, f), 0, 0, why)) << why;
            std::vector<uint32_t> ids;
            ASSERT_TRUE(pool.uploadScene(s, ids, why)) << why;
            const MeshPool::PoolStats st = pool.stats();
            const PoolBytes b = poolBytes(s, f);
            EXPECT_EQ(b.vertexBytes, st.vertexWordsUsed * 4) << vertexFormatName(f);
            EXPECT_EQ(b.uvBytes, st.uvWordsUsed * 4) << vertexFormatName(f);
            EXPECT_EQ(b.indexBytes, st.indicesUsed * 4) << vertexFormatName(f);
        }
    }
}

// Pool words a package carries (Mesh::poolVertices, breach-condition --vertex-format) are uploaded as they are when
// the pool has their format and encoded from the floats when not: either way the GPU holds what encoding the floats
// gives, with the same records (UV stream choice included) as a pool fed the floats alone. A word changed on purpose
// shows which path ran.
TEST_F(MeshPoolTest, StoredPoolWordsUploadAsTheFloatsEncode) {
    std::vector<Scene> scenes;
    scenes.push_back(poolScene());
    const std::string truck = sharedScene("cesium-milk-truck/CesiumMilkTruck.gltf");
    if (!truck.empty()) scenes.push_back(loadOrFail(truck)); // unorm16 and float2 UV streams side by side
    for (const Scene& base : scenes) {
        SCOPED_TRACE(base.source);
        for (VertexFormat stored : {VertexFormat::Packed, VertexFormat::Float32}) {
            for (VertexFormat run : {VertexFormat::Packed, VertexFormat::Float32}) {
                SCOPED_TRACE(std::string("stored ") + vertexFormatName(stored) + ", pool " + vertexFormatName(run));
                Scene s = base;
                encodePoolVertices(s, stored);
                std::string why;
                MeshPool floats, pool;
                std::vector<uint32_t> floatIds, ids;
                ASSERT_TRUE(floats.create(VertexLayout::forScene(base, run), 0, 0, why)) << why;
                ASSERT_TRUE(floats.uploadScene(base, floatIds, why)) << why;
                ASSERT_TRUE(pool.create(VertexLayout::forScene(s, run), 0, 0, why)) << why;
                ASSERT_TRUE(pool.uploadScene(s, ids, why)) << why;
                const MeshPool::PoolStats st = pool.stats();
                EXPECT_EQ(st.meshesStored, stored == run ? s.meshes.size() : 0u);
                EXPECT_EQ(st.meshesConverted, stored == run ? 0u : s.meshes.size());
                EXPECT_EQ(floats.stats().meshesStored, 0u);
                for (size_t i = 0; i < s.meshes.size(); ++i) {
                    expectMeshOnGpu(pool, ids[i], s.meshes[i]);
                    EXPECT_EQ(std::memcmp(&pool.record(ids[i]), &floats.record(floatIds[i]), sizeof(gpu::MeshRecord)), 0)
                        << "mesh " << i << ": the record differs from the floats' pool";
                }
                // The first mesh with vertices, its first vertex's last word (a normal) changed in the stored words.
                size_t m = 0;
                while (m < s.meshes.size() && s.meshes[m].positions.empty()) ++m;
                ASSERT_LT(m, s.meshes.size());
                const uint32_t stride = strideWords(stored);
                std::vector<uint8_t>& words = s.meshes[m].poolVertices->vertexWords.owned();
                uint32_t word;
                std::memcpy(&word, words.data() + (stride - 1) * 4, 4);
                word ^= 0x00010001u;
                std::memcpy(words.data() + (stride - 1) * 4, &word, 4);
                MeshPool changed;
                ASSERT_TRUE(changed.create(VertexLayout::forScene(s, run), 0, 0, why)) << why;
                ASSERT_TRUE(changed.uploadScene(s, ids, why)) << why;
                const uint32_t onGpu =
                    readBack<uint32_t>(changed.vertexBuffer(), uint64_t(changed.record(ids[m]).range.z) * strideWords(run) +
                                                                   strideWords(run) - 1, 1)[0];
                if (stored == run) EXPECT_EQ(onGpu, word) << "the stored words were uploaded as they are";
                else EXPECT_NE(onGpu, word) << "another format's words are not used";
            }
        }
    }
}

// A mesh's LOD chain: its levels right after level 0 in the index buffer, one MeshLodRecord each (first index, count,
// error), the record's lod field pointing at them; removing the mesh frees them for the next one; poolBytes counts them.
TEST_F(MeshPoolTest, LodLevelsFollowLevelZeroWithTheirRecords) {
    Scene s = poolScene();
    s.meshes[1].lods = {MeshLod{{0, 1, 2}, 0.25f}, MeshLod{{2, 1, 0}, 0.5f}};
    s.meshes[3].lods = {MeshLod{{0, 2, 1}, 0.125f}};
    for (const Mesh& m : {s.meshes[1], s.meshes[3]}) ASSERT_GT(m.indices.size(), 3u);
    MeshPool pool;
    std::string why;
    ASSERT_TRUE(pool.create(VertexLayout::forScene(s, VertexFormat::Packed), 0, 0, why)) << why;
    std::vector<uint32_t> ids;
    ASSERT_TRUE(pool.uploadScene(s, ids, why)) << why;
    for (size_t i = 0; i < s.meshes.size(); ++i) {
        SCOPED_TRACE("mesh " + std::to_string(i));
        const Mesh& m = s.meshes[i];
        expectMeshOnGpu(pool, ids[i], m);
        const gpu::MeshRecord& r = pool.record(ids[i]);
        ASSERT_EQ(r.lod.y, m.lods.size());
        const auto records = readBack<gpu::MeshLodRecord>(pool.lodTable(), r.lod.x, r.lod.y);
        uint32_t next = r.range.x + r.range.y;
        for (size_t k = 0; k < m.lods.size(); ++k) {
            EXPECT_EQ(records[k].firstIndex, next);
            EXPECT_EQ(records[k].indexCount, m.lods[k].indices.size());
            EXPECT_EQ(records[k].error, m.lods[k].error);
            EXPECT_EQ(readBack<uint32_t>(pool.indexBuffer(), records[k].firstIndex, records[k].indexCount), m.lods[k].indices);
            next += records[k].indexCount;
        }
    }
    const MeshPool::PoolStats st = pool.stats();
    EXPECT_EQ(st.lodRecordsUsed, 3u);
    EXPECT_EQ(st.lodIndicesUsed, 9u);
    EXPECT_EQ(poolBytes(s, VertexFormat::Packed).indexBytes, st.indicesUsed * 4);
    pool.remove(ids[1]);
    EXPECT_EQ(pool.stats().lodRecordsUsed, 1u);
    EXPECT_EQ(pool.stats().lodIndicesUsed, 3u);
    const uint32_t again = pool.add(s.meshes[1]);
    ASSERT_NE(again, MeshPool::kNoMesh);
    expectMeshOnGpu(pool, again, s.meshes[1]);
    EXPECT_EQ(pool.record(again).lod.y, 2u);
    EXPECT_EQ(pool.stats().lodRecordsUsed, 3u);
}

TEST_F(MeshPoolTest, UploadSceneRejectsUvsTheLayoutLacks) {
    const Scene s = poolScene();
    MeshPool pool;
    std::string why;
    ASSERT_TRUE(pool.create(VertexLayout::make(VertexFormat::Packed, false), 0, 0, why)) << why;
    std::vector<uint32_t> ids;
    EXPECT_FALSE(pool.uploadScene(s, ids, why));
    EXPECT_NE(why.find("UVs"), std::string::npos) << why;
}

// fetchVertex on the GPU against the C++ decode of the same words, on pools holding every UV format (none,
// unorm16 with its offset and step, float2). Positions and UVs must be bit-exact (float bits; the unorm16 decode
// offset + float(code) * step is exact arithmetic); normals too, on a driver that honours `precise`
// and rounds division and sqrt correctly (llvmpipe); GLSL only promises 2.5 ulp for division, so other drivers get
// 3 ulp.
TEST_F(MeshPoolTest, GlslFetchVertexMatchesCpuDecode) {
    const Scene s = poolScene();
    for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
        for (bool uv : {true, false}) {
            SCOPED_TRACE(std::string(vertexFormatName(f)) + (uv ? " with uv" : " without uv"));
            Scene scene = s;
            if (!uv)
                for (Mesh& m : scene.meshes) m.uvs.clear();
            const VertexLayout layout = VertexLayout::forScene(scene, f);
            ASSERT_EQ(layout.hasUv, uv);
            MeshPool pool;
            std::string why;
            ASSERT_TRUE(pool.create(layout, 0, 0, why)) << why;
            std::vector<uint32_t> ids;
            uint32_t formats[3] = {0, 0, 0};
            for (size_t i = 0; i < scene.meshes.size(); ++i) {
                ids.push_back(pool.add(scene.meshes[i], texelsFor(i)));
                ASSERT_NE(ids.back(), MeshPool::kNoMesh);
                ++formats[uint32_t(pool.uvEncoding(ids.back()).format)];
            }
            if (uv && f == VertexFormat::Packed) {
                ASSERT_GT(formats[1], 0u);
                ASSERT_GT(formats[2], 0u);
            }
            gl::Program program =
                gl::buildProgram({{GL_COMPUTE_SHADER, "tests/fetch_vertices.comp"}}, layout.shaderDefines(), why);
            ASSERT_TRUE(program) << why;

            const uint32_t poolVertices = uint32_t(pool.stats().vertexWordsCapacity / layout.strideWords);
            gl::Buffer out = gl::createBuffer();
            glNamedBufferStorage(out.get(), GLsizeiptr(poolVertices) * 32, nullptr, GL_DYNAMIC_STORAGE_BIT);
            pool.bind();
            glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestOutputBinding, out.get());
            glUseProgram(program.get());
            for (size_t i = 0; i < ids.size(); ++i) {
                const uint32_t count = uint32_t(scene.meshes[i].positions.size());
                glUniform1ui(gpu::kLocTestCount, count);
                glUniform1ui(gpu::kLocTestMesh, ids[i]);
                glDispatchCompute((count + gpu::kScatterGroupSize - 1) / gpu::kScatterGroupSize, 1, 1);
            }
            glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
            glUseProgram(0);
            const std::vector<float> gpu = readBack<float>(out.get(), 0, uint64_t(poolVertices) * 8);

            uint32_t maxNormalUlp = 0, exactNormals = 0, count = 0, quantisedUvs = 0, roundedUvs = 0;
            for (size_t i = 0; i < ids.size(); ++i) {
                const Mesh& mesh = scene.meshes[i];
                const gpu::MeshRecord& r = pool.record(ids[i]);
                const UvEncoding& enc = pool.uvEncoding(ids[i]);
                std::vector<uint32_t> words, uvWords;
                appendVertices(mesh, layout, words);
                appendUvs(mesh, enc, uvWords);
                for (uint32_t v = 0; v < mesh.positions.size(); ++v, ++count) {
                    const uint32_t* w = &words[size_t(v) * layout.strideWords];
                    float cpu[8];
                    std::memcpy(cpu, w, 12);
                    glm::vec3 n;
                    if (f == VertexFormat::Packed) n = decodeOctahedral(w[3]);
                    else std::memcpy(&n, w + 3, 12);
                    const glm::vec2 t = enc.format == UvFormat::None
                                            ? glm::vec2(0.0f)
                                            : decodeUv(enc, &uvWords[size_t(v) * enc.wordsPerVertex()]);
                    if (enc.format == UvFormat::Unorm16) {
                        ++quantisedUvs;
                        // offset + code * step in exact arithmetic: the float decode never rounds (power-of-two
                        // step, offset on its grid), which is why CPU and GPU agree on any driver.
                        const uint32_t code = uvWords[v];
                        const double exactU = double(enc.offset.x) + double(code & 0xFFFFu) * double(enc.step.x);
                        const double exactV = double(enc.offset.y) + double(code >> 16) * double(enc.step.y);
                        roundedUvs += exactU != double(t.x) || exactV != double(t.y);
                    }
                    cpu[3] = n.x, cpu[4] = n.y, cpu[5] = n.z, cpu[6] = t.x, cpu[7] = t.y;
                    const float* g = &gpu[(size_t(r.range.z) + v) * 8];
                    for (int c : {0, 1, 2, 6, 7})
                        ASSERT_EQ(ulpDistance(g[c], cpu[c]), 0u) << "mesh " << i << " vertex " << v << " c " << c;
                    uint32_t worst = 0;
                    for (int c : {3, 4, 5}) worst = std::max(worst, ulpDistance(g[c], cpu[c]));
                    maxNormalUlp = std::max(maxNormalUlp, worst);
                    exactNormals += worst == 0;
                    ASSERT_LE(worst, 3u) << "mesh " << i << " vertex " << v;
                }
            }
            std::printf("%s%s: %u vertices (%u with unorm16 UVs, %u of them rounded), normals bit-exact %u, max %u ulp\n",
                        vertexFormatName(f), uv ? "+uv" : "", count, quantisedUvs, roundedUvs, exactNormals,
                        maxNormalUlp);
            EXPECT_EQ(roundedUvs, 0u);
            const std::string renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
            if (renderer.find("llvmpipe") != std::string::npos) {
                EXPECT_EQ(maxNormalUlp, 0u) << renderer;
            }
        }
    }
}
