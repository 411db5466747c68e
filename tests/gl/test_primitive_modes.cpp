// Points and lines (glTF modes 0-3; strips and loops become lists at import, unit/test_gltf_import.cpp) in every
// renderer: a point covers exactly one pixel in the colour the basecolor view gives its material (unlit: no normals);
// a line covers its pixel length; lines and points are counted as visible objects but not as triangles; frustum and
// occlusion culling draw what no culling draws; every renderer draws what the direct one does. The Asset-Generator
// primitive-mode files load and draw in both renderers alike. Against three.js: tests/reference/cases.txt.
#include "gl_test.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdio>
#include <map>

using namespace breach;
using namespace breach::test;

namespace primitive_modes { // named, tests included: the GL tests are unity-built and these names are common

constexpr const char* kRenderers[] = {"direct", "indirect", "expand", "mdi-cpu", "instanced"};

Material flat(glm::vec4 color) {
    Material m;
    m.baseColor = color;
    m.metallic = 0.0f;
    m.roughness = 0.8f;
    return m;
}

void place(Scene& s, Mesh mesh, uint32_t material, glm::dvec3 at = glm::dvec3(0.0)) {
    mesh.material = int(material);
    computeBounds(mesh);
    Object o;
    o.name = mesh.name;
    o.mesh = uint32_t(s.meshes.size());
    o.material = material;
    o.world = glm::translate(glm::dmat4(1.0), at);
    s.meshes.push_back(std::move(mesh));
    s.objects.push_back(o);
}

// A grid of cols x rows points in the plane z = 0, spanning [-1, 1] x [-0.75, 0.75] at the pixel centres of the
// 320x240 view kView has of it (so no point sits on a pixel edge).
Mesh pointGrid(int cols, int rows) {
    Mesh m;
    m.name = "points";
    m.topology = Topology::Points;
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < cols; ++x) {
            // Pixel (px, py) of 320x240 centred: 20 + 40x, 20 + 40y, through kView (1 unit = 160 px at z = 0).
            const float px = 20.5f + 40.0f * float(x), py = 20.5f + 40.0f * float(y);
            m.positions.push_back(glm::vec3((px - 160.0f) / 160.0f, (py - 120.0f) / 160.0f, 0.0f));
            m.indices.push_back(uint32_t(m.positions.size() - 1));
        }
    return m;
}

// Looks down -Z at the plane z = 0 from 2 units away; the field of view makes 1 unit 160 pixels (tan(fov / 2) = 0.375).
const char* kView = "eye=0,0,2,target=0,0,0,yfov=41.1120904392";

Scene scene(std::vector<Mesh> meshes, glm::vec4 color = glm::vec4(0.8f, 0.3f, 0.1f, 1.0f)) {
    Scene s;
    s.materials.push_back(flat(color));
    for (Mesh& m : meshes) place(s, std::move(m), 0);
    Light sun;
    sun.direction = glm::normalize(glm::vec3(-0.2f, -0.3f, -1.0f));
    sun.castShadows = false;
    s.lights.push_back(sun);
    return s;
}

RenderRequest request(const char* renderer, CullMode cull = CullMode::Frustum) {
    RenderRequest r;
    r.renderer = renderer;
    r.camera = kView;
    r.options.cull = cull;
    return r;
}

// Pixels that are not the background, by colour.
std::map<uint32_t, uint64_t> colours(const Image& img) {
    std::map<uint32_t, uint64_t> out;
    const uint8_t* bg = img.rgba.data(); // corner (0, 0) is background in these views
    for (size_t i = 0; i < img.rgba.size(); i += 4) {
        const uint8_t* p = &img.rgba[i];
        if (p[0] == bg[0] && p[1] == bg[1] && p[2] == bg[2]) continue;
        ++out[uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16];
    }
    return out;
}

// What the basecolor debug view gives the material: a quad filling the view's centre, its centre pixel.
uint32_t baseColorOf(glm::vec4 color, const char* renderer) {
    Mesh quad;
    quad.name = "quad";
    quad.positions = {{-0.5f, -0.5f, 0.0f}, {0.5f, -0.5f, 0.0f}, {0.5f, 0.5f, 0.0f}, {-0.5f, 0.5f, 0.0f}};
    quad.normals.assign(4, glm::vec3(0, 0, 1));
    quad.indices = {0, 1, 2, 0, 2, 3};
    RenderRequest r = request(renderer);
    r.debug = DebugView::BaseColor;
    const Image img = render(scene({quad}, color), r).image;
    const uint8_t* p = &img.rgba[(size_t(120) * img.width + 160) * 4];
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16;
}

