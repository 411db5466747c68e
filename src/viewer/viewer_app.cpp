// breach-viewer's start and end: the first scene, the window and its GL context, the debug output, the panel, the
// renderer and the camera; the teardown after the frame loop (viewer_frame.cpp).
#include "viewer_app.h"

#include "common/cli.h"

#include "breach/gl/debug.h"
#include "breach/gl/diagnostics.h"
#include "breach/render/make_renderer.h"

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

#include <cstdio>
#include <cstdlib>

namespace breach::viewer {

using cli::fail;

ViewerApp::ViewerApp(Args args, std::chrono::steady_clock::time_point started)
    : started_(started), args_(std::move(args)), loader_(args_.lights, args_.simplifyLods), showUi_(!args_.hideUi) {}

int ViewerApp::start() {
    if (int rc = loadFirstScene()) return rc;
    if (int rc = openWindow()) return rc;
    setUpPanel();
    installGlDebugOutput();
    installWindowInput(window_, input_);
    startImGui();

    timer_.create();
    cur_.world = std::make_unique<World>(*cur_.scene);
    describeScene(args_.scene);
    if (!makeRenderer()) return fail(3, "renderer " + ui_.renderer, why_);
    placeCamera(args_.camera);
    shaders_.start(std::getenv("BREACH_GLSL_DIR"));
    return 0;
}

int ViewerApp::loadFirstScene() {
    cur_.scene = std::make_unique<Scene>();
    ImportResult imported = loadInto(args_.scene, args_.lights, args_.simplifyLods, *cur_.scene);
    for (const std::string& w : imported.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!imported.ok) {
        std::fprintf(stderr, "error: %s\n", imported.error.c_str());
        return 2;
    }
    if (cur_.scene->objects.empty()) return fail(2, args_.scene, "the scene has no drawable objects");
    importWarnings_ = std::move(imported.warnings);
    return 0;
}

int ViewerApp::openWindow() {
    glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "warning: GLFW %d: %s\n", code, text); });
    if (!glfwInit()) return fail(3, "window", "GLFW could not initialise (no display?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, glDebugAsked(args_) ? GLFW_TRUE : GLFW_FALSE); // KHR_debug -> the log
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);     // high-DPI: window size in screen units, framebuffer in pixels
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(args_.width), int(args_.height), "breach", nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        return fail(3, "window", "no GL 4.5 core window could be created");
    }
    glfwMakeContextCurrent(window_);
    if (!gl::loadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress), why_)) {
        glfwTerminate();
        return fail(3, "GL", why_);
    }
    glfwSwapInterval(args_.vsync ? 1 : 0);
    info_ = gl::queryContextInfo();
    return 0;
}

void ViewerApp::setUpPanel() {
    ui_.echoLog = !args_.quiet;
    ui_.renderer = args_.renderer;
    ui_.options.shadows = args_.shadows;
    ui_.options.lodErrorPx = args_.lodErrorPx;
    ui_.options.cull = args_.cull;
    ui_.vsync = args_.vsync;
    ui_.gpuName = info_.renderer;
}

// The debug output's callback goes in whenever the context has debug output (a debug context): its messages go to
// the log, its errors to glErrors_ (exit code 3). Library warnings go to the log and stderr.
void ViewerApp::installGlDebugOutput() {
    const bool asked = glDebugAsked(args_);
    GLint contextFlags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &contextFlags);
    const bool glDebug = (contextFlags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0 &&
                         gl::installDebugOutput([this](const gl::DebugMessage& m) {
                             addLog(ui_, std::string(m.isError ? "GL error: " : "GL: ") + m.text);
                             if (m.isError) glErrors_.report(m.text);
                         });
    std::string debugWhy = args_.glDebug == 1   ? "--gl-debug on"
                           : args_.glDebug == 0 ? "--gl-debug off"
                           : kGlDebugDefault    ? kBuildKind
                                                : std::string(kBuildKind) + "; --gl-debug on turns it on";
    if (glDebug != asked)
        debugWhy = asked ? "asked for, but the context has no debug output" : "the driver's context has it anyway";
    addLog(ui_, std::string("GL debug output: ") + (glDebug ? "on" : "off") + " (" + debugWhy + ")");
    setWarningHandler([this](const std::string& w) {
        addLog(ui_, "warning: " + w);
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    });
    for (const std::string& w : importWarnings_) addLog(ui_, "warning: " + w);
}

void ViewerApp::startImGui() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini next to whatever the user runs from
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window_, true); // chains to our callbacks (installWindowInput)
    ImGui_ImplOpenGL3_Init("#version 450");
}

void ViewerApp::describeScene(const std::string& spec) {
    ui_.sceneName = spec;
    ui_.objects = cur_.scene->objects.size();
    ui_.meshes = cur_.scene->meshes.size();
    ui_.isSynthetic = spec.rfind("synthetic:", 0) == 0;
    if (ui_.isSynthetic) parseSyntheticSpec(spec.substr(10), ui_.synthetic, why_);
    ui_.cameraNames.clear(); // the panel's camera buttons: rebuilt here, when the scene changes, not per frame
    for (const Camera& c : cur_.scene->cameras) ui_.cameraNames.push_back(c.name.empty() ? "camera" : c.name);
}

bool ViewerApp::makeRenderer() {
    auto r = breach::makeRenderer(ui_.renderer, why_);
    if (!r || !r->init(*cur_.world, ui_.options, why_)) return false;
    cur_.renderer = std::move(r);
    cur_.view = std::make_unique<ViewGpu>("main", ui_.debug);
    cur_.loop = std::make_unique<FrameLoop>(*cur_.renderer, &timer_);
    cur_.report = FrameReport{};
    ui_.pathName = cur_.renderer->pathName();
    return true;
}

void ViewerApp::placeCamera(const std::string& cameraArg) {
    cur_.scene->worldBounds(sceneMin_, sceneMax_);
    camera_.setSceneRadius(0.5 * glm::length(sceneMax_ - sceneMin_));
    camera_.setBounds(sceneMin_, sceneMax_);
    std::string w;
    if (!makeViewFromArgument(cameraArg, *cur_.scene, args_.width, args_.height, initialView_, w)) {
        if (args_.cameraGiven) addLog(ui_, "warning: --camera " + cameraArg + ": " + w + "; framing the scene");
        makeViewFromArgument("auto", *cur_.scene, args_.width, args_.height, initialView_, w);
    }
    camera_.setFromView(initialView_);
    cameraMoved_ = false;
}

void ViewerApp::shutdown() {
    loader_.wait();
    cur_.loop.reset();
    cur_.view.reset();
    cur_.renderer.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window_);
    glfwTerminate();
}

} // namespace breach::viewer
