// The viewer's input mapping and camera, without GL or a window: the GLFW callbacks fill an InputFrame, the frame
// calls CameraController::update once and renders CameraController::view. Unit-tested in
// tests/unit/test_camera_control.cpp.
//
// Mapping:
//   left drag             orbit: the eye turns around the target, yaw about the up axis (world +Y unless set()
//                         says otherwise), pitch clamped kPitchLimit short of the poles; distance kept. Drag right:
//                         the eye goes left (the scene turns with the cursor); drag down: the eye rises.
//   middle drag,
//   shift + left drag     pan: eye and target move by the same vector in the view plane, so that a point at the
//                         target distance stays under the cursor.
//   wheel                 zoom: dolly towards the target, distance * kZoomPerStep^wheel (+ = away from the user =
//                         closer); never through the target (at least minOrbitDistance()).
//   right drag            mouse look: the view direction turns about the eye (drag right: look right; drag up: look
//                         up), same rate and pitch limit as orbit; the target stays at the orbit distance ahead.
//   right + wheel         fly speed * kFlySpeedPerStep^wheel.
//   W/S, A/D, E/Q         fly forward/back along the view direction, strafe left/right, up/down along the up axis,
//                         at flySpeed() * dt (a diagonal too); eye and target move together. With or without the
//                         right button.
//   F                     frame the bounds of the last setBounds/frameBounds from the current direction.
//   P / H                 Commands::screenshot / Commands::toggleUi.
// uiWantsMouse: buttons, motion and wheel do nothing; uiWantsKeyboard: keys (shift, movement, F, P, H) do nothing.
// Rotation rates are per window height (a drag the height of the window turns kRotateRadiansPerWindowHeight); pan
// follows the cursor at the target distance; zoom is relative to the orbit distance; fly speed, the zoom limits and
// znear are relative to the scene radius. Everything is double, and nothing depends on where the scene is: a scene
// 10^7 units from the origin navigates like the same scene at the origin.
#pragma once

#include "breach/render/view.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace breach::viewer {

// What the window reported since the last frame (filled by the GLFW callbacks; tests fill it by hand).
struct InputFrame {
    glm::dvec2 cursor{0.0};       // window pixels, origin top-left
    glm::dvec2 cursorDelta{0.0};  // since the last frame
    double wheel = 0.0;           // scroll steps since the last frame, + = away from the user
    bool left = false, middle = false, right = false; // buttons held
    bool shift = false;
    bool forward = false, back = false, leftKey = false, rightKey = false, up = false, down = false; // W S A D E Q held
    bool pressedFrame = false;      // F pressed this frame
    bool pressedScreenshot = false; // P pressed this frame
    bool pressedToggleUi = false;   // H pressed this frame
    double dt = 0.0;              // seconds since the last frame (clamped by the controller to [0, 0.1])
    bool uiWantsMouse = false, uiWantsKeyboard = false; // ImGui captured them: the camera ignores them
};

// What the frame should do besides moving the camera.
struct Commands {
    bool screenshot = false;
    bool toggleUi = false;
};

// The kind of navigation the last input used (a label for the UI; it does not change what the input does):
// Fly after mouse look or a movement key, Orbit after orbit, pan, zoom or framing.
enum class CameraMode { Orbit, Fly };

class CameraController {
public:
    static constexpr double kRotateRadiansPerWindowHeight = 3.14159265358979323846; // orbit and mouse look
    static constexpr double kPitchLimit = 1.57079632679489661923 - 0.01;            // radians from the horizon
    static constexpr double kZoomPerStep = 0.8;         // distance factor per wheel step away from the user
    static constexpr double kFlySpeedPerStep = 1.25;    // fly speed factor per wheel step (right button held)
    static constexpr double kDefaultFlySpeedPerRadius = 0.5; // units per second per scene radius
    static constexpr double kMaxDt = 0.1;

