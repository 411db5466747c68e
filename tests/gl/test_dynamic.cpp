// Fully dynamic scenes: whatever way the object transforms reach the GPU (every record rewritten on one thread or
// several, a few scattered, finiteness flipping in and out in any part of the range), the frame equals the static
// path's: a fresh renderer whose one upload wrote the same transforms.
#include "breach/assets/synthetic.h"
#include "breach/render/indirect_renderer.h"
#include "gl_test.h"
#include "shared/constants.h"
#include "shared/gpu_records.h"

#include <limits>

using namespace breach;
using namespace breach::test;

namespace {

class DynamicScene : public GlTest, public ::testing::WithParamInterface<const char*> {};

constexpr uint32_t kObjects = 70000; // > 4 x kUploadMinPerThread: four threads get a part each
constexpr uint32_t kStride = 233;    // every 233rd object is in view (300 of them), the rest behind the camera
const char* kCamera = "eye=0,30,120,target=0,0,0";

// 300 synthetic objects spread over the index range, between them copies of object 0 far behind the camera:
// every upload part holds visible objects, so a wrong record in any part shows in the image.
Scene spreadScene() {
    SyntheticParams p;
    p.objects = kObjects / kStride + 1;
    p.meshes = 10;
    p.seed = 5;
    Scene visible = makeSyntheticScene(p);
    Scene s = visible;
    s.objects.clear();
    for (uint32_t i = 0; i < kObjects; ++i) {
        if (i % kStride == 0) {
            s.objects.push_back(visible.objects[i / kStride]);
        } else {
            Object far = visible.objects[0];
            far.world[3] = glm::dvec4(double(i % 300) * 3.0, 0.0, 2000.0 + double(i / 300), 1.0);
            s.objects.push_back(far);
        }
    }
    s.objects[kStride * 5].world[3][0] = std::numeric_limits<double>::quiet_NaN(); // never drawable
    return s;
}

// The static path: the scene with the world's current transforms, one frame of a fresh renderer on one thread.
RenderResult staticFrame(const Scene& s, const World& w, const std::string& renderer) {
    Scene baked = s;
    for (size_t i = 0; i < baked.objects.size(); ++i) baked.objects[i].world = w.transform(i);
    RenderRequest r;
    r.renderer = renderer;
    r.camera = kCamera;
    r.options.uploadThreads = 1;
    r.options.shadows = false;
    return render(baked, r);
}

glm::dmat4 nanTransform() {
    glm::dmat4 m(1.0);
    m[3][1] = std::numeric_limits<double>::quiet_NaN();
    return m;
}

// After the last frame: every object's flags on the GPU say what the world says (kObjectSkip = not drawable). A
// non-finite record is zeros and would draw nothing anyway, so the image alone cannot show a stale flag that skips
// nothing; a flag left set on an object that became finite again shows in both.
void expectFlagsFollowTheWorld(Renderer& r, const World& w) {
    auto* indirect = dynamic_cast<IndirectRenderer*>(&r);
    ASSERT_NE(indirect, nullptr);
    std::vector<gpu::ObjectInfo> infos(w.objectCount());
    glGetNamedBufferSubData(indirect->scene().objects().infoBuffer(), 0, GLsizeiptr(infos.size() * sizeof infos[0]),
                            infos.data());
    size_t wrong = 0, first = 0;
    for (size_t i = 0; i < infos.size(); ++i)
        if (((infos[i].flags & gpu::kObjectSkip) != 0) == w.drawable(i) && wrong++ == 0) first = i;
    EXPECT_EQ(wrong, 0u) << "objects whose GPU flags disagree with the world, the first " << first;
}

} // namespace

TEST_P(DynamicScene, EveryObjectMovingEqualsTheStaticPathOnOneThreadOrFour) {
    const std::string renderer = GetParam();
    const Scene s = spreadScene();
    // Objects in upload parts 3 and 1 (of four) turn non-finite and back: the flags follow in every part.
    const uint32_t a = kStride * 80, b = kStride * 260;
    ASSERT_GE(a, kObjects / 4);
    ASSERT_LT(a, kObjects / 2);
    ASSERT_GE(b, kObjects * 3 / 4);
    for (uint32_t frames : {2u, 3u}) {
        World expectWorld(s);
        expectWorld.animate(double(frames - 1) / 60.0);
        expectWorld.setTransform(frames == 2 ? b : a, nanTransform());
        const RenderResult expected = staticFrame(s, expectWorld, renderer);
        for (unsigned threads : {1u, 4u}) {
            SCOPED_TRACE(std::to_string(frames) + " frames, " + std::to_string(threads) + " thread(s)");
            RenderRequest r;
            r.renderer = renderer;
            r.camera = kCamera;
            r.frames = frames;
            r.animate = true;
            r.options.uploadThreads = threads;
            r.options.shadows = false;
            World* world = nullptr;
            r.beforeFrame = [&](World& w, uint32_t f) {
                world = &w;
                if (f == 1) w.setTransform(b, nanTransform());
                if (f == 2) w.setTransform(a, nanTransform()); // b is finite again: animate rewrote it
            };
            r.inspect = [&](Renderer& rr, ViewGpu&) { expectFlagsFollowTheWorld(rr, *world); };
            RenderResult got = render(s, r);
            EXPECT_EQ(got.image.rgba, expected.image.rgba) << "the frame must be the static path's, bit for bit";
            // A non-finite record is zeros (it would draw nothing), so only the count shows a missing skip flag.
            EXPECT_EQ(got.counters.visible, expected.counters.visible);
            EXPECT_GT(got.counters.visible, 250u);
        }
    }
}

TEST_P(DynamicScene, AFewObjectsMovingEqualsTheStaticPath) {
    const std::string renderer = GetParam();
    const Scene s = spreadScene();
    // Few changes go through the scatter pass, flags included.
    auto move = [](World& w, uint32_t i, double dx) {
        glm::dmat4 m = w.transform(i);
        m[3][0] += dx;
        w.setTransform(i, m);
    };
    auto step = [&](World& w, uint32_t f) {
        if (f == 1) {
            move(w, kStride * 10, 4.0);
            move(w, kStride * 200, -3.0);
            w.setTransform(kStride * 30, nanTransform());
        }
        if (f == 2) {
            w.setTransform(kStride * 30, s.objects[kStride * 30].world); // drawable again
            move(w, kStride * 290, 2.5);
            w.setTransform(kStride * 5, s.objects[kStride * 6].world);   // the scene's NaN object gets a place
        }
    };
    World expectWorld(s);
    for (uint32_t f = 0; f < 3; ++f) step(expectWorld, f);
    const RenderResult expected = staticFrame(s, expectWorld, renderer);
    RenderRequest r;
    r.renderer = renderer;
    r.camera = kCamera;
    r.frames = 3;
    r.options.shadows = false;
    World* world = nullptr;
    r.beforeFrame = [&](World& w, uint32_t f) {
        world = &w;
        step(w, f);
    };
    r.inspect = [&](Renderer& rr, ViewGpu&) { expectFlagsFollowTheWorld(rr, *world); };
    RenderResult got = render(s, r);
    EXPECT_EQ(got.image.rgba, expected.image.rgba);
    EXPECT_EQ(got.counters.visible, expected.counters.visible);
}

// The renderers that keep object records on the GPU (the direct renderer reads World itself).
INSTANTIATE_TEST_SUITE_P(Renderers, DynamicScene, ::testing::Values("indirect", "mdi-cpu", "instanced"), rendererParamName);
