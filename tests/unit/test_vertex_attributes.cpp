// COLOR_0, TEXCOORD_1 and occlusion textures without GL: the colour stream's format choice and its exact decode,
// TEXCOORD_1 as a second UV stream, the importer on tests/corpus/vertex_attributes.gltf, and the package carrying
// all three bit for bit (old packages keep their bytes: none of the new keys or sections appear without them).
#include "breach/assets/gltf_import.h"
#include "breach/package/package.h"
#include "breach/vertex/color_stream.h"
#include "breach/vertex/vertex_format.h"

#include <gtest/gtest.h>

#include <cstring>

using namespace breach;

namespace {

const std::string kAttributesCorpus = BREACH_SOURCE_DIR "/tests/corpus/";

uint32_t colorBitsOf(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

Mesh coloredMesh(std::vector<glm::vec4> colors) {
    Mesh m;
    m.name = "colored";
    for (size_t i = 0; i < colors.size(); ++i) {
        m.positions.push_back(glm::vec3(float(i), float(i % 2), 0.0f));
        m.normals.push_back(glm::vec3(0, 0, 1));
        m.uvs.push_back(glm::vec2(float(i) / 4, 0.5f));
        m.uvs1.push_back(glm::vec2(0.25f * float(i), 1.0f - 0.125f * float(i)));
    }
    m.colors = std::move(colors);
    for (uint32_t i = 0; i + 2 < m.positions.size(); ++i) m.indices.insert(m.indices.end(), {i, i + 1, i + 2});
    computeBounds(m);
    return m;
}

glm::vec4 decodeVertex(ColorFormat f, const std::vector<uint32_t>& words, size_t i) {
    return decodeColor(f, words.data() + i * colorWordsPerVertex(f));
}

// A scene of one coloured, two-set mesh whose material samples base colour on set 0 and occlusion on set 1.
Scene attributeScene() {
    Scene s;
    Texture t;
    t.name = "ao";
    t.width = t.height = 2;
    t.rgba8 = std::vector<uint8_t>(16, 200);
    t.srgb = false;
    s.textures.push_back(t);
    Material m;
    m.name = "ao";
    m.occlusionTexture = 0;
    m.occlusionStrength = 0.25f;
    m.texCoords[size_t(TextureSlot::Occlusion)] = 1;
    m.uvTransforms[size_t(TextureSlot::Occlusion)].offset = glm::vec2(0.5f, 0.0f);
    s.materials.push_back(m);
    Mesh mesh = coloredMesh({{1, 0, 0, 1}, {0.5f, 0.25f, 0.125f, 1}, {0.3f, 0.6f, 0.9f, 0.2f}, {1, 1, 1, 1}});
    mesh.material = 0;
    s.meshes.push_back(mesh);
    Object o;
    o.name = "o";
    s.objects.push_back(o);
    return s;
}

} // namespace

TEST(ColorStream, EveryUnorm8CodeDecodesToTheImportersFloat) {
    // The importer's normalized UNSIGNED_BYTE is float(q / 255.0); the stream stores q and decodes float(q) / 255.
    std::vector<glm::vec4> colors;
    for (int q = 0; q < 256; q += 4)
        colors.push_back(glm::vec4(float(q / 255.0), float((q + 1) / 255.0), float((q + 2) / 255.0), float((q + 3) / 255.0)));
    const Mesh m = coloredMesh(colors);
    for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
        ASSERT_EQ(chooseColorFormat(m, f), ColorFormat::Unorm8);
        std::vector<uint32_t> words;
        appendColors(m, ColorFormat::Unorm8, words);
        ASSERT_EQ(words.size(), m.positions.size());
        for (size_t i = 0; i < colors.size(); ++i)
            for (int k = 0; k < 4; ++k) EXPECT_EQ(colorBitsOf(decodeVertex(ColorFormat::Unorm8, words, i)[k]), colorBitsOf(colors[i][k]));
    }
}

