// Shadow planning, GL-free: which shadow-casting lights get a shadow map this frame, the light cameras (one View
// per depth pass, culled and drawn by the same passes as the main view) and where each depth pass goes in one
// square depth atlas. Pure maths in double, camera-relative like every View; re-planned from scratch every frame
// and deterministic (the same scene, main view and settings give the same plan, bit for bit).
//
// Light cameras (every one a breach::View, width = height = its atlas tile):
// - spot: one reversed-Z perspective view from the light along its direction, square, half field of view
//   outerCone + ShadowSettings::spotMarginRadians, near max(0.01, range / 1000), far = effectiveLightRange (finite).
//   A spot wider than kMaxSpotHalfFov (with its margin) is shadowed like a point light, with six faces.
// - point: six 90-degree square perspective views (kCubeFaces: the OpenGL cube-map face order and up vectors),
//   same near and far as a spot. A direction belongs to face cubeFaceOf(direction) (the shader's rule too).
// - directional: cascaded shadow maps over the main view's depths where the scene is (the nearest and farthest
//   corner of the world bounds along the view axis, rounded out to powers of sqrt(2), within [znear,
//   min(shadowDistance, zfar)]), practical split scheme with
//   ShadowSettings::cascadeLambda; each cascade an orthographic reversed-Z View fitted to the bounding sphere of its
//   frustum slice (its size does not change when the camera rotates), centred on a point snapped to whole texels in
//   the light's frame (a translating camera moves the map by whole texels: no shimmer), its near plane pulled back
//   toward the light to the scene's world bounds (casters outside the main view still cast).
//
// An orthographic View: View holds general double matrices, so `projection` is reversedZOrthographic, `viewProj`
// and the six planes follow from it, and the cull and draw passes (which read eye, planes, planeCount, viewProj and
// width/height through makeViewData) take it unchanged. Its yfov is 0 and znear may be negative (the ortho near
// plane lies behind the eye, toward the light): never resizeView() or ViewGpu::resize() a shadow view, those
// rebuild a perspective projection from yfov; give ViewGpu::setView() the View as planned.
//
// Atlas: square, power of two, split into power-of-two square tiles by a buddy (quadtree) allocator. A light's
// tile: spot/point from the projected diameter of its range sphere in the main view (pixels), clamped to [minTile,
// maxTile]; directional cascades a fixed fraction of the atlas side. Lights are ranked (directional first, then by
// projected size, then by radiance, then by scene index); no light's tile is larger than a more important light's.
// When the tiles do not fit, the least important light that can shrink is halved (spot/point down to minTile;
// cascades keep their size) and, when none can, the least important light is dropped; a light past the view budget
// (maxViews) is dropped with every less important one. Every dropped light is counted and has a status.
#pragma once

#include "breach/render/view.h"

#include <array>
#include <cstdint>
#include <optional>
#include <set>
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
// Spot and point light shadow near plane: range * kShadowNearFraction, at least kShadowMinNear. Reversed-Z float
// depth keeps ~1e-7 relative precision at every distance, so the near plane can sit close to the light: a caster
// nearer than it casts nothing, and a light without a range gets one from its intensity (500 cd: 715 m), which
// range / 1000 would have turned into a 0.7 m blind zone.
constexpr double kShadowNearFraction = 1e-5;
constexpr double kShadowMinNear = 1e-3;
// A cascade covers at least this ratio of far to near depth; fewer cascades when the shadowed range is shorter.
constexpr double kMinCascadeDepthRatio = 4.0;

struct AtlasRect {
    uint32_t x = 0, y = 0, size = 0; // texels; (x, y) is the lower-left corner, as glViewport takes it
    bool operator==(const AtlasRect& o) const { return x == o.x && y == o.y && size == o.size; }
};

