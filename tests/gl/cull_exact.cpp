// Exact box-in-frustum tests (see cull_exact.h): vertex enumeration in the box's u-space, and separating axes.
#include "cull_exact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace breach::test {

namespace {

// The box relative to the eye: centre c and half-edge vectors m[j] (columns of M).
struct Box {
    glm::dvec3 c{0.0};
    glm::dvec3 m[3];
};

Box eyeRelativeBox(const View& v, const Mesh& mesh, const glm::dmat4& world) {
    glm::dmat3 lin(world);
    glm::dvec3 lo(mesh.bounds.min), hi(mesh.bounds.max);
    glm::dvec3 centre = 0.5 * (lo + hi), half = 0.5 * (hi - lo);
    Box b;
    // world[3] - eye first: both may be ~1e7, their difference is exact to ~1e-9.
    b.c = lin * centre + (glm::dvec3(world[3]) - v.eye);
    for (int j = 0; j < 3; ++j) b.m[j] = lin[j] * half[j];
    return b;
}

constexpr double kRel = 1e-12;

// Frustum constraint in u-space: dot(a, u) + s >= -tol.
struct Constraint {
    glm::dvec3 a;
    double s, tol;
};

double l1(const glm::dvec3& a) { return std::abs(a.x) + std::abs(a.y) + std::abs(a.z); }

} // namespace