// One test per property, every renderer (and every file) in a loop: one process each under CTest, not 80.
class PrimitiveModes : public GlTest {};

TEST_F(PrimitiveModes, EachPointIsOnePixelInItsUnlitColour) {
    for (const char* renderer : kRenderers) {
        SCOPED_TRACE(renderer);
        const glm::vec4 color(0.8f, 0.3f, 0.1f, 1.0f);
        const RenderResult r = render(scene({pointGrid(8, 6)}, color), request(renderer));
        const std::map<uint32_t, uint64_t> seen = colours(r.image);
        ASSERT_EQ(seen.size(), 1u) << "points drawn in more than one colour (lit, or blended with the background)";
        EXPECT_EQ(seen.begin()->first, baseColorOf(color, renderer)) << "not the material's unlit base colour";
        EXPECT_EQ(seen.begin()->second, 48u) << "48 points, one pixel each";
        EXPECT_EQ(r.counters.visible, 1u);
        EXPECT_EQ(r.counters.triangles, 0u) << "points are not triangles";
    }
}

TEST_F(PrimitiveModes, LinesCoverTheirPixelLength) {
    for (const char* renderer : kRenderers) {
        SCOPED_TRACE(renderer);
        // A horizontal segment from pixel centre x = 40.5 to 280.5 on row 120.5 (diamond-exit rule: 240 pixels), a
        // vertical one from row 20.5 to 220.5 at column 300.5 (200 pixels), and an unlit colour throughout.
        Mesh lines;
        lines.name = "lines";
        lines.topology = Topology::Lines;
        const auto at = [](float px, float py) { return glm::vec3((px - 160.0f) / 160.0f, (py - 120.0f) / 160.0f, 0.0f); };
        lines.positions = {at(40.5f, 120.5f), at(280.5f, 120.5f), at(300.5f, 20.5f), at(300.5f, 220.5f)};
        lines.indices = {0, 1, 2, 3};
        const RenderResult r = render(scene({lines}), request(renderer));
        const std::map<uint32_t, uint64_t> seen = colours(r.image);
        ASSERT_EQ(seen.size(), 1u);
        EXPECT_EQ(seen.begin()->second, 440u);
        EXPECT_EQ(r.counters.triangles, 0u);
    }
}

TEST_F(PrimitiveModes, CountedAsObjectsNotTriangles) {
    for (const char* renderer : kRenderers) {
        SCOPED_TRACE(renderer);
        Mesh quad;
        quad.name = "quad";
        quad.positions = {{-0.2f, -0.2f, 0.0f}, {0.2f, -0.2f, 0.0f}, {0.2f, 0.2f, 0.0f}, {-0.2f, 0.2f, 0.0f}};
        quad.normals.assign(4, glm::vec3(0, 0, 1));
        quad.indices = {0, 1, 2, 0, 2, 3};
        Mesh lines = quad;
        lines.name = "outline";
        lines.topology = Topology::Lines;
        lines.normals.clear();
        lines.indices = {0, 1, 1, 2, 2, 3, 3, 0};
        Scene s = scene({quad, lines, pointGrid(2, 2)});
        s.objects[1].world = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5, 0.0, 0.0));
        const RenderResult r = render(s, request(renderer));
        EXPECT_EQ(r.counters.visible, 3u);
        EXPECT_EQ(r.counters.triangles, 2u);
        // Moved out of the frustum, the lines are culled like any object.
        s.objects[1].world = glm::translate(glm::dmat4(1.0), glm::dvec3(40.0, 0.0, 0.0));
        EXPECT_EQ(render(s, request(renderer)).counters.visible, 2u);
    }
}

