// Shadow planning: light cameras, cascade fitting and snapping, the atlas's buddy allocator and the per-frame plan.
// No GL: the renderers turn the plan into depth passes (one ViewGpu per ShadowView, the tile as viewport).
#include "breach/render/shadow_plan.h"

#include "shared/constants.h"

#include "breach/resources/light_table.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace breach {

namespace {

uint32_t pow2Floor(uint64_t v) {
    if (v == 0) return 0;
    uint64_t p = 1;
    while (p * 2 <= v && p < (1ull << 31)) p *= 2;
    return uint32_t(p);
}

uint32_t pow2Ceil(uint64_t v) {
    uint64_t p = 1;
    while (p < v && p < (1ull << 31)) p *= 2;
    return uint32_t(p);
}

uint32_t log2Exact(uint32_t v) {
    uint32_t l = 0;
    while ((1u << l) < v) ++l;
    return l;
}

// Morton offset (x in the even bits, y in the odd bits) -> texel corner.
void mortonDecode(uint64_t m, uint32_t& x, uint32_t& y) {
    x = y = 0;
    for (uint32_t b = 0; b < 32; ++b) {
        x |= uint32_t((m >> (2 * b)) & 1u) << b;
        y |= uint32_t((m >> (2 * b + 1)) & 1u) << b;
    }
}

bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

glm::dvec3 stableUp(const glm::dvec3& unitDirection) {
    return std::abs(unitDirection.y) > 0.99 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(0.0, 1.0, 0.0);
}

} // namespace

// --- atlas -----------------------------------------------------------------------------------------------------

ShadowAtlasAllocator::ShadowAtlasAllocator(uint32_t atlasSize) {
    size_ = std::max<uint32_t>(1, pow2Floor(atlasSize));
    levels_ = log2Exact(size_) + 1;
    free_.assign(levels_, {});
    free_[0].insert(0);
}

std::optional<AtlasRect> ShadowAtlasAllocator::allocate(uint32_t size) {
    if (size == 0 || size > size_ || (size & (size - 1)) != 0) return std::nullopt;
    const uint32_t level = log2Exact(size_ / size);
    int j = int(level);
    while (j >= 0 && free_[size_t(j)].empty()) --j;
    if (j < 0) return std::nullopt;
    uint64_t offset = *free_[size_t(j)].begin();
    free_[size_t(j)].erase(free_[size_t(j)].begin());
    while (uint32_t(j) < level) {
        ++j;
        const uint64_t side = size_ >> uint32_t(j), area = side * side;
        for (uint64_t q = 1; q < 4; ++q) free_[size_t(j)].insert(offset + q * area);
    }
    used_ += uint64_t(size) * size;
    AtlasRect r;
    mortonDecode(offset, r.x, r.y);
    r.size = size;
    return r;
}

