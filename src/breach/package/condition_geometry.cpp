// Geometry conditioning (condition_geometry.h): dedup by hash + byte comparison, then meshoptimizer per mesh.
#include "breach/package/condition_geometry.h"
#include "breach/package/lod_deviation.h"

#if BREACH_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

namespace breach {

static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::vec2) == 8, "mesh attributes are hashed and compared as bytes");

namespace {


// FNV-1a's step over 64-bit words instead of bytes (a multiply per 8 bytes, not per byte: the reciprocating saw's
// 5 MB of geometry hash and compare in under a millisecond), finished by murmur3's fmix64 so that the low bits the
// hash map uses depend on every input bit. It only finds candidates; sameMeshContent decides.
struct ContentHash {
    uint64_t h = 0xcbf29ce484222325ull;
    void word(uint64_t w) { h = (h ^ w) * 0x100000001b3ull; }
    void bytes(const void* data, size_t size) {
        const auto* p = static_cast<const uint8_t*>(data);
        word(size);
        for (; size >= 8; p += 8, size -= 8) {
            uint64_t w;
            std::memcpy(&w, p, 8);
            word(w);
        }
        uint64_t tail = 0;
        if (size) std::memcpy(&tail, p, size); // an empty stream's data() may be null
        word(tail);
    }
    uint64_t finish() const {
        uint64_t x = h;
        x ^= x >> 33;
        x *= 0xff51afd7ed558ccdull;
        x ^= x >> 33;
        x *= 0xc4ceb9fe1a85ec53ull;
        return x ^ (x >> 33);
    }
};

template <typename T> bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

#if BREACH_HAVE_MESHOPTIMIZER
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// Scene's mesh invariants as meshoptimizer needs them (it asserts, or reads out of bounds without asserts). Its
// vertex cache, overdraw and simplification work on triangles: lines and points are left as they are.
bool optimizable(const Mesh& m) {
    if (!m.isTriangles()) return false;
    if (m.positions.size() > std::numeric_limits<uint32_t>::max() || m.indices.size() % 3 != 0) return false;
    if (!m.normals.empty() && m.normals.size() != m.positions.size()) return false;
    if (!m.uvs.empty() && m.uvs.size() != m.positions.size()) return false;
    if (!m.uvs1.empty() && m.uvs1.size() != m.positions.size()) return false;
    if (!m.colors.empty() && m.colors.size() != m.positions.size()) return false;
    const uint32_t n = uint32_t(m.positions.size());
    return std::all_of(m.indices.begin(), m.indices.end(), [n](uint32_t i) { return i < n; });
}

// meshopt's counters are unsigned int: bytes_fetched can wrap past 4 GiB fetched (64-byte lines, so from ~67 M indices
// of a badly ordered mesh). They are statistics only; nothing is decided on them but the order choice below, which
// compares vertices_transformed (at most the index count, exact below 4 G indices).
void measureCacheAndFetch(const std::vector<uint32_t>& indices, size_t vertexCount, GeometryMetrics& m) {
    m.vertices = vertexCount;
    m.triangles = indices.size() / 3;
    if (indices.empty()) return;
    m.verticesTransformed =
        meshopt_analyzeVertexCache(indices.data(), indices.size(), vertexCount, geometry::kVertexCacheSize, 0, 0)
            .vertices_transformed;
    m.bytesFetched =
        meshopt_analyzeVertexFetch(indices.data(), indices.size(), vertexCount, geometry::kPoolVertexBytes).bytes_fetched;
}

void measureOverdraw(const std::vector<uint32_t>& indices, const std::vector<glm::vec3>& positions, GeometryMetrics& m) {
    const meshopt_OverdrawStatistics s =
        meshopt_analyzeOverdraw(indices.data(), indices.size(), &positions[0].x, positions.size(), sizeof(glm::vec3));
    m.overdrawTriangles = indices.size() / 3;
    m.pixelsCovered = s.pixels_covered;
    m.pixelsShaded = s.pixels_shaded;
}

uint32_t degenerateTriangles(const std::vector<uint32_t>& indices) {
    uint32_t count = 0;
    for (size_t i = 0; i + 2 < indices.size(); i += 3) {
        const uint32_t a = indices[i], b = indices[i + 1], c = indices[i + 2];
        count += a == b || b == c || a == c;
    }
    return count;
}

uint64_t transformed(const std::vector<uint32_t>& indices, size_t vertexCount) {
    return meshopt_analyzeVertexCache(indices.data(), indices.size(), vertexCount, geometry::kVertexCacheSize, 0, 0)
        .vertices_transformed;
}

// The test computeBounds' last pass guarantees, in double against the float centre.
bool encloses(const Sphere& s, const std::vector<glm::vec3>& positions) {
    const glm::dvec3 c(s.center);
    return std::isfinite(s.radius) && std::all_of(positions.begin(), positions.end(), [&](const glm::vec3& p) {
               return glm::length(glm::dvec3(p) - c) <= double(s.radius);
           });
}

template <typename T> void remapStream(std::vector<T>& stream, const std::vector<uint32_t>& remap, size_t unique) {
    if (stream.empty()) return;
    std::vector<T> out(unique);
    meshopt_remapVertexBuffer(out.data(), stream.data(), stream.size(), sizeof(T), remap.data());
    stream = std::move(out);
}

// Merges meshes identical in every attribute and points objects at the kept ones.
void dedupMeshes(Scene& scene, const GeometryOptions& options, GeometryStats& stats) {
    uint64_t (*hash)(const Mesh&) = options.hash ? options.hash : meshContentHash;
    std::vector<uint32_t> newIndex(scene.meshes.size());
    std::unordered_map<uint64_t, std::vector<uint32_t>> kept; // hash -> kept meshes (new indices), in order
    std::vector<Mesh> out;
    out.reserve(scene.meshes.size());
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        Mesh& mesh = scene.meshes[i];
        std::vector<uint32_t>& candidates = kept[hash(mesh)];
        const auto same = std::find_if(candidates.begin(), candidates.end(),
                                       [&](uint32_t k) { return sameMeshContent(out[k], mesh); });
        if (same != candidates.end()) {
            newIndex[i] = *same;
            ++stats.duplicateMeshes;
            stats.duplicateVertices += mesh.positions.size();
            stats.duplicateIndices += mesh.indices.size();
            continue;
        }
        newIndex[i] = uint32_t(out.size());
        candidates.push_back(uint32_t(out.size()));
        out.push_back(std::move(mesh));
    }
    scene.meshes = std::move(out);
    for (Object& o : scene.objects)
        if (o.mesh < newIndex.size()) o.mesh = newIndex[o.mesh];
}

