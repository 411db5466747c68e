// Camera setup, reversed-Z projection and the frustum used for CPU culling.
#include "breach/render/view.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

namespace breach {

glm::dmat4 reversedZPerspective(double yfov, double aspect, double znear, double zfar) {
    double f = 1.0 / std::tan(yfov * 0.5);
    glm::dmat4 p(0.0);
    p[0][0] = f / aspect;
    p[1][1] = f;
    p[2][3] = -1.0;
    if (zfar > znear) {
        // depth = n (f + z) / ((f - n)(-z)) ... written as z_clip = n/(f-n) z + n f/(f-n), w = -z.
        p[2][2] = znear / (zfar - znear);
        p[3][2] = znear * zfar / (zfar - znear);
    } else {
        p[2][2] = 0.0;
        p[3][2] = znear;
    }
    return p;
}

namespace {
void extractPlanes(View& v) {
    // Gribb-Hartmann on clip = M * p with reversed Z in [0, w]: left w+x, right w-x, bottom w+y, top w-y,
    // near w-z (depth <= 1), far z (depth >= 0; constant for an infinite far plane, so it is dropped).
    glm::dmat4 m = v.projection * v.rotation;
    auto row = [&](int r) { return glm::dvec4(m[0][r], m[1][r], m[2][r], m[3][r]); };
    glm::dvec4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
    glm::dvec4 cand[6] = {r3 + r0, r3 - r0, r3 + r1, r3 - r1, r3 - r2, r2};
    v.planeCount = 0;
    for (const glm::dvec4& c : cand) {
        double len = glm::length(glm::dvec3(c));
        if (len < 1e-12) continue;
        v.planes[size_t(v.planeCount++)] = Plane{glm::dvec3(c) / len, c.w / len};
    }
}
} // namespace

View makeView(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, float yfov, uint32_t width,
              uint32_t height, float znear, float zfar) {
    View v;
    v.eye = eye;
    v.width = std::max<uint32_t>(1, width);
    v.height = std::max<uint32_t>(1, height);
    v.yfov = yfov;
    glm::dvec3 fwd = target - eye;
    if (glm::length(fwd) < 1e-12) fwd = glm::dvec3(0, 0, -1);
    glm::dvec3 u = up;
    if (glm::length(glm::cross(glm::normalize(fwd), u)) < 1e-9) u = glm::dvec3(0, 0, 1); // looking along up
    v.rotation = glm::lookAt(glm::dvec3(0.0), fwd, u);
    double dist = glm::length(target - eye);
    v.znear = znear > 0.0f ? znear : float(std::max(1e-3, dist * 1e-3));
    v.zfar = zfar;
    v.projection = reversedZPerspective(yfov, double(v.width) / double(v.height), v.znear, v.zfar);
    v.viewProj = glm::mat4(v.projection * v.rotation);
    extractPlanes(v);
    return v;
}

View makeView(const Camera& cam, uint32_t width, uint32_t height) {
    View v = makeView(cam.position, cam.position + cam.forward, cam.up, cam.yfov, width, height, cam.znear, cam.zfar);
    return v;
}

View resizeView(const View& view, uint32_t width, uint32_t height) {
    View v = view;
    v.width = std::max<uint32_t>(1, width);
    v.height = std::max<uint32_t>(1, height);
    v.projection = reversedZPerspective(v.yfov, double(v.width) / double(v.height), v.znear, v.zfar);
    v.viewProj = glm::mat4(v.projection * v.rotation);
    extractPlanes(v);
    return v;
}

View makeAutoView(const Scene& scene, uint32_t width, uint32_t height, float yfov) {
    glm::dvec3 mn, mx;
    scene.worldBounds(mn, mx);
    bool finite = glm::all(glm::lessThan(glm::abs(mn), glm::dvec3(1e300))) &&
                  glm::all(glm::lessThan(glm::abs(mx), glm::dvec3(1e300)));
    if (!finite || !(mn.x <= mx.x)) mn = mx = glm::dvec3(0.0); // nothing to frame (or hostile transforms)
    glm::dvec3 c = 0.5 * (mn + mx), h = 0.5 * (mx - mn);
    double aspect = double(std::max<uint32_t>(1, width)) / double(std::max<uint32_t>(1, height));
    double ty = std::tan(double(yfov) * 0.5), tx = ty * aspect;
    // Closest eye on the +Z axis through the centre that keeps all eight AABB corners inside the frustum, with
    // a 5% margin: a corner at (x, y, z) relative to c is inside when dist - z >= |x|/tx and >= |y|/ty.
    double dist = 0.0;
    for (int i = 0; i < 8; ++i) {
        glm::dvec3 k((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
        dist = std::max(dist, k.z + std::max(std::abs(k.x) / tx, std::abs(k.y) / ty) * 1.05);
    }
    dist = std::max(dist, h.z + 1e-3);
    if (dist < 1e-3) dist = 1.0;
    glm::dvec3 eye = c + glm::dvec3(0, 0, dist);
    double znear = std::max(1e-4, (dist - h.z) * 0.5);
    return makeView(eye, c, glm::dvec3(0, 1, 0), yfov, width, height, float(znear), 0.0f);
}

namespace {
bool parseDoubles(const std::string& s, size_t count, std::vector<double>& out) {
    std::stringstream ss(s);
    std::string tok;
    out.clear();
    while (std::getline(ss, tok, ',')) {
        char* end = nullptr;
        double d = std::strtod(tok.c_str(), &end);
        if (tok.empty() || *end != '\0' || !std::isfinite(d)) return false;
        out.push_back(d);
    }
    return out.size() == count;
}
} // namespace

bool makeViewFromArgument(const std::string& arg, const Scene& scene, uint32_t width, uint32_t height, View& out,
                          std::string& why) {
    const float kDefaultFov = float(45.0 * M_PI / 180.0);
    if (arg == "auto") {
        out = makeAutoView(scene, width, height, kDefaultFov);
        return true;
    }
    if (arg == "gltf") {
        if (scene.cameras.empty()) {
            why = "the scene has no camera";
            return false;
        }
        out = makeView(scene.cameras.front(), width, height);
        return true;
    }
    // eye=x,y,z,target=x,y,z[,yfov=DEG]
    size_t e = arg.find("eye="), t = arg.find(",target="), f = arg.find(",yfov=");
    if (e != 0 || t == std::string::npos) {
        why = "expected auto, gltf or eye=x,y,z,target=x,y,z[,yfov=DEG]";
        return false;
    }
    std::vector<double> eye, target, fov;
    std::string targetStr = arg.substr(t + 8, f == std::string::npos ? std::string::npos : f - t - 8);
    if (!parseDoubles(arg.substr(4, t - 4), 3, eye) || !parseDoubles(targetStr, 3, target) ||
        (f != std::string::npos && !parseDoubles(arg.substr(f + 6), 1, fov))) {
        why = "eye and target need three finite numbers each, yfov one";
        return false;
    }
    double yfov = fov.empty() ? 45.0 : fov[0];
    if (!(yfov > 0.5 && yfov < 179.5)) {
        why = "yfov must be between 0.5 and 179.5 degrees";
        return false;
    }
    glm::dvec3 ev(eye[0], eye[1], eye[2]), tv(target[0], target[1], target[2]);
    if (glm::length(tv - ev) < 1e-9) {
        why = "eye and target are the same point";
        return false;
    }
    out = makeView(ev, tv, glm::dvec3(0, 1, 0), float(yfov * M_PI / 180.0), width, height);
    return true;
}

bool sphereInFrustum(const View& view, const glm::dvec3& c, double radius) {
    for (int i = 0; i < view.planeCount; ++i) {
        const Plane& p = view.planes[size_t(i)];
        if (glm::dot(p.n, c) + p.d < -radius) return false;
    }
    return true;
}

void worldSphere(const Mesh& mesh, const glm::dmat4& world, glm::dvec3& center, double& radius) {
    center = glm::dvec3(world * glm::dvec4(glm::dvec3(mesh.sphere.center), 1.0));
    glm::dvec3 c0(world[0]), c1(world[1]), c2(world[2]);
    double d01 = std::abs(glm::dot(c0, c1)), d02 = std::abs(glm::dot(c0, c2)), d12 = std::abs(glm::dot(c1, c2));
    // Largest singular value of the linear part, bounded (Gershgorin on L^T L): the longest column alone is too
    // small for a sheared transform.
    double s2 = std::max(glm::dot(c0, c0) + d01 + d02,
                         std::max(glm::dot(c1, c1) + d01 + d12, glm::dot(c2, c2) + d02 + d12));
    radius = double(mesh.sphere.radius) * std::sqrt(s2);
}

} // namespace breach
