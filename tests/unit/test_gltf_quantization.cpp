// KHR_mesh_quantization (assets/gltf_quantization.cpp): every stored component converts by the specification's
// formula, the attribute format table is the specification's with and without the extension, and the corpus in
// tests/corpus/quantized (make_quantized_corpus.py) loads or fails with its exact message.
#include "breach/assets/detail/gltf_quantization.h"
#include "breach/assets/gltf_import.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <set>

namespace test_gltf_quantization_cpp { // named, not anonymous: unity builds put several test files in one unit

const std::string kQuantized = BREACH_SOURCE_DIR "/tests/corpus/quantized/";
constexpr int kByte = 5120, kUbyte = 5121, kShort = 5122, kUshort = 5123, kUint = 5125, kFloat = 5126;

template <typename T>
double read(T value, int type, bool normalized) {
    uint8_t bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    return breach::gltf::readStoredComponent(bytes, type, normalized);
}

TEST(GltfQuantization, NormalizedIntegersUseTheSpecificationsFormulas) {
    // KHR_mesh_quantization, "Decoding Quantized Data": f = max(c / 127.0, -1.0), c / 255.0, max(c / 32767.0, -1.0), c / 65535.0.
    for (int c = -128; c <= 127; ++c) EXPECT_EQ(read(int8_t(c), kByte, true), std::max(c / 127.0, -1.0)) << c;
    for (int c = 0; c <= 255; ++c) EXPECT_EQ(read(uint8_t(c), kUbyte, true), c / 255.0) << c;
    for (int c = -32768; c <= 32767; ++c) ASSERT_EQ(read(int16_t(c), kShort, true), std::max(c / 32767.0, -1.0)) << c;
    for (int c = 0; c <= 65535; ++c) ASSERT_EQ(read(uint16_t(c), kUshort, true), c / 65535.0) << c;
    // The ends: the signed minimum clamps to -1 (it would be -1.0079 and -1.00003), the maximum is exactly 1.
    EXPECT_EQ(read(int8_t(-128), kByte, true), -1.0);
    EXPECT_EQ(read(int16_t(-32768), kShort, true), -1.0);
    EXPECT_EQ(read(int8_t(127), kByte, true), 1.0);
    EXPECT_EQ(read(uint16_t(65535), kUshort, true), 1.0);
}

TEST(GltfQuantization, OtherStoragesAreTheirValues) {
    EXPECT_EQ(read(int8_t(-128), kByte, false), -128.0);
    EXPECT_EQ(read(uint8_t(255), kUbyte, false), 255.0);
    EXPECT_EQ(read(int16_t(-32768), kShort, false), -32768.0);
    EXPECT_EQ(read(uint16_t(65535), kUshort, false), 65535.0);
    EXPECT_EQ(read(uint32_t(4000000000u), kUint, false), 4000000000.0);
    EXPECT_EQ(read(1.5f, kFloat, false), 1.5);
    EXPECT_EQ(read(-0.0f, kFloat, false), 0.0);
    EXPECT_EQ(read(uint32_t(7), 1234, false), 0.0); // unknown type: 0 (never reached: validated first)
}

struct Storage {
    int type;
    bool normalized;
};

// Written from the two specifications' tables (glTF 2.0 3.7.2.1 and KHR_mesh_quantization), independently of the
// importer's bit masks: whether `name` may be stored as `s`.
bool specAllows(const std::string& name, Storage s, bool quantized) {
    const bool isFloat = s.type == kFloat && !s.normalized;
    const bool small = s.type == kByte || s.type == kUbyte || s.type == kShort || s.type == kUshort;
    const bool snorm = (s.type == kByte || s.type == kShort) && s.normalized;
    if (name == "POSITION") return isFloat || (quantized && small);
    if (name == "NORMAL" || name == "TANGENT") return isFloat || (quantized && snorm);
    // TEXCOORD_n: glTF 2.0 allows FLOAT and normalized UNSIGNED_BYTE/SHORT; the extension any 8/16-bit integer.
    const bool unorm = (s.type == kUbyte || s.type == kUshort) && s.normalized;
    return isFloat || unorm || (quantized && small);
}

bool importerAllows(const std::string& name, int accessorType, Storage s, bool quantized, std::string& why) {
    tinygltf::Accessor a;
    a.type = accessorType;
    a.componentType = s.type;
    a.normalized = s.normalized;
    try {
        breach::gltf::requireAttributeFormat(name, a, quantized, "p");
        return true;
    } catch (const breach::gltf::ImportFailure& e) {
        why = e.what();
        return false;
    }
}

TEST(GltfQuantization, AttributeFormatsAreTheSpecificationsTables) {
    const std::pair<const char*, int> attributes[] = {{"POSITION", TINYGLTF_TYPE_VEC3}, {"NORMAL", TINYGLTF_TYPE_VEC3},
                                                      {"TANGENT", TINYGLTF_TYPE_VEC4}, {"TEXCOORD_0", TINYGLTF_TYPE_VEC2},
                                                      {"TEXCOORD_3", TINYGLTF_TYPE_VEC2}};
    int accepted = 0, refused = 0;
    for (const auto& [name, type] : attributes) {
        for (int component : {kByte, kUbyte, kShort, kUshort, kUint, kFloat}) {
            for (bool normalized : {false, true}) {
                if (component == kFloat && normalized) continue; // meaningless; read as FLOAT (as before quantization)
                for (bool quantized : {false, true}) {
                    std::string why;
                    const bool ok = importerAllows(name, type, {component, normalized}, quantized, why);
                    EXPECT_EQ(ok, specAllows(name, {component, normalized}, quantized))
                        << name << " " << component << (normalized ? " normalized" : "") << (quantized ? " quantized" : "");
                    ++(ok ? accepted : refused);
                    // The wrong accessor type is refused whatever the storage.
                    EXPECT_FALSE(importerAllows(name, TINYGLTF_TYPE_SCALAR, {component, normalized}, quantized, why));
                }
            }
        }
    }
    // Without the extension: FLOAT x 5 attributes + 2 x 2 normalized unsigned UVs; with it: POSITION 9, NORMAL and
    // TANGENT 3 each, TEXCOORD 9 each (the specification's rows).
    EXPECT_EQ(accepted, (5 + 4) + (9 + 3 + 3 + 9 + 9));
    EXPECT_EQ(refused, 5 * 11 * 2 - accepted);
    // Attributes outside both tables are not checked here (JOINTS_0 is another table); COLOR_n is the core
    // specification's rule with or without the extension.
    std::string why;
    EXPECT_TRUE(importerAllows("JOINTS_0", TINYGLTF_TYPE_SCALAR, {kUint, false}, false, why));
    EXPECT_FALSE(importerAllows("COLOR_0", TINYGLTF_TYPE_SCALAR, {kUint, false}, false, why));
    for (bool quantized : {false, true}) {
        EXPECT_TRUE(importerAllows("COLOR_0", TINYGLTF_TYPE_VEC3, {kUbyte, true}, quantized, why));
        EXPECT_TRUE(importerAllows("COLOR_1", TINYGLTF_TYPE_VEC4, {kFloat, false}, quantized, why));
        EXPECT_FALSE(importerAllows("COLOR_0", TINYGLTF_TYPE_VEC4, {kShort, true}, quantized, why));
    }
}

TEST(GltfQuantization, RefusalsNameTheFormatsAllowed) {
    std::string why;
    EXPECT_FALSE(importerAllows("NORMAL", TINYGLTF_TYPE_VEC3, {kUbyte, true}, true, why));
    EXPECT_EQ(why, "must be VEC3 FLOAT or normalized BYTE/SHORT, got normalized UNSIGNED_BYTE with 3 components");
    EXPECT_FALSE(importerAllows("POSITION", TINYGLTF_TYPE_VEC3, {kShort, false}, false, why));
    EXPECT_EQ(why, "must be VEC3 FLOAT, got SHORT with 3 components (allowed by KHR_mesh_quantization, which the file does not use)");
    // The message glTF 2.0 files got before quantization was read, unchanged.
    EXPECT_FALSE(importerAllows("TEXCOORD_0", TINYGLTF_TYPE_VEC2, {kUint, false}, false, why));
    EXPECT_EQ(why, "must be VEC2 FLOAT or normalized UNSIGNED_BYTE/SHORT, got UNSIGNED_INT with 2 components");
}

struct Refused {
    const char* file;
    const char* error; // after "<path>: "
};

const Refused kRefused[] = {
    {"normal_unsigned_byte.gltf", "meshes[0].primitives[0].attributes.NORMAL: must be VEC3 FLOAT or normalized BYTE/SHORT, "
                                  "got normalized UNSIGNED_BYTE with 3 components"},
    {"normal_short_not_normalized.gltf",
     "meshes[0].primitives[0].attributes.NORMAL: must be VEC3 FLOAT or normalized BYTE/SHORT, got SHORT with 3 components"},
    {"tangent_unsigned_short.gltf", "meshes[0].primitives[0].attributes.TANGENT: must be VEC4 FLOAT or normalized BYTE/SHORT, "
                                    "got normalized UNSIGNED_SHORT with 4 components"},
    {"position_vec2_short.gltf", "meshes[0].primitives[0].attributes.POSITION: must be VEC3 FLOAT or "
                                 "BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT, normalized or not, got SHORT with 2 components"},
    {"texcoord_unsigned_int.gltf", "meshes[0].primitives[0].attributes.TEXCOORD_0: must be VEC2 FLOAT or "
                                   "BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT, normalized or not, got UNSIGNED_INT with 2 components"},
    {"position_short_without_extension.gltf", "meshes[0].primitives[0].attributes.POSITION: must be VEC3 FLOAT, got SHORT with "
                                              "3 components (allowed by KHR_mesh_quantization, which the file does not use)"},
    {"texcoord_byte_without_extension.gltf",
     "meshes[0].primitives[0].attributes.TEXCOORD_0: must be VEC2 FLOAT or normalized UNSIGNED_BYTE/SHORT, got normalized "
     "BYTE with 2 components (allowed by KHR_mesh_quantization, which the file does not use)"},
};

class QuantizedRefused : public testing::TestWithParam<Refused> {};

TEST_P(QuantizedRefused, FailsWithExactMessageAndEmptyScene) {
    const std::string path = kQuantized + GetParam().file;
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(path, scene);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, path + ": " + GetParam().error);
    EXPECT_TRUE(scene.meshes.empty() && scene.objects.empty());
}

