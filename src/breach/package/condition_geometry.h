// Geometry conditioning for breach-condition (issue #11): meshes identical in every attribute are merged, then each
// mesh is reordered with meshoptimizer (post-transform vertex cache, overdraw, vertex fetch) and its bounds are
// recomputed; optionally each mesh gets a LOD chain (meshopt_simplify). GL-free and deterministic: the same Scene
// gives the same bytes on every run.
#pragma once

#include "breach/scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace breach {

namespace geometry {
// The FIFO size the analysis models. meshopt_optimizeVertexCache's score table is tuned for a 16-entry cache
// (kCacheSizeMax in vcacheoptimizer.cpp, "a GPU that has a cache profile similar to NVidia and AMD") and
// meshoptimizer's README measures ACMR with cache_size 16: numbers comparable with what the optimizer aims at and
// with published ones.
constexpr unsigned kVertexCacheSize = 16;
// The pool's vertex stream in its default (Packed) format, vertex/vertex_format.h: position 3 x float32 + octahedral
// normal snorm16x2. UVs live in a separate per-mesh stream, so the fetch analysis models the stream every vertex
// shader invocation reads.
constexpr size_t kPoolVertexBytes = 16;
// meshopt_optimizeOverdraw may give up this much vertex cache efficiency (1.05 = 5 %) to reduce overdraw.
constexpr float kOverdrawThreshold = 1.05f;
// meshopt_analyzeOverdraw rasterizes the mesh from three axes into 256 x 256 buffers: 0.3-0.4 ms per call whatever
// the mesh (the buffers' clears), plus ~0.11 us per triangle (a 1 M-triangle grid: 113 ms, less than
// meshopt_optimizeVertexCache's 141 ms on it). Per mesh it is affordable next to the optimization, so no mesh is too
// big to measure; per scene the fixed cost adds up (two calls per mesh, most of the time on scenes of small meshes),
// so a scene of more meshes than this (GeometryOptions::overdrawMaxMeshes) measures every k-th mesh only, k the
// smallest stride that keeps the count under it (1.5 s at most). GeometryStats says how many were left out.
constexpr size_t kOverdrawMaxMeshes = 2048;
// The most LOD levels a mesh may carry (beyond level 0): PackageLimits::maxLodsPerMesh's default. At ratio 0.5, 16
// levels take a mesh of 2^32 indices down to a few thousand triangles.
constexpr uint32_t kMaxLodLevels = 16;
} // namespace geometry

// Candidate finder for deduplication: a 64-bit hash of everything that makes two meshes the same (vertex count,
// positions, normals, UVs, indices, default material; not the name, not the derived bounds).
uint64_t meshContentHash(const Mesh& mesh);
// The byte comparison that confirms a merge: the same fields, LOD chains included, bit for bit (so -0.0f and 0.0f
// differ).
bool sameMeshContent(const Mesh& a, const Mesh& b);

struct GeometryOptions {
    bool optimize = true; // reorder triangles and vertices, drop unreferenced vertices, recompute bounds
    bool dedup = true;    // merge meshes identical in every attribute, remapping objects
    bool measureOverdraw = true; // meshopt_analyzeOverdraw before and after (the slow analysis)
    size_t overdrawMaxMeshes = geometry::kOverdrawMaxMeshes; // sample size of that analysis, >= 1
    // nullptr: meshContentHash. A test can force collisions: a merge always needs sameMeshContent, so a bad hash
    // costs time, never a wrong merge.
    uint64_t (*hash)(const Mesh&) = nullptr;
};

// Sums over meshes, so that scene-wide ratios weight each mesh by its size.
struct GeometryMetrics {
    uint64_t vertices = 0, triangles = 0;
    uint64_t verticesTransformed = 0;                 // meshopt_analyzeVertexCache, FIFO of kVertexCacheSize
    uint64_t bytesFetched = 0;                        // meshopt_analyzeVertexFetch at kPoolVertexBytes per vertex
    uint64_t overdrawTriangles = 0;                   // triangles of the meshes whose overdraw was measured
    uint64_t pixelsCovered = 0, pixelsShaded = 0;     // meshopt_analyzeOverdraw over those meshes

    double acmr() const { return triangles ? double(verticesTransformed) / double(triangles) : 0.0; }
    double atvr() const { return vertices ? double(verticesTransformed) / double(vertices) : 0.0; }
    double overfetch() const { return vertices ? double(bytesFetched) / double(vertices * geometry::kPoolVertexBytes) : 0.0; }
    double overdraw() const { return pixelsCovered ? double(pixelsShaded) / double(pixelsCovered) : 0.0; }
    GeometryMetrics& operator+=(const GeometryMetrics& o);
};

enum class TriangleOrder : uint8_t {
    Optimized,    // vertex cache + overdraw order
    CacheOnly,    // vertex cache order: the overdraw pass would have made ACMR worse than the input's
    KeptInput,    // the input's order was already at least as good for the vertex cache
    KeptBlended,  // drawn with an alpha-blended material: triangle order is visible, so it is never changed
    Untouched,    // not optimized: no indices, optimize off, or the mesh breaks Scene's invariants
};

struct MeshGeometryStats {
    GeometryMetrics before, after;
    TriangleOrder order = TriangleOrder::Untouched;
    bool overdrawMeasured = false;
    uint32_t unreferencedVertices = 0; // dropped by the vertex fetch remap
    uint32_t degenerateTriangles = 0;  // two equal indices; kept (meshoptimizer keeps them, and so does this)
};

