// breach-viewer's frame loop: a frame's steps (input, scenes that finished loading, the panel's requests, the
// library's frame into the target, the blit, the panel, reports and screenshots) and the screenshot of a scripted
// run closed early.
#include "viewer_app.h"

#include "screenshot.h"
#include "stop_signal.h"

#include "common/cli.h"

#include "breach/render/debug_lines.h"
#include "breach/render/view.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#if __has_include(<backends/imgui_impl_glfw.h>) // Debian: /usr/include/imgui/backends
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#else // vcpkg installs the backends beside imgui.h
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#endif
#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <csignal>
#include <cstdio>

namespace breach::viewer {

int ViewerApp::run() {
    last_ = std::chrono::steady_clock::now();
    fpsStart_ = last_;
    while (!glfwWindowShouldClose(window_))
        if (!frame()) break;
    screenshotAfterEarlyClose();
    shutdown();
    if (exitCode_ == 0 && glErrors_.count() > 0) return cli::fail(3, "GL", glErrors_.last());
    return exitCode_;
}

bool ViewerApp::frame() {
    if (closeRequested()) return false;
    const auto now = std::chrono::steady_clock::now();
    const double dt = std::chrono::duration<double>(now - last_).count();
    last_ = now;

    swapInLoadedScene();
    startRequestedLoads();
    applyScriptedSecondFrame();

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const Commands cmd = moveCamera(dt);
    if (!followFramebuffer()) return false;
    watchShaders(now);
    if (showUi_) drawPanel(ui_, cur_.report, fps_);
    applyPanel();

    drawScene();
    showTarget();
    ImGui::Render();
    showPanel();
    if (ui_.writeReport) writeReport();
    screenshotIfAsked(cmd);
    glfwSwapBuffers(window_);
    if (frame_ == 0) {
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started_).count();
        char line[96];
        std::snprintf(line, sizeof line, "first frame shown, %.0f ms after start", ms);
        addLog(ui_, line);
    }
    if (screenshotWritten_) return false;
    countFrame(now);
    return true;
}

// Closed (its button, or SIGINT/SIGTERM): stop before drawing, so the target still holds the last shown frame.
bool ViewerApp::closeRequested() {
    glfwPollEvents();
    if (const int sig = stopSignal()) {
        addLog(ui_, std::string(sig == SIGINT ? "SIGINT" : "SIGTERM") + ": closing the window");
        glfwSetWindowShouldClose(window_, GLFW_TRUE);
    }
    return glfwWindowShouldClose(window_);
}

// A scene finished loading (dropped file or rebuilt synthetic scene): swap it in, or say why not.
void ViewerApp::swapInLoadedScene() {
    if (!loader_.ready()) return;
    auto [result, s] = loader_.take();
    for (const std::string& w : result.warnings) addLog(ui_, "warning: " + w);
    if (!result.ok || s->objects.empty()) {
        std::string e = result.ok ? loader_.name() + ": the scene has no drawable objects" : result.error;
        ui_.status = "error: " + e + " (the previous scene stays)";
        addLog(ui_, "error: " + e);
        std::fprintf(stderr, "error: %s\n", e.c_str());
        return;
    }
    Loaded next;
    next.scene = std::move(s);
    next.world = std::make_unique<World>(*next.scene);
    std::swap(cur_.scene, next.scene);
    std::swap(cur_.world, next.world);
    if (makeRenderer()) {
        describeScene(loader_.name());
        placeCamera("auto");
        ui_.status.clear();
        next.renderer.reset(); // the old scene's renderer goes with the old scene
    } else {
        std::swap(cur_.scene, next.scene); // keep the previous scene and its renderer
        std::swap(cur_.world, next.world);
        ui_.status = "error: renderer " + ui_.renderer + ": " + why_;
        addLog(ui_, ui_.status);
    }
}

void ViewerApp::startLoad(const std::string& spec) {
    ui_.status = "loading " + spec + " ...";
    loader_.start(spec);
}

// Dropped files, and --drop after the first frame.
void ViewerApp::startRequestedLoads() {
    for (const std::string& path : input_.dropped) startLoad(path);
    input_.dropped.clear();
    if (frame_ == 1 && !args_.drop.empty()) startLoad(args_.drop);
}

