// breach-viewer: the interactive front end. A GLFW window with a GL 4.5 core context, the library's frame loop
// drawing the scene into an offscreen target (the same sRGB target breach-headless reads back, so a screenshot
// is the headless frame), a blit to the window, and a Dear ImGui panel on top. Exit codes as breach-headless:
// 0 success (also after SIGINT/SIGTERM, which close the window), 2 bad input or arguments, 3 no usable window or
// GL context, or a GL error reported by the debug output.
#include "camera_control.h"
#include "common/cli.h"
#include "viewer_ui.h"

#include "breach/package/condition_geometry.h"
#include "breach/assets/lights_json.h"
#include "breach/assets/scene_source.h"
#include "breach/gl/debug.h"
#include "breach/gl/diagnostics.h"
#include "breach/gl/loader.h"
#include "breach/image/image.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/debug_lines.h"
#include "breach/render/frame_loop.h"
#include "breach/render/make_renderer.h"
#include "breach/render/target.h"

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

#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <cstdlib>
#include <future>
#include <memory>
#include <string>

using namespace breach;
using namespace breach::viewer;

// SIGINT/SIGTERM: the handler only records the signal; the loop then closes the window as its close button does.
namespace {
volatile std::sig_atomic_t g_stopSignal = 0;
}
extern "C" void breachViewerOnStopSignal(int sig) { g_stopSignal = sig; }

