// Shadow planning (render/shadow_plan.h): the light cameras hold what they must (spot cones, cube faces, cascades
// over the main frustum and the casters toward the light), cascades keep their size under rotation and move by
// whole texels under translation, a small scene gets cascades over its own depth range, only the first directional
// light is shadowed, the atlas allocator never overlaps and drops lights exactly and in order, and a scene 10^7
// units from the origin plans the same as at the origin.
#include "box_scene.h"
#include "breach/render/shadow_plan.h"

#include "breach/render/cull_reference.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using namespace breach;

namespace {

using breach::test::addBox;

constexpr double kPlanPi = 3.14159265358979323846;

double planDeg(double d) { return d * kPlanPi / 180.0; }

// The margin of the tightest frustum plane (>= 0 inside), on camera-relative planes as the culling uses them.
double frustumMargin(const View& v, const glm::dvec3& p) {
    double m = 1e300;
    for (int i = 0; i < v.planeCount; ++i) {
        const Plane& pl = v.planes[size_t(i)];
        m = std::min(m, glm::dot(pl.n, p - v.eye) + pl.d);
    }
    return m;
}

glm::dvec3 randomUnit(std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    glm::dvec3 d;
    do d = glm::dvec3(n(rng), n(rng), n(rng));
    while (glm::length(d) < 1e-6);
    return glm::normalize(d);
}

// Two unit vectors orthogonal to d and to each other.
void basis(const glm::dvec3& d, glm::dvec3& a, glm::dvec3& b) {
    a = glm::normalize(glm::cross(d, std::abs(d.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0)));
    b = glm::cross(d, a);
}


// Two 1 m boxes at centre -/+ reach on every axis: the scene's world bounds hold the cube of half side reach around
// centre, so from an eye near centre, whatever the view direction, the scene reaches behind the near plane and past
// a shadow distance below reach, and the cascades serve [znear, shadowDistance] (a large world, not a small scene
// that the cascades would fit; see CascadesFitTheScenesDepthRange).
void addSceneReach(Scene& s, const glm::dvec3& centre, double reach) {
    addBox(s, centre - glm::dvec3(reach), {1, 1, 1});
    addBox(s, centre + glm::dvec3(reach), {1, 1, 1});
}

Light spotLight(const glm::dvec3& pos, const glm::dvec3& dir, float outer, float range, bool cast = true) {
    Light l;
    l.type = LightType::Spot;
    l.position = pos;
    l.direction = glm::vec3(dir);
    l.outerCone = outer;
    l.innerCone = outer * 0.5f;
    l.range = range;
    l.intensity = 10.0f;
    l.castShadows = cast;
    return l;
}

Light pointLight(const glm::dvec3& pos, float range, float intensity = 10.0f) {
    Light l;
    l.type = LightType::Point;
    l.position = pos;
    l.range = range;
    l.intensity = intensity;
    l.castShadows = true;
    return l;
}

Light sun(const glm::dvec3& dir) {
    Light l;
    l.type = LightType::Directional;
    l.direction = glm::vec3(glm::normalize(dir));
    l.intensity = 3.0f;
    l.castShadows = true;
    return l;
}

// A point of the main view's frustum: ndc x, y in [-1, 1], view depth z.
glm::dvec3 frustumPoint(const View& v, double x, double y, double z) {
    const double tx = 1.0 / v.projection[0][0], ty = 1.0 / v.projection[1][1];
    return v.eye + viewForward(v) * z + viewRight(v) * (x * tx * z) + viewUp(v) * (y * ty * z);
}

// Texel coordinates of a world point in a shadow view's tile (double, through the view's own matrices).
glm::dvec2 tileTexel(const ShadowView& sv, const glm::dvec3& p) {
    const glm::dvec4 clip = sv.view.projection * sv.view.rotation * glm::dvec4(p - sv.view.eye, 1.0);
    return (glm::dvec2(clip) / clip.w * 0.5 + 0.5) * double(sv.rect.size);
}

const ShadowView* cascade(const ShadowPlan& plan, uint32_t light, uint32_t index) {
    const LightShadow& ls = plan.lights[light];
    if (ls.firstSlot < 0 || index >= ls.slotCount) return nullptr;
    return &plan.views[size_t(ls.firstSlot) + index];
}

bool overlaps(const AtlasRect& a, const AtlasRect& b) {
    return a.x < b.x + b.size && b.x < a.x + a.size && a.y < b.y + b.size && b.y < a.y + a.size;
}

void expectTilesDisjointInAtlas(const ShadowPlan& plan) {
    for (size_t i = 0; i < plan.views.size(); ++i) {
        const AtlasRect& a = plan.views[i].rect;
        EXPECT_GT(a.size, 0u);
        EXPECT_LE(a.x + a.size, plan.atlasSize);
        EXPECT_LE(a.y + a.size, plan.atlasSize);
        EXPECT_EQ(plan.views[i].view.width, a.size);
        EXPECT_EQ(plan.views[i].view.height, a.size);
        for (size_t j = i + 1; j < plan.views.size(); ++j) EXPECT_FALSE(overlaps(a, plan.views[j].rect)) << i << " " << j;
    }
}

// --- spot ------------------------------------------------------------------------------------------------------

TEST(ShadowPlan, SpotViewContainsItsWholeConeUpToItsRange) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int trial = 0; trial < 60; ++trial) {
        const glm::dvec3 pos(u01(rng) * 100 - 50, u01(rng) * 20, u01(rng) * 100 - 50);
        const glm::dvec3 dir = randomUnit(rng);
        const float outer = float(0.05 + u01(rng) * (planDeg(79.0) - 0.05));
        const float range = float(0.5 + u01(rng) * 150.0);
        Scene s;
        s.lights.push_back(spotLight(pos, dir, outer, range));
        const View main = makeView(pos + glm::dvec3(0, 0, 3.0 * range), pos, glm::dvec3(0, 1, 0), float(planDeg(60)), 640,
                                   480, 0.1f, 0.0f);
        const ShadowPlan plan = planShadows(s, main);
        ASSERT_EQ(plan.lights[0].status, ShadowStatus::Shadowed) << trial;
        ASSERT_EQ(plan.lights[0].slotCount, 1u);
        const ShadowView& sv = plan.views[size_t(plan.lights[0].firstSlot)];
        EXPECT_EQ(sv.kind, ShadowViewKind::Spot);
        EXPECT_FALSE(sv.orthographic);
        EXPECT_EQ(sv.view.width, sv.view.height);
        EXPECT_EQ(sv.view.planeCount, 6); // finite far plane
        const double zn = std::min(std::max(kShadowMinNear, double(range) * kShadowNearFraction), 0.5 * double(range));
        EXPECT_NEAR(double(sv.view.znear), zn, 1e-6 * zn);
        EXPECT_NEAR(double(sv.view.zfar), double(range), 1e-6 * range);
        glm::dvec3 a, b;
        basis(dir, a, b);
        // The cone's boundary, past the near plane (a perspective view clips its apex: depth s cos(outer) >= zn).
        const double sMin = zn / std::cos(double(outer));
        for (int k = 0; k < 200; ++k) {
            const double phi = u01(rng) * 2 * kPlanPi, sdist = sMin + u01(rng) * (double(range) - sMin);
            const glm::dvec3 ray = std::cos(double(outer)) * dir +
                                   std::sin(double(outer)) * (std::cos(phi) * a + std::sin(phi) * b);
            EXPECT_GE(frustumMargin(sv.view, pos + ray * sdist), -1e-9 * range) << trial << " " << k;
        }
        EXPECT_GE(frustumMargin(sv.view, pos + dir * double(range)), -1e-9 * range); // the far end of the axis
        // Tight: along the view's right axis the frustum ends at outer + the 1 degree margin.
        const double past = double(outer) + planDeg(1.0) + 0.01;
        const glm::dvec3 side = std::cos(past) * dir + std::sin(past) * viewRight(sv.view);
        EXPECT_LT(frustumMargin(sv.view, pos + side * (0.5 * range)), 0.0) << trial;
    }
}

