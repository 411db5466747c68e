// Light cameras: reversed-Z perspective and orthographic shadow Views, their frustum planes, the light's frame, the
// cube faces, and the atlas matrix a shader samples a ShadowView's tile with.
#include "breach/render/shadow_cameras.h"

#include "breach/render/shadow_math.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace breach {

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
    return glm::lookAt(glm::dvec3(0.0), d, shadow_detail::stableUp(d));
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

glm::dvec3 viewForward(const View& v) { return -glm::dvec3(v.rotation[0][2], v.rotation[1][2], v.rotation[2][2]); }
glm::dvec3 viewRight(const View& v) { return glm::dvec3(v.rotation[0][0], v.rotation[1][0], v.rotation[2][0]); }
glm::dvec3 viewUp(const View& v) { return glm::dvec3(v.rotation[0][1], v.rotation[1][1], v.rotation[2][1]); }

glm::dmat4 shadowAtlasMatrix(const ShadowView& sv, uint32_t atlasSize) {
    const double a = double(std::max<uint32_t>(1, atlasSize)), s = double(sv.rect.size);
    glm::dmat4 t(1.0);
    t[0][0] = 0.5 * s / a;
    t[1][1] = 0.5 * s / a;
    t[3][0] = (0.5 * s + double(sv.rect.x)) / a;
    t[3][1] = (0.5 * s + double(sv.rect.y)) / a;
    return t * sv.view.projection * sv.view.rotation;
}

} // namespace breach
