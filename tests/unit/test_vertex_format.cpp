// Vertex packing: octahedral normal and UV errors (measured and printed), layout strides, words, the per-mesh UV rule.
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
    // UVs live in per-mesh streams: the vertex stride is the same with or without them.
    EXPECT_EQ(VertexLayout::make(VertexFormat::Packed, false).strideWords, 4u);
    EXPECT_EQ(VertexLayout::make(VertexFormat::Packed, true).strideWords, 4u);
    EXPECT_EQ(VertexLayout::make(VertexFormat::Float32, false).strideWords, 6u);
    EXPECT_EQ(VertexLayout::make(VertexFormat::Float32, true).strideWords, 6u);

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
    EXPECT_EQ(l.strideWords, 6u);
    using Defines = std::vector<std::pair<std::string, std::string>>;
    EXPECT_EQ(l.shaderDefines(), (Defines{{"VERTEX_STRIDE", "6"}, {"VERTEX_PACKED", "0"}, {"VERTEX_HAS_UV", "1"}, {"VERTEX_HAS_UV1", "0"},
                       {"VERTEX_HAS_COLOR", "0"}}));
    EXPECT_EQ(VertexLayout::make(VertexFormat::Packed, false).shaderDefines(),
              (Defines{{"VERTEX_STRIDE", "4"}, {"VERTEX_PACKED", "1"}, {"VERTEX_HAS_UV", "0"}, {"VERTEX_HAS_UV1", "0"},
                       {"VERTEX_HAS_COLOR", "0"}}));
}

TEST(VertexFormat, AppendVerticesWordContents) {
    Mesh m;
    m.positions = {{1.5f, -2.0f, 3.25f}, {0.0f, 1e6f, -7.0f}};
    m.normals = {{0, 1, 0}, glm::normalize(glm::vec3(1, -2, -3))};
    m.uvs = {{0.25f, 3.5f}, {-1.0f, 0.0f}};
    const float p[2][3] = {{1.5f, -2.0f, 3.25f}, {0.0f, 1e6f, -7.0f}};

    std::vector<uint32_t> w = {0xDEADBEEFu}; // appends, keeps what was there
    appendVertices(m, VertexLayout::make(VertexFormat::Packed, true), w);
    ASSERT_EQ(w.size(), 1u + 2 * 4);
    EXPECT_EQ(w[0], 0xDEADBEEFu);
    for (int v = 0; v < 2; ++v) {
        const uint32_t* x = &w[1 + 4 * v];
        for (int c = 0; c < 3; ++c) EXPECT_EQ(x[c], bits(p[v][c]));
        EXPECT_EQ(x[3], encodeOctahedral(m.normals[v]));
    }

    w.clear();
    appendVertices(m, VertexLayout::make(VertexFormat::Float32, true), w);
    ASSERT_EQ(w.size(), 2u * 6);
    for (int v = 0; v < 2; ++v) {
        const uint32_t* x = &w[6 * v];
        for (int c = 0; c < 3; ++c) EXPECT_EQ(x[c], bits(p[v][c]));
        for (int c = 0; c < 3; ++c) EXPECT_EQ(x[3 + c], bits(m.normals[v][c]));
    }

    // The UV stream: float bits for Float2, one word of two codes for Unorm16, nothing for None.
    w.clear();
    const UvEncoding f2 = chooseUvEncoding(m, VertexFormat::Float32, 64.0f);
    ASSERT_EQ(f2.format, UvFormat::Float2);
    appendUvs(m, f2, w);
    EXPECT_EQ(w, (std::vector<uint32_t>{bits(0.25f), bits(3.5f), bits(-1.0f), bits(0.0f)}));
    EXPECT_EQ(decodeUv(f2, &w[2]), m.uvs[1]);
    w.clear();
    const UvEncoding q = chooseUvEncoding(m, VertexFormat::Packed, 64.0f);
    ASSERT_EQ(q.format, UvFormat::Unorm16);
    // u spans 1.25: 2^-15 is the smallest power of two with 65535 steps >= 1.25; v spans 3.5: 2^-14.
    EXPECT_EQ(q.offset, glm::vec2(-1.0f, 0.0f));
    EXPECT_EQ(q.step, glm::vec2(std::ldexp(1.0f, -15), std::ldexp(1.0f, -14)));
    appendUvs(m, q, w);
    ASSERT_EQ(w.size(), 2u);
    EXPECT_EQ(w[0], 40960u | (57344u << 16)); // 1.25 / 2^-15, 3.5 / 2^-14
    EXPECT_EQ(w[1], 0u);
    // UVs on the step's grid decode to themselves.
    EXPECT_EQ(decodeUv(q, &w[0]), m.uvs[0]);
    EXPECT_EQ(decodeUv(q, &w[1]), m.uvs[1]);
    w.clear();
    Mesh noUv = m;
    noUv.uvs.clear();
    EXPECT_EQ(chooseUvEncoding(noUv, VertexFormat::Packed, 64.0f).format, UvFormat::None);
    EXPECT_EQ(chooseUvEncoding(noUv, VertexFormat::Float32, 64.0f).format, UvFormat::None);
    appendUvs(noUv, UvEncoding{}, w);
    EXPECT_TRUE(w.empty());

    // Without normals: +Z.
    Mesh bare;
    bare.positions = {{1, 2, 3}};
    w.clear();
    appendVertices(bare, VertexLayout::make(VertexFormat::Packed, true), w);
    ASSERT_EQ(w.size(), 4u);
    EXPECT_EQ(decodeOctahedral(w[3]), glm::vec3(0, 0, 1));
    w.clear();
    appendVertices(bare, VertexLayout::make(VertexFormat::Float32, false), w);
    EXPECT_EQ(w, (std::vector<uint32_t>{bits(1), bits(2), bits(3), bits(0), bits(0), bits(1)}));
}

} // namespace

