// Exact box-in-frustum test for the culling tests, independent of the sphere and box-plane tests that
// render/cull_reference.cpp (double) and glsl/cull_common.glsl (float) run: those are conservative (a box near a
// frustum edge or corner that meets no part of the frustum can pass every per-plane test), this is not.
//
// The object's box is the parallelepiped X = {c + M u : |u_j| <= 1}: c = world * centre(mesh.bounds), M = the
// linear part of world times diag(half extent). M may be non-uniform, mirrored, sheared or singular (a flat box,
// a segment, a point). The box meets the frustum F = {x : n_i . (x - eye) + d_i >= 0, i < planeCount} (5 planes
// with an infinite far plane, 6 with a finite one) iff the linear system in u
//     (M^T n_i) . u >= -(n_i . (c - eye) + d_i)   for every plane i,      -1 <= u_j <= 1
// is feasible.
//
// Method (boxIntersectsFrustum): vertex enumeration in u-space. The feasible set P is cut out of the cube
// [-1, 1]^3, so it is a bounded polyhedron that contains no line; if it is not empty it has a vertex, and every
// vertex is the unique solution of three linearly independent constraints taken as equalities (at most
// 6 + 6 = 12 constraints, so at most 220 triples). The test solves every such 3x3 system and accepts the box
// when one solution satisfies all constraints; finding none proves P empty. That is exact: it uses no bounding
// sphere, no world-space AABB and no per-plane shortcut, and it is the same for every M (a singular M only makes
// some triples singular, which are skipped; the cube constraints always leave enough independent triples; a
// plane whose u-normal M^T n_i is zero is the constant condition n_i . (c - eye) + d_i >= 0). Shortcuts that do
// not change the answer: a plane the whole box is outside of proves "outside"; a plane the whole box is inside of
// is dropped; the centre and the 8 corners are tried before the triples. All arithmetic is in double relative to
// the eye: c - eye is formed from world[3] - eye first, which is exact when the two are within a factor of two
// of each other, so boxes and cameras 10^7 units from the origin keep the precision of their inputs (~2e-9).
//
// Tolerance: a candidate point is accepted when every frustum constraint holds to within 1e-12 of the size of its
// terms (|c - eye| + |d_i| + sum_j |(M^T n_i)_j|) and every |u_j| <= 1 + 1e-12: boxes that miss the frustum by
// less than that relative amount count as touching it (double rounding here is ~1e-16 of the same terms).
// Acceptance is always checked on the point itself (never inferred from the solve), so rounding in an
// ill-conditioned solve cannot make a box "inside".
//
// boxFrustumSeparation is a second, independent method (separating axes), used only to check the first
// (test_cull_accuracy.cpp: known answers, and 4 * 10^5 random and hard pairs near the origin and 10^7 away).
#pragma once

#include "breach/render/view.h"

namespace breach::test {

// True when the box world * mesh.bounds has a point in v's frustum with every plane moved outward by grow world
// units (grow < 0 shrinks the frustum; 0 is the frustum itself). witness (optional) receives such a point,
// relative to v.eye.
bool boxIntersectsFrustum(const View& v, const Mesh& mesh, const glm::dmat4& world, double grow = 0.0,
                          glm::dvec3* witness = nullptr);

// Separating-axis test of the same box against the same (possibly unbounded) frustum: the largest gap between the
// two projections over the candidate axes (the frustum's plane normals, the box's face normals, and every box edge
// crossed with every frustum edge direction; a projection is unbounded where the frustum has a recession ray with
// a component along the axis). > 0: separated by that many world units along some axis; <= 0: no candidate axis
// separates them, i.e. they intersect (for convex polyhedra those axes are complete).
double boxFrustumSeparation(const View& v, const Mesh& mesh, const glm::dmat4& world);

} // namespace breach::test
