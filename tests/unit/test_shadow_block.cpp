// The ShadowBlock the shading reads (render/shadow_pass.h, glsl/shadow.glsl), built on the CPU without GL: its
// header and per-light entries say what the plan says, and each ShadowRecord, used in float as a shader uses it
// (the position relative to the frame's anchor, minus eyeFromAnchor, through atlasMatrix), puts every point of its
// shadow view inside its tile, at the depth the depth pass wrote, with a texel size that is the tile's own; all of
// it a million units from the origin.
#include "box_scene.h"
#include "breach/render/shadow_pass.h"

#include "shared/constants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using namespace breach;

namespace {

using breach::test::addBox;

constexpr double kBlockPi = 3.14159265358979323846;

double blockDeg(double d) { return d * kBlockPi / 180.0; }


Light makeLight(LightType type, const glm::dvec3& pos, const glm::dvec3& dir, float range, bool cast) {
    Light l;
    l.type = type;
    l.position = pos;
    l.direction = glm::vec3(glm::normalize(dir));
    l.outerCone = 0.6f;
    l.innerCone = 0.3f;
    l.range = range;
    l.intensity = 10.0f;
    l.castShadows = cast;
    return l;
}

uint32_t u32At(const std::vector<uint8_t>& bytes, size_t offset) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + offset, 4);
    return v;
}

gpu::ShadowRecord recordAt(const std::vector<uint8_t>& bytes, size_t k) {
    gpu::ShadowRecord r{};
    std::memcpy(&r, bytes.data() + 16 + k * sizeof(gpu::ShadowRecord), sizeof r);
    return r;
}

// A street corner a million units out: ground, a sun, a spot, a point, a light that does not cast and one behind
// the camera; the main view and the frame's anchor next to it.
const glm::dvec3 kFar(1e6 + 0.37, 0.11, -2e6 + 0.73);
enum : uint32_t { kSun, kSpot, kPoint, kNotCasting, kBehind, kLightCount };

Scene streetCorner() {
    Scene s;
    addBox(s, kFar + glm::dvec3(0, -0.5, -20), {80, 1, 80});
    addBox(s, kFar + glm::dvec3(2, 1, -8), {2, 2, 2});
    s.lights.resize(kLightCount);
    s.lights[kSun] = makeLight(LightType::Directional, {}, {0.3, -1, 0.2}, 0.0f, true);
    s.lights[kSpot] = makeLight(LightType::Spot, kFar + glm::dvec3(-3, 5, -6), {0.1, -1, 0.05}, 12.0f, true);
    s.lights[kPoint] = makeLight(LightType::Point, kFar + glm::dvec3(4, 2, -10), {0, -1, 0}, 8.0f, true);
    s.lights[kNotCasting] = makeLight(LightType::Point, kFar + glm::dvec3(0, 2, -4), {0, -1, 0}, 6.0f, false);
    s.lights[kBehind] = makeLight(LightType::Point, kFar + glm::dvec3(0, 2, 80), {0, -1, 0}, 5.0f, true);
    return s;
}

View streetCornerView() {
    return makeView(kFar + glm::dvec3(0, 4, 12), kFar + glm::dvec3(0, 1, -8), {0, 1, 0}, float(blockDeg(60)), 1280, 720,
                    0.1f, 0.0f);
}

const glm::dvec3 kAnchor = kFar + glm::dvec3(0.5, 3.25, 11.0); // the frame's anchor: near the camera, not on it

struct StreetCornerBlock {
    Scene scene = streetCorner();
    View main = streetCornerView();
    ShadowPlan plan;
    std::vector<uint8_t> bytes;
    StreetCornerBlock() {
        ShadowSettings st;
        st.atlasSize = 4096;
        plan = planShadows(scene, main, st);
        bytes = makeShadowBlock(plan, scene, kAnchor);
    }
};

