// breach-viewer as an object. A GLFW window with a GL 4.5 core context, the library's frame loop drawing the scene
// into an offscreen target (the same sRGB target breach-headless reads back, so a screenshot is the headless
// frame), a blit to the window, and the Dear ImGui panel (viewer_ui.h) on top. start() opens it, run() is the frame
// loop; frame() and the steps it calls, in their order, are the pieces of one frame. Exit codes as breach-headless:
// 0 success (also after SIGINT/SIGTERM, which close the window), 2 bad input or arguments, 3 no usable window or GL
// context, or a GL error reported by the debug output.
#pragma once

#include "camera_control.h"
#include "gl_errors.h"
#include "scene_loader.h"
#include "shader_watch.h"
#include "viewer_args.h"
#include "viewer_ui.h"
#include "window_input.h"

#include "breach/gl/loader.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/frame_loop.h"
#include "breach/render/target.h"
#include "breach/render/view_gpu.h"
#include "breach/scene/world.h"

#include <chrono>
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace breach::viewer {

// The scene, its world and the renderer drawing it: replaced together when a file is opened or the synthetic
// parameters change; the renderer alone when a switch changes.
struct Loaded {
    std::unique_ptr<Scene> scene;
    std::unique_ptr<World> world;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<ViewGpu> view;
    std::unique_ptr<FrameLoop> loop;
    FrameReport report;
};

class ViewerApp {
public:
    // started: when the program started (the log's "first frame shown, N ms after start").
    ViewerApp(Args args, std::chrono::steady_clock::time_point started);
    ViewerApp(const ViewerApp&) = delete;
    ViewerApp& operator=(const ViewerApp&) = delete;

    // Loads the scene (exit code 2 when it does not, or has nothing to draw), opens the window and its GL context
    // (3 when it cannot), the panel, the renderer (3 when it fails) and the camera: 0, or the exit code after the
    // error line.
    int start();
    // After start(): the frames until the window closes (its button, SIGINT/SIGTERM, the last scripted frame), the
    // screenshot of an early close, the teardown. The exit code (3 after a GL error from the debug output).
    int run();

    // One frame: false when the loop ends (closed before drawing, a target that cannot be made, the last scripted
    // frame shown).
    bool frame();

    // The pieces of start().
    int loadFirstScene();
    int openWindow();
    void setUpPanel();
    void installGlDebugOutput();
    void startImGui();
    // The panel's description of the current scene (spec: its name, file or synthetic:...).
    void describeScene(const std::string& spec);
    // Re-creates the renderer, its view and frame loop on the current scene for the panel's settings: false with
    // why() set, and the current ones kept, when it cannot.
    bool makeRenderer();
    // The camera for the current scene: exactly the View breach-headless makes from the same --camera (a scripted
    // screenshot equals the headless frame) until the user moves it; `cameraArg` as --camera takes it.
    void placeCamera(const std::string& cameraArg);

    // The pieces of frame(), in its order.
    bool closeRequested();
    void swapInLoadedScene();
    void startLoad(const std::string& spec);
    void startRequestedLoads();
    void applyScriptedSecondFrame();
    Commands moveCamera(double dt);
    bool followFramebuffer();
    void watchShaders(std::chrono::steady_clock::time_point now);
    void applyPanel();
    void rebuildRenderer();
    void drawScene();
    void showTarget();
    void showPanel();
    void writeReport();
    void screenshotIfAsked(const Commands& cmd);
    void countFrame(std::chrono::steady_clock::time_point now);

    // The pieces of run() after the loop.
    void screenshotAfterEarlyClose();
    void shutdown();

    const UiState& ui() const { return ui_; }
    const std::string& why() const { return why_; }
    uint64_t frameNumber() const { return frame_; }
    int exitCode() const { return exitCode_; }

private:
    const std::chrono::steady_clock::time_point started_;
    const Args args_;
    std::vector<std::string> importWarnings_; // the first scene's
    GLFWwindow* window_ = nullptr;
    std::string why_; // the last failure's reason
    gl::ContextInfo info_;
    UiState ui_;
    GlErrors glErrors_;
    WindowInput input_;
    InputReader inputReader_;
    GpuTimer timer_;
    Loaded cur_;
    CameraController camera_;
    View initialView_;
    bool cameraMoved_ = false;
    glm::dvec3 sceneMin_{0.0}, sceneMax_{0.0};
    View frozenView_; // the view of the last cull: what freeze culling keeps
    ShaderWatch shaders_;
    bool shaderReload_ = false; // this rebuild is for changed shaders: say how it went
    RenderTarget target_;
    int fbw_ = 0, fbh_ = 0;
    SceneLoader loader_;
    bool showUi_;
    bool screenshotWritten_ = false; // the scripted --screenshot
    uint64_t frame_ = 0;
    std::chrono::steady_clock::time_point last_, fpsStart_;
    uint32_t fpsFrames_ = 0;
    double fps_ = 0.0;
    int exitCode_ = 0;
};

} // namespace breach::viewer