struct GeometryStats {
    size_t meshesIn = 0, meshesOut = 0;
    uint64_t verticesIn = 0, trianglesIn = 0;   // over scene.meshes as given (each mesh once, not per object)
    uint64_t verticesOut = 0, trianglesOut = 0; // over scene.meshes as left
    size_t duplicateMeshes = 0;                 // merged into an earlier identical mesh
    uint64_t duplicateVertices = 0, duplicateIndices = 0;
    size_t blendedMeshes = 0;                   // kept their triangle order (TriangleOrder::KeptBlended)
    size_t cacheOnlyMeshes = 0, keptInputMeshes = 0; // TriangleOrder::CacheOnly, KeptInput
    size_t invalidMeshes = 0;                   // index out of range or a partial triangle: left untouched
    size_t u16Meshes = 0;                       // output meshes whose indices fit u16 (vertex count <= 65536)
    size_t overdrawUnmeasuredMeshes = 0;        // with indices, but left out of the overdraw sample (or measureOverdraw off)
    uint64_t unreferencedVertices = 0, degenerateTriangles = 0;
    // Over the meshes after deduplication: before and after optimization of the same set.
    GeometryMetrics before, after;
    std::vector<MeshGeometryStats> meshes;      // per output mesh (scene.meshes[i] after the call)
    double dedupMs = 0, optimizeMs = 0, boundsMs = 0, analyzeMs = 0, overdrawMs = 0, totalMs = 0;
};

// false in a build without meshoptimizer (the Windows cross-build): conditionGeometry and buildLods then leave the
// scene as it is (every mesh counted kept / skipped), and the programs refuse the options that need them.
bool geometryConditioningAvailable();

// Per mesh, in order: progress(done, total) after each mesh is optimized, total = meshes after deduplication.
using GeometryProgress = std::function<void(size_t done, size_t total)>;

// Conditions scene.meshes in place and remaps scene.objects[].mesh. Meshes it reorders lose their LOD chain (their
// vertex numbering changed): buildLods runs after it.
// Dedup (first): meshes identical in every attribute become one, the first occurrence kept, the rest in their order;
// objects point at the kept mesh. Optimize (then, once per remaining mesh): meshopt_optimizeVertexCache, then
// meshopt_optimizeOverdraw, then meshopt_optimizeVertexFetchRemap applied to positions, normals and UVs alike; a
// mesh drawn by any alpha-blended material (an object's or its own default) keeps its triangle sequence and gets only
// the vertex fetch reorder. Unreferenced vertices are dropped; a mesh without indices is left as it is. Triangles,
// their winding and their first vertex are kept. Bounds are recomputed (computeBounds): the box is exact, so the same
// for the same drawn vertices; the sphere (Ritter, which depends on vertex order) is the tighter of the recomputed
// one and the input's, where the input's still encloses every position: conditioning never loosens a bound.
GeometryStats conditionGeometry(Scene& scene, const GeometryOptions& options = {}, const GeometryProgress& progress = {});

struct LodOptions {
    uint32_t levels = 0;  // at most this many levels per mesh, 0..geometry::kMaxLodLevels (more: that many; 0: chains cleared)
    float ratio = 0.5f;   // level k aims at ratio^k of level 0's index count; in (0, 1)
    // meshopt_simplify's target_error, relative to the mesh's extent (meshopt_simplifyScale): a level stops where
    // collapsing further would move the surface more than this. 1 %, meshoptimizer's README value for LOD chains
    // (niagara uses the same): the error is stored, so a selector may take a level wherever its error projects under
    // a pixel; a looser bound would only add levels for meshes a few pixels across, where the silhouette goes first.
    float maxError = 1e-2f;
    // A level is kept only when it has at most this fraction of the previous level's triangles (0.9: at least 10 %
    // fewer); otherwise the mesh's chain ends there. A level that barely reduces costs memory and buys nothing.
    float minReduction = 0.9f;
};

struct LodLevelStats {
    size_t meshes = 0;           // meshes that have this level (level 0: every mesh with indices)
    uint64_t triangles = 0;      // sum over those meshes
    // Sum over every mesh with indices of its triangles at this level or, where its chain is shorter, at its last
    // level: what drawing "level k everywhere" costs.
    uint64_t drawnTriangles = 0;
    float maxError = 0.0f;       // the largest MeshLod::error at this level (object space)
    float maxRelativeError = 0.0f; // meshopt's result_error (relative to each mesh's extent)
    float maxDistance = 0.0f;      // the largest measured distance between the level and level 0 (lod_deviation.h)
    float maxNormalRadians = 0.0f; // the largest measured normal deviation
};

struct LodStats {
    std::vector<LodLevelStats> levels; // [0] = level 0, then one per level that some mesh has
    size_t meshesWithLods = 0;
    size_t shortChains = 0;      // chains that ended before options.levels (simplification stalled at maxError)
    size_t skippedMeshes = 0;    // no indices, or the mesh breaks Scene's invariants: no chain
    double simplifyMs = 0, optimizeMs = 0, measureMs = 0, totalMs = 0;
};

using LodProgress = std::function<void(size_t done, size_t total)>;

// Per mesh with indices (options.levels > 0): level k = meshopt_simplify of level 0 to ratio^k of its index count
// within maxError (each level from level 0, not from the level before: its result_error is then the distance from the
// full-detail surface, not a sum of steps, and nothing accumulates), then meshopt_optimizeVertexCache (not for meshes
// drawn with a blended material, which keep the order simplification leaves: level 0's). The chain ends at the first
// level with less than (1 - minReduction) fewer triangles than the level before, or none at all. MeshLod::error =
// the largest of result_error x meshopt_simplifyScale, the measured distance between the level's surface and level
// 0's and the normals' deviation as a length (measureLodDeviation's shadingLength), made non-decreasing along the
// chain (max with the level before). Vertices,
// level 0 and bounds are unchanged. Deterministic. progress(done, total) after each mesh.
LodStats buildLods(Scene& scene, const LodOptions& options, const LodProgress& progress = {});

} // namespace breach
