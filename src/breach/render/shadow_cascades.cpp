// Cascade fitting: the shadowed depth range, the splits, each slice's bounding sphere, and the cascade's
// orthographic view snapped to whole texels and pulled back toward the light over the casters.
#include "breach/render/shadow_cascades.h"

#include "breach/render/shadow_math.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace breach {

using shadow_detail::finite3;

void cascadeDepthRange(const View& mainView, double shadowDistance, const glm::dvec3& sceneMin,
                       const glm::dvec3& sceneMax, double& nearDepth, double& distance) {
    // The cascades cover the main view's depths where the scene is: [max(znear, nearest corner of the world
    // bounds), min(shadowDistance, zfar, farthest corner)], so a small scene seen from afar gets its texels.
    nearDepth = double(mainView.znear);
    distance = shadowDistance;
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

} // namespace breach
