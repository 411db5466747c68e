// The frame architecture (render/frame_loop.h): several views in one frame, each equal to itself alone; object
// records uploaded once per frame whatever the number of views; views resized between frames; passes that
// leave the caller's GL state as they found it; a view drawn into a rectangle of another's target.
#include "gl_test.h"

#include "breach/assets/synthetic.h"
#include "breach/gl/state_scope.h"
#include "breach/render/frame_loop.h"
#include "breach/render/indirect_renderer.h"
#include "breach/render/make_renderer.h"
#include "breach/render/target.h"

#include <array>
#include <memory>

using namespace breach;
using namespace breach::test;

namespace {

// A synthetic scene with every pipeline bucket (opaque, double-sided, masked, blended), so per-view blend order
// and every draw state are exercised.
Scene bucketScene(uint32_t objects, uint32_t lights = 0) {
    SyntheticParams p;
    p.objects = objects;
    p.lights = lights;
    p.meshes = 10;
    p.seed = 5;
    Scene s = makeSyntheticScene(p);
    assignEveryPipelineBucket(s);
    return s;
}

View mainCamera(const Scene& s, uint32_t w, uint32_t h) {
    View v;
    std::string why;
    EXPECT_TRUE(makeViewFromArgument("gltf", s, w, h, v, why)) << why;
    return v;
}

// A second camera from elsewhere: well over AnchorTracker::kRebaseDistance from the main eye, looking at the
// middle of the scene from the side.
View sideCamera(const Scene& s, uint32_t w, uint32_t h) {
    glm::dvec3 mn, mx;
    s.worldBounds(mn, mx);
    glm::dvec3 c = 0.5 * (mn + mx);
    glm::dvec3 eye = c + glm::dvec3(0.6 * (mx.x - mn.x) + 200.0, 0.3 * (mx.y - mn.y) + 40.0, 0.0);
    return makeView(eye, c, glm::dvec3(0, 1, 0), float(50.0 * M_PI / 180.0), w, h);
}

struct ViewsRun {
    std::vector<Image> images; // one per view, after the last frame
    std::vector<uint64_t> uploadBytes; // object-ring bytes written in each frame (GPU-driven renderers)
    uint64_t glCalls = 0;              // of the last frame
};

// Renders `frames` frames of scene with one renderer; each frame culls and draws every camera into its own
// target. animate: every object moves every frame.
ViewsRun renderViews(const Scene& scene, const std::string& rendererName, const std::vector<View>& cameras,
                uint32_t frames, bool animate) {
    ViewsRun out;
    std::string why;
    auto renderer = makeRenderer(rendererName, why);
    if (!renderer) {
        ADD_FAILURE() << why;
        return out;
    }
    World world(scene);
    RenderOptions options;
    if (!renderer->init(world, options, why)) {
        ADD_FAILURE() << why;
        return out;
    }
    std::vector<std::unique_ptr<ViewGpu>> views;
    std::vector<std::unique_ptr<RenderTarget>> targets;
    std::vector<ViewPass> passes;
    for (size_t k = 0; k < cameras.size(); ++k) {
        views.push_back(std::make_unique<ViewGpu>(k == 0 ? "main" : "side" + std::to_string(k)));
        views.back()->setView(cameras[k]);
        targets.push_back(std::make_unique<RenderTarget>());
        EXPECT_TRUE(targets.back()->create(cameras[k].width, cameras[k].height, why)) << why;
        passes.push_back({views.back().get(), targets.back()->passTarget()});
    }
    auto* indirect = dynamic_cast<IndirectRenderer*>(renderer.get());
    FrameLoop loop(*renderer);
    FrameReport report;
    uint64_t bytes = 0;
    for (uint32_t f = 0; f < frames; ++f) {
        if (animate) world.animate(double(f) / 60.0);
        report.add(loop.render(world, f, passes));
        if (indirect) {
            uint64_t now = indirect->scene().objects().bytesUploaded();
            out.uploadBytes.push_back(now - bytes);
            bytes = now;
        }
    }
    out.glCalls = report.frames().back().counters.glCalls;
    for (auto& t : targets) out.images.push_back(t->readColor());
    std::vector<ViewGpu*> vs;
    for (auto& v : views) vs.push_back(v.get());
    EXPECT_EQ(loop.collect(report, vs, true), 0u);
    return out;
}

class Frame : public GlTest, public ::testing::WithParamInterface<const char*> {};
class GpuDrivenFrame : public GlTest, public ::testing::WithParamInterface<const char*> {}; // renderers on a GpuScene
class FrameState : public GlTest {};

} // namespace

