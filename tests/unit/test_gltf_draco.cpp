// KHR_draco_mesh_compression (src/breach/assets/gltf_draco.cpp): a mesh encoded here by draco's own encoder comes
// back from the importer within draco's quantization step; the hand-written corpus triangle comes back exactly;
// the decode budget is checked before draco runs; Debian's 2CylinderEngine decodes to the same meshes as its
// uncompressed GLB. Without draco compiled in (the Windows cross-build), the refusal is what is tested.
#include "breach/assets/gltf_import.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#if BREACH_HAVE_DRACO
#include <draco/compression/encode.h>
#include <draco/mesh/triangle_soup_mesh_builder.h>
#endif

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>

namespace {

const std::string kDracoCorpus = BREACH_SOURCE_DIR "/tests/corpus/";
const std::string kDracoAssimp = "/usr/share/assimp/models/glTF2/";

TEST(GltfDraco, CorpusTriangleDecodesExactlyOrIsRefused) {
    const std::string path = kDracoCorpus + "draco_triangle.gltf";
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(path, scene);
    if (!BREACH_HAVE_DRACO) {
        EXPECT_EQ(r.error, path + ": extensionsRequired[0]: extension KHR_draco_mesh_compression is not supported");
        return;
    }
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(scene.meshes.size(), 1u);
    const breach::Mesh& m = scene.meshes[0];
    // Raw (unquantized) float values in the stream: the importer must hand them over bit for bit.
    const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    EXPECT_EQ(m.positions, positions);
    EXPECT_EQ(m.normals, std::vector<glm::vec3>(3, glm::vec3(0, 0, 1)));
    EXPECT_EQ(m.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_TRUE(r.warnings.empty()) << r.warnings[0];
}

#if BREACH_HAVE_DRACO

// A GLB around a JSON document and its BIN chunk, as any exporter writes it.
std::vector<uint8_t> dracoGlb(const nlohmann::json& doc, std::vector<uint8_t> bin) {
    std::string text = doc.dump();
    text.append((4 - text.size() % 4) % 4, ' ');
    bin.resize((bin.size() + 3) / 4 * 4, 0);
    std::vector<uint8_t> out;
    auto u32 = [&](uint32_t v) {
        for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
    };
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + bin.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534Au);
    out.insert(out.end(), text.begin(), text.end());
    u32(uint32_t(bin.size()));
    u32(0x004E4942u);
    out.insert(out.end(), bin.begin(), bin.end());
    return out;
}

// A height field of n x n quads: position, analytic normal and uv per grid vertex, two triangles a quad.
struct DracoGrid {
    uint32_t n = 8;
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
    std::vector<std::array<uint32_t, 3>> triangles;
    DracoGrid() {
        for (uint32_t j = 0; j <= n; ++j) {
            for (uint32_t i = 0; i <= n; ++i) {
                const float x = float(i) / float(n), y = float(j) / float(n);
                positions.emplace_back(x, y, 0.3f * std::sin(3 * x) * std::cos(2 * y));
                const float dx = 0.9f * std::cos(3 * x) * std::cos(2 * y), dy = -0.6f * std::sin(3 * x) * std::sin(2 * y);
                normals.push_back(glm::normalize(glm::vec3(-dx, -dy, 1)));
                uvs.emplace_back(x, y);
            }
        }
        for (uint32_t j = 0; j < n; ++j) {
            for (uint32_t i = 0; i < n; ++i) {
                const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
                triangles.push_back({a, b, d});
                triangles.push_back({a, d, c});
            }
        }
    }
};

const int kPositionBits = 14, kNormalBits = 10, kUvBits = 12;

// The grid encoded by draco (edgebreaker, quantized) and wrapped in a GLB whose accessors describe the decoded data.
std::vector<uint8_t> dracoGrid(const DracoGrid& g, uint32_t& points, uint32_t& faces) {
    draco::TriangleSoupMeshBuilder builder;
    builder.Start(int(g.triangles.size()));
    const int pos = builder.AddAttribute(draco::GeometryAttribute::POSITION, 3, draco::DT_FLOAT32);
    const int nor = builder.AddAttribute(draco::GeometryAttribute::NORMAL, 3, draco::DT_FLOAT32);
    const int tex = builder.AddAttribute(draco::GeometryAttribute::TEX_COORD, 2, draco::DT_FLOAT32);
    for (size_t f = 0; f < g.triangles.size(); ++f) {
        const auto& t = g.triangles[f];
        const draco::FaceIndex face{uint32_t(f)};
        builder.SetAttributeValuesForFace(pos, face, &g.positions[t[0]], &g.positions[t[1]], &g.positions[t[2]]);
        builder.SetAttributeValuesForFace(nor, face, &g.normals[t[0]], &g.normals[t[1]], &g.normals[t[2]]);
        builder.SetAttributeValuesForFace(tex, face, &g.uvs[t[0]], &g.uvs[t[1]], &g.uvs[t[2]]);
    }
    std::unique_ptr<draco::Mesh> mesh = builder.Finalize();
    draco::Encoder encoder;
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, kPositionBits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, kNormalBits);
    encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, kUvBits);
    draco::EncoderBuffer buffer;
    const draco::Status status = encoder.EncodeMeshToBuffer(*mesh, &buffer);
    EXPECT_TRUE(status.ok()) << status.error_msg_string();
    points = mesh->num_points();
    faces = mesh->num_faces();
    nlohmann::json ext = {{"bufferView", 0},
                          {"attributes", {{"POSITION", mesh->attribute(pos)->unique_id()},
                                          {"NORMAL", mesh->attribute(nor)->unique_id()},
                                          {"TEXCOORD_0", mesh->attribute(tex)->unique_id()}}}};
    nlohmann::json doc = {
        {"asset", {{"version", "2.0"}}},
        {"extensionsUsed", {"KHR_draco_mesh_compression"}},
        {"extensionsRequired", {"KHR_draco_mesh_compression"}},
        {"scene", 0}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3},
                                      {"extensions", {{"KHR_draco_mesh_compression", ext}}}}}}}}},
        {"accessors", {{{"componentType", 5126}, {"count", points}, {"type", "VEC3"}},
                       {{"componentType", 5126}, {"count", points}, {"type", "VEC3"}},
                       {{"componentType", 5126}, {"count", points}, {"type", "VEC2"}},
                       {{"componentType", 5125}, {"count", faces * 3}, {"type", "SCALAR"}}}},
        {"bufferViews", {{{"buffer", 0}, {"byteLength", buffer.size()}}}},
        {"buffers", {{{"byteLength", (buffer.size() + 3) / 4 * 4}}}},
    };
    return dracoGlb(doc, std::vector<uint8_t>(buffer.data(), buffer.data() + buffer.size()));
}

