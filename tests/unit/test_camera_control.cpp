// The viewer's input mapping and camera (src/viewer/camera_control.h), driven by hand-filled InputFrames.
#include "viewer/camera_control.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <vector>

using breach::View;
using breach::viewer::CameraController;
using breach::viewer::CameraMode;
using breach::viewer::Commands;
using breach::viewer::InputFrame;

namespace {

constexpr double kPi = 3.14159265358979323846;
const glm::dvec3 kY(0.0, 1.0, 0.0);
const glm::uvec2 kWindow(800, 600);

double deg(double d) { return d * kPi / 180.0; }

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol, const char* what = "") {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

InputFrame drag(glm::dvec2 d, bool left, bool middle = false, bool right = false, bool shift = false) {
    InputFrame in;
    in.cursor = glm::dvec2(400, 300);
    in.cursorDelta = d;
    in.left = left;
    in.middle = middle;
    in.right = right;
    in.shift = shift;
    in.dt = 1.0 / 60.0;
    return in;
}

// Window pixel (origin top-left) where the View shows the world point p.
glm::dvec2 project(const View& v, const glm::dvec3& p) {
    glm::dvec4 clip = v.projection * v.rotation * glm::dvec4(p - v.eye, 1.0);
    glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
    return {(ndc.x * 0.5 + 0.5) * double(v.width), (0.5 - ndc.y * 0.5) * double(v.height)};
}

// Inside every frustum plane of the View (camera-relative planes, as the culling uses them): the margin of the
// tightest plane, >= 0 inside.
double frustumMargin(const View& v, const glm::dvec3& p) {
    double m = 1e300;
    for (int i = 0; i < v.planeCount; ++i) {
        const breach::Plane& pl = v.planes[size_t(i)];
        m = std::min(m, glm::dot(pl.n, p - v.eye) + pl.d);
    }
    return m;
}

std::vector<glm::dvec3> corners(const glm::dvec3& mn, const glm::dvec3& mx) {
    std::vector<glm::dvec3> c;
    for (int i = 0; i < 8; ++i) c.emplace_back((i & 1) ? mx.x : mn.x, (i & 2) ? mx.y : mn.y, (i & 4) ? mx.z : mn.z);
    return c;
}

} // namespace

TEST(CameraControl, OrbitKeepsTheDistanceAndTurnsByTheDragAngle) {
    CameraController c;
    glm::dvec3 target(1.0, 2.0, 3.0);
    c.set(target + glm::dvec3(0, 0, 10), target, kY, deg(45));
    // A drag of a quarter of the window height to the right: the eye turns -pi/4 about +Y (it goes left, -X).
    c.update(drag({kWindow.y / 4.0, 0.0}, true), kWindow);
    EXPECT_EQ(c.target(), target);
    EXPECT_NEAR(glm::length(c.eye() - c.target()), 10.0, 1e-12);
    expectNear(c.eye() - target, 10.0 * glm::dvec3(-std::sin(kPi / 4), 0.0, std::cos(kPi / 4)), 1e-12);
    EXPECT_EQ(c.mode(), CameraMode::Orbit);
    // An eighth of the height downwards: the eye rises by pi/8, the horizontal angle stays.
    c.update(drag({0.0, kWindow.y / 8.0}, true), kWindow);
    glm::dvec3 off = c.eye() - target;
    EXPECT_NEAR(glm::length(off), 10.0, 1e-12);
    EXPECT_NEAR(std::asin(off.y / 10.0), kPi / 8, 1e-12);
    EXPECT_NEAR(std::atan2(off.x, off.z), -kPi / 4, 1e-12);
    // The View looks at the target from the eye.
    View v = c.view(kWindow.x, kWindow.y);
    glm::dvec2 px = project(v, target);
    EXPECT_NEAR(px.x, 400.0, 1e-6);
    EXPECT_NEAR(px.y, 300.0, 1e-6);
    // Orbiting a full turn in many small steps comes back with the distance intact.
    for (int i = 0; i < 600; ++i) c.update(drag({kWindow.y * 2.0 / 600.0, 0.0}, true), kWindow);
    EXPECT_EQ(c.distance(), 10.0);
    EXPECT_NEAR(glm::length(c.eye() - target), 10.0, 1e-12);
    expectNear(c.eye() - target, off, 1e-9);
}