TEST(ShadowBlock, HeaderAndLightEntriesSayWhatThePlanSays) {
    const StreetCornerBlock b;
    const ShadowPlan& plan = b.plan;
    ASSERT_EQ(plan.lights[kSun].status, ShadowStatus::Shadowed);
    ASSERT_EQ(plan.lights[kSpot].status, ShadowStatus::Shadowed);
    ASSERT_EQ(plan.lights[kPoint].status, ShadowStatus::Shadowed);
    ASSERT_EQ(plan.lights[kNotCasting].status, ShadowStatus::NotCasting);
    ASSERT_EQ(plan.lights[kBehind].status, ShadowStatus::OutOfView);
    ASSERT_EQ(plan.lights[kSpot].slotCount, 1u);
    ASSERT_EQ(plan.lights[kPoint].slotCount, 6u);
    ASSERT_GE(plan.lights[kSun].slotCount, 1u);
    EXPECT_EQ(plan.views.size(), plan.lights[kSun].slotCount + 7u);

    // Header, then kMaxShadowViews records, then one uint per light.
    ASSERT_EQ(b.bytes.size(), kShadowBlockLightsOffset + 4 * kLightCount);
    EXPECT_EQ(kShadowBlockLightsOffset, 16u + 128u * gpu::kMaxShadowViews);
    ShadowBlockHeader h;
    static_assert(sizeof h == 16, "the header is four uints");
    std::memcpy(&h, b.bytes.data(), sizeof h);
    EXPECT_EQ(h.sunFirst, u32At(b.bytes, 0));
    EXPECT_EQ(h.sunFirst, uint32_t(plan.lights[kSun].firstSlot));
    EXPECT_EQ(h.sunCount, u32At(b.bytes, 4));
    EXPECT_EQ(h.sunCount, plan.lights[kSun].slotCount);
    EXPECT_EQ(u32At(b.bytes, 8), plan.atlasSize);
    EXPECT_EQ(u32At(b.bytes, 8), 4096u);
    EXPECT_EQ(u32At(b.bytes, 12), uint32_t(plan.views.size()));

    auto entry = [&](uint32_t light) { return u32At(b.bytes, kShadowBlockLightsOffset + 4 * light); };
    for (uint32_t light : {kSpot, kPoint}) {
        const LightShadow& ls = plan.lights[light];
        EXPECT_EQ(entry(light), uint32_t(ls.firstSlot) | (ls.slotCount << 16)) << light;
        EXPECT_EQ(entry(light) & 0xFFFFu, uint32_t(ls.firstSlot));
        EXPECT_EQ(entry(light) >> 16, ls.slotCount);
        for (uint32_t k = 0; k < ls.slotCount; ++k) EXPECT_EQ(plan.views[size_t(ls.firstSlot) + k].light, light);
    }
    EXPECT_EQ(entry(kSun), gpu::kNoShadow); // the sun's views are in the header, not in its entry
    EXPECT_EQ(entry(kNotCasting), gpu::kNoShadow);
    EXPECT_EQ(entry(kBehind), gpu::kNoShadow);
    EXPECT_EQ(gpu::kNoShadow, 0xFFFFFFFFu);

    // The records are makeShadowRecord's, in plan order; the slots past viewCount stay zero.
    for (size_t k = 0; k < plan.views.size(); ++k) {
        const gpu::ShadowRecord r = makeShadowRecord(plan.views[k], plan.atlasSize, kAnchor);
        EXPECT_EQ(std::memcmp(&r, b.bytes.data() + 16 + k * sizeof r, sizeof r), 0) << k;
    }
    for (size_t off = 16 + plan.views.size() * sizeof(gpu::ShadowRecord); off < kShadowBlockLightsOffset; ++off)
        ASSERT_EQ(b.bytes[off], 0u) << off;

    // A sun that is not shadowed: no sun views in the header.
    Scene noSun = b.scene;
    noSun.lights[kSun].castShadows = false;
    const ShadowPlan p2 = planShadows(noSun, b.main);
    const std::vector<uint8_t> b2 = makeShadowBlock(p2, noSun, kAnchor);
    EXPECT_EQ(u32At(b2, 0), gpu::kNoShadow);
    EXPECT_EQ(u32At(b2, 4), 0u);
    EXPECT_EQ(u32At(b2, 12), 7u);
    EXPECT_EQ(u32At(b2, kShadowBlockLightsOffset + 4 * kSpot), 0u | (1u << 16)); // the spot now comes first
}

