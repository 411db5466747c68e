// Shadow planning, GL-free: which shadow-casting lights get a shadow map this frame, the light cameras (one View
// per depth pass, culled and drawn by the same passes as the main view) and where each depth pass goes in one
// square depth atlas. Pure maths in double, camera-relative like every View; re-planned from scratch every frame
// and deterministic (the same scene, main view and settings give the same plan, bit for bit). The pieces it puts
// together: render/shadow_cameras.h (light cameras, ShadowView), render/shadow_cascades.h (cascade fitting) and
// render/shadow_atlas_alloc.h (the atlas's tiles); this header includes them all.
//
// Light cameras (every one a breach::View, width = height = its atlas tile):
// - spot: one reversed-Z perspective view from the light along its direction, square, half field of view
//   outerCone + ShadowSettings::spotMarginRadians, near range * 1e-5 (at least 1e-3: shadow_cameras.h), far =
//   effectiveLightRange (finite).
//   A spot wider than kMaxSpotHalfFov (with its margin) is shadowed like a point light, with six faces.
// - point: six 90-degree square perspective views (kCubeFaces: the OpenGL cube-map face order and up vectors),
//   same near and far as a spot. A direction belongs to face cubeFaceOf(direction) (the shader's rule too).
// - directional: cascaded shadow maps over the main view's depths where the scene is, split with
//   ShadowSettings::cascadeLambda, each cascade an orthographic reversed-Z View (render/shadow_cascades.h: fitted to
//   its frustum slice's bounding sphere, snapped to whole texels, pulled back toward the light over the casters).
//
// Atlas (render/shadow_atlas_alloc.h): square, power of two, split into power-of-two square tiles. A light's
// tile: spot/point from the projected diameter of its range sphere in the main view (pixels), clamped to [minTile,
// maxTile]; directional cascades a fixed fraction of the atlas side. Lights are ranked (directional first, then by
// projected size, then by radiance, then by scene index) and allocateShadowTiles sizes, shrinks or drops their
// tiles in that order. Every dropped light is counted and has a status.
#pragma once

#include "breach/render/shadow_atlas_alloc.h"
#include "breach/render/shadow_cameras.h"
#include "breach/render/shadow_cascades.h"
#include "breach/render/view.h"

#include <cstdint>
#include <vector>

namespace breach {

struct ShadowSettings {
    uint32_t atlasSize = 4096;          // texels, square; rounded down to a power of two (2048 on llvmpipe)
    uint32_t minTile = 64;              // smallest tile a shadowed spot/point light gets (power of two)
    uint32_t maxTile = 1024;            // largest tile a spot light or a point light's face gets (power of two)
    uint32_t maxViews = 64;             // shadow views (depth passes) per frame, at most gpu::kMaxShadowViews;
                                        // lights past it have no shadow
    uint32_t maxCascades = 4;           // per directional light (fewer when the shadowed depth range is short)
    double shadowDistance = 200.0;      // directional: cascades end at min(this, main zfar, farthest scene depth)
    double cascadeLambda = 0.75;        // practical split: lambda * logarithmic + (1 - lambda) * uniform
    double cascadeTileFraction = 0.25;  // a cascade's tile side, as a fraction of the atlas side (power of two)
    uint32_t cascadeBorderTexels = 2;   // texels of the cascade tile outside its slice sphere (snapping + filtering)
    double texelsPerPixel = 1.0;        // spot/point tile side = projected range-sphere diameter (px) * this
    double spotMarginRadians = 0.0174533; // 1 degree added to a spot's half cone
    // Cascades snap to whole texels about this world point. A renderer sets it once (its casters' first bounds), so
    // a scene moved far from the origin snaps as it did at the origin, and the snap does not change as the camera moves.
    glm::dvec3 snapOrigin{0.0};
};

// Widest half field of view of a spot light's single view (80 degrees); wider spots get six cube faces.
constexpr double kMaxSpotHalfFov = 1.3962634015954636;

// Diameter in pixels, in mainView, of a sphere (centre relative to mainView.eye): 2 * R / sqrt(d^2 - R^2) * the
// vertical pixels per unit of tangent; +infinity when the eye is inside the sphere. A spot/point light's importance.
double projectedDiameterPixels(const View& mainView, const glm::dvec3& centerRel, double radius);

enum class ShadowStatus : uint8_t {
    NotCasting,     // Light::castShadows is false, or a directional light after the first (only the first is shaded)
    Invalid,        // emits nothing, or a non-finite position/direction
    OutOfView,      // its range sphere misses the main view (spot/point), or no shadowed depth range (directional)
    Shadowed,       // has its views; tileSize may be less than requestedTile (shrunk to fit)
    DroppedAtlas,   // casts, is in view, did not fit the atlas: no shadow this frame
    DroppedBudget,  // casts, is in view, past ShadowSettings::maxViews: no shadow this frame
};

struct LightShadow {
    ShadowStatus status = ShadowStatus::NotCasting;
    ShadowViewKind kind = ShadowViewKind::Spot; // of its views (a wide spot: CubeFace)
    int32_t firstSlot = -1;       // its first view in ShadowPlan::views (the LightRecord's shadow slot); -1 none
    uint32_t slotCount = 0;       // consecutive views: 1 spot, 6 cube faces, N cascades
    uint32_t requestedTile = 0;   // what its importance asked for (0 unless in view)
    uint32_t tileSize = 0;        // what it got (0 when dropped)
    uint32_t rank = 0;            // position in the importance order among the lights in view (0 = most important)
    double importance = 0.0;      // projected range-sphere diameter in pixels; +infinity for directional lights
};

struct ShadowPlan {
    uint32_t atlasSize = 0;
    std::vector<ShadowView> views;      // grouped per light, lights in importance order
    std::vector<LightShadow> lights;    // one per Scene::lights, scene order
    uint32_t castingLights = 0;         // castShadows and valid
    uint32_t shadowedLights = 0;
    uint32_t shrunkLights = 0;          // shadowed with a smaller tile than requested
    uint32_t droppedAtlas = 0, droppedBudget = 0; // in view but without a shadow this frame
    uint32_t outOfViewLights = 0;
    uint64_t usedTexels = 0;
    uint32_t droppedLights() const { return droppedAtlas + droppedBudget; }
};

// boundsMin/Max: the world bounds of what can cast (the drawable objects where they are now: CasterBounds in
// render/shadow_pass.h); the overload without them takes Scene::worldBounds (the objects' scene transforms).
ShadowPlan planShadows(const Scene& scene, const View& mainView, const ShadowSettings& settings,
                       const glm::dvec3& boundsMin, const glm::dvec3& boundsMax);
ShadowPlan planShadows(const Scene& scene, const View& mainView, const ShadowSettings& settings = {});

} // namespace breach
