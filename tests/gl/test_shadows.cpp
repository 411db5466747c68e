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
#include <cstring>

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

// A UV sphere of radius r at the origin, smooth normals (the analytic ones), counter-clockwise from outside.
Mesh sphereMesh(float r, uint32_t stacks, uint32_t slices) {
    Mesh m;
    m.name = "sphere";
    for (uint32_t i = 0; i <= stacks; ++i) {
        const float th = float(M_PI) * float(i) / float(stacks);
        for (uint32_t j = 0; j <= slices; ++j) {
            const float ph = 2.0f * float(M_PI) * float(j) / float(slices);
            const glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
            m.positions.push_back(n * r);
            m.normals.push_back(n);
        }
    }
    for (uint32_t i = 0; i < stacks; ++i)
        for (uint32_t j = 0; j < slices; ++j) {
            const uint32_t a = i * (slices + 1) + j, b = a + slices + 1;
            m.indices.insert(m.indices.end(), {a, a + 1, b, a + 1, b + 1, b});
        }
    computeBounds(m);
    return m;
}

// The ray through the centre of pixel (x, y) of a w x h image (rows top to bottom), not normalised.
glm::dvec3 pixelRay(const View& v, uint32_t w, uint32_t h, uint32_t x, uint32_t y) {
    const double tanHalf = std::tan(double(v.yfov) * 0.5);
    const double sx = (2.0 * (x + 0.5) / w - 1.0) * tanHalf * double(w) / h;
    const double sy = (1.0 - 2.0 * (y + 0.5) / h) * tanHalf;
    return viewForward(v) + viewRight(v) * sx + viewUp(v) * sy;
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

TEST_P(Shadows, SlopedAndCurvedReceiversHaveNoAcne) {
    // No acne off the flat ground: a plane tilted 40 degrees, the sun 35, 12 and 5 degrees above it (so its angle to
    // the world's axes is not the ground's), looks exactly as with shadows off; a sphere (smooth normals, 64 x 128
    // facets) under a sun at 35, 12 and 5 degrees elevation: every pixel of its lit side where the light meets the
    // surface at 5 degrees or more looks exactly as with shadows off: no shadowed speckles. "The surface" is the
    // facet the pixel lies on, whose normal is up to kFacetDegrees from the smooth one computed here, so the pixels
    // kept are those at 5 + kFacetDegrees from the terminator (measured: at a 5-degree sun the facets 5.9 and 6.5
    // degrees from it by the smooth normal each have 1 pixel that differs from shadows off; none from 7 on).
    const double kTilt = glm::radians(40.0);
    const glm::dvec3 planeN(-std::sin(kTilt), std::cos(kTilt), 0.0), planeT(std::cos(kTilt), std::sin(kTilt), 0.0);
    for (double above : {35.0, 12.0, 5.0}) {
        SCOPED_TRACE("plane, sun " + std::to_string(above) + " degrees above it");
        Scene s = groundScene(false);
        s.objects[0].world = glm::rotate(glm::dmat4(1.0), kTilt, glm::dvec3(0, 0, 1));
        // Towards the light: above the plane by `above`, across its slope (a third of the way round its normal).
        const double a = glm::radians(above);
        const glm::dvec3 side = glm::normalize(planeT * std::cos(1.0) + glm::dvec3(0, 0, 1) * std::sin(1.0));
        const glm::dvec3 toLight = side * std::cos(a) + planeN * std::sin(a);
        Light l = sun(45.0, 0.0);
        l.direction = glm::vec3(-toLight);
        s.lights.push_back(l);
        RenderRequest req;
        req.renderer = GetParam();
        const glm::dvec3 eye = planeN * 3.0 + planeT * 6.0 + glm::dvec3(0, 0, 4);
        char cam[160];
        std::snprintf(cam, sizeof cam, "eye=%.6f,%.6f,%.6f,target=%.6f,%.6f,%.6f,yfov=60", eye.x, eye.y, eye.z,
                      -6 * planeT.x, -6 * planeT.y, -6.0);
        req.camera = cam; // along the plane, near and far: every cascade
        const RenderResult on = render(s, req);
        ASSERT_TRUE(on.main.shadows.ran);
        req.options.shadows = false;
        const RenderResult off = render(s, req);
        EXPECT_GT(contentPixels(off.image), uint64_t(req.width) * req.height / 4) << "the plane is not in view";
        const ImageDiff d = diffImages(on.image, off.image);
        EXPECT_EQ(d.differingPixels, 0u) << "acne on the tilted plane: max diff " << d.maxDiff;
    }
    const double kRadius = 1.0;
    const uint32_t kStacks = 64, kSlices = 128;
    // Half a facet's diagonal: the most a facet's normal is off the smooth normal of a point on it.
    const double kFacetDegrees = 0.5 * std::hypot(180.0 / kStacks, 360.0 / kSlices);
    const double kMinNdotL = std::sin(glm::radians(5.0 + kFacetDegrees));
    for (double elevation : {35.0, 12.0, 5.0}) {
        SCOPED_TRACE("sphere, sun elevation " + std::to_string(elevation));
        Scene s;
        s.meshes.push_back(sphereMesh(float(kRadius), kStacks, kSlices));
        s.materials.push_back(Material{});
        s.materials[0].baseColor = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
        s.materials[0].roughness = 0.9f;
        s.objects.push_back({"sphere", 0, 0, glm::dmat4(1.0)});
        s.lights.push_back(sun(elevation, 30.0));
        const glm::dvec3 toLight = -glm::dvec3(s.lights[0].direction);
        RenderRequest req;
        req.renderer = GetParam();
        // From the light's side and above, so the lit side fills most of the sphere's disc.
        const glm::dvec3 eye = glm::normalize(toLight + glm::dvec3(0, 0.6, 0)) * 4.0;
        char cam[160];
        std::snprintf(cam, sizeof cam, "eye=%.6f,%.6f,%.6f,target=0,0,0,yfov=40", eye.x, eye.y, eye.z);
        req.camera = cam;
        const RenderResult on = render(s, req);
        ASSERT_TRUE(on.main.shadows.ran);
        req.options.shadows = false;
        const RenderResult off = render(s, req);
        View v;
        std::string why;
        ASSERT_TRUE(makeViewFromArgument(req.camera, s, req.width, req.height, v, why)) << why;
        // The sphere's normal at the centre of pixel (x, y), or none where the ray misses it.
        auto normalAt = [&](int x, int y, glm::dvec3& n) {
            if (x < 0 || y < 0 || x >= int(req.width) || y >= int(req.height)) return false;
            const glm::dvec3 d = glm::normalize(pixelRay(v, req.width, req.height, uint32_t(x), uint32_t(y)));
            const double b = glm::dot(v.eye, d), c = glm::dot(v.eye, v.eye) - kRadius * kRadius, disc = b * b - c;
            if (disc <= 0) return false;
            n = glm::normalize(v.eye + d * (-b - std::sqrt(disc)));
            return true;
        };
        uint64_t lit = 0, speckles = 0, nearTerminator = 0, nearTerminatorShadowed = 0;
        for (uint32_t y = 0; y < req.height; ++y)
            for (uint32_t x = 0; x < req.width; ++x) {
                glm::dvec3 n(0.0), nb(0.0);
                bool interior = normalAt(int(x), int(y), n); // the sphere's silhouette pixels are mixed: left out
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx) interior = interior && normalAt(int(x) + dx, int(y) + dy, nb);
                if (!interior) continue;
                const double ndl = glm::dot(n, toLight);
                const size_t i = size_t(y) * req.width + x;
                const bool differs = std::memcmp(&on.image.rgba[i * 4], &off.image.rgba[i * 4], 4) != 0;
                if (ndl >= kMinNdotL) {
                    ++lit;
                    if (differs) {
                        if (++speckles <= 5) ADD_FAILURE() << "acne on the sphere's lit side at " << x << "," << y << ", N.L " << ndl;
                    }
                } else if (ndl > 0.0) {
                    ++nearTerminator;
                    nearTerminatorShadowed += differs ? 1 : 0;
                }
            }
        std::printf("%s: sphere, sun %.0f deg: %llu lit pixels (N.L >= sin %.2f deg), %llu differ from shadows off; "
                    "%llu pixels nearer the terminator, %llu of them differ\n",
                    GetParam(), elevation, (unsigned long long)lit, 5.0 + kFacetDegrees, (unsigned long long)speckles,
                    (unsigned long long)nearTerminator, (unsigned long long)nearTerminatorShadowed);
        EXPECT_GT(lit, 8000u) << "too little of the lit side in view";
        EXPECT_EQ(speckles, 0u);
    }
}

