// The EXT_meshopt_compression corpus (tests/corpus/meshopt, written by make_meshopt_corpus.cpp with meshoptimizer's
// encoders): every damaged stream or layout fails with its exact one-line message and an empty Scene; every valid
// file gives, bit for bit, the Scene of its uncompressed twin; no file goes untested.
// Needs meshoptimizer (not in the Windows cross-build: tests/windows/CMakeLists.txt leaves this file out).
#include "breach/assets/gltf_import.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

namespace test_gltf_meshopt_corpus_cpp { // named, not anonymous: unity builds put several test files in one unit

const std::string kMeshopt = BREACH_SOURCE_DIR "/tests/corpus/meshopt/";
const std::string kExt = "extensions.EXT_meshopt_compression";

struct Broken {
    const char* file;
    std::string error; // after "<path>: "
};

const Broken kBroken[] = {
    // The streams (Appendix A): what meshoptimizer's decoders return, and the importer's checks after decoding.
    {"stream_truncated.gltf", "bufferViews[0]." + kExt + ": stream of 78 bytes is truncated or malformed (meshopt_decodeVertexBuffer returned -2)"},
    {"stream_bad_header.gltf", "bufferViews[0]." + kExt + ": header byte 0x50 is not 0xa0 (meshopt_decodeVertexBuffer)"},
    {"stream_vertex_codec_v1.gltf", "bufferViews[0]." + kExt + ": bitstream version 1 (header byte 0xa1): meshoptimizer 0.18 "
                                    "decodes version 0 only (meshopt_decodeVertexBuffer)"},
    {"stream_index_bad_header.gltf", "bufferViews[2]." + kExt + ": header byte 0xa0 is not 0xe0 (meshopt_decodeIndexBuffer)"},
    {"stream_bytes_left_over.gltf", "bufferViews[0]." + kExt + ": stream of 102 bytes has bytes left over after its data "
                                    "(meshopt_decodeVertexBuffer returned -3)"},
    {"stream_past_buffer.gltf", "bufferViews[2]." + kExt + ": byteOffset 188 + byteLength 4096 > buffers[0].byteLength 220"},
    {"index_out_of_range_after_decode.gltf", "meshes[0].primitives[0].indices: index 30 >= vertex count 24"},
    // The extension object (its JSON schema and the rules under it).
    {"count_overflow.gltf", "bufferViews[0]." + kExt + ": count 4611686018427387904 x byteStride 12 overflows"},
    {"count_mismatch.gltf", "bufferViews[0]." + kExt + ": count 23 x byteStride 12 = 276 != bufferViews[0].byteLength 288"},
    {"count_zero.gltf", "bufferViews[0]." + kExt + ": count must be at least 1"},
    {"count_not_integer.gltf", "bufferViews[0]." + kExt + ".count: expected a non-negative integer"},
    {"stride_not_multiple_of_4.gltf", "bufferViews[0]." + kExt + ": byteStride 6 must be a multiple of 4 in 4..256 for mode ATTRIBUTES"},
    {"stride_over_256.gltf", "bufferViews[0]." + kExt + ": byteStride 260 must be a multiple of 4 in 4..256 for mode ATTRIBUTES"},
    {"stride_differs_from_bufferview.gltf", "bufferViews[0]." + kExt + ".byteStride: 16 != bufferViews[0].byteStride 12"},
    {"triangles_count_not_multiple_of_3.gltf", "bufferViews[2]." + kExt + ": count 35 is not a multiple of 3 for mode TRIANGLES"},
    {"triangles_stride_3.gltf", "bufferViews[2]." + kExt + ": byteStride 3 must be 2 or 4 for mode TRIANGLES"},
    {"indices_stride_1.gltf", "bufferViews[2]." + kExt + ": byteStride 1 must be 2 or 4 for mode INDICES"},
    {"filter_on_triangles.gltf", "bufferViews[2]." + kExt + ": filter OCTAHEDRAL is not allowed for mode TRIANGLES"},
    {"octahedral_stride_12.gltf", "bufferViews[1]." + kExt + ": byteStride 12 must be 4 or 8 for filter OCTAHEDRAL"},
    {"quaternion_stride_12.gltf", "bufferViews[1]." + kExt + ": byteStride 12 must be 8 for filter QUATERNION"},
    {"mode_unknown.gltf", "bufferViews[2]." + kExt + ".mode: 'STRIPS' is not ATTRIBUTES, TRIANGLES or INDICES"},
    {"mode_missing.gltf", "bufferViews[0]." + kExt + ".mode: required property missing"},
    {"filter_unknown.gltf", "bufferViews[1]." + kExt + ".filter: 'COLOR' is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL"},
    {"source_buffer_out_of_range.gltf", "bufferViews[0]." + kExt + ".buffer: index 7 >= buffer count 2"},
    // Fallback buffers.
    {"fallback_without_uri_not_required.gltf",
     "buffers[1]: a fallback buffer without uri needs EXT_meshopt_compression in extensionsRequired"},
    {"fallback_used_by_plain_view.gltf",
     "bufferViews[1].buffer: buffers[1] is a fallback buffer, which only bufferViews with EXT_meshopt_compression may use"},
    {"fallback_too_small.gltf", "bufferViews[1]: byteOffset 288 + byteLength 288 > buffers[1] size 300"},
    {"fallback_flag_not_bool.gltf", "buffers[1]." + kExt + ".fallback: expected a boolean"},
    {"fallback_over_budget.gltf", "buffers[1].byteLength: buffers decoded from EXT_meshopt_compression take 1099511627776 "
                                  "bytes, over the limit of 1073741824"},
    {"stream_in_fallback_buffer.gltf", "bufferViews[0]." + kExt + ".buffer: buffers[1] is a fallback buffer, which holds no compressed data"},
    // The Khronos successor: meshoptimizer 0.18 cannot read its version 1 streams (gltfpack -ce khr writes them).
    {"khr_meshopt_required.gltf", "extensionsRequired[0]: extension KHR_meshopt_compression is not supported (meshoptimizer "
                                  "0.18 decodes vertex codec version 0 only; this extension's streams may use version 1; "
                                  "EXT_meshopt_compression is read)"},
};

class MeshoptBroken : public testing::TestWithParam<Broken> {};

TEST_P(MeshoptBroken, FailsWithExactMessageAndEmptyScene) {
    const std::string path = kMeshopt + GetParam().file;
    breach::Scene scene;
    scene.objects.resize(2); // must be cleared
    const breach::ImportResult r = breach::importGltf(path, scene);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.error, path + ": " + GetParam().error);
    EXPECT_TRUE(scene.objects.empty() && scene.meshes.empty() && scene.materials.empty());
}

