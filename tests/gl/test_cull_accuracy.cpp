// GPU frustum culling against the CPU double-precision reference (render/cull_reference.h) on 10^6 random
// object/frustum pairs plus hand-made hard cases: zero false negatives, false-positive rate reported.
#include "gl_test.h"

#include "breach/render/cull_reference.h"
#include "breach/render/frame_loop.h"
#include "breach/render/indirect_renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <random>
#include <set>

using namespace breach;
using namespace breach::test;

namespace {

Mesh boxMesh(glm::vec3 lo, glm::vec3 hi, const char* name) {
    Mesh m;
    m.name = name;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    const uint32_t f[] = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                          2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    m.indices.assign(std::begin(f), std::end(f));
    generateNormals(m);
    computeBounds(m);
    return m;
}

// Objects with every kind of transform the renderer must not misjudge.
Scene makeCullScene(uint32_t randomObjects, std::mt19937_64& rng, const glm::dvec3& origin) {
    Scene s;
    s.meshes.push_back(boxMesh({-1, -1, -1}, {1, 1, 1}, "unit box"));
    s.meshes.push_back(boxMesh({3, -0.2f, 0.5f}, {9, 0.3f, 0.7f}, "off-centre sliver")); // sphere far from AABB
    s.materials.push_back(Material{});
    std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
    auto add = [&](const glm::dmat4& w, uint32_t mesh) {
        Object o;
        o.mesh = mesh;
        o.material = 0;
        o.world = glm::translate(glm::dmat4(1.0), origin) * w;
        s.objects.push_back(o);
    };
    for (uint32_t i = 0; i < randomObjects; ++i) {
        glm::dvec3 p(u(rng) * 300, u(rng) * 300, u(rng) * 300);
        glm::dvec3 axis = glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) + glm::dvec3(1e-9));
        double logScale = -3 + 5 * u01(rng);
        glm::dvec3 scale(std::pow(10.0, logScale));
        double kind = u01(rng);
        if (kind < 0.15) scale *= glm::dvec3(1.0, 0.01 + u01(rng), 20 * u01(rng)); // non-uniform
        else if (kind < 0.25) scale.x = -scale.x;                                  // mirrored
        else if (kind < 0.27) scale = glm::dvec3(0.0);                             // degenerate
        glm::dmat4 w = glm::scale(glm::rotate(glm::translate(glm::dmat4(1.0), p), u(rng) * 3.2, axis), scale);
        add(w, i % 2);
    }
    return s;
}

struct Counts {
    uint64_t pairs = 0, referenceVisible = 0, gpuVisible = 0, falseNegatives = 0, falsePositives = 0;
};

// Objects the GPU cull pass keeps for view v: one frame of scene update (the anchor follows v's eye, as the
// frame loop does) and a cull, no draw.
std::set<uint32_t> gpuKept(IndirectRenderer& r, World& world, ViewGpu& gv, AnchorTracker& anchor, uint64_t frame,
                           const View& v) {
    FrameStats stats;
    FrameContext ctx;
    ctx.frame = frame;
    ctx.anchor = anchor.follow(v.eye);
    r.updateScene(world, ctx, stats);
    world.clearChanges();
    gv.setView(v);
    r.cull(world, gv, stats);
    std::set<uint32_t> drawn;
    for (const gpu::DrawCommand& cmd : r.dumpCommands(gv).commands)
        if (cmd.instanceCount) drawn.insert(cmd.baseInstance);
    r.collectLateCounters(gv, true);
    return drawn;
}

// Culls from each view and compares the objects the GPU kept with the reference.
void compareViews(const Scene& scene, const std::vector<View>& views, Counts& counts) {
    World world(scene);
    IndirectRenderer r;
    RenderOptions o;
    o.path = DrawPath::Mdic;
    std::string why;
    ASSERT_TRUE(r.init(world, o, why)) << why;
    ViewGpu gv("cull");
    AnchorTracker anchor;
    uint64_t frame = 0;
    for (const View& v : views) {
        std::set<uint32_t> drawn = gpuKept(r, world, gv, anchor, frame++, v);
        for (uint32_t i = 0; i < scene.objects.size(); ++i) {
            bool ref = objectInFrustum(v, scene.meshes[scene.objects[i].mesh], scene.objects[i].world);
            bool gpu = drawn.count(i) != 0;
            ++counts.pairs;
            counts.referenceVisible += ref;
            counts.gpuVisible += gpu;
            if (ref && !gpu) {
                ++counts.falseNegatives;
                if (counts.falseNegatives < 5)
                    ADD_FAILURE() << "object " << i << " visible in the reference but culled on the GPU";
            }
            counts.falsePositives += (!ref && gpu);
        }
    }
}

std::vector<View> randomViews(int n, std::mt19937_64& rng, const glm::dvec3& origin) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), u01(0.0, 1.0);
    std::vector<View> views;
    for (int i = 0; i < n; ++i) {
        glm::dvec3 eye = origin + glm::dvec3(u(rng), u(rng), u(rng)) * 60.0;
        glm::dvec3 dir(u(rng), u(rng), u(rng));
        float fov = float((20 + 100 * u01(rng)) * M_PI / 180);
        uint32_t w = 16 + uint32_t(u01(rng) * 48), h = 16 + uint32_t(u01(rng) * 48); // aspect 0.25..4
        float znear = float(std::pow(10.0, -3 + 3 * u01(rng)));
        views.push_back(makeView(eye, eye + dir, glm::dvec3(0, 1, 0), fov, w, h, znear, 0.0f));
    }
    return views;
}

