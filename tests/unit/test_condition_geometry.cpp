// Geometry conditioning (package/condition_geometry.h): reordering keeps every triangle (with its attributes, winding
// and first vertex), blended meshes keep their sequence, the vertex cache never gets worse, identical meshes merge
// only when every byte agrees, bounds stay exact, and the output is deterministic. On synthetic meshes and on the
// test scenes present on this machine, where it also prints the before/after figures. LOD chains (buildLods): fewer
// triangles per level, about ratio^k where the mesh allows, errors non-decreasing, over the mesh's own vertices, level
// 0 untouched, no useless levels, deterministic.
#include "../common/shared_scenes.h"
#include "breach/assets/scene_source.h"
#include "breach/package/condition_geometry.h"
#include "breach/package/lod_deviation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <random>

using namespace breach;
namespace fs = std::filesystem;

namespace {

// ---- triangles as what the rasterizer sees: per corner the bits of position, normal and UV ----------------------

using Corner = std::array<uint32_t, 8>;
using Triangle = std::array<Corner, 3>;

Corner corner(const Mesh& m, uint32_t v) {
    Corner c{};
    std::memcpy(&c[0], &m.positions[v], 12);
    if (m.hasNormals()) std::memcpy(&c[3], &m.normals[v], 12);
    if (m.hasUvs()) std::memcpy(&c[6], &m.uvs[v], 8);
    return c;
}

std::vector<Triangle> triangleSequence(const Mesh& m) {
    std::vector<Triangle> out;
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3)
        out.push_back({corner(m, m.indices[i]), corner(m, m.indices[i + 1]), corner(m, m.indices[i + 2])});
    return out;
}

// The multiset of triangles, each rotated so that its smallest corner comes first (rotation keeps the winding).
std::vector<Triangle> triangleSet(const Mesh& m) {
    std::vector<Triangle> out = triangleSequence(m);
    for (Triangle& t : out) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(out.begin(), out.end());
    return out;
}

// The same, without the rotation: conditioning also keeps each triangle's first vertex (the provoking vertex).
std::vector<Triangle> triangleSetUnrotated(const Mesh& m) {
    std::vector<Triangle> out = triangleSequence(m);
    std::sort(out.begin(), out.end());
    return out;
}

template <typename T> void appendBytes(std::vector<uint8_t>& out, const T* data, size_t count) {
    const auto* p = reinterpret_cast<const uint8_t*>(data);
    const uint64_t size = count * sizeof(T);
    out.insert(out.end(), reinterpret_cast<const uint8_t*>(&size), reinterpret_cast<const uint8_t*>(&size) + 8);
    out.insert(out.end(), p, p + size);
}

// Everything conditioning may change, as bytes.
std::vector<uint8_t> geometryBytes(const Scene& s) {
    std::vector<uint8_t> out;
    for (const Mesh& m : s.meshes) {
        appendBytes(out, m.name.data(), m.name.size());
        appendBytes(out, m.positions.data(), m.positions.size());
        appendBytes(out, m.normals.data(), m.normals.size());
        appendBytes(out, m.uvs.data(), m.uvs.size());
        appendBytes(out, m.indices.data(), m.indices.size());
        appendBytes(out, &m.bounds, 1);
        appendBytes(out, &m.sphere, 1);
        appendBytes(out, &m.material, 1);
    }
    for (const Object& o : s.objects) appendBytes(out, &o.mesh, 1);
    return out;
}

template <typename T> bool sameBits(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

// The AABB of the vertices that some index uses: what the bounds must be once unreferenced vertices are dropped.
Aabb referencedBounds(const Mesh& m) {
    std::vector<bool> referenced(m.positions.size());
    for (uint32_t i : m.indices) referenced[i] = true;
    Mesh used;
    for (size_t v = 0; v < m.positions.size(); ++v)
        if (referenced[v]) used.positions.push_back(m.positions[v]);
    computeBounds(used);
    return used.bounds;
}

void expectSphereEncloses(const Mesh& m, const std::string& where) {
    for (const glm::vec3& p : m.positions)
        ASSERT_LE(glm::length(glm::dvec3(p) - glm::dvec3(m.sphere.center)), double(m.sphere.radius)) << where;
}

// ---- synthetic meshes ---------------------------------------------------------------------------------------------

// An n x n grid of quads with normals and UVs, its triangles shuffled (a bad order for every cache), rotated at
// random (so that the first vertex is not always the smallest), plus two vertices no index uses and one
// degenerate triangle.
Mesh shuffledGrid(int n, uint32_t seed) {
    Mesh m;
    m.name = "grid";
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) {
            m.positions.emplace_back(float(x), std::sin(float(x + y) * 0.3f), float(y));
            m.normals.emplace_back(0.0f, 1.0f, 0.0f);
            m.uvs.emplace_back(float(x) / float(n), float(y) / float(n));
        }
    std::vector<std::array<uint32_t, 3>> tris;
    auto at = [n](int x, int y) { return uint32_t(y * (n + 1) + x); };
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            tris.push_back({at(x, y), at(x, y + 1), at(x + 1, y)});
            tris.push_back({at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)});
        }
    tris.push_back({at(0, 0), at(0, 0), at(1, 1)}); // degenerate
    std::mt19937 rng(seed);
    std::shuffle(tris.begin(), tris.end(), rng);
    for (auto& t : tris) {
        std::rotate(t.begin(), t.begin() + rng() % 3, t.end());
        m.indices.insert(m.indices.end(), t.begin(), t.end());
    }
    m.positions.emplace_back(-100.0f, 0.0f, 0.0f); // unreferenced, outside the grid
    m.normals.emplace_back(1.0f, 0.0f, 0.0f);
    m.uvs.emplace_back(0.5f, 0.5f);
    m.positions.insert(m.positions.begin() + 7, glm::vec3(3.0f, 0.0f, 3.0f)); // unreferenced, inside
    m.normals.insert(m.normals.begin() + 7, glm::vec3(0.0f, 1.0f, 0.0f));
    m.uvs.insert(m.uvs.begin() + 7, glm::vec2(0.0f));
    for (uint32_t& i : m.indices) i += i >= 7;
    computeBounds(m);
    return m;
}