TEST_P(Frame, TwoViewsInOneFrameEachEqualItselfAlone) {
    const std::string renderer = GetParam();
    // 600 objects cover every pipeline bucket many times over; more only lengthen CI (15 s a run at 1 500 under ASan).
    const Scene s = bucketScene(600);
    // Static: with the synthetic sun's shadow maps, which each view plans for its own camera (so two views of a frame
    // each look as they would alone). Animated (the anchor and record uploads under motion): without them.
    Scene unshadowed = s;
    for (Light& l : unshadowed.lights) l.castShadows = false;
    View a = mainCamera(s, 320, 240), b = sideCamera(s, 200, 150);
    for (bool animate : {false, true}) {
        SCOPED_TRACE(animate ? "animated" : "static");
        const Scene& sc = animate ? unshadowed : s;
        ViewsRun both = renderViews(sc, renderer, {a, b}, 3, animate);
        ViewsRun aloneA = renderViews(sc, renderer, {a}, 3, animate), aloneB = renderViews(sc, renderer, {b}, 3, animate);
        ASSERT_EQ(both.images.size(), 2u);
        // The main view is drawn exactly as alone: same anchor, same records, same commands.
        EXPECT_EQ(both.images[0].rgba, aloneA.images[0].rgba) << "main view";
        // The side view reads records made relative to the main view's anchor, alone relative to its own: the
        // same positions up to float rounding of (translation - anchor) - (eye - anchor), ~1e-5 units here, so a
        // pixel whose centre lies that close to an edge may flip. Measured on llvmpipe: 1 or 2 pixels, by 1 level.
        ImageDiff d = diffImages(both.images[1], aloneB.images[0]);
        EXPECT_LE(d.differingPixels, 3u) << "side view: max diff " << d.maxDiff;
        EXPECT_NE(both.images[0].rgba, both.images[1].rgba) << "the two views must show different things";
        std::printf("%s %s: side view vs alone: %llu pixels differ (max %d)\n", renderer.c_str(),
                    animate ? "animated" : "static", (unsigned long long)d.differingPixels, d.maxDiff);
    }
}

TEST_P(GpuDrivenFrame, ObjectRecordsAreUploadedOncePerFrameWhateverTheViews) {
    const std::string renderer = GetParam();
    Scene s = bucketScene(600);
    // The record upload is what is counted; shadow passes (the synthetic sun casts) would only add draw time and GL
    // calls to the printed counts (docs/ARCHITECTURE.md "Cost of the shape" quotes them without shadows).
    for (Light& l : s.lights) l.castShadows = false;
    View a = mainCamera(s, 160, 120), b = sideCamera(s, 160, 120);
    const uint64_t all = uint64_t(s.objects.size()) * sizeof(gpu::ObjectTransform); // 48 bytes an object
    // Animated: every object changed, so each frame writes every record exactly once, with one view or two.
    ViewsRun one = renderViews(s, renderer, {a}, 4, true), two = renderViews(s, renderer, {a, b}, 4, true);
    EXPECT_EQ(one.uploadBytes, two.uploadBytes);
    for (uint64_t bytes : two.uploadBytes) EXPECT_EQ(bytes, all);
    std::printf("%s: GL calls per animated frame, one view %llu, two views %llu\n", renderer.c_str(),
                (unsigned long long)one.glCalls, (unsigned long long)two.glCalls);
    // Static: the first frame writes everything, later frames nothing, although the side view's eye is far
    // beyond the rebase distance from the anchor (a view that moved the anchor would rewrite every record).
    ViewsRun still = renderViews(s, renderer, {a, b}, 4, false);
    ASSERT_EQ(still.uploadBytes.size(), 4u);
    EXPECT_EQ(still.uploadBytes[0], all);
    for (size_t f = 1; f < 4; ++f) EXPECT_EQ(still.uploadBytes[f], 0u) << "frame " << f;
}

