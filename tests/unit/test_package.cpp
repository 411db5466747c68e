// The .breach package (src/breach/package, docs/package.md): Scene -> package -> Scene is exact on every test scene
// (and far from the origin), writing is deterministic, --dump shows the JSON, and every crafted damaged package is
// rejected with its one-line message, leaving the Scene empty. The damaged packages are built here from a small
// valid one; tests/corpus/package/ holds the same bytes as files (the fuzz seeds), checked against this list and
// rewritten with BREACH_WRITE_PACKAGE_CORPUS=1.
#include "../common/shared_scenes.h"
#include "breach/assets/gltf_import.h"
#include "breach/assets/lights_json.h"
#include "breach/assets/scene_source.h"
#include "breach/package/condition_geometry.h"
#include "breach/package/package.h"
#include "breach/platform/files.h"
#include "breach/scene/texture_mips.h"
#include "breach/vertex/vertex_format.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "fifo.h"

using namespace breach;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

// ---- exact equality, field by field -----------------------------------------------------------------------------

template <typename T> bool sameBits(const T& a, const T& b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

#define EXPECT_BITS(a, b, what) EXPECT_TRUE(sameBits(a, b)) << where << what
#define EXPECT_FIELD(a, b, what) EXPECT_EQ(a, b) << where << what

void expectMeshEqual(const Mesh& a, const Mesh& b, const std::string& where) {
    EXPECT_FIELD(a.name, b.name, ".name");
    EXPECT_FIELD(a.positions.size(), b.positions.size(), ".positions");
    EXPECT_FIELD(a.normals.size(), b.normals.size(), ".normals");
    EXPECT_FIELD(a.uvs.size(), b.uvs.size(), ".uvs");
    EXPECT_FIELD(a.indices, b.indices, ".indices");
    EXPECT_FIELD(a.topology, b.topology, ".topology");
    if (a.positions.size() == b.positions.size() && !a.positions.empty()) {
        EXPECT_EQ(std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * 12), 0) << where << ".positions";
    }
    if (a.normals.size() == b.normals.size() && !a.normals.empty()) {
        EXPECT_EQ(std::memcmp(a.normals.data(), b.normals.data(), a.normals.size() * 12), 0) << where << ".normals";
    }
    if (a.uvs.size() == b.uvs.size() && !a.uvs.empty()) {
        EXPECT_EQ(std::memcmp(a.uvs.data(), b.uvs.data(), a.uvs.size() * 8), 0) << where << ".uvs";
    }
    EXPECT_BITS(a.bounds.min, b.bounds.min, ".bounds.min");
    EXPECT_BITS(a.bounds.max, b.bounds.max, ".bounds.max");
    EXPECT_BITS(a.sphere.center, b.sphere.center, ".sphere.center");
    EXPECT_BITS(a.sphere.radius, b.sphere.radius, ".sphere.radius");
    EXPECT_FIELD(a.material, b.material, ".material");
    EXPECT_FIELD(a.lods.size(), b.lods.size(), ".lods");
    for (size_t k = 0; k < std::min(a.lods.size(), b.lods.size()); ++k) {
        EXPECT_FIELD(a.lods[k].indices, b.lods[k].indices, ".lods[" << k << "].indices");
        EXPECT_BITS(a.lods[k].error, b.lods[k].error, ".lods[" << k << "].error");
    }
    EXPECT_FIELD(a.poolVertices.has_value(), b.poolVertices.has_value(), ".poolVertices");
    if (a.poolVertices && b.poolVertices) {
        const PoolVertices &x = *a.poolVertices, &y = *b.poolVertices;
        EXPECT_FIELD(int(x.format), int(y.format), ".poolVertices.format");
        EXPECT_FIELD(int(x.uv.format), int(y.uv.format), ".poolVertices.uv.format");
        EXPECT_BITS(x.uv.offset, y.uv.offset, ".poolVertices.uv.offset");
        EXPECT_BITS(x.uv.step, y.uv.step, ".poolVertices.uv.step");
        EXPECT_TRUE(x.vertexWords == y.vertexWords) << where << ".poolVertices.vertexWords";
        EXPECT_TRUE(x.uvWords == y.uvWords) << where << ".poolVertices.uvWords";
    }
}

void expectMaterialEqual(const Material& a, const Material& b, const std::string& where) {
    EXPECT_FIELD(a.name, b.name, ".name");
    EXPECT_BITS(a.baseColor, b.baseColor, ".baseColor");
    EXPECT_FIELD(a.baseColorTexture, b.baseColorTexture, ".baseColorTexture");
    EXPECT_FIELD(int(a.alphaMode), int(b.alphaMode), ".alphaMode");
    EXPECT_BITS(a.alphaCutoff, b.alphaCutoff, ".alphaCutoff");
    EXPECT_FIELD(a.doubleSided, b.doubleSided, ".doubleSided");
    EXPECT_BITS(a.emissive, b.emissive, ".emissive");
    EXPECT_BITS(a.emissiveStrength, b.emissiveStrength, ".emissiveStrength");
    EXPECT_FIELD(a.emissiveTexture, b.emissiveTexture, ".emissiveTexture");
    EXPECT_BITS(a.metallic, b.metallic, ".metallic");
    EXPECT_BITS(a.roughness, b.roughness, ".roughness");
    EXPECT_FIELD(a.metallicRoughnessTexture, b.metallicRoughnessTexture, ".metallicRoughnessTexture");
    EXPECT_FIELD(a.normalTexture, b.normalTexture, ".normalTexture");
    EXPECT_BITS(a.normalScale, b.normalScale, ".normalScale");
    for (size_t k = 0; k < kTextureSlotCount; ++k) {
        const std::string slot = ".uvTransforms[" + std::to_string(k) + "]";
        EXPECT_BITS(a.uvTransforms[k].offset, b.uvTransforms[k].offset, slot + ".offset");
        EXPECT_BITS(a.uvTransforms[k].scale, b.uvTransforms[k].scale, slot + ".scale");
        EXPECT_BITS(a.uvTransforms[k].rotation, b.uvTransforms[k].rotation, slot + ".rotation");
    }
    const MaterialExtensions &x = a.ext, &y = b.ext;
    EXPECT_FIELD(x.unlit, y.unlit, ".ext.unlit");
    EXPECT_BITS(x.ior, y.ior, ".ext.ior");
    EXPECT_BITS(x.specular, y.specular, ".ext.specular");
    EXPECT_BITS(x.specularColor, y.specularColor, ".ext.specularColor");
    EXPECT_FIELD(x.specularTexture, y.specularTexture, ".ext.specularTexture");
    EXPECT_FIELD(x.specularColorTexture, y.specularColorTexture, ".ext.specularColorTexture");
    EXPECT_BITS(x.clearcoat, y.clearcoat, ".ext.clearcoat");
    EXPECT_BITS(x.clearcoatRoughness, y.clearcoatRoughness, ".ext.clearcoatRoughness");
    EXPECT_FIELD(x.clearcoatTexture, y.clearcoatTexture, ".ext.clearcoatTexture");
    EXPECT_FIELD(x.clearcoatRoughnessTexture, y.clearcoatRoughnessTexture, ".ext.clearcoatRoughnessTexture");
    EXPECT_FIELD(x.clearcoatNormalTexture, y.clearcoatNormalTexture, ".ext.clearcoatNormalTexture");
    EXPECT_BITS(x.clearcoatNormalScale, y.clearcoatNormalScale, ".ext.clearcoatNormalScale");
}

void expectTextureEqual(const Texture& a, const Texture& b, const std::string& where) {
    EXPECT_FIELD(a.name, b.name, ".name");
    EXPECT_FIELD(a.width, b.width, ".width");
    EXPECT_FIELD(a.height, b.height, ".height");
    EXPECT_TRUE(a.rgba8 == b.rgba8) << where << ".rgba8";
    EXPECT_TRUE(a.mips == b.mips) << where << ".mips";
    EXPECT_FIELD(a.srgb, b.srgb, ".srgb");
    EXPECT_FIELD(a.wrapS, b.wrapS, ".wrapS");
    EXPECT_FIELD(a.wrapT, b.wrapT, ".wrapT");
    EXPECT_FIELD(a.minFilter, b.minFilter, ".minFilter");
    EXPECT_FIELD(a.magFilter, b.magFilter, ".magFilter");
}

void expectScenesEqual(const Scene& a, const Scene& b) {
    // Scene::source is where each came from (the glTF, the package): not compared.
    ASSERT_EQ(a.meshes.size(), b.meshes.size());
    ASSERT_EQ(a.materials.size(), b.materials.size());
    ASSERT_EQ(a.textures.size(), b.textures.size());
    ASSERT_EQ(a.objects.size(), b.objects.size());
    ASSERT_EQ(a.lights.size(), b.lights.size());
    ASSERT_EQ(a.cameras.size(), b.cameras.size());
    for (size_t i = 0; i < a.meshes.size(); ++i) expectMeshEqual(a.meshes[i], b.meshes[i], "meshes[" + std::to_string(i) + "]");
    for (size_t i = 0; i < a.materials.size(); ++i)
        expectMaterialEqual(a.materials[i], b.materials[i], "materials[" + std::to_string(i) + "]");
    for (size_t i = 0; i < a.textures.size(); ++i)
        expectTextureEqual(a.textures[i], b.textures[i], "textures[" + std::to_string(i) + "]");
    for (size_t i = 0; i < a.objects.size(); ++i) {
        const std::string where = "objects[" + std::to_string(i) + "]";
        EXPECT_FIELD(a.objects[i].name, b.objects[i].name, ".name");
        EXPECT_FIELD(a.objects[i].mesh, b.objects[i].mesh, ".mesh");
        EXPECT_FIELD(a.objects[i].material, b.objects[i].material, ".material");
        EXPECT_BITS(a.objects[i].world, b.objects[i].world, ".world");
    }
    for (size_t i = 0; i < a.lights.size(); ++i) {
        const std::string where = "lights[" + std::to_string(i) + "]";
        const Light &x = a.lights[i], &y = b.lights[i];
        EXPECT_FIELD(x.name, y.name, ".name");
        EXPECT_FIELD(int(x.type), int(y.type), ".type");
        EXPECT_BITS(x.color, y.color, ".color");
        EXPECT_BITS(x.intensity, y.intensity, ".intensity");
        EXPECT_BITS(x.range, y.range, ".range");
        EXPECT_BITS(x.position, y.position, ".position");
        EXPECT_BITS(x.direction, y.direction, ".direction");
        EXPECT_BITS(x.innerCone, y.innerCone, ".innerCone");
        EXPECT_BITS(x.outerCone, y.outerCone, ".outerCone");
        EXPECT_FIELD(x.castShadows, y.castShadows, ".castShadows");
    }
    for (size_t i = 0; i < a.cameras.size(); ++i) {
        const std::string where = "cameras[" + std::to_string(i) + "]";
        const Camera &x = a.cameras[i], &y = b.cameras[i];
        EXPECT_FIELD(x.name, y.name, ".name");
        EXPECT_BITS(x.position, y.position, ".position");
        EXPECT_BITS(x.forward, y.forward, ".forward");
        EXPECT_BITS(x.up, y.up, ".up");
        EXPECT_BITS(x.yfov, y.yfov, ".yfov");
        EXPECT_BITS(x.aspect, y.aspect, ".aspect");
        EXPECT_BITS(x.znear, y.znear, ".znear");
        EXPECT_BITS(x.zfar, y.zfar, ".zfar");
    }
}