// Alpha blending inside one draw is order-dependent, so these meshes keep their triangle sequence. Opaque and mask
// meshes render the same pixels in any triangle order (the depth test picks the nearest fragment) except where two
// triangles of one mesh tie in depth exactly, where the comparison function picks the first or the last drawn.
std::vector<bool> blendedMeshes(const Scene& scene) {
    auto blends = [&](int64_t material) {
        return material >= 0 && size_t(material) < scene.materials.size() &&
               scene.materials[size_t(material)].alphaMode == AlphaMode::Blend;
    };
    std::vector<bool> blended(scene.meshes.size());
    for (size_t i = 0; i < scene.meshes.size(); ++i) blended[i] = blends(scene.meshes[i].material);
    for (const Object& o : scene.objects)
        if (o.mesh < scene.meshes.size() && blends(o.material)) blended[o.mesh] = true;
    return blended;
}

struct StepTimes {
    double optimize = 0, bounds = 0, analyze = 0, overdraw = 0;
};

void conditionMesh(Mesh& mesh, bool blended, bool measure, MeshGeometryStats& ms, StepTimes& t) {
    auto start = Clock::now();
    measureCacheAndFetch(mesh.indices, mesh.positions.size(), ms.before);
    ms.degenerateTriangles = degenerateTriangles(mesh.indices);
    t.analyze += msSince(start);

    if (measure) {
        start = Clock::now();
        measureOverdraw(mesh.indices, mesh.positions, ms.before);
        ms.overdrawMeasured = true;
        t.overdraw += msSince(start);
    }

    start = Clock::now();
    const size_t n = mesh.positions.size();
    mesh.lods.clear(); // over the old vertex numbering (condition_geometry.h: buildLods runs after)
    std::vector<uint32_t> ordered;
    if (blended) {
        ms.order = TriangleOrder::KeptBlended;
        ordered = mesh.indices;
    } else {
        std::vector<uint32_t> cache(mesh.indices.size()), overdraw(mesh.indices.size());
        meshopt_optimizeVertexCache(cache.data(), mesh.indices.data(), mesh.indices.size(), n);
        meshopt_optimizeOverdraw(overdraw.data(), cache.data(), cache.size(), &mesh.positions[0].x, n, sizeof(glm::vec3),
                                 geometry::kOverdrawThreshold);
        // The optimizers model the cache their own way, and the overdraw pass trades up to 5 % of it; an input that
        // was already optimized (gltfpack output, say) could come out worse under this FIFO. Never make a mesh worse.
        const uint64_t input = ms.before.verticesTransformed;
        if (transformed(overdraw, n) <= input) {
            ms.order = TriangleOrder::Optimized;
            ordered = std::move(overdraw);
        } else if (transformed(cache, n) <= input) {
            ms.order = TriangleOrder::CacheOnly;
            ordered = std::move(cache);
        } else {
            ms.order = TriangleOrder::KeptInput;
            ordered = mesh.indices;
        }
    }

    // First-use order of vertices; keeps the triangle sequence (only the index values change).
    std::vector<uint32_t> remap(n);
    const size_t unique = meshopt_optimizeVertexFetchRemap(remap.data(), ordered.data(), ordered.size(), n);
    ms.unreferencedVertices = uint32_t(n - unique);
    remapStream(mesh.positions, remap, unique);
    remapStream(mesh.normals, remap, unique);
    remapStream(mesh.uvs, remap, unique);
    remapStream(mesh.uvs1, remap, unique);
    remapStream(mesh.colors, remap, unique);
    mesh.poolVertices.reset(); // words in the old vertex order: encodePoolVertices makes them again
    mesh.indices.resize(ordered.size());
    meshopt_remapIndexBuffer(mesh.indices.data(), ordered.data(), ordered.size(), remap.data());
    t.optimize += msSince(start);

    start = Clock::now();
    const Sphere inputSphere = mesh.sphere;
    computeBounds(mesh);
    if (inputSphere.radius < mesh.sphere.radius && encloses(inputSphere, mesh.positions)) mesh.sphere = inputSphere;
    t.bounds += msSince(start);

    start = Clock::now();
    measureCacheAndFetch(mesh.indices, mesh.positions.size(), ms.after);
    t.analyze += msSince(start);
    if (measure) {
        start = Clock::now();
        // The same triangle sequence rasterizes the same: only the vertex numbering changed.
        if (ms.order == TriangleOrder::KeptBlended || ms.order == TriangleOrder::KeptInput) {
            ms.after.overdrawTriangles = ms.before.overdrawTriangles;
            ms.after.pixelsCovered = ms.before.pixelsCovered;
            ms.after.pixelsShaded = ms.before.pixelsShaded;
        } else {
            measureOverdraw(mesh.indices, mesh.positions, ms.after);
        }
        t.overdraw += msSince(start);
    }
}