TEST(CameraControl, PitchIsClampedShortOfThePoles) {
    CameraController c;
    c.set({0, 0, 10}, {0, 0, 0}, kY, deg(45));
    for (double dir : {1.0, -1.0}) {
        c.update(drag({0.0, dir * 10.0 * kWindow.y}, true), kWindow); // ten half-turns
        double pitch = std::asin(c.eye().y / glm::length(c.eye()));
        EXPECT_NEAR(pitch, dir * CameraController::kPitchLimit, 1e-12);
        EXPECT_LT(std::abs(pitch), kPi / 2 - 0.005);
        EXPECT_NEAR(glm::length(c.eye()), 10.0, 1e-12);
        View v = c.view(kWindow.x, kWindow.y);
        EXPECT_TRUE(std::isfinite(v.rotation[0][0]) && std::isfinite(v.viewProj[1][1]));
        // The view keeps world up on screen: the up axis projects upwards (no flip past the pole).
        glm::dvec3 viewUp = glm::dvec3(v.rotation * glm::dvec4(kY, 0.0));
        EXPECT_GT(viewUp.y, 0.0);
    }
    // Mouse look is clamped the same way.
    c.update(drag({0.0, -10.0 * kWindow.y}, false, false, true), kWindow);
    EXPECT_NEAR(std::asin(c.forward().y), CameraController::kPitchLimit, 1e-12);
    // set() with the eye straight above the target tilts it to the limit, keeping target and distance.
    c.set({0, 7, 0}, {0, 0, 0}, kY, deg(45));
    EXPECT_NEAR(glm::length(c.eye()), 7.0, 1e-12);
    EXPECT_NEAR(std::asin(c.eye().y / 7.0), CameraController::kPitchLimit, 1e-12);
    EXPECT_EQ(c.target(), glm::dvec3(0.0));
}

TEST(CameraControl, PanMovesEyeAndTargetByOneVectorInTheViewPlaneFollowingTheCursor) {
    for (bool shiftLeft : {false, true}) {
        CameraController c;
        glm::dvec3 eye(3, 4, 10), target(1, 2, 0);
        c.set(eye, target, kY, deg(50));
        glm::dvec2 d(40.0, -25.0);
        c.update(drag(d, shiftLeft, !shiftLeft, false, shiftLeft), kWindow);
        glm::dvec3 de = c.eye() - eye, dt = c.target() - target;
        expectNear(de, dt, 1e-12);
        EXPECT_GT(glm::length(de), 0.1);
        glm::dvec3 fwd = glm::normalize(target - eye);
        EXPECT_NEAR(glm::dot(de, fwd), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(c.eye() - c.target()), glm::length(eye - target), 1e-12);
        // The point at the target distance that was under the cursor (the old target, at the window centre) is
        // under the cursor again, d pixels away.
        View v = c.view(kWindow.x, kWindow.y);
        glm::dvec2 px = project(v, target);
        EXPECT_NEAR(px.x, 400.0 + d.x, 1e-5);
        EXPECT_NEAR(px.y, 300.0 + d.y, 1e-5);
    }
}

TEST(CameraControl, ZoomDolliesExponentiallyAndNeverCrossesTheTarget) {
    CameraController c;
    glm::dvec3 target(5, -1, 2), eye(5, 3, 12);
    c.set(eye, target, kY, deg(45));
    double d0 = glm::length(eye - target);
    glm::dvec3 back = glm::normalize(eye - target);
    InputFrame in;
    in.wheel = 1.0;
    c.update(in, kWindow);
    EXPECT_NEAR(c.distance(), d0 * CameraController::kZoomPerStep, 1e-12);
    EXPECT_NEAR(glm::length(c.eye() - target), d0 * CameraController::kZoomPerStep, 1e-12);
    expectNear(glm::normalize(c.eye() - target), back, 1e-12);
    EXPECT_EQ(c.target(), target);
    // Half steps compose: two of them make one.
    in.wheel = -0.5;
    c.update(in, kWindow);
    c.update(in, kWindow);
    EXPECT_NEAR(c.distance(), d0, 1e-12);
    // However far the wheel goes, the eye stays on its side of the target.
    for (int i = 0; i < 20; ++i) {
        in.wheel = 1000.0;
        c.update(in, kWindow);
        EXPECT_GT(glm::dot(c.eye() - target, back), 0.0);
        EXPECT_GE(c.distance(), c.minOrbitDistance() * (1 - 1e-12));
    }
    EXPECT_NEAR(c.distance(), c.minOrbitDistance(), 1e-15);
    View v = c.view(kWindow.x, kWindow.y);
    EXPECT_GT(v.znear, 0.0f);
    EXPECT_LT(double(v.znear), c.distance());
    EXPECT_GT(frustumMargin(v, target), 0.0); // the target is still in front, inside the frustum
    // Zooming out is limited too, relative to the scene.
    in.wheel = -1e5;
    c.update(in, kWindow);
    EXPECT_NEAR(c.distance(), c.maxOrbitDistance(), c.maxOrbitDistance() * 1e-12);
    EXPECT_TRUE(std::isfinite(c.eye().x));
}

