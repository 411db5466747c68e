// Light cameras, GL-free: the Views a shadow depth pass culls and draws with (reversed-Z perspective for spot
// lights and point lights' cube faces, reversed-Z orthographic for cascades), camera-relative like every View, and
// ShadowView, one depth pass with its atlas tile. Which light gets which cameras is render/shadow_plan.h's;
// cascade fitting is render/shadow_cascades.h's.
//
// An orthographic View: View holds general double matrices, so `projection` is reversedZOrthographic, `viewProj`
// and the six planes follow from it, and the cull and draw passes (which read eye, planes, planeCount, viewProj and
// width/height through makeViewData) take it unchanged. Its yfov is 0 and znear may be negative (the ortho near
// plane lies behind the eye, toward the light): never resizeView() or ViewGpu::resize() a shadow view, those
// rebuild a perspective projection from yfov; give ViewGpu::setView() the View as planned.
#pragma once

#include "breach/render/shadow_atlas_alloc.h"
#include "breach/render/view.h"

#include <array>
#include <cstdint>

namespace breach {

// Spot and point light shadow near plane: range * kShadowNearFraction, at least kShadowMinNear. Reversed-Z float
// depth keeps ~1e-7 relative precision at every distance, so the near plane can sit close to the light: a caster
// nearer than it casts nothing, and a light without a range gets one from its intensity (500 cd: 715 m), which
// range / 1000 would have turned into a 0.7 m blind zone.
constexpr double kShadowNearFraction = 1e-5;
constexpr double kShadowMinNear = 1e-3;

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

// Sampling: maps (p - sv.view.eye, 1) to (u, v, depth, w) with u, v in atlas texture coordinates (after the
// divide by w; [0, 1] over the whole atlas, the tile's rect inside, v up as glViewport's y) and depth the
// reversed-Z value the depth pass wrote. A shader takes it as ViewData takes viewProj: the float matrix applied to
// (p - anchor) - float(eye - anchor); folding the anchor into the matrix costs 40x the error (0.05 texel).
glm::dmat4 shadowAtlasMatrix(const ShadowView& sv, uint32_t atlasSize);

} // namespace breach