std::vector<TileAllocation> allocateShadowTiles(const std::vector<TileRequest>& requests, uint32_t atlasSize,
                                                uint32_t minTile, uint32_t maxViews) {
    const uint32_t atlas = std::max<uint32_t>(1, pow2Floor(atlasSize));
    minTile = std::min(atlas, std::max<uint32_t>(1, pow2Floor(minTile)));
    const size_t n = requests.size();
    std::vector<TileAllocation> out(n);
    std::vector<uint32_t> size(n), floorSize(n), wanted(n);
    std::vector<bool> kept(n, false);

    // Sizes: powers of two in [minTile, atlas], never above a more important request's.
    uint32_t prev = atlas;
    for (size_t i = 0; i < n; ++i) {
        uint32_t s = std::clamp(pow2Floor(std::max<uint32_t>(1, requests[i].size)), minTile, atlas);
        s = std::min(s, prev);
        prev = s;
        size[i] = wanted[i] = s;
        floorSize[i] = std::min(s, std::max(minTile, pow2Floor(std::max<uint32_t>(1, requests[i].minSize))));
    }

    // The view budget: the first light that does not fit it and every less important one go.
    uint64_t views = 0;
    bool overBudget = false;
    for (size_t i = 0; i < n; ++i) {
        if (!overBudget && views + requests[i].views <= maxViews) {
            views += requests[i].views;
            kept[i] = true;
        } else {
            overBudget = true;
            out[i].outcome = TileOutcome::DroppedBudget;
        }
    }

    // The area: halve the least important light that can shrink (keeping sizes in importance order), else drop
    // the least important light. Power-of-two squares whose total area fits a power-of-two square always pack
    // into it in decreasing size order, so the area alone decides.
    const uint64_t atlasArea = uint64_t(atlas) * atlas;
    auto area = [&](size_t i) { return uint64_t(requests[i].views) * size[i] * size[i]; };
    uint64_t total = 0;
    for (size_t i = 0; i < n; ++i)
        if (kept[i]) total += area(i);
    while (total > atlasArea) {
        size_t shrink = n;
        uint32_t after = 0; // size of the next kept (less important) request, 0 if none
        for (size_t k = n; k-- > 0;) {
            if (!kept[k]) continue;
            if (size[k] > floorSize[k] && size[k] / 2 >= after) {
                shrink = k;
                break;
            }
            after = size[k];
        }
        if (shrink < n) {
            total -= area(shrink);
            size[shrink] /= 2;
            total += area(shrink);
            continue;
        }
        size_t last = n;
        for (size_t k = n; k-- > 0;)
            if (kept[k]) {
                last = k;
                break;
            }
        if (last == n) break; // nothing left (cannot happen while total > 0)
        total -= area(last);
        kept[last] = false;
        out[last].outcome = TileOutcome::DroppedAtlas;
    }

    // Pack: largest tiles first, ties in importance order, then view order.
    struct Tile {
        uint32_t size;
        size_t request;
        uint32_t view;
    };
    std::vector<Tile> tiles;
    for (size_t i = 0; i < n; ++i) {
        if (!kept[i]) continue;
        out[i].size = size[i];
        out[i].outcome = size[i] < wanted[i] ? TileOutcome::Shrunk : TileOutcome::Allocated;
        out[i].rects.resize(requests[i].views);
        for (uint32_t v = 0; v < requests[i].views; ++v) tiles.push_back({size[i], i, v});
    }
    std::stable_sort(tiles.begin(), tiles.end(), [](const Tile& a, const Tile& b) { return a.size > b.size; });
    ShadowAtlasAllocator alloc(atlas);
    for (const Tile& t : tiles) {
        std::optional<AtlasRect> r = alloc.allocate(t.size);
        if (!r) { // unreachable by the packing argument above; kept so that a failure is never silent
            out[t.request].outcome = TileOutcome::DroppedAtlas;
            continue;
        }
        out[t.request].rects[t.view] = *r;
    }
    for (TileAllocation& a : out)
        if (a.outcome == TileOutcome::DroppedAtlas || a.outcome == TileOutcome::DroppedBudget) {
            a.size = 0;
            a.rects.clear();
        }
    return out;
}

// --- light cameras -----------------------------------------------------------------------------------------------

glm::dmat4 reversedZOrthographic(double halfWidth, double halfHeight, double znear, double zfar) {
    glm::dmat4 p(0.0);
    p[0][0] = 1.0 / halfWidth;
    p[1][1] = 1.0 / halfHeight;
    p[2][2] = 1.0 / (zfar - znear);
    p[3][2] = zfar / (zfar - znear);
    p[3][3] = 1.0;
    return p;
}

void setFrustumPlanes(View& v) {
    // Gribb-Hartmann on clip = M * p with reversed Z in [0, w]: left w+x, right w-x, bottom w+y, top w-y,
    // near w-z (depth <= 1), far z (depth >= 0; constant for an infinite far plane, so it is dropped).
    const glm::dmat4 m = v.projection * v.rotation;
    auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    const glm::dvec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
    const glm::dvec4 cand[6] = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 - r2, r2};
    v.planeCount = 0;
    v.planes = {};
    for (const glm::dvec4& c : cand) {
        const double len = glm::length(glm::dvec3(c));
        if (len < 1e-12) continue;
        v.planes[size_t(v.planeCount++)] = Plane{glm::dvec3(c) / len, c.w / len};
    }
}

View makeShadowPerspectiveView(const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& up, double tanHalf,
                               double znear, double zfar, uint32_t size) {
    View v;
    v.eye = eye;
    v.rotation = glm::lookAt(glm::dvec3(0.0), forward, up);
    glm::dmat4 p(0.0);
    p[0][0] = p[1][1] = 1.0 / tanHalf;
    p[2][3] = -1.0;
    p[2][2] = znear / (zfar - znear); // as reversedZPerspective with a finite far plane
    p[3][2] = znear * zfar / (zfar - znear);
    v.projection = p;
    v.viewProj = glm::mat4(v.projection * v.rotation);
    setFrustumPlanes(v);
    v.width = v.height = std::max<uint32_t>(1, size);
    v.yfov = float(2.0 * std::atan(tanHalf));
    v.znear = float(znear);
    v.zfar = float(zfar);
    return v;
}

