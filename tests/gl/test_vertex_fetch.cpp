// The GPU-driven renderers' two vertex fetches read the same values, so they draw the same image: pulled from storage
// buffers by gl_VertexID and the object index, or fetched as vertex attributes of one VAO (the pool's vertices, a UV
// per pool vertex, the object records as instanced attributes at baseInstance). Every test scene on this machine, the
// draw-path rungs, the CPU-command variant, shadows and lights, LOD levels and moving objects; and the
// combinations attributes cannot serve are refused at init.
#include "breach/assets/synthetic.h"
#include "breach/package/condition_geometry.h"
#include "breach/render/make_renderer.h"
#include "gl_test.h"

using namespace breach;
using namespace breach::test;

namespace {

class VertexFetchScenes : public GlTest, public ::testing::WithParamInterface<TestScene> {};
class VertexFetchCases : public GlTest {};

Image renderWith(const Scene& s, RenderRequest r, VertexFetch fetch) {
    r.options.vertexFetch = fetch;
    return render(s, r).image;
}

void expectSameImage(const Scene& s, const RenderRequest& r, const std::string& what) {
    const Image pulled = renderWith(s, r, VertexFetch::Pull), fetched = renderWith(s, r, VertexFetch::Attributes);
    ASSERT_FALSE(pulled.rgba.empty()) << what;
    const ImageDiff d = diffImages(pulled, fetched);
    EXPECT_EQ(d.differingPixels, 0u) << what << ": attributes against pulling, max diff " << d.maxDiff;
}

} // namespace

TEST_P(VertexFetchScenes, AttributesDrawWhatPullingDraws) {
    const TestScene& c = GetParam();
    const std::string spec = c.locate(c.path);
    if (spec.empty()) GTEST_SKIP() << c.path << " is not on this machine (../shared/scenes or assimp-testmodels)";
    const Scene scene = loadOrFail(spec, testSceneLights(c));
    RenderRequest r;
    r.renderer = "indirect";
    r.camera = c.camera;
    expectSameImage(scene, r, c.name);
}

INSTANTIATE_TEST_SUITE_P(Scenes, VertexFetchScenes, ::testing::ValuesIn(testScenes()),
                         [](const ::testing::TestParamInfo<TestScene>& i) { return testSceneParamName(i.param); });

TEST_F(VertexFetchCases, EveryRungAndTheCpuCommandsAnimatedWithLods) {
    const Scene s = everyBucketScene(600, 9, 3);
    struct Case {
        const char* renderer;
        DrawPath path;
    };
    for (const Case& k : {Case{"indirect", DrawPath::Mdi}, Case{"indirect", DrawPath::Mdic},
                          Case{"indirect", DrawPath::BaseInstance}, Case{"mdi-cpu", DrawPath::Mdi},
                          Case{"mdi-cpu", DrawPath::BaseInstance}}) {
        RenderRequest r;
        r.renderer = k.renderer;
        r.options.path = k.path;
        r.options.lodErrorPx = 2.0f; // coarser levels on the far objects (the indirect renderer's GPU cull picks them)
        r.camera = "gltf";
        r.frames = 3;
        r.animate = true;
        expectSameImage(s, r, std::string(k.renderer) + "/" + drawPathName(k.path));
    }
}

TEST_F(VertexFetchCases, WhatAttributesCannotServeIsRefused) {
    SyntheticParams p;
    p.objects = 10;
    const Scene s = makeSyntheticScene(p);
    World world(s);
    struct Case {
        const char* renderer;
        VertexFormatChoice format;
        const char* expect;
    };
    for (const Case& k : {Case{"indirect", VertexFormatChoice::Packed, "octahedral"},
                          Case{"instanced", VertexFormatChoice::Float32, "list"}}) {
        std::string why;
        auto r = makeRenderer(k.renderer, why);
        ASSERT_TRUE(r) << why;
        RenderOptions o;
        o.vertexFormat = k.format;
        o.vertexFetch = VertexFetch::Attributes;
        EXPECT_FALSE(r->init(world, o, why)) << k.renderer;
        EXPECT_NE(why.find(k.expect), std::string::npos) << why;
        // Auto falls back to pulling for them, wherever it would pick attributes.
        auto again = makeRenderer(k.renderer, why);
        o.vertexFetch = VertexFetch::Auto;
        ASSERT_TRUE(again->init(world, o, why)) << why;
        EXPECT_EQ(again->vertexFetchName(), "pull");
    }
}