Scene sceneOf(std::vector<Mesh> meshes, std::vector<AlphaMode> materials = {AlphaMode::Opaque}) {
    Scene s;
    s.meshes = std::move(meshes);
    for (AlphaMode mode : materials) {
        Material mat;
        mat.alphaMode = mode;
        s.materials.push_back(mat);
    }
    for (uint32_t i = 0; i < s.meshes.size(); ++i) {
        Object o;
        o.mesh = i;
        s.objects.push_back(o);
    }
    return s;
}

uint64_t constantHash(const Mesh&) { return 42; }

TEST(ConditionGeometry, KeepsEveryTriangleAndImprovesTheCache) {
    const Mesh input = shuffledGrid(48, 1);
    Scene scene = sceneOf({input});
    const GeometryStats stats = conditionGeometry(scene);
    const Mesh& out = scene.meshes[0];
    EXPECT_TRUE(triangleSet(out) == triangleSet(input));
    EXPECT_TRUE(triangleSetUnrotated(out) == triangleSetUnrotated(input));
    EXPECT_NE(out.indices, input.indices);
    ASSERT_EQ(stats.meshes.size(), 1u);
    EXPECT_EQ(stats.meshes[0].order, TriangleOrder::Optimized);
    EXPECT_LT(stats.after.acmr(), stats.before.acmr() * 0.6);
    // The fetch model (direct-mapped, 64-byte lines) holds this whole mesh: every line once either way.
    EXPECT_LE(stats.after.bytesFetched, stats.before.bytesFetched);
    EXPECT_EQ(stats.unreferencedVertices, 2u);
    EXPECT_EQ(out.positions.size(), input.positions.size() - 2);
    EXPECT_EQ(out.normals.size(), out.positions.size());
    EXPECT_EQ(out.uvs.size(), out.positions.size());
    EXPECT_EQ(stats.degenerateTriangles, 1u);
    EXPECT_EQ(out.triangleCount(), input.triangleCount()); // the degenerate triangle is still there
    EXPECT_EQ(stats.u16Meshes, 1u);
    EXPECT_TRUE(stats.meshes[0].overdrawMeasured);
    EXPECT_GE(stats.before.overdraw(), 1.0);
    EXPECT_GE(stats.after.overdraw(), 1.0);
    // Vertex fetch order is first use: the index buffer counts up through new vertices.
    uint32_t next = 0;
    for (uint32_t i : out.indices) {
        ASSERT_LE(i, next);
        next = std::max(next, i + 1);
    }
}

TEST(ConditionGeometry, BoundsAreRecomputedAndExact) {
    const Mesh input = shuffledGrid(32, 2);
    Scene scene = sceneOf({input});
    conditionGeometry(scene);
    const Mesh& out = scene.meshes[0];
    // Unreferenced vertices are gone, and one of them was outside the grid: the box is that of the drawn vertices.
    EXPECT_TRUE(sameBits(out.bounds, referencedBounds(input)));
    EXPECT_TRUE(sameBits(out.bounds.min, glm::vec3(0.0f, out.bounds.min.y, 0.0f)));
    expectSphereEncloses(out, "grid");
    EXPECT_LE(out.sphere.radius, input.sphere.radius);

    // Without unreferenced vertices the point set is the same, so the box is bit for bit the input's.
    Mesh all = shuffledGrid(32, 3);
    all.indices.insert(all.indices.end(), {0, 7, uint32_t(all.positions.size() - 1)});
    computeBounds(all);
    Scene s2 = sceneOf({all});
    conditionGeometry(s2);
    EXPECT_EQ(s2.meshes[0].positions.size(), all.positions.size());
    EXPECT_TRUE(sameBits(s2.meshes[0].bounds, all.bounds));
    expectSphereEncloses(s2.meshes[0], "grid with every vertex used");
    // Ritter's sphere depends on the vertex order, so the recomputed one may differ: never looser than the input's.
    EXPECT_LE(s2.meshes[0].sphere.radius, all.sphere.radius);

    // A stale input sphere (too small, or far too big) is not kept.
    for (float radius : {0.5f, 1e6f}) {
        Mesh stale = all;
        stale.sphere.radius = radius;
        Scene s3 = sceneOf({stale});
        conditionGeometry(s3);
        expectSphereEncloses(s3.meshes[0], "stale sphere");
        EXPECT_TRUE(sameBits(s3.meshes[0].sphere, s2.meshes[0].sphere)) << radius;
    }
}

