// The stored error of each LOD level (MeshLod::error, buildLods) against an independent measurement of how far the
// level's surface really is from level 0's, on real meshes: the two-sided distance between the surfaces sampled
// densely (area-weighted random points on every triangle, plus every vertex and edge midpoint), each sample's distance
// to the other surface exact (closest point on a triangle, in double, through a uniform grid). That is a lower bound
// of the Hausdorff distance that converges to it; MeshLod::error must not be below it beyond float rounding. Measured
// (2CylinderEngine's three largest meshes, one level each, and the synthetic sphere, torus, box and cylinder, 15
// levels): stored / measured from 1.000 (the sphere) up, but for the box's flat level 2, where both are the
// positions' rounding (1.8e-9 stored, 2.6e-9 found); lod_deviation.h's own distance (vertices and
// centroids only: "samples, not a bound"), printed beside it, is 0.67-1.0 of the dense one: the stored error holds
// only because buildLods stores the larger of it and the shading length (and meshopt's estimate).
#include "breach/assets/scene_source.h"
#include "breach/package/condition_geometry.h"
#include "breach/package/lod_deviation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <vector>

using namespace breach;

namespace {

using dvec3 = glm::dvec3;

// Ericson, Real-Time Collision Detection 5.1.5: the point of triangle abc nearest p.
dvec3 closestOnTriangle(const dvec3& p, const dvec3& a, const dvec3& b, const dvec3& c) {
    const dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
    const dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

// A triangle soup with a uniform grid over its triangles' boxes: the distance from a point to the surface.
class Surface {
public:
    Surface(const std::vector<glm::vec3>& positions, const std::vector<uint32_t>& indices, const dvec3& lo,
            const dvec3& hi, int cells)
        : lo_(lo), cells_(cells) {
        for (size_t t = 0; t + 2 < indices.size(); t += 3)
            tris_.push_back({dvec3(positions[indices[t]]), dvec3(positions[indices[t + 1]]), dvec3(positions[indices[t + 2]])});
        cell_ = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z}) / cells * (1.0 + 1e-9);
        grid_.resize(size_t(cells) * cells * cells);
        for (uint32_t t = 0; t < tris_.size(); ++t) {
            const auto& tr = tris_[t];
            const glm::ivec3 a = cellOf(glm::min(tr[0], glm::min(tr[1], tr[2]))),
                             b = cellOf(glm::max(tr[0], glm::max(tr[1], tr[2])));
            for (int z = a.z; z <= b.z; ++z)
                for (int y = a.y; y <= b.y; ++y)
                    for (int x = a.x; x <= b.x; ++x) grid_[index(x, y, z)].push_back(t);
        }
    }
    const std::vector<std::array<dvec3, 3>>& triangles() const { return tris_; }

    double distance(const dvec3& p) const {
        const glm::ivec3 c = cellOf(p);
        double best = INFINITY;
        for (int r = 0; r < cells_; ++r) {
            // Every cell of the shell at Chebyshev radius r; a triangle in no nearer shell is at least (r - 1) cells away.
            if (std::isfinite(best) && best < (r - 1) * cell_) break;
            for (int z = c.z - r; z <= c.z + r; ++z)
                for (int y = c.y - r; y <= c.y + r; ++y)
                    for (int x = c.x - r; x <= c.x + r; ++x) {
                        if (std::max({std::abs(x - c.x), std::abs(y - c.y), std::abs(z - c.z)}) != r) continue;
                        if (x < 0 || y < 0 || z < 0 || x >= cells_ || y >= cells_ || z >= cells_) continue;
                        for (uint32_t t : grid_[index(x, y, z)]) {
                            const auto& tr = tris_[t];
                            best = std::min(best, glm::length(p - closestOnTriangle(p, tr[0], tr[1], tr[2])));
                        }
                    }
        }
        return best;
    }

private:
    glm::ivec3 cellOf(const dvec3& p) const {
        const glm::ivec3 c((p - lo_) / cell_);
        return glm::clamp(c, glm::ivec3(0), glm::ivec3(cells_ - 1));
    }
    size_t index(int x, int y, int z) const { return (size_t(z) * cells_ + y) * cells_ + x; }
    dvec3 lo_;
    int cells_;
    double cell_ = 1.0;
    std::vector<std::array<dvec3, 3>> tris_;
    std::vector<std::vector<uint32_t>> grid_;
};