// The per-mesh rule: Unorm16 over the mesh's own UV rectangle where step / 2 * texels <= 1/64 texel, else Float2;
// and the measured error of the codes stays within that bound.
TEST(VertexFormat, PerMeshUvQuantisationAndItsErrorBound) {
    std::mt19937 rng(11);
    struct Case {
        glm::vec2 lo, hi;
        float texels;
        UvFormat expected;
    };
    // With power-of-two textures, range * texels <= 65535 * 2 / 64 = 2048 quantises.
    const Case cases[] = {
        {{0.0f, 0.0f}, {1.0f, 1.0f}, 1024.0f, UvFormat::Unorm16},        // an atlas: step 2^-15
        {{0.0f, 0.0f}, {1.0f, 1.0f}, 2048.0f, UvFormat::Float2},         // 65535 steps of 2^-16 miss 1.0 by one
        {{0.02f, 0.0f}, {0.98f, 1.0f}, 2048.0f, UvFormat::Float2},       // v still spans 1
        {{0.02f, 0.01f}, {0.98f, 0.99f}, 2048.0f, UvFormat::Unorm16},    // step 2^-16
        {{0.137f, 0.042f}, {2.087f, 1.987f}, 1024.0f, UvFormat::Unorm16}, // 1.95 x 1024 = 1997
        {{-3.97f, 0.06f}, {3.93f, 2.96f}, 256.0f, UvFormat::Unorm16},    // 7.9 x 256 = 2022
        {{-3.97f, 0.06f}, {3.93f, 2.96f}, 64.0f, UvFormat::Unorm16},     // at least 256 texels assumed
        {{-4.1f, 0.0f}, {4.1f, 1.0f}, 64.0f, UvFormat::Float2},          // 8.2 x 256 = 2099
        {{-17.0f, -3.0f}, {10.0f, 4.0f}, 256.0f, UvFormat::Float2},      // 27 x 256 = 6912
        {{-20.0f, -20.0f}, {20.0f, 20.0f}, 1024.0f, UvFormat::Float2},
        {{-3.9f, 0.0f}, {3.9f, 1.0f}, 0.0f, UvFormat::Unorm16},          // untextured: 256 assumed (UV debug view)
        {{-20.0f, 0.0f}, {20.0f, 1.0f}, 0.0f, UvFormat::Float2},         // 40 x 256 = 10240
        {{3.0f, -2.0f}, {3.0f, 5.0f}, 4096.0f, UvFormat::Float2},        // flat u, but v needs 7 x 4096
        {{3.0f, 0.25f}, {3.0f, 0.25f}, 4096.0f, UvFormat::Unorm16},      // one UV: exact
        {{-7.93f, 3.01f}, {-7.13f, 3.97f}, 1024.0f, UvFormat::Unorm16},  // its rectangle away from 0
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(std::to_string(c.lo.x) + ".." + std::to_string(c.hi.x) + " x " + std::to_string(c.lo.y) + ".." +
                     std::to_string(c.hi.y) + " at " + std::to_string(c.texels) + " texels");
        Mesh m;
        std::uniform_real_distribution<float> du(c.lo.x, c.hi.x), dv(c.lo.y, c.hi.y);
        m.uvs = {c.lo, c.hi};
        for (int i = 0; i < 5000; ++i) m.uvs.emplace_back(du(rng), dv(rng));
        m.positions.assign(m.uvs.size(), glm::vec3(0.0f));
        EXPECT_EQ(chooseUvEncoding(m, VertexFormat::Float32, c.texels).format,
                  UvFormat::Float2); // the unquantised reference
        const UvEncoding e = chooseUvEncoding(m, VertexFormat::Packed, c.texels);
        ASSERT_EQ(e.format, c.expected);
        std::vector<uint32_t> w;
        appendUvs(m, e, w);
        ASSERT_EQ(w.size(), m.uvs.size() * e.wordsPerVertex());
        double worst[2] = {0.0, 0.0};
        for (size_t i = 0; i < m.uvs.size(); ++i) {
            const glm::vec2 back = decodeUv(e, &w[i * e.wordsPerVertex()]);
            for (int a = 0; a < 2; ++a) worst[a] = std::max(worst[a], std::fabs(double(back[a]) - double(m.uvs[i][a])));
        }
        if (e.format == UvFormat::Float2) {
            EXPECT_EQ(worst[0] + worst[1], 0.0);
            continue;
        }
        // step / 2: the decode offset + code * step is exact arithmetic (a power-of-two step, the offset on its grid).
        const float texels = std::max(c.texels, kMinTexelsPerUv);
        for (int a = 0; a < 2; ++a) {
            const double range = double(c.hi[a]) - double(c.lo[a]);
            int exponent = 0;
            EXPECT_EQ(std::frexp(double(e.step[a]), &exponent), 0.5) << "a power of two";
            EXPECT_LE(double(e.offset[a]), double(c.lo[a]));
            EXPECT_GE(double(e.offset[a]) + 65535.0 * double(e.step[a]), double(c.hi[a]));
            if (range > 0) {
                EXPECT_LT(double(e.step[a]), 2.0 * range / 65535.0 * 1.0001); // at most one bit lost
            }
            const double bound = double(e.step[a]) / 2;
            EXPECT_LE(worst[a], bound) << "axis " << a;
            EXPECT_LE(worst[a] * texels, double(kUvMaxErrorTexels) * 1.001) << "axis " << a;
            std::printf("uv %6.1f..%5.1f at %5.0f texels: axis %d max error %.3g uv = %.4f texel (bound %.4f)\n",
                        c.lo[a], c.hi[a], texels, a, worst[a], worst[a] * texels, bound * texels);
        }
    }
    // UVs on a grid the step divides (texel corners of a 1024 texture here: step 2^-15 for a range of 1.5) come back
    // exactly, whatever the offset.
    {
        Mesh grid;
        for (int i = 0; i < 4000; ++i)
            grid.uvs.emplace_back(float(int(rng() % 1536u)) / 1024.0f - 5.0f, float(i % 7) * 0.125f);
        grid.uvs.emplace_back(-5.0f, 0.0f);
        grid.uvs.emplace_back(-3.5f, 0.75f);
        grid.positions.assign(grid.uvs.size(), glm::vec3(0.0f));
        const UvEncoding e = chooseUvEncoding(grid, VertexFormat::Packed, 1024.0f);
        ASSERT_EQ(e.format, UvFormat::Unorm16);
        EXPECT_EQ(e.step.x, std::ldexp(1.0f, -15));
        std::vector<uint32_t> w;
        appendUvs(grid, e, w);
        for (size_t i = 0; i < grid.uvs.size(); ++i) ASSERT_EQ(decodeUv(e, &w[i]), grid.uvs[i]) << i;
    }
    // Non-finite UVs stay float (as they are).
    Mesh bad;
    bad.uvs = {{0.0f, 0.0f}, {NAN, 1.0f}};
    bad.positions.assign(2, glm::vec3(0.0f));
    EXPECT_EQ(chooseUvEncoding(bad, VertexFormat::Packed, 64.0f).format, UvFormat::Float2);
}

TEST(VertexFormat, TexelsPerUvAreTheLargestTextureEachMeshIsSampledWith) {
    Scene s;
    s.meshes.resize(4);
    for (Mesh& m : s.meshes) m.positions = {{0, 0, 0}};
    s.meshes[0].uvs = {{0, 0}};
    s.meshes[1].uvs = {{0, 0}};
    s.meshes[3].uvs = {{0, 0}}; // mesh 2 has no UVs: it samples nothing
    s.textures.resize(2);
    s.textures[0].width = 64, s.textures[0].height = 512;
    s.textures[1].width = 1024, s.textures[1].height = 256;
    s.materials.resize(3);
    s.materials[0].baseColorTexture = 0;
    s.materials[1].baseColorTexture = 1;
    s.materials[2].baseColorTexture = -1;
    auto object = [&](uint32_t mesh, uint32_t material) {
        Object o;
        o.mesh = mesh;
        o.material = material;
        s.objects.push_back(o);
    };
    object(0, 0);
    object(0, 1); // the same mesh with a larger texture
    object(1, 0);
    object(2, 1);
    object(3, 2);
    EXPECT_EQ(meshTexelsPerUv(s), (std::vector<float>{1024.0f, 512.0f, 0.0f, 0.0f}));
}