bool isEmpty(const Scene& s) {
    return s.source.empty() && s.meshes.empty() && s.materials.empty() && s.textures.empty() && s.objects.empty() &&
           s.lights.empty() && s.cameras.empty();
}

struct TempDir {
    fs::path path;
    TempDir() {
        path = fs::temp_directory_path() /
               ("breach-package-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "-" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
    std::string file(const std::string& name) const { return (path / name).string(); }
};

void writeBytes(const std::string& path, const std::vector<uint8_t>& b) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

std::vector<uint8_t> readBytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

// ---- the scenes -------------------------------------------------------------------------------------------------

// The list of tests/gl/gl_test.cpp testScenes(), as specs; "" where the file is not on this machine.
struct NamedScene {
    std::string name, spec, lights;
};

std::string ifExists(const std::string& p) { return fs::exists(p) ? p : std::string(); }

std::vector<NamedScene> testScenes() {
    using breach::test::sharedScenePath;
    const std::string src = BREACH_SOURCE_DIR, assimp = "/usr/share/assimp/models/glTF2/";
    return {
        {"synthetic-2000x10", "synthetic:objects=2000,meshes=10,seed=1", ""},
        {"synthetic-20-lights", "synthetic:objects=2000,meshes=10,seed=1,lights=20", ""},
        {"box-textured", ifExists(assimp + "BoxTextured-glTF/BoxTextured.gltf"), ""},
        {"2cylinder-engine", ifExists(assimp + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb"), ""},
        {"cesium-milk-truck", ifExists(sharedScenePath("cesium-milk-truck/CesiumMilkTruck.gltf")), ""},
        {"sponza-atrium", ifExists(sharedScenePath("dabrovic-sponza/sponza.gltf")), ""},
        {"sponza-20-lights", ifExists(sharedScenePath("dabrovic-sponza/sponza.gltf")), src + "/assets/lights/dabrovic-sponza.json"},
        {"shadow-box", ifExists(src + "/assets/scenes/shadow-box.gltf"), src + "/assets/lights/shadow-box.json"},
        {"fog-culling", ifExists(sharedScenePath("fog-culling/fog_culling.gltf")), ""},
        {"reciprocating-saw", ifExists(sharedScenePath("reciprocating-saw/ReciprocatingSaw.gltf")), ""},
        {"dungeon", ifExists(sharedScenePath("dungeon/level-dungeon.gltf")), ""},
        {"tiled-uvs", ifExists(src + "/tests/scenes/tiled_uvs.gltf"), ""},
        {"mixed-uvs", ifExists(src + "/tests/scenes/mixed_uvs.gltf"), ""},
        {"texture-transform", ifExists(assimp + "textureTransform/TextureTransformTest.gltf"), ""},
    };
}

Scene load(const NamedScene& n) {
    Scene s;
    const ImportResult r = loadScene(n.spec, s);
    EXPECT_TRUE(r.ok) << r.error;
    if (r.ok && !n.lights.empty()) {
        const ImportResult l = addLightsFile(n.lights, s);
        EXPECT_TRUE(l.ok) << l.error;
    }
    return s;
}

// Scene -> bytes -> Scene exact; the same bytes twice; the read-back Scene writes the same bytes again.
void expectRoundTrip(const Scene& scene, const std::string& name) {
    SCOPED_TRACE(name);
    std::vector<uint8_t> a, b;
    std::string why;
    ASSERT_TRUE(encodePackage(scene, a, why)) << why;
    ASSERT_TRUE(encodePackage(scene, b, why)) << why;
    EXPECT_TRUE(a == b) << "two writes of the same scene differ";
    Scene back;
    ASSERT_TRUE(loadPackageFromMemory(a.data(), a.size(), name + ".breach", back, why)) << why;
    EXPECT_EQ(back.source, name + ".breach");
    expectScenesEqual(scene, back);
    back.source = scene.source;
    std::vector<uint8_t> c;
    ASSERT_TRUE(encodePackage(back, c, why)) << why;
    EXPECT_TRUE(a == c) << "the read-back scene writes other bytes";
}

} // namespace

TEST(Package, RoundTripsEveryTestSceneExactly) {
    size_t done = 0;
    std::string skipped;
    for (const NamedScene& n : testScenes()) {
        if (n.spec.empty()) {
            skipped += " " + n.name;
            continue;
        }
        const Scene scene = load(n);
        ASSERT_FALSE(scene.objects.empty()) << n.name;
        expectRoundTrip(scene, n.name);
        ++done;
    }
    std::printf("round trip on %zu scenes; skipped (not on this machine):%s\n", done, skipped.empty() ? " none" : skipped.c_str());
    EXPECT_GE(done, 3u);
}

TEST(Package, RoundTripsMaterialExtensionsAndWritesNoKeyWithout) {
    // tests/corpus/material_extensions.glb: unlit, ior 1.45 and 0, specular and clearcoat with every map.
    Scene scene;
    const ImportResult r = importGltf(BREACH_SOURCE_DIR "/tests/corpus/material_extensions.glb", scene);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_TRUE(scene.materials[2].ext.hasClearcoat());
    expectRoundTrip(scene, "material_extensions");
    // Without extensions the optional key is absent: the bytes of a package written before it existed.
    for (Material& m : scene.materials) m.ext = MaterialExtensions{};
    std::vector<uint8_t> bytes;
    std::string why;
    ASSERT_TRUE(encodePackage(scene, bytes, why)) << why;
    const std::string text(bytes.begin(), bytes.end());
    EXPECT_EQ(text.find("\"extensions\""), std::string::npos);
}

TEST(Package, RoundTripsASceneTenMillionUnitsFromTheOriginExactly) {
    Scene s;
    ASSERT_TRUE(loadScene("synthetic:objects=300,meshes=4,seed=7,lights=5", s).ok);
    const glm::dvec3 far(1.0e7 + 0.123456789, -2.5e7 + 1e-3, 1.0e7 / 3.0);
    for (Object& o : s.objects) o.world[3] += glm::dvec4(far, 0.0);
    for (Light& l : s.lights) l.position += far;
    for (Camera& c : s.cameras) c.position += far;
    expectRoundTrip(s, "far");
    // The doubles are stored as doubles: not one bit of the placement is lost (a float would keep ~1 m here).
    std::vector<uint8_t> bytes;
    std::string why;
    ASSERT_TRUE(encodePackage(s, bytes, why)) << why;
    Scene back;
    ASSERT_TRUE(loadPackageFromMemory(bytes.data(), bytes.size(), "far.breach", back, why)) << why;
    EXPECT_EQ(back.objects[0].world[3].x, s.objects[0].world[3].x);
    EXPECT_NE(double(float(s.objects[0].world[3].x)), s.objects[0].world[3].x);
}

TEST(Package, SharedTexelsAreStoredOnceAndEmptyScenesRoundTrip) {
    Scene s;
    Texture t;
    t.name = "t";
    t.width = 2;
    t.height = 1;
    t.rgba8 = {1, 2, 3, 4, 5, 6, 7, 8};
    s.textures = {t, t};
    s.textures[1].srgb = false;
    expectRoundTrip(s, "shared");
    std::vector<uint8_t> bytes;
    std::string why;
    ASSERT_TRUE(encodePackage(s, bytes, why)) << why;
    PackageContents c;
    ASSERT_TRUE(inspectPackage(bytes.data(), bytes.size(), "shared.breach", c, why)) << why;
    ASSERT_EQ(c.sections.size(), 2u);
    EXPECT_EQ(c.sections[1].kind, package::kTexels);
    EXPECT_EQ(c.sections[1].size, 8u);
    expectRoundTrip(Scene{}, "empty");
}

TEST(Package, WritesAtomicallyAndLoadsThroughLoadScene) {
    TempDir d;
    Scene s;
    ASSERT_TRUE(loadScene("synthetic:objects=50,meshes=3,seed=2", s).ok);
    const std::string path = d.file("s.breach");
    std::string why;
    ASSERT_TRUE(writePackage(s, path, why)) << why;
    ASSERT_TRUE(writePackage(s, path, why)) << why; // over an existing file
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(d.path)) files += e.is_regular_file();
    EXPECT_EQ(files, 1u) << "no temporary file is left behind";
    Scene back;
    const ImportResult r = loadScene(path, back);
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(back.source, path);
    expectScenesEqual(s, back);
    EXPECT_FALSE(writePackage(s, d.file("no/such/dir/s.breach"), why));
    EXPECT_EQ(why.rfind(d.file("no/such/dir/s.breach") + ": cannot write: ", 0), 0u) << why;
}

namespace {

// The mapping tests' setup: s written as a package at path, the file's bytes read back into file (the tests compare
// addresses with them), then the package loaded from the file into a Scene handed to inspect(const Scene&), which
// keeps what is to outlive that Scene: it is gone when inspect returns.
template <class Inspect>
void loadFromTheMapping(const Scene& s, const std::string& path, std::vector<uint8_t>& file, Inspect inspect) {
    std::string why;
    ASSERT_TRUE(writePackage(s, path, why) && platform::readWholeFile(path, 1 << 20, file, why)) << why;
    Scene a;
    ASSERT_TRUE(loadPackage(path, a, why)) << why;
    inspect(a);
}

// After a borrowed block was changed: the file still holds the bytes it was written with (the mapping is private
// and read-only), and loaded from memory the caller owns, the same bytes give m, a Scene of copies.
void expectFileUnchangedAndLoadFromMemory(const std::string& path, const std::vector<uint8_t>& file, Scene& m) {
    std::string why;
    std::vector<uint8_t> after;
    ASSERT_TRUE(platform::readWholeFile(path, 1 << 20, after, why)) << why;
    EXPECT_EQ(after, file) << "the mapping is private and read-only";
    ASSERT_TRUE(loadPackageFromMemory(file.data(), file.size(), fs::path(path).filename().string(), m, why)) << why;
}

} // namespace

// loadPackage hands texels out of the file mapping (no copy); from memory the caller owns, it copies. A borrowed
// texture outlives the Scene it came from, and changing it changes a copy, never the file or the other Scene.
TEST(Package, TexelsAreBorrowedFromTheMappingAndCopiedOnChange) {
    TempDir d;
    Scene s;
    Texture t;
    t.name = "t";
    t.width = 2;
    t.height = 2;
    t.rgba8 = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16};
    t.mips = {40, 41, 42, 43};
    s.textures = {t};
    const std::string path = d.file("t.breach");
    Texture kept;
    auto inspect = [&](const Scene& a) {
        ASSERT_EQ(a.textures.size(), 1u);
        EXPECT_TRUE(a.textures[0].rgba8.borrowed());
        EXPECT_TRUE(a.textures[0].mips.borrowed());
        EXPECT_TRUE(a.textures[0].rgba8 == t.rgba8);
        EXPECT_TRUE(a.textures[0].mips == t.mips);
        kept = a.textures[0];
    };
    std::vector<uint8_t> file;
    ASSERT_NO_FATAL_FAILURE(loadFromTheMapping(s, path, file, inspect));
    // The Scene and its own reference to the mapping are gone; kept's keep it alive (ASan would see a dangling read).
    EXPECT_TRUE(kept.rgba8 == t.rgba8);
    EXPECT_TRUE(kept.mips == t.mips);
    Texture changed = kept;
    changed.rgba8.owned()[0] = 99;
    EXPECT_FALSE(changed.rgba8.borrowed());
    EXPECT_EQ(changed.rgba8[0], 99);
    EXPECT_EQ(kept.rgba8[0], 1) << "the change went to a copy";

    Scene m;
    ASSERT_NO_FATAL_FAILURE(expectFileUnchangedAndLoadFromMemory(path, file, m));
    EXPECT_FALSE(m.textures[0].rgba8.borrowed()) << "memory the caller owns is copied";
    EXPECT_TRUE(m.textures[0].rgba8 == t.rgba8);
}

TEST(Package, RefusesAFifoWithoutBlockingAndMissingFiles) {
    TempDir d;
    const std::string fifo = d.file("fifo.breach");
    Scene s;
    std::string why;
    if (breach::test::makeFifo(fifo)) {
        ASSERT_TRUE(loadScene("synthetic:objects=5,meshes=1", s).ok);
        const auto t0 = std::chrono::steady_clock::now();
        EXPECT_FALSE(loadPackage(fifo, s, why));
        EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
        EXPECT_EQ(why, fifo + ": file: not a regular file");
        EXPECT_TRUE(isEmpty(s));
    } else {
        EXPECT_FALSE(breach::test::kHaveFifos) << "mkfifo failed";
    }
    const ImportResult r = loadScene(d.file("missing.breach"), s);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, d.file("missing.breach") + ": file: cannot open: No such file or directory");
    EXPECT_TRUE(isEmpty(s));
}