TEST(ShadowPlan, SpotWiderThanEightyDegreesGetsSixCubeFaces) {
    Scene s;
    s.lights.push_back(spotLight({0, 0, 0}, {0, -1, 0}, float(planDeg(85)), 10.0f));
    const View main = makeView({0, 0, 30}, {0, 0, 0}, {0, 1, 0}, float(planDeg(60)), 640, 480, 0.1f, 0.0f);
    const ShadowPlan plan = planShadows(s, main);
    ASSERT_EQ(plan.lights[0].status, ShadowStatus::Shadowed);
    EXPECT_EQ(plan.lights[0].kind, ShadowViewKind::CubeFace);
    EXPECT_EQ(plan.lights[0].slotCount, 6u);
}

TEST(ShadowPlan, LightWithoutARangeShadowsCastersCloseToIt) {
    // No range: the light reaches as far as its intensity does (500 cd: sqrt(500 * 1024) = 716 m), and the near
    // plane must not grow with that: a caster 5 cm in front of the light is inside its view's depth range.
    Scene s;
    Light l = spotLight({0, 2, 0}, {0, -1, 0}, 0.5f, 0.0f);
    l.intensity = 500.0f;
    s.lights.push_back(l);
    const View main = makeView({0, 3, 10}, {0, 0, 0}, {0, 1, 0}, float(planDeg(60)), 640, 480, 0.1f, 0.0f);
    const ShadowPlan plan = planShadows(s, main);
    ASSERT_EQ(plan.lights[0].status, ShadowStatus::Shadowed);
    const View& v = plan.views[size_t(plan.lights[0].firstSlot)].view;
    EXPECT_NEAR(double(v.zfar), std::sqrt(500.0 * 1024.0), 0.5);
    EXPECT_LT(double(v.znear), 0.05);
    EXPECT_GE(double(v.znear), kShadowMinNear);
}

// --- point -----------------------------------------------------------------------------------------------------

