// Invariants of the direct renderer: deterministic, culling changes no pixel, far from the origin == at it.
#include "gl_test.h"

#include "breach/assets/synthetic.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace breach;
using namespace breach::test;

namespace {
// Far from the origin vs at it: measured on llvmpipe (320x240) 0 pixels differ; float rounding of the camera-relative
// translation may move an edge pixel or two, never an object (which the bound would catch).
constexpr PixelBound kFarBound{2, 2};
Scene smallSynthetic(uint32_t objects = 600) {
    SyntheticParams p;
    p.objects = objects;
    p.meshes = 10;
    p.seed = 3;
    return makeSyntheticScene(p);
}
} // namespace

class DirectInvariants : public GlTest {};

TEST_F(DirectInvariants, RunOneEqualsRunTwoBitExact) {
    Scene s = smallSynthetic();
    RenderRequest req;
    RenderResult a = render(s, req), b = render(s, req);
    EXPECT_EQ(a.image.rgba, b.image.rgba);
}

TEST_F(DirectInvariants, FrustumCullingChangesNoPixel) {
    Scene s = smallSynthetic();
    RenderRequest req;
    // A camera inside the cloud, so that many objects are outside the frustum.
    req.camera = "eye=0,0,5,target=10,2,-20,yfov=50";
    req.options.cull = CullMode::Frustum;
    RenderResult culled = render(s, req);
    req.options.cull = CullMode::None;
    RenderResult all = render(s, req);
    EXPECT_LT(culled.counters.visible, all.counters.visible);
    EXPECT_EQ(all.counters.visible, s.objects.size());
    EXPECT_EQ(culled.image.rgba, all.image.rgba);
}

TEST_F(DirectInvariants, FarFromOriginRendersTheSameImage) {
    // Camera-relative transforms (double on the CPU) keep a scene 10^7 units away as sharp as at the origin;
    // without them float positions there have a resolution of 1 unit and the frame would shatter.
    Scene s = smallSynthetic(200);
    RenderRequest req;
    req.camera = "eye=2,3,40,target=0,0,0";
    RenderResult near = render(s, req);
    const glm::dvec3 offset(1.0e7, -3.0e6, 2.5e7);
    for (Object& o : s.objects) o.world = glm::translate(glm::dmat4(1.0), offset) * o.world;
    req.camera = "eye=" + std::to_string(2 + offset.x) + "," + std::to_string(3 + offset.y) + "," +
                 std::to_string(40 + offset.z) + ",target=" + std::to_string(offset.x) + "," +
                 std::to_string(offset.y) + "," + std::to_string(offset.z);
    RenderResult far = render(s, req);
    // Both frames show the scene (a blank pair would compare equal), and they agree pixel by pixel.
    const uint64_t pixels = uint64_t(near.image.width) * near.image.height;
    EXPECT_GT(contentPixels(near.image), pixels / 20); // measured 10%
    EXPECT_GT(contentPixels(far.image), pixels / 20);
    ImageDiff d = diffImages(near.image, far.image);
    EXPECT_LT(d.rmse, 0.5) << "psnr " << d.psnr << " max_diff " << d.maxDiff;
    expectWithin(d, kFarBound, "far vs near");
    std::printf("far vs near: %llu pixels differ, max %d; content %llu / %llu pixels\n",
                (unsigned long long)d.differingPixels, d.maxDiff, (unsigned long long)contentPixels(far.image),
                (unsigned long long)pixels);
}

TEST_F(DirectInvariants, CountsOneDrawPerVisibleObject) {
    Scene s = smallSynthetic();
    RenderRequest req;
    req.options.cull = CullMode::None;
    RenderResult r = render(s, req);
    // One draw per object in the view and one per caster in each shadow view (culling off: every object in each;
    // the synthetic sun casts, docs/lights.md).
    ASSERT_TRUE(r.main.shadows.ran && r.main.shadows.hasCasters);
    EXPECT_GE(r.main.shadows.views, 1u);
    EXPECT_EQ(r.main.shadows.casters, s.objects.size() * r.main.shadows.views);
    EXPECT_EQ(r.counters.drawCalls, s.objects.size() * (1 + r.main.shadows.views));
    req.options.shadows = false;
    const RenderResult unshadowed = render(s, req);
    EXPECT_EQ(unshadowed.counters.drawCalls, s.objects.size());
    EXPECT_FALSE(unshadowed.main.shadows.ran);
    EXPECT_EQ(r.counters.objects, s.objects.size());
    uint64_t tris = 0;
    for (const Object& o : s.objects) tris += s.meshes[o.mesh].triangleCount();
    EXPECT_EQ(r.counters.triangles, tris);
    EXPECT_GT(r.counters.glCalls, r.counters.drawCalls); // uniforms + binds + draws, all counted
}

TEST_F(DirectInvariants, FrameIsNotEmpty) {
    Scene s = smallSynthetic();
    RenderResult r = render(s, RenderRequest{});
    // The background is near-black; a framed scene covers a good part of the frame with lit colour.
    size_t lit = 0;
    for (size_t i = 0; i < r.image.rgba.size(); i += 4)
        if (r.image.rgba[i] + r.image.rgba[i + 1] + r.image.rgba[i + 2] > 120) ++lit;
    EXPECT_GT(lit, r.image.rgba.size() / 4 / 10);
}

TEST_F(DirectInvariants, DebugViewsRender) {
    Scene s = smallSynthetic(100);
    RenderRequest req;
    RenderResult shaded = render(s, req);
    for (DebugView v : {DebugView::Normals, DebugView::BaseColor, DebugView::Depth, DebugView::ObjectId}) {
        req.debug = v;
        RenderResult r = render(s, req);
        EXPECT_NE(r.image.rgba, shaded.image.rgba) << "debug view " << int(v) << " looks like the shaded frame";
    }
}
