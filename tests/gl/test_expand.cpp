// The expand renderer (the thesis's draw method): the GPU cull's commands expanded into one index stream per bucket,
// one glDrawElementsIndirect each. Same cull, same vertex shader arithmetic, so the same image as the indirect
// renderer pulling its vertices: every test scene (shadow maps off: expand draws none), every pipeline bucket with
// blending order, LOD levels, motion; and the scenes it cannot serve are refused or warned about.
#include "breach/assets/synthetic.h"
#include "breach/package/condition_geometry.h"
#include "breach/render/make_renderer.h"
#include "gl_test.h"

using namespace breach;
using namespace breach::test;

namespace {

class ExpandScenes : public GlTest, public ::testing::WithParamInterface<TestScene> {};
class ExpandCases : public GlTest {};

void expectSameAsIndirect(const Scene& s, RenderRequest r, const std::string& what) {
    r.options.shadows = false;
    r.renderer = "indirect";
    r.options.vertexFetch = VertexFetch::Pull;
    const RenderResult indirect = render(s, r);
    r.renderer = "expand";
    r.options.vertexFetch = VertexFetch::Auto;
    const RenderResult expand = render(s, r);
    ASSERT_FALSE(indirect.image.rgba.empty()) << what;
    const ImageDiff d = diffImages(indirect.image, expand.image);
    EXPECT_EQ(d.differingPixels, 0u) << what << ": expand against indirect, max diff " << d.maxDiff;
    EXPECT_EQ(expand.counters.triangles, indirect.counters.triangles) << what;
    EXPECT_LE(expand.counters.drawCalls, uint64_t(kBucketCount)) << what << ": one indexed draw per bucket";
}

} // namespace

TEST_P(ExpandScenes, DrawsWhatIndirectDraws) {
    const TestScene& c = GetParam();
    const std::string spec = c.locate(c.path);
    if (spec.empty()) GTEST_SKIP() << c.path << " is not on this machine (../shared/scenes or assimp-testmodels)";
    const Scene scene = loadOrFail(spec, testSceneLights(c));
    RenderRequest r;
    r.camera = c.camera;
    expectSameAsIndirect(scene, r, c.name);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExpandScenes, ::testing::ValuesIn(testScenes()),
                         [](const ::testing::TestParamInfo<TestScene>& i) { return testSceneParamName(i.param); });

TEST_F(ExpandCases, EveryBucketLodsAndMotion) {
    const Scene s = everyBucketScene(600, 4, 3);
    RenderRequest r;
    r.camera = "gltf";
    r.frames = 3;
    r.animate = true;
    r.options.lodErrorPx = 2.0f;
    expectSameAsIndirect(s, r, "600 objects, every bucket, LOD at 2 px, animated");
    r.options.cull = CullMode::None;
    expectSameAsIndirect(s, r, "culling off");
}

TEST_F(ExpandCases, ScenesWhoseIndicesDoNotFitAreRefusedOrWarned) {
    // (slot << localBits) | vertex must fit 32 bits: a mesh of 2^17 vertices leaves 15 bits, 32 768 slots do not fit.
    Scene s;
    Mesh big;
    for (uint32_t i = 0; i < (1u << 17); ++i) big.positions.push_back(glm::vec3(float(i % 512), float(i / 512), 0.0f));
    big.indices = {0, 1, 512};
    computeBounds(big);
    s.meshes.push_back(big);
    s.materials.emplace_back();
    for (uint32_t i = 0; i < 32768; ++i) {
        Object o;
        o.mesh = 0;
        o.material = 0;
        o.world = glm::dmat4(1.0);
        s.objects.push_back(o);
    }
    World world(s);
    std::string why;
    RenderOptions o;
    o.shadows = false;
    auto r = makeRenderer("expand", why);
    ASSERT_TRUE(r) << why;
    EXPECT_FALSE(r->init(world, o, why));
    EXPECT_NE(why.find("do not fit one 32-bit index ((slot << 17) | vertex)"), std::string::npos) << why;
    // One object fewer than 2^15 fits.
    s.objects.resize(32768 - 256 - 1);
    World fewer(s);
    auto again = makeRenderer("expand", why);
    EXPECT_TRUE(again->init(fewer, o, why)) << why;

    // More indices than one storage-buffer binding holds: the regions are cut, with one warning saying so.
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    SyntheticParams p;
    p.meshes = 10;
    p.objects = uint32_t(std::min<GLint64>(maxBlock / 4 / 1000 + 1000, 200000)); // the meshes have > 1000 indices
    const Scene many = makeSyntheticScene(p);
    uint64_t total = 0;
    for (const Object& ob : many.objects) total += many.meshes[ob.mesh].indices.size();
    if (total <= uint64_t(maxBlock / 4)) GTEST_SKIP() << "this driver binds " << maxBlock << " bytes: no cut to test";
    World manyWorld(many);
    WarningCapture capture;
    auto cut = makeRenderer("expand", why);
    ASSERT_TRUE(cut->init(manyWorld, o, why)) << why;
    ASSERT_EQ(capture.warnings.size(), 1u);
    EXPECT_NE(capture.warnings[0].find("each bucket's region is cut in proportion"), std::string::npos)
        << capture.warnings[0];
}
