// breach-viewer's command line: the options with their defaults, the usage text, and the build's GL debug default
// (on in debug and sanitizer builds: src/viewer/CMakeLists.txt). Parsed strictly, as breach-headless (the same
// argument loop, common/cli.h, and the same parsing of the options they share, common/render_options_cli.h): a bad
// argument is the one-line error "error: <what>: <why>" and exit code 2.
#pragma once

#include "breach/render/renderer_types.h"
#include "common/defaults.h"

#include <cstdint>
#include <string>

namespace breach::viewer {

// GL debug output by default in Debug and sanitizer builds, off in others; kBuildKind names the build in the log.
extern const bool kGlDebugDefault;
extern const char* const kBuildKind;

// The renderers the viewer offers (--renderer, the panel): render/capabilities.h's table but expand.
bool viewerOffers(const std::string& renderer);
// Their names joined as joinNames joins them: "direct, indirect, mdi-cpu or instanced" by default.
std::string viewerRendererNames(const char* last = " or ", const char* between = ", ");

struct Args {
    std::string scene = "synthetic:objects=32000,meshes=10,seed=1"; // the demo scene
    std::string renderer = defaults::kRenderer, camera = defaults::kCamera, screenshot, drop, thenCamera, lights;
    uint32_t width = defaults::kWidth, height = defaults::kHeight, frames = 0;
    bool vsync = true, hideUi = false, cameraGiven = false, freeze = false, quiet = false, shadows = true;
    float lodErrorPx = 1.0f;
    CullMode cull = CullMode::Frustum;
    uint32_t simplifyLods = 0;
    int glDebug = -1; // -1: the build's default, 0 off, 1 on
};

// Whether the run asks for GL debug output: --gl-debug, else the build's default.
inline bool glDebugAsked(const Args& a) { return a.glDebug < 0 ? kGlDebugDefault : a.glDebug == 1; }

// 0, or the exit code after the error line. --help prints the usage on stdout and exits 0.
int parseArgs(int argc, char** argv, Args& a);

} // namespace breach::viewer