TEST(CameraControl, FlyKeysMoveAtFlySpeedTimesDt) {
    CameraController c;
    c.setSceneRadius(40.0);
    glm::dvec3 eye(2, 3, 30), target(-4, 1, 0);
    c.set(eye, target, kY, deg(45));
    EXPECT_DOUBLE_EQ(c.flySpeed(), 40.0 * CameraController::kDefaultFlySpeedPerRadius);
    glm::dvec3 f = glm::normalize(target - eye);
    glm::dvec3 r = glm::normalize(glm::cross(f, kY));
    struct Key {
        bool InputFrame::*key;
        glm::dvec3 dir;
    };
    for (const Key& k : {Key{&InputFrame::forward, f}, Key{&InputFrame::back, -f}, Key{&InputFrame::rightKey, r},
                         Key{&InputFrame::leftKey, -r}, Key{&InputFrame::up, kY}, Key{&InputFrame::down, -kY}}) {
        glm::dvec3 e0 = c.eye(), t0 = c.target();
        InputFrame in;
        in.*k.key = true;
        in.dt = 0.05;
        c.update(in, kWindow);
        expectNear(c.eye() - e0, k.dir * c.flySpeed() * 0.05, 1e-12);
        expectNear(c.target() - t0, k.dir * c.flySpeed() * 0.05, 1e-12);
        EXPECT_EQ(c.mode(), CameraMode::Fly);
    }
    // Two keys together: the same speed, diagonally.
    glm::dvec3 e0 = c.eye();
    InputFrame in;
    in.forward = in.rightKey = true;
    in.dt = 0.05;
    c.update(in, kWindow);
    EXPECT_NEAR(glm::length(c.eye() - e0), c.flySpeed() * 0.05, 1e-12);
    expectNear(glm::normalize(c.eye() - e0), glm::normalize(f + r), 1e-12);
    // Opposite keys cancel.
    e0 = c.eye();
    in.forward = in.back = true;
    in.rightKey = false;
    c.update(in, kWindow);
    EXPECT_EQ(c.eye(), e0);
}

TEST(CameraControl, RightDragLooksAboutTheEye) {
    CameraController c;
    glm::dvec3 eye(0, 0, 10);
    c.set(eye, {0, 0, 0}, kY, deg(45));
    // A drag right of a sixth of the height: the view turns right by pi/6; the eye does not move.
    c.update(drag({kWindow.y / 6.0, 0.0}, false, false, true), kWindow);
    EXPECT_EQ(c.eye(), eye);
    expectNear(c.forward(), glm::dvec3(std::sin(kPi / 6), 0.0, -std::cos(kPi / 6)), 1e-12);
    EXPECT_NEAR(glm::length(c.target() - eye), 10.0, 1e-12);
    EXPECT_EQ(c.mode(), CameraMode::Fly);
    // Drag up: look up.
    c.update(drag({0.0, -(kWindow.y / 12.0)}, false, false, true), kWindow);
    EXPECT_EQ(c.eye(), eye);
    EXPECT_NEAR(std::asin(c.forward().y), kPi / 12, 1e-12);
    // The right button wins over left and middle.
    c.update(drag({10.0, 0.0}, true, true, true), kWindow);
    EXPECT_EQ(c.eye(), eye);
}