INSTANTIATE_TEST_SUITE_P(Corpus, QuantizedRefused, testing::ValuesIn(kRefused), [](const testing::TestParamInfo<Refused>& info) {
    std::string name = info.param.file;
    for (char& c : name)
        if (!isalnum(uint8_t(c))) c = '_';
    return name;
});

// The valid file: one primitive per storage the extension allows (make_quantized_corpus.py's allowed()), every
// value what the formula gives, normals renormalized without a warning.
TEST(GltfQuantization, EveryAllowedStorageImportsWithTheFormulasValues) {
    const std::string path = kQuantized + "quantized_every_type.gltf";
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(path, scene);
    ASSERT_TRUE(r.ok) << r.error;
    // Tangents are read for their format only (no shading uses them yet): one warning, nothing else.
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], path + ": meshes[17].primitives[0].attributes.TANGENT: attribute TANGENT is ignored");
    ASSERT_EQ(scene.meshes.size(), 20u);
    // Primitive 2k: POSITION stored as type t (normalized when k is odd), values -128, -127, 0 | 1, 64, 127 | -127, 0, 1
    // for BYTE (make_quantized_corpus.py VALUES[c][:3] + [3:] + [1:4]).
    const int values[4][6] = {{-128, -127, 0, 1, 64, 127}, {0, 1, 128, 255, 17, 200},
                              {-32768, -32767, 0, 1, 12345, 32767}, {0, 1, 32768, 65535, 4097, 60000}};
    const double scale[4] = {127.0, 255.0, 32767.0, 65535.0};
    for (int t = 0; t < 4; ++t) {
        for (int n = 0; n < 2; ++n) {
            const breach::Mesh& positions = scene.meshes[size_t(t * 4 + n * 2)];
            const breach::Mesh& uvs = scene.meshes[size_t(t * 4 + n * 2 + 1)];
            const int v[9] = {values[t][0], values[t][1], values[t][2], values[t][3], values[t][4], values[t][5],
                              values[t][1], values[t][2], values[t][3]};
            auto decode = [&](int c) {
                const double f = n ? c / scale[t] : double(c);
                return float(n && (t == 0 || t == 2) ? std::max(f, -1.0) : f);
            };
            ASSERT_EQ(positions.positions.size(), 3u);
            for (int i = 0; i < 9; ++i) EXPECT_EQ(positions.positions[size_t(i / 3)][i % 3], decode(v[i])) << t << n << i;
            ASSERT_EQ(uvs.uvs.size(), 3u);
            for (int i = 0; i < 6; ++i) EXPECT_EQ(uvs.uvs[size_t(i / 2)][i % 2], decode(values[t][i])) << t << n << i;
        }
    }
    // Normalized BYTE and SHORT normals of +Z decode to exactly +Z.
    for (size_t m : {16u, 18u})
        for (const glm::vec3& nrm : scene.meshes[m].normals) EXPECT_EQ(nrm, glm::vec3(0, 0, 1));
}

TEST(GltfQuantization, EveryCorpusFileIsTested) {
    std::set<std::string> files, named = {"quantized_every_type.gltf"};
    for (const auto& e : std::filesystem::directory_iterator(kQuantized))
        if (e.path().extension() == ".gltf") files.insert(e.path().filename().string());
    for (const Refused& r : kRefused) named.insert(r.file);
    EXPECT_EQ(files, named);
}

} // namespace test_gltf_quantization_cpp