TEST(ShadowPlan, CubeFacesFollowTheGlConventionAndCoverEveryDirectionOnce) {
    // GL_TEXTURE_CUBE_MAP_POSITIVE_X + i: +X, -X, +Y, -Y, +Z, -Z, with the conventional up vectors.
    const glm::dvec3 fwd[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::dvec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    for (int f = 0; f < 6; ++f) {
        EXPECT_EQ(kCubeFaces[size_t(f)].forward, fwd[f]);
        EXPECT_EQ(kCubeFaces[size_t(f)].up, up[f]);
    }
    const glm::dvec3 pos(3, 4, -5);
    Scene s;
    s.lights.push_back(pointLight(pos, 20.0f));
    const View main = makeView({0, 0, 60}, {0, 0, 0}, {0, 1, 0}, float(planDeg(60)), 640, 480, 0.1f, 0.0f);
    const ShadowPlan plan = planShadows(s, main);
    ASSERT_EQ(plan.lights[0].status, ShadowStatus::Shadowed);
    ASSERT_EQ(plan.lights[0].slotCount, 6u);
    const ShadowView* faces = &plan.views[size_t(plan.lights[0].firstSlot)];
    for (uint32_t f = 0; f < 6; ++f) {
        EXPECT_EQ(faces[f].kind, ShadowViewKind::CubeFace);
        EXPECT_EQ(faces[f].index, f);
        EXPECT_EQ(faces[f].view.width, faces[f].view.height);
        EXPECT_EQ(faces[f].view.projection[0][0], 1.0); // exactly 90 degrees
        EXPECT_EQ(faces[f].view.projection[1][1], 1.0);
        EXPECT_NEAR(glm::length(viewForward(faces[f].view) - fwd[f]), 0.0, 1e-15);
        EXPECT_NEAR(glm::length(viewUp(faces[f].view) - up[f]), 0.0, 1e-15);
    }
    auto containing = [&](const glm::dvec3& d, std::vector<int>& which) {
        which.clear();
        for (int f = 0; f < 6; ++f)
            if (frustumMargin(faces[f].view, pos + d * 5.0) >= -1e-12) which.push_back(f);
    };
    std::mt19937 rng(5);
    std::vector<int> which;
    int shared = 0;
    for (int k = 0; k < 20000; ++k) {
        const glm::dvec3 d = randomUnit(rng);
        containing(d, which);
        ASSERT_GE(which.size(), 1u) << d.x << " " << d.y << " " << d.z;
        EXPECT_NE(std::find(which.begin(), which.end(), cubeFaceOf(d)), which.end());
        if (which.size() > 1) { // only on an edge: the two largest |components| are equal
            double c[3] = {std::abs(d.x), std::abs(d.y), std::abs(d.z)};
            std::sort(c, c + 3);
            EXPECT_NEAR(c[2], c[1], 1e-11);
            ++shared;
        }
    }
    EXPECT_LT(shared, 5); // random directions essentially never fall on an edge
    containing(glm::normalize(glm::dvec3(1, -1, 0)), which);
    EXPECT_EQ(which, (std::vector<int>{0, 3})); // +X and -Y share that edge
    containing(glm::normalize(glm::dvec3(-1, 1, 1)), which);
    EXPECT_EQ(which, (std::vector<int>{1, 2, 4})); // a corner: three faces
    EXPECT_EQ(cubeFaceOf({0.2, -0.9, 0.1}), 3);
    EXPECT_EQ(cubeFaceOf({0.2, 0.1, -0.9}), 5);
}

// --- cascades --------------------------------------------------------------------------------------------------

TEST(ShadowPlan, CascadeSplitsIncreaseAndShortRangesGetFewerCascades) {
    EXPECT_EQ(cascadeCountFor(0.1, 200.0, 4), 4u);
    EXPECT_EQ(cascadeCountFor(0.1, 2.0, 4), 2u);  // 20 : 1 is two cascades of at least 4 : 1
    EXPECT_EQ(cascadeCountFor(0.1, 0.3, 4), 1u);
    EXPECT_EQ(cascadeCountFor(0.1, 0.1, 4), 0u);
    EXPECT_EQ(cascadeCountFor(0.1, 1e6, 3), 3u);
    for (double lambda : {0.5, 0.75, 0.8}) {
        const std::vector<double> s = cascadeSplits(0.1, 200.0, 4, lambda);
        ASSERT_EQ(s.size(), 5u);
        EXPECT_EQ(s.front(), 0.1);
        EXPECT_EQ(s.back(), 200.0);
        for (size_t i = 1; i < s.size(); ++i) {
            EXPECT_GT(s[i], s[i - 1]);
            if (i + 1 < s.size()) { // between the logarithmic and the uniform split
                const double t = double(i) / 4.0;
                const double lg = 0.1 * std::pow(2000.0, t), un = 0.1 + 199.9 * t;
                EXPECT_NEAR(s[i], lambda * lg + (1 - lambda) * un, 1e-12 * s[i]);
                EXPECT_GT(s[i], lg);
                EXPECT_LT(s[i], un);
            }
        }
    }
    // Through the plan: a main view whose far plane is 1.5 away gets fewer cascades than one with an infinite far
    // (the ground reaches 300 m every way, past the shadow distance: the scene does not shorten the range).
    Scene s;
    s.lights.push_back(sun({0.3, -1, 0.2}));
    addBox(s, {0, -1, 0}, {600, 1, 600});
    const View shortView = makeView({0, 1, 0}, {0, 1, -1}, {0, 1, 0}, float(planDeg(60)), 640, 480, 0.1f, 1.5f);
    const View longView = makeView({0, 1, 0}, {0, 1, -1}, {0, 1, 0}, float(planDeg(60)), 640, 480, 0.1f, 0.0f);
    const ShadowPlan ps = planShadows(s, shortView), pl = planShadows(s, longView);
    EXPECT_EQ(ps.lights[0].slotCount, 1u);
    EXPECT_EQ(pl.lights[0].slotCount, 4u);
    EXPECT_EQ(ps.views[0].splitFar, 1.5);
    EXPECT_EQ(pl.views[3].splitFar, ShadowSettings{}.shadowDistance);
}

TEST(ShadowPlan, SliceSphereHoldsTheSliceAndTouchesItsCorners) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        const double tx = 0.1 + 3 * u01(rng), ty = 0.1 + 2 * u01(rng), n = 0.01 + u01(rng) * 50, f = n * (1.01 + 20 * u01(rng));
        double c = 0.0, r = 0.0;
        sliceBoundingSphere(tx, ty, n, f, c, r);
        const double k2 = tx * tx + ty * ty;
        const double dn = std::sqrt((n - c) * (n - c) + k2 * n * n), df = std::sqrt((f - c) * (f - c) + k2 * f * f);
        EXPECT_LE(dn, r * (1 + 1e-12));
        EXPECT_LE(df, r * (1 + 1e-12));
        EXPECT_NEAR(df, r, 1e-12 * r); // the far corners are always on it
        if (c < f) { // the near corners too, unless the centre sits on the far plane
            EXPECT_NEAR(dn, r, 1e-12 * r);
        } else {
            EXPECT_NEAR(r, std::sqrt(k2) * f, 1e-12 * r);
        }
    }
}

TEST(ShadowPlan, CascadesCoverTheMainFrustumUpToTheShadowDistance) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    ShadowSettings st;
    st.shadowDistance = 150.0;
    for (int trial = 0; trial < 20; ++trial) {
        const glm::dvec3 eye(u01(rng) * 200 - 100, 1 + u01(rng) * 30, u01(rng) * 200 - 100);
        const glm::dvec3 fwd = randomUnit(rng);
        const View main = makeView(eye, eye + fwd, {0, 1, 0}, float(planDeg(30 + u01(rng) * 60)),
                                   uint32_t(200 + u01(rng) * 1800), uint32_t(200 + u01(rng) * 1000),
                                   float(0.05 + u01(rng) * 0.5), 0.0f);
        glm::dvec3 ld = randomUnit(rng);
        if (ld.y > 0) ld.y = -ld.y;
        Scene s;
        s.lights.push_back(sun(ld));
        addBox(s, {0, -1, 0}, {400, 1, 400});
        addSceneReach(s, eye, 2.0 * st.shadowDistance); // the scene everywhere the view looks, up to 150 and beyond
        const ShadowPlan plan = planShadows(s, main, st);
        ASSERT_EQ(plan.lights[0].status, ShadowStatus::Shadowed);
        const uint32_t n = plan.lights[0].slotCount;
        ASSERT_EQ(n, 4u);
        for (uint32_t c = 0; c < n; ++c) {
            const ShadowView& sv = *cascade(plan, 0, c);
            EXPECT_TRUE(sv.orthographic);
            EXPECT_EQ(sv.view.planeCount, 6);
            if (c > 0) {
                EXPECT_EQ(sv.splitNear, cascade(plan, 0, c - 1)->splitFar);
            }
            EXPECT_NEAR(sv.halfExtent, sv.texelWorld * sv.rect.size * 0.5, 1e-12 * sv.halfExtent);
        }
        EXPECT_EQ(cascade(plan, 0, 0)->splitNear, double(main.znear));
        EXPECT_EQ(cascade(plan, 0, n - 1)->splitFar, 150.0);
        auto check = [&](const glm::dvec3& p, double z) {
            bool any = false, own = false;
            for (uint32_t c = 0; c < n; ++c) {
                const ShadowView& sv = *cascade(plan, 0, c);
                const bool in = frustumMargin(sv.view, p) >= -1e-9 * sv.halfExtent;
                any = any || in;
                if (z >= sv.splitNear && z <= sv.splitFar) own = own || in;
            }
            EXPECT_TRUE(any && own) << trial << " depth " << z;
        };
        for (int k = 0; k < 2000; ++k) {
            const double z = double(main.znear) + u01(rng) * (150.0 - double(main.znear));
            const double x = u01(rng) * 2 - 1, y = u01(rng) * 2 - 1;
            check(frustumPoint(main, x, y, z), z);
        }
        for (uint32_t c = 0; c <= n; ++c) { // the slices' corners, the extreme points
            const double z = c == 0 ? double(main.znear) : cascade(plan, 0, c - 1)->splitFar;
            for (int corner = 0; corner < 4; ++corner)
                check(frustumPoint(main, corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, z), z);
        }
    }
}

