// The light grid's double-precision reference: per-pixel surface points for the exact answer, the tile-volume test
// for the method's own answer. Written from the description in light_grid_reference.h, not from the shader.
#include "light_grid_reference.h"

#include "shared/constants.h"

#include <algorithm>
#include <cmath>

namespace breach::test {

namespace {

struct TileVolume {
    glm::dvec4 planes[6]; // inside: dot(xyz, p) + w >= 0; |xyz| = 1, or (0, 0, 0, 1) where the plane is degenerate
    bool hasBox = false;
    glm::dvec3 boxMin{0.0}, boxMax{0.0}; // view space
    double planeW = 0.0, boxSize = 0.0; // largest |w| and box corner distance, for the margins
};

glm::dvec4 row(const glm::dmat4& m, int r) { return {m[0][r], m[1][r], m[2][r], m[3][r]}; }

glm::dvec4 normalised(const glm::dvec4& p) {
    const double len = glm::length(glm::dvec3(p));
    return len > 1e-300 ? p / len : glm::dvec4(0.0, 0.0, 0.0, 1.0);
}

// Distance from c to the box, squared (0 inside).
double boxDistance2(const glm::dvec3& c, const glm::dvec3& mn, const glm::dvec3& mx) {
    const glm::dvec3 q = glm::clamp(c, mn, mx) - c;
    return glm::dot(q, q);
}

bool accepts(const TileVolume& t, const glm::dmat3& viewFromWorld, const glm::dvec3& c, double r) {
    for (const glm::dvec4& p : t.planes)
        if (glm::dot(glm::dvec3(p), c) + p.w < -r) return false;
    return !t.hasBox || boxDistance2(viewFromWorld * c, t.boxMin, t.boxMax) <= r * r;
}

} // namespace

LightGridReference computeLightGridReference(const View& view, const glm::dvec3& anchor,
                                             const std::vector<float>& depth,
                                             const std::vector<gpu::LightRecord>& lights, bool nearToFar) {
    const uint32_t W = view.width, H = view.height, T = gpu::kLightTileSize;
    LightGridReference out;
    out.tilesX = (W + T - 1) / T;
    out.tilesY = (H + T - 1) / T;
    const size_t tiles = size_t(out.tilesX) * out.tilesY;
    out.hasGeometry.assign(tiles, 0);
    out.touching.assign(tiles, {});
    out.accepted.assign(tiles, {});
    out.borderline.assign(tiles, {});

    // The matrix the depth was rasterised with (the float viewProj, taken exactly into double): the surface points
    // and the tile planes both come from it; the box from the double inverse projection and rotation.
    const glm::dmat4 viewProj(view.viewProj);
    const glm::dmat4 clipToWorld = glm::inverse(viewProj);
    const glm::dmat4 viewFromClip = glm::inverse(view.projection);
    const glm::dmat3 viewFromWorld(view.rotation);
    const glm::dvec3 eyeFromAnchor = view.eye - anchor;
    std::vector<glm::dvec3> centres(lights.size());
    std::vector<double> ranges(lights.size());
    for (size_t i = 0; i < lights.size(); ++i) {
        centres[i] = glm::dvec3(glm::vec3(lights[i].positionRange)) - eyeFromAnchor;
        ranges[i] = double(lights[i].positionRange.w);
    }

    std::vector<glm::dvec3> points;
    for (uint32_t ty = 0; ty < out.tilesY; ++ty)
        for (uint32_t tx = 0; tx < out.tilesX; ++tx) {
            const size_t t = size_t(ty) * out.tilesX + tx;
            const uint32_t x0 = tx * T, x1 = std::min(x0 + T, W), y0 = ty * T, y1 = std::min(y0 + T, H);
            // Surface points of the tile's pixels, and its depth bounds.
            points.clear();
            double dNear = 0.0, dFar = 1.0, dFarAll = 1.0;
            glm::dvec3 pmin(1e300), pmax(-1e300);
            for (uint32_t y = y0; y < y1; ++y)
                for (uint32_t x = x0; x < x1; ++x) {
                    const double d = double(depth[size_t(y) * W + x]);
                    dFarAll = std::min(dFarAll, d > 0.0 ? d : 0.0);
                    if (!(d > 0.0)) continue;
                    dNear = std::max(dNear, d);
                    dFar = std::min(dFar, d);
                    const glm::dvec4 ndc(2.0 * (x + 0.5) / W - 1.0, 2.0 * (y + 0.5) / H - 1.0, d, 1.0);
                    const glm::dvec4 h = clipToWorld * ndc;
                    const glm::dvec3 p = glm::dvec3(h) / h.w;
                    points.push_back(p);
                    pmin = glm::min(pmin, p);
                    pmax = glm::max(pmax, p);
                }
            out.hasGeometry[t] = !points.empty();
            for (size_t i = 0; i < lights.size(); ++i) {
                const double r = ranges[i];
                if (points.empty() || boxDistance2(centres[i], pmin, pmax) > r * r) continue;
                for (const glm::dvec3& p : points) {
                    const glm::dvec3 v = p - centres[i];
                    if (glm::dot(v, v) <= r * r) {
                        out.touching[t].push_back(uint32_t(i));
                        break;
                    }
                }
            }

            // The tile's volume.
            if (!nearToFar && points.empty()) continue;
            if (nearToFar) {
                dNear = 1.0;
                dFar = dFarAll;
            }
            const double lx = 2.0 * x0 / W - 1.0, hx = 2.0 * x1 / W - 1.0, ly = 2.0 * y0 / H - 1.0,
                         hy = 2.0 * y1 / H - 1.0;
            const glm::dvec4 r0 = row(viewProj, 0), r1 = row(viewProj, 1), r2 = row(viewProj, 2),
                             r3 = row(viewProj, 3);
            TileVolume v;
            const glm::dvec4 raw[6] = {r0 - lx * r3, hx * r3 - r0, r1 - ly * r3,
                                       hy * r3 - r1, dNear * r3 - r2, r2 - dFar * r3};
            for (int k = 0; k < 6; ++k) {
                v.planes[k] = normalised(raw[k]);
                v.planeW = std::max(v.planeW, std::abs(v.planes[k].w));
            }
            v.hasBox = true;
            v.boxMin = glm::dvec3(1e300);
            v.boxMax = glm::dvec3(-1e300);
            for (int k = 0; k < 8 && v.hasBox; ++k) {
                const glm::dvec4 h = viewFromClip * glm::dvec4((k & 1) ? hx : lx, (k & 2) ? hy : ly,
                                                               (k & 4) ? dNear : dFar, 1.0);
                if (std::abs(h.w) < 1e-300) {
                    v.hasBox = false; // a corner at infinity (background with an infinite far plane)
                    break;
                }
                const glm::dvec3 c = glm::dvec3(h) / h.w;
                v.boxMin = glm::min(v.boxMin, c);
                v.boxMax = glm::max(v.boxMax, c);
                v.boxSize = std::max(v.boxSize, glm::length(c));
            }
            for (size_t i = 0; i < lights.size(); ++i) {
                const glm::dvec3& c = centres[i];
                const double r = ranges[i];
                if (accepts(v, viewFromWorld, c, r)) {
                    out.accepted[t].push_back(uint32_t(i));
                    continue;
                }
                // Four times the shader's margin: 1e-5 of the radius, of |c| + |eye - anchor|, and of the larger of
                // the planes' offsets and the box's corners.
                const double size = glm::length(c) + glm::length(eyeFromAnchor);
                const double grow = 4.0 * 1e-5 * (r + size + std::max(v.planeW, v.boxSize));
                if (accepts(v, viewFromWorld, c, r + grow)) out.borderline[t].push_back(uint32_t(i));
            }
        }
    return out;
}

} // namespace breach::test
