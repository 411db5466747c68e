// The renderer table and the checks made against it (capabilities.h).
#include "breach/render/capabilities.h"

namespace breach {

namespace {

constexpr uint32_t kAllFormats = optionBit(VertexFormatChoice::Packed) | optionBit(VertexFormatChoice::Float32);
constexpr uint32_t kAllTextures =
    optionBit(TextureChoice::Auto) | optionBit(TextureChoice::Arrays) | optionBit(TextureChoice::Bindless);
constexpr uint32_t kFrustumCulls = optionBit(CullMode::None) | optionBit(CullMode::Frustum);
// The renderers' own rungs (RendererCaps::rung). kChoosesRung: --path's (or, direct, none).
constexpr OwnRung kChoosesRung{};
// expand: the GPU cull's compacted commands, as on mdic, expanded and drawn one per bucket: the count stays on the
// GPU (no count draw). It needs draw parameters as it always has (issue #30 kept the verdict), though its vertex
// shader (EXPANDED_INDICES in glsl/indirect.vert) reads neither gl_DrawID nor gl_BaseInstance.
constexpr OwnRung kCompactedNoCount{DrawPath::Mdic, /*countDraw=*/false, /*drawParameters=*/true};
// instanced: plain instanced draws over mdi's ring, the object from the instance list (no count, no draw id).
constexpr OwnRung kPlainInstanced{DrawPath::Mdi, /*countDraw=*/false, /*drawParameters=*/false};

} // namespace

const std::vector<RendererCaps>& rendererTable() {
    static const std::vector<RendererCaps> table = {
        {"direct", "the reference: one glDrawElements per visible object after the CPU's double-precision cull",
         /*gpuCull=*/false, /*pathOption=*/false, 0, kChoosesRung, /*fetchOption=*/false, 0, /*poolOptions=*/false,
         optionBit(VertexFormatChoice::Float32), 0, kFrustumCulls, /*lod=*/false, /*shadows=*/true,
         /*pointSpotLights=*/true,
         "the direct renderer issues one glDrawElements per object; --path selects the GPU-driven renderer's "
         "multi-draw rung",
         "the direct renderer draws each mesh from its own vertex arrays; --vertex-fetch selects how the GPU-driven "
         "renderers read the mesh pool",
         "the direct renderer keeps float32 vertices per mesh; --vertex-format selects the GPU-driven renderers' mesh "
         "pool layout",
         "the direct renderer binds one texture per draw; --textures selects the GPU-driven renderers' texture path",
         nullptr},
        {"indirect", "the renderer proper: a compute cull writes the commands, one multi-draw per pipeline bucket",
         true, true, optionBit(DrawPath::Mdic) | optionBit(DrawPath::Mdi) | optionBit(DrawPath::BaseInstance),
         kChoosesRung, true,
         optionBit(VertexFetch::Pull) | optionBit(VertexFetch::Attributes), true, kAllFormats, kAllTextures,
         kFrustumCulls | optionBit(CullMode::Occlusion), true, true, true, nullptr, nullptr, nullptr, nullptr, nullptr},
        {"mdi-cpu", "benchmark comparison: the CPU culls and writes the commands, one multi-draw per bucket", false,
         true, optionBit(DrawPath::Mdi) | optionBit(DrawPath::BaseInstance), kChoosesRung, true,
         optionBit(VertexFetch::Pull) | optionBit(VertexFetch::Attributes), true, kAllFormats, kAllTextures,
         kFrustumCulls, false, true, true,
         "mdi-cpu writes its commands on the CPU and knows their count: it draws with mdi or baseinstance, not mdic",
         nullptr, nullptr, nullptr, nullptr},
        {"instanced", "benchmark comparison: the CPU culls and lists instances, one instanced draw per mesh", false,
         true, 0, kPlainInstanced, true, optionBit(VertexFetch::Pull), true, kAllFormats, kAllTextures, kFrustumCulls,
         false, true, true, "instanced issues one instanced draw per mesh: it has no multi-draw rung to choose",
         "instanced lists its instances' objects: attributes fetch the object at each command's baseInstance (use "
         "pull)",
         nullptr, nullptr, nullptr},
        {"expand", "the thesis's method: the GPU cull's objects expanded into one index stream per bucket", true, true,
         0, kCompactedNoCount, true, optionBit(VertexFetch::Pull), true, kAllFormats, kAllTextures, kFrustumCulls, true,
         /*shadows=*/false, true, "expand draws one index stream per bucket: it has no multi-draw rung to choose",
         "expand finds the object from each expanded index in the vertex shader: it pulls (use pull or auto)", nullptr,
         nullptr,
         "the scene's lights cast shadows and expand draws no shadow maps (it expands the main view's commands only): "
         "add --shadows off"},
    };
    return table;
}

const RendererCaps* findRenderer(const std::string& name) {
    for (const RendererCaps& r : rendererTable())
        if (name == r.name) return &r;
    return nullptr;
}

std::string rendererNames(const char* last, const char* between) {
    std::vector<std::string> names;
    for (const RendererCaps& r : rendererTable()) names.push_back(r.name);
    return joinNames(names, between, last);
}

std::string rendererExpected(const std::string& name) {
    return "expected " + rendererNames(" or ") + ", got '" + name + "'";
}

namespace {

std::string refused(const char* option, const std::string& why) { return std::string(option) + ": " + why; }

// A reason from the table, or what the renderer does take where the table has none for this case.
std::string reason(const char* why, const RendererCaps& r, const std::string& takes) {
    return why ? std::string(why) : std::string(r.name) + " takes " + takes;
}

} // namespace

std::string validate(const std::string& renderer, const RenderOptions& o, const GivenOptions& given) {
    const RendererCaps* r = findRenderer(renderer);
    if (!r) return refused("--renderer", rendererExpected(renderer));
    const RenderOptions defaults;
    // Options that are none of this renderer's: given (even at their defaults) or set, they are refused.
    if (!r->pathOption && (given.path || o.path != defaults.path))
        return refused("--path", reason(r->whyNoPath, *r, "no --path"));
    if (!r->poolOptions && (given.vertexFormat || o.vertexFormat != defaults.vertexFormat))
        return refused("--vertex-format", reason(r->whyNoVertexFormat, *r, "no --vertex-format"));
    if (!r->fetchOption && (given.vertexFetch || o.vertexFetch != defaults.vertexFetch))
        return refused("--vertex-fetch", reason(r->whyNoFetch, *r, "no --vertex-fetch"));
    if (!r->poolOptions && (given.textures || o.textures != defaults.textures))
        return refused("--textures", reason(r->whyNoTextures, *r, "no --textures"));
    if (given.lodErrorPx && !r->lod)
        return refused("--lod-error-px", "LOD levels are chosen by the GPU cull of the indirect renderer; " + renderer +
                                             " draws level 0");
    // Values its options do not take.
    if (r->pathOption && o.path != DrawPath::Auto && !(r->paths & optionBit(o.path)))
        return refused("--path", reason(r->whyNoPath, *r, std::string("no --path ") + drawPathName(o.path)));
    if (r->fetchOption && o.vertexFetch != VertexFetch::Auto && !(r->fetches & optionBit(o.vertexFetch)))
        return refused("--vertex-fetch",
                       reason(r->whyNoFetch, *r, std::string("no --vertex-fetch ") + vertexFetchName(o.vertexFetch)));
    if (o.vertexFetch == VertexFetch::Attributes && o.vertexFormat == VertexFormatChoice::Packed)
        return refused("--vertex-fetch", "attributes read the float32 pool; the packed pool's octahedral normals are "
                                         "decoded by pulling");
    if (r->poolOptions && !(r->vertexFormats & optionBit(o.vertexFormat)))
        return refused("--vertex-format", reason(nullptr, *r, std::string("no --vertex-format ") +
                                                                  vertexFormatChoiceName(o.vertexFormat)));
    if (r->poolOptions && !(r->textures & optionBit(o.textures)))
        return refused("--textures", reason(nullptr, *r, std::string("no --textures ") + textureChoiceName(o.textures)));
    if (!(r->culls & optionBit(o.cull)))
        return refused("--cull", "occlusion culling is a pass of the indirect renderer's GPU cull; " + renderer +
                                     " culls the frustum only");
    return "";
}

std::string validateScene(const std::string& renderer, const RenderOptions& options, bool sceneCastsShadows) {
    const RendererCaps* r = findRenderer(renderer);
    if (r && !r->shadows && options.shadows && sceneCastsShadows)
        return "--renderer " + renderer + ": " + reason(r->whyNoShadows, *r, "no shadow maps: add --shadows off");
    return "";
}

DriverFacts driverFacts(const gl::ContextInfo& info) {
    const bool gl46 = info.major > 4 || (info.major == 4 && info.minor >= 6);
    DriverFacts f;
    f.indirectParameters = gl46 || info.has("GL_ARB_indirect_parameters");
    f.shaderDrawParameters = gl46 || info.has("GL_ARB_shader_draw_parameters");
    return f;
}

std::string validateOnDriver(const std::string& renderer, DrawPath path, const DriverFacts& facts) {
    const RendererCaps* r = findRenderer(renderer);
    if (!r || !r->pathOption) return ""; // direct: no rung
    // A chosen rung's needs follow from the rung; a renderer's own rung states its own (OwnRung).
    const bool own = r->rung.path != DrawPath::Auto;
    const bool countDraw = own ? r->rung.countDraw : path == DrawPath::Mdic;
    const bool drawParameters = own ? r->rung.drawParameters : path != DrawPath::BaseInstance;
    const std::string rung = own ? r->name : drawPathName(path);
    if (countDraw && !facts.indirectParameters) return "--path " + rung + " needs GL 4.6 or GL_ARB_indirect_parameters";
    if (drawParameters && !facts.shaderDrawParameters)
        return "--path " + rung + " needs GL_ARB_shader_draw_parameters (use --path baseinstance)";
    return "";
}

} // namespace breach
