// The crafted hostile corpus (tests/corpus, one file per importer rule): exact messages, empty Scene; and a count,
// made from the folder and these tables, of what the corpus holds and how each file is tested.
#include "breach/assets/gltf_import.h"

#include <gtest/gtest.h>

#include "fifo.h"

#include <set>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace {

const std::string kCorpus = BREACH_SOURCE_DIR "/tests/corpus/";

struct Hostile {
    const char* file;
    const char* error; // after "<path>: "
};

// The optional decoders' files (tests/corpus/make_compressed_corpus.py): the decoder's message where it is compiled
// in, else the refusal of the required extension (the Windows cross-build has neither library).
#define BREACH_DRACO_ERROR(message) \
    (BREACH_HAVE_DRACO ? message : "extensionsRequired[0]: extension KHR_draco_mesh_compression is not supported")
#define BREACH_WEBP_ERROR(message) (BREACH_HAVE_WEBP ? message : "extensionsRequired[0]: extension EXT_texture_webp is not supported")
#define BREACH_DRACO_PATH "meshes[0].primitives[0].extensions.KHR_draco_mesh_compression"

const Hostile kHostile[] = {
    {"glb_bin_chunk_past_eof.glb", "glb.chunks[1]: BIN chunk of 4096 bytes runs past the GLB length 816"},
    {"glb_chunk_header_truncated.glb", "glb.chunks[1]: chunk header runs past the GLB length"},
    {"glb_json_chunk_past_eof.glb", "glb.chunks[0]: JSON chunk of 4000 bytes runs past the GLB length 24"},
    {"glb_buffer_bytelength_zero.glb", "buffers[0].byteLength: must be at least 1"},
    {"json_nested_20000.gltf", "json: nested deeper than 64 levels at byte 99"},
    {"buffer_uri_directory.gltf", "buffers[0].uri: '.' is not a regular file"},
    {"uri_absolute.gltf", "buffers[0].uri: absolute path '/etc/hostname' is not allowed"},
    {"uri_dotdot.gltf", "buffers[0].uri: path '../corpus/triangle.bin' has a '..' component"},
    {"uri_percent_dotdot.gltf", "buffers[0].uri: path '../corpus/triangle.bin' has a '..' component"},
    {"uri_scheme.gltf", "buffers[0].uri: URI scheme 'https' is not allowed (only relative paths and data:)"},
    {"png_8000x8000.gltf", "images[0]: 8000x8000 decodes to 512000000 bytes, over the limit of 268435456"},
    {"png_20000x1.gltf", "images[0]: 20000x1 exceeds the texture size limit 16384"},
    {"image_bufferview_past_buffer.gltf", "images[0].bufferView: bufferViews[3] byteOffset 40 + byteLength 4000 > buffers[0] size 44"},
    {"positions_inf.gltf", "meshes[0].primitives[0].attributes.POSITION: element 1 is not finite"},
    {"index_past_vertex_count.gltf", "meshes[0].primitives[0].indices: index 7 >= vertex count 3"},
    {"bufferview_past_buffer.gltf", "bufferViews[0]: byteOffset 0 + byteLength 1000 > buffers[0] size 44"},
    {"accessor_count_2e62.gltf", "accessors[0].count: 4611686018427387904 is too large"},
    {"accessor_past_bufferview.gltf",
     "accessors[0]: byteOffset + (count - 1) * stride + element size = 40 > bufferViews[0].byteLength 36"},
    {"attribute_count_mismatch.gltf", "meshes[0].primitives[0].attributes.NORMAL: count 2 != POSITION count 3"},
    {"indices_float.gltf", "meshes[0].primitives[0].indices: must be SCALAR UNSIGNED_BYTE/SHORT/INT, got FLOAT with 1 components"},
    {"component_type_bogus.gltf", "accessors[0].componentType: 1234 is not a glTF component type"},
    {"mode_bogus.gltf", "meshes[0].primitives[0].mode: 9 is not a glTF primitive mode"},
    {"lines_odd_count.gltf", "meshes[0].primitives[0]: line list of 3 vertices is not a multiple of 2"},
    {"stride_smaller_than_element.gltf", "accessors[0]: bufferViews[0].byteStride 4 < element size 12"},
    {"sparse_negative_offset.gltf", "accessors[0].sparse.indices.byteOffset: expected an integer index 0..2147483647"},
    {"sparse_index_past_count.gltf", "accessors[0].sparse.indices: index 5 at 0 is not increasing or >= count 3"},
    {"node_cycle.gltf", "nodes[1]: node graph has a cycle (nodes[1] is its own ancestor)"},
    {"node_self_child.gltf", "nodes[0].children: nodes[0] is its own child"},
    {"node_two_parents.gltf", "nodes[2]: has two parents, nodes[0] and nodes[1]"},
    {"matrix_5_numbers.gltf", "nodes[0].matrix: has 5 numbers, expected 16"},
    {"matrix_1e39.gltf", "nodes[0].matrix: value 0 is not finite as a float"},
    {"translation_2_numbers.gltf", "nodes[0].translation: has 2 numbers, expected 3"},
    {"ref_node_mesh.gltf", "nodes[0].mesh: index 5 >= mesh count 1"},
    {"ref_node_camera.gltf", "nodes[0].camera: index 0 >= camera count 0"},
    {"ref_node_light.gltf", "nodes[0].extensions.KHR_lights_punctual.light: index 2 >= light count 0"},
    {"ref_scene_node.gltf", "scenes[0].nodes[0]: index 7 >= node count 1"},
    {"ref_default_scene.gltf", "scene: index 3 >= scene count 1"},
    {"ref_primitive_material.gltf", "meshes[0].primitives[0].material: index 4 >= material count 1"},
    {"ref_primitive_attribute.gltf", "meshes[0].primitives[0].attributes.POSITION: index 9 >= accessor count 3"},
    {"ref_primitive_indices.gltf", "meshes[0].primitives[0].indices: index 9 >= accessor count 3"},
    {"ref_accessor_bufferview.gltf", "accessors[0].bufferView: index 9 >= bufferView count 3"},
    {"ref_bufferview_buffer.gltf", "bufferViews[0].buffer: index 3 >= buffer count 2"},
    {"ref_material_texture.gltf", "materials[0].pbrMetallicRoughness.baseColorTexture.index: index 4 >= texture count 0"},
    {"ref_texture_source.gltf", "textures[0].source: index 2 >= image count 0"},
    {"ref_texture_sampler.gltf", "textures[0].sampler: index 1 >= sampler count 0"},
    {"index_too_large_for_int.gltf", "nodes[0].mesh: expected an integer index 0..2147483647"},
    {"extension_required_unsupported.gltf", "extensionsRequired[0]: extension KHR_materials_variants is not supported"},
    // Found by scripts/fuzz-long once stb_image was instrumented: memcpy to a null buffer inside stb_image 2.27.
    {"png_first_idat_empty.glb", "images[0]: PNG's first IDAT chunk is empty"},
    // stb_image quotes the raw chunk type (ESC [ 2 J) in its failure reason: escaped, not passed to the terminal.
    {"png_chunk_type_control_bytes.glb", "images[0]: decoding failed (\\x1b[2J PNG chunk not known)"},
    {"image_pnm_long_width.glb", "images[0]: not a PNG, JPEG or WebP image"},
    {"metallic_factor_out_of_range.gltf", "materials[0].pbrMetallicRoughness.metallicFactor: must be in 0..1"},
    {"roughness_factor_negative.gltf", "materials[0].pbrMetallicRoughness.roughnessFactor: must be in 0..1"},
    {"normal_scale_1e39.gltf", "materials[0].normalTexture.scale: value 0 is not finite as a float"},
    {"emissive_strength_negative.gltf",
     "materials[0].extensions.KHR_materials_emissive_strength.emissiveStrength: must be a finite number >= 0"},
    {"texture_transform_offset_arity.gltf",
     "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform.offset: must be an array of 2 "
     "numbers"},
    {"texture_transform_rotation_1e39.gltf",
     "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform.rotation: must be a finite "
     "number"},
    {"texture_transform_texcoord_negative.gltf",
     "materials[0].pbrMetallicRoughness.baseColorTexture.extensions.KHR_texture_transform.texCoord: must be an integer "
     ">= 0"},
    {"color0_vec2.gltf", "meshes[0].primitives[0].attributes.COLOR_0: must be VEC3 or VEC4 FLOAT or normalized "
                         "UNSIGNED_BYTE/SHORT, got FLOAT with 2 components"},
    {"color0_ubyte_not_normalized.gltf", "meshes[0].primitives[0].attributes.COLOR_0: must be VEC3 or VEC4 FLOAT or "
                                         "normalized UNSIGNED_BYTE/SHORT, got UNSIGNED_BYTE with 4 components"},
    {"color0_count_mismatch.gltf", "meshes[0].primitives[0].attributes.COLOR_0: count 2 != POSITION count 3"},
    {"color0_nan.gltf", "meshes[0].primitives[0].attributes.COLOR_0: element 1 is not finite"},
    {"texcoord1_vec3.gltf", "meshes[0].primitives[0].attributes.TEXCOORD_1: must be VEC2 FLOAT or normalized "
                            "UNSIGNED_BYTE/SHORT, got FLOAT with 3 components"},
    {"occlusion_strength_out_of_range.gltf", "materials[0].occlusionTexture.strength: must be in 0..1"},
    {"material_ior_below_one.gltf", "materials[0].extensions.KHR_materials_ior.ior: must be 0 or >= 1"},
    {"material_ior_1e39.gltf", "materials[0].extensions.KHR_materials_ior.ior: must be a finite number"},
    {"material_ior_not_object.gltf", "materials[0].extensions.KHR_materials_ior: expected an object"},
    {"material_specular_factor_negative.gltf",
     "materials[0].extensions.KHR_materials_specular.specularFactor: must be in 0..1"},
    {"material_specular_color_negative.gltf",
     "materials[0].extensions.KHR_materials_specular.specularColorFactor[1]: must be >= 0"},
    {"material_clearcoat_factor_above_one.gltf",
     "materials[0].extensions.KHR_materials_clearcoat.clearcoatFactor: must be in 0..1"},
    {"material_clearcoat_texture_index.gltf",
     "materials[0].extensions.KHR_materials_clearcoat.clearcoatTexture.index: texture 4 does not exist (1 textures)"},
    {"material_clearcoat_normal_scale_1e39.gltf",
     "materials[0].extensions.KHR_materials_clearcoat.clearcoatNormalTexture.scale: must be a finite number"},
    {"draco_truncated.gltf", BREACH_DRACO_ERROR(BREACH_DRACO_PATH ": draco: Failed to decode point attributes.")},
    {"draco_attribute_id_missing.gltf",
     BREACH_DRACO_ERROR(BREACH_DRACO_PATH ": attribute POSITION: unique id 7 is not in the draco stream")},
    {"draco_count_mismatch.gltf",
     BREACH_DRACO_ERROR(BREACH_DRACO_PATH ": attribute POSITION: the draco stream has 3 points, accessors[0].count is 4")},
    {"draco_type_mismatch.gltf",
     BREACH_DRACO_ERROR(BREACH_DRACO_PATH ": attribute NORMAL: decodes to 3 x FLOAT, accessors[1] is 2 x FLOAT")},
    {"draco_index_past_vertex_count.gltf", BREACH_DRACO_ERROR(BREACH_DRACO_PATH ": index 7 >= vertex count 3 (triangle 0)")},
    {"draco_indices_count_mismatch.gltf",
     BREACH_DRACO_ERROR(BREACH_DRACO_PATH ": the draco stream has 1 triangles (3 indices), accessors[2].count is 6")},
    {"draco_point_cloud.gltf",
     BREACH_DRACO_ERROR(BREACH_DRACO_PATH ": the draco stream is not a triangle mesh (geometry type 0)")},
    {"draco_bufferview_out_of_range.gltf", BREACH_DRACO_ERROR(BREACH_DRACO_PATH ".bufferView: index 3 >= bufferView count 1")},
    {"draco_attribute_not_in_primitive.gltf",
     BREACH_DRACO_ERROR(BREACH_DRACO_PATH ".attributes.TEXCOORD_0: is not an attribute of the primitive")},
    // Found by fuzz_draco on draco's own source, instrumented: 110 bytes for which draco 1.5.5 allocates 3.8 GB.
    {"draco_declared_faces_huge.gltf",
     BREACH_DRACO_ERROR(BREACH_DRACO_PATH ": the draco stream declares 320017171 triangles, more than the 1 its accessors "
                                          "describe")},
    {"webp_truncated.gltf", BREACH_WEBP_ERROR("images[0]: WebP decoding failed (bitstream error)")},
    // WebP's largest size, one colour: a file of 1.4 KB refused from its header before 1 GiB is decoded.
    {"webp_16383x16383.gltf", BREACH_WEBP_ERROR("images[0]: 16383x16383 decodes to 1073610756 bytes, over the limit of 268435456")},
};