bool boxIntersectsFrustum(const View& v, const Mesh& mesh, const glm::dmat4& world, double grow,
                          glm::dvec3* witness) {
    const Box b = eyeRelativeBox(v, mesh, world);
    const double cLen = glm::length(b.c);
    Constraint cons[6];
    int count = 0;
    for (int i = 0; i < v.planeCount; ++i) {
        const Plane& p = v.planes[size_t(i)];
        glm::dvec3 a(glm::dot(p.n, b.m[0]), glm::dot(p.n, b.m[1]), glm::dot(p.n, b.m[2]));
        double nc = glm::dot(p.n, b.c);
        double s = nc + p.d + grow, r = l1(a);
        double tol = kRel * (cLen + std::abs(p.d) + std::abs(grow) + r);
        if (s + r < -tol) return false; // the whole box is outside this plane
        if (s - r >= 0.0) continue;     // the whole box is inside this plane: drop it
        cons[count++] = Constraint{a, s, tol};
    }
    auto accept = [&](const glm::dvec3& u) {
        for (int j = 0; j < 3; ++j)
            if (!(std::abs(u[j]) <= 1.0 + kRel)) return false; // also rejects NaN
        for (int k = 0; k < count; ++k)
            if (!(glm::dot(cons[k].a, u) + cons[k].s >= -cons[k].tol)) return false;
        if (witness) *witness = b.c + b.m[0] * u.x + b.m[1] * u.y + b.m[2] * u.z;
        return true;
    };
    if (accept(glm::dvec3(0.0))) return true;
    for (int k = 0; k < 8; ++k)
        if (accept(glm::dvec3((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0))) return true;

    // Every vertex of P: rows 0..count-1 are the frustum constraints as equalities (a . u = -s), rows count..
    // count+5 the cube faces (u_j = +-1). Triples of cube faces only are the corners, tried above.
    glm::dvec3 row[12];
    double rhs[12];
    for (int k = 0; k < count; ++k) {
        row[k] = cons[k].a;
        rhs[k] = -cons[k].s;
    }
    for (int j = 0; j < 6; ++j) {
        row[count + j] = glm::dvec3(0.0);
        row[count + j][j / 2] = 1.0;
        rhs[count + j] = (j & 1) ? 1.0 : -1.0;
    }
    const int rows = count + 6;
    for (int i = 0; i < count; ++i)
        for (int j = i + 1; j < rows; ++j)
            for (int k = j + 1; k < rows; ++k) {
                const glm::dvec3 &r0 = row[i], &r1 = row[j], &r2 = row[k];
                glm::dvec3 c12 = glm::cross(r1, r2), c20 = glm::cross(r2, r0), c01 = glm::cross(r0, r1);
                double det = glm::dot(r0, c12);
                if (det == 0.0 || !std::isfinite(det)) continue; // dependent constraints: no vertex here
                auto solve = [&](double b0, double b1, double b2) { return (b0 * c12 + b1 * c20 + b2 * c01) / det; };
                glm::dvec3 u = solve(rhs[i], rhs[j], rhs[k]);
                // One step of iterative refinement (Cramer's rule alone is not backward stable).
                u += solve(rhs[i] - glm::dot(r0, u), rhs[j] - glm::dot(r1, u), rhs[k] - glm::dot(r2, u));
                if (accept(u)) return true;
            }
    return false;
}

double boxFrustumSeparation(const View& v, const Mesh& mesh, const glm::dmat4& world) {
    const Box b = eyeRelativeBox(v, mesh, world);
    const int n = v.planeCount;
    const std::array<Plane, 6>& pl = v.planes;
    auto insideAll = [&](const glm::dvec3& p) {
        for (int k = 0; k < n; ++k)
            if (glm::dot(pl[size_t(k)].n, p) + pl[size_t(k)].d < -1e-9 * (glm::length(p) + std::abs(pl[size_t(k)].d)))
                return false;
        return true;
    };
    // The frustum as a polyhedron: its vertices (feasible intersections of three planes), its recession rays
    // (directions r with n_k . r >= 0 for every plane; the extreme ones lie on two planes, so they are among the
    // +-(n_i x n_j)) and every edge direction (among the n_i x n_j).
    std::vector<glm::dvec3> verts, rays, edges;
    for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
            glm::dvec3 e = glm::cross(pl[size_t(i)].n, pl[size_t(j)].n);
            double len = glm::length(e);
            if (len < 1e-12) continue;
            e /= len;
            edges.push_back(e);
            for (double sign : {1.0, -1.0}) {
                bool ray = true;
                for (int k = 0; k < n; ++k) ray = ray && glm::dot(pl[size_t(k)].n, sign * e) >= -1e-12;
                if (ray) rays.push_back(sign * e);
            }
            for (int k = j + 1; k < n; ++k) {
                const glm::dvec3 &a = pl[size_t(i)].n, &bb = pl[size_t(j)].n, &c = pl[size_t(k)].n;
                double det = glm::dot(a, glm::cross(bb, c));
                if (std::abs(det) < 1e-12) continue;
                glm::dvec3 p = (-pl[size_t(i)].d * glm::cross(bb, c) - pl[size_t(j)].d * glm::cross(c, a) -
                                pl[size_t(k)].d * glm::cross(a, bb)) /
                               det;
                if (insideAll(p)) verts.push_back(p);
            }
        }
    if (verts.empty()) return std::numeric_limits<double>::infinity(); // an empty frustum

    std::vector<glm::dvec3> axes;
    for (int i = 0; i < n; ++i) axes.push_back(pl[size_t(i)].n);
    for (int j = 0; j < 3; ++j) {
        axes.push_back(glm::cross(b.m[j], b.m[(j + 1) % 3])); // box face normals
        for (const glm::dvec3& e : edges) axes.push_back(glm::cross(b.m[j], e));
    }
    const double inf = std::numeric_limits<double>::infinity();
    double best = -inf;
    for (glm::dvec3 a : axes) {
        double len = glm::length(a);
        if (!(len > 1e-300)) continue;
        a /= len;
        double ac = glm::dot(a, b.c), r = std::abs(glm::dot(a, b.m[0])) + std::abs(glm::dot(a, b.m[1])) +
                                          std::abs(glm::dot(a, b.m[2]));
        double lo = inf, hi = -inf;
        for (const glm::dvec3& p : verts) {
            lo = std::min(lo, glm::dot(a, p));
            hi = std::max(hi, glm::dot(a, p));
        }
        for (const glm::dvec3& ray : rays) {
            double t = glm::dot(a, ray);
            if (t > 1e-12) hi = inf;
            if (t < -1e-12) lo = -inf;
        }
        best = std::max(best, std::max(lo - (ac + r), (ac - r) - hi));
    }
    return best;
}

} // namespace breach::test
