// The per-frame shadow plan: which casting lights are in view, their importance order, their tiles (through
// allocateShadowTiles) and their light cameras (shadow_cameras, shadow_cascades).
// No GL: the renderers turn the plan into depth passes (one ViewGpu per ShadowView, the tile as viewport).
#include "breach/render/shadow_plan.h"

#include "shared/constants.h"

#include "breach/render/shadow_math.h"
#include "breach/resources/light_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace breach {

using shadow_detail::finite3;
using shadow_detail::pow2Floor;
using shadow_detail::stableUp;

namespace {

uint32_t pow2Ceil(uint64_t v) {
    uint64_t p = 1;
    while (p < v && p < (1ull << 31)) p *= 2;
    return uint32_t(p);
}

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

// What planning every light reads: the main view, the settings, the casters' bounds, the tile limits and the
// directional light's cascades (the same for every frame's sun).
struct PlanInputs {
    const View& mainView;
    const ShadowSettings& st;
    glm::dvec3 sceneMin, sceneMax;
    uint32_t atlas = 1, minTile = 1, maxTile = 1;
    uint32_t cascades = 0, cascadeTile = 1;
    std::vector<double> splits{}; // cascades + 1 main-view depths
};

PlanInputs planInputs(const View& mainView, const ShadowSettings& st, const glm::dvec3& boundsMin,
                      const glm::dvec3& boundsMax) {
    PlanInputs in{mainView, st, boundsMin, boundsMax};
    in.atlas = std::max<uint32_t>(1, pow2Floor(st.atlasSize));
    in.minTile = std::min(in.atlas, std::max<uint32_t>(1, pow2Floor(st.minTile)));
    in.maxTile = std::clamp(pow2Floor(st.maxTile), in.minTile, in.atlas);

    double nearDepth = 0.0, distance = 0.0;
    cascadeDepthRange(mainView, st.shadowDistance, boundsMin, boundsMax, nearDepth, distance);
    in.cascades = distance > nearDepth ? cascadeCountFor(nearDepth, distance, st.maxCascades) : 0;
    in.splits = cascadeSplits(nearDepth, distance, in.cascades, st.cascadeLambda);
    const double fraction = std::isfinite(st.cascadeTileFraction) ? std::clamp(st.cascadeTileFraction, 0.0, 1.0) : 0.25;
    in.cascadeTile = std::clamp(pow2Floor(uint64_t(double(in.atlas) * fraction)), in.minTile, in.atlas);
    return in;
}

// A spot/point light's views: six cube faces, or one spot view when its cone (with the margin) is narrow enough.
void chooseLocalViews(const Light& l, const glm::dvec3& dir, double dlen, const ShadowSettings& st, Candidate& c) {
    c.kind = ShadowViewKind::CubeFace;
    c.views = 6;
    if (l.type != LightType::Spot) return;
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

// A spot/point light's importance (its range sphere's size in the main view) and the tile that asks for; false,
// with status OutOfView, when the sphere misses the main view.
bool sizeLocalTile(const Light& l, const PlanInputs& in, Candidate& c, LightShadow& ls) {
    const glm::dvec3 rel = l.position - in.mainView.eye;
    if (!sphereInFrustum(in.mainView, rel, c.range)) {
        ls.status = ShadowStatus::OutOfView;
        return false;
    }
    c.importance = projectedDiameterPixels(in.mainView, rel, c.range);
    if (std::isnan(c.importance)) c.importance = 0.0;
    const double texelsPerPixel = std::isfinite(in.st.texelsPerPixel) ? std::max(0.0, in.st.texelsPerPixel) : 1.0;
    const double want = c.importance * texelsPerPixel;
    c.tile = !(want < double(in.maxTile))
                 ? in.maxTile
                 : std::clamp(pow2Ceil(uint64_t(std::ceil(std::max(1.0, want)))), in.minTile, in.maxTile);
    c.floorTile = in.minTile;
    return true;
}

// Light i's candidate for a shadow map (it casts); false when it gets none, ls.status saying why (Invalid or
// OutOfView). Counts the casting lights.
bool makeCandidate(const Light& l, uint32_t i, const PlanInputs& in, ShadowPlan& plan, Candidate& c) {
    LightShadow& ls = plan.lights[i];
    ls.status = ShadowStatus::Invalid;
    const double peak = double(std::max({l.color.r, l.color.g, l.color.b})) * double(l.intensity);
    if (!(peak > 0.0) || !std::isfinite(peak)) return false;
    c.light = i;
    c.radiance = peak;
    const glm::dvec3 dir(l.direction);
    const double dlen = glm::length(dir);
    const bool dirOk = finite3(dir) && dlen > 1e-12;
    if (l.type == LightType::Directional) {
        if (!dirOk) return false;
        ++plan.castingLights;
        ls.kind = ShadowViewKind::Cascade;
        if (in.cascades == 0) {
            ls.status = ShadowStatus::OutOfView;
            return false;
        }
        c.cls = 0;
        c.importance = std::numeric_limits<double>::infinity();
        c.kind = ShadowViewKind::Cascade;
        c.views = in.cascades;
        c.tile = c.floorTile = in.cascadeTile;
        c.direction = dir / dlen;
        return true;
    }
    const double range = double(effectiveLightRange(l));
    if (!finite3(l.position) || !(range > 0.0) || !std::isfinite(range)) return false;
    if (l.type == LightType::Spot && !dirOk) return false;
    ++plan.castingLights;
    c.range = range;
    chooseLocalViews(l, dir, dlen, in.st, c);
    ls.kind = c.kind;
    return sizeLocalTile(l, in, c, ls);
}

// The lights that want a shadow map this frame, most important first: directional, then by projected size, then
// by radiance, then by scene index.
std::vector<Candidate> rankedCandidates(const Scene& scene, const PlanInputs& in, ShadowPlan& plan) {
    std::vector<Candidate> cands;
    bool sunSeen = false;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        // Only the scene's first directional light is shaded (the sun of FrameData): a later one gets no shadow.
        const bool laterDirectional = l.type == LightType::Directional && sunSeen;
        if (l.type == LightType::Directional) sunSeen = true;
        if (!l.castShadows || laterDirectional) continue;
        Candidate c;
        if (makeCandidate(l, uint32_t(i), in, plan, c)) cands.push_back(c);
    }
    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
        if (a.cls != b.cls) return a.cls < b.cls;
        if (a.importance != b.importance) return a.importance > b.importance;
        if (a.radiance != b.radiance) return a.radiance > b.radiance;
        return a.light < b.light;
    });
    return cands;
}