TEST_P(Frame, ResizedViewEqualsAFreshViewOfThatSize) {
    const std::string renderer = GetParam();
    Scene s = bucketScene(800);
    std::string why;
    auto r = makeRenderer(renderer, why);
    ASSERT_TRUE(r) << why;
    World world(s);
    ASSERT_TRUE(r->init(world, RenderOptions{}, why)) << why;
    ViewGpu view("main");
    view.setView(mainCamera(s, 320, 240));
    FrameLoop loop(*r);
    FrameReport report;
    const std::array<std::pair<uint32_t, uint32_t>, 4> sizes{{{320, 240}, {640, 360}, {200, 150}, {257, 131}}};
    uint64_t frame = 0;
    for (auto [w, h] : sizes) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        view.resize(w, h); // grows, shrinks, odd sizes; the renderer's per-view state is kept
        RenderTarget target;
        ASSERT_TRUE(target.create(w, h, why)) << why;
        report.add(loop.render(world, frame++, {{&view, target.passTarget()}}));
        Image resized = target.readColor();
        RenderRequest fresh;
        fresh.renderer = renderer;
        fresh.camera = "gltf";
        fresh.width = w;
        fresh.height = h;
        EXPECT_EQ(resized.rgba, render(s, fresh).image.rgba);
    }
    EXPECT_EQ(loop.collect(report, {&view}, true), 0u);
}

TEST_P(Frame, ViewDrawnIntoARectangleOfAnotherTarget) {
    // Picture in picture: the main view fills the target, the side view then clears and draws only its
    // rectangle (PassTarget viewport + scissored clear), the rest of the main image untouched.
    const std::string renderer = GetParam();
    Scene s = bucketScene(800);
    View a = mainCamera(s, 320, 240), b = sideCamera(s, 120, 90);
    std::string why;
    auto r = makeRenderer(renderer, why);
    ASSERT_TRUE(r) << why;
    World world(s);
    ASSERT_TRUE(r->init(world, RenderOptions{}, why)) << why;
    ViewGpu va("main"), vb("inset");
    va.setView(a);
    vb.setView(b);
    RenderTarget target;
    ASSERT_TRUE(target.create(320, 240, why)) << why;
    PassTarget inset = target.passTarget();
    inset.viewport = glm::ivec4(190, 140, 120, 90); // lower-left origin: the top-right corner, 10 px in
    FrameLoop loop(*r);
    FrameReport report;
    report.add(loop.render(world, 0, {{&va, target.passTarget()}, {&vb, inset}}));
    Image pip = target.readColor();
    loop.collect(report, {&va, &vb}, true);

    Image aloneA = renderViews(s, renderer, {a}, 1, false).images.at(0);
    Image aloneB = renderViews(s, renderer, {b}, 1, false).images.at(0);
    ASSERT_EQ(pip.width, 320u);
    uint64_t outsideDiffers = 0, insideDiffers = 0, insideOffByOne = 0;
    for (uint32_t y = 0; y < 240; ++y)
        for (uint32_t x = 0; x < 320; ++x) {
            // Image rows run top to bottom: GL row 140..229 is image row 10..99.
            bool in = x >= 190 && x < 310 && y >= 10 && y < 100;
            const uint8_t* p = &pip.rgba[(size_t(y) * 320 + x) * 4];
            const uint8_t* q = in ? &aloneB.rgba[(size_t(y - 10) * 120 + (x - 190)) * 4]
                                  : &aloneA.rgba[(size_t(y) * 320 + x) * 4];
            int maxDiff = 0;
            for (int c = 0; c < 4; ++c) maxDiff = std::max(maxDiff, std::abs(int(p[c]) - int(q[c])));
            if (!in) outsideDiffers += maxDiff > 0;
            else if (maxDiff > 1) ++insideDiffers;
            else insideOffByOne += maxDiff;
        }
    EXPECT_EQ(outsideDiffers, 0u) << "the inset's clear or draw leaked outside its rectangle";
    // llvmpipe encodes the clear colour to sRGB one level apart on a scissored (partial) clear and a whole-target
    // clear (background red 0x31 vs 0x30, measured), so inside the inset 1 level is allowed everywhere; beyond
    // that only the anchor rounding of the side view (a few edge pixels, as in the two-view test).
    EXPECT_LE(insideDiffers, 3u) << "the inset differs from the side view alone by more than 1 level";
    std::printf("inset: %llu pixels differ by more than 1 level, %llu by 1\n", (unsigned long long)insideDiffers,
                (unsigned long long)insideOffByOne);

}

INSTANTIATE_TEST_SUITE_P(Renderers, Frame, ::testing::Values("direct", "indirect", "mdi-cpu", "instanced"),
                         rendererParamName);
// The direct renderer keeps no object records on the GPU: nothing to count there.
INSTANTIATE_TEST_SUITE_P(Renderers, GpuDrivenFrame, ::testing::Values("indirect", "mdi-cpu", "instanced"),
                         rendererParamName);

