// breach-headless: renders a scene without a window (OSMesa or EGL), writes the frame as PNG and a frame report.
// Exit codes: 0 success, 2 bad input or arguments ("error: <what>: <why>"), 3 no usable GL context.
#include "common/cli.h"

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
#include "breach/render/frame_loop.h"
#include "breach/render/make_renderer.h"
#include "breach/render/shadow_pass.h"
#include "breach/render/target.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

using namespace breach;

namespace {

const char* kUsage =
    "usage: breach-headless --scene <file.gltf|file.glb|file.breach|synthetic:objects=N,meshes=M[,seed=S][,lights=L]>\n"
    "         [--renderer direct|indirect|mdi-cpu|instanced|expand] [--backend auto|osmesa|egl|wgl] [--size WxH]\n"
    "         [--camera auto|gltf|eye=x,y,z,target=x,y,z[,yfov=DEG]] [--frames N] [--cull none|frustum|occlusion]\n"
    "         [--path auto|mdic|mdi|baseinstance] [--animate]\n"
    "         [--debug none|normals|basecolor|depth|objectid|uv|light-tiles|shadow-atlas]\n"
    "         [--vertex-format packed|float32] [--vertex-fetch auto|pull|attributes] [--textures auto|arrays|bindless]\n"
    "         [--lights lights.json]\n"
    "         [--shadows on|off] [--shadow-atlas N] [--lod-error-px X] [--simplify-lods N]\n"
    "         [--out frame.png] [--report report.json] [--quiet]\n";

struct Options {
    std::string scene, renderer = "direct", camera = "auto", out, report, lights;
    context::Backend backend = context::Backend::Auto;
    uint32_t width = 1280, height = 720, frames = 1;
    uint32_t simplifyLods = 0; // LOD chains built at load (0: the scene's own, a package's)
    RenderOptions render;
    DebugView debug = DebugView::None;
    bool animate = false, quiet = false;
    // Options given on the command line (not defaults): a renderer that cannot honour one is an error.
    bool vertexFetchGiven = false;
    bool pathGiven = false, vertexFormatGiven = false, texturesGiven = false, lodGiven = false;
};

using cli::fail;
using cli::parseUint;

// Returns 0 when parsed, else the exit code (after printing the error).
int parseArgs(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](std::string& v) {
            if (i + 1 >= argc) return false;
            v = argv[++i];
            return true;
        };
        std::string v;
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else if (a == "--animate") {
            o.animate = true;
        } else if (a == "--quiet") {
            o.quiet = true;
        } else if (a.rfind("--", 0) == 0 && !value(v)) {
            return fail(2, a, "needs a value");
        } else if (a == "--scene") {
            o.scene = v;
        } else if (a == "--renderer") {
            if (v != "direct" && v != "indirect" && v != "mdi-cpu" && v != "instanced" && v != "expand")
                return fail(2, a, "expected direct, indirect, mdi-cpu, instanced or expand, got '" + v + "'");
            o.renderer = v;
        } else if (a == "--backend") {
            if (!context::parseBackend(v, o.backend)) return fail(2, a, "expected auto, osmesa, egl or wgl, got '" + v + "'");
        } else if (a == "--size") {
            if (!cli::parseSize(v, 1, 16384, o.width, o.height))
                return fail(2, a, "expected WxH with each side 1..16384, got '" + v + "'");
        } else if (a == "--camera") {
            o.camera = v;
        } else if (a == "--frames") {
            if (!parseUint(v, 1, 1000000, o.frames)) return fail(2, a, "expected a whole number 1..1000000, got '" + v + "'");
        } else if (a == "--cull") {
            if (!parseCullMode(v, o.render.cull)) return fail(2, a, "expected none, frustum or occlusion, got '" + v + "'");
        } else if (a == "--path") {
            if (!parseDrawPath(v, o.render.path))
                return fail(2, a, "expected auto, mdic, mdi or baseinstance, got '" + v + "'");
            o.pathGiven = true;
        } else if (a == "--debug") {
            if (!parseDebugView(v, o.debug))
                return fail(2, a, "expected none, normals, basecolor, depth, objectid, uv, light-tiles or shadow-atlas, "
                                  "got '" + v + "'");
        } else if (a == "--vertex-fetch") {
            if (!parseVertexFetch(v, o.render.vertexFetch))
                return fail(2, a, "expected auto, pull or attributes, got '" + v + "'");
            o.vertexFetchGiven = true;
        } else if (a == "--vertex-format") {
            if (v == "packed") o.render.vertexFormat = VertexFormatChoice::Packed;
            else if (v == "float32") o.render.vertexFormat = VertexFormatChoice::Float32;
            else return fail(2, a, "expected packed or float32, got '" + v + "'");
            o.vertexFormatGiven = true;
        } else if (a == "--textures") {
            if (v == "auto") o.render.textures = TextureChoice::Auto;
            else if (v == "arrays") o.render.textures = TextureChoice::Arrays;
            else if (v == "bindless") o.render.textures = TextureChoice::Bindless;
            else return fail(2, a, "expected auto, arrays or bindless, got '" + v + "'");
            o.texturesGiven = true;
        } else if (a == "--shadows") {
            if (v == "on") o.render.shadows = true;
            else if (v == "off") o.render.shadows = false;
            else return fail(2, a, "expected on or off, got '" + v + "'");
        } else if (a == "--shadow-atlas") {
            if (!parseUint(v, 256, 16384, o.render.shadowAtlasSize) || (o.render.shadowAtlasSize & (o.render.shadowAtlasSize - 1)))
                return fail(2, a, "expected a power of two 256..16384, got '" + v + "'");
        } else if (a == "--lod-error-px") {
            double px = 0;
            if (!cli::parseDecimal(v, 0.0, 1000.0, px)) return fail(2, a, "expected a number of pixels 0..1000, got '" + v + "'");
            o.render.lodErrorPx = float(px);
            o.lodGiven = true;
        } else if (a == "--simplify-lods") {
            if (!parseUint(v, 1, geometry::kMaxLodLevels, o.simplifyLods))
                return fail(2, a, "expected a level count 1.." + std::to_string(geometry::kMaxLodLevels) + ", got '" + v + "'");
            if (!geometryConditioningAvailable())
                return fail(2, a, "LOD chains are built with meshoptimizer, which this build does not have (the Windows "
                                 "build: Debian ships no meshoptimizer source); use a package conditioned with LODs");
        } else if (a == "--lights") {
            o.lights = v; // docs/lights.md; read after the scene, before any GL
        } else if (a == "--out") {
            o.out = v;
        } else if (a == "--report") {
            o.report = v;
        } else {
            return fail(2, "arguments", "unknown argument '" + a + "'");
        }
    }
    if (o.scene.empty()) {
        return fail(2, "arguments", "--scene is required");
    }
    // Options the chosen renderer would silently ignore are refused instead.
    if (o.renderer == "direct") {
        if (o.pathGiven) return fail(2, "--path", "the direct renderer issues one glDrawElements per object; --path "
                                                   "selects the GPU-driven renderer's multi-draw rung");
        if (o.vertexFormatGiven)
            return fail(2, "--vertex-format", "the direct renderer keeps float32 vertices per mesh; --vertex-format "
                                              "selects the GPU-driven renderers' mesh pool layout");
        if (o.vertexFetchGiven)
            return fail(2, "--vertex-fetch", "the direct renderer draws each mesh from its own vertex arrays; "
                                             "--vertex-fetch selects how the GPU-driven renderers read the mesh pool");
        if (o.texturesGiven)
            return fail(2, "--textures", "the direct renderer binds one texture per draw; --textures selects the "
                                         "GPU-driven renderers' texture path");
    }
    if (o.lodGiven && o.renderer != "indirect" && o.renderer != "expand")
        return fail(2, "--lod-error-px", "LOD levels are chosen by the GPU cull of the indirect renderer; " + o.renderer +
                                             " draws level 0");
    if (o.renderer == "mdi-cpu" && o.render.path == DrawPath::Mdic)
        return fail(2, "--path", "mdi-cpu writes its commands on the CPU and knows their count: it draws with mdi or "
                                 "baseinstance, not mdic");
    if (o.renderer == "instanced" && o.pathGiven && o.render.path != DrawPath::Auto)
        return fail(2, "--path", "instanced issues one instanced draw per mesh: it has no multi-draw rung to choose");
    if (o.render.vertexFetch == VertexFetch::Attributes) {
        if (o.renderer == "instanced")
            return fail(2, "--vertex-fetch", "instanced lists its instances' objects: attributes fetch the object at each "
                                             "command's baseInstance (use pull)");
        if (o.renderer == "expand")
            return fail(2, "--vertex-fetch", "expand finds the object from each expanded index in the vertex shader: it "
                                             "pulls (use pull or auto)");
        if (o.render.vertexFormat == VertexFormatChoice::Packed)
            return fail(2, "--vertex-fetch", "attributes read the float32 pool; the packed pool's octahedral normals "
                                             "are decoded by pulling");
    }
    if (o.renderer == "expand" && o.pathGiven && o.render.path != DrawPath::Auto)
        return fail(2, "--path", "expand draws one index stream per bucket: it has no multi-draw rung to choose");
    if (o.render.cull == CullMode::Occlusion && o.renderer != "indirect")
        return fail(2, "--cull", "occlusion culling is a pass of the indirect renderer's GPU cull; " + o.renderer +
                                     " culls the frustum only");
    return 0;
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

    if (o.renderer == "expand" && o.render.shadows && sceneCastsShadows(scene))
        return fail(2, "--renderer expand", "the scene's lights cast shadows and expand draws no shadow maps (it expands "
                                            "the main view's commands only): add --shadows off");
    if (o.simplifyLods > 0) {
        // Chains at load (a package conditioned with --simplify-lods brings its own, which this replaces).
        stage.reset();
        LodOptions lods;
        lods.levels = o.simplifyLods;
        buildLods(scene, lods);
        startup.lods = stage.ms();
    }

    View view;
    std::string why;
    if (!makeViewFromArgument(o.camera, scene, o.width, o.height, view, why)) return fail(2, "--camera", why);

    stage.reset();
    auto glContext = context::createHeadlessContext(o.backend, /*debug=*/true, why);
    if (!glContext) return fail(3, std::string("backend ") + context::backendName(o.backend), why);
    gl::ContextInfo info = gl::queryContextInfo();
    gl::installDebugOutput([&](const gl::DebugMessage& m) {
        std::fprintf(stderr, "%s: GL: %s\n", m.isError ? "error" : "warning", m.text.c_str());
    });
    startup.context = stage.ms();

    stage.reset();
    const double shadersBefore = gl::programBuildMs();
    auto renderer = makeRenderer(o.renderer, why);
    if (!renderer) return fail(3, "--renderer " + o.renderer, why);
    RenderTarget target;
    if (!target.create(o.width, o.height, why)) return fail(2, "--size", why);

    World world(scene);
    if (!renderer->init(world, o.render, why)) return fail(3, std::string("renderer ") + renderer->name(), why);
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
    GpuTimer gpu;
    gpu.create();

    ViewGpu mainView("main", o.debug);
    mainView.setView(view);
    FrameLoop loop(*renderer, &gpu);
    FrameReport report;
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

    RunInfo run;
    run.scene = o.scene;
    run.renderer = renderer->name();
    run.backend = glContext->description();
    run.glVersion = info.version;
    run.glRenderer = info.renderer;
    run.cull = cullModeName(o.render.cull);
    run.path = renderer->pathName();
    run.width = o.width;
    run.height = o.height;
    run.animate = o.animate;
    run.lodErrorPx = o.renderer == "indirect" || o.renderer == "expand" ? o.render.lodErrorPx : 0.0f;
    if (!o.out.empty() && !writePng(o.out, frame, why)) return fail(2, "--out", why);
    if (!o.report.empty() && !writeFileAtomically(o.report, report.toJson(run), why)) return fail(2, "--report", why);
    if (!o.quiet) {
        std::printf("GL %s | %s | %s\n", info.version.c_str(), info.renderer.c_str(), glContext->description().c_str());
        std::printf("scene %s: %zu objects, %zu meshes, %zu materials, %zu textures, %llu triangles\n",
                    o.scene.c_str(), scene.objects.size(), scene.meshes.size(), scene.materials.size(),
                    scene.textures.size(), (unsigned long long)scene.triangleCount());
        glm::dvec3 mn, mx;
        scene.worldBounds(mn, mx);
        std::printf("bounds (%.3g, %.3g, %.3g) .. (%.3g, %.3g, %.3g); eye (%.4g, %.4g, %.4g)\n", mn.x, mn.y, mn.z, mx.x,
                    mx.y, mx.z, view.eye.x, view.eye.y, view.eye.z);
        std::fputs(report.toText(run).c_str(), stdout);
        if (!o.out.empty()) std::printf("wrote %s\n", o.out.c_str());
        if (!o.report.empty()) std::printf("wrote %s\n", o.report.c_str());
    }
    if (gl::debugErrorCount() > 0) return fail(3, "GL", gl::lastDebugError());
    return 0;
}