#endif // BREACH_HAVE_MESHOPTIMIZER

} // namespace

GeometryMetrics& GeometryMetrics::operator+=(const GeometryMetrics& o) {
    vertices += o.vertices;
    triangles += o.triangles;
    verticesTransformed += o.verticesTransformed;
    bytesFetched += o.bytesFetched;
    overdrawTriangles += o.overdrawTriangles;
    pixelsCovered += o.pixelsCovered;
    pixelsShaded += o.pixelsShaded;
    return *this;
}

uint64_t meshContentHash(const Mesh& mesh) {
    ContentHash h;
    h.word(uint64_t(int64_t(mesh.material)));
    h.word(uint64_t(mesh.topology));
    h.bytes(mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3));
    h.bytes(mesh.normals.data(), mesh.normals.size() * sizeof(glm::vec3));
    h.bytes(mesh.uvs.data(), mesh.uvs.size() * sizeof(glm::vec2));
    h.bytes(mesh.uvs1.data(), mesh.uvs1.size() * sizeof(glm::vec2));
    h.bytes(mesh.colors.data(), mesh.colors.size() * sizeof(glm::vec4));
    h.bytes(mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t));
    return h.finish();
}

bool sameMeshContent(const Mesh& a, const Mesh& b) {
    if (a.lods.size() != b.lods.size()) return false;
    for (size_t k = 0; k < a.lods.size(); ++k)
        if (!sameBytes(a.lods[k].indices, b.lods[k].indices) || std::memcmp(&a.lods[k].error, &b.lods[k].error, sizeof(float)) != 0)
            return false;
    return a.material == b.material && a.topology == b.topology && sameBytes(a.positions, b.positions) &&
           sameBytes(a.normals, b.normals) && sameBytes(a.uvs, b.uvs) && sameBytes(a.uvs1, b.uvs1) &&
           sameBytes(a.colors, b.colors) && sameBytes(a.indices, b.indices);
}