class HostileFile : public testing::TestWithParam<Hostile> {};

TEST_P(HostileFile, FailsWithExactMessageAndEmptyScene) {
    const std::string path = kCorpus + GetParam().file;
    breach::Scene scene;
    scene.objects.resize(3); // must be cleared, not left half-written
    const breach::ImportResult r = breach::importGltf(path, scene);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, path + ": " + GetParam().error);
    EXPECT_TRUE(scene.objects.empty() && scene.meshes.empty() && scene.materials.empty() && scene.textures.empty());
}

INSTANTIATE_TEST_SUITE_P(Corpus, HostileFile, testing::ValuesIn(kHostile), [](const testing::TestParamInfo<Hostile>& info) {
    std::string name = info.param.file;
    for (char& c : name)
        if (!isalnum(uint8_t(c))) c = '_';
    return name;
});

// Files of the corpus that the dedicated tests below read (hostile ones, and valid ones they compare with).
const char* const kDedicatedHostile[] = {"image_uri_fifo.gltf"};
const char* const kValidOrRepaired[] = {"missing_normals.gltf", "triangle.gltf", "triangle.glb",
                                        "uri_percent_encoded_ok.gltf", "no_scenes.gltf", "textured_triangle.glb",
                                        "pbr_textures.glb", "lights_punctual.gltf", // these two: test_gltf_materials.cpp
                                        "draco_triangle.gltf", "webp_texture.gltf",  // test_gltf_draco/_webp.cpp
                                        "vertex_attributes.gltf",                    // test_vertex_attributes.cpp
                                        "material_extensions.glb"}; // test_gltf_material_extensions.cpp, test_package.cpp