TEST(ColorStream, FormatFollowsTheValuesAndTheVertexFormat) {
    const Mesh unit = coloredMesh({{0.1f, 0.2f, 0.3f, 1}, {0.7f, 0.8f, 0.9f, 0.5f}, {0, 1, 0.33f, 1}});
    EXPECT_EQ(chooseColorFormat(unit, VertexFormat::Packed), ColorFormat::Unorm16);
    EXPECT_EQ(chooseColorFormat(unit, VertexFormat::Float32), ColorFormat::Float4); // float32 quantizes nothing
    std::vector<uint32_t> words;
    appendColors(unit, ColorFormat::Unorm16, words);
    ASSERT_EQ(words.size(), 2 * unit.positions.size());
    for (size_t i = 0; i < unit.colors.size(); ++i)
        for (int k = 0; k < 4; ++k)
            EXPECT_LE(std::fabs(double(decodeVertex(ColorFormat::Unorm16, words, i)[k]) - double(unit.colors[i][k])),
                      0.5 / 65535.0 + 1e-7);
    // Out of [0, 1] (HDR vertex colours): exact floats in both formats.
    const Mesh bright = coloredMesh({{2, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}});
    EXPECT_EQ(chooseColorFormat(bright, VertexFormat::Packed), ColorFormat::Float4);
    words.clear();
    appendColors(bright, ColorFormat::Float4, words);
    EXPECT_EQ(decodeVertex(ColorFormat::Float4, words, 0), glm::vec4(2, 0, 0, 1));
    // No colours: no stream, and the decode is white.
    Mesh none = unit;
    none.colors.clear();
    EXPECT_EQ(chooseColorFormat(none, VertexFormat::Packed), ColorFormat::None);
    EXPECT_EQ(decodeColor(ColorFormat::None, nullptr), glm::vec4(1));
}

TEST(ColorStream, PoolWordsOfEveryStreamCheckAgainstTheFloats) {
    Scene s = attributeScene();
    for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
        encodePoolVertices(s, f);
        const Mesh& m = s.meshes[0];
        ASSERT_TRUE(m.poolVertices);
        EXPECT_EQ(checkPoolVertices(m), "");
        EXPECT_NE(m.poolVertices->uv1.format, UvFormat::None); // the occlusion slot samples set 1
        EXPECT_EQ(m.poolVertices->uv1Words.size(), m.positions.size() * m.poolVertices->uv1.wordsPerVertex() * 4);
        EXPECT_EQ(m.poolVertices->color, f == VertexFormat::Packed ? ColorFormat::Unorm16 : ColorFormat::Float4);
        Mesh damaged = m;
        std::vector<uint8_t> w(m.poolVertices->colorWords.data(), m.poolVertices->colorWords.data() + m.poolVertices->colorWords.size());
        w[w.size() - 1] ^= 0x40; // vertex 3's alpha
        damaged.poolVertices->colorWords = Bytes(std::move(w));
        EXPECT_EQ(checkPoolVertices(damaged), "color words: vertex 3's colour is not the mesh's");
        damaged = m;
        damaged.colors.clear();
        EXPECT_EQ(checkPoolVertices(damaged), "color format: a colour stream for a mesh without colours");
    }
    // Without a material on set 1 the pool stores no TEXCOORD_1 stream, and its bytes count nothing for it.
    Scene unused = attributeScene();
    unused.materials[0].texCoords = {};
    EXPECT_EQ(chooseUv1Encoding(unused.meshes[0], VertexFormat::Packed, meshTexelsPerUv1(unused)[0]).format,
              UvFormat::Unorm16); // the rule itself does not know; VertexLayout::forScene follows Mesh::uvs1
    EXPECT_EQ(meshTexelsPerUv1(unused)[0], 0.0f);
}