// Buddy allocator over a square power-of-two atlas: a free block of the smallest level that holds the tile is
// split into four quadrants until it has the tile's size. Blocks are addressed in Morton (Z) order and the
// lowest free address of a level is taken first, so the same sequence of requests gives the same rectangles;
// tiles allocated in decreasing size never fragment (they fill the atlas while their total area fits).
class ShadowAtlasAllocator {
public:
    explicit ShadowAtlasAllocator(uint32_t atlasSize); // rounded down to a power of two, at least 1
    // A size x size tile (size a power of two, <= atlasSize); nullopt when no free block holds one.
    std::optional<AtlasRect> allocate(uint32_t size);
    uint32_t atlasSize() const { return size_; }
    uint64_t usedTexels() const { return used_; }

private:
    uint32_t size_ = 1;
    uint32_t levels_ = 1;                     // level 0: the whole atlas; level k: side size_ >> k
    std::vector<std::set<uint64_t>> free_;    // per level: Morton offsets (texel units) of free blocks
    uint64_t used_ = 0;
};

// One light's tiles, in importance order (most important first). size and minSize are rounded down to powers of
// two and clamped to [minTile, atlasSize]; a request is capped at the size of the request before it.
struct TileRequest {
    uint32_t views = 1;     // tiles of this light (1 spot, 6 point, N cascades), all of one size
    uint32_t size = 0;      // wanted side, texels
    uint32_t minSize = 0;   // it may be halved down to max(minSize, minTile); minSize >= size: never shrunk
};

enum class TileOutcome : uint8_t { Allocated, Shrunk, DroppedAtlas, DroppedBudget };

struct TileAllocation {
    TileOutcome outcome = TileOutcome::DroppedAtlas;
    uint32_t size = 0;                  // given side; 0 when dropped
    std::vector<AtlasRect> rects;       // one per view; empty when dropped
};

// Sizes, drops and rectangles for requests in importance order (see the header comment for the policy).
std::vector<TileAllocation> allocateShadowTiles(const std::vector<TileRequest>& requests, uint32_t atlasSize,
                                                uint32_t minTile, uint32_t maxViews);

// --- light cameras -------------------------------------------------------------------------------------------

// Reversed-Z orthographic projection (glClipControl ZERO_TO_ONE): view-space x, y in [-halfWidth, halfWidth] x
// [-halfHeight, halfHeight], distance t = -z_view in [znear, zfar] (znear may be negative) to depth 1 at znear
// and 0 at zfar.
glm::dmat4 reversedZOrthographic(double halfWidth, double halfHeight, double znear, double zfar);

// The frustum planes of view from projection * rotation (Gribb-Hartmann, reversed Z), as makeView makes them.
void setFrustumPlanes(View& view);

// A square perspective View from eye along forward with tan(half fov) = tanHalf, finite [znear, zfar].
View makeShadowPerspectiveView(const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& up, double tanHalf,
                               double znear, double zfar, uint32_t size);
// A square orthographic View: rotation (world -> view, rotation only), box half extent halfExtent around eye,
// depth range [znear, zfar] along the view direction (znear may be negative).
View makeShadowOrthoView(const glm::dvec3& eye, const glm::dmat4& rotation, double halfExtent, double znear,
                         double zfar, uint32_t size);

// Rotation (world -> light view) looking along direction, with a fixed world up (+Y, or +Z when direction is
// within about 8 degrees of the Y axis), so the same light always gets the same frame.
glm::dmat4 lightRotation(const glm::dvec3& direction);

// OpenGL cube-map faces in GL_TEXTURE_CUBE_MAP_POSITIVE_X + i order: +X, -X, +Y, -Y, +Z, -Z, looking along forward
// with the conventional up vectors (-Y, -Y, +Z, -Z, -Y, -Y).
struct CubeFace {
    glm::dvec3 forward, up;
};
extern const std::array<CubeFace, 6> kCubeFaces;
// The face a direction from the light belongs to: the axis of its largest |component| (ties: x before y before
// z), its sign. The shader picks the face the same way.
int cubeFaceOf(const glm::dvec3& direction);

