// Two-phase Hi-Z occlusion culling (render/occlusion.h, glsl/occlusion.glsl) against frustum culling alone:
// - every golden scene on both cull code paths (mdi everywhere, mdic on all but synthetic-20-lights, whose 2000
//   objects and cull are synthetic-2000x10's): the same image bit for bit, and visible + occluded = what the
//   frustum keeps (the two phases partition it);
// - the wall scene (assets/scenes/occlusion-wall.gltf): exactly the 10 objects in front of the wall are drawn and
//   every field box in the frustum is found hidden, with the same image; the first frame (no history) hides
//   nothing;
// - camera paths frame by frame (walking, strafing past the wall's end, 90-degree turns, a teleport, a resize):
//   every frame's image equals frustum culling's, so nothing pops in for a frame late;
// - a frozen view and two views of one frame: each equals what it shows alone; every object moving every frame,
//   and an inset view drawn over the main view's loaded depth, equal frustum culling; a framebuffer whose depth is
//   a renderbuffer (copied for the pyramid, not read in place) hides the same and draws the same;
// - projectBox (the screen rectangle and nearest depth of a box) against a double-precision projection of the
//   box's corners and of points on its faces: it contains them all, and it refuses boxes that reach in front of
//   the near plane or behind the eye;
// - breach-headless --cull occlusion reports the occluded count.
#include "cli_run.h"
#include "gl_test.h"

#include "breach/assets/synthetic.h"
#include "breach/gl/handles.h"
#include "breach/gl/shader.h"
#include "breach/render/frame_loop.h"
#include "breach/render/make_renderer.h"
#include "breach/render/target.h"
#include "breach/render/view_gpu.h"
#include "shared/constants.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <random>

using namespace breach;
using namespace breach::test;

namespace {
// Bit for bit: occlusion changes only the order in which solid objects are drawn (early set, then late set), so
// only exact depth ties could differ, and no frame of these tests has one: measured 0 differing pixels on every
// golden scene (both rungs), every camera path frame, the animated frames and the inset, on OSMesa and EGL
// (llvmpipe, Mesa 22.3.6). A scene with coplanar overlapping surfaces of different colours would need a bound.
constexpr PixelBound kOcclusionBound{0, 0};
// The wall scene: ground, wall and the 8 boxes in front of it (assets/scenes/make_occlusion_wall.py).
constexpr uint64_t kWallSceneDrawn = 10;

std::string wallScene() { return std::string(BREACH_SOURCE_DIR) + "/assets/scenes/occlusion-wall.gltf"; }

RenderRequest request(CullMode cull, DrawPath path, uint32_t frames, const std::string& camera) {
    RenderRequest r;
    r.renderer = "indirect";
    r.options.cull = cull;
    r.options.path = path;
    r.frames = frames;
    r.camera = camera;
    return r;
}

class OcclusionScenes : public GlTest, public ::testing::WithParamInterface<TestScene> {};
class Occlusion : public GlTest {};

// One renderer with its world, view and frame loop, driven frame by frame with the caller's cameras.
struct Rig {
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<World> world;
    ViewGpu view{"main"};
    std::unique_ptr<FrameLoop> loop;
    FrameReport report;
    RenderTarget target;

    bool init(const Scene& scene, CullMode cull, uint32_t w, uint32_t h) {
        std::string why;
        renderer = makeRenderer("indirect", why);
        world = std::make_unique<World>(scene);
        RenderOptions o;
        o.cull = cull;
        EXPECT_TRUE(renderer && renderer->init(*world, o, why)) << why;
        loop = std::make_unique<FrameLoop>(*renderer);
        return target.create(w, h, why);
    }
    Image frame(uint64_t f, const View& v, bool cull = true) {
        if (target.width() != v.width || target.height() != v.height) {
            std::string why;
            EXPECT_TRUE(target.create(v.width, v.height, why)) << why;
        }
        view.setView(v);
        report.add(loop->render(*world, f, {{&view, target.passTarget(), BucketMask::all(), cull}}));
        return target.readColor();
    }
    FrameCounters counters() {
        loop->collect(report, {&view}, true);
        return report.frames().back().counters;
    }
};
} // namespace

