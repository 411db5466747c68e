// breach-viewer's command line.
#include "viewer_args.h"

#include "breach/render/capabilities.h"

#include "common/cli.h"
#include "common/lod_options.h"
#include "common/render_options_cli.h"

#include <string>
#include <vector>

namespace breach::viewer {

bool viewerOffers(const std::string& renderer) {
    // Every renderer of the table but expand (a benchmark comparison whose index streams need shadows off).
    return findRenderer(renderer) && renderer != "expand";
}

std::string viewerRendererNames(const char* last, const char* between) {
    std::vector<std::string> offered;
    for (const RendererCaps& r : rendererTable())
        if (viewerOffers(r.name)) offered.push_back(r.name);
    return joinNames(offered, between, last);
}

#if defined(BREACH_VIEWER_DEBUG_BUILD)
#define BREACH_VIEWER_BUILD_KIND "debug build"
const bool kGlDebugDefault = true;
#elif defined(BREACH_VIEWER_SANITIZE_BUILD)
#define BREACH_VIEWER_BUILD_KIND "sanitizer build"
const bool kGlDebugDefault = true;
#else
#define BREACH_VIEWER_BUILD_KIND "release build"
const bool kGlDebugDefault = false;
#endif
const char* const kBuildKind = BREACH_VIEWER_BUILD_KIND;

namespace {

// The usage text; the renderer names are those of the capability table the viewer offers.
std::string usage() {
    return "usage: breach-viewer [SCENE] [--scene SCENE] [--renderer " + viewerRendererNames("|", "|") + "]\n"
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
}

using cli::fail;

// The options without a value; false when k is none of them.
bool parseFlag(const std::string& k, Args& a) {
    bool* flag = k == "--hide-ui" ? &a.hideUi : k == "--freeze" ? &a.freeze : k == "--quiet" ? &a.quiet : nullptr;
    if (flag) *flag = true;
    return flag != nullptr;
}

// An option that takes a value (k, its value v): 0, or the exit code after the error line.
int parseValue(const std::string& k, const std::string& v, Args& a, bool& sceneGiven) {
    bool on = false;
    if (k == "--scene") {
        a.scene = v;
        sceneGiven = true;
    } else if (k == "--renderer") {
        if (!viewerOffers(v)) return fail(2, k, "expected " + viewerRendererNames() + ", got '" + v + "'");
        a.renderer = v;
    } else if (k == "--camera") {
        a.camera = v;
        a.cameraGiven = true;
    } else if (k == "--size") {
        if (!cli::parseSize(v, 16, 16384, a.width, a.height))
            return fail(2, k, "expected WxH with each side 16..16384, got '" + v + "'");
    } else if (k == "--vsync") {
        return cli::parseOnOff(k, v, a.vsync);
    } else if (k == "--gl-debug") {
        if (int rc = cli::parseOnOff(k, v, on)) return rc;
        a.glDebug = on ? 1 : 0;
    } else if (k == "--screenshot") {
        a.screenshot = v;
    } else if (k == "--frames") {
        if (!cli::parseUint(v, 1, 1000000, a.frames))
            return fail(2, k, "expected a whole number 1..1000000, got '" + v + "'");
    } else if (k == "--drop") {
        a.drop = v;
    } else if (k == "--lights") {
        a.lights = v;
    } else if (k == "--shadows") { // the options breach-headless shares, read as it reads them
        return cli::parseOnOff(k, v, a.shadows);
    } else if (k == "--lod-error-px") {
        return cli::parseLodErrorPx(k, v, a.lodErrorPx);
    } else if (k == "--cull") {
        return cli::parseCullOption(k, v, a.cull);
    } else if (k == "--simplify-lods") {
        return cli::parseSimplifyLods(k, v, a.simplifyLods);
    } else if (k == "--then-camera") {
        a.thenCamera = v;
    } else {
        return fail(2, "arguments", "unknown argument '" + k + "'");
    }
    return 0;
}

} // namespace

int parseArgs(int argc, char** argv, Args& a) {
    bool sceneGiven = false;
    auto flag = [&](const std::string& k) { return parseFlag(k, a); };
    auto scene = [&](const std::string& k) { // SCENE: the one argument that is no option
        if (sceneGiven) return fail(2, "arguments", "more than one scene: '" + k + "'");
        a.scene = k;
        sceneGiven = true;
        return 0;
    };
    auto option = [&](const std::string& k, const std::string& v) { return parseValue(k, v, a, sceneGiven); };
    if (int rc = cli::readArgs(argc, argv, usage(), flag, scene, option)) return rc;
    if (!a.screenshot.empty() && a.frames == 0) a.frames = 1;
    if (a.frames && a.screenshot.empty()) return fail(2, "--frames", "is for scripted runs: give --screenshot too");
    // The renderer's verdict on the options it is created with, as breach-headless asks for it.
    cli::RenderArgs r;
    r.renderer = a.renderer;
    r.render.cull = a.cull;
    r.render.shadows = a.shadows;
    r.render.lodErrorPx = a.lodErrorPx;
    return cli::validateRenderArgs(r);
}

} // namespace breach::viewer