View makeShadowOrthoView(const glm::dvec3& eye, const glm::dmat4& rotation, double halfExtent, double znear,
                         double zfar, uint32_t size) {
    View v;
    v.eye = eye;
    v.rotation = rotation;
    v.projection = reversedZOrthographic(halfExtent, halfExtent, znear, zfar);
    v.viewProj = glm::mat4(v.projection * v.rotation);
    setFrustumPlanes(v);
    v.width = v.height = std::max<uint32_t>(1, size);
    v.yfov = 0.0f; // orthographic: no field of view (see the header: never resize a shadow view)
    v.znear = float(znear);
    v.zfar = float(zfar);
    return v;
}

glm::dmat4 lightRotation(const glm::dvec3& direction) {
    const glm::dvec3 d = glm::normalize(direction);
    return glm::lookAt(glm::dvec3(0.0), d, stableUp(d));
}

const std::array<CubeFace, 6> kCubeFaces = {{
    {{1, 0, 0}, {0, -1, 0}},
    {{-1, 0, 0}, {0, -1, 0}},
    {{0, 1, 0}, {0, 0, 1}},
    {{0, -1, 0}, {0, 0, -1}},
    {{0, 0, 1}, {0, -1, 0}},
    {{0, 0, -1}, {0, -1, 0}},
}};

int cubeFaceOf(const glm::dvec3& d) {
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    if (ax >= ay && ax >= az) return d.x >= 0.0 ? 0 : 1;
    if (ay >= az) return d.y >= 0.0 ? 2 : 3;
    return d.z >= 0.0 ? 4 : 5;
}

void shadowNearFar(double range, double& znear, double& zfar) {
    zfar = range;
    znear = std::min(std::max(kShadowMinNear, range * kShadowNearFraction), range * 0.5);
}

uint32_t cascadeCountFor(double znear, double distance, uint32_t maxCascades) {
    if (!(znear > 0.0) || !(distance > znear) || !std::isfinite(distance) || maxCascades == 0) return 0;
    const double c = std::floor(std::log(distance / znear) / std::log(kMinCascadeDepthRatio));
    return uint32_t(std::clamp(c, 1.0, double(maxCascades)));
}

std::vector<double> cascadeSplits(double znear, double distance, uint32_t count, double lambda) {
    std::vector<double> s(size_t(count) + 1);
    if (count == 0) return {};
    lambda = std::clamp(lambda, 0.0, 1.0);
    s[0] = znear;
    for (uint32_t i = 1; i < count; ++i) {
        const double t = double(i) / double(count);
        const double logSplit = znear * std::pow(distance / znear, t);
        const double uniSplit = znear + (distance - znear) * t;
        s[i] = lambda * logSplit + (1.0 - lambda) * uniSplit;
    }
    s[count] = distance;
    return s;
}

void sliceBoundingSphere(double tanX, double tanY, double n, double f, double& depth, double& radius) {
    // Corners at depth z lie k z off the axis. The sphere through the near and the far corners is centred at
    // c = (n + f)(1 + k^2) / 2; past the far plane, the far corners' circle alone bounds the slice.
    const double k2 = tanX * tanX + tanY * tanY;
    const double c = 0.5 * (n + f) * (1.0 + k2);
    if (c >= f) {
        depth = f;
        radius = std::sqrt(k2) * f;
    } else {
        depth = c;
        radius = std::sqrt((c - n) * (c - n) + k2 * n * n);
    }
}

glm::dvec3 viewForward(const View& v) { return -glm::dvec3(v.rotation[0][2], v.rotation[1][2], v.rotation[2][2]); }
glm::dvec3 viewRight(const View& v) { return glm::dvec3(v.rotation[0][0], v.rotation[1][0], v.rotation[2][0]); }
glm::dvec3 viewUp(const View& v) { return glm::dvec3(v.rotation[0][1], v.rotation[1][1], v.rotation[2][1]); }