TEST(ShadowPlan, CascadesFitTheScenesDepthRange) {
    // A scene of a few metres seen from about 50 m: the cascades serve only the depths where it is, from its
    // nearest corner to its farthest (along the view axis), rounded out to powers of sqrt(2) (so the cascades keep
    // their size while the camera moves within a step), not [znear, shadowDistance].
    Scene s;
    s.lights.push_back(sun({0.3, -1, 0.2}));
    const glm::dvec3 centre(2.0, 1.0, -3.0), size(4.0, 2.0, 3.0);
    addBox(s, centre, size);
    const glm::dvec3 eye = centre + glm::dvec3(20.0, 15.0, 43.0); // 49.2 m away, looking slightly past the box
    const View main = makeView(eye, centre + glm::dvec3(0.5, -0.25, 0.0), {0, 1, 0}, float(planDeg(60)), 1280, 720, 0.1f,
                               0.0f);
    auto cornerDepths = [&](const glm::dvec3& c, const glm::dvec3& sz, double& lo, double& hi) {
        lo = 1e300;
        hi = -1e300;
        for (int k = 0; k < 8; ++k) {
            const glm::dvec3 p = c + 0.5 * sz * glm::dvec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
            const double d = glm::dot(p - main.eye, viewForward(main));
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
    };
    double lo = 0.0, hi = 0.0;
    cornerDepths(centre, size, lo, hi);
    ASSERT_GT(lo, 40.0);
    ASSERT_LT(hi, 60.0);
    // sqrt(2) steps: 45.25 <= 47.3 and 52.1 <= 64.
    lo = std::exp2(std::floor(2.0 * std::log2(lo)) * 0.5);
    hi = std::exp2(std::ceil(2.0 * std::log2(hi)) * 0.5);
    EXPECT_NEAR(lo, 32.0 * std::sqrt(2.0), 1e-9);
    EXPECT_NEAR(hi, 64.0, 1e-9);
    ShadowPlan plan = planShadows(s, main);
    ASSERT_EQ(plan.lights[0].status, ShadowStatus::Shadowed);
    const uint32_t n = plan.lights[0].slotCount;
    ASSERT_GE(n, 1u);
    EXPECT_EQ(n, cascadeCountFor(lo, hi, ShadowSettings{}.maxCascades)); // a short ratio: one cascade
    EXPECT_NEAR(cascade(plan, 0, 0)->splitNear, lo, 1e-9 * lo);
    EXPECT_NEAR(cascade(plan, 0, n - 1)->splitFar, hi, 1e-9 * hi);
    // The whole box is inside its cascade.
    const ShadowView& c0 = *cascade(plan, 0, 0);
    for (int k = 0; k < 8; ++k)
        EXPECT_GE(frustumMargin(c0.view, centre + 0.5 * size * glm::dvec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1)),
                  0.0) << k;

    // The main view's far plane (and the shadow distance) still cut the range: the box spans past zfar.
    const View cut = makeView(main.eye, centre + glm::dvec3(0.5, -0.25, 0.0), {0, 1, 0}, float(planDeg(60)), 1280, 720,
                              0.1f, 50.0f);
    plan = planShadows(s, cut);
    ASSERT_EQ(plan.lights[0].status, ShadowStatus::Shadowed);
    EXPECT_NEAR(cascade(plan, 0, 0)->splitNear, lo, 1e-9 * lo);
    EXPECT_EQ(cascade(plan, 0, plan.lights[0].slotCount - 1)->splitFar, double(cut.zfar));

    // A scene entirely behind the camera: no depth range to shadow, the sun is out of view and has no views.
    plan = planShadows(s, makeView(eye, eye + (eye - centre), {0, 1, 0}, float(planDeg(60)), 1280, 720, 0.1f, 0.0f));
    EXPECT_EQ(plan.lights[0].status, ShadowStatus::OutOfView);
    EXPECT_EQ(plan.lights[0].firstSlot, -1);
    EXPECT_EQ(plan.lights[0].slotCount, 0u);
    EXPECT_TRUE(plan.views.empty());
    EXPECT_EQ(plan.castingLights, 1u);
    EXPECT_EQ(plan.outOfViewLights, 1u);
    EXPECT_EQ(plan.shadowedLights, 0u);
    // Entirely beyond the shadow distance too.
    ShadowSettings st;
    st.shadowDistance = 0.5 * lo;
    plan = planShadows(s, main, st);
    EXPECT_EQ(plan.lights[0].status, ShadowStatus::OutOfView);
    EXPECT_TRUE(plan.views.empty());
}

TEST(ShadowPlan, CascadeBoxKeepsItsSizeWhenTheCameraRotatesInPlace) {
    std::mt19937 rng(8);
    Scene s;
    s.lights.push_back(sun({0.4, -0.8, -0.45}));
    addBox(s, {0, -1, 0}, {300, 1, 300});
    const glm::dvec3 eye(12.5, 3.0, -7.25);
    // The scene past the shadow distance in every direction: a view looking up sees as deep a scene as one looking
    // along the ground (in a small scene the depth range, and so the box, follows what the view sees).
    addSceneReach(s, eye, 300.0);
    ShadowPlan first;
    for (int k = 0; k < 50; ++k) {
        const View main = makeView(eye, eye + randomUnit(rng), {0, 1, 0}, float(planDeg(55)), 1280, 720, 0.1f, 0.0f);
        const ShadowPlan plan = planShadows(s, main);
        ASSERT_EQ(plan.lights[0].slotCount, 4u);
        if (k == 0) {
            first = plan;
            continue;
        }
        for (uint32_t c = 0; c < 4; ++c) {
            const ShadowView &a = *cascade(first, 0, c), &b = *cascade(plan, 0, c);
            EXPECT_EQ(a.sphereRadius, b.sphereRadius);
            EXPECT_EQ(a.halfExtent, b.halfExtent);
            EXPECT_EQ(a.texelWorld, b.texelWorld);
            EXPECT_EQ(a.view.projection[0][0], b.view.projection[0][0]);
            EXPECT_EQ(a.view.projection[1][1], b.view.projection[1][1]);
            EXPECT_EQ(a.rect, b.rect);
        }
    }
}

