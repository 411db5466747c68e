// Cascade fitting, GL-free: a directional light's cascaded shadow maps over the main view's depths where the scene
// is (the nearest and farthest corner of the world bounds along the view axis, rounded out to powers of sqrt(2),
// within [znear, min(shadowDistance, zfar)]), practical split scheme (lambda * logarithmic + (1 - lambda) *
// uniform); each cascade an orthographic reversed-Z View fitted to the bounding sphere of its frustum slice (its
// size does not change when the camera rotates), centred on a point snapped to whole texels in the light's frame
// (a translating camera moves the map by whole texels: no shimmer), its near plane pulled back toward the light to
// the scene's world bounds (casters outside the main view still cast).
#pragma once

#include "breach/render/shadow_cameras.h"

#include <cstdint>
#include <vector>

namespace breach {

// A cascade covers at least this ratio of far to near depth; fewer cascades when the shadowed range is shorter.
constexpr double kMinCascadeDepthRatio = 4.0;

// The main view's depths the cascades cover: [max(znear, nearest corner of [sceneMin, sceneMax]), min(
// shadowDistance, zfar, farthest corner)], the corners rounded out to powers of sqrt(2); only the view's znear,
// zfar and shadowDistance when the bounds are not finite or sceneMin.x > sceneMax.x. distance <= nearDepth:
// nothing to shadow.
void cascadeDepthRange(const View& mainView, double shadowDistance, const glm::dvec3& sceneMin,
                       const glm::dvec3& sceneMax, double& nearDepth, double& distance);

// Cascades for the main view's depths [znear, distance]: min(maxCascades, log(distance / znear) /
// log(kMinCascadeDepthRatio)), at least 1; 0 when distance <= znear.
uint32_t cascadeCountFor(double znear, double distance, uint32_t maxCascades);
// count + 1 increasing depths from znear to distance: C_i = lambda * n (f/n)^(i/N) + (1 - lambda) (n + (f-n) i/N).
std::vector<double> cascadeSplits(double znear, double distance, uint32_t count, double lambda);
// Smallest sphere holding the slice [n, f] of a frustum with tan half angles tanX, tanY: centre at depth
// `depth` on the view axis, radius `radius`. Depends on the slice only, not on where the camera looks.
void sliceBoundingSphere(double tanX, double tanY, double n, double f, double& depth, double& radius);

// The cascade of a directional light (travelling along lightDirection) for main-view depths [n, f]: sphere of the
// slice, centre snapped to whole texels of a size-texel tile in the light's frame (border texels between the
// sphere and the tile edge), near plane pulled back to the corners of [sceneMin, sceneMax] (ignored when not
// finite or empty).
ShadowView makeCascadeView(const View& mainView, const glm::dvec3& lightDirection, double n, double f, uint32_t size,
                           uint32_t borderTexels, const glm::dvec3& sceneMin, const glm::dvec3& sceneMax,
                           const glm::dvec3& snapOrigin = glm::dvec3(0.0));

} // namespace breach