// The largest distance from `from`'s surface to `to`'s: every vertex and edge midpoint of `from`, and samples
// random points spread over its area.
double oneSided(const Surface& from, const Surface& to, size_t samples, std::mt19937_64& rng) {
    double area = 0.0, worst = 0.0;
    for (const auto& t : from.triangles()) area += 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (const auto& t : from.triangles()) {
        for (int k = 0; k < 3; ++k) {
            worst = std::max(worst, to.distance(t[k]));
            worst = std::max(worst, to.distance(0.5 * (t[k] + t[(k + 1) % 3])));
        }
        const double a = 0.5 * glm::length(glm::cross(t[1] - t[0], t[2] - t[0]));
        const double expected = area > 0 ? double(samples) * a / area : 0.0;
        size_t n = size_t(expected) + (u(rng) < expected - std::floor(expected) ? 1 : 0);
        for (size_t i = 0; i < n; ++i) {
            double r1 = u(rng), r2 = u(rng);
            if (r1 + r2 > 1) {
                r1 = 1 - r1;
                r2 = 1 - r2;
            }
            worst = std::max(worst, to.distance(t[0] + (t[1] - t[0]) * r1 + (t[2] - t[0]) * r2));
        }
    }
    return worst;
}

// The stored error may be below the dense measurement only by float rounding: a float's relative step of the error
// itself (kRelative: the stored error is a float, the measurement a double of the same sample, measured equal on the
// synthetic sphere) and of the mesh's extent (kAbsolute: on a flat face the distances are the positions' rounding,
// 1e-16 to 3e-9 of an extent of 2 on the synthetic box). The samples can only find less than the true distance, so
// this is "never below what was found", not a bound on the true Hausdorff distance.
constexpr double kRelative = 1e-6, kAbsolute = 1e-7;

} // namespace

TEST(LodError, StoredErrorIsNotBelowTheMeasuredDistanceOfRealMeshes) {
    if (!geometryConditioningAvailable()) GTEST_SKIP() << "no meshoptimizer in this build: no LOD chains to make";
    const std::string path = "/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    Scene scene;
    if (std::filesystem::exists(path)) {
        const ImportResult r = loadScene(path, scene);
        ASSERT_TRUE(r.ok) << r.error;
    } else {
        std::printf("%s is not on this machine (assimp-testmodels): the synthetic meshes only\n", path.c_str());
    }
    // The three meshes with the most triangles.
    std::vector<uint32_t> order(scene.meshes.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        return scene.meshes[a].indices.size() > scene.meshes[b].indices.size() ||
               (scene.meshes[a].indices.size() == scene.meshes[b].indices.size() && a < b);
    });
    order.resize(std::min<size_t>(order.size(), 3));
    Scene picked;
    for (uint32_t i : order) picked.meshes.push_back(scene.meshes[i]);
    // And the synthetic scenes' curved meshes, whose chains go deeper than the engine's (one level each there).
    Scene synthetic;
    const ImportResult sr = loadScene("synthetic:objects=4,meshes=4,seed=1", synthetic);
    ASSERT_TRUE(sr.ok) << sr.error;
    for (const Mesh& m : synthetic.meshes) picked.meshes.push_back(m);
    LodOptions o;
    o.levels = 4;
    buildLods(picked, o);
    std::mt19937_64 rng(12);
    size_t levels = 0;
    double worstRatio = INFINITY;
    for (const Mesh& m : picked.meshes) {
        SCOPED_TRACE(m.name);
        const dvec3 lo(m.bounds.min), hi(m.bounds.max);
        const Surface full(m.positions, m.indices, lo, hi, 24);
        for (size_t k = 0; k < m.lods.size(); ++k) {
            SCOPED_TRACE("level " + std::to_string(k + 1));
            const Surface level(m.positions, m.lods[k].indices, lo, hi, 24);
            const double there = oneSided(full, level, 20000, rng), back = oneSided(level, full, 20000, rng);
            const double measured = std::max(there, back);
            const LodDeviation own = measureLodDeviation(m, m.lods[k].indices);
            std::printf("%s: level %zu (%zu of %zu triangles): stored %.5g, dense two-sided distance %.5g (level 0 -> "
                        "level %.5g, back %.5g), lod_deviation's own samples %.5g; stored / measured %.3f\n",
                        m.name.c_str(), k + 1, m.lods[k].indices.size() / 3, m.indices.size() / 3,
                        double(m.lods[k].error), measured, there, back, double(own.distance),
                        measured > 0 ? double(m.lods[k].error) / measured : INFINITY);
            const double extent = double(glm::length(m.bounds.extent()));
            EXPECT_GE(double(m.lods[k].error), measured * (1.0 - kRelative) - kAbsolute * extent)
                << "the stored error understates the level's real distance from level 0";
            if (measured > 0) worstRatio = std::min(worstRatio, double(m.lods[k].error) / measured);
            ++levels;
        }
    }
    std::printf("%zu levels of %zu meshes; the smallest stored / measured: %.3f\n", levels, picked.meshes.size(),
                worstRatio);
    EXPECT_GE(levels, 6u) << "too few levels to say anything"; // 12 from the synthetic meshes alone
}