// A camera moving by fractions of a texel: a fixed world point stays on the same spot of its texel in every
// cascade (its texel coordinates change by whole numbers only). The scene reaches past the shadow distance every
// way, so the cascades' depth range, and with it their texel size, stays [znear, shadowDistance] as the camera moves.
void expectWholeTexelSteps(const glm::dvec3& origin) {
    Scene s;
    s.lights.push_back(sun({0.4, -0.8, -0.45}));
    addBox(s, origin + glm::dvec3(0, -1, 0), {300, 1, 300});
    addSceneReach(s, origin, 300.0);
    const glm::dvec3 fwd = glm::normalize(glm::dvec3(0.3, -0.2, -1.0));
    const glm::dvec3 step = glm::normalize(glm::dvec3(0.7, 0.1, -0.4));
    const glm::dvec3 p = origin + glm::dvec3(1.3, 0.2, -4.1); // a world point in the first cascade
    glm::dvec3 eye = origin + glm::dvec3(0.0, 2.0, 0.0);
    const ShadowPlan base = planShadows(s, makeView(eye, eye + fwd, {0, 1, 0}, float(planDeg(55)), 1280, 720, 0.1f, 0.0f));
    ASSERT_EQ(base.lights[0].slotCount, 4u);
    std::vector<glm::dvec2> start;
    for (uint32_t c = 0; c < 4; ++c) start.push_back(tileTexel(*cascade(base, 0, c), p));
    std::mt19937 rng(2);
    std::uniform_real_distribution<double> frac(0.05, 0.95);
    const double texel0 = cascade(base, 0, 0)->texelWorld;
    double moved = 0.0, maxShift = 0.0;
    for (int k = 0; k < 100; ++k) {
        const double len = frac(rng) * texel0;
        eye += step * len;
        moved += len;
        const ShadowPlan plan =
            planShadows(s, makeView(eye, eye + fwd, {0, 1, 0}, float(planDeg(55)), 1280, 720, 0.1f, 0.0f));
        for (uint32_t c = 0; c < 4; ++c) {
            const glm::dvec2 d = tileTexel(*cascade(plan, 0, c), p) - start[c];
            EXPECT_NEAR(d.x, std::round(d.x), 1e-3) << "cascade " << c << " step " << k;
            EXPECT_NEAR(d.y, std::round(d.y), 1e-3) << "cascade " << c << " step " << k;
            maxShift = std::max(maxShift, std::max(std::abs(d.x), std::abs(d.y)));
        }
    }
    EXPECT_GT(moved, 40.0 * texel0);
    EXPECT_GE(maxShift, 10.0); // the maps did move, by whole texels
}

TEST(ShadowPlan, CascadeSnappingMovesTheMapByWholeTexels) { expectWholeTexelSteps(glm::dvec3(0.0)); }

TEST(ShadowPlan, CasterBetweenTheLightAndTheSliceIsInsideTheCascade) {
    Scene s;
    s.lights.push_back(sun({0.3, -1.0, 0.2}));
    addBox(s, {0, -0.5, -40}, {200, 1, 200}); // ground, in view
    const View main = makeView({0, 2, 0}, {0, 2, -1}, {0, 1, 0}, float(planDeg(60)), 800, 600, 0.1f, 0.0f);
    // Probe the first cascade's geometry without the caster, then put a caster above its slice, toward the light.
    const ShadowPlan probe = planShadows(s, main);
    const ShadowView& c0 = *cascade(probe, 0, 0);
    const glm::dvec3 toLight = -glm::normalize(glm::dvec3(0.3, -1.0, 0.2));
    const glm::dvec3 casterPos = c0.sphereCenter + toLight * (c0.sphereRadius + 40.0);
    addBox(s, casterPos, {1, 1, 1});
    const Object& caster = s.objects.back();
    ASSERT_FALSE(objectInFrustum(main, s.meshes[0], caster.world)); // outside the main view (high above it)
    const ShadowPlan plan = planShadows(s, main);
    const ShadowView& c = *cascade(plan, 0, 0);
    EXPECT_TRUE(objectInFrustum(c.view, s.meshes[0], caster.world));
    EXPECT_GE(frustumMargin(c.view, casterPos), 0.0);
    // Without the scene's bounds the box would stop at the slice's sphere and miss it.
    const ShadowView bare = makeCascadeView(main, {0.3, -1.0, 0.2}, c.splitNear, c.splitFar, c.rect.size, 2,
                                            glm::dvec3(1.0), glm::dvec3(0.0));
    EXPECT_FALSE(objectInFrustum(bare.view, s.meshes[0], caster.world));
}

// --- atlas -----------------------------------------------------------------------------------------------------

TEST(ShadowAtlas, BuddyTilesNeverOverlapAndStayInsideTheAtlas) {
    std::mt19937 rng(4);
    for (int trial = 0; trial < 20; ++trial) {
        ShadowAtlasAllocator a(1024);
        std::vector<AtlasRect> rects;
        int failures = 0;
        while (failures < 20) {
            const uint32_t size = 16u << (rng() % 6); // 16 .. 512
            std::optional<AtlasRect> r = a.allocate(size);
            if (!r) {
                ++failures;
                continue;
            }
            EXPECT_EQ(r->size, size);
            EXPECT_EQ(r->x % size, 0u);
            EXPECT_EQ(r->y % size, 0u);
            EXPECT_LE(r->x + size, 1024u);
            EXPECT_LE(r->y + size, 1024u);
            for (const AtlasRect& o : rects) EXPECT_FALSE(overlaps(*r, o));
            rects.push_back(*r);
        }
        uint64_t area = 0;
        for (const AtlasRect& r : rects) area += uint64_t(r.size) * r.size;
        EXPECT_EQ(area, a.usedTexels());
        EXPECT_LE(area, 1024u * 1024u);
    }
    ShadowAtlasAllocator a(512);
    EXPECT_FALSE(a.allocate(1024).has_value());
    EXPECT_FALSE(a.allocate(96).has_value()); // not a power of two
    EXPECT_FALSE(a.allocate(0).has_value());
    // Decreasing sizes fill it completely: two 256s, four 128s, sixteen 64s.
    int count = 0;
    std::vector<uint32_t> sizes = {256, 256, 128, 128, 128, 128};
    sizes.insert(sizes.end(), 16, 64u);
    for (uint32_t s : sizes) count += a.allocate(s).has_value();
    EXPECT_EQ(count, 22);
    EXPECT_EQ(a.usedTexels(), 512u * 512u);
    EXPECT_FALSE(a.allocate(1).has_value());
}