// draco quantizes each component to the nearest of 2^bits - 1 steps over the attribute's largest extent, and
// dequantizes in float (hence the 1e-6 on top).
float dracoQuantizationError(int bits, float range, int components) {
    return 0.5f * range / float((1 << bits) - 1) * std::sqrt(float(components)) + 1e-6f;
}

TEST(GltfDraco, EncodedGridDecodesWithinQuantization) {
    const DracoGrid g;
    uint32_t points = 0, faces = 0;
    const std::vector<uint8_t> glb = dracoGrid(g, points, faces);
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltfFromMemory(glb.data(), glb.size(), "grid.glb", "", true, scene);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(scene.meshes.size(), 1u);
    const breach::Mesh& m = scene.meshes[0];
    ASSERT_EQ(m.positions.size(), points);
    ASSERT_EQ(m.triangleCount(), g.triangles.size());
    // Position range: x and y span 1, z less. UVs span 1. Normals: two octahedral coordinates of 10 bits over
    // [-1, 1] (range 2); decoding normalizes a vector at least 1/sqrt(3) long from a map of slope up to sqrt(2),
    // so a step on the sphere is up to sqrt(6) = 2.45 times one in the square: 3 leaves a margin.
    const float positionError = dracoQuantizationError(kPositionBits, 1.0f, 3);
    const float normalError = 3 * dracoQuantizationError(kNormalBits, 2.0f, 2);
    const float uvError = dracoQuantizationError(kUvBits, 1.0f, 2);
    std::vector<uint32_t> original(points);
    for (uint32_t v = 0; v < points; ++v) { // each decoded vertex is a grid vertex moved by at most one half step
        uint32_t nearest = 0;
        for (uint32_t o = 1; o < g.positions.size(); ++o)
            if (glm::distance(m.positions[v], g.positions[o]) < glm::distance(m.positions[v], g.positions[nearest])) nearest = o;
        original[v] = nearest;
        EXPECT_LE(glm::distance(m.positions[v], g.positions[nearest]), positionError) << "vertex " << v;
        EXPECT_LE(glm::distance(m.normals[v], g.normals[nearest]), normalError) << "vertex " << v;
        EXPECT_LE(glm::distance(m.uvs[v], g.uvs[nearest]), uvError) << "vertex " << v;
    }
    // The same triangles with the same winding (rotations of a triangle are the same triangle).
    auto canonical = [](std::array<uint32_t, 3> t) {
        while (t[0] > t[1] || t[0] > t[2]) t = {t[1], t[2], t[0]};
        return t;
    };
    std::set<std::array<uint32_t, 3>> expected, decoded;
    for (const auto& t : g.triangles) expected.insert(canonical(t));
    for (size_t i = 0; i < m.indices.size(); i += 3)
        decoded.insert(canonical({original[m.indices[i]], original[m.indices[i + 1]], original[m.indices[i + 2]]}));
    EXPECT_EQ(decoded, expected);
}

