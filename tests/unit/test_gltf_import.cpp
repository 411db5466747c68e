// glTF import against real files: Debian's assimp-testmodels (valid and deliberately broken) and ../shared/scenes.
// Each test skips, saying why, when its files are not installed.
#include "../common/shared_scenes.h"
#include "breach/assets/gltf_import.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <set>
#include <sys/stat.h>

namespace {

const std::string kModels = "/usr/share/assimp/models/glTF2/";

bool exists(const std::string& path) {
    struct stat st {};
    return stat(path.c_str(), &st) == 0;
}

#define REQUIRE_FILE(path) \
    if (!exists(path)) GTEST_SKIP() << (path) << " is absent (apt-get install assimp-testmodels / ../shared/scenes)"

breach::Scene load(const std::string& path, breach::ImportResult* result = nullptr) {
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(path, scene);
    EXPECT_TRUE(r.ok) << r.error;
    if (result) *result = r;
    return scene;
}

TEST(GltfImport, BoxTexturedIsTheSameInAllThreeContainers) {
    const std::string forms[] = {kModels + "BoxTextured-glTF/BoxTextured.gltf", kModels + "BoxTextured-glTF-Binary/BoxTextured.glb",
                                 kModels + "BoxTextured-glTF-Embedded/BoxTextured.gltf"};
    for (const auto& f : forms) REQUIRE_FILE(f);
    const breach::Scene reference = load(forms[0]);
    ASSERT_EQ(reference.meshes.size(), 1u);
    EXPECT_EQ(reference.meshes[0].positions.size(), 24u);
    EXPECT_EQ(reference.meshes[0].triangleCount(), 12u);
    ASSERT_EQ(reference.textures.size(), 1u);
    EXPECT_EQ(reference.textures[0].width, 211u);
    EXPECT_EQ(reference.textures[0].rgba8.size(), 211u * 211u * 4u);
    EXPECT_EQ(reference.materials[0].baseColorTexture, 0);
    for (size_t i = 1; i < 3; ++i) {
        SCOPED_TRACE(forms[i]);
        const breach::Scene s = load(forms[i]);
        ASSERT_EQ(s.meshes.size(), 1u);
        EXPECT_EQ(s.meshes[0].positions, reference.meshes[0].positions);
        EXPECT_EQ(s.meshes[0].normals, reference.meshes[0].normals);
        EXPECT_EQ(s.meshes[0].uvs, reference.meshes[0].uvs);
        EXPECT_EQ(s.meshes[0].indices, reference.meshes[0].indices);
        ASSERT_EQ(s.materials.size(), reference.materials.size());
        EXPECT_EQ(s.materials[0].baseColor, reference.materials[0].baseColor);
        EXPECT_EQ(s.materials[0].baseColorTexture, reference.materials[0].baseColorTexture);
        ASSERT_EQ(s.textures.size(), 1u);
        EXPECT_EQ(s.textures[0].rgba8, reference.textures[0].rgba8);
        ASSERT_EQ(s.objects.size(), 1u);
        EXPECT_EQ(s.objects[0].world, reference.objects[0].world);
    }
}

TEST(GltfImport, TwoCylinderEngineCounts) {
    const std::string path = kModels + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb";
    REQUIRE_FILE(path);
    const auto start = std::chrono::steady_clock::now();
    const breach::Scene s = load(path);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.5); // ~0.4 s under ASan when idle
    // 82 nodes, 29 glTF meshes with 34 primitives; 115 (node, primitive) pairs; 121 496 instanced triangles.
    EXPECT_EQ(s.meshes.size(), 34u);
    EXPECT_EQ(s.objects.size(), 115u);
    EXPECT_EQ(s.triangleCount(), 121496u);
    EXPECT_EQ(s.cameras.size(), 1u);
}