TEST(ShadowAtlas, ShrinksTheLeastImportantFirstThenDrops) {
    auto sizes = [](const std::vector<TileAllocation>& r) {
        std::vector<uint32_t> s;
        for (const TileAllocation& a : r) s.push_back(a.size);
        return s;
    };
    // Everything fits: as asked.
    std::vector<TileAllocation> r = allocateShadowTiles({{1, 256, 0}, {6, 64, 0}, {1, 128, 0}}, 1024, 64, 64);
    EXPECT_EQ(sizes(r), (std::vector<uint32_t>{256, 64, 64})); // the third is capped by the more important second
    EXPECT_EQ(r[2].outcome, TileOutcome::Allocated);
    EXPECT_EQ(r[1].rects.size(), 6u);
    // Five 256s in a 512 atlas: the last halves to its floor, then the fourth halves.
    r = allocateShadowTiles({{1, 256, 0}, {1, 256, 0}, {1, 256, 0}, {1, 256, 0}, {1, 256, 0}}, 512, 64, 64);
    EXPECT_EQ(sizes(r), (std::vector<uint32_t>{256, 256, 256, 128, 64}));
    EXPECT_EQ(r[0].outcome, TileOutcome::Allocated);
    EXPECT_EQ(r[3].outcome, TileOutcome::Shrunk);
    EXPECT_EQ(r[4].outcome, TileOutcome::Shrunk);
    // Fixed-size cascades first: the spot shrinks to minTile, then goes.
    r = allocateShadowTiles({{4, 256, 256}, {1, 256, 0}}, 512, 64, 64);
    EXPECT_EQ(sizes(r), (std::vector<uint32_t>{256, 0}));
    EXPECT_EQ(r[1].outcome, TileOutcome::DroppedAtlas);
    EXPECT_TRUE(r[1].rects.empty());
    // The budget: the first request past it and every later one go, even one that would fit.
    r = allocateShadowTiles({{4, 64, 0}, {6, 64, 0}, {1, 64, 0}}, 4096, 64, 8);
    EXPECT_EQ(r[0].outcome, TileOutcome::Allocated);
    EXPECT_EQ(r[1].outcome, TileOutcome::DroppedBudget);
    EXPECT_EQ(r[2].outcome, TileOutcome::DroppedBudget);
    // Twenty minTile requests in room for sixteen: the last four go.
    r = allocateShadowTiles(std::vector<TileRequest>(20, TileRequest{1, 64, 0}), 256, 64, 64);
    for (size_t i = 0; i < 20; ++i)
        EXPECT_EQ(r[i].outcome, i < 16 ? TileOutcome::Allocated : TileOutcome::DroppedAtlas) << i;
}

// A street of lights in front of the camera: spots and points at random places, some casting.
Scene lightScene(std::mt19937& rng, int count, const glm::dvec3& origin = glm::dvec3(0.0)) {
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    Scene s;
    addBox(s, origin + glm::dvec3(0, -0.5, -50), {200, 1, 200});
    s.lights.push_back(sun({0.2, -1, 0.3}));
    for (int i = 0; i < count; ++i) {
        const double x = u01(rng) * 80 - 40, y = u01(rng) * 10, z = -2 - u01(rng) * 150;
        const glm::dvec3 pos = origin + glm::dvec3(x, y, z);
        const float range = float(1 + u01(rng) * 20);
        const double a = u01(rng), b = u01(rng), c = u01(rng);
        if (i % 3 == 0) s.lights.push_back(pointLight(pos, range, float(1 + a * 50)));
        else s.lights.push_back(spotLight(pos, {a - 0.5, -1.0, b - 0.5}, float(0.2 + c), range));
        s.lights.back().castShadows = i % 7 != 6;
    }
    return s;
}

View streetView(const glm::dvec3& origin = glm::dvec3(0.0)) {
    return makeView(origin + glm::dvec3(0, 3, 5), origin + glm::dvec3(0, 2, -10), {0, 1, 0}, float(planDeg(60)), 1280, 720,
                    0.1f, 0.0f);
}

TEST(ShadowPlan, SameInputGivesTheSamePlan) {
    std::mt19937 rng(21);
    const Scene s = lightScene(rng, 40);
    ShadowSettings st;
    st.atlasSize = 2048;
    const ShadowPlan a = planShadows(s, streetView(), st), b = planShadows(s, streetView(), st);
    ASSERT_EQ(a.views.size(), b.views.size());
    ASSERT_GT(a.views.size(), 10u);
    for (size_t i = 0; i < a.views.size(); ++i) {
        EXPECT_EQ(a.views[i].rect, b.views[i].rect);
        EXPECT_EQ(a.views[i].light, b.views[i].light);
        EXPECT_EQ(a.views[i].index, b.views[i].index);
        EXPECT_EQ(a.views[i].view.eye, b.views[i].view.eye);
        EXPECT_EQ(a.views[i].view.projection, b.views[i].view.projection);
        EXPECT_EQ(a.views[i].view.rotation, b.views[i].view.rotation);
        EXPECT_EQ(a.views[i].view.viewProj, b.views[i].view.viewProj);
    }
    for (size_t i = 0; i < a.lights.size(); ++i) {
        EXPECT_EQ(a.lights[i].status, b.lights[i].status);
        EXPECT_EQ(a.lights[i].firstSlot, b.lights[i].firstSlot);
        EXPECT_EQ(a.lights[i].tileSize, b.lights[i].tileSize);
    }
    EXPECT_EQ(a.droppedLights(), b.droppedLights());
}

TEST(ShadowPlan, MoreImportantLightsNeverGetSmallerTiles) {
    std::mt19937 rng(9);
    for (int trial = 0; trial < 30; ++trial) {
        const Scene s = lightScene(rng, 10 + int(rng() % 60));
        ShadowSettings st;
        st.atlasSize = trial % 2 ? 1024 : 2048; // small enough to shrink and drop
        const ShadowPlan plan = planShadows(s, streetView(), st);
        expectTilesDisjointInAtlas(plan);
        uint32_t views = 0, shadowed = 0;
        for (size_t i = 0; i < s.lights.size(); ++i) {
            const LightShadow& a = plan.lights[i];
            if (a.status != ShadowStatus::Shadowed) continue;
            ++shadowed;
            views += a.slotCount;
            for (uint32_t k = 0; k < a.slotCount; ++k) {
                const ShadowView& sv = plan.views[size_t(a.firstSlot) + k];
                EXPECT_EQ(sv.light, i);
                EXPECT_EQ(sv.index, k);
                EXPECT_EQ(sv.rect.size, a.tileSize);
            }
            if (s.lights[i].type != LightType::Directional) {
                EXPECT_GE(a.tileSize, st.minTile);
                EXPECT_LE(a.tileSize, st.maxTile);
            }
            for (size_t j = 0; j < s.lights.size(); ++j) {
                const LightShadow& b = plan.lights[j];
                if (b.status != ShadowStatus::Shadowed || a.rank >= b.rank) continue;
                EXPECT_GE(a.importance, b.importance);
                EXPECT_GE(a.tileSize, b.tileSize) << "light " << i << " rank " << a.rank << " vs " << j;
            }
        }
        EXPECT_EQ(views, plan.views.size());
        EXPECT_LE(views, st.maxViews);
        EXPECT_EQ(shadowed, plan.shadowedLights);
        EXPECT_EQ(plan.castingLights,
                  plan.shadowedLights + plan.droppedLights() + plan.outOfViewLights);
    }
}

