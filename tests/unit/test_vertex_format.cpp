// Vertex packing: octahedral normal and half UV error (measured and printed), layout strides, word contents.
#include "breach/vertex/vertex_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

using namespace breach;

namespace {

double angleDegrees(glm::vec3 a, glm::vec3 b) {
    const glm::dvec3 x = glm::normalize(glm::dvec3(a)), y = glm::normalize(glm::dvec3(b));
    // atan2 of |cross| and dot stays accurate for tiny angles, where acos(dot) does not.
    return glm::degrees(std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)));
}

uint32_t bits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

TEST(VertexFormat, ParsesAndNamesFormats) {
    VertexFormat f = VertexFormat::Float32;
    EXPECT_TRUE(parseVertexFormat("packed", f));
    EXPECT_EQ(f, VertexFormat::Packed);
    EXPECT_TRUE(parseVertexFormat("float32", f));
    EXPECT_EQ(f, VertexFormat::Float32);
    EXPECT_FALSE(parseVertexFormat("Packed", f));
    EXPECT_FALSE(parseVertexFormat("", f));
    EXPECT_EQ(f, VertexFormat::Float32);
    EXPECT_STREQ(vertexFormatName(VertexFormat::Packed), "packed");
    EXPECT_STREQ(vertexFormatName(VertexFormat::Float32), "float32");
}

TEST(VertexFormat, OctahedralRoundTripError) {
    std::vector<glm::vec3> dirs;
    for (int axis = 0; axis < 3; ++axis)
        for (float s : {1.0f, -1.0f}) {
            glm::vec3 v(0.0f);
            v[axis] = s;
            dirs.push_back(v);
        }
    // The fold seam: the equator (z = +0 and -0) and just below it, where the lower hemisphere wraps.
    for (int i = 0; i < 360; ++i) {
        const float a = glm::radians(float(i));
        dirs.emplace_back(std::cos(a), std::sin(a), 0.0f);
        dirs.emplace_back(std::cos(a), std::sin(a), -0.0f);
        dirs.push_back(glm::normalize(glm::vec3(std::cos(a), std::sin(a), -1e-6f)));
        dirs.push_back(glm::normalize(glm::vec3(std::cos(a), std::sin(a), 1e-6f)));
    }
    dirs.emplace_back(-0.0f, -0.0f, -1.0f);
    dirs.emplace_back(-0.0f, 0.0f, 1.0f);
    dirs.push_back(glm::normalize(glm::vec3(-1e-7f, 1e-7f, -1.0f))); // near the -Z pole, the four folded corners
    dirs.push_back(glm::normalize(glm::vec3(1e-7f, -1e-7f, -1.0f)));
    std::mt19937 rng(99);
    std::normal_distribution<float> g(0.0f, 1.0f);
    while (dirs.size() < 100000) {
        glm::vec3 v(g(rng), g(rng), g(rng));
        if (glm::length(v) > 1e-3f) dirs.push_back(glm::normalize(v));
    }
    double maxErr = 0.0, sumErr = 0.0;
    for (const glm::vec3& n : dirs) {
        const glm::vec3 d = decodeOctahedral(encodeOctahedral(n));
        ASSERT_NEAR(glm::length(d), 1.0f, 1e-6f);
        const double e = angleDegrees(n, d);
        sumErr += e;
        maxErr = std::max(maxErr, e);
    }
    std::printf("octahedral snorm16x2: max angular error %.6f deg, mean %.6f deg over %zu directions\n", maxErr,
                sumErr / double(dirs.size()), dirs.size());
    EXPECT_LT(maxErr, 0.01);
    EXPECT_LT(maxErr, 0.003); // the 4-candidate search: plain rounding of each coordinate gives ~0.0037 deg
    // Exact directions stay exact.
    EXPECT_EQ(decodeOctahedral(encodeOctahedral({0, 0, 1})), glm::vec3(0, 0, 1));
    EXPECT_EQ(decodeOctahedral(encodeOctahedral({0, 0, -1})), glm::vec3(0, 0, -1));
    EXPECT_EQ(decodeOctahedral(encodeOctahedral({1, 0, 0})), glm::vec3(1, 0, 0));
    EXPECT_EQ(decodeOctahedral(encodeOctahedral({0, -1, 0})), glm::vec3(0, -1, 0));
}