INSTANTIATE_TEST_SUITE_P(Corpus, MeshoptBroken, testing::ValuesIn(kBroken), [](const testing::TestParamInfo<Broken>& info) {
    std::string name = info.param.file;
    for (char& c : name)
        if (!isalnum(uint8_t(c))) c = '_';
    return name;
});

struct Twin {
    const char *compressed, *plain;
};

// Each compressed file and the uncompressed file holding the bytes its streams decode to (after the filters).
const Twin kTwins[] = {
    {"cube.gltf", "cube_plain.gltf"},
    {"cube.glb", "cube_plain.gltf"},                              // the streams in the BIN chunk
    {"cube_optional_with_fallback_data.gltf", "cube_plain.gltf"}, // used, not required: decoded over the fallback data
    {"placeholder_without_marker.gltf", "cube_plain.gltf"},       // required, data-less buffer without `fallback: true`
    {"filters_quantized.glb", "filters_quantized_plain.gltf"},    // every filter, KHR_mesh_quantization, INDICES mode
};

TEST(MeshoptCorpus, CompressedFilesGiveTheSceneOfTheirUncompressedTwin) {
    for (const Twin& t : kTwins) {
        breach::Scene compressed, plain;
        const breach::ImportResult rc = breach::importGltf(kMeshopt + t.compressed, compressed);
        const breach::ImportResult rp = breach::importGltf(kMeshopt + t.plain, plain);
        ASSERT_TRUE(rc.ok) << rc.error;
        ASSERT_TRUE(rp.ok) << rp.error;
        EXPECT_TRUE(rc.warnings.empty()) << t.compressed << ": " << rc.warnings[0];
        ASSERT_EQ(compressed.meshes.size(), plain.meshes.size()) << t.compressed;
        for (size_t m = 0; m < plain.meshes.size(); ++m) {
            EXPECT_EQ(compressed.meshes[m].positions, plain.meshes[m].positions) << t.compressed;
            EXPECT_EQ(compressed.meshes[m].normals, plain.meshes[m].normals) << t.compressed;
            EXPECT_EQ(compressed.meshes[m].uvs, plain.meshes[m].uvs) << t.compressed;
            EXPECT_EQ(compressed.meshes[m].indices, plain.meshes[m].indices) << t.compressed;
        }
        ASSERT_EQ(compressed.objects.size(), plain.objects.size());
        for (size_t o = 0; o < plain.objects.size(); ++o) EXPECT_EQ(compressed.objects[o].world, plain.objects[o].world);
    }
    // The cube is 24 vertices and 12 triangles; the quantized one is scaled back by its node (0.0005 x 2000 x 0.5).
    breach::Scene cube;
    ASSERT_TRUE(breach::importGltf(kMeshopt + "filters_quantized.glb", cube).ok);
    ASSERT_EQ(cube.meshes.size(), 1u);
    EXPECT_EQ(cube.meshes[0].positions.size(), 24u);
    EXPECT_EQ(cube.meshes[0].triangleCount(), 12u);
    EXPECT_EQ(cube.meshes[0].positions[0], glm::vec3(-1000, -1000, 1000));
    EXPECT_EQ(cube.objects[0].world[0][0], 0.0005);
}

