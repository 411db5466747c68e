// What each renderer name supports, written down once: the name list (makeRenderer's, the programs' --renderer),
// the table of what each takes, and the checks every program and renderer makes of a RenderOptions against it.
// GL-free: the table and validate() are pure (unit-tested without a context); the driver's part is
// validateOnDriver(), from facts the caller read from its context.
#pragma once

#include "breach/gl/loader.h"
#include "breach/render/renderer_types.h"

#include <cstdint>
#include <string>
#include <vector>

namespace breach {

// One bit per enum value, for the table's sets.
template <class E>
constexpr uint32_t optionBit(E e) {
    return 1u << uint32_t(e);
}

// The one draw rung of a renderer that has none to choose (expand, instanced): what its command source resolves
// every --path to (render/command_source.h), and what its draws need of the driver (validateOnDriver). Its needs
// are stated, not derived from the rung: expand compacts as mdic does but draws without the count, instanced issues
// plain instanced draws on mdi's ring.
struct OwnRung {
    DrawPath path = DrawPath::Auto; // Auto: no rung of its own (it takes --path's, or, direct, has none)
    bool countDraw = false;         // glMultiDrawElementsIndirectCount: GL 4.6 or GL_ARB_indirect_parameters
    bool drawParameters = false;    // gl_DrawID, gl_BaseInstance: GL 4.6 or GL_ARB_shader_draw_parameters
};

struct RendererCaps {
    const char* name;        // makeRenderer's and --renderer's name
    const char* description; // one line
    bool gpuCull;            // culls on the GPU (else on the CPU, object by object)
    // --path: false where it is no option at all (given, even as auto, it is refused); else the rungs it takes
    // besides auto (DrawPath bits).
    bool pathOption;
    uint32_t paths;
    OwnRung rung; // where paths is 0 and pathOption true: the rung it always draws on
    // --vertex-fetch: false where it is no option; else the fetches it takes besides auto (VertexFetch bits).
    bool fetchOption;
    uint32_t fetches;
    // --vertex-format and --textures (the mesh pool's layout, the texture path): false where they are no options
    // (a given one is refused); else the values it takes (VertexFormatChoice, TextureChoice bits).
    bool poolOptions;
    uint32_t vertexFormats;
    uint32_t textures;
    uint32_t culls;          // CullMode bits
    bool lod;                // chooses LOD levels (RenderOptions::lodErrorPx); else draws level 0
    bool shadows;            // draws shadow maps for the lights that cast them
    bool pointSpotLights;    // shades point and spot lights
    // Why an option it does not take is refused (the one-line error's text after "<option>: "); null where the
    // option has no such case for it.
    const char* whyNoPath;
    const char* whyNoFetch;
    const char* whyNoVertexFormat;
    const char* whyNoTextures;
    const char* whyNoShadows;
};

// Every renderer, in the order the programs list them (direct, indirect, mdi-cpu, instanced, expand).
const std::vector<RendererCaps>& rendererTable();
// The renderer's row; null for a name that is none of them.
const RendererCaps* findRenderer(const std::string& name);
// The names joined for a message or a usage line (joinNames): `between` between them and `last` before the last one
// ("direct, indirect, mdi-cpu, instanced or expand" with " or "; "direct|indirect|...|expand" with "|", "|").
std::string rendererNames(const char* last = ", ", const char* between = ", ");
// --renderer's refusal of a name that is none of them: "expected direct, indirect, mdi-cpu, instanced or expand,
// got '<name>'".
std::string rendererExpected(const std::string& name);

// Which options a command line gave. An option given at its default value is still refused by a renderer for
// which it is no option (breach-headless --renderer direct --path auto). Without it (a renderer's init, the
// bench's variants) an option counts where its value is not the default; RenderOptions::lodErrorPx never does
// there (renderers without LOD draw level 0 whatever it says, and the viewer keeps it across renderer switches).
struct GivenOptions {
    bool path = false, vertexFetch = false, vertexFormat = false, textures = false, lodErrorPx = false;
};

// "" when `renderer` takes `options`, else the error text "<option>: <why>" (the programs print "error: " before
// it; exit code 2). An unknown renderer name is "--renderer: expected direct, ... or expand, got '<name>'".
std::string validate(const std::string& renderer, const RenderOptions& options, const GivenOptions& given = {});

// What the scene asks of the renderer: "" or "<option>: <why>" (expand with a scene whose lights cast shadows,
// unless shadows are off). The caller passes sceneCastsShadows(scene) (render/shadow_pass.h).
std::string validateScene(const std::string& renderer, const RenderOptions& options, bool sceneCastsShadows);

// The driver's facts the draw rungs depend on.
struct DriverFacts {
    bool indirectParameters = true;   // GL 4.6 or GL_ARB_indirect_parameters: the count draw (mdic)
    bool shaderDrawParameters = true; // GL 4.6 or GL_ARB_shader_draw_parameters: gl_DrawID, gl_BaseInstance
};
DriverFacts driverFacts(const gl::ContextInfo& info);

// "" or the renderer's init error for the rung it resolved (`path`: options.path, or what auto chose) on this
// driver: "--path mdic needs GL 4.6 or GL_ARB_indirect_parameters", "--path <rung> needs
// GL_ARB_shader_draw_parameters (use --path baseinstance)". A renderer with its own rung (RendererCaps::rung) is
// checked for that rung's needs, whatever `path` says, and named as the rung ("--path expand needs ...").
std::string validateOnDriver(const std::string& renderer, DrawPath path, const DriverFacts& facts);

} // namespace breach