namespace {
// Every piece of GL state gl::StateScope promises to restore, plus the bindings readColor() touches.
struct GlSnapshot {
    std::vector<double> values;
    std::vector<std::string> names;
    void add(const char* name, double v) {
        names.push_back(name);
        values.push_back(v);
    }
    static GlSnapshot take() {
        GlSnapshot s;
        for (auto [name, cap] : {std::pair{"DEPTH_TEST", GL_DEPTH_TEST}, {"BLEND", GL_BLEND},
                                 {"CULL_FACE", GL_CULL_FACE}, {"SCISSOR_TEST", GL_SCISSOR_TEST},
                                 {"FRAMEBUFFER_SRGB", GL_FRAMEBUFFER_SRGB},
                                 {"POLYGON_OFFSET_FILL", GL_POLYGON_OFFSET_FILL}, {"DEPTH_CLAMP", GL_DEPTH_CLAMP}})
            s.add(name, glIsEnabled(cap));
        auto ints = [&](const char* name, GLenum pname, int n) {
            GLint v[4] = {};
            glGetIntegerv(pname, v);
            for (int i = 0; i < n; ++i) s.add(name, v[i]);
        };
        ints("DEPTH_FUNC", GL_DEPTH_FUNC, 1);
        ints("DEPTH_WRITEMASK", GL_DEPTH_WRITEMASK, 1);
        ints("CLIP_ORIGIN", GL_CLIP_ORIGIN, 1);
        ints("CLIP_DEPTH_MODE", GL_CLIP_DEPTH_MODE, 1);
        ints("BLEND_SRC_RGB", GL_BLEND_SRC_RGB, 1);
        ints("BLEND_DST_RGB", GL_BLEND_DST_RGB, 1);
        ints("BLEND_SRC_ALPHA", GL_BLEND_SRC_ALPHA, 1);
        ints("BLEND_DST_ALPHA", GL_BLEND_DST_ALPHA, 1);
        ints("BLEND_EQUATION_RGB", GL_BLEND_EQUATION_RGB, 1);
        ints("BLEND_EQUATION_ALPHA", GL_BLEND_EQUATION_ALPHA, 1);
        ints("CULL_FACE_MODE", GL_CULL_FACE_MODE, 1);
        ints("FRONT_FACE", GL_FRONT_FACE, 1);
        ints("CURRENT_PROGRAM", GL_CURRENT_PROGRAM, 1);
        ints("VERTEX_ARRAY_BINDING", GL_VERTEX_ARRAY_BINDING, 1);
        ints("DRAW_FRAMEBUFFER_BINDING", GL_DRAW_FRAMEBUFFER_BINDING, 1);
        ints("READ_FRAMEBUFFER_BINDING", GL_READ_FRAMEBUFFER_BINDING, 1);
        ints("VIEWPORT", GL_VIEWPORT, 4);
        ints("SCISSOR_BOX", GL_SCISSOR_BOX, 4);
        ints("DRAW_INDIRECT_BUFFER_BINDING", GL_DRAW_INDIRECT_BUFFER_BINDING, 1);
        ints("PARAMETER_BUFFER_BINDING", GL_PARAMETER_BUFFER_BINDING_ARB, 1);
        ints("PACK_ALIGNMENT", GL_PACK_ALIGNMENT, 1);
        GLfloat c[4] = {};
        glGetFloatv(GL_COLOR_CLEAR_VALUE, c);
        for (float v : c) s.add("COLOR_CLEAR_VALUE", v);
        GLfloat po[2] = {};
        glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &po[0]);
        glGetFloatv(GL_POLYGON_OFFSET_UNITS, &po[1]);
        s.add("POLYGON_OFFSET_FACTOR", po[0]);
        s.add("POLYGON_OFFSET_UNITS", po[1]);
        GLdouble d = 0;
        glGetDoublev(GL_DEPTH_CLEAR_VALUE, &d);
        s.add("DEPTH_CLEAR_VALUE", d);
        return s;
    }
};

void expectSame(const GlSnapshot& before, const GlSnapshot& after, const std::string& what) {
    ASSERT_EQ(before.values.size(), after.values.size());
    for (size_t i = 0; i < before.values.size(); ++i)
        EXPECT_EQ(before.values[i], after.values[i]) << what << ": GL_" << before.names[i] << " changed";
}
} // namespace

