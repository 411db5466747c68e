// Measured LOD deviation (lod_deviation.h): nearest points through a uniform grid of triangles, in double.
#include "breach/package/lod_deviation.h"

#include <algorithm>
#include <cmath>

namespace breach {

namespace {

struct Nearest {
    glm::dvec3 point{0.0};
    double b0 = 1, b1 = 0, b2 = 0; // barycentric weights of the triangle's corners
};

// Ericson, Real-Time Collision Detection 5.1.5, with the barycentric weights of the point it returns.
Nearest closestOnTriangle(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    const glm::dvec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
    if (d1 <= 0 && d2 <= 0) return {a, 1, 0, 0};
    const glm::dvec3 bp = p - b;
    const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
    if (d3 >= 0 && d4 <= d3) return {b, 0, 1, 0};
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) {
        const double v = d1 / (d1 - d3);
        return {a + v * ab, 1 - v, v, 0};
    }
    const glm::dvec3 cp = p - c;
    const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
    if (d6 >= 0 && d5 <= d6) return {c, 0, 0, 1};
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) {
        const double w = d2 / (d2 - d6);
        return {a + w * ac, 1 - w, 0, w};
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return {b + w * (c - b), 0, 1 - w, w};
    }
    const double sum = va + vb + vc;
    if (!(sum > 0)) { // degenerate (zero area): the nearest corner
        const double da = glm::length(p - a), db = glm::length(p - b), dc = glm::length(p - c);
        if (da <= db && da <= dc) return {a, 1, 0, 0};
        return db <= dc ? Nearest{b, 0, 1, 0} : Nearest{c, 0, 0, 1};
    }
    const double v = vb / sum, w = vc / sum;
    return {a + ab * v + ac * w, 1 - v - w, v, w};
}

