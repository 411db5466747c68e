// breach-headless: renders a scene without a window (OSMesa or EGL), writes the frame as PNG and a frame report.
// Exit codes: 0 success, 2 bad input or arguments ("error: <what>: <why>"), 3 no usable GL context.
#include "common/cli.h"
#include "common/defaults.h"
#include "common/lod_options.h"
#include "common/render_options_cli.h"

#include "breach/assets/lights_json.h"
#include "breach/assets/scene_source.h"
#include "breach/gl/debug.h"
#include "breach/gl/loader.h"
#include "breach/gl/shader.h"
#include "breach/image/image.h"
#include "breach/package/condition_geometry.h"
#include "breach/context/context.h"
#include "breach/profile/cpu_timer.h"
#include "breach/profile/frame_report.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/capabilities.h"
#include "breach/render/frame_loop.h"
#include "breach/render/make_renderer.h"
#include "breach/render/shadow_pass.h"
#include "breach/render/target.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace breach;

namespace {

// The usage text; the renderer names are the capability table's (render/capabilities.h).
std::string usage() {
    return "usage: breach-headless --scene <file.gltf|file.glb|file.breach|synthetic:objects=N,meshes=M[,seed=S][,lights=L]>\n"
           "         [--renderer " + rendererNames("|", "|") + "] [--backend auto|osmesa|egl|wgl] [--size WxH]\n"
           "         [--camera auto|gltf|eye=x,y,z,target=x,y,z[,yfov=DEG]] [--frames N] [--cull none|frustum|occlusion]\n"
           "         [--path auto|mdic|mdi|baseinstance] [--animate]\n"
           "         [--debug none|normals|basecolor|depth|objectid|uv|light-tiles|shadow-atlas]\n"
           "         [--vertex-format packed|float32] [--vertex-fetch auto|pull|attributes] [--textures auto|arrays|bindless]\n"
           "         [--lights lights.json]\n"
           "         [--shadows on|off] [--shadow-atlas N] [--lod-error-px X] [--simplify-lods N]\n"
           "         [--out frame.png] [--report report.json] [--quiet]\n"
           "  --renderer: default indirect (the renderer proper); direct is the reference the golden images hold\n"
           "  --camera: default gltf (the scene's first camera), auto (framing the scene) for a scene without one\n";
}

struct Options {
    std::string scene, camera = defaults::kCamera, out, report, lights;
    bool cameraGiven = false;
    cli::RenderArgs shared; // --renderer, its options, --debug, --backend (common/render_options_cli.h)
    uint32_t width = defaults::kWidth, height = defaults::kHeight, frames = 1;
    uint32_t simplifyLods = 0; // LOD chains built at load (0: the scene's own, a package's)
    bool animate = false, quiet = false;
};

using cli::fail;
using cli::parseUint;

int unknownArgument(const std::string& a) { return fail(2, "arguments", "unknown argument '" + a + "'"); }

// The options without a value; false when a is none of them.
bool parseFlag(const std::string& a, Options& o) {
    bool* flag = a == "--animate" ? &o.animate : a == "--quiet" ? &o.quiet : nullptr;
    if (flag) *flag = true;
    return flag != nullptr;
}

// An option with its value (a, v): 0, or the exit code after the error line.
int parseValue(const std::string& a, const std::string& v, Options& o) {
    if (int rc = cli::parseRenderOption(a, v, o.shared); rc != cli::kNotShared) return rc;
    if (a == "--scene") {
        o.scene = v;
    } else if (a == "--size") {
        if (!cli::parseSize(v, 1, 16384, o.width, o.height))
            return fail(2, a, "expected WxH with each side 1..16384, got '" + v + "'");
    } else if (a == "--camera") {
        o.camera = v;
        o.cameraGiven = true;
    } else if (a == "--frames") {
        if (!parseUint(v, 1, 1000000, o.frames)) return fail(2, a, "expected a whole number 1..1000000, got '" + v + "'");
    } else if (a == "--simplify-lods") {
        return cli::parseSimplifyLods(a, v, o.simplifyLods);
    } else if (a == "--lights") {
        o.lights = v; // docs/lights.md; read after the scene, before any GL
    } else if (a == "--out") {
        o.out = v;
    } else if (a == "--report") {
        o.report = v;
    } else {
        return unknownArgument(a);
    }
    return 0;
}

// Returns 0 when parsed, else the exit code (after printing the error).
int parseArgs(int argc, char** argv, Options& o) {
    auto flag = [&](const std::string& a) { return parseFlag(a, o); };
    auto option = [&](const std::string& a, const std::string& v) { return parseValue(a, v, o); };
    // The scene is --scene's: an argument that is no option is none of breach-headless's.
    if (int rc = cli::readArgs(argc, argv, usage(), flag, unknownArgument, option)) return rc;
    if (o.scene.empty()) {
        return fail(2, "arguments", "--scene is required");
    }
    // Options the chosen renderer would silently ignore are refused instead (render/capabilities.h).
    return cli::validateRenderArgs(o.shared);
}

// Writes the frame (out) and the report, each when its path is given, so that a run that fails leaves neither: both
// go to temporaries beside their paths (same folder, same file system) and are renamed into place only when both
// were written. On failure the temporaries are removed, and a rename that fails after the first removes the file the
// first put in place. false + what (the option) + why, naming the path the user gave.
bool writeOutputs(const std::string& out, const Image& frame, const std::string& reportPath, const std::string& json,
                  std::string& what, std::string& why) {
    const std::string suffix = ".partial-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
    const std::string outTmp = out + suffix, reportTmp = reportPath + suffix;
    auto named = [&](const std::string& tmp, const std::string& path, std::string w) { // the user's path, not tmp
        if (w.rfind(tmp, 0) == 0) w = path + w.substr(tmp.size());
        return w;
    };
    if (!out.empty() && !writePng(outTmp, frame, why)) {
        what = "--out";
        why = named(outTmp, out, why);
        return false;
    }
    struct Output {
        const std::string &path, &tmp;
        const char *option, *kind;
    };
    const Output outputs[2] = {{out, outTmp, "--out", "PNG"}, {reportPath, reportTmp, "--report", "report"}};
    // Undo after a failure at output k: the outputs before it were moved into place, the rest are temporaries.
    auto undo = [&](size_t k) {
        for (size_t j = 0; j < 2; ++j)
            if (!outputs[j].path.empty()) std::remove((j < k ? outputs[j].path : outputs[j].tmp).c_str());
    };
    if (!reportPath.empty() && !writeFileAtomically(reportTmp, json, why)) {
        undo(0);
        what = "--report";
        why = named(reportTmp, reportPath, why);
        return false;
    }
    for (size_t k = 0; k < 2; ++k) {
        const Output& o = outputs[k];
        if (o.path.empty() || std::rename(o.tmp.c_str(), o.path.c_str()) == 0) continue;
        undo(k);
        what = o.option;
        why = o.path + ": cannot move the written " + o.kind + " into place";
        return false;
    }
    return true;
}

// The scene (file, package or generator), its lights file, the renderer's verdict on it and --simplify-lods: 0 or
// the exit code after the one-line error.
int loadInputs(const Options& o, Scene& scene, StartupTimes& startup) {
    CpuTimer stage;
    ImportResult imported = loadScene(o.scene, scene);
    startup.open = stage.ms();
    for (const std::string& w : imported.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!imported.ok) {
        std::fprintf(stderr, "error: %s\n", imported.error.c_str());
        return 2;
    }
    if (scene.objects.empty()) return fail(2, o.scene, "the scene has no drawable objects");
    if (!o.lights.empty()) {
        stage.reset();
        ImportResult read = addLightsFile(o.lights, scene);
        startup.lights = stage.ms();
        if (!read.ok) {
            std::fprintf(stderr, "error: %s\n", read.error.c_str());
            return 2;
        }
    }
    const cli::RenderArgs& r = o.shared;
    if (const std::string e = validateScene(r.renderer, r.render, sceneCastsShadows(scene)); !e.empty()) {
        std::fprintf(stderr, "error: %s\n", e.c_str());
        return 2;
    }
    if (o.simplifyLods > 0) {
        // Chains at load (a package conditioned with --simplify-lods brings its own, which this replaces).
        stage.reset();
        cli::simplifyLods(scene, o.simplifyLods);
        startup.lods = stage.ms();
    }
    return 0;
}

// The renderer made and initialised for the scene, into startup's renderer/shaders/upload and pool fields: 0 or the
// exit code after the one-line error.
int initRenderer(const Options& o, const Scene& scene, World& world, std::unique_ptr<Renderer>& renderer,
                 RenderTarget& target, StartupTimes& startup) {
    const cli::RenderArgs& r = o.shared;
    std::string why;
    CpuTimer stage;
    const double shadersBefore = gl::programBuildMs();
    renderer = makeRenderer(r.renderer, why);
    if (!renderer) return fail(3, "--renderer " + r.renderer, why);
    if (!target.create(o.width, o.height, why)) return fail(2, "--size", why);
    if (!renderer->init(world, r.render, why)) return fail(3, std::string("renderer ") + renderer->name(), why);
    glFinish(); // the uploads done, not only queued: they belong to this stage, not to the first frame
    startup.renderer = stage.ms();
    startup.shaders = gl::programBuildMs() - shadersBefore;
    startup.upload = std::max(0.0, startup.renderer - startup.shaders);
    const Renderer::PoolUploads uploads = renderer->poolUploads();
    startup.poolMeshesStored = uploads.stored;
    startup.poolMeshesConverted = uploads.converted;
    size_t carried = 0;
    for (const Mesh& m : scene.meshes) carried += m.poolVertices.has_value();
    if (carried && uploads.converted)
        std::fprintf(stderr, "warning: %s: %zu meshes carry pool words in another vertex format than this run's; the mesh "
                             "pool encoded them from the floats (breach-condition --vertex-format picks the stored one)\n",
                     o.scene.c_str(), size_t(uploads.converted));
    return 0;
}

// --frames frames through the frame loop (the first one timed into startup), then every late result collected.
Image renderFrames(const Options& o, World& world, FrameLoop& loop, ViewGpu& mainView, const RenderTarget& target,
                   FrameReport& report, StartupTimes& startup, const CpuTimer& sinceStart) {
    CpuTimer stage;
    for (uint32_t f = 0; f < o.frames; ++f) {
        if (o.animate) world.animate(double(f) / 60.0);
        if (f == 0) stage.reset();
        report.add(loop.render(world, f, {{&mainView, target.passTarget()}}));
        if (f == 0) {
            glFinish(); // the first frame's pixels exist: what a one-frame CI run waits for (its readback follows)
            startup.firstFrame = stage.ms();
            startup.total = sinceStart.ms();
            report.setStartup(startup);
        }
        loop.collect(report, {&mainView}, false); // results of earlier frames, only those already available
    }
    Image frame = target.readColor();
    loop.collect(report, {&mainView}, true);
    return frame;
}

RunInfo runInfo(const Options& o, const Renderer& renderer, const context::HeadlessContext& glContext,
                const gl::ContextInfo& info) {
    const cli::RenderArgs& r = o.shared;
    RunInfo run;
    run.scene = o.scene;
    run.renderer = renderer.name();
    run.backend = glContext.description();
    run.glVersion = info.version;
    run.glRenderer = info.renderer;
    run.cull = cullModeName(r.render.cull);
    run.path = renderer.pathName();
    run.width = o.width;
    run.height = o.height;
    run.animate = o.animate;
    run.lodErrorPx = findRenderer(r.renderer)->lod ? r.render.lodErrorPx : 0.0f;
    return run;
}

void printSummary(const Options& o, const Scene& scene, const View& view, const gl::ContextInfo& info,
                  const context::HeadlessContext& glContext, const FrameReport& report, const RunInfo& run) {
    std::printf("GL %s | %s | %s\n", info.version.c_str(), info.renderer.c_str(), glContext.description().c_str());
    std::printf("scene %s: %zu objects, %zu meshes, %zu materials, %zu textures, %llu triangles\n", o.scene.c_str(),
                scene.objects.size(), scene.meshes.size(), scene.materials.size(), scene.textures.size(),
                (unsigned long long)scene.triangleCount());
    glm::dvec3 mn, mx;
    scene.worldBounds(mn, mx);
    std::printf("bounds (%.3g, %.3g, %.3g) .. (%.3g, %.3g, %.3g); eye (%.4g, %.4g, %.4g)\n", mn.x, mn.y, mn.z, mx.x,
                mx.y, mx.z, view.eye.x, view.eye.y, view.eye.z);
    std::fputs(report.toText(run).c_str(), stdout);
    if (!o.out.empty()) std::printf("wrote %s\n", o.out.c_str());
    if (!o.report.empty()) std::printf("wrote %s\n", o.report.c_str());
}

} // namespace