TEST(ConditionGeometry, OverdrawIsMeasuredOnASampleOfManyMeshes) {
    constexpr size_t kSample = 8;
    std::vector<Mesh> meshes;
    for (size_t i = 0; i < 2 * kSample + 1; ++i) {
        Mesh m;
        m.positions = {{float(i), 0, 0}, {float(i) + 1, 0, 0}, {float(i), 1, 0}, {float(i) + 1, 1, 1}};
        m.indices = {0, 1, 2, 2, 1, 3};
        computeBounds(m);
        meshes.push_back(m);
    }
    GeometryOptions options;
    options.overdrawMaxMeshes = kSample;
    Scene scene = sceneOf(meshes);
    const GeometryStats stats = conditionGeometry(scene, options);
    EXPECT_EQ(stats.meshesOut, meshes.size());
    // 17 meshes over a sample of 8: every 3rd mesh, 0, 3, ... 15.
    EXPECT_EQ(stats.overdrawUnmeasuredMeshes, meshes.size() - 6);
    for (size_t i = 0; i < meshes.size(); ++i) EXPECT_EQ(stats.meshes[i].overdrawMeasured, i % 3 == 0) << i;
    EXPECT_EQ(stats.before.overdrawTriangles, 2u * 6u);
    EXPECT_EQ(stats.after.overdrawTriangles, 2u * 6u);
    EXPECT_GT(stats.before.pixelsCovered, 0u);

    GeometryOptions noOverdraw;
    noOverdraw.measureOverdraw = false;
    Scene again = sceneOf(meshes);
    const GeometryStats none = conditionGeometry(again, noOverdraw);
    EXPECT_EQ(none.overdrawUnmeasuredMeshes, meshes.size());
    EXPECT_EQ(none.after.pixelsCovered, 0u);
    EXPECT_TRUE(geometryBytes(again) == geometryBytes(scene)); // the analysis never changes the output
}

TEST(ConditionGeometry, BlendedMeshesKeepTheirTriangleSequence) {
    // Mesh 0 is drawn by a blended object material, mesh 1 has a blended default material, mesh 2 is drawn by an
    // opaque object and a blended one, mesh 3 is opaque only.
    std::vector<Mesh> meshes = {shuffledGrid(16, 4), shuffledGrid(16, 5), shuffledGrid(16, 6), shuffledGrid(16, 7)};
    meshes[1].material = 1;
    const std::vector<Mesh> input = meshes;
    Scene scene = sceneOf(meshes, {AlphaMode::Opaque, AlphaMode::Blend, AlphaMode::Mask});
    scene.objects[0].material = 1;
    Object blendedInstance;
    blendedInstance.mesh = 2;
    blendedInstance.material = 1;
    scene.objects.push_back(blendedInstance);
    scene.objects[3].material = 2;
    const GeometryStats stats = conditionGeometry(scene);
    ASSERT_EQ(scene.meshes.size(), 4u);
    for (int i = 0; i < 3; ++i) {
        SCOPED_TRACE(i);
        EXPECT_EQ(stats.meshes[i].order, TriangleOrder::KeptBlended);
        EXPECT_TRUE(triangleSequence(scene.meshes[i]) == triangleSequence(input[i]));
        EXPECT_EQ(stats.meshes[i].before.verticesTransformed, stats.meshes[i].after.verticesTransformed);
        EXPECT_LE(stats.meshes[i].after.bytesFetched, stats.meshes[i].before.bytesFetched);
    }
    EXPECT_EQ(stats.meshes[3].order, TriangleOrder::Optimized); // mask: depth-tested, order-free
    EXPECT_FALSE(triangleSequence(scene.meshes[3]) == triangleSequence(input[3]));
    EXPECT_TRUE(triangleSet(scene.meshes[3]) == triangleSet(input[3]));
    EXPECT_EQ(stats.blendedMeshes, 3u);
}