TEST(GltfImport, CamerasPerspectiveImportedOrthographicSkipped) {
    const std::string path = kModels + "cameras/Cameras.gltf";
    REQUIRE_FILE(path);
    breach::ImportResult r;
    const breach::Scene s = load(path, &r);
    ASSERT_EQ(s.cameras.size(), 1u);
    EXPECT_FLOAT_EQ(s.cameras[0].yfov, 0.7f);
    EXPECT_FLOAT_EQ(s.cameras[0].aspect, 1.0f);
    EXPECT_EQ(s.cameras[0].zfar, 100.0f);
    EXPECT_NEAR(glm::length(s.cameras[0].forward), 1.0, 1e-9);
    EXPECT_NE(std::find(r.warnings.begin(), r.warnings.end(), path + ": cameras[1]: orthographic cameras are skipped"), r.warnings.end());
}

struct Broken {
    const char* file;
    const char* error; // after "<path>: "; nullptr = imports (with the warning below, if any)
    const char* warning;
};

// Decisions: BoxBadNormals has zero and non-unit normals, which we repair (regenerate) with a warning; SceneWithoutNodes
// is valid glTF with nothing to draw; everything else is rejected at the first violation.
const Broken kBroken[] = {
    {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", nullptr,
     "meshes[0].primitives[0].attributes.NORMAL: 4 zero-length normals; normals regenerated"},
    {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "meshes[0].primitives[0].attributes.POSITION: element 0 is not finite", nullptr},
    {"IndexOutOfRange/IndexOutOfRange.gltf", "meshes[0].primitives[0].indices: index 255 >= vertex count 24", nullptr},
    {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "meshes[0].primitives[0].indices: index 65535 >= vertex count 24", nullptr},
    {"IncorrectVertexArrays/Cube.gltf", "bufferViews[2]: byteOffset 504 + byteLength 432 > buffers[0] size 514", nullptr},
    {"RecursiveNodes/RecursiveNodes.gltf", "nodes[0]: node graph has a cycle (nodes[0] is its own ancestor)", nullptr},
    {"MissingBin/BoxTextured.gltf", "buffers[0].uri: cannot open 'BoxTextured0.bin': No such file or directory", nullptr},
    {"SchemaFailures/sceneWrongType.gltf", "scene: expected an integer index 0..2147483647", nullptr},
    {"wrongTypes/badArray.gltf", "meshes[0].primitives: expected an array of objects", nullptr},
    {"wrongTypes/badExtension.gltf",
     "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform: expected an object", nullptr},
    {"wrongTypes/badNumber.gltf", "materials[0].normalTexture.index: required property missing", nullptr},
    {"wrongTypes/badObject.gltf", "materials[0].pbrMetallicRoughness: expected an object", nullptr},
    {"wrongTypes/badString.gltf", "scenes[0].name: expected a string", nullptr},
    {"wrongTypes/badUint.gltf", "materials[0].pbrMetallicRoughness.baseColorTexture.index: expected an integer index 0..2147483647", nullptr},
    {"TestNoRootNode/NoScene.gltf", "scene: index 0 >= scene count 0", nullptr},
    {"TestNoRootNode/SceneWithoutNodes.gltf", nullptr, nullptr},
    // TEXCOORD_1 without TEXCOORD_0 under a base colour on set 0: imported, the set nothing samples not kept.
    {"issue_3269/texcoord_crash.gltf", nullptr, nullptr},
    // Decoded where draco is compiled in (cmake/optional_decoders.cmake; unit/test_gltf_draco.cpp checks what it holds).
    {"draco/2CylinderEngine.gltf", BREACH_HAVE_DRACO ? nullptr : "extensionsRequired[0]: extension KHR_draco_mesh_compression is not supported",
     nullptr},
    {"BoxTextured-glTF-techniqueWebGL/BoxTextured.gltf", "extensionsRequired[0]: extension KHR_technique_webgl is not supported", nullptr},
    {"simple_skin/simple_skin.gltf", nullptr, "nodes[0].skin: skins are ignored"},
};

class BrokenModel : public testing::TestWithParam<Broken> {};