TEST(CameraControl, WheelWithTheRightButtonChangesTheFlySpeedNotTheDistance) {
    CameraController c;
    c.setSceneRadius(10.0);
    c.set({0, 0, 10}, {0, 0, 0}, kY, deg(45));
    double s0 = c.flySpeed();
    InputFrame in = drag({0, 0}, false, false, true);
    in.wheel = 2.0;
    c.update(in, kWindow);
    EXPECT_NEAR(c.flySpeed(), s0 * CameraController::kFlySpeedPerStep * CameraController::kFlySpeedPerStep, 1e-12);
    EXPECT_EQ(c.distance(), 10.0);
    in.wheel = -2.0;
    c.update(in, kWindow);
    EXPECT_NEAR(c.flySpeed(), s0, 1e-12);
    // Without the right button the wheel zooms and leaves the speed.
    in.right = false;
    in.wheel = 1.0;
    c.update(in, kWindow);
    EXPECT_NEAR(c.flySpeed(), s0, 1e-12);
    EXPECT_LT(c.distance(), 10.0);
    // The speed is a multiple of the scene radius: a new radius scales it.
    c.setSceneRadius(1000.0);
    EXPECT_NEAR(c.flySpeed(), s0 * 100.0, 1e-9);
    c.setSceneRadius(-1.0); // ignored
    c.setSceneRadius(std::nan(""));
    EXPECT_EQ(c.sceneRadius(), 1000.0);
}

TEST(CameraControl, FrameBoundsKeepsAllEightCornersInsideTheFrustumForEveryAspect) {
    const glm::dvec3 mn(-3.0, -1.0, -7.0), mx(5.0, 2.5, 1.0);
    const glm::dvec3 centre = 0.5 * (mn + mx);
    const std::vector<glm::uvec2> windows = {{300, 900}, {600, 600}, {800, 600}, {1920, 1080}, {2400, 500}, {4000, 400}};
    const std::vector<glm::dvec3> eyes = {{0, 0, 20}, {30, 10, -5}, {-2, 40, 3}, {1, -8, -1}, {100, 0.5, 100}};
    for (double fovDeg : {20.0, 45.0, 90.0}) {
        for (glm::uvec2 w : windows) {
            for (const glm::dvec3& e : eyes) {
                for (bool byKey : {false, true}) {
                    CameraController c;
                    c.set(e, {0.3, -0.2, 0.1}, kY, deg(fovDeg));
                    glm::dvec3 fwd = c.forward();
                    if (byKey) {
                        c.setBounds(mn, mx);
                        InputFrame in;
                        in.pressedFrame = true;
                        c.update(in, w);
                    } else {
                        c.update(InputFrame{}, w); // the controller learns the window's aspect
                        c.frameBounds(mn, mx);
                    }
                    EXPECT_EQ(c.target(), centre);
                    expectNear(c.forward(), fwd, 1e-12, "framing keeps the direction");
                    View v = c.view(w.x, w.y);
                    ASSERT_EQ(v.planeCount, 5); // left, right, bottom, top, near (infinite far)
                    double worst = 1e300, best = -1e300;
                    for (const glm::dvec3& k : corners(mn, mx)) {
                        double m = frustumMargin(v, k);
                        EXPECT_GE(m, 0.0) << "fov " << fovDeg << " window " << w.x << "x" << w.y << " eye "
                                          << e.x << "," << e.y << "," << e.z;
                        worst = std::min(worst, m);
                        best = std::max(best, m);
                    }
                    // Not absurdly far either: the tightest corner sits close to a side plane (5% margin).
                    EXPECT_LT(worst, 0.1 * c.distance());
                }
            }
        }
    }
    // frameBounds with an explicit aspect.
    CameraController c;
    c.set({0, 0, 20}, {0, 0, 0}, kY, deg(45));
    c.frameBounds(mn, mx, 4.0);
    View v = c.view(2000, 500);
    for (const glm::dvec3& k : corners(mn, mx)) EXPECT_GE(frustumMargin(v, k), 0.0);
    // F without bounds does nothing.
    CameraController none;
    glm::dvec3 e0 = none.eye();
    InputFrame in;
    in.pressedFrame = true;
    none.update(in, kWindow);
    EXPECT_EQ(none.eye(), e0);
}

TEST(CameraControl, ZnearIsRelativeToTheSceneAndClearsTheBounds) {
    for (double scale : {1e-3, 1.0, 1e4}) {
        const glm::dvec3 mn = glm::dvec3(-1, -2, -3) * scale, mx = glm::dvec3(2, 1, 1) * scale;
        CameraController c;
        c.set(glm::dvec3(0, 0, 10) * scale, {0, 0, 0}, kY, deg(45));
        c.frameBounds(mn, mx);
        View v = c.view(800, 600);
        EXPECT_GT(double(v.znear), 1e-5 * c.distance());
        // From far away the near plane moves out with the distance, the bounds still inside.
        InputFrame in;
        in.wheel = -20.0; // 0.8^-20 = 87 times further
        c.update(in, kWindow);
        v = c.view(800, 600);
        EXPECT_GT(double(v.znear), 0.1 * c.distance());
        for (const glm::dvec3& k : corners(mn, mx)) EXPECT_GE(frustumMargin(v, k), 0.0);
        // Inside the bounds: small, relative to the scene.
        c.set(glm::dvec3(0.1, 0.1, 0.1) * scale, glm::dvec3(1, 0, 0) * scale, kY, deg(45));
        v = c.view(800, 600);
        EXPECT_NEAR(double(v.znear), 1e-3 * std::min(c.distance(), c.sceneRadius()), 1e-6 * v.znear);
        EXPECT_EQ(v.zfar, 0.0f);
    }
}