TEST(GltfCorpus, EveryFileIsTestedAndTheCountIsPrinted) {
    // The count the README and the notes quote comes from here, not from a hand count.
    std::set<std::string> files;
    ASSERT_TRUE(std::filesystem::is_directory(kCorpus));
    for (const auto& e : std::filesystem::directory_iterator(kCorpus)) {
        std::string n = e.path().filename().string();
        if (n.size() > 5 && (n.substr(n.size() - 5) == ".gltf" || n.substr(n.size() - 4) == ".glb")) files.insert(n);
    }
    std::set<std::string> named;
    for (const Hostile& h : kHostile) named.insert(h.file);
    const size_t exact = named.size();
    for (const char* f : kDedicatedHostile) named.insert(f);
    for (const char* f : kValidOrRepaired) named.insert(f);
    for (const std::string& f : files) EXPECT_TRUE(named.count(f)) << f << " is in tests/corpus but no test reads it";
    for (const std::string& f : named) EXPECT_TRUE(files.count(f)) << f << " is named by a test but not in tests/corpus";
    std::printf("corpus: %zu glTF files: %zu hostile with the exact message asserted, %zu hostile with a dedicated "
                "test, %zu valid or repaired\n",
                files.size(), exact, std::size(kDedicatedHostile), std::size(kValidOrRepaired));
}