TEST(Package, DumpPrintsTheJsonNamingEveryMeshAndObject) {
#ifndef BREACH_CONDITION_EXE
    GTEST_SKIP() << "breach-condition is not built here (no meshoptimizer)";
#else
    TempDir d;
    const std::string exe = BREACH_CONDITION_EXE;
    for (const std::string& spec : {std::string("synthetic:objects=40,meshes=4,seed=3,lights=2"),
                                   ifExists("/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf"),
                                   std::string(BREACH_SOURCE_DIR) + "/assets/scenes/shadow-box.gltf"}) {
        if (spec.empty()) continue;
        SCOPED_TRACE(spec);
        const std::string pkg = d.file("x.breach"), out = d.file("dump.json"), err = d.file("dump.err");
        ASSERT_EQ(std::system((exe + " '" + spec + "' -o " + pkg + " --quiet").c_str()), 0);
        ASSERT_EQ(std::system((exe + " --dump " + pkg + " >" + out + " 2>" + err).c_str()), 0);
        std::ifstream in(out);
        const json doc = json::parse(in);
        Scene s;
        ASSERT_TRUE(loadScene(spec, s).ok);
        ASSERT_EQ(doc["meshes"].size(), s.meshes.size());
        ASSERT_EQ(doc["objects"].size(), s.objects.size());
        for (size_t i = 0; i < s.meshes.size(); ++i) EXPECT_EQ(doc["meshes"][i]["name"], s.meshes[i].name);
        for (size_t i = 0; i < s.objects.size(); ++i) EXPECT_EQ(doc["objects"][i]["name"], s.objects[i].name);
        EXPECT_EQ(doc["breach_package"], 2);
        std::ifstream e(err);
        const std::string table((std::istreambuf_iterator<char>(e)), {});
        EXPECT_NE(table.find("JSON"), std::string::npos) << table;
        EXPECT_NE(table.find("POS3"), std::string::npos) << table;
    }
    // A damaged package: one line on stderr, exit code 2, nothing on stdout.
    const std::string bad = d.file("bad.breach"), out = d.file("out"), err = d.file("err");
    writeBytes(bad, {'B', 'R', 'E', 'A', 'C', 'H'});
    EXPECT_EQ(WEXITSTATUS(std::system((exe + " --dump " + bad + " >" + out + " 2>" + err).c_str())), 2);
    std::ifstream e(err);
    const std::string line((std::istreambuf_iterator<char>(e)), {});
    EXPECT_EQ(line, "error: " + bad + ": file: 6 bytes, shorter than the 24-byte header\n");
    EXPECT_EQ(fs::file_size(out), 0u);
#endif
}

// ---- damaged packages -------------------------------------------------------------------------------------------

namespace {

// A small valid scene with every kind of thing: two meshes (one with normals and UVs, one with a LOD level), a
// texture, two materials, three objects, a point and a spot light, a camera.
Scene smallScene() {
    Scene s;
    s.source = "small";
    Mesh a;
    a.name = "triangle";
    a.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    a.normals = {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}};
    a.uvs = {{0, 0}, {1, 0}, {0, 1}};
    a.indices = {0, 1, 2};
    a.material = 0;
    computeBounds(a);
    Mesh b;
    b.name = "quad";
    b.positions = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}};
    b.indices = {0, 1, 2, 0, 2, 3};
    b.lods = {MeshLod{{0, 1, 2}, 0.25f}}; // one coarser level, so that the seeds hold a chain
    computeBounds(b);
    s.meshes = {a, b};
    Texture t;
    t.name = "checker";
    t.width = 2;
    t.height = 2;
    t.rgba8 = {255, 255, 255, 255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 255};
    s.textures = {t};
    Material m0;
    m0.name = "textured";
    m0.baseColorTexture = 0;
    Material m1;
    m1.name = "plain";
    m1.baseColor = {0.5f, 0.25f, 1.0f, 1.0f};
    m1.alphaMode = AlphaMode::Mask;
    s.materials = {m0, m1};
    for (uint32_t i = 0; i < 3; ++i) {
        Object o;
        o.name = "object" + std::to_string(i);
        o.mesh = i % 2;
        o.material = i % 2;
        o.world[3] = glm::dvec4(double(i) * 3.0, 0.5, -1.0, 1.0);
        s.objects.push_back(o);
    }
    Light p;
    p.name = "lamp";
    p.type = LightType::Point;
    p.position = {1, 2, 3};
    p.range = 10;
    Light spot;
    spot.name = "spot";
    spot.type = LightType::Spot;
    spot.innerCone = 0.2f;
    spot.outerCone = 0.5f;
    s.lights = {p, spot};
    Camera c;
    c.name = "camera";
    c.position = {0, 1, 5};
    s.cameras = {c};
    // Pool words as breach-condition stores them: the triangle's UVs as unorm16 (a 2x2 texture), the quad without.
    encodePoolVertices(s, VertexFormat::Packed);
    return s;
}

std::vector<uint8_t> smallPackage() {
    std::vector<uint8_t> b;
    std::string why;
    EXPECT_TRUE(encodePackage(smallScene(), b, why)) << why;
    return b;
}

uint32_t get32(const std::vector<uint8_t>& b, size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, b.data() + at, 4);
    return v;
}
uint64_t get64(const std::vector<uint8_t>& b, size_t at) {
    uint64_t v = 0;
    std::memcpy(&v, b.data() + at, 8);
    return v;
}
void put16(std::vector<uint8_t>& b, size_t at, uint16_t v) { std::memcpy(b.data() + at, &v, 2); }
void put32(std::vector<uint8_t>& b, size_t at, uint32_t v) { std::memcpy(b.data() + at, &v, 4); }
void put64(std::vector<uint8_t>& b, size_t at, uint64_t v) { std::memcpy(b.data() + at, &v, 8); }
size_t entry(size_t i) { return package::kHeaderBytes + package::kSectionEntryBytes * i; }

// The sections of a package, to edit and assemble again (an independent writer: fixes sizes, offsets and CRCs).
struct Parts {
    std::vector<std::pair<uint32_t, std::vector<uint8_t>>> sections;
    std::vector<uint8_t>& of(uint32_t kind) {
        for (auto& [k, b] : sections)
            if (k == kind) return b;
        throw std::runtime_error("no such section");
    }
    json doc() { return json::parse(of(package::kJson)); }
    void setDoc(const json& j) { setJson(j.dump()); }
    void setJson(const std::string& text) { of(package::kJson).assign(text.begin(), text.end()); }
};

Parts split(const std::vector<uint8_t>& b) {
    Parts p;
    for (uint32_t i = 0; i < get32(b, 12); ++i)
        p.sections.emplace_back(get32(b, entry(i)), std::vector<uint8_t>(b.begin() + long(get64(b, entry(i) + 8)),
                                                                       b.begin() + long(get64(b, entry(i) + 8) + get64(b, entry(i) + 16))));
    return p;
}