ShadowView makeCascadeView(const View& mainView, const glm::dvec3& lightDirection, double n, double f, uint32_t size,
                           uint32_t borderTexels, const glm::dvec3& sceneMin, const glm::dvec3& sceneMax,
                           const glm::dvec3& snapOrigin) {
    ShadowView sv;
    sv.kind = ShadowViewKind::Cascade;
    sv.orthographic = true;
    sv.splitNear = n;
    sv.splitFar = f;
    size = std::max<uint32_t>(4, size);
    const double tanX = 1.0 / mainView.projection[0][0], tanY = 1.0 / mainView.projection[1][1];
    double depth = 0.0, r = 0.0;
    sliceBoundingSphere(tanX, tanY, n, f, depth, r);
    sv.sphereCenter = mainView.eye + viewForward(mainView) * depth;
    sv.sphereRadius = r;

    // Texels: the sphere's diameter over size - 2 * border texels, so the snapped box (centre moved by at most
    // half a texel per axis) still holds the sphere with border - 1/2 texels to spare.
    const uint32_t border = std::clamp<uint32_t>(borderTexels, 1, size / 4);
    const double texel = 2.0 * r / double(size - 2 * border);
    const double half = 0.5 * texel * double(size);
    const glm::dmat4 rot = lightRotation(lightDirection);
    const glm::dvec3 right(rot[0][0], rot[1][0], rot[2][0]), up(rot[0][1], rot[1][1], rot[2][1]);
    const glm::dvec3 along = -glm::dvec3(rot[0][2], rot[1][2], rot[2][2]);
    // Snap in the light's frame, about snapOrigin: the same world point always falls on the same place within its
    // texel, however the camera moved.
    const glm::dvec3 fromOrigin = sv.sphereCenter - snapOrigin;
    const double x = glm::dot(right, fromOrigin), y = glm::dot(up, fromOrigin);
    const double xs = std::round(x / texel) * texel, ys = std::round(y / texel) * texel;
    const glm::dvec3 eye = sv.sphereCenter + right * (xs - x) + up * (ys - y);

    // Depth: the slice's sphere, and toward the light as far as the scene reaches (casters outside the view).
    double tn = -half;
    const double tf = half;
    const bool bounds = finite3(sceneMin) && finite3(sceneMax) && sceneMin.x <= sceneMax.x &&
                        sceneMin.y <= sceneMax.y && sceneMin.z <= sceneMax.z;
    if (bounds) {
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 corner(c & 1 ? sceneMax.x : sceneMin.x, c & 2 ? sceneMax.y : sceneMin.y,
                                    c & 4 ? sceneMax.z : sceneMin.z);
            tn = std::min(tn, glm::dot(along, corner - eye));
        }
    }
    tn -= texel; // a texel of slack for the casters' own rounding
    sv.view = makeShadowOrthoView(eye, rot, half, tn, tf, size);
    sv.texelWorld = texel;
    sv.halfExtent = half;
    return sv;
}

double projectedDiameterPixels(const View& mainView, const glm::dvec3& centerRel, double radius) {
    const double d2 = glm::dot(centerRel, centerRel), r2 = radius * radius;
    if (d2 <= r2) return std::numeric_limits<double>::infinity();
    const double pixelsPerTan = 0.5 * double(mainView.height) * mainView.projection[1][1];
    return 2.0 * radius / std::sqrt(d2 - r2) * pixelsPerTan;
}

glm::dmat4 shadowAtlasMatrix(const ShadowView& sv, uint32_t atlasSize) {
    const double a = double(std::max<uint32_t>(1, atlasSize)), s = double(sv.rect.size);
    glm::dmat4 t(1.0);
    t[0][0] = 0.5 * s / a;
    t[1][1] = 0.5 * s / a;
    t[3][0] = (0.5 * s + double(sv.rect.x)) / a;
    t[3][1] = (0.5 * s + double(sv.rect.y)) / a;
    return t * sv.view.projection * sv.view.rotation;
}

// --- the plan ----------------------------------------------------------------------------------------------------

namespace {

struct Candidate {
    uint32_t light = 0;
    int cls = 1;              // 0 directional, 1 spot/point
    double importance = 0.0;
    double radiance = 0.0;
    ShadowViewKind kind = ShadowViewKind::Spot;
    uint32_t views = 1;
    uint32_t tile = 0, floorTile = 0;
    double range = 0.0, tanHalf = 1.0;
    glm::dvec3 direction{0.0, 0.0, -1.0};
};

} // namespace

ShadowPlan planShadows(const Scene& scene, const View& mainView, const ShadowSettings& st) {
    glm::dvec3 sceneMin, sceneMax;
    scene.worldBounds(sceneMin, sceneMax);
    if (scene.objects.empty()) sceneMin = glm::dvec3(1.0), sceneMax = glm::dvec3(0.0); // no casters: no pull-back
    return planShadows(scene, mainView, st, sceneMin, sceneMax);
}