TEST(GltfCorpus, ImageUriNamingAFifoIsRejectedWithoutHanging) {
    if (!breach::test::kHaveFifos) GTEST_SKIP() << "no FIFOs on this system";
    const std::string dir = breach::test::makeTempFolder("breach-fifo");
    ASSERT_FALSE(dir.empty());
    const std::string gltf = std::string(dir) + "/image_uri_fifo.gltf", fifo = std::string(dir) + "/fifo.png";
    {
        std::ifstream in(kCorpus + "image_uri_fifo.gltf", std::ios::binary);
        std::ofstream out(gltf, std::ios::binary);
        out << in.rdbuf();
    }
    ASSERT_TRUE(breach::test::makeFifo(fifo));
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(gltf, scene);
    EXPECT_EQ(r.error, gltf + ": images[0].uri: 'fifo.png' is not a regular file");
    EXPECT_TRUE(scene.objects.empty());
    std::filesystem::remove_all(dir);
}

TEST(GltfCorpus, MainFileThatIsAFifoIsRejected) {
    if (!breach::test::kHaveFifos) GTEST_SKIP() << "no FIFOs on this system";
    const std::string dir = breach::test::makeTempFolder("breach-fifo");
    ASSERT_FALSE(dir.empty());
    const std::string fifo = std::string(dir) + "/scene.gltf";
    ASSERT_TRUE(breach::test::makeFifo(fifo));
    breach::Scene scene;
    EXPECT_EQ(breach::importGltf(fifo, scene).error, fifo + ": file: not a regular file");
    std::filesystem::remove_all(dir);
}