TEST(ShadowPlan, OverfullAtlasAndBudgetReportDroppedLightsExactly) {
    Scene s;
    addBox(s, {0, -0.5, -50}, {200, 1, 200});
    for (int i = 0; i < 30; ++i) // farther lights look smaller: importance falls with i
        s.lights.push_back(spotLight({0, 2, -5.0 - 3.0 * i}, {0, -1, 0}, 0.6f, 4.0f));
    ShadowSettings st;
    st.atlasSize = 256; // room for sixteen 64 x 64 tiles
    st.minTile = st.maxTile = 64;
    ShadowPlan plan = planShadows(s, streetView(), st);
    EXPECT_EQ(plan.castingLights, 30u);
    EXPECT_EQ(plan.shadowedLights, 16u);
    EXPECT_EQ(plan.droppedAtlas, 14u);
    EXPECT_EQ(plan.droppedBudget, 0u);
    EXPECT_EQ(plan.views.size(), 16u);
    EXPECT_EQ(plan.usedTexels, 256u * 256u);
    expectTilesDisjointInAtlas(plan);
    for (size_t i = 0; i < 30; ++i) {
        EXPECT_EQ(plan.lights[i].rank, i);
        EXPECT_EQ(plan.lights[i].status, i < 16 ? ShadowStatus::Shadowed : ShadowStatus::DroppedAtlas) << i;
        EXPECT_EQ(plan.lights[i].firstSlot, i < 16 ? int32_t(i) : -1);
    }
    st.atlasSize = 4096;
    st.maxViews = 5;
    plan = planShadows(s, streetView(), st);
    EXPECT_EQ(plan.shadowedLights, 5u);
    EXPECT_EQ(plan.droppedBudget, 25u);
    EXPECT_EQ(plan.droppedAtlas, 0u);
    for (size_t i = 0; i < 30; ++i)
        EXPECT_EQ(plan.lights[i].status, i < 5 ? ShadowStatus::Shadowed : ShadowStatus::DroppedBudget) << i;
}

TEST(ShadowPlan, EveryLightHasAStatus) {
    Scene s;
    addBox(s, {0, -0.5, -50}, {200, 1, 200});
    s.lights.push_back(spotLight({0, 2, -10}, {0, -1, 0}, 0.5f, 5.0f, false)); // not casting
    s.lights.push_back(pointLight({0, 2, 100}, 5.0f));                          // behind the camera
    s.lights.push_back(pointLight({0, 2, -10}, 5.0f, 0.0f));                    // emits nothing
    s.lights.push_back(pointLight({0, 2, -10}, 5.0f));                          // shadowed
    s.lights.push_back(sun({0, 0, 0}));                                         // no direction
    const ShadowPlan plan = planShadows(s, streetView());
    EXPECT_EQ(plan.lights[0].status, ShadowStatus::NotCasting);
    EXPECT_EQ(plan.lights[1].status, ShadowStatus::OutOfView);
    EXPECT_EQ(plan.lights[2].status, ShadowStatus::Invalid);
    EXPECT_EQ(plan.lights[3].status, ShadowStatus::Shadowed);
    EXPECT_EQ(plan.lights[4].status, ShadowStatus::Invalid);
    EXPECT_EQ(plan.castingLights, 2u);
    EXPECT_EQ(plan.outOfViewLights, 1u);
    EXPECT_EQ(plan.shadowedLights, 1u);
    EXPECT_EQ(plan.lights[3].firstSlot, 0);
    EXPECT_EQ(plan.lights[0].firstSlot, -1);
}

TEST(ShadowPlan, OnlyTheFirstDirectionalLightIsShadowed) {
    // The shading has one sun, the scene's first directional light: a second casting directional light gets no
    // views (NotCasting, not counted as casting), and the first keeps its cascades; other lights are unaffected.
    Scene s;
    addBox(s, {0, -0.5, -50}, {200, 1, 200});
    s.lights.push_back(pointLight({0, 2, -10}, 5.0f));
    s.lights.push_back(sun({0.3, -1, 0.2}));
    s.lights.push_back(sun({-0.5, -1, 0.1}));
    ShadowPlan plan = planShadows(s, streetView());
    EXPECT_EQ(plan.lights[0].status, ShadowStatus::Shadowed);
    ASSERT_EQ(plan.lights[1].status, ShadowStatus::Shadowed);
    EXPECT_EQ(plan.lights[1].kind, ShadowViewKind::Cascade);
    EXPECT_EQ(plan.lights[1].slotCount, 4u);
    EXPECT_EQ(plan.lights[2].status, ShadowStatus::NotCasting);
    EXPECT_EQ(plan.lights[2].firstSlot, -1);
    EXPECT_EQ(plan.lights[2].slotCount, 0u);
    EXPECT_EQ(plan.lights[2].tileSize, 0u);
    EXPECT_EQ(plan.castingLights, 2u);
    EXPECT_EQ(plan.shadowedLights, 2u);
    EXPECT_EQ(plan.views.size(), 4u + 6u);
    for (const ShadowView& sv : plan.views) EXPECT_NE(sv.light, 2u);
    // The first sun not casting: the second still gets none (it is not the sun the shading uses).
    s.lights[1].castShadows = false;
    plan = planShadows(s, streetView());
    EXPECT_EQ(plan.lights[1].status, ShadowStatus::NotCasting);
    EXPECT_EQ(plan.lights[2].status, ShadowStatus::NotCasting);
    EXPECT_EQ(plan.views.size(), 6u);
    EXPECT_EQ(plan.castingLights, 1u);
}

TEST(ShadowPlan, TileSizeFollowsTheProjectedRangeSphere) {
    const View main = makeView({0, 0, 0}, {0, 0, -1}, {0, 1, 0}, float(planDeg(90)), 800, 600, 0.1f, 0.0f);
    // R = 1 at d = 10: 2 / sqrt(99) * 300 px per unit of tangent.
    EXPECT_NEAR(projectedDiameterPixels(main, {0, 0, -10}, 1.0), 600.0 / std::sqrt(99.0), 1e-4);
    EXPECT_TRUE(std::isinf(projectedDiameterPixels(main, {0, 0, -0.5}, 1.0)));
    Scene s;
    s.lights.push_back(pointLight({0, 0, -10}, 1.0f)); // ~60 px: 64
    s.lights.push_back(pointLight({3, 0, -10}, 3.0f)); // ~190 px: 256
    s.lights.push_back(pointLight({0, 0, -1}, 5.0f));  // around the eye: maxTile
    const ShadowPlan plan = planShadows(s, main);
    EXPECT_EQ(plan.lights[0].tileSize, 64u);
    EXPECT_EQ(plan.lights[1].tileSize, 256u);
    EXPECT_EQ(plan.lights[2].tileSize, 1024u);
    EXPECT_EQ(plan.lights[2].rank, 0u);
    EXPECT_EQ(plan.lights[0].rank, 2u);
}

