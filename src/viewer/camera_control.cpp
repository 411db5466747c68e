// The viewer's input mapping and camera (camera_control.h): GL-free, double precision throughout.
#include "viewer/camera_control.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace breach::viewer {

namespace {

bool finite(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::dvec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }

// The yfov a View gets (makeView takes a float), so framing and panning match the View's frustum exactly.
double viewFov(double yfov) { return double(float(yfov)); }

double clampPitch(double p) {
    return std::clamp(p, -CameraController::kPitchLimit, CameraController::kPitchLimit);
}

// Distance from p to the box [mn, mx] (0 inside).
double distanceToBox(const glm::dvec3& p, const glm::dvec3& mn, const glm::dvec3& mx) {
    glm::dvec3 d = glm::max(glm::max(mn - p, p - mx), glm::dvec3(0.0));
    return glm::length(d);
}

// Unit direction <-> (yaw about up, pitch from the horizon) in the basis (ex, up, ez). Yaw 0 pitch 0 is +ez.
struct Angles {
    double yaw, pitch;
};

Angles anglesOf(const glm::dvec3& d, const glm::dvec3& ex, const glm::dvec3& up, const glm::dvec3& ez) {
    return {std::atan2(glm::dot(d, ex), glm::dot(d, ez)), std::asin(std::clamp(glm::dot(d, up), -1.0, 1.0))};
}

glm::dvec3 directionOf(Angles a, const glm::dvec3& ex, const glm::dvec3& up, const glm::dvec3& ez) {
    double cp = std::cos(a.pitch);
    return cp * (std::sin(a.yaw) * ex + std::cos(a.yaw) * ez) + std::sin(a.pitch) * up;
}

} // namespace

void CameraController::setUp(const glm::dvec3& up) {
    double len = glm::length(up);
    up_ = (std::isfinite(len) && len > 1e-12) ? up / len : glm::dvec3(0.0, 1.0, 0.0);
    // ez_: +Z made orthogonal to up (or +X when up is along Z); ex_ = up x ez.
    glm::dvec3 ref = std::abs(up_.z) < 0.9 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(1.0, 0.0, 0.0);
    ez_ = glm::normalize(ref - up_ * glm::dot(ref, up_));
    ex_ = glm::cross(up_, ez_);
}

void CameraController::set(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, double yfov) {
    setUp(up);
    if (std::isfinite(yfov) && yfov > 1e-6 && yfov < 3.14159) yfov_ = yfov;
    mode_ = CameraMode::Orbit;
    if (!finite(eye) || !finite(target)) return;
    glm::dvec3 off = eye - target;
    double len = glm::length(off);
    bool keepEye = len > 0.0 && std::isfinite(len);
    glm::dvec3 back = keepEye ? off / len : -fwd_;
    if (keepEye) dist_ = len;
    // An eye beyond the pitch limit is turned to it around the target.
    Angles a = anglesOf(back, ex_, up_, ez_);
    if (std::abs(a.pitch) > kPitchLimit) {
        a.pitch = clampPitch(a.pitch);
        back = directionOf(a, ex_, up_, ez_);
        keepEye = false;
    }
    target_ = target;
    fwd_ = -back;
    eye_ = keepEye ? eye : target_ + back * dist_;
}

void CameraController::setFromView(const View& v) {
    if (!finite(v.eye)) return;
    // Row 2 of the world -> view rotation is -forward.
    glm::dvec3 f = -glm::dvec3(v.rotation[0][2], v.rotation[1][2], v.rotation[2][2]);
    double len = glm::length(f);
    if (std::isfinite(len) && len > 1e-12) f /= len;
    else f = fwd_;
    Angles a = anglesOf(f, ex_, up_, ez_);
    if (std::abs(a.pitch) > kPitchLimit) {
        a.pitch = clampPitch(a.pitch);
        f = directionOf(a, ex_, up_, ez_);
    }
    if (std::isfinite(v.yfov) && v.yfov > 1e-6f && v.yfov < 3.14159f) yfov_ = double(v.yfov);
    if (hasBounds_) {
        double depth = glm::dot(0.5 * (boundsMin_ + boundsMax_) - v.eye, f);
        if (depth > minOrbitDistance()) dist_ = depth;
    }
    eye_ = v.eye;
    fwd_ = f;
    target_ = eye_ + fwd_ * dist_;
}