std::vector<uint8_t> assemble(const Parts& p) {
    auto align = [](uint64_t v) { return (v + 15) / 16 * 16; };
    uint64_t offset = align(package::kHeaderBytes + package::kSectionEntryBytes * p.sections.size());
    std::vector<uint64_t> starts;
    for (auto& [k, bytes] : p.sections) {
        offset = align(offset);
        starts.push_back(offset);
        offset += bytes.size();
    }
    std::vector<uint8_t> out(offset, 0);
    std::memcpy(out.data(), "BREACHPK", 8);
    put32(out, 8, package::kVersion);
    put32(out, 12, uint32_t(p.sections.size()));
    put64(out, 16, offset);
    for (size_t i = 0; i < p.sections.size(); ++i) {
        const auto& [kind, bytes] = p.sections[i];
        put32(out, entry(i), kind);
        put64(out, entry(i) + 8, starts[i]);
        put64(out, entry(i) + 16, bytes.size());
        put32(out, entry(i) + 24, package::crc32(bytes.data(), bytes.size()));
        if (!bytes.empty()) std::memcpy(out.data() + starts[i], bytes.data(), bytes.size());
    }
    return out;
}

// Edits the JSON document and assembles again.
std::vector<uint8_t> withDoc(const std::function<void(json&)>& edit) {
    Parts p = split(smallPackage());
    json j = p.doc();
    edit(j);
    p.setDoc(j);
    return assemble(p);
}

struct Damaged {
    std::string name;      // tests/corpus/package/<name>.breach
    std::vector<uint8_t> bytes;
    std::string why;       // the message after "<file>: "
};

// The file's size and its header: magic, version, section count.
void addHeaderCases(const std::vector<uint8_t>& good, std::vector<Damaged>& d) {
    auto truncated = [&](size_t n) { return std::vector<uint8_t>(good.begin(), good.begin() + long(n)); };
    const size_t size = good.size();
    d.push_back({"empty", {}, "file: 0 bytes, shorter than the 24-byte header"});
    d.push_back({"truncated_in_header", truncated(20), "file: 20 bytes, shorter than the 24-byte header"});
    d.push_back({"truncated_in_table", truncated(100),
                 "header: the header says " + std::to_string(size) + " bytes, the file has 100 (truncated)"});
    d.push_back({"truncated_in_json", truncated(1000),
                 "header: the header says " + std::to_string(size) + " bytes, the file has 1000 (truncated)"});
    d.push_back({"truncated_by_one", truncated(size - 1),
                 "header: the header says " + std::to_string(size) + " bytes, the file has " + std::to_string(size - 1) + " (truncated)"});
    {
        // Truncated and the header's file size edited to match: the last section now runs past the end.
        std::vector<uint8_t> b = truncated(size - 8);
        put64(b, 16, size - 8);
        const uint32_t n = get32(b, 12);
        d.push_back({"truncated_size_patched", b,
                     "sections[" + std::to_string(n - 1) + "] (NAME): offset " + std::to_string(get64(b, entry(n - 1) + 8)) +
                         " + size " + std::to_string(get64(b, entry(n - 1) + 16)) + " runs past the end of the file (" +
                         std::to_string(size - 8) + " bytes)"});
    }
    {
        std::vector<uint8_t> b = good;
        b[0] = 'X';
        d.push_back({"wrong_magic", b, "header: not a breach package (the magic is not BREACHPK)"});
    }
    {
        std::vector<uint8_t> b = good;
        put32(b, 8, 1);
        d.push_back({"wrong_version", b, "header: version 1 is not supported (this build reads version 2)"});
    }
    {
        std::vector<uint8_t> b = good;
        put32(b, 12, 0);
        d.push_back({"no_sections", b, "header: 0 sections, expected 1..64"});
        put32(b, 12, 1000000);
        d.push_back({"absurd_section_count", b, "header: 1000000 sections, expected 1..64"});
    }
}

// Where the section table puts the sections: in the file, in order, apart, aligned.
void addSectionPlacementCases(const std::vector<uint8_t>& good, std::vector<Damaged>& d) {
    const size_t size = good.size();
    {
        std::vector<uint8_t> b = good;
        put64(b, entry(1) + 8, 1ull << 62);
        d.push_back({"section_out_of_range", b,
                     "sections[1] (POS3): offset 4611686018427387904 + size " + std::to_string(get64(good, entry(1) + 16)) +
                         " runs past the end of the file (" + std::to_string(size) + " bytes)"});
    }
    {
        std::vector<uint8_t> b = good;
        put64(b, entry(1) + 16, UINT64_MAX - 15); // offset + size wraps around
        d.push_back({"section_size_wraps", b,
                     "sections[1] (POS3): offset " + std::to_string(get64(good, entry(1) + 8)) + " + size 18446744073709551600 "
                     "runs past the end of the file (" + std::to_string(size) + " bytes)"});
    }
    {
        std::vector<uint8_t> b = good; // NRM3 starts inside POS3
        put64(b, entry(2) + 8, get64(good, entry(1) + 8) + 16);
        d.push_back({"overlapping_sections", b,
                     "sections[2] (NRM3): offset " + std::to_string(get64(good, entry(1) + 8) + 16) +
                         " overlaps sections[1] (POS3), which ends at " +
                         std::to_string(get64(good, entry(1) + 8) + get64(good, entry(1) + 16)) +
                         " (sections are in increasing offset, without overlap)"});
    }
    {
        std::vector<uint8_t> b = good; // the JSON section placed over the header
        put64(b, entry(0) + 8, 0);
        d.push_back({"section_over_table", b,
                     "sections[0] (JSON): offset 0 overlaps the section table, which ends at " +
                         std::to_string(entry(get32(good, 12))) + " (sections are in increasing offset, without overlap)"});
    }
    {
        std::vector<uint8_t> b = good;
        put64(b, entry(1) + 8, get64(good, entry(1) + 8) + 4);
        d.push_back({"section_misaligned", b,
                     "sections[1] (POS3): offset " + std::to_string(get64(good, entry(1) + 8) + 4) + " is not a multiple of 16"});
    }
}

// The sections' bytes and kinds: checksums, reserved fields, required and duplicate kinds, element sizes,
// padding.
void addSectionCases(const std::vector<uint8_t>& good, std::vector<Damaged>& d) {
    {
        std::vector<uint8_t> b = good;
        const size_t at = get64(good, entry(1) + 8) + 5; // a byte of POS3
        b[at] ^= 0x40;
        d.push_back({"bad_checksum", b,
                     "sections[1] (POS3): CRC-32 of the bytes is 0x" + [&] {
                         char h[16];
                         std::snprintf(h, sizeof h, "%08x", package::crc32(b.data() + get64(b, entry(1) + 8), get64(b, entry(1) + 16)));
                         return std::string(h);
                     }() + ", the section table says 0x" + [&] {
                         char h[16];
                         std::snprintf(h, sizeof h, "%08x", get32(good, entry(1) + 24));
                         return std::string(h);
                     }()});
    }
    {
        std::vector<uint8_t> b = good;
        put32(b, entry(1) + 28, 7);
        d.push_back({"reserved_not_zero", b, "sections[1] (POS3): reserved field is 0x00000007, not 0"});
    }
    {
        Parts p = split(good);
        p.sections.emplace_back(package::fourcc("MIPS"), std::vector<uint8_t>{1, 2, 3});
        std::vector<uint8_t> b = assemble(p);
        const size_t last = p.sections.size() - 1;
        put32(b, entry(last) + 4, package::kFlagRequired);
        d.push_back({"unknown_required_section", b,
                     "sections[" + std::to_string(last) + "] (MIPS): section kind is marked required and is unknown to this build"});
    }
    {
        Parts p = split(good);
        p.sections.erase(p.sections.begin());
        d.push_back({"no_json_section", assemble(p), "sections: no JSON section"});
    }
    {
        Parts p = split(good);
        p.sections.push_back(p.sections[1]);
        d.push_back({"duplicate_section", assemble(p),
                     "sections[" + std::to_string(p.sections.size() - 1) + "] (POS3): a second POS3 section (sections[1] is one)"});
    }
    {
        Parts p = split(good);
        p.of(package::kPositions).push_back(0);
        d.push_back({"section_size_not_elements", assemble(p),
                     "sections[1] (POS3): size " + std::to_string(p.of(package::kPositions).size()) +
                         " is not a multiple of 12-byte elements"});
    }
    {
        std::vector<uint8_t> b = good; // a byte in the padding between JSON and POS3
        const uint64_t jsonEnd = get64(good, entry(0) + 8) + get64(good, entry(0) + 16);
        if (jsonEnd % 16 != 0) {
            b[jsonEnd] = 1;
            d.push_back({"padding_not_zero", b, "sections[1] (POS3): padding byte " + std::to_string(jsonEnd) + " before the section is not 0"});
        }
    }
}

// The JSON document's syntax and schema: keys, nesting, version, types.
void addJsonCases(const std::vector<uint8_t>& good, std::vector<Damaged>& d) {
    {
        Parts p = split(good);
        std::string text(p.of(package::kJson).begin(), p.of(package::kJson).end());
        text.insert(text.size() - 1, ",");
        p.setJson(text);
        d.push_back({"json_syntax_error", assemble(p), ""}); // nlohmann's text: filled in below
    }
    d.push_back({"json_unknown_key", withDoc([](json& j) { j["meshes"][1]["lod"] = 1; }),
                 "meshes[1].lod: unknown key (expected name, material, vertex_count, index_count, positions, normals, uvs, "
                 "uvs1, colors, indices, index_size, bounds, sphere, lods, pool, topology)"});
    d.push_back({"json_unknown_top_key", withDoc([](json& j) { j["animations"] = json::array(); }),
                 "animations: unknown key (expected breach_package, source, meshes, materials, textures, object_count, lights, "
                 "cameras)"});
    {
        Parts p = split(good);
        std::string text(p.of(package::kJson).begin(), p.of(package::kJson).end());
        text.insert(1, "\"source\":\"twice\",");
        p.setJson(text);
        d.push_back({"json_duplicate_key", assemble(p), "source: duplicate key"});
    }
    {
        Parts p = split(good);
        p.setJson(std::string(100, '[') + std::string(100, ']'));
        d.push_back({"json_nested_deep", assemble(p), "json: nested deeper than 64 levels at byte 64"});
    }
    d.push_back({"json_wrong_version", withDoc([](json& j) { j["breach_package"] = 1; }),
                 "breach_package: 1 is not supported (this build reads version 2)"});
    d.push_back({"json_wrong_type", withDoc([](json& j) { j["meshes"][0]["index_size"] = "2"; }),
                 "meshes[0].index_size: expected an integer 0..4"});
    d.push_back({"index_size_bad", withDoc([](json& j) { j["meshes"][0]["index_size"] = 3; }),
                 "meshes[0].index_size: 3 is not 2 or 4"});
    d.push_back({"index16_too_many_vertices", withDoc([](json& j) { j["meshes"][0]["vertex_count"] = 70000; }),
                 "meshes[0].index_size: 2-byte indices for 70000 vertices (at most 65536)"});
    d.push_back({"json_missing_key", withDoc([](json& j) { j["materials"][0].erase("roughness"); }),
                 "materials[0].roughness: required property missing"});
}