TEST(VertexAttributes, ImporterReadsColor0Texcoord1AndOcclusion) {
    Scene s;
    const ImportResult r = importGltf(kAttributesCorpus + "vertex_attributes.gltf", s);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_TRUE(r.warnings.empty());
    ASSERT_EQ(s.meshes.size(), 1u);
    const Mesh& m = s.meshes[0];
    ASSERT_EQ(m.colors.size(), 3u);
    EXPECT_EQ(m.colors[0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(m.colors[1], glm::vec4(0, float(128 / 255.0), 0, 1));
    EXPECT_EQ(m.colors[2], glm::vec4(0, 0, float(51 / 255.0), float(128 / 255.0)));
    ASSERT_EQ(m.uvs1.size(), 3u);
    EXPECT_EQ(m.uvs1[1], glm::vec2(0.75f, 0.25f));
    EXPECT_EQ(chooseColorFormat(m, VertexFormat::Float32), ColorFormat::Unorm8); // 4 bytes a vertex, exact
    const Material& mat = s.materials[0];
    EXPECT_EQ(mat.occlusionStrength, 0.5f);
    ASSERT_GE(mat.occlusionTexture, 0);
    EXPECT_FALSE(s.textures[size_t(mat.occlusionTexture)].srgb);
    EXPECT_EQ(mat.texCoords[size_t(TextureSlot::Occlusion)], 1);
    EXPECT_EQ(mat.texCoords[size_t(TextureSlot::BaseColor)], 0);
    EXPECT_TRUE(mat.samples(TextureSlot::Occlusion, m));
}

TEST(VertexAttributes, PackageCarriesTheStreamsBitForBit) {
    Scene s = attributeScene();
    for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
        SCOPED_TRACE(vertexFormatName(f));
        encodePoolVertices(s, f);
        std::vector<uint8_t> bytes, again;
        std::string why;
        ASSERT_TRUE(encodePackage(s, bytes, why)) << why;
        Scene back;
        ASSERT_TRUE(loadPackageFromMemory(bytes.data(), bytes.size(), "x.breach", back, why)) << why;
        const Mesh &a = s.meshes[0], &b = back.meshes[0];
        ASSERT_EQ(b.colors.size(), a.colors.size());
        ASSERT_EQ(b.uvs1.size(), a.uvs1.size());
        EXPECT_EQ(std::memcmp(b.colors.data(), a.colors.data(), a.colors.size() * sizeof(glm::vec4)), 0);
        EXPECT_EQ(std::memcmp(b.uvs1.data(), a.uvs1.data(), a.uvs1.size() * sizeof(glm::vec2)), 0);
        ASSERT_TRUE(b.poolVertices);
        EXPECT_EQ(b.poolVertices->color, a.poolVertices->color);
        EXPECT_EQ(b.poolVertices->colorWords, a.poolVertices->colorWords);
        EXPECT_EQ(b.poolVertices->uv1.format, a.poolVertices->uv1.format);
        EXPECT_EQ(b.poolVertices->uv1Words, a.poolVertices->uv1Words);
        const Material &ma = s.materials[0], &mb = back.materials[0];
        EXPECT_EQ(mb.occlusionTexture, ma.occlusionTexture);
        EXPECT_EQ(mb.occlusionStrength, ma.occlusionStrength);
        EXPECT_EQ(mb.texCoords, ma.texCoords);
        EXPECT_TRUE(mb.uvTransforms[size_t(TextureSlot::Occlusion)] == ma.uvTransforms[size_t(TextureSlot::Occlusion)]);
        back.source = s.source; // the loaded Scene's source is the package's name
        ASSERT_TRUE(encodePackage(back, again, why)) << why;
        EXPECT_EQ(again, bytes) << "a package read back writes the same bytes";
    }
    // A scene without the features writes none of their keys or sections (old packages' bytes, old readers' keys).
    Scene plain = attributeScene();
    plain.meshes[0].colors.clear();
    plain.meshes[0].uvs1.clear();
    plain.materials[0] = Material{};
    std::vector<uint8_t> bytes;
    std::string why;
    ASSERT_TRUE(encodePackage(plain, bytes, why)) << why;
    const std::string text(bytes.begin(), bytes.end());
    for (const char* absent : {"uvs1", "colors", "occlusion", "tex_coords", "UV12", "COL4", "uv1_", "color_format", "color_words"})
        EXPECT_EQ(text.find(absent), std::string::npos) << absent;
}

TEST(VertexAttributes, DamagedPackagesAreRefusedNamingTheKey) {
    Scene s = attributeScene();
    encodePoolVertices(s, VertexFormat::Packed);
    std::vector<uint8_t> bytes;
    std::string why;
    ASSERT_TRUE(encodePackage(s, bytes, why)) << why;
    // The JSON section is first; rewrite a key in place (same length) and repair the section's CRC.
    auto damaged = [&](const std::string& from, const std::string& to) {
        std::vector<uint8_t> b = bytes;
        const std::string text(b.begin(), b.end());
        const size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at == std::string::npos) return std::string();
        std::memcpy(b.data() + at, to.data(), to.size());
        uint64_t offset = 0, size = 0;
        std::memcpy(&offset, b.data() + 24 + 8, 8);
        std::memcpy(&size, b.data() + 24 + 16, 8);
        const uint32_t crc = package::crc32(b.data() + offset, size_t(size));
        std::memcpy(b.data() + 24 + 24, &crc, 4);
        Scene out;
        std::string reason;
        EXPECT_FALSE(loadPackageFromMemory(b.data(), b.size(), "x.breach", out, reason));
        return reason;
    };
    EXPECT_EQ(damaged("\"color_format\":\"unorm16\"", "\"color_format\":\"unorm17\""),
              "x.breach: meshes[0].pool.color_format: 'unorm17' is not unorm8, unorm16 or float4");
    EXPECT_EQ(damaged("\"tex_coords\":[0,0,0,0,1]", "\"tex_coords\":[0,0,0,0,2]"), "x.breach: materials[0].tex_coords[4]: expected 0 or 1");
    EXPECT_EQ(damaged("\"occlusion_strength\":0.25", "\"occlusion_strength\":1.25"),
              "x.breach: materials[0].occlusion_strength: must be in 0..1");
}