class Surface {
public:
    Surface(const Mesh& mesh, const std::vector<uint32_t>& indices) : mesh_(mesh), indices_(indices) {
        const size_t tris = indices.size() / 3;
        lo_ = glm::dvec3(INFINITY);
        glm::dvec3 hi(-INFINITY);
        for (uint32_t i : indices) {
            lo_ = glm::min(lo_, glm::dvec3(mesh.positions[i]));
            hi = glm::max(hi, glm::dvec3(mesh.positions[i]));
        }
        const glm::dvec3 extent = glm::max(hi - lo_, glm::dvec3(1e-30));
        const double largest = std::max(extent.x, std::max(extent.y, extent.z));
        // Cells about twice a typical triangle's size (from the surface area), so a query looks at a few triangles
        // whether the mesh is a volume, a sheet or a strip; at most 128 a side.
        double area = 0;
        for (uint32_t t = 0; t < tris; ++t)
            area += 0.5 * glm::length(glm::cross(pos(t, 1) - pos(t, 0), pos(t, 2) - pos(t, 0)));
        cell_ = std::max({2.0 * std::sqrt(area / double(std::max<size_t>(tris, 1))), largest / 128.0, 1e-30});
        for (int a = 0; a < 3; ++a) dims_[a] = std::clamp(int(std::ceil(extent[a] / cell_)), 1, 128);
        cells_.assign(size_t(dims_[0]) * dims_[1] * dims_[2], {});
        for (uint32_t t = 0; t < tris; ++t) {
            glm::dvec3 tlo(INFINITY), thi(-INFINITY);
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3 q(mesh.positions[indices[3 * t + k]]);
                tlo = glm::min(tlo, q);
                thi = glm::max(thi, q);
            }
            boxes_.push_back({tlo, thi});
            const glm::ivec3 c0 = cellOf(tlo), c1 = cellOf(thi);
            const uint64_t span = uint64_t(c1.x - c0.x + 1) * uint64_t(c1.y - c0.y + 1) * uint64_t(c1.z - c0.z + 1);
            if (span > 4096) { // a huge triangle: looked at by every query, not stored in thousands of cells
                big_.push_back(t);
                continue;
            }
            for (int z = c0.z; z <= c1.z; ++z)
                for (int y = c0.y; y <= c1.y; ++y)
                    for (int x = c0.x; x <= c1.x; ++x) cells_[index(x, y, z)].push_back(t);
        }
        stamp_.assign(tris, 0);
    }

    // The interpolated normal at corner weights (b0, b1, b2) of triangle t (unit; +Z where the mesh has no normals).
    glm::dvec3 normalAt(uint32_t t, double b0, double b1, double b2) const {
        if (mesh_.normals.size() != mesh_.positions.size()) return glm::dvec3(0, 0, 1);
        const glm::dvec3 n = b0 * glm::dvec3(mesh_.normals[indices_[3 * t]]) +
                             b1 * glm::dvec3(mesh_.normals[indices_[3 * t + 1]]) +
                             b2 * glm::dvec3(mesh_.normals[indices_[3 * t + 2]]);
        const double len = glm::length(n);
        return len > 0 ? n / len : glm::dvec3(0, 0, 1);
    }

    // The distance from p to the surface, and the smallest angle between normal and the surface's normal at the
    // nearest points within tie of the nearest one.
    double cell() const { return cell_; }

    // Distance from p to the surface; the smallest angle between normal and the surface's normals at the points
    // within tie of the nearest one; and that angle times the longest edge of the triangle it was found on.
    void nearest(const glm::dvec3& p, const glm::dvec3& normal, double tie, double& distance, double& angle,
                 double& shading) {
        ++query_;
        found_.clear();
        double best = INFINITY;
        auto test = [&](uint32_t t) {
            if (stamp_[t] == query_) return;
            stamp_[t] = query_;
            // The box's distance bounds the triangle's from below: most candidates end here.
            const glm::dvec3 gap = glm::max(glm::max(boxes_[t].lo - p, p - boxes_[t].hi), glm::dvec3(0.0));
            if (glm::dot(gap, gap) > (best + tie) * (best + tie)) return;
            const Nearest q = closestOnTriangle(p, pos(t, 0), pos(t, 1), pos(t, 2));
            const double d = glm::length(p - q.point);
            if (d > best + tie) return;
            best = std::min(best, d);
            found_.push_back({d, t, q});
        };
        for (uint32_t t : big_) test(t);
        const glm::ivec3 c = cellOf(p);
        const int maxRing = std::max(dims_[0], std::max(dims_[1], dims_[2]));
        for (int r = 0; r <= maxRing; ++r) {
            // Every point of rings beyond r is at least r cells from p's cell.
            if (double(r - 1) * cell_ > best + tie) break;
            for (int z = c.z - r; z <= c.z + r; ++z) {
                if (z < 0 || z >= dims_[2]) continue;
                for (int y = c.y - r; y <= c.y + r; ++y) {
                    if (y < 0 || y >= dims_[1]) continue;
                    const bool shell = std::abs(z - c.z) == r || std::abs(y - c.y) == r;
                    for (int x = c.x - r; x <= c.x + r; x += (shell || r == 0) ? 1 : 2 * r) {
                        if (x < 0 || x >= dims_[0]) continue;
                        for (uint32_t t : cells_[index(x, y, z)]) test(t);
                    }
                }
            }
        }
        distance = best;
        angle = M_PI;
        shading = 0;
        for (const Found& f : found_) {
            if (f.distance > best + tie) continue;
            const glm::dvec3 n = normalAt(f.triangle, f.at.b0, f.at.b1, f.at.b2);
            const double a = std::acos(std::clamp(glm::dot(n, normal), -1.0, 1.0));
            if (a < angle) {
                angle = a;
                shading = a * longestEdge(f.triangle);
            }
        }
    }

    double longestEdge(uint32_t t) const {
        const glm::dvec3 a = pos(t, 0), b = pos(t, 1), c = pos(t, 2);
        return std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    }

