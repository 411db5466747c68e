// The renderer table (render/capabilities.h) and the checks made against it, without GL: every renderer name against
// a set of options, the verdict as the table says, each refusal naming its option; the name list is makeRenderer's.
#include "breach/render/capabilities.h"
#include "breach/render/command_source.h"
#include "breach/render/make_renderer.h"

#include <gtest/gtest.h>

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

using namespace breach;

namespace {

// One option set away from the defaults, and what the table says of it for a renderer.
struct OptionCase {
    std::string label, option; // the option the refusal must name
    std::function<void(RenderOptions&, GivenOptions&)> set;
    std::function<bool(const RendererCaps&)> accepted;
    // Where the refused option depends on the renderer (two options set): the one named first.
    std::function<std::string(const RendererCaps&)> optionFor = nullptr;
};

std::vector<OptionCase> optionCases() {
    std::vector<OptionCase> out;
    for (DrawPath p : {DrawPath::Auto, DrawPath::Mdic, DrawPath::Mdi, DrawPath::BaseInstance})
        out.push_back({std::string("--path ") + drawPathName(p), "--path",
                       [p](RenderOptions& o, GivenOptions& g) { o.path = p, g.path = true; },
                       [p](const RendererCaps& r) {
                           return r.pathOption && (p == DrawPath::Auto || (r.paths & optionBit(p)));
                       }});
    for (VertexFetch f : {VertexFetch::Auto, VertexFetch::Pull, VertexFetch::Attributes})
        out.push_back({std::string("--vertex-fetch ") + vertexFetchName(f), "--vertex-fetch",
                       [f](RenderOptions& o, GivenOptions& g) { o.vertexFetch = f, g.vertexFetch = true; },
                       [f](const RendererCaps& r) {
                           return r.fetchOption && (f == VertexFetch::Auto || (r.fetches & optionBit(f)));
                       }});
    for (VertexFormatChoice f : {VertexFormatChoice::Packed, VertexFormatChoice::Float32})
        out.push_back({std::string("--vertex-format ") + vertexFormatChoiceName(f), "--vertex-format",
                       [f](RenderOptions& o, GivenOptions& g) { o.vertexFormat = f, g.vertexFormat = true; },
                       [f](const RendererCaps& r) { return r.poolOptions && (r.vertexFormats & optionBit(f)); }});
    for (TextureChoice t : {TextureChoice::Auto, TextureChoice::Arrays, TextureChoice::Bindless})
        out.push_back({std::string("--textures ") + textureChoiceName(t), "--textures",
                       [t](RenderOptions& o, GivenOptions& g) { o.textures = t, g.textures = true; },
                       [t](const RendererCaps& r) { return r.poolOptions && (r.textures & optionBit(t)); }});
    for (CullMode c : {CullMode::None, CullMode::Frustum, CullMode::Occlusion})
        out.push_back({std::string("--cull ") + cullModeName(c), "--cull", [c](RenderOptions& o, GivenOptions&) { o.cull = c; },
                       [c](const RendererCaps& r) { return (r.culls & optionBit(c)) != 0; }});
    for (float px : {0.0f, 1.0f, 4.0f})
        out.push_back({"--lod-error-px " + std::to_string(px), "--lod-error-px",
                       [px](RenderOptions& o, GivenOptions& g) { o.lodErrorPx = px, g.lodErrorPx = true; },
                       [](const RendererCaps& r) { return r.lod; }});
    // Attributes read the float32 pool: packed with attributes is nobody's.
    out.push_back({"--vertex-format packed --vertex-fetch attributes", "--vertex-fetch",
                   [](RenderOptions& o, GivenOptions& g) {
                       o.vertexFormat = VertexFormatChoice::Packed, o.vertexFetch = VertexFetch::Attributes;
                       g.vertexFormat = g.vertexFetch = true;
                   },
                   [](const RendererCaps&) { return false; },
                   // the direct renderer has neither option: --vertex-format is the first it refuses
                   [](const RendererCaps& r) { return std::string(r.poolOptions ? "--vertex-fetch" : "--vertex-format"); }});
    // Options no renderer refuses.
    out.push_back({"--shadows off --shadow-atlas 1024", "", [](RenderOptions& o, GivenOptions&) {
                       o.shadows = false, o.shadowAtlasSize = 1024;
                   },
                   [](const RendererCaps&) { return true; }});
    return out;
}

} // namespace