TEST(ShadowPlan, AtlasMatrixMapsEachViewIntoItsTile) {
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    Scene s = lightScene(rng, 20);
    ShadowSettings st;
    st.atlasSize = 2048;
    const glm::dvec3 anchor(0.5, 3.25, 4.0);
    const ShadowPlan plan = planShadows(s, streetView(), st);
    double err = 0.0; // texels
    for (const ShadowView& sv : plan.views) {
        const glm::dmat4 m = shadowAtlasMatrix(sv, plan.atlasSize);
        const glm::mat4 mf(m);
        const glm::vec3 eyeFromAnchor(sv.view.eye - anchor);
        const double zn = double(sv.view.znear), zf = double(sv.view.zfar);
        for (int k = 0; k < 50; ++k) {
            // A point inside the view's frustum: normalized x, y, and a view depth past the first 5% of the range
            // (a receiver a few millimetres from a point light is not what the float precision is judged on).
            const double depth = sv.orthographic ? zn + u01(rng) * (zf - zn) : zn + (0.05 + 0.95 * u01(rng)) * (zf - zn);
            const glm::dvec4 dc = sv.view.projection * glm::dvec4(0.0, 0.0, -depth, 1.0);
            const glm::dvec4 ndc(u01(rng) * 2 - 1, u01(rng) * 2 - 1, dc.z / dc.w, 1.0);
            glm::dvec4 rel = glm::inverse(sv.view.projection * sv.view.rotation) * ndc;
            rel /= rel.w;
            const glm::dvec4 t = m * rel;
            const double u = t.x / t.w * plan.atlasSize, v = t.y / t.w * plan.atlasSize;
            EXPECT_GE(u, double(sv.rect.x) - 1e-6);
            EXPECT_LE(u, double(sv.rect.x + sv.rect.size) + 1e-6);
            EXPECT_GE(v, double(sv.rect.y) - 1e-6);
            EXPECT_LE(v, double(sv.rect.y + sv.rect.size) + 1e-6);
            EXPECT_NEAR(t.z / t.w, ndc.z, 1e-9);
            // In float, as a shader has it: the position relative to the anchor, minus the light's eye - anchor,
            // through the float matrix (the split ViewData makes for viewProj and eyeFromAnchor).
            const glm::vec3 q(glm::dvec3(rel) + sv.view.eye - anchor);
            const glm::vec4 a = mf * glm::vec4(q - eyeFromAnchor, 1.0f);
            err = std::max(err, std::max(std::abs(double(a.x / a.w) - t.x / t.w), std::abs(double(a.y / a.w) - t.y / t.w)));
        }
    }
    EXPECT_LT(err * plan.atlasSize, 0.01); // measured 0.0012 texels; the anchor folded into the matrix: 0.05
}

// --- far from the origin ---------------------------------------------------------------------------------------

TEST(ShadowPlan, TenMillionUnitsFromTheOriginPlansTheSame) {
    const glm::dvec3 far(1e7 + 0.37, -1e7 + 0.11, 1e7 + 0.73);
    std::mt19937 rngA(31), rngB(31);
    const Scene a = lightScene(rngA, 40), b = lightScene(rngB, 40, far);
    ShadowSettings st;
    st.atlasSize = 2048;
    const ShadowPlan pa = planShadows(a, streetView(), st), pb = planShadows(b, streetView(far), st);
    ASSERT_EQ(pa.views.size(), pb.views.size());
    ASSERT_GT(pa.views.size(), 10u);
    EXPECT_EQ(pa.shadowedLights, pb.shadowedLights);
    EXPECT_EQ(pa.droppedLights(), pb.droppedLights());
    for (size_t i = 0; i < pa.lights.size(); ++i) {
        EXPECT_EQ(pa.lights[i].status, pb.lights[i].status) << i;
        EXPECT_EQ(pa.lights[i].rank, pb.lights[i].rank) << i;
        EXPECT_EQ(pa.lights[i].tileSize, pb.lights[i].tileSize) << i;
        EXPECT_EQ(pa.lights[i].firstSlot, pb.lights[i].firstSlot) << i;
    }
    for (size_t i = 0; i < pa.views.size(); ++i) {
        const ShadowView &x = pa.views[i], &y = pb.views[i];
        EXPECT_EQ(x.rect, y.rect);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) {
                EXPECT_NEAR(x.view.rotation[c][r], y.view.rotation[c][r], 1e-12);
                EXPECT_NEAR(x.view.projection[c][r], y.view.projection[c][r], 1e-9 * std::abs(x.view.projection[c][r]) + 1e-12);
            }
        for (int p = 0; p < x.view.planeCount; ++p) {
            EXPECT_NEAR(glm::length(x.view.planes[size_t(p)].n - y.view.planes[size_t(p)].n), 0.0, 1e-12);
        }
        if (x.kind == ShadowViewKind::Cascade) {
            // Same box; the centre snaps to another texel grid, so it differs by less than a texel per axis.
            EXPECT_EQ(x.halfExtent, y.halfExtent);
            const glm::dvec3 dx = x.view.eye - streetView().eye, dy = y.view.eye - streetView(far).eye;
            EXPECT_LT(glm::length(dx - dy), 1.5 * x.texelWorld);
        } else {
            EXPECT_NEAR(glm::length((y.view.eye - far) - x.view.eye), 0.0, 1e-8);
            for (int p = 0; p < x.view.planeCount; ++p)
                EXPECT_NEAR(x.view.planes[size_t(p)].d, y.view.planes[size_t(p)].d, 1e-8 * (1 + std::abs(x.view.planes[size_t(p)].d)));
        }
    }
    // The cone containment and the snapping hold there too.
    const ShadowView* spot = nullptr;
    for (const ShadowView& sv : pb.views)
        if (sv.kind == ShadowViewKind::Spot) spot = &sv;
    ASSERT_NE(spot, nullptr);
    const Light& l = b.lights[spot->light];
    const glm::dvec3 d = glm::normalize(glm::dvec3(l.direction));
    glm::dvec3 e0, e1;
    basis(d, e0, e1);
    for (int k = 0; k < 64; ++k) {
        const double phi = 2 * kPlanPi * k / 64.0, outer = double(l.outerCone);
        const glm::dvec3 ray = std::cos(outer) * d + std::sin(outer) * (std::cos(phi) * e0 + std::sin(phi) * e1);
        EXPECT_GE(frustumMargin(spot->view, l.position + ray * (0.5 + 0.5 * k / 64.0) * double(l.range)), -1e-9 * l.range);
    }
    expectWholeTexelSteps(far);
}

} // namespace