#if BREACH_HAVE_MESHOPTIMIZER
bool geometryConditioningAvailable() { return true; }

GeometryStats conditionGeometry(Scene& scene, const GeometryOptions& options, const GeometryProgress& progress) {
    const auto start = Clock::now();
    GeometryStats stats;
    stats.meshesIn = scene.meshes.size();
    for (const Mesh& m : scene.meshes) stats.verticesIn += m.positions.size(), stats.trianglesIn += m.triangleCount();

    if (options.dedup) {
        const auto dedupStart = Clock::now();
        dedupMeshes(scene, options, stats);
        stats.dedupMs = msSince(dedupStart);
    }

    const std::vector<bool> blended = blendedMeshes(scene);
    stats.meshes.resize(scene.meshes.size());
    const size_t sample = std::max<size_t>(1, options.overdrawMaxMeshes);
    const size_t overdrawStride = std::max<size_t>(1, (scene.meshes.size() + sample - 1) / sample);
    StepTimes t;
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        Mesh& mesh = scene.meshes[i];
        MeshGeometryStats& ms = stats.meshes[i];
        if (options.optimize && !mesh.indices.empty() && optimizable(mesh)) {
            conditionMesh(mesh, blended[i], options.measureOverdraw && i % overdrawStride == 0, ms, t);
        } else {
            stats.invalidMeshes += mesh.isTriangles() && !optimizable(mesh); // lines and points are not invalid
            const auto analyzeStart = Clock::now();
            if (optimizable(mesh)) {
                measureCacheAndFetch(mesh.indices, mesh.positions.size(), ms.before);
                ms.degenerateTriangles = degenerateTriangles(mesh.indices);
            } else {
                ms.before.vertices = mesh.positions.size();
                ms.before.triangles = mesh.triangleCount();
            }
            ms.after = ms.before;
            t.analyze += msSince(analyzeStart);
        }
        stats.blendedMeshes += ms.order == TriangleOrder::KeptBlended;
        stats.cacheOnlyMeshes += ms.order == TriangleOrder::CacheOnly;
        stats.keptInputMeshes += ms.order == TriangleOrder::KeptInput;
        stats.overdrawUnmeasuredMeshes += !ms.overdrawMeasured && !mesh.indices.empty();
        stats.unreferencedVertices += ms.unreferencedVertices;
        stats.degenerateTriangles += ms.degenerateTriangles;
        stats.before += ms.before;
        stats.after += ms.after;
        if (progress) progress(i + 1, scene.meshes.size());
    }

    stats.meshesOut = scene.meshes.size();
    for (const Mesh& m : scene.meshes) {
        stats.verticesOut += m.positions.size();
        stats.trianglesOut += m.triangleCount();
        stats.u16Meshes += m.positions.size() <= 65536;
    }
    stats.optimizeMs = t.optimize;
    stats.boundsMs = t.bounds;
    stats.analyzeMs = t.analyze;
    stats.overdrawMs = t.overdraw;
    stats.totalMs = msSince(start);
    return stats;
}