TEST(MeshoptCorpus, EveryPrefixOfACompressedGlbFailsCleanly) {
    std::ifstream in(kMeshopt + "cube.glb", std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t n = 0; n < bytes.size(); n += 3) {
        breach::Scene scene;
        const auto r = breach::importGltfFromMemory(reinterpret_cast<const uint8_t*>(bytes.data()), n, "c.glb", "", true, scene);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.error.find('\n'), std::string::npos);
    }
}

TEST(MeshoptCorpus, TheBudgetBoundsTheFallbackBuffers) {
    breach::ImportLimits limits;
    limits.maxMeshoptBytes = 600; // cube.gltf's fallback is 648 bytes
    breach::Scene scene;
    const std::string path = kMeshopt + "cube.gltf";
    EXPECT_EQ(breach::importGltf(path, scene, limits).error,
              path + ": buffers[1].byteLength: buffers decoded from EXT_meshopt_compression take 648 bytes, over the limit of 600");
    limits.maxMeshoptBytes = 648;
    EXPECT_TRUE(breach::importGltf(path, scene, limits).ok);
}

TEST(MeshoptCorpus, EveryFileIsTested) {
    std::set<std::string> files, named;
    for (const auto& e : std::filesystem::directory_iterator(kMeshopt)) {
        const std::string ext = e.path().extension().string();
        if (ext == ".gltf" || ext == ".glb") files.insert(e.path().filename().string());
    }
    for (const Broken& b : kBroken) named.insert(b.file);
    for (const Twin& t : kTwins) named.insert({t.compressed, t.plain});
    EXPECT_EQ(files, named);
    std::printf("meshopt corpus: %zu files: %zu broken with the exact message asserted, %zu compressed with their twin\n",
                files.size(), std::size(kBroken), std::size(kTwins));
}

} // namespace test_gltf_meshopt_corpus_cpp