TEST_P(BrokenModel, ImportsWithJustifiedResultOrFailsExactly) {
    const std::string path = kModels + GetParam().file;
    REQUIRE_FILE(path);
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(path, scene);
    if (GetParam().error) {
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.error, path + ": " + GetParam().error);
        EXPECT_TRUE(scene.objects.empty() && scene.meshes.empty());
    } else {
        EXPECT_TRUE(r.ok) << r.error;
        if (GetParam().warning) {
            EXPECT_NE(std::find(r.warnings.begin(), r.warnings.end(), path + ": " + GetParam().warning), r.warnings.end());
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AssimpTestModels, BrokenModel, testing::ValuesIn(kBroken), [](const testing::TestParamInfo<Broken>& info) {
    std::string name = info.param.file;
    for (char& c : name)
        if (!isalnum(uint8_t(c))) c = '_';
    return name;
});

TEST(GltfImport, StripsAndFansBecomeTriangleLists) {
    // Asset-Generator modes 5 (strip) and 6 (fan) draw the same quad as mode 4 (triangles).
    const std::string strip = kModels + "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_05.gltf";
    const std::string fan = kModels + "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_06.gltf";
    REQUIRE_FILE(strip);
    REQUIRE_FILE(fan);
    EXPECT_EQ(load(strip).triangleCount(), 2u);
    EXPECT_EQ(load(fan).triangleCount(), 2u);
}

// Every Asset-Generator primitive-mode file: the topology and index list the glTF rules give, counted here from
// the file's JSON (points: the vertices in order; lines: pairs; a strip of n: n - 1 segments; a loop: n, the last
// closing back to the first; triangles, strips and fans: n / 3, n - 2, n - 2 triangles). The files have no
// normals: points and lines are unlit, triangles get normals.
TEST(GltfImport, EveryPrimitiveModeBecomesItsList) {
    for (int k = 0; k <= 15; ++k) {
        char name[96];
        std::snprintf(name, sizeof name, "glTF-Asset-Generator/Mesh_PrimitiveMode/Mesh_PrimitiveMode_%02d.gltf", k);
        const std::string path = kModels + name;
        REQUIRE_FILE(path);
        SCOPED_TRACE(path);
        std::ifstream in(path);
        const nlohmann::json j = nlohmann::json::parse(in);
        const nlohmann::json& prim = j["meshes"][0]["primitives"][0];
        const int mode = prim.value("mode", 4);
        const size_t n = j["accessors"][size_t(prim.contains("indices") ? prim["indices"] : prim["attributes"]["POSITION"])]["count"];
        const breach::Scene s = load(path);
        ASSERT_EQ(s.meshes.size(), 1u);
        const breach::Mesh& m = s.meshes[0];
        const breach::Topology want = mode == 0 ? breach::Topology::Points : mode <= 3 ? breach::Topology::Lines
                                                                                       : breach::Topology::Triangles;
        EXPECT_EQ(m.topology, want);
        const size_t indices[] = {n, n, 2 * n, 2 * (n - 1), 3 * (n / 3), 3 * (n - 2), 3 * (n - 2)};
        EXPECT_EQ(m.indices.size(), indices[mode]);
        EXPECT_EQ(m.unlit(), mode <= 3);
        EXPECT_EQ(m.hasNormals(), mode >= 4);
        if (mode == 2) { // the loop's last segment closes it
            ASSERT_GE(m.indices.size(), 2u);
            EXPECT_EQ(m.indices.back(), m.indices.front());
        }
        EXPECT_EQ(s.triangleCount(), mode >= 4 ? indices[mode] / 3 : 0u);
    }
}

struct SharedScene {
    const char* file;
};

// What the importer must produce, counted here straight from the file's JSON (an independent reading of the
// glTF rules, not the importer's): objects = (node, primitive) pairs over the default scene's node trees; meshes =
// distinct primitives used by them; materials = the file's materials (one default when it has none); triangles =
// sum over objects of the triangles of the primitive's index count (or vertex count): n / 3 for a list, n - 2 for
// a strip or fan, none for points and lines.
struct JsonCounts {
    size_t objects = 0, meshes = 0, materials = 0;
    uint64_t triangles = 0;
};

JsonCounts countFromJson(const std::string& path) {
    JsonCounts c;
    std::ifstream in(path);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto& nodes = j.value("nodes", nlohmann::json::array());
    const auto& meshes = j.value("meshes", nlohmann::json::array());
    const auto& accessors = j.value("accessors", nlohmann::json::array());
    c.materials = std::max<size_t>(1, j.value("materials", nlohmann::json::array()).size());
    std::set<std::pair<size_t, size_t>> primitivesUsed;
    std::vector<size_t> stack;
    const auto& scenes = j.value("scenes", nlohmann::json::array());
    if (!scenes.empty())
        for (const auto& n : scenes[j.value("scene", 0)].value("nodes", nlohmann::json::array())) stack.push_back(n);
    while (!stack.empty()) {
        const auto& node = nodes[stack.back()];
        stack.pop_back();
        for (const auto& child : node.value("children", nlohmann::json::array())) stack.push_back(child);
        if (!node.contains("mesh")) continue;
        size_t m = node["mesh"];
        const auto& prims = meshes[m]["primitives"];
        for (size_t p = 0; p < prims.size(); ++p) {
            ++c.objects;
            primitivesUsed.insert({m, p});
            size_t accessor = prims[p].contains("indices") ? size_t(prims[p]["indices"])
                                                           : size_t(prims[p]["attributes"]["POSITION"]);
            const uint64_t n = accessors[accessor]["count"];
            const int mode = prims[p].value("mode", 4);
            if (mode == 4) c.triangles += n / 3;
            else if (mode >= 5 && n >= 3) c.triangles += n - 2; // strips and fans; points and lines have none
        }
    }
    c.meshes = primitivesUsed.size();
    return c;
}

const SharedScene kShared[] = {
    {"cesium-milk-truck/CesiumMilkTruck.gltf"}, {"dabrovic-sponza/sponza.gltf"},
    {"reciprocating-saw/ReciprocatingSaw.gltf"}, {"fog-culling/fog_culling.gltf"}, {"dungeon/level-dungeon.gltf"},
};

class SharedScenes : public testing::TestWithParam<SharedScene> {};

TEST_P(SharedScenes, ImportWithTheCountsOfTheFile) {
    const std::string path = breach::test::sharedScenePath(GetParam().file);
    REQUIRE_FILE(path);
    const breach::Scene s = load(path);
    const JsonCounts want = countFromJson(path);
    EXPECT_GT(want.objects, 0u);
    EXPECT_EQ(s.objects.size(), want.objects);
    EXPECT_EQ(s.meshes.size(), want.meshes);
    EXPECT_EQ(s.materials.size(), want.materials);
    EXPECT_EQ(s.triangleCount(), want.triangles);
    EXPECT_EQ(s.source, path);
    std::printf("%s: %zu objects, %zu meshes, %zu materials, %llu triangles (counted from the JSON)\n",
                GetParam().file, want.objects, want.meshes, want.materials, (unsigned long long)want.triangles);
}

INSTANTIATE_TEST_SUITE_P(Shared, SharedScenes, testing::ValuesIn(kShared), [](const testing::TestParamInfo<SharedScene>& info) {
    std::string name = info.param.file;
    return name.substr(0, name.find('/')) == "cesium-milk-truck" ? std::string("CesiumMilkTruck")
                                                                 : [&] { std::string n = name.substr(0, name.find('/'));
                                                                         for (char& c : n) if (!isalnum(uint8_t(c))) c = '_';
                                                                         return n; }();
});

TEST(GltfImport, CesiumMilkTruckIsTextured) {
    const std::string path = breach::test::sharedScenePath("cesium-milk-truck/CesiumMilkTruck.gltf");
    REQUIRE_FILE(path);
    const breach::Scene s = load(path); // how long it takes is measured in bench/, not asserted here
    EXPECT_EQ(s.textures.size(), 1u); // two glTF textures share one (image, sampler)
    EXPECT_EQ(s.textures[0].width, 2048u);
}

} // namespace