    // eye/target/up world positions in double; yfov radians. An eye straight above or below the target is tilted
    // to the pitch limit (target and distance kept). eye == target keeps the current direction and distance.
    void set(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, double yfov);
    // Keeps v's eye, view direction (not its roll: the up axis stays the controller's) and yfov. The target goes on
    // the view direction at the depth of the bounds' centre when bounds are known and in front, else at the
    // previous orbit distance.
    void setFromView(const View& v);
    // "F": the whole box in view from the current direction, target = box centre, for the aspect of the last
    // window size update() saw (1 before the first) or the given one. Also setBounds(mn, mx).
    void frameBounds(const glm::dvec3& mn, const glm::dvec3& mx);
    void frameBounds(const glm::dvec3& mn, const glm::dvec3& mx, double aspect);
    // The scene's bounds: what F frames, and what znear keeps clear of. Sets the scene radius to the half-diagonal
    // (when > 0). Call after loading and when the bounds change.
    void setBounds(const glm::dvec3& mn, const glm::dvec3& mx);
    // Applies one frame of input; windowSize in the same pixels as the cursor.
    Commands update(const InputFrame& in, glm::uvec2 windowSize);
    // makeView(eye, target, up, yfov, w, h) with znear = nearPlane(w/h), zfar 0 (infinite, reversed-Z).
    View view(uint32_t width, uint32_t height) const;
    // znear for an aspect: 1e-3 * min(orbit distance, scene radius), or more when the eye is away from the bounds
    // (grown by one scene radius): 0.9 of the nearest depth any point of them can have inside the frustum.
    double nearPlane(double aspect) const;

    const glm::dvec3& eye() const { return eye_; }
    const glm::dvec3& target() const { return target_; }
    const glm::dvec3& up() const { return up_; }
    const glm::dvec3& forward() const { return fwd_; } // unit, eye -> target
    double distance() const { return dist_; }
    double yfov() const { return yfov_; }
    CameraMode mode() const { return mode_; }
    double flySpeed() const { return flyFactor_ * radius_; } // units per second
    void setFlySpeed(double unitsPerSecond);

    // Scales fly speed (kept as a multiple of the radius), the zoom limits and znear to the scene (call after
    // loading; setBounds does it too). Not positive or not finite: ignored.
    void setSceneRadius(double r);
    double sceneRadius() const { return radius_; }
    bool hasBounds() const { return hasBounds_; }
    double minOrbitDistance() const; // 1e-6 scene radius (and never below what double resolves at the target)
    double maxOrbitDistance() const; // 1e6 scene radius

private:
    void orbit(glm::dvec2 delta, double windowHeight);
    void look(glm::dvec2 delta, double windowHeight);
    void pan(glm::dvec2 delta, double windowHeight);
    void zoom(double steps);
    void move(const InputFrame& in, double dt);
    void setUp(const glm::dvec3& up);

    // The state is target, unit forward and distance; eye = target - forward * distance is kept with them (or
    // target = eye + forward * distance, whichever the operation holds fixed): only set() takes a direction from
    // the difference of two far-away positions, and repeated operations do not drift.
    glm::dvec3 eye_{0.0, 0.0, 1.0};
    glm::dvec3 target_{0.0};
    glm::dvec3 fwd_{0.0, 0.0, -1.0};
    double dist_ = 1.0;
    glm::dvec3 up_{0.0, 1.0, 0.0};              // the yaw axis, unit
    glm::dvec3 ex_{1.0, 0.0, 0.0}, ez_{0.0, 0.0, 1.0}; // (ex_, up_, ez_) right-handed: +X, +Y, +Z for up +Y
    double yfov_ = 0.7853981633974483;
    double radius_ = 1.0;
    double flyFactor_ = kDefaultFlySpeedPerRadius;
    double aspect_ = 1.0; // of the last window size update() saw
    bool hasBounds_ = false;
    glm::dvec3 boundsMin_{0.0}, boundsMax_{0.0};
    CameraMode mode_ = CameraMode::Orbit;
};

} // namespace breach::viewer