TEST_F(FrameState, PassesLeaveTheCallersGlStateAsTheyFoundIt) {
    Scene s = bucketScene(600);
    std::string why;
    // A caller state unlike what the passes use: what an application (or ImGui, drawn after us) may have set.
    RenderTarget callerTarget, target;
    ASSERT_TRUE(callerTarget.create(64, 48, why)) << why;
    ASSERT_TRUE(target.create(160, 120, why)) << why;
    gl::VertexArray callerVao = gl::createVertexArray();
    gl::Buffer callerIndirect = gl::createBuffer(), callerParams = gl::createBuffer();
    glNamedBufferStorage(callerIndirect.get(), 64, nullptr, 0);
    glNamedBufferStorage(callerParams.get(), 64, nullptr, 0);
    auto setCallerState = [&] {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, callerTarget.framebuffer());
        glBindFramebuffer(GL_READ_FRAMEBUFFER, callerTarget.framebuffer());
        glViewport(3, 4, 50, 40);
        glEnable(GL_SCISSOR_TEST);
        glScissor(1, 2, 30, 20);
        glDisable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_FALSE);
        glClipControl(GL_UPPER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
        glBlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_MAX);
        glDisable(GL_CULL_FACE);
        glCullFace(GL_FRONT);
        glFrontFace(GL_CW);
        glDisable(GL_FRAMEBUFFER_SRGB);
        glEnable(GL_DEPTH_CLAMP);
        glPolygonOffset(3.0f, 5.0f);
        glUseProgram(0);
        glBindVertexArray(callerVao.get());
        glBindBuffer(GL_DRAW_INDIRECT_BUFFER, callerIndirect.get());
        glBindBuffer(GL_PARAMETER_BUFFER_ARB, callerParams.get());
        glClearColor(0.25f, 0.5f, 0.75f, 0.125f);
        glClearDepth(0.75);
        glPixelStorei(GL_PACK_ALIGNMENT, 8);
    };
    // Every pass of the pass list (render/pass.h) runs in one of these: Forward+ (the lit scene), the occlusion
    // passes, the blended bucket (both scenes), expand's own vertex array.
    const Scene lit = bucketScene(600, 12);
    struct Variant {
        const char* renderer;
        DrawPath path;
        CullMode cull = CullMode::Frustum;
        bool lit = false;
    };
    for (Variant v : {Variant{"direct", DrawPath::Auto}, Variant{"indirect", DrawPath::Mdi},
                      Variant{"indirect", DrawPath::Mdic}, Variant{"indirect", DrawPath::BaseInstance},
                      Variant{"mdi-cpu", DrawPath::Auto}, Variant{"instanced", DrawPath::Auto},
                      Variant{"direct", DrawPath::Auto, CullMode::Frustum, true},
                      Variant{"indirect", DrawPath::Mdi, CullMode::Frustum, true},
                      Variant{"indirect", DrawPath::Mdi, CullMode::Occlusion, false},
                      Variant{"indirect", DrawPath::Mdic, CullMode::Occlusion, true},
                      Variant{"expand", DrawPath::Auto, CullMode::Frustum, true}}) {
        std::string what = std::string(v.renderer) + " path " + std::to_string(int(v.path)) + " cull " +
                           cullModeName(v.cull) + (v.lit ? " lit" : "");
        SCOPED_TRACE(what);
        auto r = makeRenderer(v.renderer, why);
        ASSERT_TRUE(r) << why;
        World world(v.lit ? lit : s);
        RenderOptions o;
        o.path = v.path;
        o.cull = v.cull;
        o.shadows = std::string(v.renderer) != "expand"; // expand draws no shadow maps
        ASSERT_TRUE(r->init(world, o, why)) << why;
        ViewGpu view("main");
        view.setView(mainCamera(v.lit ? lit : s, 160, 120));
        FrameLoop loop(*r);
        FrameReport report;
        setCallerState();
        const GlSnapshot before = GlSnapshot::take();
        for (uint32_t f = 0; f < 2; ++f) {
            world.animate(f / 60.0); // partial and full uploads both run
            report.add(loop.render(world, f, {{&view, target.passTarget()}}));
            expectSame(before, GlSnapshot::take(), what + ", after frame " + std::to_string(f));
        }
        Image img = target.readColor();
        expectSame(before, GlSnapshot::take(), what + ", after readColor");
        loop.collect(report, {&view}, true);
        // And the frame was drawn in spite of the odd caller state: the same pixels as from a default state.
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glBindVertexArray(0);
        glDisable(GL_SCISSOR_TEST);
        glDisable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_ONE, GL_ZERO);
        glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        RenderRequest req;
        req.renderer = v.renderer;
        req.options = o;
        req.camera = "gltf";
        req.width = 160;
        req.height = 120;
        req.frames = 2;
        req.animate = true;
        EXPECT_EQ(img.rgba, render(v.lit ? lit : s, req).image.rgba);
    }
}