LodStats buildLods(Scene& scene, const LodOptions& options, const LodProgress& progress) {
    assert(options.ratio > 0.0f && options.ratio < 1.0f && options.minReduction > 0.0f && options.minReduction < 1.0f);
    const auto start = Clock::now();
    LodStats stats;
    const uint32_t levels = std::min(options.levels, geometry::kMaxLodLevels);
    const std::vector<bool> blended = blendedMeshes(scene);
    std::vector<uint32_t> scratch;
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        Mesh& mesh = scene.meshes[i];
        mesh.lods.clear();
        if (mesh.indices.empty() || !optimizable(mesh)) {
            ++stats.skippedMeshes;
            if (progress) progress(i + 1, scene.meshes.size());
            continue;
        }
        const size_t n = mesh.positions.size(), base = mesh.indices.size();
        const float scale = meshopt_simplifyScale(&mesh.positions[0].x, n, sizeof(glm::vec3));
        size_t previous = base;
        float previousError = 0.0f;
        double fraction = 1.0; // ratio^k by repeated multiplication: the same on every libm
        for (uint32_t k = 1; k <= levels; ++k) {
            fraction *= double(options.ratio);
            const size_t target = size_t(double(base) * fraction) / 3 * 3;
            scratch.resize(base); // the worst case is the input's size, not the target's (meshoptimizer.h)
            float relative = 0.0f;
            auto t = Clock::now();
            const size_t count = meshopt_simplify(scratch.data(), mesh.indices.data(), base, &mesh.positions[0].x, n,
                                                  sizeof(glm::vec3), target, options.maxError, 0, &relative);
            stats.simplifyMs += msSince(t);
            // What the level's error stands for: the measured distance between the surfaces (meshopt's quadric
            // estimate bounds neither it nor shading) and the normals' deviation as a length (lod_deviation.h).
            t = Clock::now();
            const LodDeviation dev = measureLodDeviation(
                mesh, std::vector<uint32_t>(scratch.begin(), scratch.begin() + long(count)), relative * scale);
            stats.measureMs += msSince(t);
            const float error = std::max({previousError, relative * scale, dev.distance, dev.shadingLength});
            // Strictly fewer triangles by construction: minReduction < 1 and the count is a multiple of 3.
            if (count == 0 || double(count) > double(options.minReduction) * double(previous) || count >= previous ||
                !std::isfinite(error)) {
                ++stats.shortChains;
                break;
            }
            MeshLod lod;
            lod.indices.resize(count);
            t = Clock::now();
            if (blended[i]) std::copy(scratch.begin(), scratch.begin() + long(count), lod.indices.begin());
            else meshopt_optimizeVertexCache(lod.indices.data(), scratch.data(), count, n);
            stats.optimizeMs += msSince(t);
            lod.error = error;
            if (stats.levels.size() <= k) stats.levels.resize(k + 1);
            LodLevelStats& ls = stats.levels[k];
            ++ls.meshes;
            ls.triangles += count / 3;
            ls.maxError = std::max(ls.maxError, error);
            ls.maxRelativeError = std::max(ls.maxRelativeError, relative);
            ls.maxDistance = std::max(ls.maxDistance, dev.distance);
            ls.maxNormalRadians = std::max(ls.maxNormalRadians, dev.normalRadians);
            mesh.lods.push_back(std::move(lod));
            previous = count;
            previousError = error;
        }
        stats.meshesWithLods += !mesh.lods.empty();
        if (progress) progress(i + 1, scene.meshes.size());
    }
    if (stats.levels.empty()) stats.levels.resize(1);
    for (const Mesh& mesh : scene.meshes) {
        if (mesh.indices.empty() || !optimizable(mesh)) continue;
        ++stats.levels[0].meshes;
        stats.levels[0].triangles += mesh.triangleCount();
        for (size_t k = 0; k < stats.levels.size(); ++k) {
            const size_t level = std::min(k, mesh.lods.size());
            stats.levels[k].drawnTriangles += level == 0 ? mesh.triangleCount() : mesh.lods[level - 1].indices.size() / 3;
        }
    }
    stats.totalMs = msSince(start);
    return stats;
}

#else
// Built without meshoptimizer (the Windows cross-build: Debian ships no meshoptimizer source): the scene is left as
// it is and every mesh counted as kept or skipped; callers ask geometryConditioningAvailable() first and refuse.
bool geometryConditioningAvailable() { return false; }

GeometryStats conditionGeometry(Scene& scene, const GeometryOptions&, const GeometryProgress&) {
    GeometryStats stats;
    stats.meshesIn = stats.meshesOut = scene.meshes.size();
    stats.keptInputMeshes = scene.meshes.size();
    return stats;
}

LodStats buildLods(Scene& scene, const LodOptions&, const LodProgress&) {
    LodStats stats;
    stats.skippedMeshes = scene.meshes.size();
    return stats;
}
#endif // BREACH_HAVE_MESHOPTIMIZER

} // namespace breach