TEST_P(Shadows, BoxShadowStartsAtTheBoxAndCoversWhereGeometrySays) {
    // No peter-panning and no leak: a 1 m box on the ground, the sun 45 degrees high from +x, seen from straight
    // above. The ground in shadow is then exactly the strip x in [-1.5, -0.5], z in [-0.5, 0.5] (the box's top hides
    // what is under it). Every ground pixel is classified by where its ray meets y = 0; pixels near the strip's three
    // free edges (the margin below: the penumbra the filter makes) are left out, all others must be in shadow inside
    // the strip and lit outside it. The contact edge x = -0.5, where the box stands on the ground, has no margin: the
    // shadow must start at the contact, every ground pixel from the box's foot on is in shadow (the eye is above
    // x = -0.5, so the box's side there is seen edge-on and the ground beside it is in view up to the contact).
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
    uint64_t inStrip = 0, inStripShadowed = 0, outside = 0, outsideShadowed = 0, contactPixels = 0,
             contactShadowed = 0;
    for (uint32_t y = 0; y < req.height; ++y)
        for (uint32_t x = 0; x < req.width; ++x) {
            const double sx = (2.0 * (x + 0.5) / req.width - 1.0) * tanHalf * double(req.width) / req.height;
            const double sy = (1.0 - 2.0 * (y + 0.5) / req.height) * tanHalf; // image rows go down
            const glm::dvec3 dir = fwd + right * sx + up * sy;
            const double t = -eye.y / dir.y;
            const glm::dvec3 p = eye + dir * t;
            // The box's top hides the ground from x = -0.5 on (and its sides at z = +-0.5 a little beyond).
            if (p.x >= -0.5 && p.x < 0.5 + margin && std::abs(p.z) < 0.5 + margin) continue;
            const bool inX = p.x > -1.5 + margin && p.x < -0.5, inZ = std::abs(p.z) < 0.5 - margin;
            const bool nearEdge = !(inX && inZ) && p.x > -1.5 - margin && p.x < -0.5 && std::abs(p.z) < 0.5 + margin;
            if (nearEdge) continue;
            const size_t i = size_t(y) * req.width + x;
            const bool shadowed = luma(on.image, i) < luma(off.image, i) * 3 / 4;
            if (inX && inZ && p.x > -0.5 - pixelWorld) { // the pixels at the box's foot
                ++contactPixels;
                contactShadowed += shadowed ? 1 : 0;
            }
            if (inX && inZ) {
                ++inStrip;
                inStripShadowed += shadowed ? 1 : 0;
            } else {
                ++outside;
                outsideShadowed += shadowed ? 1 : 0;
                EXPECT_EQ(luma(on.image, i), luma(off.image, i)) << "lit ground changed at " << x << "," << y;
            }
        }
    std::printf("%s: shadow strip %llu pixels, %llu in shadow (%llu of %llu within a pixel of the box's foot); outside "
                "%llu pixels, %llu in shadow\n", GetParam(), (unsigned long long)inStrip,
                (unsigned long long)inStripShadowed, (unsigned long long)contactShadowed,
                (unsigned long long)contactPixels, (unsigned long long)outside, (unsigned long long)outsideShadowed);
    EXPECT_GT(inStrip, 2000u);
    EXPECT_GE(contactPixels, 40u) << "the ground within a pixel of the box's foot is not in view";
    EXPECT_EQ(contactShadowed, contactPixels) << "peter-panning: the shadow does not start at the box's foot";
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

// The GL calls a shadow view costs the GPU-driven renderer (bench/RESULTS.md: "28 GL calls per shadow view"): its
// cull (its uniforms and view block, the cull program, its buffer bindings, the counter clear, the dispatch, a
// barrier, the copy and fence of its late counters and their collection) and its depth pass (viewport, scissor,
// clear, one multi-draw per caster bucket with the state that bucket changes), whatever the object count. Counted
// through the loader (FrameCounters::glCalls, the report's gl_calls) on the last of 3 frames with 0, 1, 2 and 4 spot
// lights casting (one view each; the same 4 spots light the scene, casting or not, so no other pass changes): every
// view adds exactly perView calls, 3 more per further caster bucket; the first also brings the shadow passes' fixed
// cost (their shared cull bindings and state scope: measured 59 on mdi, 61 on mdic, printed, not held).
class ShadowCalls : public GlTest {};

TEST_F(ShadowCalls, EachShadowViewAddsAFixedNumberOfGlCalls) {
    struct Rung {
        DrawPath path;
        uint64_t perView; // one caster bucket
    };
    // mdic compacts each view's commands (10 calls more a view than mdi); baseinstance culls and draws as mdi here
    // (measured the same numbers).
    const Rung rungs[] = {{DrawPath::Mdi, 31}, {DrawPath::Mdic, 41}};
    auto glCalls = [](DrawPath path, uint32_t casting, bool twoBuckets, uint64_t& views) {
        Scene s = groundScene(true, 10.0f);
        if (twoBuckets) s.materials[1].doubleSided = true; // the box in a bucket of its own: two multi-draws a view
        for (uint32_t k = 0; k < 4; ++k) {
            Light spot;
            spot.name = "spot" + std::to_string(k);
            spot.type = LightType::Spot;
            const double a = k * 1.5707963;
            spot.position = glm::dvec3(4 * std::cos(a), 5.0, 4 * std::sin(a));
            spot.direction = glm::normalize(glm::vec3(-spot.position));
            spot.intensity = 100.0f;
            spot.range = 30.0f;
            spot.outerCone = 0.6f;
            spot.castShadows = k < casting;
            s.lights.push_back(spot);
        }
        RenderRequest req;
        req.renderer = "indirect";
        req.options.path = path;
        req.width = 160;
        req.height = 120;
        req.frames = 3; // the last frame: late counters of earlier ones arriving, as in any steady frame
        req.camera = "eye=0,6,8,target=0,0,0,yfov=60";
        const RenderResult r = render(s, req);
        views = r.main.shadows.views;
        return r.counters.glCalls;
    };
    for (const Rung& rung : rungs) {
        SCOPED_TRACE(drawPathName(rung.path));
        uint64_t views = 0, calls[5] = {};
        for (uint32_t n : {0u, 1u, 2u, 4u}) {
            calls[n] = glCalls(rung.path, n, false, views);
            ASSERT_EQ(views, n) << "each casting spot is one shadow view";
        }
        EXPECT_EQ(calls[2] - calls[1], rung.perView);
        EXPECT_EQ(calls[4] - calls[2], 2 * rung.perView);
        const uint64_t first = calls[1] - calls[0];
        uint64_t two[3] = {};
        for (uint32_t n : {1u, 2u}) two[n] = glCalls(rung.path, n, true, views);
        EXPECT_EQ(two[2] - two[1], rung.perView + 3) << "a second caster bucket: its multi-draw and its state";
        std::printf("%s: %llu GL calls a frame without shadow views, +%llu with the first (%llu fixed), +%llu for each "
                    "further view (%llu with two caster buckets); 4 views: %llu\n",
                    drawPathName(rung.path), (unsigned long long)calls[0], (unsigned long long)first,
                    (unsigned long long)(first - rung.perView), (unsigned long long)(calls[2] - calls[1]),
                    (unsigned long long)(two[2] - two[1]), (unsigned long long)calls[4]);
    }
}