TEST(VertexFormat, OctahedralDegenerateInputIsPlusZ) {
    EXPECT_EQ(decodeOctahedral(encodeOctahedral({0, 0, 0})), glm::vec3(0, 0, 1));
    EXPECT_EQ(decodeOctahedral(encodeOctahedral({NAN, 0, 1})), glm::vec3(0, 0, 1));
    EXPECT_EQ(decodeOctahedral(encodeOctahedral({INFINITY, 0, 1})), glm::vec3(0, 0, 1));
    // -32768 is not produced, but decodes like -32767 (unpackSnorm2x16 clamps).
    EXPECT_EQ(decodeOctahedral(0x80008000u), decodeOctahedral(0x80018001u));
}

TEST(VertexFormat, HalfUvError) {
    double maxRel = 0.0, maxAbs = 0.0;
    const int steps = 200000;
    for (int i = 0; i <= steps; ++i) {
        const float u = -4.0f + 8.0f * float(i) / float(steps);
        const glm::vec2 d = unpackHalf2(packHalf2({u, -u}));
        EXPECT_EQ(d.y, -d.x);
        const double e = std::fabs(double(d.x) - double(u));
        maxAbs = std::max(maxAbs, e);
        if (std::fabs(u) >= 6.103515625e-05f) maxRel = std::max(maxRel, e / std::fabs(double(u))); // normal halves
    }
    std::printf("half2 uv over [-4, 4]: max relative error %.3g (bound 2^-11 = %.3g), max absolute %.3g\n", maxRel,
                std::ldexp(1.0, -11), maxAbs);
    EXPECT_LE(maxRel, std::ldexp(1.0, -11));
    EXPECT_LE(maxAbs, std::ldexp(1.0, -10)); // half an ulp at [2, 4)
}

TEST(VertexFormat, HalfConversionEdgeCases) {
    // x in the low 16 bits, as packHalf2x16.
    EXPECT_EQ(packHalf2({1.0f, -2.0f}), 0xC0003C00u);
    EXPECT_EQ(packHalf2({0.0f, -0.0f}), 0x80000000u);
    EXPECT_EQ(packHalf2({65504.0f, 65520.0f}), 0x7C007BFFu); // largest half; 65520 rounds (to even) to inf
    EXPECT_EQ(packHalf2({INFINITY, -INFINITY}), 0xFC007C00u);
    EXPECT_EQ(packHalf2({std::ldexp(1.0f, -24), std::ldexp(1.0f, -25)}), 0x00000001u); // 2^-25 ties to even 0
    EXPECT_EQ(packHalf2({std::ldexp(1.0f, -14), 0.0f}), 0x00000400u);
    EXPECT_EQ(packHalf2({1.0f + std::ldexp(1.0f, -11), 0.0f}) & 0xFFFFu, 0x3C00u); // tie to even
    EXPECT_EQ(packHalf2({1.0f + 3.0f * std::ldexp(1.0f, -11), 0.0f}) & 0xFFFFu, 0x3C02u);
    EXPECT_TRUE(std::isnan(unpackHalf2(packHalf2({NAN, 0.0f})).x));
    for (uint32_t h = 0; h < 0x10000u; ++h) { // every finite half round-trips exactly
        if ((h & 0x7C00u) == 0x7C00u) continue;
        const float f = unpackHalf2(h).x;
        ASSERT_EQ(packHalf2({f, 0.0f}) & 0xFFFFu, h) << std::hex << h;
    }
}

TEST(VertexFormat, LayoutStridesAndDefines) {
    EXPECT_EQ(VertexLayout::make(VertexFormat::Packed, false).strideWords, 4u);
    EXPECT_EQ(VertexLayout::make(VertexFormat::Packed, true).strideWords, 5u);
    EXPECT_EQ(VertexLayout::make(VertexFormat::Float32, false).strideWords, 6u);
    EXPECT_EQ(VertexLayout::make(VertexFormat::Float32, true).strideWords, 8u);

    Scene scene;
    scene.meshes.resize(2);
    scene.meshes[0].positions = {{0, 0, 0}};
    scene.meshes[1].positions = {{0, 0, 0}};
    VertexLayout l = VertexLayout::forScene(scene, VertexFormat::Packed);
    EXPECT_FALSE(l.hasUv);
    EXPECT_EQ(l.strideWords, 4u);
    scene.meshes[1].uvs = {{0.5f, 0.5f}};
    l = VertexLayout::forScene(scene, VertexFormat::Float32);
    EXPECT_TRUE(l.hasUv);
    EXPECT_EQ(l.strideWords, 8u);
    using Defines = std::vector<std::pair<std::string, std::string>>;
    EXPECT_EQ(l.shaderDefines(), (Defines{{"VERTEX_STRIDE", "8"}, {"VERTEX_PACKED", "0"}, {"VERTEX_HAS_UV", "1"}, {"VERTEX_UV_UNORM", "0"}}));
    EXPECT_EQ(VertexLayout::make(VertexFormat::Packed, false).shaderDefines(),
              (Defines{{"VERTEX_STRIDE", "4"}, {"VERTEX_PACKED", "1"}, {"VERTEX_HAS_UV", "0"}, {"VERTEX_UV_UNORM", "0"}}));
}