TEST_F(PrimitiveModes, CullingDrawsWhatNoCullingDraws) {
    for (const char* renderer : kRenderers) {
        SCOPED_TRACE(renderer);
        // Lines and points spread around and behind the camera, a wall in front of some of them: frustum and
        // occlusion culling (indirect only) keep every pixel of the unculled frame.
        Mesh wall;
        wall.name = "wall";
        wall.positions = {{-0.3f, -1.0f, 0.5f}, {0.3f, -1.0f, 0.5f}, {0.3f, 1.0f, 0.5f}, {-0.3f, 1.0f, 0.5f}};
        wall.normals.assign(4, glm::vec3(0, 0, 1));
        wall.indices = {0, 1, 2, 0, 2, 3};
        Scene s = scene({wall});
        for (int k = 0; k < 24; ++k) {
            Mesh m = k % 2 ? pointGrid(3, 3) : Mesh{};
            if (k % 2 == 0) {
                m.name = "segment";
                m.topology = Topology::Lines;
                m.positions = {{-0.3f, -0.2f, 0.0f}, {0.3f, 0.25f, 0.0f}};
                m.indices = {0, 1};
            }
            place(s, std::move(m), 0, glm::dvec3(0.7 * std::cos(k * 0.9), 0.5 * std::sin(k * 1.3), k % 3 ? -0.2 * k : 3.0));
        }
        const RenderResult none = render(s, request(renderer, CullMode::None));
        EXPECT_GT(colours(none.image).size(), 1u);
        const RenderResult frustum = render(s, request(renderer, CullMode::Frustum));
        expectWithin(diffImages(none.image, frustum.image), PixelBound{0, 0}, "frustum culling vs none");
        EXPECT_LT(frustum.counters.visible, none.counters.visible) << "the ones behind the camera are culled";
        if (std::string(renderer) == "indirect") {
            RenderRequest occ = request(renderer, CullMode::Occlusion);
            occ.frames = 3; // the history settles
            expectWithin(diffImages(none.image, render(s, occ).image), PixelBound{0, 0}, "occlusion culling vs none");
        }
    }
}

TEST_F(PrimitiveModes, DrawsWhatTheDirectRendererDraws) {
    for (const char* renderer : kRenderers) {
        SCOPED_TRACE(renderer);
        Mesh quad;
        quad.name = "quad";
        quad.positions = {{-0.9f, -0.6f, -0.3f}, {0.9f, -0.6f, -0.3f}, {0.9f, 0.6f, -0.3f}, {-0.9f, 0.6f, -0.3f}};
        quad.normals.assign(4, glm::vec3(0, 0, 1));
        quad.indices = {0, 1, 2, 0, 2, 3};
        Mesh lit; // lines with normals are lit
        lit.name = "lit lines";
        lit.topology = Topology::Lines;
        for (int k = 0; k < 16; ++k) {
            const float a = float(k) * 0.39f;
            lit.positions.push_back({0.6f * std::cos(a), 0.5f * std::sin(a), 0.1f});
            lit.normals.push_back(glm::normalize(glm::vec3(std::cos(a), std::sin(a), 1.0f)));
        }
        for (uint32_t k = 0; k + 1 < 16; ++k) lit.indices.insert(lit.indices.end(), {k, k + 1});
        Scene s = scene({quad, lit, pointGrid(8, 6)});
        s.materials.push_back(flat(glm::vec4(0.2f, 0.7f, 0.3f, 1.0f)));
        s.objects[0].material = 1;
        const RenderResult direct = render(s, request("direct"));
        const RenderResult other = render(s, request(renderer));
        expectWithin(diffImages(direct.image, other.image), PixelBound{2, 0}, std::string(renderer) + " vs direct");
        // The lit lines are shaded: more than the one colour of the unlit points beside the quad's.
        EXPECT_GT(colours(direct.image).size(), 3u);
    }
}

TEST_F(PrimitiveModes, AssetGeneratorFilesDrawAlikeInBothRenderers) {
    for (int k = 0; k <= 15; ++k) {
        char name[96];
        std::snprintf(name, sizeof name, "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", k);
        const std::string path = assimpModel(name);
        if (path.empty()) GTEST_SKIP() << name << " is absent (apt-get install assimp-testmodels)";
        SCOPED_TRACE(name);
        const Scene s = loadOrFail(path);
        RenderRequest r;
        r.renderer = "direct";
        r.width = 160;
        r.height = 120;
        const RenderResult direct = render(s, r);
        r.renderer = "indirect";
        const RenderResult indirect = render(s, r);
        EXPECT_GT(contentPixels(direct.image), 20u) << "nothing drawn";
        expectWithin(diffImages(direct.image, indirect.image), PixelBound{2, 0}, "indirect vs direct");
    }
}

} // namespace primitive_modes