// The meshes: their ranges in the vertex and index sections, their values, their material.
void addMeshCases(const std::vector<uint8_t>& good, std::vector<Damaged>& d) {
    {
        Parts p = split(good);
        std::vector<uint8_t>& idx = p.of(package::kIndices16); // both meshes are small: u16 indices
        idx[2] = 3; // the triangle's second index: it has 3 vertices
        idx[3] = 0;
        d.push_back({"index_past_vertex_count", assemble(p), "meshes[0].indices: index 3 at 1 >= vertex count 3"});
    }
    d.push_back({"mesh_range_past_section", withDoc([](json& j) { j["meshes"][1]["positions"] = 4; }),
                 "meshes[1].positions: vertices 4..4+4 run past POS3 (7 vertices)"});
    d.push_back({"mesh_ranges_overclaim", withDoc([](json& j) { j["meshes"][1]["positions"] = 0; j["meshes"][1]["vertex_count"] = 6; }),
                 "meshes[1].positions: the meshes claim more vertices than POS3 holds (7)"});
    d.push_back({"mesh_normals_past_section", withDoc([](json& j) { j["meshes"][1]["normals"] = 0; }),
                 "meshes[1].normals: normals 0..0+4 run past NRM3 (3 normals)"});
    d.push_back({"index_count_not_triangles", withDoc([](json& j) { j["meshes"][1]["index_count"] = 5; }),
                 "meshes[1].index_count: 5 is not a multiple of 3"});
    d.push_back({"topology_unknown", withDoc([](json& j) { j["meshes"][0]["topology"] = "triangles"; }),
                 "meshes[0].topology: \"triangles\" is not \"lines\" or \"points\""});
    d.push_back({"topology_not_text", withDoc([](json& j) { j["meshes"][0]["topology"] = 2; }),
                 "meshes[0].topology: expected a string"});
    d.push_back({"lines_odd_index_count", withDoc([](json& j) { j["meshes"][0]["topology"] = "lines"; }),
                 "meshes[0].index_count: 3 is not a multiple of 2"});
    d.push_back({"lines_with_lods", withDoc([](json& j) { j["meshes"][1]["topology"] = "lines"; }),
                 "meshes[1].lods: LOD levels on lines"});
    {
        Parts p = split(good);
        std::vector<uint8_t>& pos = p.of(package::kPositions);
        const float inf = INFINITY;
        std::memcpy(pos.data() + 12 * 4 + 4, &inf, 4); // quad vertex 1, y
        d.push_back({"position_not_finite", assemble(p), "meshes[1].positions: element 1 is not finite"});
    }
    d.push_back({"bounds_not_finite_as_float", withDoc([](json& j) { j["meshes"][0]["bounds"]["max"][1] = 1e39; }),
                 "meshes[0].bounds.max: value 1 is not finite as a float"});
    d.push_back({"mesh_material_out_of_range", withDoc([](json& j) { j["meshes"][0]["material"] = 9; }),
                 "meshes[0].material: index 9 >= material count 2"});
    d.push_back({"absurd_vertex_count", withDoc([](json& j) { j["meshes"][0]["vertex_count"] = uint64_t(1) << 62; }),
                 "meshes[0].vertex_count: 4611686018427387904 is over the limit of 4294967295"});
    d.push_back({"absurd_first_vertex", withDoc([](json& j) { j["meshes"][0]["positions"] = UINT64_MAX; }),
                 "meshes[0].positions: vertices 18446744073709551615..18446744073709551615+3 run past POS3 (7 vertices)"});
}

// The meshes' LOD chains.
void addLodCases(const std::vector<uint8_t>& good, std::vector<Damaged>& d) {
    // The quad's LOD chain: one level of 3 indices after its 6 in IDX2 (the triangle's 3, the quad's 6, then these 3).
    d.push_back({"lod_unknown_key", withDoc([](json& j) { j["meshes"][1]["lods"][0]["vertices"] = 3; }),
                 "meshes[1].lods[0].vertices: unknown key (expected indices, index_count, error)"});
    d.push_back({"lods_empty", withDoc([](json& j) { j["meshes"][1]["lods"] = json::array(); }),
                 "meshes[1].lods: empty (a mesh without levels leaves the key out)"});
    d.push_back({"lods_too_many", withDoc([](json& j) {
                     for (int k = 0; k < 16; ++k) j["meshes"][1]["lods"].push_back(j["meshes"][1]["lods"][0]);
                 }),
                 "meshes[1].lods: 17 elements, over the limit of 16"});
    d.push_back({"lod_index_count_not_triangles", withDoc([](json& j) { j["meshes"][1]["lods"][0]["index_count"] = 4; }),
                 "meshes[1].lods[0].index_count: 4 is not a multiple of 3"});
    d.push_back({"lod_not_coarser", withDoc([](json& j) { j["meshes"][1]["lods"][0]["index_count"] = 6; }),
                 "meshes[1].lods[0].index_count: 6 is not less than the 6 of the level before"});
    d.push_back({"lod_empty_level", withDoc([](json& j) { j["meshes"][1]["lods"][0]["index_count"] = 0; }),
                 "meshes[1].lods[0].index_count: 0 (a level has at least one triangle)"});
    d.push_back({"lod_error_negative", withDoc([](json& j) { j["meshes"][1]["lods"][0]["error"] = -0.5; }),
                 "meshes[1].lods[0].error: is negative"});
    d.push_back({"lod_error_not_finite_as_float", withDoc([](json& j) { j["meshes"][1]["lods"][0]["error"] = 1e39; }),
                 "meshes[1].lods[0].error: expected a number, finite as a float"});
    d.push_back({"lod_error_decreasing", withDoc([](json& j) {
                     json second = j["meshes"][1]["lods"][0];
                     second["error"] = 0.125;
                     j["meshes"][1]["lods"].push_back(second);
                 }),
                 "meshes[1].lods[1].error: 0.125 is less than the 0.25 of the level before"});
    d.push_back({"lod_range_past_section", withDoc([](json& j) { j["meshes"][1]["lods"][0]["indices"] = 10; }),
                 "meshes[1].lods[0].indices: indices 10..10+3 run past IDX2 (12 indices)"});
    {
        // Every range inside IDX2 (the level points at the triangle's indices) but more claimed than it holds.
        Parts p = split(good);
        json j = p.doc();
        j["meshes"][1]["lods"][0]["indices"] = 0;
        p.setDoc(j);
        p.of(package::kIndices16).resize(9 * 2);
        d.push_back({"lod_ranges_overclaim", assemble(p), "meshes[1].lods[0].indices: the meshes claim more indices than IDX2 holds (9)"});
    }
    {
        Parts p = split(good);
        put16(p.of(package::kIndices16), 2 * 10, 4); // the level's second index: the quad has 4 vertices
        d.push_back({"lod_index_past_vertex_count", assemble(p), "meshes[1].lods[0].indices: index 4 at 1 >= vertex count 4"});
    }
}

// The objects: their records (OBJS), names (NAME) and count.
void addObjectCases(const std::vector<uint8_t>& good, std::vector<Damaged>& d) {
    {
        Parts p = split(good);
        const double nan = NAN;
        std::memcpy(p.of(package::kObjects).data() + 144 + 16 + 8 * 5, &nan, 8); // object 1, world[5]
        d.push_back({"world_not_finite", assemble(p), "objects[1].world: value 5 is not finite"});
    }
    auto objectEdit = [&](const char* name, size_t object, size_t field, uint32_t value, const std::string& why) {
        Parts p = split(good);
        put32(p.of(package::kObjects), object * 144 + field * 4, value);
        d.push_back({name, assemble(p), why});
    };
    objectEdit("object_mesh_out_of_range", 1, 0, 2, "objects[1].mesh: index 2 >= mesh count 2");
    objectEdit("object_material_out_of_range", 1, 1, 0xFFFFFFFFu, "objects[1].material: index 4294967295 >= material count 2");
    objectEdit("object_reserved_not_zero", 2, 3, 1, "objects[2]: reserved field is 0x00000001, not 0");
    objectEdit("object_name_past_section", 2, 2, 100, "objects[2].name: 100 bytes at 14 run past NAME (21 bytes)");
    objectEdit("object_names_short", 2, 2, 1, "objects: the names take 15 bytes, NAME holds 21");
    d.push_back({"object_count_mismatch", withDoc([](json& j) { j["object_count"] = 4; }),
                 "object_count: 4 objects, OBJS holds 3"});
    {
        Parts p = split(good);
        p.of(package::kNames)[7] = 0xC0; // "object0": an overlong two-byte form
        d.push_back({"object_name_not_utf8", assemble(p), "objects[1].name: not UTF-8"});
    }
    {
        Parts p = split(good);
        p.of(package::kObjects).resize(144 * 3 - 8);
        d.push_back({"objects_not_records", assemble(p), "sections[" + std::to_string(p.sections.size() - 2) +
                                                             "] (OBJS): size 424 is not a multiple of 144-byte elements"});
    }
}

