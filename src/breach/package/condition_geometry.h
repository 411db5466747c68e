// Geometry conditioning for breach-condition (issue #11): meshes identical in every attribute are merged, then each
// mesh is reordered with meshoptimizer (post-transform vertex cache, overdraw, vertex fetch) and its bounds are
// recomputed. GL-free and deterministic: the same Scene gives the same bytes on every run.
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
} // namespace geometry

// Candidate finder for deduplication: a 64-bit hash of everything that makes two meshes the same (vertex count,
// positions, normals, UVs, indices, default material; not the name, not the derived bounds).
uint64_t meshContentHash(const Mesh& mesh);
// The byte comparison that confirms a merge: the same fields, bit for bit (so -0.0f and 0.0f differ).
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

// Per mesh, in order: progress(done, total) after each mesh is optimized, total = meshes after deduplication.
using GeometryProgress = std::function<void(size_t done, size_t total)>;

// Conditions scene.meshes in place and remaps scene.objects[].mesh.
// Dedup (first): meshes identical in every attribute become one, the first occurrence kept, the rest in their order;
// objects point at the kept mesh. Optimize (then, once per remaining mesh): meshopt_optimizeVertexCache, then
// meshopt_optimizeOverdraw, then meshopt_optimizeVertexFetchRemap applied to positions, normals and UVs alike; a
// mesh drawn by any alpha-blended material (an object's or its own default) keeps its triangle sequence and gets only
// the vertex fetch reorder. Unreferenced vertices are dropped; a mesh without indices is left as it is. Triangles,
// their winding and their first vertex are kept. Bounds are recomputed (computeBounds): the box is exact, so the same
// for the same drawn vertices; the sphere (Ritter, which depends on vertex order) is the tighter of the recomputed
// one and the input's, where the input's still encloses every position: conditioning never loosens a bound.
GeometryStats conditionGeometry(Scene& scene, const GeometryOptions& options = {}, const GeometryProgress& progress = {});

} // namespace breach