std::vector<TileAllocation> allocateTiles(const std::vector<Candidate>& cands, const PlanInputs& in) {
    std::vector<TileRequest> requests;
    for (const Candidate& c : cands) requests.push_back({c.views, c.tile, c.floorTile});
    return allocateShadowTiles(requests, in.atlas, in.minTile, std::min(in.st.maxViews, gpu::kMaxShadowViews));
}

// The views of a light that got its tiles (a.size each): a spot view, six cube faces or its cascades.
void addLightViews(const Light& l, const Candidate& c, const TileAllocation& a, const PlanInputs& in,
                   std::vector<ShadowView>& views) {
    double zn = 0.0, zf = 0.0;
    if (c.kind != ShadowViewKind::Cascade) shadowNearFar(c.range, zn, zf);
    for (uint32_t v = 0; v < c.views; ++v) {
        ShadowView sv;
        if (c.kind == ShadowViewKind::Cascade) {
            sv = makeCascadeView(in.mainView, c.direction, in.splits[v], in.splits[v + 1], a.size,
                                 in.st.cascadeBorderTexels, in.sceneMin, in.sceneMax, in.st.snapOrigin);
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
        views.push_back(sv);
    }
}

// Each ranked light's rank, tiles and status from its allocation, and the views of those shadowed.
void applyAllocation(const Scene& scene, const std::vector<Candidate>& cands,
                     const std::vector<TileAllocation>& alloc, const PlanInputs& in, ShadowPlan& plan) {
    for (size_t k = 0; k < cands.size(); ++k) {
        const Candidate& c = cands[k];
        const TileAllocation& a = alloc[k];
        LightShadow& ls = plan.lights[c.light];
        ls.rank = uint32_t(k);
        ls.importance = c.importance;
        ls.requestedTile = std::min(c.tile, k == 0 ? c.tile : plan.lights[cands[k - 1].light].requestedTile);
        if (a.outcome == TileOutcome::DroppedAtlas || a.outcome == TileOutcome::DroppedBudget) {
            ls.status = a.outcome == TileOutcome::DroppedAtlas ? ShadowStatus::DroppedAtlas
                                                               : ShadowStatus::DroppedBudget;
            ++(a.outcome == TileOutcome::DroppedAtlas ? plan.droppedAtlas : plan.droppedBudget);
            continue;
        }
        ls.status = ShadowStatus::Shadowed;
        ls.tileSize = a.size;
        ls.firstSlot = int32_t(plan.views.size());
        ls.slotCount = c.views;
        ++plan.shadowedLights;
        if (a.outcome == TileOutcome::Shrunk) ++plan.shrunkLights;
        addLightViews(scene.lights[c.light], c, a, in, plan.views);
    }
}

} // namespace

double projectedDiameterPixels(const View& mainView, const glm::dvec3& centerRel, double radius) {
    const double d2 = glm::dot(centerRel, centerRel), r2 = radius * radius;
    if (d2 <= r2) return std::numeric_limits<double>::infinity();
    const double pixelsPerTan = 0.5 * double(mainView.height) * mainView.projection[1][1];
    return 2.0 * radius / std::sqrt(d2 - r2) * pixelsPerTan;
}

ShadowPlan planShadows(const Scene& scene, const View& mainView, const ShadowSettings& st) {
    glm::dvec3 sceneMin, sceneMax;
    scene.worldBounds(sceneMin, sceneMax);
    if (scene.objects.empty()) sceneMin = glm::dvec3(1.0), sceneMax = glm::dvec3(0.0); // no casters: no pull-back
    return planShadows(scene, mainView, st, sceneMin, sceneMax);
}

ShadowPlan planShadows(const Scene& scene, const View& mainView, const ShadowSettings& st, const glm::dvec3& boundsMin,
                       const glm::dvec3& boundsMax) {
    const PlanInputs in = planInputs(mainView, st, boundsMin, boundsMax);
    ShadowPlan plan;
    plan.atlasSize = in.atlas;
    plan.lights.resize(scene.lights.size());
    const std::vector<Candidate> cands = rankedCandidates(scene, in, plan);
    applyAllocation(scene, cands, allocateTiles(cands, in), in, plan);
    for (const LightShadow& ls : plan.lights)
        if (ls.status == ShadowStatus::OutOfView) ++plan.outOfViewLights;
    for (const ShadowView& sv : plan.views) plan.usedTexels += uint64_t(sv.rect.size) * sv.rect.size;
    return plan;
}

} // namespace breach