// --freeze and --then-camera act from the second frame.
void ViewerApp::applyScriptedSecondFrame() {
    if (frame_ != 1) return;
    if (args_.freeze) ui_.freezeCulling = true;
    if (args_.thenCamera.empty()) return;
    View v;
    if (makeViewFromArgument(args_.thenCamera, *cur_.scene, uint32_t(fbw_), uint32_t(fbh_), v, why_)) {
        camera_.setFromView(v);
        initialView_ = v;
    } else {
        addLog(ui_, "error: --then-camera: " + why_);
        std::fprintf(stderr, "error: --then-camera: %s\n", why_.c_str());
    }
}

// Input -> camera and commands (what the panel captures is not the camera's).
Commands ViewerApp::moveCamera(double dt) {
    InputFrame in = inputReader_.read(window_, input_, dt);
    in.pressedFrame = in.pressedFrame || ui_.frameScene;
    in.uiWantsMouse = showUi_ && ImGui::GetIO().WantCaptureMouse;
    in.uiWantsKeyboard = showUi_ && ImGui::GetIO().WantCaptureKeyboard;
    ui_.frameScene = false;
    int ww = 0, wh = 0;
    glfwGetWindowSize(window_, &ww, &wh);
    const glm::dvec3 eyeBefore = camera_.eye(), targetBefore = camera_.target();
    const Commands cmd = camera_.update(in, glm::uvec2(std::max(ww, 1), std::max(wh, 1)));
    cameraMoved_ = cameraMoved_ || camera_.eye() != eyeBefore || camera_.target() != targetBefore;
    if (cmd.toggleUi) showUi_ = !showUi_;
    return cmd;
}

// The target follows the framebuffer (pixels, not screen units: high-DPI). False (exit code 3) when it cannot.
bool ViewerApp::followFramebuffer() {
    int nw = 0, nh = 0;
    glfwGetFramebufferSize(window_, &nw, &nh);
    nw = std::max(nw, 1);
    nh = std::max(nh, 1);
    if (nw == fbw_ && nh == fbh_) return true;
    fbw_ = nw;
    fbh_ = nh;
    if (target_.create(uint32_t(fbw_), uint32_t(fbh_), why_)) return true;
    exitCode_ = cli::fail(3, "target", why_);
    return false;
}

void ViewerApp::watchShaders(std::chrono::steady_clock::time_point now) {
    if (!shaders_.changedAt(now)) return;
    addLog(ui_, "shaders changed under BREACH_GLSL_DIR: reloading at frame " + std::to_string(frame_));
    ui_.rebuildRenderer = true;
    shaderReload_ = true;
}

// What the panel asked for this frame: a glTF camera, a new renderer, a new synthetic scene, vsync.
void ViewerApp::applyPanel() {
    if (ui_.selectCamera >= 0 && size_t(ui_.selectCamera) < cur_.scene->cameras.size()) {
        camera_.setFromView(makeView(cur_.scene->cameras[size_t(ui_.selectCamera)], uint32_t(fbw_), uint32_t(fbh_)));
        cameraMoved_ = true;
    }
    ui_.selectCamera = -1;
    if (ui_.rebuildRenderer) rebuildRenderer();
    if (ui_.rebuildScene) {
        ui_.rebuildScene = false;
        startLoad("synthetic:objects=" + std::to_string(ui_.synthetic.objects) +
                  ",meshes=" + std::to_string(ui_.synthetic.meshes) + ",seed=" + std::to_string(ui_.synthetic.seed));
    }
    glfwSwapInterval(ui_.vsync ? 1 : 0);
}

// The renderer again for the panel's settings (or changed shaders); when it cannot be made the previous one stays.
void ViewerApp::rebuildRenderer() {
    ui_.rebuildRenderer = false;
    auto previous = std::move(cur_.renderer);
    auto previousView = std::move(cur_.view);
    auto previousLoop = std::move(cur_.loop);
    glErrors_.beginRebuild();
    const bool built = makeRenderer();
    glErrors_.endRebuild(built);
    if (!built) {
        while (!why_.empty() && std::isspace(static_cast<unsigned char>(why_.back()))) why_.pop_back();
        ui_.status = "error: " + ui_.renderer + " (the previous renderer stays): " + why_;
        addLog(ui_, ui_.status);
        cur_.renderer = std::move(previous);
        cur_.view = std::move(previousView);
        cur_.loop = std::move(previousLoop);
    } else {
        ui_.status.clear();
        if (shaderReload_) addLog(ui_, "shaders reloaded: the " + ui_.renderer + " renderer was re-created");
    }
    shaderReload_ = false;
}