// Materials, textures, lights and cameras (edits of the JSON document only).
void addMaterialTextureLightCameraCases(const std::vector<uint8_t>& /*good*/, std::vector<Damaged>& d) {
    d.push_back({"material_texture_out_of_range", withDoc([](json& j) { j["materials"][0]["normal_texture"] = 1; }),
                 "materials[0].normal_texture: index 1 >= texture count 1"});
    d.push_back({"material_roughness_out_of_range", withDoc([](json& j) { j["materials"][1]["roughness"] = 1.5; }),
                 "materials[1].roughness: must be in 0..1"});
    d.push_back({"absurd_texture_size", withDoc([](json& j) { j["textures"][0]["width"] = 1000000; }),
                 "textures[0].width: 1000000 is over the limit of 16384"});
    d.push_back({"texture_bytes_mismatch", withDoc([](json& j) { j["textures"][0]["texel_bytes"] = 15; }),
                 "textures[0].texel_bytes: 15 != the 16 bytes of 1 rgba8 level(s) of 2x2"});
    d.push_back({"texture_levels_partial", withDoc([](json& j) { j["textures"][0]["levels"] = 3; }),
                 "textures[0].levels: 3 is neither 1 nor the whole chain of 2 levels"});
    d.push_back({"texture_past_section", withDoc([](json& j) { j["textures"][0]["texel_offset"] = 8; }),
                 "textures[0]: texels 8+16 run past TEXL (16 bytes)"});
    d.push_back({"texture_bad_wrap", withDoc([](json& j) { j["textures"][0]["wrap_s"] = 7; }),
                 "textures[0].wrap_s: 7 is not one of 33071, 33648, 10497"});
    d.push_back({"light_bad_type", withDoc([](json& j) { j["lights"][0]["type"] = "area"; }),
                 "lights[0].type: 'area' is not directional, point or spot"});
    d.push_back({"spot_cones_reversed", withDoc([](json& j) { j["lights"][1]["inner_cone"] = 0.6; }),
                 "lights[1]: needs 0 <= inner_cone < outer_cone <= pi/2"});
    d.push_back({"camera_znear_zero", withDoc([](json& j) { j["cameras"][0]["znear"] = 0; }), "cameras[0].znear: must be > 0"});
    d.push_back({"absurd_light_count", withDoc([](json& j) {
                     json many = json::array();
                     for (int i = 0; i < 70000; ++i) many.push_back(0);
                     j["lights"] = many;
                 }),
                 "lights: 70000 elements, over the limit of 65536"});
}

// The meshes' stored pool words (VTXW, UVSW) against the meshes.
void addPoolCases(const std::vector<uint8_t>& good, std::vector<Damaged>& d) {
    // The meshes' pool words (VTXW: the triangle's 3 x 4 words, then the quad's 4 x 4; UVSW: the triangle's 3 codes).
    d.push_back({"pool_unknown_key", withDoc([](json& j) { j["meshes"][0]["pool"]["stride"] = 4; }),
                 "meshes[0].pool.stride: unknown key (expected format, vertex_words, uv_format, uv_words, uv_offset, uv_step, "
                 "uv1_format, uv1_words, uv1_offset, uv1_step, color_format, color_words)"});
    d.push_back({"pool_bad_format", withDoc([](json& j) { j["meshes"][0]["pool"]["format"] = "half"; }),
                 "meshes[0].pool.format: 'half' is not packed or float32"});
    d.push_back({"pool_bad_uv_format", withDoc([](json& j) { j["meshes"][0]["pool"]["uv_format"] = "half2"; }),
                 "meshes[0].pool.uv_format: 'half2' is not none, unorm16 or float2"});
    d.push_back({"pool_words_past_section", withDoc([](json& j) { j["meshes"][0]["pool"]["vertex_words"] = 20; }),
                 "meshes[0].pool.vertex_words: words 20..20+12 run past VTXW (28 words)"});
    d.push_back({"pool_float32_words_past_section", withDoc([](json& j) { j["meshes"][1]["pool"]["format"] = "float32"; }),
                 "meshes[1].pool.vertex_words: words 12..12+24 run past VTXW (28 words)"});
    d.push_back({"pool_float2_words_past_section", withDoc([](json& j) {
                     json& p = j["meshes"][0]["pool"];
                     p["uv_format"] = "float2";
                     p.erase("uv_offset");
                     p.erase("uv_step");
                 }),
                 "meshes[0].pool.uv_words: words 0..0+6 run past UVSW (3 words)"});
    d.push_back({"pool_uv_stream_missing", withDoc([](json& j) {
                     json& p = j["meshes"][0]["pool"];
                     p["uv_format"] = "none";
                     p.erase("uv_words");
                     p.erase("uv_offset");
                     p.erase("uv_step");
                 }),
                 "meshes[0].pool: uv format: none for a mesh with UVs"});
    d.push_back({"pool_uv_words_for_none", withDoc([](json& j) { j["meshes"][1]["pool"]["uv_words"] = 0; }),
                 "meshes[1].pool.uv_words: present for uv_format none"});
    d.push_back({"pool_uv_step_not_power_of_two", withDoc([](json& j) { j["meshes"][0]["pool"]["uv_step"][1] = 0.0001; }),
                 "meshes[0].pool: uv decode: offset must be finite (|offset| <= 2^100) and step a power of two in [2^-40, 2^64]"});
    d.push_back({"pool_uv_offset_missing", withDoc([](json& j) { j["meshes"][0]["pool"].erase("uv_offset"); }),
                 "meshes[0].pool.uv_offset: required property missing"});
    {
        Parts p = split(good);
        put32(p.of(package::kPoolVertices), (12 + 4 * 2 + 1) * 4, 0x3F800000u); // the quad's vertex 2, y: 1 instead of 2
        d.push_back({"pool_position_not_the_meshes", assemble(p), "meshes[1].pool: vertex words: vertex 2's position is not the mesh's"});
    }
    {
        Parts p = split(good);
        put32(p.of(package::kPoolVertices), (4 * 1 + 3) * 4, encodeOctahedral({0, 1, 0})); // the triangle's vertex 1
        d.push_back({"pool_normal_not_the_meshes", assemble(p),
                     "meshes[0].pool: vertex words: vertex 1's normal is more than 0.1 degrees from the mesh's"});
    }
    {
        Parts p = split(good);
        put32(p.of(package::kPoolUvs), 2 * 4, 5u); // the triangle's vertex 2: (0, 1) coded as u = 5 steps, v = 0
        d.push_back({"pool_uv_not_the_meshes", assemble(p),
                     "meshes[0].pool: uv words: vertex 2's UV decodes more than half a step from the mesh's"});
    }
}

// Every damaged package, each with the one-line message it is refused with, grouped by what is damaged.
std::vector<Damaged> damagedPackages() {
    using AddCases = void (*)(const std::vector<uint8_t>& good, std::vector<Damaged>& d);
    const AddCases groups[] = {addHeaderCases, addSectionPlacementCases, addSectionCases, addJsonCases, addMeshCases,
                               addLodCases, addObjectCases, addMaterialTextureLightCameraCases, addPoolCases};
    const std::vector<uint8_t> good = smallPackage();
    std::vector<Damaged> d;
    for (AddCases add : groups) add(good, d);
    return d;
}

std::string corpusDir() { return std::string(BREACH_SOURCE_DIR) + "/tests/corpus/package"; }

} // namespace

TEST(Package, TheSmallSceneIsValid) {
    const std::vector<uint8_t> b = smallPackage();
    Scene s;
    std::string why;
    ASSERT_TRUE(loadPackageFromMemory(b.data(), b.size(), "small.breach", s, why)) << why;
    expectScenesEqual(smallScene(), s);
    // The test's own assembler writes what the package writer writes: the damaged cases differ only where edited.
    EXPECT_TRUE(assemble(split(b)) == b);
    // A section kind this build does not know, not marked required: skipped (a later slice's optional data).
    Parts p = split(b);
    p.sections.emplace_back(package::fourcc("LOD1"), std::vector<uint8_t>{9, 9, 9});
    const std::vector<uint8_t> extra = assemble(p);
    Scene e;
    ASSERT_TRUE(loadPackageFromMemory(extra.data(), extra.size(), "extra.breach", e, why)) << why;
    expectScenesEqual(smallScene(), e);
}

TEST(Package, RejectsEveryDamagedPackageWithItsOneLineMessage) {
    TempDir d;
    for (Damaged& c : damagedPackages()) {
        SCOPED_TRACE(c.name);
        const std::string path = d.file(c.name + ".breach");
        writeBytes(path, c.bytes);
        Scene s;
        ASSERT_TRUE(loadScene("synthetic:objects=3,meshes=1", s).ok); // something to be cleared
        std::string why;
        EXPECT_FALSE(loadPackage(path, s, why));
        EXPECT_TRUE(isEmpty(s)) << "the scene must be left empty";
        EXPECT_EQ(why.find('\n'), std::string::npos);
        if (c.name == "json_syntax_error") {
            EXPECT_EQ(why.rfind(path + ": json: parse error at line 1, column ", 0), 0u) << why;
            EXPECT_NE(why.find("syntax error while parsing object key"), std::string::npos) << why;
        } else {
            EXPECT_EQ(why, path + ": " + c.why);
        }
        // loadScene says the same.
        const ImportResult r = loadScene(path, s);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.error, why);
        EXPECT_TRUE(isEmpty(s));
    }
}

// tests/corpus/package/*.breach are the bytes above (fuzz seeds, and files a user can try); regenerate with
// BREACH_WRITE_PACKAGE_CORPUS=1 after a deliberate format change. The large case (absurd_light_count) is left out.
TEST(Package, CorpusFilesAreTheDamagedPackages) {
    const char* write = std::getenv("BREACH_WRITE_PACKAGE_CORPUS");
    const bool regenerate = write && std::string(write) == "1";
    std::vector<Damaged> cases = damagedPackages();
    Damaged valid{"valid_small", smallPackage(), ""};
    cases.push_back(valid);
    size_t checked = 0;
    for (const Damaged& c : cases) {
        if (c.bytes.size() > 16384) continue;
        const std::string path = corpusDir() + "/" + c.name + ".breach";
        if (regenerate) {
            fs::create_directories(corpusDir());
            writeBytes(path, c.bytes);
        }
        EXPECT_TRUE(readBytes(path) == c.bytes) << path << " differs from the case it holds (regenerate it)";
        ++checked;
    }
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(corpusDir())) files += e.path().extension() == ".breach";
    EXPECT_EQ(files, checked) << "a file in " << corpusDir() << " is not one of the cases";
}

// The checksum against the standard check value and against the byte-at-a-time definition, at every alignment and
// length around the 8-byte step of the fast loop, and chained (crc32(b, crc32(a)) == crc32(a + b)).
TEST(Package, Crc32MatchesTheDefinition) {
    const char* check = "123456789";
    EXPECT_EQ(package::crc32(reinterpret_cast<const uint8_t*>(check), 9), 0xCBF43926u);
    auto slow = [](const uint8_t* p, size_t n) {
        uint32_t c = 0xFFFFFFFFu;
        for (size_t i = 0; i < n; ++i) {
            c ^= p[i];
            for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        }
        return ~c;
    };
    std::vector<uint8_t> bytes(300);
    uint32_t x = 12345;
    for (uint8_t& b : bytes) b = uint8_t((x = x * 1664525u + 1013904223u) >> 24);
    for (size_t start = 0; start < 9; ++start)
        for (size_t n = 0; n + start <= bytes.size(); n += 7)
            ASSERT_EQ(package::crc32(bytes.data() + start, n), slow(bytes.data() + start, n)) << start << " " << n;
    EXPECT_EQ(package::crc32(bytes.data() + 100, 200, package::crc32(bytes.data(), 100)), package::crc32(bytes.data(), 300));
}