TEST(CameraControl, SetFromViewKeepsEyeDirectionAndFov) {
    const glm::dvec3 eye(1e7 + 3.0, 2.0, -1e7), target(1e7 - 5.0, 0.0, -1e7 + 7.0);
    View v = breach::makeView(eye, target, kY, float(deg(60)), 640, 480);
    CameraController c;
    c.setFromView(v);
    EXPECT_EQ(c.eye(), eye);
    expectNear(c.forward(), glm::normalize(target - eye), 1e-9);
    EXPECT_EQ(c.yfov(), double(v.yfov));
    // With bounds known, the target goes at the depth of their centre.
    c.setBounds(target - glm::dvec3(2.0), target + glm::dvec3(2.0));
    c.setFromView(v);
    expectNear(c.target(), target, 1e-6);
    View back = c.view(640, 480);
    expectNear(back.eye, v.eye, 0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_NEAR(back.rotation[i][j], v.rotation[i][j], 1e-9);
}

// The same navigation of the same scene, once at the origin and once 10^7 units away, gives the same camera
// relative to the scene within 1e-9 of the scene's size.
TEST(CameraControl, FarFromTheOriginNavigatesLikeAtTheOrigin) {
    const glm::dvec3 half(50.0, 30.0, 80.0);
    const glm::dvec3 far(1.0e7, -0.7e7, 0.9e7);
    CameraController a, b; // a at the origin, b at far
    auto both = [&](const std::function<void(CameraController&, const glm::dvec3&)>& op) {
        op(a, glm::dvec3(0.0));
        op(b, far);
    };
    const double radius = glm::length(half);
    auto compare = [&](const char* step) {
        const double tol = 1e-9 * radius;
        expectNear(b.eye() - far, a.eye(), tol, step);
        expectNear(b.target() - far, a.target(), tol, step);
        expectNear(b.forward(), a.forward(), 1e-12, step);
        EXPECT_NEAR(b.distance(), a.distance(), 1e-9 * a.distance()) << step;
        EXPECT_EQ(b.flySpeed(), a.flySpeed()) << step;
        EXPECT_NEAR(b.nearPlane(4.0 / 3.0), a.nearPlane(4.0 / 3.0), 1e-9 * a.nearPlane(4.0 / 3.0)) << step;
        View va = a.view(800, 600), vb = b.view(800, 600);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) EXPECT_NEAR(vb.rotation[i][j], va.rotation[i][j], 1e-12) << step;
        for (int i = 0; i < va.planeCount; ++i) {
            expectNear(vb.planes[size_t(i)].n, va.planes[size_t(i)].n, 1e-12, step);
            EXPECT_NEAR(vb.planes[size_t(i)].d, va.planes[size_t(i)].d, 1e-9 * radius) << step;
        }
    };
    both([&](CameraController& c, const glm::dvec3& o) {
        c.set(o + glm::dvec3(40, 60, 300), o + glm::dvec3(5, -3, 2), kY, deg(45));
        c.setBounds(o - half, o + half);
    });
    compare("set");
    both([&](CameraController& c, const glm::dvec3&) { c.update(drag({37.0, 11.0}, true), kWindow); });
    compare("orbit");
    both([&](CameraController& c, const glm::dvec3&) {
        for (int i = 0; i < 200; ++i) c.update(drag({0.5, -0.25}, true), kWindow); // sub-pixel drags
    });
    compare("200 small orbits");
    both([&](CameraController& c, const glm::dvec3&) { c.update(drag({-13.0, 29.0}, false, true), kWindow); });
    compare("pan");
    both([&](CameraController& c, const glm::dvec3&) {
        InputFrame in;
        in.wheel = 3.0;
        c.update(in, kWindow);
    });
    compare("zoom");
    both([&](CameraController& c, const glm::dvec3&) { c.update(drag({21.0, -8.0}, false, false, true), kWindow); });
    compare("look");
    both([&](CameraController& c, const glm::dvec3&) {
        for (int i = 0; i < 30; ++i) {
            InputFrame in;
            in.forward = true;
            in.leftKey = (i % 3) == 0;
            in.dt = 1.0 / 60.0;
            c.update(in, kWindow);
        }
    });
    compare("fly");
    EXPECT_GT(glm::length(b.target() - far - glm::dvec3(5, -3, 2)), 1.0); // the far camera does move
    both([&](CameraController& c, const glm::dvec3&) {
        InputFrame in;
        in.pressedFrame = true;
        c.update(in, {1920, 1080});
    });
    compare("frame");
    both([&](CameraController& c, const glm::dvec3&) {
        InputFrame in;
        in.wheel = 200.0; // to the closest the zoom allows
        c.update(in, kWindow);
    });
    compare("zoom to the limit");
}

