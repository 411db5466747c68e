// Shadow maps (render/shadow_pass.h, glsl/shadow.glsl) checked on scenes whose right answer is known:
// - a caster outside the main view but inside the light's still casts (assets/scenes/shadow-box.gltf's pillar);
// - no acne: a receiver nothing shadows looks exactly as with shadows off, down to grazing sun and for a spot;
// - no peter-panning: a box's shadow on the ground starts at the box's edge, and covers the region geometry says;
// - culling on == off, and shadows off == the scene with no light casting.
// Both renderers run every check.
#include "gl_test.h"

#include "breach/render/shadow_plan.h"
#include "breach/render/view.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace breach;
using namespace breach::test;

namespace {

const char* const kRenderers[] = {"direct", "indirect"};

class Shadows : public GlTest, public ::testing::WithParamInterface<const char*> {};

Mesh boxMesh(glm::vec3 lo, glm::vec3 hi) {
    Mesh m;
    m.name = "box";
    // 24 vertices: flat normals per face (a shared-corner cube would shade its faces with averaged normals).
    const glm::vec3 n[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int f = 0; f < 6; ++f) {
        const glm::vec3 a = n[f];
        const glm::vec3 u = std::abs(a.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
        const glm::vec3 v = glm::cross(a, u);
        const uint32_t base = uint32_t(m.positions.size());
        for (int k = 0; k < 4; ++k) {
            const float su = (k == 1 || k == 2) ? 1.0f : -1.0f, sv = k >= 2 ? 1.0f : -1.0f;
            const glm::vec3 p = a + su * u + sv * v; // on the unit cube [-1, 1]^3
            m.positions.push_back(lo + (p * 0.5f + 0.5f) * (hi - lo));
            m.normals.push_back(a);
        }
        // Counter-clockwise seen from outside: (u, v, a) is right-handed.
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    computeBounds(m);
    return m;
}

Light sun(double elevationDegrees, double azimuthDegrees, float lux = 6.0f) {
    Light l;
    l.name = "sun";
    l.type = LightType::Directional;
    const double e = glm::radians(elevationDegrees), a = glm::radians(azimuthDegrees);
    // Travels down and away from the azimuth it comes from.
    l.direction = glm::normalize(glm::vec3(float(-std::cos(e) * std::cos(a)), float(-std::sin(e)), float(-std::cos(e) * std::sin(a))));
    l.intensity = lux;
    l.castShadows = true;
    return l;
}

// A ground slab (top at y = 0) reaching past the view (its edges, a convex silhouette the filter kernel reaches
// across, are not what these tests look at) and, optionally, a 1 m box standing on it at the origin.
Scene groundScene(bool withBox, float halfSide = 150.0f) {
    Scene s;
    s.meshes.push_back(boxMesh({-halfSide, -0.2f, -halfSide}, {halfSide, 0, halfSide}));
    s.materials.push_back(Material{});
    s.materials[0].baseColor = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
    s.materials[0].metallic = 0.0f;
    s.materials[0].roughness = 0.9f;
    s.objects.push_back({"ground", 0, 0, glm::dmat4(1.0)});
    if (withBox) {
        s.meshes.push_back(boxMesh({-0.5f, 0, -0.5f}, {0.5f, 1, 0.5f}));
        s.materials.push_back(s.materials[0]);
        s.materials[1].baseColor = glm::vec4(0.9f, 0.4f, 0.1f, 1.0f);
        s.objects.push_back({"box", 1, 1, glm::dmat4(1.0)});
    }
    return s;
}

Scene withoutObject(Scene s, const std::string& name) {
    auto it = std::find_if(s.objects.begin(), s.objects.end(), [&](const Object& o) { return o.name == name; });
    EXPECT_NE(it, s.objects.end()) << name;
    if (it != s.objects.end()) s.objects.erase(it);
    return s;
}

int luma(const Image& img, size_t pixel) {
    const uint8_t* p = &img.rgba[pixel * 4];
    return (p[0] * 2 + p[1] * 5 + p[2]) / 8;
}

} // namespace

TEST_P(Shadows, CasterOutsideTheViewStillCasts) {
    const std::string scene = std::string(BREACH_SOURCE_DIR) + "/assets/scenes/shadow-box.gltf";
    const std::string lights = std::string(BREACH_SOURCE_DIR) + "/assets/lights/shadow-box.json";
    const Scene s = loadOrFail(scene, lights);
    ASSERT_EQ(s.objects.size(), 4u);
    RenderRequest req;
    req.renderer = GetParam();
    req.camera = "gltf";
    req.width = 320;
    req.height = 180;
    req.frames = 2;
    const RenderResult with = render(s, req);
    // The main view culls the pillar (ground, box and small box remain); its shadow views keep it.
    EXPECT_EQ(with.counters.visible, 3u);
    ASSERT_TRUE(with.main.shadows.ran && with.main.shadows.hasCasters);
    EXPECT_EQ(with.main.shadows.lights, 2u); // the sun and the spot
    const RenderResult without = render(withoutObject(s, "pillar-outside-view"), req);
    EXPECT_EQ(without.counters.visible, 3u);
    EXPECT_GT(with.main.shadows.casters, without.main.shadows.casters) << "the pillar is a caster of some shadow view";
    // Its shadow darkens the ground in view; nothing gets brighter (the pillar itself is not in the frame).
    uint64_t darker = 0, brighter = 0;
    const size_t pixels = size_t(req.width) * req.height;
    for (size_t i = 0; i < pixels; ++i) {
        const int d = luma(without.image, i) - luma(with.image, i);
        darker += d > 20 ? 1 : 0;
        brighter += d < -1 ? 1 : 0;
    }
    std::printf("%s: the pillar's shadow darkens %llu of %zu pixels by more than 20\n", GetParam(),
                (unsigned long long)darker, pixels);
    EXPECT_GT(darker, pixels / 200) << "no shadow of the caster outside the view";
    EXPECT_EQ(brighter, 0u);

    // Culling off draws every caster in every shadow view: the same frame.
    req.options.cull = CullMode::None;
    const RenderResult unculled = render(s, req);
    EXPECT_EQ(unculled.image.rgba, with.image.rgba) << "culling on and off must give the same shadows";
}

TEST_P(Shadows, ReceiverNothingShadowsIsLitExactlyAsWithoutShadows) {
    // No acne: a flat ground with nothing above it, lit by a sun from high to grazing (and by a spot at 30 degrees
    // to the ground), must look exactly as with shadows off: a self-shadowed texel would darken some pixel.
    int checked = 0;
    for (double elevation : {70.0, 35.0, 12.0, 5.0}) {
        SCOPED_TRACE("sun elevation " + std::to_string(elevation));
        Scene s = groundScene(false);
        s.lights.push_back(sun(elevation, 30.0));
        Light spot;
        spot.name = "spot";
        spot.type = LightType::Spot;
        spot.position = glm::dvec3(-8.0, 4.6, 0.0);
        spot.direction = glm::normalize(glm::vec3(8.0f, -4.6f, 0.0f)); // 30 degrees to the ground
        spot.intensity = 400.0f;
        spot.range = 40.0f;
        spot.outerCone = 0.35f; // its rays meet the ground at 30 +- 20 degrees: 10 degrees at the cone's far edge
        spot.innerCone = 0.2f;
        spot.castShadows = true;
        s.lights.push_back(spot);
        RenderRequest req;
        req.renderer = GetParam();
        req.camera = "eye=0,2.5,12,target=0,0,-6,yfov=60"; // near ground and far ground: every cascade
        const RenderResult on = render(s, req);
        ASSERT_TRUE(on.main.shadows.ran);
        EXPECT_EQ(on.main.shadows.lights, 2u);
        req.options.shadows = false;
        const RenderResult off = render(s, req);
        const ImageDiff d = diffImages(on.image, off.image);
        EXPECT_EQ(d.differingPixels, 0u) << "acne: max diff " << d.maxDiff;
        ++checked;
    }
    EXPECT_EQ(checked, 4);
}

TEST_P(Shadows, BoxShadowStartsAtTheBoxAndCoversWhereGeometrySays) {
    // No peter-panning and no leak: a 1 m box on the ground, the sun 45 degrees high from +x, seen from straight
    // above. The ground in shadow is then exactly the strip x in [-1.5, -0.5], z in [-0.5, 0.5] (the box's top hides
    // what is under it). Every ground pixel is classified by where its ray meets y = 0; pixels near an edge of the
    // strip (the margin below) are left out, all others must be in shadow inside the strip and lit outside it.
    Scene s = groundScene(true, 10.0f);
    s.lights.push_back(sun(45.0, 0.0));
    RenderRequest req;
    req.renderer = GetParam();
    req.options.shadowAtlasSize = 2048;
    req.width = 256;
    req.height = 256;
    req.camera = "eye=-0.5,12,0.0001,target=-0.5,0,0,yfov=20";
    const RenderResult on = render(s, req);
    req.options.shadows = false;
    const RenderResult off = render(s, req);
    View v;
    std::string why;
    ASSERT_TRUE(makeViewFromArgument(req.camera, s, req.width, req.height, v, why)) << why;
    const glm::dvec3 eye = v.eye;
    const double tanHalf = std::tan(double(v.yfov) * 0.5);
    const glm::dvec3 fwd = viewForward(v), right = viewRight(v), up = viewUp(v);
    // The margin: the filter kernel's reach (1 texel of tap offset + 1 of bilinear footprint) and the normal offset
    // (up to 1.5 texels) of the cascade that holds the strip, plus 1.5 pixels. The renderer's plan, made again here:
    // the same atlas, bounds and snap origin (CasterBounds of a static scene is Scene::worldBounds).
    ShadowSettings st;
    st.atlasSize = 2048;
    glm::dvec3 lo, hi;
    s.worldBounds(lo, hi);
    st.snapOrigin = lo;
    const ShadowPlan plan = planShadows(s, v, st, lo, hi);
    double texel = 0.0;
    for (const ShadowView& c : plan.views)
        if (glm::length(glm::dvec3(-1.0, 0.0, 0.0) - c.sphereCenter) < c.sphereRadius) {
            texel = c.texelWorld;
            break;
        }
    ASSERT_GT(texel, 0.0) << "no cascade holds the strip";
    const double pixelWorld = 2.0 * 12.0 * tanHalf / double(req.height);
    const double margin = 3.5 * texel + 1.5 * pixelWorld;
    std::printf("%s: cascade texel %.4f m, pixel %.4f m, margin %.4f m\n", GetParam(), texel, pixelWorld, margin);
    uint64_t inStrip = 0, inStripShadowed = 0, outside = 0, outsideShadowed = 0;
    for (uint32_t y = 0; y < req.height; ++y)
        for (uint32_t x = 0; x < req.width; ++x) {
            const double sx = (2.0 * (x + 0.5) / req.width - 1.0) * tanHalf * double(req.width) / req.height;
            const double sy = (1.0 - 2.0 * (y + 0.5) / req.height) * tanHalf; // image rows go down
            const glm::dvec3 dir = fwd + right * sx + up * sy;
            const double t = -eye.y / dir.y;
            const glm::dvec3 p = eye + dir * t;
            if (std::abs(p.x) < 0.5 + margin && std::abs(p.z) < 0.5 + margin) continue; // the box's top (and its edge)
            const bool inX = p.x > -1.5 + margin && p.x < -0.5 - margin, inZ = std::abs(p.z) < 0.5 - margin;
            const bool nearEdge = !(inX && inZ) && p.x > -1.5 - margin && p.x < -0.5 + margin && std::abs(p.z) < 0.5 + margin;
            if (nearEdge) continue;
            const size_t i = size_t(y) * req.width + x;
            const bool shadowed = luma(on.image, i) < luma(off.image, i) * 3 / 4;
            if (inX && inZ) {
                ++inStrip;
                inStripShadowed += shadowed ? 1 : 0;
            } else {
                ++outside;
                outsideShadowed += shadowed ? 1 : 0;
                EXPECT_EQ(luma(on.image, i), luma(off.image, i)) << "lit ground changed at " << x << "," << y;
            }
        }
    std::printf("%s: shadow strip %llu pixels, %llu in shadow; outside %llu pixels, %llu in shadow\n", GetParam(),
                (unsigned long long)inStrip, (unsigned long long)inStripShadowed, (unsigned long long)outside,
                (unsigned long long)outsideShadowed);
    EXPECT_GT(inStrip, 2000u);
    EXPECT_EQ(inStripShadowed, inStrip) << "a gap between the box and its shadow, or a hole in it";
    EXPECT_EQ(outsideShadowed, 0u) << "shadow where no caster is";
}

TEST_P(Shadows, ShadowsOffIsTheSceneWithNoLightCasting) {
    const Scene s = loadOrFail("synthetic:objects=300,meshes=6,seed=2,lights=8");
    Scene none = s;
    for (Light& l : none.lights) l.castShadows = false;
    RenderRequest req;
    req.renderer = GetParam();
    req.camera = "gltf";
    const RenderResult withShadows = render(s, req);
    ASSERT_TRUE(withShadows.main.shadows.ran);
    const RenderResult noCasting = render(none, req);
    EXPECT_FALSE(noCasting.main.shadows.ran) << "no light casts: no shadow pass";
    req.options.shadows = false;
    const RenderResult off = render(s, req);
    EXPECT_FALSE(off.main.shadows.ran);
    EXPECT_EQ(off.image.rgba, noCasting.image.rgba);
    EXPECT_NE(withShadows.image.rgba, off.image.rgba) << "the sun's shadows changed nothing";
}

INSTANTIATE_TEST_SUITE_P(Renderers, Shadows, ::testing::ValuesIn(kRenderers),
                         [](const ::testing::TestParamInfo<const char*>& i) { return std::string(i.param); });