TEST_P(OcclusionScenes, SameImageAsFrustumCullingOnBothCullPaths) {
    const TestScene& c = GetParam();
    std::string s = c.locate(c.path);
    if (s.empty()) GTEST_SKIP() << c.path << " is not on this machine";
    Scene scene = loadOrFail(s, testSceneLights(c));
    // Occlusion runs three frames: the first has no history (the late phase draws everything), the third draws
    // from history. Frustum culling of a static scene draws the same every frame: one is enough.
    RenderResult frustum = render(scene, request(CullMode::Frustum, DrawPath::Mdi, 1, c.camera));
    // Both cull code paths: MDI (pass 1 writes every slot's command) and MDIC (compaction), MDIC on 2000 objects
    // too (synthetic-2000x10); synthetic-20-lights, the same 2000 objects with point lights, runs MDI only, to keep
    // the sanitized run short; baseinstance culls as MDI.
    for (DrawPath p : {DrawPath::Mdi, DrawPath::Mdic}) {
        if (p == DrawPath::Mdic && std::string(c.name) == "synthetic-20-lights") continue;
        RenderResult occ = render(scene, request(CullMode::Occlusion, p, 3, c.camera));
        ImageDiff d = diffImages(frustum.image, occ.image);
        expectWithin(d, kOcclusionBound, std::string(c.name) + " occlusion vs frustum, " + drawPathName(p));
        EXPECT_EQ(occ.counters.visible + occ.counters.occluded, frustum.counters.visible) << drawPathName(p);
        EXPECT_LE(occ.counters.triangles, frustum.counters.triangles);
        std::printf("%s, %s: frustum %llu visible; occlusion %llu visible, %llu occluded; %llu pixels differ (max %d)\n",
                    c.name, drawPathName(p), (unsigned long long)frustum.counters.visible, (unsigned long long)occ.counters.visible,
                    (unsigned long long)occ.counters.occluded, (unsigned long long)d.pixelsOver(0), d.maxDiff);
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, OcclusionScenes, ::testing::ValuesIn(goldenScenes()),
                         [](const ::testing::TestParamInfo<TestScene>& i) { return testSceneParamName(i.param); });

TEST_F(Occlusion, TheWallHidesEveryFieldBoxInTheFrustumWithTheSameImage) {
    Scene scene = loadOrFail(wallScene());
    ASSERT_EQ(scene.objects.size(), kWallSceneDrawn + 384);
    for (uint32_t frames : {1u, 3u}) {
        SCOPED_TRACE(std::to_string(frames) + " frames");
        RenderResult frustum = render(scene, request(CullMode::Frustum, DrawPath::Auto, frames, "gltf"));
        RenderResult occ = render(scene, request(CullMode::Occlusion, DrawPath::Auto, frames, "gltf"));
        expectWithin(diffImages(frustum.image, occ.image), kOcclusionBound, "wall scene");
        // Most of the field is in the frustum (the rest is to the sides).
        ASSERT_GT(frustum.counters.visible, kWallSceneDrawn + 300);
        if (frames == 1) {
            // No history: the early phase draws nothing, the pyramid is empty, nothing is found hidden.
            EXPECT_EQ(occ.counters.occluded, 0u);
            EXPECT_EQ(occ.counters.visible, frustum.counters.visible);
        } else {
            EXPECT_EQ(occ.counters.visible, kWallSceneDrawn);
            EXPECT_EQ(occ.counters.occluded, frustum.counters.visible - kWallSceneDrawn);
            std::printf("wall: frustum %llu visible (%llu triangles), occlusion %llu visible (%llu triangles), %llu occluded\n",
                        (unsigned long long)frustum.counters.visible, (unsigned long long)frustum.counters.triangles,
                        (unsigned long long)occ.counters.visible, (unsigned long long)occ.counters.triangles,
                        (unsigned long long)occ.counters.occluded);
        }
    }
}

TEST_F(Occlusion, CameraPathsMatchFrustumCullingFrameByFrame) {
    struct Path {
        std::string name, scene;
        std::vector<std::pair<glm::dvec3, glm::dvec3>> cameras; // eye, target per frame
        bool hides = true; // some object is hidden along the path (Sponza's few large meshes each reach past any wall)
    };
    std::vector<Path> paths;
    {
        // Walk toward the wall, strafe past its end (the field comes into view around it), turn 90 degrees a
        // frame, teleport behind the wall and back, then a resize (the last three frames at another size).
        Path p{"wall", wallScene(), {}};
        for (int k = 0; k < 4; ++k) p.cameras.push_back({{0, 1.7, -1.0 * k}, {0, 1.7, -10.0 - k}});
        for (int k = 0; k < 6; ++k) p.cameras.push_back({{8.0 * k, 1.7, -3}, {8.0 * k, 1.7, -20}});
        for (int k = 0; k < 4; ++k) {
            const double a = k * 1.5707963;
            p.cameras.push_back({{40, 1.7, -3}, {40 + 10 * std::sin(a), 1.7, -3 - 10 * std::cos(a)}});
        }
        p.cameras.push_back({{0, 3, -60}, {0, 0, -20}});
        p.cameras.push_back({{0, 1.7, 0}, {0, 1.7, -10}});
        for (int k = 0; k < 3; ++k) p.cameras.push_back({{0.5 * k, 1.7, 0}, {0.5 * k, 1.7, -10}});
        paths.push_back(p);
    }
    {
        // The synthetic field from inside: fly through it and turn (it hides little here: the image is the check).
        Path p{"synthetic", "synthetic:objects=2000,meshes=10,seed=5", {}};
        p.hides = false;
        for (int k = 0; k < 5; ++k) {
            const double a = k * 0.8;
            p.cameras.push_back({{-20.0 + 5 * k, 2, 0}, {-20.0 + 5 * k + 10 * std::cos(a), 1, 10 * std::sin(a)}});
        }
        paths.push_back(p);
    }
    if (std::string sponza = sharedScene("dabrovic-sponza/sponza.gltf"); !sponza.empty()) {
        Path p{"sponza", sponza, {}};
        for (int k = 0; k < 4; ++k) p.cameras.push_back({{-12.0 + 6 * k, 3, 0}, {10, 5 - k, 3.0 * (k % 3) - 3}});
        p.cameras.push_back({{12, 2, 0}, {-12, 2, 0}}); // the other way at once
        p.hides = false;
        paths.push_back(p);
    } else {
        std::printf("camera paths: dabrovic-sponza is not on this machine; its path is skipped\n");
    }
    for (const Path& path : paths) {
        SCOPED_TRACE(path.name);
        Scene scene = loadOrFail(path.scene);
        Rig frustum, occ;
        ASSERT_TRUE(frustum.init(scene, CullMode::Frustum, 320, 240));
        ASSERT_TRUE(occ.init(scene, CullMode::Occlusion, 320, 240));
        uint64_t occluded = 0, mostPixels = 0;
        for (size_t f = 0; f < path.cameras.size(); ++f) {
            SCOPED_TRACE("frame " + std::to_string(f));
            const bool resized = path.name == "wall" && f + 3 >= path.cameras.size();
            const View v = makeView(path.cameras[f].first, path.cameras[f].second, glm::dvec3(0, 1, 0), 1.0f,
                                    resized ? 256 : 320, resized ? 160 : 240);
            Image a = frustum.frame(f, v), b = occ.frame(f, v);
            const ImageDiff d = diffImages(a, b);
            expectWithin(d, kOcclusionBound, "occlusion vs frustum");
            mostPixels = std::max<uint64_t>(mostPixels, d.pixelsOver(0));
            FrameCounters cf = frustum.counters(), co = occ.counters();
            EXPECT_EQ(co.visible + co.occluded, cf.visible);
            occluded += co.occluded;
        }
        std::printf("camera path %s: %zu frames, %llu objects found hidden in all, at most %llu pixels differ in a frame\n",
                    path.name.c_str(), path.cameras.size(), (unsigned long long)occluded, (unsigned long long)mostPixels);
        if (path.hides) {
            EXPECT_GT(occluded, 0u) << "the path never exercised the occlusion test";
        }
    }
}

TEST_F(Occlusion, AFrozenViewAndTwoViewsOfOneFrameEachEqualThemselvesAlone) {
    Scene scene = loadOrFail(wallScene());
    const View a = makeView({0, 1.7, 0}, {0, 1.7, -10}, {0, 1, 0}, 1.0f, 320, 240);
    const View b = makeView({45, 1.7, -3}, {10, 0.5, -35}, {0, 1, 0}, 1.0f, 320, 240); // past the wall's end
    // Freeze: a frame drawn without a new cull draws what the last cull kept (both phases' sets).
    {
        Rig r;
        ASSERT_TRUE(r.init(scene, CullMode::Occlusion, 320, 240));
        Image last;
        for (uint64_t f = 0; f < 3; ++f) last = r.frame(f, a);
        Image frozen = r.frame(3, a, false);
        EXPECT_EQ(frozen.rgba, last.rgba);
        r.loop->collect(r.report, {&r.view}, true);
        EXPECT_GT(r.report.frames()[2].counters.occluded, 300u) << "frame 2, the last cull, hid the field";
    }
    // Two views in one frame (each its own history and pyramid) against each alone.
    Image aloneA, aloneB;
    {
        Rig r;
        ASSERT_TRUE(r.init(scene, CullMode::Occlusion, 320, 240));
        for (uint64_t f = 0; f < 3; ++f) aloneA = r.frame(f, a);
    }
    {
        Rig r;
        ASSERT_TRUE(r.init(scene, CullMode::Occlusion, 320, 240));
        for (uint64_t f = 0; f < 3; ++f) aloneB = r.frame(f, b);
    }
    Rig r;
    ASSERT_TRUE(r.init(scene, CullMode::Occlusion, 320, 240));
    ViewGpu second("second");
    RenderTarget t2;
    std::string why;
    ASSERT_TRUE(t2.create(320, 240, why)) << why;
    second.setView(b);
    r.view.setView(a);
    for (uint64_t f = 0; f < 3; ++f)
        r.report.add(r.loop->render(*r.world, f, {{&r.view, r.target.passTarget()}, {&second, t2.passTarget()}}));
    EXPECT_EQ(r.target.readColor().rgba, aloneA.rgba);
    EXPECT_EQ(t2.readColor().rgba, aloneB.rgba);
    r.loop->collect(r.report, {&r.view, &second}, true);
    const auto& views = r.report.frames().back().views;
    ASSERT_TRUE(views.count("main") && views.count("second"));
    EXPECT_EQ(views.at("main").visible, kWallSceneDrawn);
    EXPECT_GT(views.at("main").occluded, 300u);
    EXPECT_GT(views.at("second").visible, kWallSceneDrawn) << "past the wall's end the field is in sight";
}

TEST_F(Occlusion, ProjectedBoxesContainEveryPointOfTheBox) {
    std::string why;
    gl::Program prog = gl::buildProgram({{GL_COMPUTE_SHADER, "tests/project_box.comp"}}, {}, why);
    ASSERT_TRUE(prog) << why;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    struct Case {
        glm::vec4 c, e;
    };
    for (bool ortho : {false, true}) {
        SCOPED_TRACE(ortho ? "orthographic" : "perspective");
        View view = makeView({0, 0, 0}, {0.3, -0.2, -1}, {0, 1, 0}, 1.1f, 300, 170, 0.05f, 0.0f);
        if (ortho) {
            // An orthographic reversed-Z projection (depth 1 at the near plane, 0 at the far one) of a 40 x 22 box.
            glm::dmat4 p(0.0);
            const double n = 0.05, far = 400.0;
            p[0][0] = 2.0 / 40.0;
            p[1][1] = 2.0 / 22.0;
            p[2][2] = 1.0 / (far - n);
            p[3][2] = far / (far - n);
            p[3][3] = 1.0;
            view.projection = p;
            view.viewProj = glm::mat4(p * view.rotation);
        }
        const glm::dmat4 vp = view.projection * view.rotation;
        const uint32_t count = 4000;
        std::vector<Case> cases(count);
        for (Case& k : cases) {
            // Centres around the view direction from 1 mm to 1 km away, some across the near plane or behind the
            // eye; sizes from 1 mm to 100 m.
            const double dist = std::pow(10.0, -3.0 + 6.0 * uni(rng));
            glm::dvec3 dir = glm::normalize(glm::dvec3(0.3, -0.2, -1) + glm::dvec3(uni(rng) - 0.5, uni(rng) - 0.5, uni(rng) - 0.5));
            if (rng() % 10 == 0) dir = -dir;
            const glm::dvec3 c = dir * dist;
            const double size = std::pow(10.0, -3.0 + 5.0 * uni(rng));
            k.c = glm::vec4(glm::vec3(c), 0.0f);
            k.e = glm::vec4(float(size * uni(rng)), float(size * uni(rng)), float(size * uni(rng)), 0.0f);
        }
        gl::Buffer in = gl::createBuffer(), out = gl::createBuffer();
        glNamedBufferStorage(in.get(), GLsizeiptr(count * sizeof(Case)), cases.data(), 0);
        glNamedBufferStorage(out.get(), GLsizeiptr(count * 2 * sizeof(glm::vec4)), nullptr, GL_DYNAMIC_STORAGE_BIT);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestInputBinding, in.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestOutputBinding, out.get());
        glUseProgram(prog.get());
        glUniform1ui(gpu::kLocTestCount, count);
        glUniformMatrix4fv(gpu::kLocTestMatrix, 1, GL_FALSE, &view.viewProj[0][0]);
        glUniform2f(gpu::kLocTestSize, float(view.width), float(view.height));
        glDispatchCompute((count + 63) / 64, 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glUseProgram(0);
        std::vector<glm::vec4> res(count * 2);
        glGetNamedBufferSubData(out.get(), 0, GLsizeiptr(res.size() * sizeof(glm::vec4)), res.data());
        size_t projected = 0, refused = 0;
        for (uint32_t i = 0; i < count; ++i) {
            const glm::dvec3 c(cases[i].c), e(cases[i].e);
            const glm::vec4 rect = res[2 * i];
            const bool ok = res[2 * i + 1].y != 0.0f;
            const float nearest = res[2 * i + 1].x;
            // The box's corners and random points on its faces, projected in double.
            bool crosses = false, marginal = false;
            std::vector<glm::dvec3> pts;
            for (int k = 0; k < 8; ++k)
                pts.push_back(c + glm::dvec3(k & 1 ? e.x : -e.x, k & 2 ? e.y : -e.y, k & 4 ? e.z : -e.z));
            for (int k = 0; k < 24; ++k) {
                glm::dvec3 u(2 * uni(rng) - 1, 2 * uni(rng) - 1, 2 * uni(rng) - 1);
                u[k % 3] = k % 2 ? 1.0 : -1.0;
                pts.push_back(c + u * e);
            }
            for (const glm::dvec3& p : pts) {
                const glm::dvec4 q = vp * glm::dvec4(p, 1.0);
                if (!(q.w > 0.0) || !(q.z < q.w)) crosses = true;
                if (!(q.w > 1e-6) || !(q.z < q.w * (1.0 - 1e-5))) marginal = true; // within float rounding of it
            }
            if (crosses && !(ok && marginal)) {
                EXPECT_FALSE(ok) << "box " << i << " reaches in front of the near plane but was projected";
                ++refused;
                continue;
            }
            if (!ok || crosses) {
                ++refused; // float rounding at the near plane: refusing is the conservative answer
                continue;
            }
            ++projected;
            for (const glm::dvec3& p : pts) {
                const glm::dvec4 q = vp * glm::dvec4(p, 1.0);
                const glm::dvec3 ndc = glm::dvec3(q) / q.w;
                const double px = std::floor((ndc.x * 0.5 + 0.5) * view.width), py = std::floor((ndc.y * 0.5 + 0.5) * view.height);
                // Only pixels of the viewport matter (boxOccluded clamps the rectangle to it); far off it the float
                // NDC of a point grazing the eye plane is not pixel-exact, and need not be.
                if (px < -1 || py < -1 || px > view.width || py > view.height) continue;
                // A pixel whose centre the point lies in: inside the rectangle (which has a pixel of margin).
                EXPECT_TRUE(px >= rect.x && px <= rect.z && py >= rect.y && py <= rect.w)
                    << "box " << i << ": point at pixel " << px << "," << py << " outside [" << rect.x << "," << rect.z
                    << "] x [" << rect.y << "," << rect.w << "]";
                // The depth compared is nearest * (1 + 1e-5) (boxOccluded): no point of the box is nearer.
                EXPECT_LE(ndc.z, double(nearest) * (1.0 + 1e-5)) << "box " << i;
            }
        }
        std::printf("projectBox %s: %zu boxes projected, %zu refused (in front of the near plane or behind the eye)\n",
                    ortho ? "orthographic" : "perspective", projected, refused);
        EXPECT_GT(projected, count / 3);
        EXPECT_GT(refused, count / 20);
    }
}

TEST_F(Occlusion, HeadlessReportsTheOccludedCount) {
    const std::string json = tempDir() + "/occlusion.json";
    CliRun r = run(std::string(BREACH_HEADLESS_EXE) + " --backend " + context::backendName(testBackend()) +
                   " --scene " + wallScene() + " --camera gltf --renderer indirect --cull occlusion --size 320x240"
                   " --frames 3 --quiet --out " + tempDir() + "/occlusion.png --report " + json);
    ASSERT_EQ(r.code, 0) << r.err;
    auto j = nlohmann::json::parse(slurp(json));
    EXPECT_EQ(j["run"]["cull"], "occlusion");
    EXPECT_EQ(j["frames"][2]["visible"], kWallSceneDrawn);
    EXPECT_GT(j["frames"][2]["occluded"].get<uint64_t>(), 300u);
    EXPECT_EQ(j["frames"][2]["views"]["main"]["occluded"], j["frames"][2]["occluded"]);
    EXPECT_EQ(j["frames"][0]["occluded"], 0) << "the first frame has no history";
    CliRun d = run(std::string(BREACH_HEADLESS_EXE) + " --backend " + context::backendName(testBackend()) +
                   " --scene " + wallScene() + " --renderer mdi-cpu --cull occlusion --quiet");
    EXPECT_EQ(d.code, 2);
    EXPECT_NE(d.err.find("error: --cull: "), std::string::npos) << d.err;
}

TEST_F(Occlusion, MovingObjectsAndAnInsetOverLoadedDepthMatchFrustumCulling) {
    // Every object moves every frame (last frame's history is about other positions): each frame equals frustum
    // culling's. Then a picture-in-picture view drawn into a corner of the main view's target with its depth loaded
    // (the inset's pyramid is built from that rectangle of the shared depth buffer): the composite equals frustum
    // culling's composite.
    SyntheticParams p;
    p.objects = 400;
    p.meshes = 10;
    p.seed = 9;
    const Scene scene = makeSyntheticScene(p);
    const View main = makeView({-20, 2, 0}, {10, 1, 4}, {0, 1, 0}, 1.0f, 320, 240);
    const View side = makeView({0, 30, 30}, {0, 0, 0}, {0, 1, 0}, 0.9f, 120, 90);
    Rig frustum, occ;
    ASSERT_TRUE(frustum.init(scene, CullMode::Frustum, 320, 240));
    ASSERT_TRUE(occ.init(scene, CullMode::Occlusion, 320, 240));
    uint64_t occluded = 0;
    for (uint64_t f = 0; f < 4; ++f) {
        SCOPED_TRACE("animated frame " + std::to_string(f));
        frustum.world->animate(double(f) / 10.0);
        occ.world->animate(double(f) / 10.0);
        Image a = frustum.frame(f, main), b = occ.frame(f, main);
        expectWithin(diffImages(a, b), kOcclusionBound, "occlusion vs frustum, animated");
        occluded += occ.counters().occluded;
    }
    std::printf("animated: %llu objects found hidden over 4 frames\n", (unsigned long long)occluded);
    EXPECT_GT(occluded, 0u);
    std::vector<Image> composites;
    for (Rig* r : {&frustum, &occ}) {
        ViewGpu inset("inset");
        inset.setView(side);
        PassTarget corner = r->target.passTarget();
        corner.viewport = glm::ivec4(190, 140, 120, 90);
        corner.depth = LoadOp::Load; // the main view's depth stays: it occludes the inset's objects too
        corner.color = LoadOp::Load;
        r->view.setView(main);
        for (uint64_t f = 10; f < 12; ++f)
            r->report.add(r->loop->render(*r->world, f, {{&r->view, r->target.passTarget()}, {&inset, corner}}));
        composites.push_back(r->target.readColor());
        r->loop->collect(r->report, {&r->view, &inset}, true);
    }
    expectWithin(diffImages(composites[0], composites[1]), kOcclusionBound, "inset over loaded depth");
}

TEST_F(Occlusion, ATargetWithARenderbufferDepthIsCopiedAndHidesTheSame) {
    // RenderTarget's depth is a texture the pyramid reads in place; a caller's framebuffer with a depth-stencil
    // renderbuffer takes the other path (a blit into a texture of the same format): same image, same count hidden.
    Scene scene = loadOrFail(wallScene());
    View v;
    std::string why;
    ASSERT_TRUE(makeViewFromArgument("gltf", scene, 320, 240, v, why)) << why;
    gl::Texture color = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(color.get(), 1, GL_SRGB8_ALPHA8, 320, 240);
    GLuint depth = 0;
    glCreateRenderbuffers(1, &depth);
    glNamedRenderbufferStorage(depth, GL_DEPTH24_STENCIL8, 320, 240);
    gl::Framebuffer fbo = gl::createFramebuffer();
    glNamedFramebufferTexture(fbo.get(), GL_COLOR_ATTACHMENT0, color.get(), 0);
    glNamedFramebufferRenderbuffer(fbo.get(), GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth);
    ASSERT_EQ(glCheckNamedFramebufferStatus(fbo.get(), GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
    auto read = [&]() {
        std::vector<uint8_t> px(320 * 240 * 4);
        glGetTextureImage(color.get(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(px.size()), px.data());
        return px;
    };
    std::vector<uint8_t> images[2];
    uint64_t occluded[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
        Rig r;
        ASSERT_TRUE(r.init(scene, k ? CullMode::Occlusion : CullMode::Frustum, 320, 240));
        r.view.setView(v);
        for (uint64_t f = 0; f < 3; ++f)
            r.report.add(r.loop->render(*r.world, f, {{&r.view, PassTarget::whole(fbo.get(), 320, 240)}}));
        images[k] = read();
        occluded[k] = r.counters().occluded;
    }
    glDeleteRenderbuffers(1, &depth);
    EXPECT_EQ(images[0], images[1]);
    EXPECT_EQ(occluded[0], 0u);
    EXPECT_GT(occluded[1], 300u) << "the copied depth hides the field as the texture does";
}