TEST(Capabilities, TheNameListIsTheFiveRenderersInOrder) {
    std::vector<std::string> names;
    for (const RendererCaps& r : rendererTable()) {
        names.push_back(r.name);
        EXPECT_NE(std::string(r.description), "") << r.name;
        EXPECT_EQ(findRenderer(r.name), &r);
        EXPECT_TRUE(r.pointSpotLights) << r.name;
    }
    EXPECT_EQ(names, (std::vector<std::string>{"direct", "indirect", "mdi-cpu", "instanced", "expand"}));
    EXPECT_EQ(findRenderer("fancy"), nullptr);
    EXPECT_EQ(rendererNames(), "direct, indirect, mdi-cpu, instanced, expand");
    EXPECT_EQ(rendererNames(" or "), "direct, indirect, mdi-cpu, instanced or expand");
    EXPECT_EQ(rendererNames("|", "|"), "direct|indirect|mdi-cpu|instanced|expand"); // breach-headless's usage
    EXPECT_EQ(joinNames({}, ", ", " or "), "");
    EXPECT_EQ(joinNames({"a"}, ", ", " or "), "a");
    EXPECT_EQ(joinNames({"a", "b", "c"}, ", ", " or "), "a, b or c");
}

// A renderer with --path but no rung to choose draws on its own rung, the table's (RendererCaps::rung): its command
// source resolves every --path to it. The others have none: their sources take the rung asked, auto their default.
TEST(Capabilities, SourcesDrawOnTheTablesOwnRung) {
    for (const RendererCaps& r : rendererTable())
        EXPECT_EQ(r.rung.path != DrawPath::Auto, r.pathOption && r.paths == 0) << r.name;
    EXPECT_EQ(findRenderer("expand")->rung.path, DrawPath::Mdic);
    EXPECT_EQ(findRenderer("instanced")->rung.path, DrawPath::Mdi);
    const struct {
        SourceKind kind;
        bool expand;
    } sources[] = {{SourceKind::Gpu, false}, {SourceKind::Gpu, true}, {SourceKind::CpuMdi, false},
                   {SourceKind::CpuInstanced, false}};
    gl::ContextInfo info;
    info.major = 4, info.minor = 6;
    for (const auto& k : sources) {
        const std::unique_ptr<CommandSource> source = makeCommandSource(k.kind, k.expand);
        const OwnRung own = findRenderer(source->name())->rung;
        for (DrawPath asked : {DrawPath::Auto, DrawPath::Mdic, DrawPath::Mdi, DrawPath::BaseInstance}) {
            const DrawPath expected = own.path != DrawPath::Auto ? own.path
                                      : asked == DrawPath::Auto ? source->defaultPath(info)
                                                                : asked;
            EXPECT_EQ(source->resolvePath(asked, info), expected) << source->name() << " " << drawPathName(asked);
        }
    }
}

TEST(Capabilities, TheNameListIsWhatMakeRendererAccepts) {
    // Creating a renderer makes no GL call (init does): no context is needed to ask the factory.
    for (const RendererCaps& r : rendererTable()) {
        std::string why;
        std::unique_ptr<Renderer> made = makeRenderer(r.name, why);
        ASSERT_NE(made, nullptr) << r.name << ": " << why;
        EXPECT_EQ(made->name(), std::string(r.name));
    }
    std::string why;
    EXPECT_EQ(makeRenderer("fancy", why), nullptr);
    EXPECT_EQ(why, "unknown renderer 'fancy' (direct, indirect, mdi-cpu, instanced, expand)");
    EXPECT_EQ(makeRenderer("", why), nullptr);
}

TEST(Capabilities, EveryRendererTakesTheDefaults) {
    for (const RendererCaps& r : rendererTable()) {
        EXPECT_EQ(validate(r.name, RenderOptions{}), "") << r.name;
        EXPECT_EQ(validateScene(r.name, RenderOptions{}, /*sceneCastsShadows=*/false), "") << r.name;
        EXPECT_EQ(validateOnDriver(r.name, DrawPath::Mdic, DriverFacts{}), "") << r.name;
    }
}