class CullAccuracy : public GlTest {};
} // namespace

TEST_F(CullAccuracy, MillionRandomPairsHaveNoFalseNegatives) {
    std::mt19937_64 rng(20261214);
    Counts c;
    Scene s = makeCullScene(50000, rng, glm::dvec3(0.0));
    compareViews(s, randomViews(20, rng, glm::dvec3(0.0)), c);
    EXPECT_GE(c.pairs, 1000000u);
    EXPECT_EQ(c.falseNegatives, 0u);
    std::printf("cull accuracy: %llu pairs, reference visible %llu, GPU visible %llu, false negatives %llu, "
                "false positives %llu (%.4f%% of culled)\n",
                (unsigned long long)c.pairs, (unsigned long long)c.referenceVisible, (unsigned long long)c.gpuVisible,
                (unsigned long long)c.falseNegatives, (unsigned long long)c.falsePositives,
                100.0 * double(c.falsePositives) / double(std::max<uint64_t>(1, c.pairs - c.referenceVisible)));
    // Conservative margins must stay small: well under 1% of culled objects drawn anyway.
    EXPECT_LT(double(c.falsePositives), 0.01 * double(c.pairs - c.referenceVisible));
}

TEST_F(CullAccuracy, TenMillionUnitsFromTheOriginToo) {
    std::mt19937_64 rng(7);
    Counts c;
    const glm::dvec3 far(1.0e7, -4.0e6, 9.0e6);
    Scene s = makeCullScene(20000, rng, far);
    compareViews(s, randomViews(10, rng, far), c);
    EXPECT_EQ(c.falseNegatives, 0u);
    std::printf("cull accuracy at 1e7: %llu pairs, false negatives %llu, false positives %llu\n",
                (unsigned long long)c.pairs, (unsigned long long)c.falseNegatives,
                (unsigned long long)c.falsePositives);
}

TEST_F(CullAccuracy, HandMadeHardCases) {
    // Camera at the origin looking down -Z with znear 0.1, 90 degrees.
    View v = makeView(glm::dvec3(0.0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), float(M_PI / 2), 64, 64, 0.1f, 0.0f);
    std::mt19937_64 rng(1);
    Scene s = makeCullScene(0, rng, glm::dvec3(0.0));
    struct Case {
        const char* what;
        glm::dmat4 world;
        bool visible; // expected from geometry (and the reference must agree)
    };
    auto at = [](double x, double y, double z, double sc) {
        return glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(x, y, z)), glm::dvec3(sc));
    };
    const Case cases[] = {
        {"straddles the near plane", at(0, 0, -0.05, 0.1), true},
        {"centre behind the eye, reaches in front", at(0, 0, 0.5, 1.0), true},
        {"wholly behind the camera", at(0, 0, 5, 1.0), false},
        {"just outside the left plane", at(-12.5, 0, -10, 1.0), false},
        {"touching the left plane", at(-10.9, 0, -10, 1.0), true},
        {"enormous, around the camera", at(0, 0, 0, 1.0e6), true},
        {"tiny, in view", at(0.1, 0.1, -3, 1.0e-6), true},
        {"tiny, behind", at(0.1, 0.1, 3, 1.0e-6), false},
        {"zero scale in view", at(0, 0, -3, 0.0), true},
        {"zero scale behind", at(0, 0, 3, 0.0), false},
        {"mirrored in view", glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(1, 0, -5)), glm::dvec3(-1, 1, 1)), true},
        {"flattened 1000:1, edge-on", glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(0, 0, -8)), glm::dvec3(1000, 0.001, 1)), true},
        {"far along the view axis", at(0, 0, -1.0e6, 10.0), true},
    };
    for (const Case& k : cases) {
        Object o;
        o.mesh = 0;
        o.material = 0;
        o.world = k.world;
        s.objects.push_back(o);
    }
    World world(s);
    IndirectRenderer r;
    std::string why;
    ASSERT_TRUE(r.init(world, RenderOptions{CullMode::Frustum, DrawPath::Mdic}, why)) << why;
    ViewGpu gv("cull");
    AnchorTracker anchor;
    std::set<uint32_t> drawn = gpuKept(r, world, gv, anchor, 0, v);
    for (size_t i = 0; i < std::size(cases); ++i) {
        SCOPED_TRACE(cases[i].what);
        bool ref = objectInFrustum(v, s.meshes[0], s.objects[i].world);
        EXPECT_EQ(ref, cases[i].visible) << "reference";
        if (ref) {
            EXPECT_TRUE(drawn.count(uint32_t(i))) << "GPU culled a visible object";
        }
        if (!cases[i].visible) {
            EXPECT_FALSE(drawn.count(uint32_t(i))) << "GPU kept an object well outside";
        }
    }
}