TEST(ConditionGeometry, IdenticalMeshesMergeAndObjectsFollow) {
    for (auto hash : {static_cast<uint64_t (*)(const Mesh&)>(nullptr), constantHash}) {
        SCOPED_TRACE(hash ? "every hash colliding" : "meshContentHash");
        const Mesh a = shuffledGrid(8, 10), b = shuffledGrid(8, 11);
        Mesh a2 = a, aUv = a, aMaterial = a, aNoUv = a;
        a2.name = "grid copy"; // names are not content
        uint32_t bits;
        std::memcpy(&bits, &aUv.uvs[5].y, 4);
        bits ^= 1; // one UV bit
        std::memcpy(&aUv.uvs[5].y, &bits, 4);
        aMaterial.material = 0;
        aNoUv.uvs.clear();
        // meshes: a, b, a2 (= a), aUv, a2 again, aMaterial, aNoUv, b again
        Scene scene = sceneOf({a, b, a2, aUv, a2, aMaterial, aNoUv, b});
        scene.meshes[0].name = "first";
        Object extra;
        extra.mesh = 4;
        scene.objects.push_back(extra);

        GeometryOptions options;
        options.optimize = false;
        options.hash = hash;
        const GeometryStats stats = conditionGeometry(scene, options);
        // Kept, in order: a ("first"), b, aUv, aMaterial, aNoUv.
        ASSERT_EQ(scene.meshes.size(), 5u);
        EXPECT_EQ(stats.meshesIn, 8u);
        EXPECT_EQ(stats.meshesOut, 5u);
        EXPECT_EQ(stats.duplicateMeshes, 3u);
        EXPECT_EQ(stats.duplicateVertices, 2 * a.positions.size() + b.positions.size());
        EXPECT_EQ(stats.duplicateIndices, 2 * a.indices.size() + b.indices.size());
        EXPECT_EQ(scene.meshes[0].name, "first");
        EXPECT_TRUE(sameMeshContent(scene.meshes[0], a));
        EXPECT_TRUE(sameMeshContent(scene.meshes[1], b));
        EXPECT_TRUE(sameMeshContent(scene.meshes[2], aUv));
        EXPECT_TRUE(sameMeshContent(scene.meshes[3], aMaterial));
        EXPECT_TRUE(sameMeshContent(scene.meshes[4], aNoUv));
        const std::vector<uint32_t> expected = {0, 1, 0, 2, 0, 3, 4, 1, 0};
        ASSERT_EQ(scene.objects.size(), expected.size());
        for (size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(scene.objects[i].mesh, expected[i]) << "object " << i;
    }
    // The one-bit difference changes the hash too (it would merge only on a collision, and even then not).
    Mesh a = shuffledGrid(8, 10), aUv = a;
    aUv.uvs[5].y = std::nextafter(aUv.uvs[5].y, 2.0f);
    EXPECT_NE(meshContentHash(a), meshContentHash(aUv));
    EXPECT_FALSE(sameMeshContent(a, aUv));
    Mesh negZero = a;
    negZero.positions[0].x = -0.0f; // the grid's first x is +0.0f: the same value, other bits, another mesh
    EXPECT_FALSE(sameMeshContent(a, negZero));
}

TEST(ConditionGeometry, MergedMeshesAreOptimizedOnce) {
    const Mesh a = shuffledGrid(8, 12);
    Scene scene = sceneOf({a, a, a});
    size_t calls = 0, lastTotal = 0;
    const GeometryStats stats = conditionGeometry(scene, {}, [&](size_t done, size_t total) {
        EXPECT_EQ(done, ++calls);
        lastTotal = total;
    });
    EXPECT_EQ(calls, 1u);
    EXPECT_EQ(lastTotal, 1u);
    EXPECT_EQ(stats.meshes.size(), 1u);
    for (const Object& o : scene.objects) EXPECT_EQ(o.mesh, 0u);
    EXPECT_TRUE(triangleSet(scene.meshes[0]) == triangleSet(a));
}

TEST(ConditionGeometry, MeshesWithoutIndicesNormalsOrUvsPassThrough) {
    Mesh noIndices = shuffledGrid(4, 20);
    noIndices.indices.clear();
    computeBounds(noIndices);
    Mesh noNormals = shuffledGrid(6, 21), noUvs = shuffledGrid(6, 22), bare = shuffledGrid(6, 23), empty;
    noNormals.normals.clear();
    noUvs.uvs.clear();
    bare.normals.clear();
    bare.uvs.clear();
    empty.name = "empty";
    const std::vector<Mesh> input = {noIndices, noNormals, noUvs, bare, empty};
    Scene scene = sceneOf(input);
    const GeometryStats stats = conditionGeometry(scene);
    ASSERT_EQ(scene.meshes.size(), input.size());
    Scene untouched = sceneOf({noIndices, empty});
    EXPECT_TRUE(geometryBytes(sceneOf({scene.meshes[0], scene.meshes[4]})) == geometryBytes(untouched));
    EXPECT_EQ(stats.meshes[0].order, TriangleOrder::Untouched);
    EXPECT_EQ(stats.meshes[4].order, TriangleOrder::Untouched);
    for (int i = 1; i < 4; ++i) {
        SCOPED_TRACE(i);
        const Mesh& m = scene.meshes[i];
        EXPECT_EQ(m.hasNormals(), input[i].hasNormals());
        EXPECT_EQ(m.hasUvs(), input[i].hasUvs());
        EXPECT_EQ(m.positions.size(), input[i].positions.size() - 2);
        EXPECT_TRUE(triangleSet(m) == triangleSet(input[i]));
        EXPECT_EQ(stats.meshes[i].order, TriangleOrder::Optimized);
    }
    EXPECT_EQ(stats.invalidMeshes, 0u);
    EXPECT_EQ(stats.overdrawUnmeasuredMeshes, 0u); // meshes without indices have nothing to measure
}

TEST(ConditionGeometry, MeshesBreakingTheInvariantsAreLeftAlone) {
    Mesh outOfRange = shuffledGrid(4, 30), partial = shuffledGrid(4, 31);
    outOfRange.indices[5] = uint32_t(outOfRange.positions.size());
    partial.indices.pop_back();
    const std::vector<Mesh> input = {outOfRange, partial};
    Scene scene = sceneOf(input);
    const GeometryStats stats = conditionGeometry(scene);
    EXPECT_EQ(stats.invalidMeshes, 2u);
    EXPECT_TRUE(geometryBytes(scene) == geometryBytes(sceneOf(input)));
}

TEST(ConditionGeometry, OptionsOffLeaveTheSceneAsItIs) {
    const Mesh a = shuffledGrid(8, 40);
    const Scene input = sceneOf({a, a});
    Scene scene = input;
    GeometryOptions off;
    off.optimize = false;
    off.dedup = false;
    const GeometryStats stats = conditionGeometry(scene, off);
    EXPECT_TRUE(geometryBytes(scene) == geometryBytes(input));
    EXPECT_EQ(stats.meshesOut, 2u);
    EXPECT_EQ(stats.before.verticesTransformed, stats.after.verticesTransformed);
}

TEST(ConditionGeometry, IsDeterministic) {
    const Scene input = sceneOf({shuffledGrid(40, 50), shuffledGrid(40, 51), shuffledGrid(40, 50)});
    Scene a = input, b = input;
    conditionGeometry(a);
    conditionGeometry(b);
    EXPECT_TRUE(geometryBytes(a) == geometryBytes(b));
    // A second pass keeps every triangle and does not undo the first (never worse for the cache).
    Scene again = a;
    const GeometryStats second = conditionGeometry(again);
    EXPECT_LE(second.after.verticesTransformed, second.before.verticesTransformed);
    for (size_t i = 0; i < a.meshes.size(); ++i) EXPECT_TRUE(triangleSet(again.meshes[i]) == triangleSet(a.meshes[i]));
}

// ---- real scenes --------------------------------------------------------------------------------------------------

struct NamedScene {
    std::string name, path;
};

std::vector<NamedScene> realScenes() {
    using breach::test::sharedScenePath;
    const std::string assimp = "/usr/share/assimp/models/glTF2/";
    return {
        {"dungeon", sharedScenePath("dungeon/level-dungeon.gltf")},
        {"sponza", sharedScenePath("dabrovic-sponza/sponza.gltf")},
        {"reciprocating-saw", sharedScenePath("reciprocating-saw/ReciprocatingSaw.gltf")},
        {"2cylinder-engine", assimp + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb"},
        {"cesium-milk-truck", sharedScenePath("cesium-milk-truck/CesiumMilkTruck.gltf")},
        {"fog-culling", sharedScenePath("fog-culling/fog_culling.gltf")},
        {"box-textured", assimp + "BoxTextured-glTF/BoxTextured.gltf"},
        {"clearcoat (blended)", assimp + "ClearCoat-glTF/ClearCoatTest.gltf"}, // BLEND materials on real data
    };
}

void printStats(const std::string& name, const GeometryStats& s) {
    std::printf("%-18s meshes %zu -> %zu (dup %zu), verts %llu -> %llu, tris %llu, u16 %zu/%zu, blended %zu, "
                "cache-only %zu, kept %zu, unreferenced %llu, degenerate %llu, overdraw unmeasured %zu\n",
                name.c_str(), s.meshesIn, s.meshesOut, s.duplicateMeshes, (unsigned long long)s.verticesIn,
                (unsigned long long)s.verticesOut, (unsigned long long)s.trianglesOut, s.u16Meshes, s.meshesOut,
                s.blendedMeshes, s.cacheOnlyMeshes, s.keptInputMeshes, (unsigned long long)s.unreferencedVertices,
                (unsigned long long)s.degenerateTriangles,
                s.overdrawUnmeasuredMeshes);
    std::printf("%-18s ACMR %.3f -> %.3f, ATVR %.3f -> %.3f, overfetch %.3f -> %.3f, overdraw %.3f -> %.3f\n", "",
                s.before.acmr(), s.after.acmr(), s.before.atvr(), s.after.atvr(), s.before.overfetch(),
                s.after.overfetch(), s.before.overdraw(), s.after.overdraw());
    std::printf("%-18s ms: dedup %.1f, optimize %.1f, bounds %.1f, analyze %.1f, overdraw analysis %.1f, total %.1f\n",
                "", s.dedupMs, s.optimizeMs, s.boundsMs, s.analyzeMs, s.overdrawMs, s.totalMs);
}

TEST(ConditionGeometry, RealScenes) {
    size_t done = 0;
    for (const NamedScene& n : realScenes()) {
        if (!fs::exists(n.path)) {
            std::printf("skipped %s: %s is not on this machine\n", n.name.c_str(), n.path.c_str());
            continue;
        }
        SCOPED_TRACE(n.name);
        Scene input;
        const ImportResult r = loadScene(n.path, input);
        ASSERT_TRUE(r.ok) << r.error;
        Scene scene = input;
        const GeometryStats stats = conditionGeometry(scene);
        printStats(n.name, stats);
        ++done;

        // Every input mesh (through the dedup map the objects show, or by content) keeps its triangles.
        ASSERT_EQ(stats.meshes.size(), scene.meshes.size());
        ASSERT_EQ(scene.objects.size(), input.objects.size());
        for (size_t o = 0; o < scene.objects.size(); ++o) {
            ASSERT_LT(scene.objects[o].mesh, scene.meshes.size());
            const Mesh& before = input.meshes[input.objects[o].mesh];
            const Mesh& after = scene.meshes[scene.objects[o].mesh];
            EXPECT_EQ(after.material, before.material);
            if (sameMeshContent(before, after)) continue; // untouched
            EXPECT_EQ(after.triangleCount(), before.triangleCount()) << "object " << o;
        }
        std::vector<bool> checked(scene.meshes.size());
        for (size_t i = 0; i < input.meshes.size(); ++i) {
            // The kept mesh for input i: the object that draws it says, else search by content (unused meshes).
            size_t k = scene.meshes.size();
            for (size_t o = 0; o < input.objects.size() && k == scene.meshes.size(); ++o)
                if (input.objects[o].mesh == i) k = scene.objects[o].mesh;
            if (k == scene.meshes.size() || checked[k]) continue;
            checked[k] = true;
            const Mesh& before = input.meshes[i];
            const Mesh& after = scene.meshes[k];
            const MeshGeometryStats& ms = stats.meshes[k];
            SCOPED_TRACE(before.name);
            EXPECT_TRUE(triangleSet(after) == triangleSet(before));
            EXPECT_TRUE(triangleSetUnrotated(after) == triangleSetUnrotated(before));
            if (ms.order == TriangleOrder::KeptBlended) {
                EXPECT_TRUE(triangleSequence(after) == triangleSequence(before));
            }
            EXPECT_LE(ms.after.verticesTransformed, ms.before.verticesTransformed);
            if (ms.unreferencedVertices == 0) {
                EXPECT_TRUE(sameBits(after.bounds, before.bounds));
            } else {
                EXPECT_TRUE(sameBits(after.bounds, referencedBounds(before)));
            }
            expectSphereEncloses(after, before.name);
            EXPECT_LE(after.sphere.radius, before.sphere.radius);
        }
        // Strictly better in total, unless every vertex was already transformed once (ATVR 1: nothing to gain).
        if (stats.before.verticesTransformed > stats.before.vertices) {
            EXPECT_LT(stats.after.verticesTransformed, stats.before.verticesTransformed);
        } else {
            EXPECT_EQ(stats.after.verticesTransformed, stats.before.verticesTransformed);
        }

        Scene again = input;
        GeometryOptions noOverdraw; // the analysis does not change the output (tested above): save its time
        noOverdraw.measureOverdraw = false;
        conditionGeometry(again, noOverdraw);
        EXPECT_TRUE(geometryBytes(again) == geometryBytes(scene)) << "two runs differ";
    }
    if (done == 0) GTEST_SKIP() << "none of the scenes is on this machine (" << realScenes()[0].path << " ...)";
}


// ---- LOD chains ---------------------------------------------------------------------------------------------------

// A UV sphere (radius 1) with a UV seam (the first column repeated) and normals: dense, smooth, easy to simplify.
Mesh uvSphere(int segments, int rings) {
    Mesh m;
    m.name = "sphere";
    for (int r = 0; r <= rings; ++r)
        for (int s = 0; s <= segments; ++s) {
            const float theta = 3.14159265f * float(r) / float(rings), phi = 6.2831853f * float(s) / float(segments);
            const glm::vec3 p(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
            m.positions.push_back(p);
            m.normals.push_back(p);
            m.uvs.emplace_back(float(s) / float(segments), float(r) / float(rings));
        }
    auto at = [segments](int s, int r) { return uint32_t(r * (segments + 1) + s); };
    for (int r = 0; r < rings; ++r)
        for (int s = 0; s < segments; ++s) {
            if (r > 0) m.indices.insert(m.indices.end(), {at(s, r), at(s + 1, r), at(s, r + 1)});
            if (r + 1 < rings) m.indices.insert(m.indices.end(), {at(s + 1, r), at(s + 1, r + 1), at(s, r + 1)});
        }
    computeBounds(m);
    return m;
}

// A cube of 24 vertices (a normal per face): six separate quads, nothing to collapse.
Mesh cube() {
    Mesh m;
    m.name = "cube";
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            glm::vec3 n(0.0f);
            n[axis] = sign;
            const glm::vec3 u = axis == 0 ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
            const glm::vec3 v = glm::cross(n, u);
            const uint32_t first = uint32_t(m.positions.size());
            for (glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
                m.positions.push_back(n + c.x * u + c.y * v);
                m.normals.push_back(n);
            }
            m.indices.insert(m.indices.end(), {first, first + 1, first + 2, first, first + 2, first + 3});
        }
    computeBounds(m);
    return m;
}

// Scene's LOD contract (scene.h) and buildLods' (condition_geometry.h) on one mesh.
void expectChain(const Mesh& m, const LodOptions& o, const std::string& where) {
    SCOPED_TRACE(where);
    EXPECT_LE(m.lods.size(), size_t(o.levels));
    std::vector<bool> level0(m.positions.size());
    for (uint32_t i : m.indices) level0[i] = true;
    size_t previous = m.indices.size();
    float previousError = 0.0f;
    for (size_t k = 0; k < m.lods.size(); ++k) {
        const MeshLod& l = m.lods[k];
        EXPECT_EQ(l.indices.size() % 3, 0u) << "level " << k + 1;
        EXPECT_GT(l.indices.size(), 0u) << "level " << k + 1;
        EXPECT_LE(double(l.indices.size()), double(o.minReduction) * double(previous)) << "level " << k + 1;
        EXPECT_TRUE(std::isfinite(l.error) && l.error >= previousError) << "level " << k + 1 << ": " << l.error;
        for (uint32_t i : l.indices) {
            ASSERT_LT(i, m.positions.size()) << "level " << k + 1;
            ASSERT_TRUE(level0[i]) << "level " << k + 1 << ": vertex " << i << " is not one of level 0's";
        }
        previous = l.indices.size();
        previousError = l.error;
    }
}

// Everything but the chains, as bytes: buildLods leaves it alone.
std::vector<uint8_t> lodBytes(const Scene& s) {
    std::vector<uint8_t> out;
    for (const Mesh& m : s.meshes)
        for (const MeshLod& l : m.lods) {
            appendBytes(out, l.indices.data(), l.indices.size());
            appendBytes(out, &l.error, 1);
        }
    return out;
}

TEST(ConditionGeometry, LodChainsHalveADenseSphereLevelByLevel) {
    Scene scene = sceneOf({uvSphere(128, 64), shuffledGrid(64, 3)});
    conditionGeometry(scene);
    const Scene before = scene;
    LodOptions o;
    o.levels = 4;
    const LodStats stats = buildLods(scene, o);
    EXPECT_TRUE(geometryBytes(scene) == geometryBytes(before)) << "level 0, vertices and bounds are unchanged";
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& m = scene.meshes[i];
        expectChain(m, o, m.name);
        ASSERT_EQ(m.lods.size(), 4u) << m.name;
        double fraction = 1.0;
        for (size_t k = 0; k < m.lods.size(); ++k) {
            fraction *= 0.5;
            const double target = double(m.indices.size()) * fraction;
            // meshopt_simplify stops at or below the target where the error bound allows it (here: always).
            EXPECT_LE(double(m.lods[k].indices.size()), target) << m.name << " level " << k + 1;
            EXPECT_GE(double(m.lods[k].indices.size()), 0.7 * target) << m.name << " level " << k + 1;
            EXPECT_LE(m.lods[k].error, o.maxError * 2.0f * 64.0f) << m.name; // relative to at most the grid's extent
        }
        EXPECT_GT(m.lods.back().error, 0.0f) << m.name << ": a curved surface simplified 16x moves";
    }
    ASSERT_EQ(stats.levels.size(), 5u);
    EXPECT_EQ(stats.meshesWithLods, 2u);
    EXPECT_EQ(stats.shortChains, 0u);
    EXPECT_EQ(stats.levels[0].triangles, uint64_t(scene.meshes[0].triangleCount() + scene.meshes[1].triangleCount()));
    for (size_t k = 1; k < stats.levels.size(); ++k) {
        EXPECT_EQ(stats.levels[k].meshes, 2u);
        EXPECT_EQ(stats.levels[k].triangles, stats.levels[k].drawnTriangles);
        EXPECT_LT(stats.levels[k].triangles, stats.levels[k - 1].triangles);
        EXPECT_EQ(stats.levels[k].maxError, std::max(scene.meshes[0].lods[k - 1].error, scene.meshes[1].lods[k - 1].error));
    }
    // The sphere's error is the distance its surface moved: well under its radius, and measured against level 0.
    EXPECT_LT(scene.meshes[0].lods.back().error, 0.05f);
}

TEST(ConditionGeometry, LodChainsStopWhereALevelWouldNotReduce) {
    Mesh noIndices = uvSphere(8, 4);
    noIndices.name = "points";
    noIndices.indices.clear();
    Scene scene = sceneOf({cube(), noIndices, uvSphere(32, 16)});
    LodOptions o;
    o.levels = 16;
    const LodStats stats = buildLods(scene, o);
    EXPECT_TRUE(scene.meshes[0].lods.empty()) << "a cube of six separate quads has nothing to collapse";
    EXPECT_TRUE(scene.meshes[1].lods.empty());
    EXPECT_EQ(stats.skippedMeshes, 1u);
    const Mesh& sphere = scene.meshes[2];
    expectChain(sphere, o, "small sphere");
    EXPECT_GE(sphere.lods.size(), 1u);
    EXPECT_LT(sphere.lods.size(), 16u) << "the error bound ends the chain long before 16 halvings of 960 triangles";
    EXPECT_EQ(stats.shortChains, 2u); // the cube and the sphere
    EXPECT_EQ(stats.levels[0].meshes, 2u);
    EXPECT_EQ(stats.levels[1].meshes, 1u);
    // "Drawn" counts the cube at level 0 at every level.
    EXPECT_EQ(stats.levels[1].drawnTriangles, 12u + sphere.lods[0].indices.size() / 3);
    // levels = 0 clears every chain; conditionGeometry drops the chains of meshes it renumbers.
    Scene cleared = scene;
    buildLods(cleared, LodOptions{});
    for (const Mesh& m : cleared.meshes) EXPECT_TRUE(m.lods.empty());
    Scene reordered = scene;
    conditionGeometry(reordered);
    for (const Mesh& m : reordered.meshes) EXPECT_TRUE(m.lods.empty());
}

TEST(ConditionGeometry, LodChainsAreDeterministic) {
    const Scene input = sceneOf({uvSphere(96, 48), shuffledGrid(40, 9), cube()}, {AlphaMode::Blend});
    LodOptions o;
    o.levels = 5;
    Scene a = input, b = input;
    buildLods(a, o);
    buildLods(b, o);
    EXPECT_FALSE(lodBytes(a).empty());
    EXPECT_TRUE(lodBytes(a) == lodBytes(b));
    Scene again = a; // building again replaces the chains with the same ones
    buildLods(again, o);
    EXPECT_TRUE(lodBytes(again) == lodBytes(a));
    for (const Mesh& m : a.meshes) expectChain(m, o, m.name + " (blended)");
}

TEST(ConditionGeometry, LodChainsOfRealScenes) {
    using breach::test::sharedScenePath;
    size_t done = 0;
    for (const NamedScene& n : {NamedScene{"reciprocating-saw", sharedScenePath("reciprocating-saw/ReciprocatingSaw.gltf")},
                                NamedScene{"sponza", sharedScenePath("dabrovic-sponza/sponza.gltf")}}) {
        if (!fs::exists(n.path)) {
            std::printf("skipped %s: %s is not on this machine\n", n.name.c_str(), n.path.c_str());
            continue;
        }
        SCOPED_TRACE(n.name);
        Scene scene;
        const ImportResult r = loadScene(n.path, scene);
        ASSERT_TRUE(r.ok) << r.error;
        GeometryOptions g;
        g.measureOverdraw = false;
        conditionGeometry(scene, g);
        const Scene before = scene;
        LodOptions o;
        o.levels = 4;
        const LodStats stats = buildLods(scene, o);
        ++done;
        EXPECT_TRUE(geometryBytes(scene) == geometryBytes(before)) << "level 0, vertices and bounds are unchanged";
        for (const Mesh& m : scene.meshes) expectChain(m, o, m.name);
        EXPECT_GT(stats.meshesWithLods, 0u);
        ASSERT_GE(stats.levels.size(), 2u);
        EXPECT_LT(stats.levels[1].drawnTriangles, stats.levels[0].drawnTriangles * 9 / 10);
        for (size_t k = 0; k < stats.levels.size(); ++k)
            std::printf("%-18s level %zu: %zu meshes, %llu triangles, drawn %llu (%.3f of level 0), max error %.6g (%.4f "
                        "relative)\n", n.name.c_str(), k, stats.levels[k].meshes, (unsigned long long)stats.levels[k].triangles,
                        (unsigned long long)stats.levels[k].drawnTriangles,
                        double(stats.levels[k].drawnTriangles) / double(stats.levels[0].drawnTriangles),
                        double(stats.levels[k].maxError), double(stats.levels[k].maxRelativeError));
        std::printf("%-18s %zu meshes with levels, %zu short chains, simplify %.1f ms, cache %.1f ms, total %.1f ms\n",
                    "", stats.meshesWithLods, stats.shortChains, stats.simplifyMs, stats.optimizeMs, stats.totalMs);
        // Deterministic: level 1 made again (alone: each level is simplified from level 0, so it is the same level)
        // has the same indices and error. (LodChainsAreDeterministic compares whole chains; one level here keeps the
        // sanitized CI build's time down: measuring the saw's levels is most of this test.)
        Scene again = before;
        LodOptions one = o;
        one.levels = 1;
        buildLods(again, one);
        for (size_t i = 0; i < scene.meshes.size(); ++i) {
            ASSERT_EQ(again.meshes[i].lods.empty(), scene.meshes[i].lods.empty()) << i;
            if (scene.meshes[i].lods.empty()) continue;
            EXPECT_EQ(again.meshes[i].lods[0].indices, scene.meshes[i].lods[0].indices) << i << ": two runs differ";
            EXPECT_EQ(again.meshes[i].lods[0].error, scene.meshes[i].lods[0].error) << i << ": two runs differ";
        }
    }
    if (done == 0) GTEST_SKIP() << "neither scene is on this machine";
}

} // namespace