namespace {

// GL debug output by default in Debug and sanitizer builds (src/viewer/CMakeLists.txt), off in others.
#if defined(BREACH_VIEWER_DEBUG_BUILD)
constexpr bool kGlDebugDefault = true;
#define BREACH_VIEWER_BUILD_KIND "debug build"
#elif defined(BREACH_VIEWER_SANITIZE_BUILD)
constexpr bool kGlDebugDefault = true;
#define BREACH_VIEWER_BUILD_KIND "sanitizer build"
#else
constexpr bool kGlDebugDefault = false;
#define BREACH_VIEWER_BUILD_KIND "release build"
#endif
const char* kBuildKind = BREACH_VIEWER_BUILD_KIND;

const char* kUsage =
    "usage: breach-viewer [SCENE] [--scene SCENE] [--renderer direct|indirect|mdi-cpu|instanced]\n"
    "         [--camera auto|gltf|eye=x,y,z,target=x,y,z[,yfov=DEG]] [--size WxH] [--vsync on|off]\n"
    "         [--gl-debug on|off] [--screenshot out.png --frames N] [--hide-ui] [--drop FILE] [--freeze]\n"
    "         [--then-camera CAMERA] [--lights lights.json] [--shadows on|off] [--lod-error-px X]\n"
    "         [--simplify-lods N] [--cull none|frustum|occlusion] [--quiet]\n"
    "  SCENE: file.gltf, file.glb, file.breach or synthetic:objects=N,meshes=M[,seed=S] (default: the demo scene)\n"
    "  --screenshot: after N frames write the scene (out.png) and the window with the panel (out.ui.png), exit;\n"
    "    if the window closes or SIGINT/SIGTERM arrives before frame N, both are written from the last shown frame\n"
    "  --gl-debug: a GL debug context, its KHR_debug messages in the log, exit code 3 if one was a GL error\n"
    "    (default: on in debug and sanitizer builds, off in release builds; this one is a " BREACH_VIEWER_BUILD_KIND ")\n"
    "  --quiet: the log's lines are not printed to stderr (by default each is, as 'breach-viewer: <line>')\n"
    "  SIGINT, SIGTERM: close the window as its close button does (exit code 0)\n"
    "  --drop FILE: open FILE after the first frame as a dropped file would be (scripted tests of drops)\n"
    "  --lights FILE: point/spot lights (and a sun) added to every scene opened (docs/lights.md)\n"
    "  --cull: occlusion (two-phase Hi-Z) needs --renderer indirect; the panel switches it live\n"
    "  --freeze: freeze culling after the first frame; --then-camera: look through CAMERA from the second frame\n"
    "    (scripted runs of freeze culling: the frozen frustum and what it kept, seen from elsewhere)\n";

const char* kDefaultScene = "synthetic:objects=32000,meshes=10,seed=1";

struct Args {
    std::string scene = kDefaultScene, renderer = "indirect", camera = "gltf", screenshot, drop, thenCamera, lights;
    uint32_t width = 1280, height = 720, frames = 0;
    bool vsync = true, hideUi = false, cameraGiven = false, freeze = false, quiet = false, shadows = true;
    float lodErrorPx = 1.0f;
    CullMode cull = CullMode::Frustum;
    uint32_t simplifyLods = 0;
    int glDebug = -1; // -1: the build's default, 0 off, 1 on
};

using cli::fail;
using cli::parseUint;

int parseArgs(int argc, char** argv, Args& a) {
    bool sceneGiven = false;
    for (int i = 1; i < argc; ++i) {
        std::string k = argv[i], v;
        auto value = [&]() {
            if (i + 1 >= argc) return false;
            v = argv[++i];
            return true;
        };
        if (k == "--help" || k == "-h") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else if (k == "--hide-ui") {
            a.hideUi = true;
        } else if (k == "--freeze") {
            a.freeze = true;
        } else if (k == "--quiet") {
            a.quiet = true;
        } else if (k.rfind("--", 0) != 0) {
            if (sceneGiven) return fail(2, "arguments", "more than one scene: '" + k + "'");
            a.scene = k;
            sceneGiven = true;
        } else if (!value()) {
            return fail(2, k, "needs a value");
        } else if (k == "--scene") {
            a.scene = v;
            sceneGiven = true;
        } else if (k == "--renderer") {
            if (v != "direct" && v != "indirect" && v != "mdi-cpu" && v != "instanced")
                return fail(2, k, "expected direct, indirect, mdi-cpu or instanced, got '" + v + "'");
            a.renderer = v;
        } else if (k == "--camera") {
            a.camera = v;
            a.cameraGiven = true;
        } else if (k == "--size") {
            if (!cli::parseSize(v, 16, 16384, a.width, a.height))
                return fail(2, k, "expected WxH with each side 16..16384, got '" + v + "'");
        } else if (k == "--vsync") {
            if (v != "on" && v != "off") return fail(2, k, "expected on or off, got '" + v + "'");
            a.vsync = v == "on";
        } else if (k == "--gl-debug") {
            if (v != "on" && v != "off") return fail(2, k, "expected on or off, got '" + v + "'");
            a.glDebug = v == "on" ? 1 : 0;
        } else if (k == "--screenshot") {
            a.screenshot = v;
        } else if (k == "--frames") {
            if (!parseUint(v, 1, 1000000, a.frames)) return fail(2, k, "expected a whole number 1..1000000, got '" + v + "'");
        } else if (k == "--drop") {
            a.drop = v;
        } else if (k == "--lights") {
            a.lights = v;
        } else if (k == "--shadows") {
            if (v != "on" && v != "off") return fail(2, k, "expected on or off, got '" + v + "'");
            a.shadows = v == "on";
        } else if (k == "--lod-error-px") {
            double px = 0;
            if (!cli::parseDecimal(v, 0.0, 1000.0, px)) return fail(2, k, "expected a number of pixels 0..1000, got '" + v + "'");
            a.lodErrorPx = float(px);
        } else if (k == "--simplify-lods") {
            if (!parseUint(v, 1, geometry::kMaxLodLevels, a.simplifyLods))
                return fail(2, k, "expected a level count 1.." + std::to_string(geometry::kMaxLodLevels) + ", got '" + v + "'");
            if (!geometryConditioningAvailable())
                return fail(2, k, "LOD chains are built with meshoptimizer, which this build does not have (the Windows "
                                 "build: Debian ships no meshoptimizer source); use a package conditioned with LODs");
        } else if (k == "--cull") {
            if (!parseCullMode(v, a.cull)) return fail(2, k, "expected none, frustum or occlusion, got '" + v + "'");
        } else if (k == "--then-camera") {
            a.thenCamera = v;
        } else {
            return fail(2, "arguments", "unknown argument '" + k + "'");
        }
    }
    if (!a.screenshot.empty() && a.frames == 0) a.frames = 1;
    if (a.frames && a.screenshot.empty()) return fail(2, "--frames", "is for scripted runs: give --screenshot too");
    if (a.cull == CullMode::Occlusion && a.renderer != "indirect")
        return fail(2, "--cull", "occlusion culling is a pass of the indirect renderer's GPU cull; " + a.renderer +
                                     " culls the frustum only");
    return 0;
}

// Input gathered by the GLFW callbacks between two frames.
struct WindowInput {
    double wheel = 0.0;
    bool pressF = false, pressP = false, pressH = false;
    std::vector<std::string> dropped;
};

WindowInput* inputOf(GLFWwindow* w) { return static_cast<WindowInput*>(glfwGetWindowUserPointer(w)); }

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

bool makeRenderer(Loaded& l, UiState& ui, GpuTimer& timer, std::string& why) {
    auto r = breach::makeRenderer(ui.renderer, why);
    if (!r || !r->init(*l.world, ui.options, why)) return false;
    l.renderer = std::move(r);
    l.view = std::make_unique<ViewGpu>("main", ui.debug);
    l.loop = std::make_unique<FrameLoop>(*l.renderer, &timer);
    l.report = FrameReport{};
    ui.pathName = l.renderer->pathName();
    return true;
}

// A scene, with the --lights file added and, with --simplify-lods N, LOD chains built (to every scene the viewer
// opens, dropped ones included).
ImportResult loadInto(const std::string& spec, const std::string& lights, uint32_t simplifyLods, Scene& scene) {
    ImportResult r = loadScene(spec, scene);
    if (r.ok && simplifyLods > 0) {
        LodOptions lods;
        lods.levels = simplifyLods;
        buildLods(scene, lods);
    }
    if (r.ok && !lights.empty()) {
        ImportResult l = addLightsFile(lights, scene);
        if (!l.ok) {
            l.warnings.insert(l.warnings.begin(), r.warnings.begin(), r.warnings.end());
            scene = Scene{};
            return l;
        }
    }
    return r;
}

} // namespace