private:
    struct Found {
        double distance;
        uint32_t triangle;
        Nearest at;
    };
    glm::dvec3 pos(uint32_t t, int k) const { return glm::dvec3(mesh_.positions[indices_[3 * t + uint32_t(k)]]); }
    glm::ivec3 cellOf(const glm::dvec3& p) const {
        glm::ivec3 c;
        for (int a = 0; a < 3; ++a) c[a] = std::clamp(int(std::floor((p[a] - lo_[a]) / cell_)), 0, dims_[a] - 1);
        return c;
    }
    size_t index(int x, int y, int z) const { return (size_t(z) * size_t(dims_[1]) + size_t(y)) * size_t(dims_[0]) + size_t(x); }

    const Mesh& mesh_;
    const std::vector<uint32_t>& indices_;
    glm::dvec3 lo_{0.0};
    double cell_ = 1;
    int dims_[3] = {1, 1, 1};
    std::vector<std::vector<uint32_t>> cells_;
    std::vector<uint32_t> big_;
    struct Box {
        glm::dvec3 lo, hi;
    };
    std::vector<Box> boxes_;
    std::vector<uint64_t> stamp_;
    uint64_t query_ = 0;
    std::vector<Found> found_;
};

} // namespace

LodDeviation measureLodDeviation(const Mesh& mesh, const std::vector<uint32_t>& level, float sameSurface) {
    LodDeviation out;
    if (mesh.indices.size() < 3 || level.size() < 3) return out;
    const bool normals = mesh.normals.size() == mesh.positions.size();
    Surface full(mesh, mesh.indices), coarse(mesh, level);
    double lo = INFINITY, hi = -INFINITY;
    for (const glm::vec3& p : mesh.positions) lo = std::min(lo, double(std::min(p.x, std::min(p.y, p.z)))),
                                              hi = std::max(hi, double(std::max(p.x, std::max(p.y, p.z))));
    const double hair = 1e-6 * std::max(hi - lo, 1e-30);
    double distance = 0, angle = 0, shading = 0;
    // extraLength: the longest edge of the sample's own triangle (a level triangle's samples), which spreads the
    // normals it interpolates over its whole area.
    auto sample = [&](Surface& to, const glm::dvec3& p, const glm::dvec3& n, double ownEdge) {
        double d = 0, a = 0, sh = 0;
        // Points within sameSurface (at most a grid cell, which keeps the search local) of the nearest are the same
        // place for the normal match.
        to.nearest(p, n, std::max(hair, std::min(double(sameSurface), to.cell())), d, a, sh);
        distance = std::max(distance, d);
        if (normals) {
            angle = std::max(angle, a);
            shading = std::max(shading, std::max(sh, a * ownEdge));
        }
    };
    // Level 0's vertices the level no longer uses (the ones it keeps lie on both surfaces).
    std::vector<uint8_t> kept(mesh.positions.size(), 0), used(mesh.positions.size(), 0);
    for (uint32_t i : level) kept[i] = 1;
    for (uint32_t i : mesh.indices) used[i] = 1;
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        if (!used[i] || kept[i]) continue;
        const glm::dvec3 n = normals ? glm::normalize(glm::dvec3(mesh.normals[i])) : glm::dvec3(0, 0, 1);
        sample(coarse, glm::dvec3(mesh.positions[i]), n, 0.0);
    }
    // The level's triangles, at their centroids, against level 0 (their corners are level 0's vertices; the
    // centroid is where a large triangle strays furthest from what it replaced, short of its edges, which the
    // neighbouring triangles' centroids and the dropped vertices above cover).
    for (uint32_t t = 0; t < level.size() / 3; ++t) {
        const uint32_t a = level[3 * t], b = level[3 * t + 1], c = level[3 * t + 2];
        const glm::dvec3 centroid = (glm::dvec3(mesh.positions[a]) + glm::dvec3(mesh.positions[b]) + glm::dvec3(mesh.positions[c])) / 3.0;
        sample(full, centroid, coarse.normalAt(t, 1.0 / 3, 1.0 / 3, 1.0 / 3), coarse.longestEdge(t));
    }
    out.distance = float(distance);
    out.normalRadians = float(angle);
    out.shadingLength = float(shading);
    return out;
}

} // namespace breach