// Near and far of a spot or point light's views for a range (> 0): near max(kShadowMinNear, range *
// kShadowNearFraction), at most range / 2.
void shadowNearFar(double range, double& znear, double& zfar);

// Cascades for the main view's depths [znear, distance]: min(maxCascades, log(distance / znear) /
// log(kMinCascadeDepthRatio)), at least 1; 0 when distance <= znear.
uint32_t cascadeCountFor(double znear, double distance, uint32_t maxCascades);
// count + 1 increasing depths from znear to distance: C_i = lambda * n (f/n)^(i/N) + (1 - lambda) (n + (f-n) i/N).
std::vector<double> cascadeSplits(double znear, double distance, uint32_t count, double lambda);
// Smallest sphere holding the slice [n, f] of a frustum with tan half angles tanX, tanY: centre at depth
// `depth` on the view axis, radius `radius`. Depends on the slice only, not on where the camera looks.
void sliceBoundingSphere(double tanX, double tanY, double n, double f, double& depth, double& radius);

// World-space unit vectors of a View (rows of its rotation).
glm::dvec3 viewForward(const View& v);
glm::dvec3 viewRight(const View& v);
glm::dvec3 viewUp(const View& v);

enum class ShadowViewKind : uint8_t { Spot, CubeFace, Cascade };

// One depth pass: the View to cull and draw, its atlas tile, and whose shadow it is.
struct ShadowView {
    View view;                      // width = height = rect.size
    bool orthographic = false;      // cascades
    ShadowViewKind kind = ShadowViewKind::Spot;
    uint32_t light = 0;             // index into Scene::lights
    uint32_t index = 0;             // cube face 0-5 (kCubeFaces order), cascade 0..N-1 (nearest first), 0 for a spot
    AtlasRect rect;
    // Cascades: the main-view depth range the cascade serves, the fitted slice sphere (world) and the world size
    // of one texel; 0 for the others.
    double splitNear = 0.0, splitFar = 0.0;
    glm::dvec3 sphereCenter{0.0};
    double sphereRadius = 0.0;
    double texelWorld = 0.0;
    double halfExtent = 0.0;        // cascades: half side of the ortho box (= texelWorld * size / 2)
};

// The cascade of a directional light (travelling along lightDirection) for main-view depths [n, f]: sphere of the
// slice, centre snapped to whole texels of a size-texel tile in the light's frame (border texels between the
// sphere and the tile edge), near plane pulled back to the corners of [sceneMin, sceneMax] (ignored when not
// finite or empty).
ShadowView makeCascadeView(const View& mainView, const glm::dvec3& lightDirection, double n, double f, uint32_t size,
                           uint32_t borderTexels, const glm::dvec3& sceneMin, const glm::dvec3& sceneMax,
                           const glm::dvec3& snapOrigin = glm::dvec3(0.0));

// Diameter in pixels, in mainView, of a sphere (centre relative to mainView.eye): 2 * R / sqrt(d^2 - R^2) * the
// vertical pixels per unit of tangent; +infinity when the eye is inside the sphere.
double projectedDiameterPixels(const View& mainView, const glm::dvec3& centerRel, double radius);

// Sampling: maps (p - sv.view.eye, 1) to (u, v, depth, w) with u, v in atlas texture coordinates (after the
// divide by w; [0, 1] over the whole atlas, the tile's rect inside, v up as glViewport's y) and depth the
// reversed-Z value the depth pass wrote. A shader takes it as ViewData takes viewProj: the float matrix applied to
// (p - anchor) - float(eye - anchor); folding the anchor into the matrix costs 40x the error (0.05 texel).
glm::dmat4 shadowAtlasMatrix(const ShadowView& sv, uint32_t atlasSize);

// --- the plan --------------------------------------------------------------------------------------------------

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