TEST(GltfCorpus, MissingNormalsAreGeneratedWithAWarning) {
    const std::string path = kCorpus + "missing_normals.gltf";
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(path, scene);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], path + ": meshes[0].primitives[0].attributes: NORMAL missing; flat normals generated");
    ASSERT_EQ(scene.meshes.size(), 1u);
    ASSERT_EQ(scene.meshes[0].normals.size(), 3u);
    for (const glm::vec3& n : scene.meshes[0].normals) EXPECT_EQ(n, glm::vec3(0, 0, 1)); // triangle in the z = 0 plane, CCW
}

TEST(GltfCorpus, TextAndBinaryTriangleGiveTheSameScene) {
    breach::Scene text, binary, encoded;
    ASSERT_TRUE(breach::importGltf(kCorpus + "triangle.gltf", text).ok);
    ASSERT_TRUE(breach::importGltf(kCorpus + "triangle.glb", binary).ok);
    const breach::ImportResult r = breach::importGltf(kCorpus + "uri_percent_encoded_ok.gltf", encoded); // "tri%61ngle.bin"
    ASSERT_TRUE(r.ok) << r.error;
    for (const breach::Scene* s : {&binary, &encoded}) {
        ASSERT_EQ(s->meshes.size(), 1u);
        EXPECT_EQ(s->meshes[0].positions, text.meshes[0].positions);
        EXPECT_EQ(s->meshes[0].indices, text.meshes[0].indices);
        EXPECT_EQ(s->materials[0].baseColor, glm::vec4(1, 0.5f, 0.25f, 1));
    }
    EXPECT_EQ(text.source, kCorpus + "triangle.gltf");
}

TEST(GltfCorpus, InMemoryInputMayNotReachFiles) {
    std::ifstream in(kCorpus + "uri_percent_encoded_ok.gltf", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltfFromMemory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(),
                                                                "mem.gltf", "", false, scene);
    EXPECT_EQ(r.error, "mem.gltf: buffers[0].uri: external file 'triangle.bin' is not allowed for in-memory input");
}

TEST(GltfCorpus, TruncatedInputsNeverCrash) {
    // Every prefix of a valid GLB: each must fail cleanly (the fuzzer explores further).
    std::ifstream in(kCorpus + "triangle.glb", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t n = 0; n < bytes.size(); n += 7) {
        breach::Scene scene;
        const auto r = breach::importGltfFromMemory(reinterpret_cast<const uint8_t*>(bytes.data()), n, "t.glb", "", true, scene);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.error.find('\n'), std::string::npos);
    }
}

} // namespace

namespace {

TEST(GltfCorpus, NoScenesInstantiatesEveryRootNodeWithAWarning) {
    const std::string path = kCorpus + "no_scenes.gltf";
    breach::Scene scene;
    const breach::ImportResult r = breach::importGltf(path, scene);
    ASSERT_TRUE(r.ok) << r.error;
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], path + ": scenes: no scenes: every root node is instantiated");
    EXPECT_EQ(scene.objects.size(), 1u);
}

} // namespace