TEST(GltfDraco, DecodedSizeIsCheckedAgainstTheBudgetBeforeDecoding) {
    const DracoGrid g;
    uint32_t points = 0, faces = 0;
    const std::vector<uint8_t> glb = dracoGrid(g, points, faces);
    breach::ImportLimits limits;
    limits.maxDecodedGeometryBytes = 1000;
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltfFromMemory(glb.data(), glb.size(), "grid.glb", "", true, scene, limits);
    const uint64_t bytes = uint64_t(points) * (12 + 12 + 8) + uint64_t(faces) * 3 * 4;
    EXPECT_EQ(r.error, "grid.glb: meshes[0].primitives[0].extensions.KHR_draco_mesh_compression: decoded geometry would take " +
                           std::to_string(bytes) + " bytes, over the limit of 1000");
    EXPECT_TRUE(scene.meshes.empty());
}

TEST(GltfDraco, CylinderEngineMatchesItsUncompressedGlb) {
    const std::string draco = kDracoAssimp + "draco/2CylinderEngine.gltf";
    const std::string plain = kDracoAssimp + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    if (!std::filesystem::exists(draco) || !std::filesystem::exists(plain))
        GTEST_SKIP() << "assimp-testmodels' 2CylinderEngine is not installed (scripts/setup installs it)";
    breach::Scene a, b;
    const breach::ImportResult ra = breach::importGltf(draco, a), rb = breach::importGltf(plain, b);
    ASSERT_TRUE(ra.ok) << ra.error;
    ASSERT_TRUE(rb.ok) << rb.error;
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    EXPECT_EQ(a.objects.size(), b.objects.size());
    // The file's encoder dropped the degenerate triangles: of the GLB's 75 730, 10 413 repeat an index and 6 more
    // a position. Counted on the GLB's side the same way, mesh by mesh, the rest are all there.
    for (size_t i = 0; i < b.meshes.size(); ++i) {
        const breach::Mesh& m = b.meshes[i];
        auto same = [&](uint32_t x, uint32_t y) { return m.positions[x] == m.positions[y]; };
        uint32_t proper = 0;
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            const uint32_t* c = &m.indices[t];
            proper += !same(c[0], c[1]) && !same(c[1], c[2]) && !same(c[0], c[2]);
        }
        EXPECT_EQ(a.meshes[i].triangleCount(), proper) << m.name;
    }
    // Same extent to within the model's quantization (its streams use 14 bits over ~110 units: 0.004 a step;
    // test_compressed_render reads the bits from the streams to bound the rendered image).
    glm::dvec3 amin, amax, bmin, bmax;
    a.worldBounds(amin, amax);
    b.worldBounds(bmin, bmax);
    EXPECT_LT(glm::length(amin - bmin), 0.05) << "draco min vs plain min";
    EXPECT_LT(glm::length(amax - bmax), 0.05) << "draco max vs plain max";
}

#endif

} // namespace