int main(int argc, char** argv) {
    // Startup is timed from here (the report's "startup"); what precedes main (exec, dynamic linking) is in the
    // whole-process time that bench/load-bench measures from outside.
    const CpuTimer sinceStart;
    StartupTimes startup;
    Options o;
    if (int rc = parseArgs(argc, argv, o)) return rc;
    Scene scene;
    if (int rc = loadInputs(o, scene, startup)) return rc;
    View view;
    std::string why;
    if (!defaults::startView(o.camera, o.cameraGiven, scene, o.width, o.height, view, why)) return fail(2, "--camera", why);

    CpuTimer stage;
    const cli::RenderArgs& r = o.shared;
    auto glContext = context::createHeadlessContext(r.backend, /*debug=*/true, why);
    if (!glContext) return fail(3, std::string("backend ") + context::backendName(r.backend), why);
    gl::ContextInfo info = gl::queryContextInfo();
    gl::installDebugOutput([&](const gl::DebugMessage& m) {
        std::fprintf(stderr, "%s: GL: %s\n", m.isError ? "error" : "warning", m.text.c_str());
    });
    startup.context = stage.ms();

    World world(scene);
    std::unique_ptr<Renderer> renderer;
    RenderTarget target;
    if (int rc = initRenderer(o, scene, world, renderer, target, startup)) return rc;
    GpuTimer gpu;
    gpu.create();
    ViewGpu mainView("main", r.debug);
    mainView.setView(view);
    FrameLoop loop(*renderer, &gpu);
    FrameReport report;
    const Image frame = renderFrames(o, world, loop, mainView, target, report, startup, sinceStart);
    const RunInfo run = runInfo(o, *renderer, *glContext, info);
    // A failed run writes nothing (writeOutputs).
    if (std::string what; !writeOutputs(o.out, frame, o.report, report.toJson(run), what, why)) return fail(2, what, why);
    if (!o.quiet) printSummary(o, scene, view, info, *glContext, report, run);
    if (gl::debugErrorCount() > 0) return fail(3, "GL", gl::lastDebugError());
    return 0;
}