TEST(Capabilities, EachVerdictIsTheTablesAndEachRefusalNamesItsOption) {
    int refused = 0, accepted = 0;
    for (const RendererCaps& r : rendererTable())
        for (const OptionCase& c : optionCases()) {
            SCOPED_TRACE(std::string(r.name) + " " + c.label);
            RenderOptions o;
            GivenOptions given;
            c.set(o, given);
            const std::string e = validate(r.name, o, given);
            if (c.accepted(r)) {
                EXPECT_EQ(e, "");
                ++accepted;
            } else {
                ASSERT_NE(e, "");
                const std::string option = c.optionFor ? c.optionFor(r) : c.option;
                EXPECT_EQ(e.rfind(option + ": ", 0), 0u) << e;
                EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
                ++refused;
            }
        }
    EXPECT_GT(refused, 20);
    EXPECT_GT(accepted, 40);
}

TEST(Capabilities, WithoutTheCommandLineOnlyValuesOtherThanTheDefaultsCount) {
    // What a renderer's init sees: no GivenOptions. The direct renderer takes the defaults it has no option for, and
    // any LOD bound (it draws level 0; the viewer keeps its bound across a switch of renderer).
    RenderOptions o;
    o.lodErrorPx = 4.0f;
    for (const RendererCaps& r : rendererTable()) EXPECT_EQ(validate(r.name, o), "") << r.name;
    GivenOptions given;
    given.path = true;
    EXPECT_EQ(validate("direct", RenderOptions{}, given).rfind("--path: the direct renderer", 0), 0u);
    o = {};
    o.path = DrawPath::Mdi;
    EXPECT_EQ(validate("direct", o).rfind("--path: the direct renderer", 0), 0u);
    EXPECT_EQ(validate("instanced", o).rfind("--path: instanced issues", 0), 0u);
    EXPECT_EQ(validate("mdi-cpu", o), "");
}

TEST(Capabilities, TheProgramsMessagesWordForWord) {
    auto with = [](auto set) {
        RenderOptions o;
        set(o);
        return o;
    };
    GivenOptions lod;
    lod.lodErrorPx = true;
    EXPECT_EQ(validate("fancy", {}), "--renderer: expected direct, indirect, mdi-cpu, instanced or expand, got 'fancy'");
    EXPECT_EQ(validate("direct", {}, lod),
              "--lod-error-px: LOD levels are chosen by the GPU cull of the indirect renderer; direct draws level 0");
    EXPECT_EQ(validate("direct", with([](RenderOptions& o) { o.cull = CullMode::Occlusion; })),
              "--cull: occlusion culling is a pass of the indirect renderer's GPU cull; direct culls the frustum only");
    EXPECT_EQ(validate("mdi-cpu", with([](RenderOptions& o) { o.path = DrawPath::Mdic; })),
              "--path: mdi-cpu writes its commands on the CPU and knows their count: it draws with mdi or "
              "baseinstance, not mdic");
    EXPECT_EQ(validate("direct", with([](RenderOptions& o) { o.vertexFormat = VertexFormatChoice::Packed; })),
              "--vertex-format: the direct renderer keeps float32 vertices per mesh; --vertex-format selects the "
              "GPU-driven renderers' mesh pool layout");
    EXPECT_EQ(validate("indirect", with([](RenderOptions& o) {
                           o.vertexFormat = VertexFormatChoice::Packed, o.vertexFetch = VertexFetch::Attributes;
                       })),
              "--vertex-fetch: attributes read the float32 pool; the packed pool's octahedral normals are decoded by "
              "pulling");
    EXPECT_EQ(validate("expand", with([](RenderOptions& o) { o.vertexFetch = VertexFetch::Attributes; })),
              "--vertex-fetch: expand finds the object from each expanded index in the vertex shader: it pulls (use "
              "pull or auto)");
}