TEST(ShadowBlock, RecordsMapTheirViewIntoTheirTileInFloatFarFromTheOrigin) {
    const StreetCornerBlock b;
    const ShadowPlan& plan = b.plan;
    ASSERT_EQ(plan.views.size(), plan.lights[kSun].slotCount + 7u);
    const double atlas = double(plan.atlasSize);
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    double uvErr = 0.0, depthErr = 0.0; // texels, depth units
    bool sawOrtho = false, sawPerspective = false;
    for (size_t k = 0; k < plan.views.size(); ++k) {
        const ShadowView& sv = plan.views[k];
        const gpu::ShadowRecord r = recordAt(b.bytes, k);
        (sv.orthographic ? sawOrtho : sawPerspective) = true;

        // The fields: the tile in texture coordinates, the eye relative to the anchor, the kind, the sphere.
        EXPECT_EQ(r.rect.x, float(sv.rect.x / atlas));
        EXPECT_EQ(r.rect.y, float(sv.rect.y / atlas));
        EXPECT_EQ(r.rect.z, float((sv.rect.x + sv.rect.size) / atlas));
        EXPECT_EQ(r.rect.w, float((sv.rect.y + sv.rect.size) / atlas));
        EXPECT_NEAR(double(r.eyeFromAnchor.x), sv.view.eye.x - kAnchor.x, 1e-5);
        EXPECT_NEAR(double(r.eyeFromAnchor.y), sv.view.eye.y - kAnchor.y, 1e-5);
        EXPECT_NEAR(double(r.eyeFromAnchor.z), sv.view.eye.z - kAnchor.z, 1e-5);
        EXPECT_EQ(r.params.x, sv.orthographic ? gpu::kShadowOrthographic : gpu::kShadowPerspective);
        EXPECT_EQ(r.params.y, uint32_t(sv.kind));
        if (sv.kind == ShadowViewKind::Cascade) {
            EXPECT_NEAR(double(r.sphere.x), sv.sphereCenter.x - kAnchor.x, 1e-5);
            EXPECT_NEAR(double(r.sphere.y), sv.sphereCenter.y - kAnchor.y, 1e-5);
            EXPECT_NEAR(double(r.sphere.z), sv.sphereCenter.z - kAnchor.z, 1e-5);
            EXPECT_EQ(r.sphere.w, float(sv.sphereRadius));
        } else {
            EXPECT_EQ(r.sphere, glm::vec4(0.0f));
        }
        // The texel's world size: the ortho box side over the tile, or 2 tan(half fov) over it per unit of distance.
        const double texel = sv.orthographic ? sv.texelWorld : 2.0 / (sv.view.projection[1][1] * double(sv.rect.size));
        EXPECT_EQ(r.eyeFromAnchor.w, float(texel)) << k;
        if (sv.orthographic) {
            EXPECT_NEAR(texel, 2.0 * sv.halfExtent / double(sv.rect.size), 1e-12 * texel);
        }

        const glm::dmat4 m = shadowAtlasMatrix(sv, plan.atlasSize);
        const glm::dmat4 toNdc = glm::inverse(sv.view.projection * sv.view.rotation);
        const glm::dvec3 fwd = viewForward(sv.view), right = viewRight(sv.view);
        // In float, as the shader has it: the point relative to the anchor, minus eyeFromAnchor, through the matrix.
        auto shade = [&](const glm::dvec3& p) {
            const glm::vec3 q(p - kAnchor);
            const glm::vec4 a = r.atlasMatrix * glm::vec4(q - glm::vec3(r.eyeFromAnchor), 1.0f);
            return glm::dvec3(glm::vec3(a) / a.w);
        };
        const double zn = double(sv.view.znear), zf = double(sv.view.zfar);
        for (int i = 0; i < 200; ++i) {
            // A world point inside the view's frustum (perspective: past the first 5% of the range, as in
            // AtlasMatrixMapsEachViewIntoItsTile).
            const double depth = sv.orthographic ? zn + u01(rng) * (zf - zn) : zn + (0.05 + 0.95 * u01(rng)) * (zf - zn);
            const glm::dvec4 dc = sv.view.projection * glm::dvec4(0.0, 0.0, -depth, 1.0);
            glm::dvec4 rel = toNdc * glm::dvec4(u01(rng) * 2 - 1, u01(rng) * 2 - 1, dc.z / dc.w, 1.0);
            rel /= rel.w;
            const glm::dvec3 p = sv.view.eye + glm::dvec3(rel);
            const glm::dvec3 f = shade(p);
            const double tol = 0.01 / atlas; // a hundredth of a texel
            EXPECT_GE(f.x, double(r.rect.x) - tol) << k << " " << i;
            EXPECT_LE(f.x, double(r.rect.z) + tol) << k << " " << i;
            EXPECT_GE(f.y, double(r.rect.y) - tol) << k << " " << i;
            EXPECT_LE(f.y, double(r.rect.w) + tol) << k << " " << i;
            const glm::dvec4 t = m * glm::dvec4(p - sv.view.eye, 1.0); // the double reference
            EXPECT_NEAR(f.z, t.z / t.w, 1e-5) << k << " " << i;
            uvErr = std::max(uvErr, std::max(std::abs(f.x - t.x / t.w), std::abs(f.y - t.y / t.w)) * atlas);
            depthErr = std::max(depthErr, std::abs(f.z - t.z / t.w));
        }
        // The texel size is the tile's: a point stepped by it across the view (perspective: times its distance,
        // on the axis) moves by one texel in the atlas.
        const double d = sv.orthographic ? 0.5 * (zn + zf) : 0.5 * zf;
        const glm::dvec3 p0 = sv.view.eye + fwd * d;
        const glm::dvec4 t0 = m * glm::dvec4(p0 - sv.view.eye, 1.0);
        const glm::dvec4 t1 = m * glm::dvec4(p0 + right * (texel * (sv.orthographic ? 1.0 : d)) - sv.view.eye, 1.0);
        EXPECT_NEAR((t1.x / t1.w - t0.x / t0.w) * atlas, 1.0, 1e-6) << k;
        EXPECT_NEAR((t1.y / t1.w - t0.y / t0.w) * atlas, 0.0, 1e-6) << k;
    }
    EXPECT_TRUE(sawOrtho && sawPerspective);
    EXPECT_LT(uvErr, 0.01);      // measured 0.0010 texels
    EXPECT_LT(depthErr, 1e-5);   // measured 1.1e-7
    // The relative split is what keeps it precise: the same float matrix on absolute positions (anchor at the
    // origin) is off by many texels a million units out.
    const ShadowView& c0 = plan.views[size_t(plan.lights[kSun].firstSlot)];
    const gpu::ShadowRecord absolute = makeShadowRecord(c0, plan.atlasSize, glm::dvec3(0.0));
    const glm::dvec3 p = c0.view.eye + viewForward(c0.view) * 0.5 * double(c0.view.zfar) +
                         viewRight(c0.view) * (0.3 * c0.halfExtent) + viewUp(c0.view) * (0.2 * c0.halfExtent);
    const glm::dvec4 t = shadowAtlasMatrix(c0, plan.atlasSize) * glm::dvec4(p - c0.view.eye, 1.0);
    const glm::vec4 a = absolute.atlasMatrix * glm::vec4(glm::vec3(p) - glm::vec3(absolute.eyeFromAnchor), 1.0f);
    EXPECT_GT(std::abs(double(a.x / a.w) - t.x / t.w) + std::abs(double(a.y / a.w) - t.y / t.w), 1.0 / atlas);
}

TEST(ShadowBlock, SceneCastsShadowsOnlyThroughTheFirstSun) {
    // sceneCastsShadows agrees with the plan: a later directional light's castShadows does not count.
    Scene s;
    s.lights.push_back(makeLight(LightType::Directional, {}, {0.3, -1, 0.2}, 0.0f, false));
    s.lights.push_back(makeLight(LightType::Directional, {}, {-0.3, -1, 0.2}, 0.0f, true));
    EXPECT_FALSE(sceneCastsShadows(s));
    s.lights[0].castShadows = true;
    EXPECT_TRUE(sceneCastsShadows(s));
    s.lights[0].castShadows = false;
    s.lights.push_back(makeLight(LightType::Spot, {0, 3, 0}, {0, -1, 0}, 5.0f, true));
    EXPECT_TRUE(sceneCastsShadows(s));
}

} // namespace