TEST(VertexFormat, AppendVerticesWordContents) {
    Mesh m;
    m.positions = {{1.5f, -2.0f, 3.25f}, {0.0f, 1e6f, -7.0f}};
    m.normals = {{0, 1, 0}, glm::normalize(glm::vec3(1, -2, -3))};
    m.uvs = {{0.25f, 3.5f}, {-1.0f, 0.0f}};
    const float p[2][3] = {{1.5f, -2.0f, 3.25f}, {0.0f, 1e6f, -7.0f}};

    std::vector<uint32_t> w = {0xDEADBEEFu}; // appends, keeps what was there
    appendVertices(m, VertexLayout::make(VertexFormat::Packed, true), w);
    ASSERT_EQ(w.size(), 1u + 2 * 5);
    EXPECT_EQ(w[0], 0xDEADBEEFu);
    for (int v = 0; v < 2; ++v) {
        const uint32_t* x = &w[1 + 5 * v];
        for (int c = 0; c < 3; ++c) EXPECT_EQ(x[c], bits(p[v][c]));
        EXPECT_EQ(x[3], encodeOctahedral(m.normals[v]));
        EXPECT_EQ(x[4], packHalf2(m.uvs[v]));
    }

    w.clear();
    appendVertices(m, VertexLayout::make(VertexFormat::Float32, true), w);
    ASSERT_EQ(w.size(), 2u * 8);
    for (int v = 0; v < 2; ++v) {
        const uint32_t* x = &w[8 * v];
        for (int c = 0; c < 3; ++c) EXPECT_EQ(x[c], bits(p[v][c]));
        for (int c = 0; c < 3; ++c) EXPECT_EQ(x[3 + c], bits(m.normals[v][c]));
        EXPECT_EQ(x[6], bits(m.uvs[v].x));
        EXPECT_EQ(x[7], bits(m.uvs[v].y));
    }

    // Without UVs in a layout that has them: zero UVs. Without normals: +Z. Without UVs in the layout: none stored.
    Mesh bare;
    bare.positions = {{1, 2, 3}};
    w.clear();
    appendVertices(bare, VertexLayout::make(VertexFormat::Packed, true), w);
    ASSERT_EQ(w.size(), 5u);
    EXPECT_EQ(decodeOctahedral(w[3]), glm::vec3(0, 0, 1));
    EXPECT_EQ(w[4], 0u);
    w.clear();
    appendVertices(bare, VertexLayout::make(VertexFormat::Float32, false), w);
    EXPECT_EQ(w, (std::vector<uint32_t>{bits(1), bits(2), bits(3), bits(0), bits(0), bits(1)}));
}

} // namespace

TEST(VertexFormat, UnormUvsWhenEveryUvIsInTheUnitSquare) {
    Scene s;
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    m.uvs = {{0.0f, 1.0f}, {0.5f, 0.25f}, {1.0f, 0.123457f}};
    m.indices = {0, 1, 2};
    s.meshes.push_back(m);
    VertexLayout l = VertexLayout::forScene(s, VertexFormat::Packed);
    EXPECT_TRUE(l.uvUnorm);
    double maxErr = 0;
    for (const glm::vec2& uv : m.uvs) {
        glm::vec2 back = unpackUnorm2(packUnorm2(uv));
        maxErr = std::max(maxErr, double(glm::length(back - uv)));
    }
    EXPECT_LE(maxErr, 0.5 / 65535.0 * 1.5);
    s.meshes[0].uvs[1].x = 1.5f; // a repeating UV: half precision keeps the range
    EXPECT_FALSE(VertexLayout::forScene(s, VertexFormat::Packed).uvUnorm);
    EXPECT_FALSE(VertexLayout::forScene(s, VertexFormat::Float32).uvUnorm);
}
