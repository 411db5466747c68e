// The options the programs share (breach-headless, breach-viewer, breach-bench): the renderer and its options, the
// backend, --shadows-style on/off. Each bad value is the one-line error of the CLI contract ("error: <option>: <why>",
// exit code 2); which options go with which renderer is render/capabilities.h's validate(). Header-only, as
// common/cli.h; the programs link the library.
#pragma once

#include "common/cli.h"
#include "common/defaults.h"

#include "breach/context/context.h"
#include "breach/render/capabilities.h"
#include "breach/render/renderer_types.h"

#include <cstdint>
#include <string>

namespace breach::cli {

// What the shared options set, at the programs' defaults.
struct RenderArgs {
    std::string renderer = defaults::kRenderer;
    RenderOptions render;
    GivenOptions given; // which of them the command line gave (validate refuses one the renderer does not take)
    DebugView debug = DebugView::None;
    context::Backend backend = context::Backend::Auto;
};

// parseRenderOption's answer for an option that is not one of these.
constexpr int kNotShared = -1;

// "on" or "off" into `on`: 0, or 2 after the error line.
inline int parseOnOff(const std::string& option, const std::string& value, bool& on) {
    if (value != "on" && value != "off") return fail(2, option, "expected on or off, got '" + value + "'");
    on = value == "on";
    return 0;
}

inline int parseBackendOption(const std::string& option, const std::string& value, context::Backend& out) {
    if (!context::parseBackend(value, out)) return fail(2, option, "expected auto, osmesa, egl or wgl, got '" + value + "'");
    return 0;
}

inline int parseCullOption(const std::string& option, const std::string& value, CullMode& out) {
    if (!parseCullMode(value, out)) return fail(2, option, "expected " + cullModeChoices() + ", got '" + value + "'");
    return 0;
}

inline int parseLodErrorPx(const std::string& option, const std::string& value, float& px) {
    double v = 0;
    if (!parseDecimal(value, 0.0, 1000.0, v)) return fail(2, option, "expected a number of pixels 0..1000, got '" + value + "'");
    px = float(v);
    return 0;
}

// One of the shared options with its value: 0, 2 after the error line, or kNotShared. Values are checked here;
// whether the renderer takes them is validate(a.renderer, a.render, a.given)'s, once every option is read.
inline int parseRenderOption(const std::string& option, const std::string& value, RenderArgs& a) {
    auto expected = [&](const std::string& choices) { return fail(2, option, "expected " + choices + ", got '" + value + "'"); };
    RenderOptions& r = a.render;
    if (option == "--renderer") {
        if (!findRenderer(value)) return fail(2, option, rendererExpected(value));
        a.renderer = value;
    } else if (option == "--backend") {
        return parseBackendOption(option, value, a.backend);
    } else if (option == "--cull") {
        return parseCullOption(option, value, r.cull);
    } else if (option == "--path") {
        if (!parseDrawPath(value, r.path)) return expected(drawPathChoices());
        a.given.path = true;
    } else if (option == "--debug") {
        if (!parseDebugView(value, a.debug)) return expected(debugViewChoices());
    } else if (option == "--vertex-fetch") {
        if (!parseVertexFetch(value, r.vertexFetch)) return expected(vertexFetchChoices());
        a.given.vertexFetch = true;
    } else if (option == "--vertex-format") {
        if (!parseVertexFormatChoice(value, r.vertexFormat)) return expected(vertexFormatChoices());
        a.given.vertexFormat = true;
    } else if (option == "--textures") {
        if (!parseTextureChoice(value, r.textures)) return expected(textureChoices());
        a.given.textures = true;
    } else if (option == "--shadows") {
        return parseOnOff(option, value, r.shadows);
    } else if (option == "--shadow-atlas") {
        if (!parseUint(value, 256, 16384, r.shadowAtlasSize) || (r.shadowAtlasSize & (r.shadowAtlasSize - 1)))
            return fail(2, option, "expected a power of two 256..16384, got '" + value + "'");
    } else if (option == "--lod-error-px") {
        a.given.lodErrorPx = true;
        return parseLodErrorPx(option, value, r.lodErrorPx);
    } else {
        return kNotShared;
    }
    return 0;
}

// validate() of what the shared options set: 0, or 2 after the error line ("error: <option>: <why>").
inline int validateRenderArgs(const RenderArgs& a) {
    const std::string e = validate(a.renderer, a.render, a.given);
    if (e.empty()) return 0;
    std::fprintf(stderr, "error: %s\n", e.c_str());
    return 2;
}

} // namespace breach::cli