// Indices are stored in 2 bytes where the mesh has at most 65536 vertices and in 4 above; both read back exactly.
// Points and lines (with and without normals) beside triangles: stored with their topology, read back exactly,
// conditioned (geometry optimisation and --simplify-lods work on triangles) without a change to their indices.
TEST(Package, RoundTripsPointsAndLinesAndConditionsAroundThem) {
    Scene s;
    ASSERT_TRUE(loadScene("synthetic:objects=6,meshes=2,seed=4", s).ok);
    Mesh lines, points;
    lines.name = "lines";
    lines.topology = Topology::Lines;
    points.name = "points";
    points.topology = Topology::Points;
    for (int k = 0; k < 12; ++k) {
        lines.positions.push_back({float(k), float(k * k % 5), 0.0f});
        lines.normals.push_back({0.0f, 0.0f, 1.0f});
        points.positions.push_back({float(k % 4), float(k / 4), 1.0f});
        points.indices.push_back(uint32_t(11 - k));
    }
    for (uint32_t k = 0; k + 1 < 12; ++k) lines.indices.insert(lines.indices.end(), {k, k + 1});
    for (Mesh* m : {&lines, &points}) {
        m->material = 0;
        computeBounds(*m);
        Object o;
        o.name = m->name;
        o.mesh = uint32_t(s.meshes.size());
        s.meshes.push_back(*m);
        s.objects.push_back(o);
    }
    expectRoundTrip(s, "points-and-lines");
    if (!geometryConditioningAvailable())
        GTEST_SKIP() << "round trip checked; no meshoptimizer in this build, so no conditioning to try";
    Scene conditioned = s;
    conditionGeometry(conditioned);
    LodOptions lods;
    lods.levels = 2;
    const LodStats stats = buildLods(conditioned, lods);
    EXPECT_GT(stats.meshesWithLods, 0u) << "the triangles got levels";
    expectRoundTrip(conditioned, "points-and-lines-conditioned");
    for (const Mesh* want : {&lines, &points}) {
        const auto it = std::find_if(conditioned.meshes.begin(), conditioned.meshes.end(),
                                     [&](const Mesh& m) { return m.name == want->name; });
        ASSERT_NE(it, conditioned.meshes.end()) << want->name;
        EXPECT_EQ(it->topology, want->topology);
        EXPECT_EQ(it->indices, want->indices) << want->name << ": conditioning reordered what it does not optimise";
        EXPECT_TRUE(it->lods.empty()) << want->name;
    }
}

TEST(Package, StoresU16IndicesWhereAMeshAllowsThemAndU32Above) {
    Scene s;
    Mesh small, big;
    small.name = "small";
    big.name = "big";
    for (uint32_t i = 0; i < 65536; ++i) small.positions.push_back({float(i), 0, 0});
    for (uint32_t i = 0; i < 65537; ++i) big.positions.push_back({float(i), 1, 0});
    small.indices = {0, 65535, 1};
    big.indices = {0, 65536, 1};
    computeBounds(small);
    computeBounds(big);
    s.meshes = {small, big};
    s.materials.resize(1);
    std::vector<uint8_t> b;
    std::string why;
    ASSERT_TRUE(encodePackage(s, b, why)) << why;
    const Parts p = split(b);
    std::map<uint32_t, size_t> sizes;
    for (const auto& [kind, bytes] : p.sections) sizes[kind] = bytes.size();
    EXPECT_EQ(sizes[package::kIndices16], 6u);
    EXPECT_EQ(sizes[package::kIndices], 12u);
    Scene back;
    ASSERT_TRUE(loadPackageFromMemory(b.data(), b.size(), "u16.breach", back, why)) << why;
    ASSERT_EQ(back.meshes.size(), 2u);
    EXPECT_EQ(back.meshes[0].indices, small.indices);
    EXPECT_EQ(back.meshes[1].indices, big.indices);
}

// breach-condition's options as a user runs them: --no-optimize --no-dedup stores the imported scene exactly; the
// default conditions it (meshes merged or reordered, the same triangles drawn) and says so one line per step on a
// non-terminal stderr; --textures base stores level 0 only and the loader makes the same chains; --textures none
// stores no textures and no references to them; a bad value is one line and exit 2.
TEST(Package, ConditionOptionsDoWhatTheySay) {
#ifndef BREACH_CONDITION_EXE
    GTEST_SKIP() << "breach-condition is not built here (no meshoptimizer)";
#else
    TempDir d;
    const std::string exe = BREACH_CONDITION_EXE;
    const std::string spec = ifExists("/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf");
    if (spec.empty()) GTEST_SKIP() << "BoxTextured.gltf (assimp-testmodels) is not on this machine";
    auto readText = [](const std::string& path) {
        std::ifstream in(path);
        return std::string((std::istreambuf_iterator<char>(in)), {});
    };
    auto condition = [&](const std::string& args, const std::string& pkg) {
        const std::string err = pkg + ".err";
        const int rc = std::system((exe + " '" + spec + "' -o " + pkg + " " + args + " >" + pkg + ".out 2>" + err).c_str());
        return std::make_pair(WEXITSTATUS(rc), readText(err));
    };
    Scene imported;
    ASSERT_TRUE(loadScene(spec, imported).ok);
    ASSERT_FALSE(imported.textures.empty());
    ASSERT_TRUE(hasMipChain(imported.textures[0]) && !imported.textures[0].mips.empty());

    const std::string plain = d.file("plain.breach");
    ASSERT_EQ(condition("--no-optimize --no-dedup", plain).first, 0);
    Scene s;
    ASSERT_TRUE(loadScene(plain, s).ok);
    imported.source = s.source;
    Scene importedFloat = imported;
    encodePoolVertices(importedFloat, VertexFormat::Float32); // the default --vertex-format
    expectScenesEqual(importedFloat, s);
    const std::string narrow = d.file("packed.breach");
    ASSERT_EQ(condition("--no-optimize --no-dedup --vertex-format packed", narrow).first, 0);
    Scene w;
    ASSERT_TRUE(loadScene(narrow, w).ok);
    Scene importedPacked = imported;
    encodePoolVertices(importedPacked, VertexFormat::Packed);
    importedPacked.source = w.source;
    expectScenesEqual(importedPacked, w);
    const auto [badFormat, badFormatErr] = condition("--vertex-format half", d.file("half.breach"));
    EXPECT_EQ(badFormat, 2);
    EXPECT_EQ(badFormatErr, "error: --vertex-format: expected packed or float32\n");

    const std::string conditioned = d.file("conditioned.breach");
    const auto [rc, err] = condition("", conditioned);
    ASSERT_EQ(rc, 0) << err;
    for (const char* step : {"  import ", "  geometry ", "  vertices ", "  encode ", "  verify ", "  write "})
        EXPECT_NE(err.find(step), std::string::npos) << step << err;
    EXPECT_EQ(err.find('\r'), std::string::npos) << "no progress bar redraws when stderr is not a terminal";
    EXPECT_NE(readText(conditioned + ".out").find("ACMR"), std::string::npos);
    Scene c;
    ASSERT_TRUE(loadScene(conditioned, c).ok);
    EXPECT_EQ(c.triangleCount(), imported.triangleCount());
    EXPECT_LE(c.meshes.size(), imported.meshes.size());

    const std::string base = d.file("base.breach");
    ASSERT_EQ(condition("--textures base", base).first, 0);
    std::vector<uint8_t> bytes = readBytes(base);
    PackageContents contents;
    std::string why;
    ASSERT_TRUE(inspectPackage(bytes.data(), bytes.size(), base, contents, why)) << why;
    EXPECT_EQ(json::parse(contents.json)["textures"][0]["levels"], 1);
    Scene b;
    ASSERT_TRUE(loadScene(base, b).ok);
    ASSERT_EQ(b.textures.size(), c.textures.size());
    for (size_t i = 0; i < b.textures.size(); ++i) EXPECT_TRUE(b.textures[i].mips == c.textures[i].mips) << i;

    const std::string none = d.file("none.breach");
    ASSERT_EQ(condition("--textures none", none).first, 0);
    Scene n;
    ASSERT_TRUE(loadScene(none, n).ok);
    EXPECT_TRUE(n.textures.empty());
    for (const Material& m : n.materials)
        EXPECT_TRUE(m.baseColorTexture < 0 && m.normalTexture < 0 && m.emissiveTexture < 0 && m.metallicRoughnessTexture < 0);

    const auto [bad, badErr] = condition("--textures lots", d.file("bad.breach"));
    EXPECT_EQ(bad, 2);
    EXPECT_EQ(badErr, "error: --textures: expected mips, base or none\n");
    EXPECT_FALSE(fs::exists(d.file("bad.breach")));
#endif
}

// Pool words (breach-condition --vertex-format) round-trip exactly in both formats, on scenes whose meshes take every
// UV stream (none, unorm16, float2: the milk truck's atlas needs float2 for some meshes); the writer refuses words that
// disagree with the floats, as the reader would.
TEST(Package, RoundTripsPoolWordsInBothFormats) {
    std::vector<NamedScene> scenes;
    for (const NamedScene& n : testScenes())
        if (!n.spec.empty() && (n.name == "synthetic-2000x10" || n.name == "box-textured" || n.name == "cesium-milk-truck" ||
                                n.name == "mixed-uvs"))
            scenes.push_back(n);
    ASSERT_GE(scenes.size(), 1u);
    std::set<UvFormat> uvFormats;
    for (const NamedScene& n : scenes) {
        for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
            Scene s = load(n);
            encodePoolVertices(s, f);
            for (const Mesh& m : s.meshes) {
                ASSERT_TRUE(m.poolVertices);
                EXPECT_EQ(checkPoolVertices(m), "");
                uvFormats.insert(m.poolVertices->uv.format);
            }
            expectRoundTrip(s, n.name + "-" + vertexFormatName(f));
        }
    }
    EXPECT_TRUE(uvFormats.count(UvFormat::Float2) && uvFormats.count(UvFormat::Unorm16)) << "both UV streams were stored";

    Scene s = smallScene();
    std::vector<uint8_t> bytes;
    std::string why;
    Scene moved = s;
    moved.meshes[1].positions[2].x += 1.0f; // the floats changed, the words did not
    EXPECT_FALSE(encodePackage(moved, bytes, why));
    EXPECT_EQ(why, "package: meshes[1].pool: vertex words: vertex 2's position is not the mesh's");
    Scene cut = s;
    cut.meshes[0].poolVertices->uvWords.resize(8);
    EXPECT_FALSE(encodePackage(cut, bytes, why));
    EXPECT_EQ(why, "package: meshes[0].pool: uv words: 8 bytes, not the 12 of 3 vertices");
}