// The frame: the library's loop into the target; with freeze culling, the frustum of the last cull drawn from the
// moving camera (the renderer's overlay pass draws the view's debug lines).
void ViewerApp::drawScene() {
    if (ui_.animate) cur_.world->animate(double(frame_) / 60.0);
    cur_.view->setDebugView(ui_.debug);
    cur_.view->setView(cameraMoved_ ? camera_.view(uint32_t(fbw_), uint32_t(fbh_))
                                    : resizeView(initialView_, uint32_t(fbw_), uint32_t(fbh_)));
    const bool cull = !ui_.freezeCulling || cur_.report.frames().empty();
    if (cull) frozenView_ = cur_.view->view();
    std::vector<ViewGpu::LineSet> lines;
    if (ui_.freezeCulling) {
        const glm::dvec3 centre = 0.5 * (sceneMin_ + sceneMax_);
        const double farDistance = 0.5 * glm::length(sceneMax_ - sceneMin_) + glm::length(frozenView_.eye - centre);
        lines.push_back({frustumEdges(frozenView_, farDistance), glm::vec4(1.0f, 0.85f, 0.1f, 1.0f)});
    }
    cur_.view->setDebugLines(std::move(lines));
    cur_.report.add(cur_.loop->render(*cur_.world, frame_, {{cur_.view.get(), target_.passTarget(), BucketMask::all(), cull}}));
    cur_.loop->collect(cur_.report, {cur_.view.get()}, false);
    cur_.report.keepLast(1000); // the graphs show the last 240, a written report the last 1000
}

// The target onto the window.
void ViewerApp::showTarget() {
    glBlitNamedFramebuffer(target_.framebuffer(), 0, 0, 0, fbw_, fbh_, 0, 0, fbw_, fbh_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

// The panel's last draw data onto the window (when it is shown).
void ViewerApp::showPanel() {
    if (showUi_) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

// The panel's "write frame report": breach-report-<frame>.json in the working directory.
void ViewerApp::writeReport() {
    ui_.writeReport = false;
    RunInfo run;
    run.scene = ui_.sceneName;
    run.renderer = cur_.renderer->name();
    run.backend = "GLFW window";
    run.glVersion = info_.version;
    run.glRenderer = info_.renderer;
    run.path = cur_.renderer->pathName();
    run.width = uint32_t(fbw_);
    run.height = uint32_t(fbh_);
    run.animate = ui_.animate;
    const std::string path = "breach-report-" + std::to_string(frame_) + ".json";
    addLog(ui_, writeFileAtomically(path, cur_.report.toJson(run), why_) ? "wrote " + path : "error: " + why_);
}

// P, or the last frame of a scripted --screenshot --frames N run (which then ends: exit code 2 if not written).
void ViewerApp::screenshotIfAsked(const Commands& cmd) {
    const bool lastScripted = args_.frames && frame_ + 1 >= args_.frames && !loader_.busy();
    if (!cmd.screenshot && !lastScripted) return;
    const bool ok = writeScreenshots(args_.screenshot.empty() ? "breach-" + std::to_string(frame_) + ".png" : args_.screenshot,
                                     target_, fbw_, fbh_, ui_, why_);
    if (lastScripted) {
        exitCode_ = ok ? 0 : 2;
        screenshotWritten_ = true;
    }
}

// The frame count and the panel's frames per second (over the last second).
void ViewerApp::countFrame(std::chrono::steady_clock::time_point now) {
    ++frame_;
    ++fpsFrames_;
    const double since = std::chrono::duration<double>(now - fpsStart_).count();
    if (since >= 1.0) {
        fps_ = fpsFrames_ / since;
        fpsFrames_ = 0;
        fpsStart_ = now;
    }
}

// --screenshot --frames N closed early (window closed, SIGINT/SIGTERM): the last shown frame is the screenshot.
// The target still holds its scene (the loop stops before drawing); the window is drawn again from the target
// and the panel's last draw data, as it was shown.
void ViewerApp::screenshotAfterEarlyClose() {
    if (args_.screenshot.empty() || screenshotWritten_ || exitCode_ != 0) return;
    if (frame_ == 0) {
        addLog(ui_, "warning: closed before the first frame was shown: no screenshot written");
        return;
    }
    addLog(ui_, "closed after " + std::to_string(frame_) + " of " + std::to_string(args_.frames) +
                    " frames: the screenshot is the last shown frame");
    showTarget();
    showPanel();
    exitCode_ = writeScreenshots(args_.screenshot, target_, fbw_, fbh_, ui_, why_) ? 0 : 2;
}

} // namespace breach::viewer