// measureLodDeviation on cases with a known answer: a square of four triangles around a centre vertex and the two
// triangles that replace it. Flat with flat normals: nothing strays. The centre raised by h: the distance is h (the
// dropped vertex to the coarse plane). Flat, but the centre's normal tilted 60 degrees (a smooth-shaded bump the
// coarse level no longer has): at the dropped centre the coarse surface's normal is +Z, so the angle is 60 degrees,
// and as a length it is that angle times the coarse triangle's longest edge (the diagonal, 2 sqrt 2).
TEST(ConditionGeometry, LodDeviationMeasuresDistanceAndNormals) {
    Mesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}, {0, 0, 0}};
    m.normals = std::vector<glm::vec3>(5, glm::vec3(0, 0, 1));
    m.indices = {0, 1, 4, 1, 2, 4, 2, 3, 4, 3, 0, 4};
    const std::vector<uint32_t> coarse = {0, 1, 2, 0, 2, 3};
    LodDeviation flat = measureLodDeviation(m, coarse);
    EXPECT_NEAR(flat.distance, 0.0f, 1e-6f);
    EXPECT_NEAR(flat.normalRadians, 0.0f, 1e-4f);
    EXPECT_NEAR(flat.shadingLength, 0.0f, 1e-4f);

    Mesh tent = m;
    tent.positions[4].z = 0.25f;
    const LodDeviation raised = measureLodDeviation(tent, coarse);
    EXPECT_NEAR(raised.distance, 0.25f, 1e-5f);

    Mesh bump = m;
    const float tilt = 60.0f * 3.14159265f / 180.0f;
    bump.normals[4] = glm::vec3(std::sin(tilt), 0.0f, std::cos(tilt));
    const LodDeviation bent = measureLodDeviation(bump, coarse);
    EXPECT_NEAR(bent.distance, 0.0f, 1e-6f);
    EXPECT_NEAR(bent.normalRadians, tilt, 1e-4f);
    EXPECT_NEAR(bent.shadingLength, tilt * 2.0f * std::sqrt(2.0f), 1e-3f);
    // buildLods stores at least what it measures.
    Scene s;
    s.meshes = {bump};
    computeBounds(s.meshes[0]);
    LodOptions o;
    o.levels = 1;
    o.maxError = 1.0f;
    buildLods(s, o);
    ASSERT_EQ(s.meshes[0].lods.size(), 1u) << "four triangles become two";
    const LodDeviation d = measureLodDeviation(s.meshes[0], s.meshes[0].lods[0].indices);
    EXPECT_GE(s.meshes[0].lods[0].error, std::max(d.distance, d.shadingLength));
    EXPECT_GT(s.meshes[0].lods[0].error, 2.9f) << "the bump's normal counts: 60 degrees (1.047 rad) times the diagonal";
}
