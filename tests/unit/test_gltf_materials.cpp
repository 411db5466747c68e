// Metallic-roughness materials and KHR_lights_punctual as the importer fills breach::Material / breach::Light: the glTF
// 2.0 defaults, every texture slot with its encoding (colour sRGB, data linear; one image used both ways becomes two
// textures), TEXCOORD_0 only, the texture memory budget; on crafted files (tests/corpus) and on assimp-testmodels,
// where the expected values are read from the file's own JSON. Also the synthetic scenes' dielectric materials.
#include "breach/assets/gltf_import.h"
#include "breach/assets/synthetic.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <sys/stat.h>

namespace {

const std::string kMaterialsCorpus = BREACH_SOURCE_DIR "/tests/corpus/";
const std::string kMaterialsModels = "/usr/share/assimp/models/glTF2/";

bool modelExists(const std::string& path) {
    struct stat st {};
    return stat(path.c_str(), &st) == 0;
}

#define REQUIRE_MODEL_FILE(path) \
    if (!modelExists(path)) GTEST_SKIP() << (path) << " is absent (apt-get install assimp-testmodels)"

const std::string kTexcoordWarning = "only TEXCOORD_0 and TEXCOORD_1 are supported; texture ignored";

TEST(GltfMaterials, EverySlotWithItsEncodingAndOneImageUsedAsColourAndData) {
    const std::string path = kMaterialsCorpus + "pbr_textures.glb";
    breach::Scene s;
    const breach::ImportResult r = breach::importGltf(path, s);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(s.materials.size(), 3u);

    const breach::Material& m = s.materials[0];
    EXPECT_EQ(m.name, "every-slot");
    EXPECT_EQ(m.baseColor, glm::vec4(1, 0.5f, 0.25f, 1));
    EXPECT_EQ(m.metallic, 0.25f);
    EXPECT_EQ(m.roughness, 0.75f);
    EXPECT_EQ(m.normalScale, 0.5f);
    EXPECT_EQ(m.emissive, glm::vec3(1, 0.5f, 0)); // the factor; the strength is its own field
    EXPECT_EQ(m.emissiveStrength, 4.0f);
    ASSERT_GE(m.baseColorTexture, 0);
    ASSERT_GE(m.metallicRoughnessTexture, 0);
    ASSERT_GE(m.normalTexture, 0);
    ASSERT_GE(m.emissiveTexture, 0);
    // glTF texture 0 is base colour and metallic-roughness: two textures, same pixels and sampler, sRGB differs.
    const breach::Texture& colour = s.textures[size_t(m.baseColorTexture)];
    const breach::Texture& data = s.textures[size_t(m.metallicRoughnessTexture)];
    EXPECT_NE(m.baseColorTexture, m.metallicRoughnessTexture);
    EXPECT_TRUE(colour.srgb);
    EXPECT_FALSE(data.srgb);
    EXPECT_EQ(colour.rgba8, data.rgba8);
    EXPECT_EQ(colour.rgba8, (std::vector<uint8_t>{255, 0, 0, 255, 255, 0, 0, 255, 0, 255, 0, 255, 0, 255, 0, 255}));
    EXPECT_EQ(data.width, 2u);
    EXPECT_EQ(data.magFilter, 9728u);
    EXPECT_EQ(data.wrapS, 33071u);
    const breach::Texture& normal = s.textures[size_t(m.normalTexture)];
    EXPECT_FALSE(normal.srgb);
    EXPECT_EQ(normal.rgba8[0], 128);
    EXPECT_EQ(normal.rgba8[2], 255);
    EXPECT_EQ(normal.magFilter, 9729u); // no sampler: the defaults
    const breach::Texture& emissive = s.textures[size_t(m.emissiveTexture)];
    EXPECT_TRUE(emissive.srgb);
    EXPECT_EQ(emissive.rgba8[0], 255);
    EXPECT_EQ(emissive.rgba8[2], 0);

    // No properties at all: the spec's defaults, fully metallic and fully rough.
    const breach::Material& d = s.materials[1];
    EXPECT_EQ(d.name, "defaults");
    EXPECT_EQ(d.baseColor, glm::vec4(1));
    EXPECT_EQ(d.metallic, 1.0f);
    EXPECT_EQ(d.roughness, 1.0f);
    EXPECT_EQ(d.normalScale, 1.0f);
    EXPECT_EQ(d.emissive, glm::vec3(0));
    EXPECT_EQ(d.emissiveStrength, 1.0f);
    EXPECT_EQ(d.baseColorTexture, -1);
    EXPECT_EQ(d.metallicRoughnessTexture, -1);
    EXPECT_EQ(d.normalTexture, -1);
    EXPECT_EQ(d.emissiveTexture, -1);

    // TEXCOORD_1 keeps the texture on set 1; glTF texture 3 repeats texture 0's (image, sampler) and, used as
    // colour, is the same Scene texture.
    const breach::Material& uv1 = s.materials[2];
    EXPECT_EQ(uv1.metallicRoughnessTexture, m.metallicRoughnessTexture);
    EXPECT_EQ(uv1.normalTexture, m.normalTexture);
    EXPECT_EQ(uv1.texCoords[size_t(breach::TextureSlot::MetalRough)], 1);
    EXPECT_EQ(uv1.texCoords[size_t(breach::TextureSlot::Normal)], 1);
    EXPECT_EQ(uv1.texCoords[size_t(breach::TextureSlot::Emissive)], 0);
    EXPECT_EQ(uv1.emissiveTexture, m.baseColorTexture);
    EXPECT_EQ(s.textures.size(), 4u); // image 0 twice (sRGB, linear), images 1 and 2 once
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front();
}

TEST(GltfMaterials, CopiesOfAnImageCountAgainstTheImageBudget) {
    // 3 images of 2x2 decode to 48 bytes; the Scene needs 64 (image 0 twice). A budget of 48 admits the decode and
    // stops the fourth texture: without the check, many samplers on one large image would multiply its memory.
    const std::string path = kMaterialsCorpus + "pbr_textures.glb";
    breach::ImportLimits limits;
    limits.maxTotalImageBytes = 48;
    breach::Scene s;
    const breach::ImportResult r = breach::importGltf(path, s, limits);
    EXPECT_EQ(r.error, path + ": textures[2]: scene textures take 64 bytes, over the limit of 48");
    EXPECT_TRUE(s.textures.empty() && s.materials.empty());
    limits.maxTotalImageBytes = 64;
    EXPECT_TRUE(breach::importGltf(path, s, limits).ok);
}

TEST(GltfMaterials, PunctualLightsCastShadowsWhenDirectionalOnly) {
    breach::Scene s;
    const breach::ImportResult r = breach::importGltf(kMaterialsCorpus + "lights_punctual.gltf", s);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_EQ(s.lights[0].name, "sun");
    EXPECT_EQ(s.lights[0].type, breach::LightType::Directional);
    EXPECT_TRUE(s.lights[0].castShadows);
    EXPECT_EQ(s.lights[0].intensity, 3.0f);
    EXPECT_EQ(s.lights[1].type, breach::LightType::Point);
    EXPECT_FALSE(s.lights[1].castShadows);
    EXPECT_EQ(s.lights[1].color, glm::vec3(1, 0.5f, 0.25f));
    EXPECT_EQ(s.lights[1].range, 5.0f);
    EXPECT_EQ(s.lights[1].position, glm::dvec3(0, 3, 0));
    EXPECT_EQ(s.lights[2].name, "lights[2]");
    EXPECT_EQ(s.lights[2].type, breach::LightType::Spot);
    EXPECT_FALSE(s.lights[2].castShadows);
    EXPECT_EQ(s.lights[2].range, 0.0f); // infinite
    EXPECT_EQ(s.lights[2].innerCone, 0.2f);
    EXPECT_EQ(s.lights[2].outerCone, 0.4f);
    EXPECT_EQ(s.lights[2].direction, glm::vec3(0, 0, -1));
}

// Every material of a real file against its JSON: factors with the spec's defaults, and each texture slot either
// absent, dropped (texCoord > 1) or a Scene texture of the right encoding holding the image's pixels on the set the
// reference names. Returns the
// Scene so that callers can check what is particular to the file.
breach::Scene checkAgainstJson(const std::string& path, breach::ImportResult& r) {
    breach::Scene s;
    r = breach::importGltf(path, s);
    EXPECT_TRUE(r.ok) << r.error;
    std::ifstream in(path);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& materials = j.at("materials");
    const auto& textures = j.at("textures");
    EXPECT_EQ(s.materials.size(), materials.size());
    // (image, sampler, srgb) -> Scene texture: one per triple, whichever glTF texture or material names it.
    std::map<std::tuple<int, int, bool>, int> seen;
    for (size_t i = 0; i < materials.size() && i < s.materials.size(); ++i) {
        SCOPED_TRACE("materials[" + std::to_string(i) + "]");
        const auto& jm = materials[i];
        const auto pbr = jm.value("pbrMetallicRoughness", nlohmann::json::object());
        const breach::Material& m = s.materials[i];
        EXPECT_EQ(m.metallic, pbr.value("metallicFactor", 1.0f));
        EXPECT_EQ(m.roughness, pbr.value("roughnessFactor", 1.0f));
        const auto ef = jm.value("emissiveFactor", std::vector<float>{0, 0, 0});
        EXPECT_EQ(m.emissive, glm::vec3(ef[0], ef[1], ef[2]));
        const auto normal = jm.value("normalTexture", nlohmann::json::object());
        EXPECT_EQ(m.normalScale, normal.value("scale", 1.0f));
        struct Slot {
            const char* name;
            nlohmann::json info;
            int index;
            bool srgb;
        };
        std::vector<Slot> slots = {
            {"baseColorTexture", pbr.value("baseColorTexture", nlohmann::json()), m.baseColorTexture, true},
            {"metallicRoughnessTexture", pbr.value("metallicRoughnessTexture", nlohmann::json()),
             m.metallicRoughnessTexture, false},
            {"normalTexture", jm.value("normalTexture", nlohmann::json()), m.normalTexture, false},
            {"emissiveTexture", jm.value("emissiveTexture", nlohmann::json()), m.emissiveTexture, true},
            {"occlusionTexture", jm.value("occlusionTexture", nlohmann::json()), m.occlusionTexture, false}};
        // KHR_materials_clearcoat's maps (linear), read since the extension is.
        const auto ext = jm.value("extensions", nlohmann::json::object());
        const auto coat = ext.value("KHR_materials_clearcoat", nlohmann::json::object());
        slots.push_back({"clearcoatTexture", coat.value("clearcoatTexture", nlohmann::json()), m.ext.clearcoatTexture, false});
        slots.push_back({"clearcoatRoughnessTexture", coat.value("clearcoatRoughnessTexture", nlohmann::json()),
                         m.ext.clearcoatRoughnessTexture, false});
        slots.push_back({"clearcoatNormalTexture", coat.value("clearcoatNormalTexture", nlohmann::json()),
                         m.ext.clearcoatNormalTexture, false});
        EXPECT_EQ(m.ext.clearcoat, coat.value("clearcoatFactor", 0.0f));
        EXPECT_EQ(m.ext.clearcoatRoughness, coat.value("clearcoatRoughnessFactor", 0.0f));
        for (size_t k = 0; k < slots.size(); ++k) {
            const Slot& slot = slots[k];
            const bool core = k < breach::kTextureSlotCount; // the extensions' maps are read on TEXCOORD_0 only
            SCOPED_TRACE(slot.name);
            if (slot.info.is_null() || slot.info.value("texCoord", 0) > (core ? 1 : 0)) {
                EXPECT_EQ(slot.index, -1);
                continue;
            }
            if (core) EXPECT_EQ(int(m.texCoords[k]), slot.info.value("texCoord", 0));
            if (slot.index < 0 || size_t(slot.index) >= s.textures.size()) {
                ADD_FAILURE() << "texture " << slot.index << " of " << s.textures.size();
                continue;
            }
            const auto& jt = textures.at(slot.info.at("index").get<size_t>());
            const auto key = std::make_tuple(jt.at("source").get<int>(), jt.value("sampler", -1), slot.srgb);
            const auto [it, first] = seen.emplace(key, slot.index);
            EXPECT_EQ(it->second, slot.index) << "one Scene texture per (image, sampler, encoding)";
            EXPECT_EQ(s.textures[size_t(slot.index)].srgb, slot.srgb);
            EXPECT_EQ(s.textures[size_t(slot.index)].rgba8.size(),
                      size_t(s.textures[size_t(slot.index)].width) * s.textures[size_t(slot.index)].height * 4);
        }
    }
    EXPECT_EQ(s.textures.size(), seen.size()) << "no Scene texture that no material slot uses";
    return s;
}

TEST(GltfMaterials, ClearCoatTestAgainstItsJson) {
    // KHR_materials_clearcoat over metallic-roughness materials with roughness, normal and emissive maps.
    const std::string path = kMaterialsModels + "ClearCoat-glTF/ClearCoatTest.gltf";
    REQUIRE_MODEL_FILE(path);
    breach::ImportResult r;
    const breach::Scene s = checkAgainstJson(path, r);
    ASSERT_EQ(s.materials.size(), 19u);
    // Values as the file writes them (float32 through JSON doubles).
    const breach::Material& stripes = s.materials[8]; // "RoughVariations_Coating"
    EXPECT_EQ(stripes.name, "RoughVariations_Coating");
    EXPECT_EQ(stripes.metallic, 0.0f);
    EXPECT_EQ(stripes.roughness, 1.0f); // roughnessFactor absent
    ASSERT_GE(stripes.metallicRoughnessTexture, 0);
    EXPECT_FALSE(s.textures[size_t(stripes.metallicRoughnessTexture)].srgb);
    const breach::Material& label = s.materials[18]; // "LabelMaterial"
    EXPECT_EQ(label.roughness, 0.8999999761581421f);
    EXPECT_EQ(label.emissive, glm::vec3(1));
    ASSERT_GE(label.emissiveTexture, 0);
    EXPECT_TRUE(s.textures[size_t(label.emissiveTexture)].srgb);
    EXPECT_EQ(s.materials[0].roughness, 0.4399999976158142f);
    EXPECT_EQ(s.materials[0].baseColor, glm::vec4(0.5f, 0.019999999552965164f, 0.009999999776482582f, 1));
    // Textures 3, 4, 6, 7 and 8 all show image 3 (RibsNormal.png) without a sampler: one linear Scene texture.
    EXPECT_EQ(s.materials[9].normalTexture, s.materials[10].normalTexture);
    EXPECT_EQ(s.materials[9].normalTexture, s.materials[15].normalTexture);
    EXPECT_NE(s.materials[9].normalTexture, s.materials[14].normalTexture); // image 4, PlasticWrap_normals.jpg
    // Scene textures: image 1 (colour), 2 (data), 3 and 4 (normal maps), 5 (emissive), and the coat's: image 0
    // (PartialCoating.png, its weight), 2 again as the roughness map (the same linear texture), 3 as a normal map.
    EXPECT_EQ(s.textures.size(), 6u);
    EXPECT_EQ(s.materials[1].ext.clearcoat, 1.0f); // "Simple_Coated"
    EXPECT_EQ(s.materials[1].ext.clearcoatRoughness, 0.03f);
    EXPECT_FALSE(s.materials[0].ext.hasClearcoat());
    EXPECT_TRUE(r.warnings.empty()) << r.warnings.front(); // the extension is read, not warned about
}

TEST(GltfMaterials, BoxTexcoordsKeepsItsSecondUvSetTexture) {
    // The same glTF texture as base colour on TEXCOORD_0 and as metallic-roughness on TEXCOORD_1.
    const std::string path = kMaterialsModels + "BoxTexcoords-glTF/boxTexcoords.gltf";
    REQUIRE_MODEL_FILE(path);
    breach::ImportResult r;
    const breach::Scene s = checkAgainstJson(path, r);
    ASSERT_EQ(s.materials.size(), 1u);
    EXPECT_EQ(s.materials[0].metallic, 0.0f);
    EXPECT_EQ(s.materials[0].roughness, 1.0f);
    EXPECT_EQ(s.materials[0].baseColorTexture, 0);
    ASSERT_GE(s.materials[0].metallicRoughnessTexture, 0);
    EXPECT_FALSE(s.textures[size_t(s.materials[0].metallicRoughnessTexture)].srgb);
    EXPECT_EQ(s.materials[0].texCoords[size_t(breach::TextureSlot::MetalRough)], 1);
    EXPECT_TRUE(s.materials[0].doubleSided);
    EXPECT_EQ(s.textures.size(), 2u); // the image as sRGB colour and as linear data
    for (const breach::Mesh& m : s.meshes) EXPECT_TRUE(m.hasUvs1()); // its material samples set 1
    for (const std::string& w : r.warnings) EXPECT_EQ(w.find(kTexcoordWarning), std::string::npos) << w;
}

TEST(GltfMaterials, TextureTransformTestCarriesTheTransformsOfItsJson) {
    const std::string path = kMaterialsModels + "textureTransform/TextureTransformTest.gltf";
    REQUIRE_MODEL_FILE(path);
    breach::Scene s;
    const breach::ImportResult r = breach::importGltf(path, s);
    ASSERT_TRUE(r.ok) << r.error;
    auto byName = [&](const std::string& name) -> const breach::Material* {
        for (const breach::Material& m : s.materials)
            if (m.name == name) return &m;
        return nullptr;
    };
    // Its JSON: "Offset U" offset [0.5, 0], "Rotation" rotation 0.392699..., "Scale" scale [1.5, 1.5], all on the
    // base colour texture; "Correct" has none.
    const breach::Material *offsetU = byName("Offset U"), *rotation = byName("Rotation"), *scale = byName("Scale"),
                           *plain = byName("Correct");
    ASSERT_TRUE(offsetU && rotation && scale && plain);
    const size_t base = size_t(breach::TextureSlot::BaseColor);
    EXPECT_EQ(offsetU->uvTransforms[base].offset, glm::vec2(0.5f, 0.0f));
    EXPECT_EQ(rotation->uvTransforms[base].rotation, float(0.39269908169872415));
    EXPECT_EQ(scale->uvTransforms[base].scale, glm::vec2(1.5f, 1.5f));
    EXPECT_TRUE(offsetU->hasUvTransform());
    EXPECT_FALSE(plain->hasUvTransform());
    for (const std::string& w : r.warnings) EXPECT_EQ(w.find("KHR_texture_transform"), std::string::npos) << w;
}

TEST(GltfMaterials, TextureTransformMatrixIsTheExtensionsProduct) {
    // T * R * S of the extension's README, in double, against rows() (rounded once to float).
    breach::UvTransform t;
    t.offset = glm::vec2(0.25f, -3.0f);
    t.rotation = 1.1f;
    t.scale = glm::vec2(-2.0f, 0.5f);
    const double c = std::cos(double(t.rotation)), s = std::sin(double(t.rotation));
    const double T[3][3] = {{1, 0, 0.25}, {0, 1, -3.0}, {0, 0, 1}}, R[3][3] = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}},
                 S[3][3] = {{-2.0, 0, 0}, {0, 0.5, 0}, {0, 0, 1}};
    double TR[3][3] = {}, M[3][3] = {};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) TR[i][j] += T[i][k] * R[k][j];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) M[i][j] += TR[i][k] * S[k][j];
    const std::array<glm::vec3, 2> rows = t.rows();
    for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 3; ++j) EXPECT_EQ(rows[size_t(i)][j], float(M[i][j])) << i << "," << j;
    EXPECT_TRUE(breach::UvTransform{}.identity());
    EXPECT_FALSE(t.identity());
}

TEST(GltfMaterials, SyntheticMaterialsAreDielectricsWithARoughnessSpread) {
    breach::SyntheticParams p;
    p.objects = 50;
    p.meshes = 5;
    p.lights = 2;
    const breach::Scene s = breach::makeSyntheticScene(p);
    ASSERT_EQ(s.materials.size(), 24u);
    float previous = 0.0f;
    for (const breach::Material& m : s.materials) {
        EXPECT_EQ(m.metallic, 0.0f);
        EXPECT_GT(m.roughness, previous);
        previous = m.roughness;
        EXPECT_EQ(m.metallicRoughnessTexture, -1);
    }
    EXPECT_EQ(s.materials.front().roughness, 0.35f);
    EXPECT_FLOAT_EQ(s.materials.back().roughness, 0.9f);
    // The sun casts shadows, the point lights do not.
    ASSERT_EQ(s.lights.size(), 3u);
    EXPECT_TRUE(s.lights[0].castShadows);
    EXPECT_FALSE(s.lights[1].castShadows);
    EXPECT_FALSE(s.lights[2].castShadows);
}

} // namespace
