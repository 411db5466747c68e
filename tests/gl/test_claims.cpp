// Claims the README makes about every renderer, tested on all four: objects with non-finite transforms are
// skipped with one warning per scene; --animate changes the frame and is deterministic; options a renderer
// cannot honour are refused at init, not ignored.
#include "gl_test.h"

#include "breach/assets/synthetic.h"
#include "breach/gl/diagnostics.h"
#include "breach/render/make_renderer.h"

#include <cmath>
#include <limits>

using namespace breach;
using namespace breach::test;

namespace {

Scene synthetic(uint32_t objects, uint32_t seed = 3) {
    SyntheticParams p;
    p.objects = objects;
    p.meshes = 10;
    p.seed = seed;
    return makeSyntheticScene(p);
}

const char* const kRenderers[] = {"direct", "indirect", "mdi-cpu", "instanced"};

class Claims : public GlTest, public ::testing::WithParamInterface<const char*> {};
class RendererOptions : public GlTest {};

} // namespace

TEST_P(Claims, NonFiniteTransformsAreSkippedWithOneWarningPerScene) {
    const std::string renderer = GetParam();
    Scene s = synthetic(300);
    // The same scene without the three objects: what the frame must look like.
    Scene without = s;
    const uint32_t bad[] = {5, 9, 17};
    for (int k = 2; k >= 0; --k) without.objects.erase(without.objects.begin() + bad[k]);
    s.objects[bad[0]].world[3][0] = std::numeric_limits<double>::quiet_NaN();
    s.objects[bad[1]].world[1][1] = std::numeric_limits<double>::infinity();
    s.objects[bad[2]].world[0][0] = 1e39; // finite as double, inf as float
    for (CullMode cull : {CullMode::None, CullMode::Frustum}) {
        SCOPED_TRACE(cull == CullMode::None ? "cull none" : "cull frustum");
        RenderRequest r;
        r.renderer = renderer;
        r.options.cull = cull;
        r.camera = "eye=0,30,120,target=0,0,0"; // auto would frame the NaN bounds
        r.frames = 3;                           // three frames, still one warning
        RenderResult expected = render(without, r);
        WarningCapture capture;
        RenderResult dirty = render(s, r);
        ASSERT_EQ(capture.warnings.size(), 1u) << "one warning per scene";
        EXPECT_NE(capture.warnings[0].find("3 object(s) have non-finite transforms"), std::string::npos)
            << capture.warnings[0];
        EXPECT_EQ(dirty.image.rgba, expected.image.rgba) << "the frame is the scene without those objects";
        if (cull == CullMode::None) EXPECT_EQ(dirty.counters.visible, s.objects.size() - 3);
        else EXPECT_EQ(dirty.counters.visible, expected.counters.visible);
    }
}

TEST_P(Claims, AnimateChangesTheFrameAndIsDeterministic) {
    const std::string renderer = GetParam();
    Scene s = synthetic(600);
    RenderRequest r;
    r.renderer = renderer;
    r.camera = "gltf";
    r.frames = 4;
    RenderResult still = render(s, r);
    r.animate = true;
    RenderResult a = render(s, r), b = render(s, r);
    EXPECT_EQ(a.image.rgba, b.image.rgba) << "two animated runs must draw the same frames";
    ImageDiff d = diffImages(still.image, a.image);
    // Every object turns about its own centre (World::animate): at frame 3, t = 0.05 s, a few percent of the
    // pixels change; far more than the handful a rounding difference could explain.
    EXPECT_GT(d.pixelsOver(8), uint64_t(still.image.width) * still.image.height / 100)
        << "the animated frame must differ from the static one";
}

INSTANTIATE_TEST_SUITE_P(Renderers, Claims, ::testing::ValuesIn(kRenderers), rendererParamName);

TEST_F(RendererOptions, OptionsARendererCannotHonourAreRefused) {
    Scene s = synthetic(20);
    World world(s);
    std::string why;
    struct Case {
        const char* renderer;
        RenderOptions options;
        const char* reason; // fragment of why
    };
    RenderOptions path, format, textures, mdic, baseInstance;
    path.path = DrawPath::Mdi;
    format.vertexFormat = VertexFormatChoice::Packed; // not the default
    textures.textures = TextureChoice::Arrays;
    mdic.path = DrawPath::Mdic;
    baseInstance.path = DrawPath::BaseInstance;
    const Case cases[] = {
        {"direct", path, "--path: the direct renderer"},
        {"direct", format, "--vertex-format: the direct renderer"},
        {"direct", textures, "--textures: the direct renderer"},
        {"mdi-cpu", mdic, "--path: mdi-cpu writes its commands on the CPU"},
        {"instanced", mdic, "--path: instanced issues one instanced draw per mesh"},
        {"instanced", baseInstance, "--path: instanced issues one instanced draw per mesh"},
    };
    for (const Case& c : cases) {
        auto r = makeRenderer(c.renderer, why);
        ASSERT_TRUE(r);
        why.clear();
        EXPECT_FALSE(r->init(world, c.options, why)) << c.renderer;
        EXPECT_NE(why.find(c.reason), std::string::npos) << c.renderer << ": " << why;
    }
    // What each does honour still works.
    auto r = makeRenderer("mdi-cpu", why);
    EXPECT_TRUE(r->init(world, baseInstance, why)) << why;
}