ShadowPlan planShadows(const Scene& scene, const View& mainView, const ShadowSettings& st, const glm::dvec3& boundsMin,
                       const glm::dvec3& boundsMax) {
    ShadowPlan plan;
    const uint32_t atlas = std::max<uint32_t>(1, pow2Floor(st.atlasSize));
    plan.atlasSize = atlas;
    plan.lights.resize(scene.lights.size());
    const uint32_t minTile = std::min(atlas, std::max<uint32_t>(1, pow2Floor(st.minTile)));
    const uint32_t maxTile = std::clamp(pow2Floor(st.maxTile), minTile, atlas);

    const glm::dvec3 sceneMin = boundsMin, sceneMax = boundsMax;

    // The cascades cover the main view's depths where the scene is: [max(znear, nearest corner of the world
    // bounds), min(shadowDistance, zfar, farthest corner)], so a small scene seen from afar gets its texels.
    double nearDepth = double(mainView.znear), distance = st.shadowDistance;
    if (mainView.zfar > mainView.znear) distance = std::min(distance, double(mainView.zfar));
    if (sceneMin.x <= sceneMax.x && finite3(sceneMin) && finite3(sceneMax)) {
        const glm::dvec3 fwd = viewForward(mainView);
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 p((c & 1) ? sceneMax.x : sceneMin.x, (c & 2) ? sceneMax.y : sceneMin.y,
                               (c & 4) ? sceneMax.z : sceneMin.z);
            const double d = glm::dot(p - mainView.eye, fwd);
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
        // In steps of sqrt(2) (near rounded down, far up): the cascades keep their size while the camera moves
        // within a step, so snapping to whole texels keeps the maps still.
        auto stepDown = [](double d) { return std::exp2(std::floor(2.0 * std::log2(d)) * 0.5); };
        auto stepUp = [](double d) { return std::exp2(std::ceil(2.0 * std::log2(d)) * 0.5); };
        if (lo > nearDepth) nearDepth = std::max(nearDepth, stepDown(lo));
        if (hi > 0.0) distance = std::min(distance, stepUp(hi));
        else distance = 0.0;
    }
    const uint32_t cascades = distance > nearDepth ? cascadeCountFor(nearDepth, distance, st.maxCascades) : 0;
    const std::vector<double> splits = cascadeSplits(nearDepth, distance, cascades, st.cascadeLambda);
    const double fraction = std::isfinite(st.cascadeTileFraction) ? std::clamp(st.cascadeTileFraction, 0.0, 1.0) : 0.25;
    const uint32_t cascadeTile = std::clamp(pow2Floor(uint64_t(double(atlas) * fraction)), minTile, atlas);

    std::vector<Candidate> cands;
    bool sunSeen = false;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        LightShadow& ls = plan.lights[i];
        // Only the scene's first directional light is shaded (the sun of FrameData): a later one gets no shadow.
        const bool laterDirectional = l.type == LightType::Directional && sunSeen;
        if (l.type == LightType::Directional) sunSeen = true;
        if (!l.castShadows || laterDirectional) continue;
        ls.status = ShadowStatus::Invalid;
        const double peak = double(std::max({l.color.r, l.color.g, l.color.b})) * double(l.intensity);
        if (!(peak > 0.0) || !std::isfinite(peak)) continue;
        Candidate c;
        c.light = uint32_t(i);
        c.radiance = peak;
        const glm::dvec3 dir(l.direction);
        const double dlen = glm::length(dir);
        const bool dirOk = finite3(dir) && dlen > 1e-12;
        if (l.type == LightType::Directional) {
            if (!dirOk) continue;
            ++plan.castingLights;
            ls.kind = ShadowViewKind::Cascade;
            if (cascades == 0) {
                ls.status = ShadowStatus::OutOfView;
                continue;
            }
            c.cls = 0;
            c.importance = std::numeric_limits<double>::infinity();
            c.kind = ShadowViewKind::Cascade;
            c.views = cascades;
            c.tile = c.floorTile = cascadeTile;
            c.direction = dir / dlen;
        } else {
            const double range = double(effectiveLightRange(l));
            if (!finite3(l.position) || !(range > 0.0) || !std::isfinite(range)) continue;
            if (l.type == LightType::Spot && !dirOk) continue;
            ++plan.castingLights;
            c.range = range;
            c.kind = ShadowViewKind::CubeFace;
            c.views = 6;
            if (l.type == LightType::Spot) {
                c.direction = dir / dlen;
                const double outer = std::isfinite(l.outerCone) ? std::clamp(double(l.outerCone), 1e-4, M_PI * 0.5)
                                                                : M_PI * 0.25;
                const double half = outer + std::max(0.0, std::isfinite(st.spotMarginRadians) ? st.spotMarginRadians : 0.0);
                if (half <= kMaxSpotHalfFov) {
                    c.kind = ShadowViewKind::Spot;
                    c.views = 1;
                    c.tanHalf = std::tan(half);
                }
            }
            ls.kind = c.kind;
            const glm::dvec3 rel = l.position - mainView.eye;
            if (!sphereInFrustum(mainView, rel, range)) {
                ls.status = ShadowStatus::OutOfView;
                continue;
            }
            c.importance = projectedDiameterPixels(mainView, rel, range);
            if (std::isnan(c.importance)) c.importance = 0.0;
            const double want = c.importance * (std::isfinite(st.texelsPerPixel) ? std::max(0.0, st.texelsPerPixel) : 1.0);
            c.tile = !(want < double(maxTile)) ? maxTile
                                                 : std::clamp(pow2Ceil(uint64_t(std::ceil(std::max(1.0, want)))), minTile, maxTile);
            c.floorTile = minTile;
        }
        cands.push_back(c);
    }

    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
        if (a.cls != b.cls) return a.cls < b.cls;
        if (a.importance != b.importance) return a.importance > b.importance;
        if (a.radiance != b.radiance) return a.radiance > b.radiance;
        return a.light < b.light;
    });

    std::vector<TileRequest> requests;
    for (const Candidate& c : cands) requests.push_back({c.views, c.tile, c.floorTile});
    const std::vector<TileAllocation> alloc = allocateShadowTiles(requests, atlas, minTile, std::min(st.maxViews, gpu::kMaxShadowViews));

    for (size_t k = 0; k < cands.size(); ++k) {
        const Candidate& c = cands[k];
        const TileAllocation& a = alloc[k];
        const Light& l = scene.lights[c.light];
        LightShadow& ls = plan.lights[c.light];
        ls.rank = uint32_t(k);
        ls.importance = c.importance;
        ls.requestedTile = std::min(c.tile, k == 0 ? c.tile : plan.lights[cands[k - 1].light].requestedTile);
        if (a.outcome == TileOutcome::DroppedAtlas || a.outcome == TileOutcome::DroppedBudget) {
            ls.status = a.outcome == TileOutcome::DroppedAtlas ? ShadowStatus::DroppedAtlas : ShadowStatus::DroppedBudget;
            ++(a.outcome == TileOutcome::DroppedAtlas ? plan.droppedAtlas : plan.droppedBudget);
            continue;
        }
        ls.status = ShadowStatus::Shadowed;
        ls.tileSize = a.size;
        ls.firstSlot = int32_t(plan.views.size());
        ls.slotCount = c.views;
        ++plan.shadowedLights;
        if (a.outcome == TileOutcome::Shrunk) ++plan.shrunkLights;
        double zn = 0.0, zf = 0.0;
        if (c.kind != ShadowViewKind::Cascade) shadowNearFar(c.range, zn, zf);
        for (uint32_t v = 0; v < c.views; ++v) {
            ShadowView sv;
            if (c.kind == ShadowViewKind::Cascade) {
                sv = makeCascadeView(mainView, c.direction, splits[v], splits[v + 1], a.size, st.cascadeBorderTexels,
                                     sceneMin, sceneMax, st.snapOrigin);
            } else if (c.kind == ShadowViewKind::Spot) {
                sv.view = makeShadowPerspectiveView(l.position, c.direction, stableUp(c.direction), c.tanHalf, zn, zf,
                                                    a.size);
            } else {
                sv.view = makeShadowPerspectiveView(l.position, kCubeFaces[v].forward, kCubeFaces[v].up, 1.0, zn, zf,
                                                    a.size);
            }
            sv.kind = c.kind;
            sv.light = c.light;
            sv.index = v;
            sv.rect = a.rects[v];
            plan.views.push_back(sv);
        }
    }
    for (const LightShadow& ls : plan.lights)
        if (ls.status == ShadowStatus::OutOfView) ++plan.outOfViewLights;
    for (const ShadowView& sv : plan.views) plan.usedTexels += uint64_t(sv.rect.size) * sv.rect.size;
    return plan;
}

} // namespace breach