int main(int argc, char** argv) {
    const auto started = std::chrono::steady_clock::now();
    Args args;
    if (int rc = parseArgs(argc, argv, args)) return rc;
    std::signal(SIGINT, breachViewerOnStopSignal);
    std::signal(SIGTERM, breachViewerOnStopSignal);

    auto scene = std::make_unique<Scene>();
    ImportResult imported = loadInto(args.scene, args.lights, args.simplifyLods, *scene);
    for (const std::string& w : imported.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!imported.ok) {
        std::fprintf(stderr, "error: %s\n", imported.error.c_str());
        return 2;
    }
    if (scene->objects.empty()) return fail(2, args.scene, "the scene has no drawable objects");

    glfwSetErrorCallback([](int code, const char* text) { std::fprintf(stderr, "warning: GLFW %d: %s\n", code, text); });
    if (!glfwInit()) return fail(3, "window", "GLFW could not initialise (no display?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    const bool glDebugAsked = args.glDebug < 0 ? kGlDebugDefault : args.glDebug == 1;
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, glDebugAsked ? GLFW_TRUE : GLFW_FALSE); // KHR_debug -> the log
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);     // high-DPI: window size in screen units, framebuffer in pixels
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(int(args.width), int(args.height), "breach", nullptr, nullptr);
    if (!window) {
        glfwTerminate();
        return fail(3, "window", "no GL 4.5 core window could be created");
    }
    glfwMakeContextCurrent(window);
    std::string why;
    if (!gl::loadGL(reinterpret_cast<GLADloadfunc>(glfwGetProcAddress), why)) {
        glfwTerminate();
        return fail(3, "GL", why);
    }
    glfwSwapInterval(args.vsync ? 1 : 0);
    gl::ContextInfo info = gl::queryContextInfo();

    UiState ui;
    ui.echoLog = !args.quiet;
    ui.renderer = args.renderer;
    ui.options.shadows = args.shadows;
    ui.options.lodErrorPx = args.lodErrorPx;
    ui.options.cull = args.cull;
    ui.vsync = args.vsync;
    ui.gpuName = info.renderer;
    // The callback goes in whenever the context has debug output (a debug context): its errors make exit code 3.
    // Errors raised while the renderer is re-created wait in pendingGlErrors: if that build fails (a shader under
    // BREACH_GLSL_DIR that does not compile, which Mesa also reports as a GL error), they are its failure, shown
    // in the log while the previous renderer stays; if it succeeds they count as any other.
    uint64_t glErrors = 0;
    std::string lastGlError;
    bool rebuilding = false;
    std::vector<std::string> pendingGlErrors;
    auto countGlError = [&](const std::string& text) {
        ++glErrors;
        lastGlError = text;
        std::fprintf(stderr, "error: GL: %s\n", text.c_str());
    };
    GLint contextFlags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &contextFlags);
    const bool glDebug = (contextFlags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0 &&
                         gl::installDebugOutput([&](const gl::DebugMessage& m) {
                             addLog(ui, std::string(m.isError ? "GL error: " : "GL: ") + m.text);
                             if (!m.isError) return;
                             if (rebuilding) pendingGlErrors.push_back(m.text);
                             else countGlError(m.text);
                         });
    std::string debugWhy = args.glDebug == 1   ? "--gl-debug on"
                           : args.glDebug == 0 ? "--gl-debug off"
                           : kGlDebugDefault   ? kBuildKind
                                               : std::string(kBuildKind) + "; --gl-debug on turns it on";
    if (glDebug != glDebugAsked)
        debugWhy = glDebugAsked ? "asked for, but the context has no debug output" : "the driver's context has it anyway";
    addLog(ui, std::string("GL debug output: ") + (glDebug ? "on" : "off") + " (" + debugWhy + ")");
    setWarningHandler([&ui](const std::string& w) {
        addLog(ui, "warning: " + w);
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    });
    for (const std::string& w : imported.warnings) addLog(ui, "warning: " + w);

    WindowInput input;
    glfwSetWindowUserPointer(window, &input);
    glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) { inputOf(w)->wheel += dy; });
    glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int) {
        if (action != GLFW_PRESS) return;
        if (key == GLFW_KEY_F) inputOf(w)->pressF = true;
        if (key == GLFW_KEY_P) inputOf(w)->pressP = true;
        if (key == GLFW_KEY_H) inputOf(w)->pressH = true;
    });
    glfwSetDropCallback(window, [](GLFWwindow* w, int n, const char** paths) {
        for (int i = 0; i < n; ++i) inputOf(w)->dropped.push_back(paths[i]);
    });

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini next to whatever the user runs from
    ImGui::StyleColorsDark();
    ImGui_ImplGlfw_InitForOpenGL(window, true); // chains to our callbacks installed above
    ImGui_ImplOpenGL3_Init("#version 450");

    GpuTimer timer;
    timer.create();
    Loaded cur;
    cur.scene = std::move(scene);
    cur.world = std::make_unique<World>(*cur.scene);
    auto describeScene = [&](const std::string& spec) {
        ui.sceneName = spec;
        ui.objects = cur.scene->objects.size();
        ui.meshes = cur.scene->meshes.size();
        ui.isSynthetic = spec.rfind("synthetic:", 0) == 0;
        if (ui.isSynthetic) parseSyntheticSpec(spec.substr(10), ui.synthetic, why);
        ui.cameraNames.clear(); // the panel's camera buttons: rebuilt here, when the scene changes, not per frame
        for (const Camera& c : cur.scene->cameras) ui.cameraNames.push_back(c.name.empty() ? "camera" : c.name);
    };
    describeScene(args.scene);
    if (!makeRenderer(cur, ui, timer, why)) return fail(3, "renderer " + ui.renderer, why);

    // Until the user moves it, the camera is exactly the View breach-headless makes from the same --camera (so
    // a scripted screenshot equals the headless frame); the controller takes over from there.
    CameraController camera;
    View initialView;
    bool cameraMoved = false;
    glm::dvec3 mn, mx;
    auto placeCamera = [&](const std::string& cameraArg) {
        cur.scene->worldBounds(mn, mx);
        camera.setSceneRadius(0.5 * glm::length(mx - mn));
        camera.setBounds(mn, mx);
        std::string w;
        if (!makeViewFromArgument(cameraArg, *cur.scene, args.width, args.height, initialView, w)) {
            if (args.cameraGiven) addLog(ui, "warning: --camera " + cameraArg + ": " + w + "; framing the scene");
            makeViewFromArgument("auto", *cur.scene, args.width, args.height, initialView, w);
        }
        camera.setFromView(initialView);
        cameraMoved = false;
    };
    placeCamera(args.camera);

    DebugLines lines;
    if (!lines.create(why)) addLog(ui, "warning: debug lines: " + why);
    View frozenView;

    // Shader hot reload: with BREACH_GLSL_DIR set, a change under it re-creates the renderer from the files; when
    // they do not compile the running renderer stays and the error shows in the panel.
    const char* glslDir = std::getenv("BREACH_GLSL_DIR");
    std::map<std::string, std::filesystem::file_time_type> glslTimes;
    auto glslChanged = [&]() {
        if (!glslDir || !*glslDir) return false;
        bool changed = false;
        std::error_code ec;
        for (auto it = std::filesystem::recursive_directory_iterator(glslDir, ec);
             !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
            if (!it->is_regular_file(ec)) continue;
            auto t = it->last_write_time(ec);
            auto& known = glslTimes[it->path().string()];
            if (known != std::filesystem::file_time_type{} && known != t) changed = true;
            known = t;
        }
        return changed;
    };
    glslChanged();
    auto lastGlslCheck = std::chrono::steady_clock::now();
    bool shaderReload = false; // this rebuild is for changed shaders: say how it went

    RenderTarget target;
    int fbw = 0, fbh = 0;
    std::future<std::pair<ImportResult, std::unique_ptr<Scene>>> loading;
    std::string loadingName;
    auto startLoad = [&](const std::string& spec) {
        loadingName = spec;
        ui.status = "loading " + spec + " ...";
        loading = std::async(std::launch::async, [spec, lightsFile = args.lights, lods = args.simplifyLods] {
            auto s = std::make_unique<Scene>();
            ImportResult r = loadInto(spec, lightsFile, lods, *s);
            return std::make_pair(std::move(r), std::move(s));
        });
    };

    // Screenshot: the scene alone is the target (as breach-headless reads it); the window (back buffer, read before
    // the swap) is what the user sees.
    auto writeScreenshots = [&](const std::string& base) {
        std::string uiPath = base.size() > 4 && base.substr(base.size() - 4) == ".png"
                                 ? base.substr(0, base.size() - 4) + ".ui.png"
                                 : base + ".ui.png";
        Image sceneImg = target.readColor(), windowImg;
        windowImg.width = uint32_t(fbw);
        windowImg.height = uint32_t(fbh);
        std::vector<uint8_t> raw(size_t(fbw) * size_t(fbh) * 4);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadBuffer(GL_BACK);
        glReadPixels(0, 0, fbw, fbh, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        windowImg.rgba.resize(raw.size());
        const size_t row = size_t(fbw) * 4;
        for (int y = 0; y < fbh; ++y) std::copy_n(&raw[size_t(fbh - 1 - y) * row], row, &windowImg.rgba[size_t(y) * row]);
        for (size_t i = 3; i < windowImg.rgba.size(); i += 4) windowImg.rgba[i] = 255;
        bool ok = writePng(base, sceneImg, why) && writePng(uiPath, windowImg, why);
        addLog(ui, ok ? "wrote " + base + " and " + uiPath : "error: " + why);
        if (!ok) std::fprintf(stderr, "error: screenshot: %s\n", why.c_str());
        return ok;
    };

    bool showUi = !args.hideUi;
    bool screenshotWritten = false; // the scripted --screenshot
    uint64_t frame = 0;
    auto last = std::chrono::steady_clock::now(), fpsStart = last;
    uint32_t fpsFrames = 0;
    double fps = 0.0;
    int exitCode = 0;
    while (!glfwWindowShouldClose(window)) {
        glfwPollEvents();
        // Closed (its button, or SIGINT/SIGTERM): stop before drawing, so the target still holds the last shown frame.
        if (g_stopSignal) {
            addLog(ui, std::string(g_stopSignal == SIGINT ? "SIGINT" : "SIGTERM") + ": closing the window");
            glfwSetWindowShouldClose(window, GLFW_TRUE);
        }
        if (glfwWindowShouldClose(window)) break;
        auto now = std::chrono::steady_clock::now();
        double dt = std::chrono::duration<double>(now - last).count();
        last = now;

        // A scene finished loading (dropped file or rebuilt synthetic scene): swap it in, or say why not.
        if (loading.valid() && loading.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
            auto [result, s] = loading.get();
            for (const std::string& w : result.warnings) addLog(ui, "warning: " + w);
            if (!result.ok || s->objects.empty()) {
                std::string e = result.ok ? loadingName + ": the scene has no drawable objects" : result.error;
                ui.status = "error: " + e + " (the previous scene stays)";
                addLog(ui, "error: " + e);
                std::fprintf(stderr, "error: %s\n", e.c_str());
            } else {
                Loaded next;
                next.scene = std::move(s);
                next.world = std::make_unique<World>(*next.scene);
                std::swap(cur.scene, next.scene);
                std::swap(cur.world, next.world);
                if (makeRenderer(cur, ui, timer, why)) {
                    describeScene(loadingName);
                    placeCamera("auto");
                    ui.status.clear();
                    next.renderer.reset(); // the old scene's renderer goes with the old scene
                } else {
                    std::swap(cur.scene, next.scene); // keep the previous scene and its renderer
                    std::swap(cur.world, next.world);
                    ui.status = "error: renderer " + ui.renderer + ": " + why;
                    addLog(ui, ui.status);
                }
            }
        }
        for (const std::string& path : input.dropped) startLoad(path);
        input.dropped.clear();
        if (frame == 1 && !args.drop.empty()) startLoad(args.drop);
        if (frame == 1 && args.freeze) ui.freezeCulling = true;
        if (frame == 1 && !args.thenCamera.empty()) {
            View v;
            if (makeViewFromArgument(args.thenCamera, *cur.scene, uint32_t(fbw), uint32_t(fbh), v, why)) {
                camera.setFromView(v);
                initialView = v;
            } else {
                addLog(ui, "error: --then-camera: " + why);
                std::fprintf(stderr, "error: --then-camera: %s\n", why.c_str());
            }
        }

        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();

        // Input -> camera and commands.
        InputFrame in;
        double cx = 0, cy = 0;
        glfwGetCursorPos(window, &cx, &cy);
        static glm::dvec2 lastCursor(cx, cy);
        in.cursor = glm::dvec2(cx, cy);
        in.cursorDelta = in.cursor - lastCursor;
        lastCursor = in.cursor;
        in.wheel = input.wheel;
        in.left = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
        in.middle = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
        in.right = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
        in.shift = glfwGetKey(window, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
        in.forward = glfwGetKey(window, GLFW_KEY_W) == GLFW_PRESS;
        in.back = glfwGetKey(window, GLFW_KEY_S) == GLFW_PRESS;
        in.leftKey = glfwGetKey(window, GLFW_KEY_A) == GLFW_PRESS;
        in.rightKey = glfwGetKey(window, GLFW_KEY_D) == GLFW_PRESS;
        in.up = glfwGetKey(window, GLFW_KEY_E) == GLFW_PRESS;
        in.down = glfwGetKey(window, GLFW_KEY_Q) == GLFW_PRESS;
        in.pressedFrame = input.pressF || ui.frameScene;
        in.pressedScreenshot = input.pressP;
        in.pressedToggleUi = input.pressH;
        in.dt = dt;
        in.uiWantsMouse = showUi && ImGui::GetIO().WantCaptureMouse;
        in.uiWantsKeyboard = showUi && ImGui::GetIO().WantCaptureKeyboard;
        input = WindowInput{};
        ui.frameScene = false;
        int ww = 0, wh = 0;
        glfwGetWindowSize(window, &ww, &wh);
        const glm::dvec3 eyeBefore = camera.eye(), targetBefore = camera.target();
        Commands cmd = camera.update(in, glm::uvec2(std::max(ww, 1), std::max(wh, 1)));
        cameraMoved = cameraMoved || camera.eye() != eyeBefore || camera.target() != targetBefore;
        if (cmd.toggleUi) showUi = !showUi;

        // The target follows the framebuffer (pixels, not screen units: high-DPI).
        int nw = 0, nh = 0;
        glfwGetFramebufferSize(window, &nw, &nh);
        nw = std::max(nw, 1);
        nh = std::max(nh, 1);
        if (nw != fbw || nh != fbh) {
            fbw = nw;
            fbh = nh;
            if (!target.create(uint32_t(fbw), uint32_t(fbh), why)) {
                exitCode = fail(3, "target", why);
                break;
            }
        }

        if (std::chrono::duration<double>(now - lastGlslCheck).count() > 0.5) {
            lastGlslCheck = now;
            if (glslChanged()) {
                addLog(ui, "shaders changed under BREACH_GLSL_DIR: reloading at frame " + std::to_string(frame));
                ui.rebuildRenderer = true;
                shaderReload = true;
            }
        }
        if (showUi) drawPanel(ui, cur.report, fps);
        if (ui.selectCamera >= 0 && size_t(ui.selectCamera) < cur.scene->cameras.size()) {
            camera.setFromView(makeView(cur.scene->cameras[size_t(ui.selectCamera)], uint32_t(fbw), uint32_t(fbh)));
            cameraMoved = true;
        }
        ui.selectCamera = -1;
        if (ui.rebuildRenderer) {
            ui.rebuildRenderer = false;
            auto previous = std::move(cur.renderer);
            auto previousView = std::move(cur.view);
            auto previousLoop = std::move(cur.loop);
            rebuilding = true;
            const bool built = makeRenderer(cur, ui, timer, why);
            rebuilding = false;
            if (built)
                for (const std::string& e : pendingGlErrors) countGlError(e);
            pendingGlErrors.clear();
            if (!built) {
                while (!why.empty() && std::isspace(static_cast<unsigned char>(why.back()))) why.pop_back();
                ui.status = "error: " + ui.renderer + " (the previous renderer stays): " + why;
                addLog(ui, ui.status);
                cur.renderer = std::move(previous);
                cur.view = std::move(previousView);
                cur.loop = std::move(previousLoop);
            } else {
                ui.status.clear();
                if (shaderReload) addLog(ui, "shaders reloaded: the " + ui.renderer + " renderer was re-created");
            }
            shaderReload = false;
        }
        if (ui.rebuildScene) {
            ui.rebuildScene = false;
            startLoad("synthetic:objects=" + std::to_string(ui.synthetic.objects) +
                      ",meshes=" + std::to_string(ui.synthetic.meshes) + ",seed=" + std::to_string(ui.synthetic.seed));
        }
        glfwSwapInterval(ui.vsync ? 1 : 0);

        // The frame: the library's loop into our target, then the target onto the window.
        if (ui.animate) cur.world->animate(double(frame) / 60.0);
        cur.view->setDebugView(ui.debug);
        cur.view->setView(cameraMoved ? camera.view(uint32_t(fbw), uint32_t(fbh))
                                      : resizeView(initialView, uint32_t(fbw), uint32_t(fbh)));
        const bool cull = !ui.freezeCulling || cur.report.frames().empty();
        if (cull) frozenView = cur.view->view(); // the view of the last cull: what freeze culling keeps
        cur.report.add(cur.loop->render(*cur.world, frame, {{cur.view.get(), target.passTarget(), BucketMask::all(), cull}}));
        cur.loop->collect(cur.report, {cur.view.get()}, false);
        cur.report.keepLast(1000); // the graphs show the last 240, a written report the last 1000
        // Freeze culling: the frustum of the last cull, drawn from the moving camera.
        if (ui.freezeCulling)
            lines.draw(cur.view->view(), frustumEdges(frozenView, 0.5 * glm::length(mx - mn) + glm::length(frozenView.eye - 0.5 * (mn + mx))),
                       glm::vec4(1.0f, 0.85f, 0.1f, 1.0f), target.passTarget());
        glBlitNamedFramebuffer(target.framebuffer(), 0, 0, 0, fbw, fbh, 0, 0, fbw, fbh, GL_COLOR_BUFFER_BIT, GL_NEAREST);

        ImGui::Render();
        if (showUi) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

        if (ui.writeReport) {
            ui.writeReport = false;
            RunInfo run;
            run.scene = ui.sceneName;
            run.renderer = cur.renderer->name();
            run.backend = "GLFW window";
            run.glVersion = info.version;
            run.glRenderer = info.renderer;
            run.path = cur.renderer->pathName();
            run.width = uint32_t(fbw);
            run.height = uint32_t(fbh);
            run.animate = ui.animate;
            std::string path = "breach-report-" + std::to_string(frame) + ".json";
            addLog(ui, writeFileAtomically(path, cur.report.toJson(run), why) ? "wrote " + path : "error: " + why);
        }
        const bool lastScripted = args.frames && frame + 1 >= args.frames && !loading.valid();
        if (cmd.screenshot || lastScripted) {
            bool ok = writeScreenshots(args.screenshot.empty() ? "breach-" + std::to_string(frame) + ".png"
                                                               : args.screenshot);
            if (lastScripted) {
                exitCode = ok ? 0 : 2;
                screenshotWritten = true;
            }
        }
        glfwSwapBuffers(window);
        if (frame == 0) {
            const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
            char line[96];
            std::snprintf(line, sizeof line, "first frame shown, %.0f ms after start", ms);
            addLog(ui, line);
        }
        if (screenshotWritten) break;
        ++frame;
        ++fpsFrames;
        double since = std::chrono::duration<double>(now - fpsStart).count();
        if (since >= 1.0) {
            fps = fpsFrames / since;
            fpsFrames = 0;
            fpsStart = now;
        }
    }
    // --screenshot --frames N closed early (window closed, SIGINT/SIGTERM): the last shown frame is the screenshot.
    // The target still holds its scene (the loop stops before drawing); the window is drawn again from the target
    // and the panel's last draw data, as it was shown.
    if (!args.screenshot.empty() && !screenshotWritten && exitCode == 0) {
        if (frame == 0) {
            addLog(ui, "warning: closed before the first frame was shown: no screenshot written");
        } else {
            addLog(ui, "closed after " + std::to_string(frame) + " of " + std::to_string(args.frames) +
                           " frames: the screenshot is the last shown frame");
            glBlitNamedFramebuffer(target.framebuffer(), 0, 0, 0, fbw, fbh, 0, 0, fbw, fbh, GL_COLOR_BUFFER_BIT, GL_NEAREST);
            if (showUi) ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            exitCode = writeScreenshots(args.screenshot) ? 0 : 2;
        }
    }
    if (loading.valid()) loading.wait();
    cur.loop.reset();
    cur.view.reset();
    cur.renderer.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    if (exitCode == 0 && glErrors > 0) return fail(3, "GL", lastGlError);
    return exitCode;
}