void CameraController::setBounds(const glm::dvec3& mn, const glm::dvec3& mx) {
    if (!finite(mn) || !finite(mx) || !(mn.x <= mx.x && mn.y <= mx.y && mn.z <= mx.z)) return;
    boundsMin_ = mn;
    boundsMax_ = mx;
    hasBounds_ = true;
    setSceneRadius(0.5 * glm::length(mx - mn));
}

void CameraController::frameBounds(const glm::dvec3& mn, const glm::dvec3& mx) { frameBounds(mn, mx, aspect_); }

void CameraController::frameBounds(const glm::dvec3& mn, const glm::dvec3& mx, double aspect) {
    setBounds(mn, mx);
    if (!hasBounds_ || boundsMin_ != mn || boundsMax_ != mx) return; // rejected
    if (!(std::isfinite(aspect) && aspect > 0.0)) aspect = aspect_;
    glm::dvec3 c = 0.5 * (mn + mx), h = 0.5 * (mx - mn);
    glm::dvec3 r = glm::normalize(glm::cross(fwd_, up_)), u = glm::cross(r, fwd_), b = -fwd_;
    double ty = std::tan(viewFov(yfov_) * 0.5), tx = ty * aspect;
    // Closest eye on the line through c along the view direction that keeps all eight corners inside the frustum
    // with a 5% margin: a corner at (x, y, z) relative to c in (right, up, back) is inside when
    // dist - z >= |x| / tx and >= |y| / ty. And every corner at a depth of at least 1% of the distance, so znear
    // (at most 1e-3 of it) never cuts the box.
    double dist = 0.0, maxZ = 0.0;
    for (int i = 0; i < 8; ++i) {
        glm::dvec3 k((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
        double kx = glm::dot(k, r), ky = glm::dot(k, u), kz = glm::dot(k, b);
        dist = std::max(dist, kz + std::max(std::abs(kx) / tx, std::abs(ky) / ty) * 1.05);
        maxZ = std::max(maxZ, kz);
    }
    dist = std::max(dist, maxZ / 0.99);
    if (!(dist > 0.0)) dist = dist_; // a point: keep the distance
    dist = std::max(dist, minOrbitDistance());
    target_ = c;
    dist_ = dist;
    eye_ = target_ - fwd_ * dist_;
    mode_ = CameraMode::Orbit;
}

void CameraController::setSceneRadius(double r) {
    if (std::isfinite(r) && r > 0.0) radius_ = r;
}

void CameraController::setFlySpeed(double unitsPerSecond) {
    if (std::isfinite(unitsPerSecond) && unitsPerSecond > 0.0)
        flyFactor_ = std::clamp(unitsPerSecond / radius_, 1e-6, 1e6);
}

double CameraController::minOrbitDistance() const {
    // Below ~1e3 ulps of the target's coordinates the eye - target direction would be coarse.
    double mag = std::max({std::abs(target_.x), std::abs(target_.y), std::abs(target_.z)});
    return std::max(1e-6 * radius_, 1e3 * std::numeric_limits<double>::epsilon() * mag);
}

double CameraController::maxOrbitDistance() const { return 1e6 * radius_; }

void CameraController::orbit(glm::dvec2 d, double windowHeight) {
    double rate = kRotateRadiansPerWindowHeight / windowHeight;
    Angles a = anglesOf(-fwd_, ex_, up_, ez_);
    a.yaw -= d.x * rate;                        // drag right: the eye goes left, the scene turns with the cursor
    a.pitch = clampPitch(a.pitch + d.y * rate); // drag down: the eye rises
    fwd_ = -directionOf(a, ex_, up_, ez_);
    eye_ = target_ - fwd_ * dist_;
}

void CameraController::look(glm::dvec2 d, double windowHeight) {
    double rate = kRotateRadiansPerWindowHeight / windowHeight;
    Angles a = anglesOf(fwd_, ex_, up_, ez_);
    a.yaw -= d.x * rate;                        // drag right: look right
    a.pitch = clampPitch(a.pitch - d.y * rate); // drag up: look up
    fwd_ = directionOf(a, ex_, up_, ez_);
    target_ = eye_ + fwd_ * dist_;
}

void CameraController::pan(glm::dvec2 d, double windowHeight) {
    // World units per pixel at the target distance: the view plane there is 2 dist tan(yfov/2) high.
    double s = 2.0 * dist_ * std::tan(viewFov(yfov_) * 0.5) / windowHeight;
    glm::dvec3 r = glm::normalize(glm::cross(fwd_, up_)), u = glm::cross(r, fwd_);
    glm::dvec3 delta = s * (-d.x * r + d.y * u); // the camera moves against the cursor (y grows downwards)
    eye_ += delta;
    target_ += delta;
}

void CameraController::zoom(double steps) {
    double nd = dist_ * std::pow(kZoomPerStep, steps);
    // Never through the target, nor past the limits (a distance already beyond one is not pushed further).
    nd = std::clamp(nd, std::min(dist_, minOrbitDistance()), std::max(dist_, maxOrbitDistance()));
    dist_ = nd;
    eye_ = target_ - fwd_ * dist_;
}

void CameraController::move(const InputFrame& in, double dt) {
    glm::dvec3 r = glm::normalize(glm::cross(fwd_, up_));
    glm::dvec3 v = fwd_ * double(int(in.forward) - int(in.back)) + r * double(int(in.rightKey) - int(in.leftKey)) +
                   up_ * double(int(in.up) - int(in.down));
    double len = glm::length(v);
    if (len == 0.0) return;
    mode_ = CameraMode::Fly;
    glm::dvec3 delta = v * (flySpeed() * dt / len);
    eye_ += delta;
    target_ += delta;
}

Commands CameraController::update(const InputFrame& in, glm::uvec2 windowSize) {
    Commands out;
    double dt = std::isfinite(in.dt) ? std::clamp(in.dt, 0.0, kMaxDt) : 0.0;
    if (windowSize.x > 0 && windowSize.y > 0) aspect_ = double(windowSize.x) / double(windowSize.y);
    double height = double(std::max(1u, windowSize.y));
    bool keys = !in.uiWantsKeyboard;

    if (!in.uiWantsMouse) {
        glm::dvec2 d = finite(in.cursorDelta) ? in.cursorDelta : glm::dvec2(0.0);
        double wheel = std::isfinite(in.wheel) ? in.wheel : 0.0;
        bool moved = d.x != 0.0 || d.y != 0.0;
        if (in.right) {
            mode_ = CameraMode::Fly;
            if (moved) look(d, height);
            if (wheel != 0.0) flyFactor_ = std::clamp(flyFactor_ * std::pow(kFlySpeedPerStep, wheel), 1e-6, 1e6);
        } else {
            if (moved && (in.middle || (in.left && keys && in.shift))) {
                pan(d, height);
                mode_ = CameraMode::Orbit;
            } else if (moved && in.left) {
                orbit(d, height);
                mode_ = CameraMode::Orbit;
            }
            if (wheel != 0.0) {
                zoom(wheel);
                mode_ = CameraMode::Orbit;
            }
        }
    }

    if (keys) {
        move(in, dt);
        if (in.pressedFrame && hasBounds_) frameBounds(boundsMin_, boundsMax_, aspect_);
        out.screenshot = in.pressedScreenshot;
        out.toggleUi = in.pressedToggleUi;
    }
    return out;
}

double CameraController::nearPlane(double aspect) const {
    if (!(std::isfinite(aspect) && aspect > 0.0)) aspect = 1.0;
    double floor = 1e-3 * std::min(dist_, radius_);
    if (!hasBounds_) return floor;
    // A point at Euclidean distance g from the eye and inside the frustum is at depth >= g cos(edge), edge the
    // angle of the frustum's corner rays. The bounds are grown by one radius: objects may move out of them.
    double ty = std::tan(viewFov(yfov_) * 0.5), tx = ty * aspect;
    double cosEdge = 1.0 / std::sqrt(1.0 + tx * tx + ty * ty);
    glm::dvec3 grow(radius_);
    double gap = distanceToBox(eye_, boundsMin_ - grow, boundsMax_ + grow);
    return std::max(floor, 0.9 * gap * cosEdge);
}

View CameraController::view(uint32_t width, uint32_t height) const {
    uint32_t w = std::max(1u, width), h = std::max(1u, height);
    double znear = nearPlane(double(w) / double(h));
    // The rotation from the unit forward itself rather than from target - eye, which far from the origin carries
    // the rounding of both positions: makeView uses the eye only to store it.
    View v = makeView(glm::dvec3(0.0), fwd_, up_, float(yfov_), w, h, float(znear), 0.0f);
    v.eye = eye_;
    return v;
}

} // namespace breach::viewer