// LOD chains (buildLods) round-trip exactly, in IDX2 after a small mesh's level 0 and in IDX4 after a large one's.
TEST(Package, RoundTripsLodChainsExactly) {
    if (!geometryConditioningAvailable()) GTEST_SKIP() << "no meshoptimizer in this build: no LOD chains to make";
    Scene s;
    ASSERT_TRUE(loadScene("synthetic:objects=40,meshes=6,seed=4", s).ok);
    Mesh big; // more than 65536 vertices: u32 indices, its levels too
    const uint32_t n = 260;
    for (uint32_t y = 0; y <= n; ++y)
        for (uint32_t x = 0; x <= n; ++x) big.positions.emplace_back(float(x), std::sin(float(x) * 0.05f) * std::cos(float(y) * 0.05f) * 8.0f, float(y));
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            const uint32_t a = y * (n + 1) + x;
            big.indices.insert(big.indices.end(), {a, a + n + 1, a + 1, a + 1, a + n + 1, a + n + 2});
        }
    big.name = "big";
    computeBounds(big);
    ASSERT_GT(big.positions.size(), package::kMaxIndex16Vertices);
    s.meshes.push_back(big);
    conditionGeometry(s);
    LodOptions o;
    o.levels = 3;
    const LodStats stats = buildLods(s, o);
    ASSERT_GT(stats.meshesWithLods, 1u);
    ASSERT_FALSE(s.meshes.back().lods.empty());
    expectRoundTrip(s, "lods");
    std::vector<uint8_t> bytes;
    std::string why;
    ASSERT_TRUE(encodePackage(s, bytes, why)) << why;
    PackageContents c;
    ASSERT_TRUE(inspectPackage(bytes.data(), bytes.size(), "lods.breach", c, why)) << why;
    const json doc = json::parse(c.json);
    for (size_t i = 0; i < s.meshes.size(); ++i) {
        const json& m = doc["meshes"][i];
        EXPECT_EQ(m.contains("lods"), !s.meshes[i].lods.empty()) << i << ": the key only where there is a chain";
        if (!m.contains("lods")) continue;
        uint64_t next = m["indices"].get<uint64_t>() + m["index_count"].get<uint64_t>();
        for (const json& l : m["lods"]) { // each level right after the one before
            EXPECT_EQ(l["indices"].get<uint64_t>(), next);
            next += l["index_count"].get<uint64_t>();
        }
    }
    // A Scene breaking the chain's rules is refused by the writer, as the reader would refuse it.
    Scene bad = s;
    bad.meshes[0].lods.push_back(bad.meshes[0].lods.back());
    EXPECT_FALSE(encodePackage(bad, bytes, why));
    EXPECT_EQ(why.rfind("package: meshes[0].lods[", 0), 0u) << why;
}

// --simplify-lods N as a user runs it: every mesh carries at most N levels that load back; out of range is one line
// and exit 2.
TEST(Package, ConditionSimplifyLods) {
#ifndef BREACH_CONDITION_EXE
    GTEST_SKIP() << "breach-condition is not built here (no meshoptimizer)";
#else
    TempDir d;
    const std::string exe = BREACH_CONDITION_EXE, spec = "synthetic:objects=30,meshes=5,seed=2";
    auto run = [&](const std::string& args, const std::string& pkg) {
        const std::string err = pkg + ".err";
        const int rc = std::system((exe + " '" + spec + "' -o " + pkg + " " + args + " >" + pkg + ".out 2>" + err).c_str());
        std::ifstream in(err);
        return std::make_pair(WEXITSTATUS(rc), std::string((std::istreambuf_iterator<char>(in)), {}));
    };
    const std::string pkg = d.file("lods.breach");
    const auto [rc, err] = run("--simplify-lods 3", pkg);
    ASSERT_EQ(rc, 0) << err;
    EXPECT_NE(err.find("  lods "), std::string::npos) << err;
    std::ifstream out(pkg + ".out");
    const std::string summary((std::istreambuf_iterator<char>(out)), {});
    EXPECT_NE(summary.find("level 3"), std::string::npos) << summary;
    Scene s;
    const ImportResult r = loadScene(pkg, s);
    ASSERT_TRUE(r.ok) << r.error;
    size_t withLods = 0;
    for (const Mesh& m : s.meshes) {
        EXPECT_LE(m.lods.size(), 3u) << m.name;
        withLods += !m.lods.empty();
    }
    EXPECT_GT(withLods, 0u);
    const auto [bad, badErr] = run("--simplify-lods 99", d.file("bad.breach"));
    EXPECT_EQ(bad, 2);
    EXPECT_EQ(badErr, "error: --simplify-lods: expected a level count 0..16\n");
    EXPECT_FALSE(fs::exists(d.file("bad.breach")));
#endif
}

namespace {

// One base address B for all blocks: each block's bytes are the file's at (data - B). Candidates for B come from
// where the first block's bytes occur in the file.
void expectOneImageOfTheFile(const std::vector<const Bytes*>& blocks, const std::vector<uint8_t>& file) {
    int bases = 0;
    for (auto at = file.begin(); (at = std::search(at, file.end(), blocks[0]->begin(), blocks[0]->end())) != file.end(); ++at) {
        const uintptr_t base = uintptr_t(blocks[0]->data()) - uintptr_t(at - file.begin());
        bool all = true;
        for (const Bytes* b : blocks) {
            const uintptr_t off = uintptr_t(b->data()) - base;
            all = all && uintptr_t(b->data()) >= base && off + b->size() <= file.size() &&
                  std::memcmp(file.data() + off, b->data(), b->size()) == 0;
        }
        bases += all ? 1 : 0;
    }
    EXPECT_GE(bases, 1) << "the borrowed blocks are not one image of the file";
}

// On Linux the image is the package file mapped: every block lies in a mapping of that file (/proc/self/maps).
void expectInTheFilesMapping(const std::vector<const Bytes*>& blocks, const std::string& path) {
#ifdef __linux__
    std::ifstream maps("/proc/self/maps");
    const std::string canonical = platform::canonicalPath(path);
    std::vector<std::pair<uintptr_t, uintptr_t>> ranges;
    for (std::string line; std::getline(maps, line);) {
        if (line.size() < canonical.size() || line.compare(line.size() - canonical.size(), canonical.size(), canonical))
            continue;
        unsigned long lo = 0, hi = 0;
        if (std::sscanf(line.c_str(), "%lx-%lx", &lo, &hi) == 2) ranges.push_back({lo, hi});
    }
    ASSERT_FALSE(ranges.empty()) << canonical << " is not mapped";
    for (const Bytes* b : blocks) {
        const uintptr_t p = uintptr_t(b->data());
        EXPECT_TRUE(std::any_of(ranges.begin(), ranges.end(),
                                [&](auto r) { return p >= r.first && p + b->size() <= r.second; }))
            << "a borrowed block is outside the file's mapping";
    }
#else
    (void)blocks;
    (void)path;
#endif
}

} // namespace

// docs/package.md: "Texels and pool words are not copied": loadPackage's PoolVertices words, like its texels, borrow
// from the file mapping. Every borrowed block (both meshes' vertex words, the triangle's UV words, the texels) lies in
// one image of the file, at the place in the file that holds those bytes; on Linux that image is a mapping of the
// package file itself (/proc/self/maps names it). They outlive the Scene, copy on change (the file unchanged), and
// from memory the caller owns they are copied.
TEST(Package, PoolWordsAreBorrowedFromTheMapping) {
    TempDir d;
    const Scene s = smallScene();
    const std::string path = d.file("pool.breach");
    std::vector<uint8_t> file;
    PoolVertices kept;
    auto inspect = [&](const Scene& a) {
        ASSERT_EQ(a.meshes.size(), 2u);
        std::vector<const Bytes*> blocks;
        for (size_t i = 0; i < a.meshes.size(); ++i) {
            SCOPED_TRACE(a.meshes[i].name);
            ASSERT_TRUE(a.meshes[i].poolVertices);
            const PoolVertices& p = *a.meshes[i].poolVertices;
            EXPECT_TRUE(p.vertexWords == s.meshes[i].poolVertices->vertexWords);
            EXPECT_TRUE(p.uvWords == s.meshes[i].poolVertices->uvWords);
            ASSERT_FALSE(p.vertexWords.empty());
            EXPECT_TRUE(p.vertexWords.borrowed()) << "vertex words were copied";
            blocks.push_back(&p.vertexWords);
            if (!p.uvWords.empty()) {
                EXPECT_TRUE(p.uvWords.borrowed()) << "uv words were copied";
                blocks.push_back(&p.uvWords);
            }
        }
        ASSERT_EQ(blocks.size(), 3u) << "the triangle's UV words are stored (unorm16)";
        blocks.push_back(&a.textures[0].rgba8);
        expectOneImageOfTheFile(blocks, file);
        ASSERT_NO_FATAL_FAILURE(expectInTheFilesMapping(blocks, path));
        kept = *a.meshes[0].poolVertices;
    };
    ASSERT_NO_FATAL_FAILURE(loadFromTheMapping(s, path, file, inspect));
    // The Scene is gone; kept's words keep the mapping alive (ASan would see a dangling read).
    EXPECT_TRUE(kept.vertexWords.borrowed());
    EXPECT_TRUE(kept.vertexWords == s.meshes[0].poolVertices->vertexWords);
    PoolVertices changed = kept;
    changed.vertexWords.owned()[0] ^= 0xFF;
    EXPECT_FALSE(changed.vertexWords.borrowed());
    EXPECT_TRUE(kept.vertexWords == s.meshes[0].poolVertices->vertexWords) << "the change went to a copy";

    Scene m;
    ASSERT_NO_FATAL_FAILURE(expectFileUnchangedAndLoadFromMemory(path, file, m));
    ASSERT_TRUE(m.meshes[0].poolVertices);
    EXPECT_FALSE(m.meshes[0].poolVertices->vertexWords.borrowed()) << "memory the caller owns is copied";
    EXPECT_TRUE(m.meshes[0].poolVertices->vertexWords == s.meshes[0].poolVertices->vertexWords);
}