TEST(CameraControl, CapturedMouseOrKeyboardIsIgnored) {
    CameraController c;
    c.setBounds({-1, -1, -1}, {1, 1, 1});
    c.set({0, 0, 10}, {0, 0, 0}, kY, deg(45));
    const glm::dvec3 e0 = c.eye(), t0 = c.target();
    const double s0 = c.flySpeed();
    // Mouse captured: no orbit, pan, look, zoom or speed change.
    for (InputFrame in : {drag({30, 20}, true), drag({30, 20}, false, true), drag({30, 20}, true, false, false, true),
                          drag({30, 20}, false, false, true)}) {
        in.uiWantsMouse = true;
        in.wheel = 3.0;
        c.update(in, kWindow);
        EXPECT_EQ(c.eye(), e0);
        EXPECT_EQ(c.target(), t0);
        EXPECT_EQ(c.flySpeed(), s0);
    }
    // ... but the keys still work.
    InputFrame in;
    in.uiWantsMouse = true;
    in.forward = true;
    in.dt = 0.1;
    c.update(in, kWindow);
    EXPECT_NE(c.eye(), e0);
    c.set(e0, t0, kY, deg(45));
    // Keyboard captured: no movement, no F, no commands; shift does not turn a left drag into a pan.
    InputFrame k;
    k.uiWantsKeyboard = true;
    k.forward = k.back = k.leftKey = k.up = true;
    k.pressedFrame = k.pressedScreenshot = k.pressedToggleUi = true;
    k.dt = 0.05;
    Commands cmd = c.update(k, kWindow);
    EXPECT_FALSE(cmd.screenshot);
    EXPECT_FALSE(cmd.toggleUi);
    EXPECT_EQ(c.eye(), e0);
    EXPECT_EQ(c.target(), t0);
    InputFrame shiftDrag = drag({30, 0}, true, false, false, true);
    shiftDrag.uiWantsKeyboard = true;
    c.update(shiftDrag, kWindow);
    EXPECT_EQ(c.target(), t0); // orbited, not panned
    EXPECT_NE(c.eye(), e0);
}

TEST(CameraControl, DtIsClamped) {
    for (double dt : {5.0, 0.1, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
        CameraController c;
        c.set({0, 0, 10}, {0, 0, 0}, kY, deg(45));
        InputFrame in;
        in.forward = true;
        in.dt = dt;
        c.update(in, kWindow);
        double expected = std::isfinite(dt) ? std::clamp(dt, 0.0, 0.1) * c.flySpeed() : 0.0;
        EXPECT_NEAR(10.0 - c.eye().z, expected, 1e-12) << "dt " << dt;
    }
}

TEST(CameraControl, PAndHProduceTheirCommands) {
    CameraController c;
    InputFrame in;
    Commands none = c.update(in, kWindow);
    EXPECT_FALSE(none.screenshot);
    EXPECT_FALSE(none.toggleUi);
    in.pressedScreenshot = true;
    Commands p = c.update(in, kWindow);
    EXPECT_TRUE(p.screenshot);
    EXPECT_FALSE(p.toggleUi);
    in = InputFrame{};
    in.pressedToggleUi = true;
    Commands h = c.update(in, kWindow);
    EXPECT_FALSE(h.screenshot);
    EXPECT_TRUE(h.toggleUi);
    // The mouse being captured does not stop them.
    in.uiWantsMouse = true;
    EXPECT_TRUE(c.update(in, kWindow).toggleUi);
}