TEST(Capabilities, SceneAndDriverChecks) {
    RenderOptions o;
    EXPECT_EQ(validateScene("expand", o, true),
              "--renderer expand: the scene's lights cast shadows and expand draws no shadow maps (it expands the main "
              "view's commands only): add --shadows off");
    for (const RendererCaps& r : rendererTable())
        EXPECT_EQ(validateScene(r.name, o, true).empty(), r.shadows) << r.name;
    o.shadows = false;
    EXPECT_EQ(validateScene("expand", o, true), "");

    DriverFacts noCount, noDrawId;
    noCount.indirectParameters = false;
    noDrawId.shaderDrawParameters = false;
    EXPECT_EQ(validateOnDriver("indirect", DrawPath::Mdic, noCount), "--path mdic needs GL 4.6 or GL_ARB_indirect_parameters");
    EXPECT_EQ(validateOnDriver("indirect", DrawPath::Mdi, noCount), "");
    EXPECT_EQ(validateOnDriver("expand", DrawPath::Mdic, noCount), ""); // compaction, no count draw
    EXPECT_EQ(validateOnDriver("indirect", DrawPath::Mdi, noDrawId),
              "--path mdi needs GL_ARB_shader_draw_parameters (use --path baseinstance)");
    EXPECT_EQ(validateOnDriver("indirect", DrawPath::BaseInstance, noDrawId), "");
    EXPECT_EQ(validateOnDriver("instanced", DrawPath::Mdi, noDrawId), ""); // plain instanced draws
    EXPECT_EQ(validateOnDriver("direct", DrawPath::Mdi, noDrawId), "");

    gl::ContextInfo info;
    info.major = 4, info.minor = 5;
    EXPECT_FALSE(driverFacts(info).indirectParameters);
    EXPECT_FALSE(driverFacts(info).shaderDrawParameters);
    info.extensions = {"GL_ARB_indirect_parameters", "GL_ARB_shader_draw_parameters"};
    EXPECT_TRUE(driverFacts(info).indirectParameters && driverFacts(info).shaderDrawParameters);
    info.extensions.clear();
    info.minor = 6;
    EXPECT_TRUE(driverFacts(info).indirectParameters && driverFacts(info).shaderDrawParameters);
}

namespace {

// Each value's name parses back to the value.
template <class E, class Name, class Parse>
void expectRoundTrips(std::initializer_list<E> values, Name name, Parse parse) {
    for (E v : values) {
        E back{};
        ASSERT_TRUE(parse(name(v), back)) << name(v);
        EXPECT_EQ(back, v) << name(v);
    }
}

} // namespace

TEST(Capabilities, EnumNamesRoundTripBesideTheirEnums) {
    expectRoundTrips({CullMode::None, CullMode::Frustum, CullMode::Occlusion}, cullModeName, parseCullMode);
    expectRoundTrips({DrawPath::Auto, DrawPath::Mdic, DrawPath::Mdi, DrawPath::BaseInstance}, drawPathName, parseDrawPath);
    expectRoundTrips({VertexFetch::Auto, VertexFetch::Pull, VertexFetch::Attributes}, vertexFetchName, parseVertexFetch);
    expectRoundTrips({VertexFormatChoice::Packed, VertexFormatChoice::Float32}, vertexFormatChoiceName,
                     parseVertexFormatChoice);
    expectRoundTrips({TextureChoice::Auto, TextureChoice::Arrays, TextureChoice::Bindless}, textureChoiceName,
                     parseTextureChoice);
    expectRoundTrips({DebugView::None, DebugView::Normals, DebugView::BaseColor, DebugView::Depth, DebugView::ObjectId,
                      DebugView::Uv, DebugView::LightTiles, DebugView::ShadowAtlas},
                     debugViewName, parseDebugView);
    CullMode c{};
    EXPECT_FALSE(parseCullMode("fast", c));
    EXPECT_EQ(cullModeChoices(), "none, frustum or occlusion");
    EXPECT_EQ(drawPathChoices(), "auto, mdic, mdi or baseinstance");
    EXPECT_EQ(vertexFetchChoices(), "auto, pull or attributes");
    EXPECT_EQ(vertexFormatChoices(), "packed or float32");
    EXPECT_EQ(textureChoices(), "auto, arrays or bindless");
    EXPECT_EQ(debugViewChoices(), "none, normals, basecolor, depth, objectid, uv, light-tiles or shadow-atlas");
}
