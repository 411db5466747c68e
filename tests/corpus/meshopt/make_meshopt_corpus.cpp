// Writes the EXT_meshopt_compression corpus (tests/corpus/meshopt/README.md) next to itself, and the fuzz seeds of
// fuzz_meshopt (tests/fuzz/seeds-meshopt/). The streams are made by meshoptimizer's own encoders, so this is C++,
// not Python like ../make_corpus.py; the output is deterministic for one meshoptimizer version (0.18 wrote the
// committed files), and the files are committed so tests need no generator. Build and run from the repository root:
//   c++ -std=c++17 -O1 tests/corpus/meshopt/make_meshopt_corpus.cpp -lmeshoptimizer -o /tmp/make-meshopt-corpus
//   /tmp/make-meshopt-corpus tests/corpus/meshopt tests/fuzz/seeds-meshopt
#include <meshoptimizer.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

using nlohmann::json;
using Bytes = std::vector<uint8_t>;

namespace {

std::string outDir, seedDir;

std::string base64(const Bytes& in) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (size_t i = 0; i < in.size(); i += 3) {
        const uint32_t n = uint32_t(in[i]) << 16 | (i + 1 < in.size() ? uint32_t(in[i + 1]) << 8 : 0) |
                           (i + 2 < in.size() ? in[i + 2] : 0);
        out += k[n >> 18 & 63];
        out += k[n >> 12 & 63];
        out += i + 1 < in.size() ? k[n >> 6 & 63] : '=';
        out += i + 2 < in.size() ? k[n & 63] : '=';
    }
    return out;
}

std::string dataUri(const Bytes& b) { return "data:application/octet-stream;base64," + base64(b); }

void writeFile(const std::string& path, const Bytes& bytes) {
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}

template <typename T>
Bytes bytesOf(const std::vector<T>& v) {
    Bytes b(v.size() * sizeof(T));
    std::memcpy(b.data(), v.data(), b.size());
    return b;
}

void pad4(Bytes& b) { b.resize((b.size() + 3) & ~size_t(3), 0); }

// A unit cube, 24 vertices (flat faces), 12 triangles, in the order meshoptimizer's encoders like best.
struct Cube {
    std::vector<float> positions, normals, uvs; // 3, 3 and 2 floats per vertex
    std::vector<uint16_t> indices;
};

Cube cube() {
    Cube c;
    const int axes[6][3] = {{0, 1, 2}, {0, 1, 2}, {1, 2, 0}, {1, 2, 0}, {2, 0, 1}, {2, 0, 1}};
    for (int f = 0; f < 6; ++f) {
        const float s = f % 2 ? -1.0f : 1.0f;
        const int* a = axes[f];
        const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (int k = 0; k < 4; ++k) {
            float p[3], n[3] = {0, 0, 0};
            p[a[0]] = corners[k][0] * s * 0.5f;
            p[a[1]] = corners[k][1] * 0.5f;
            p[a[2]] = s * 0.5f;
            n[a[2]] = s;
            c.positions.insert(c.positions.end(), p, p + 3);
            c.normals.insert(c.normals.end(), n, n + 3);
            c.uvs.insert(c.uvs.end(), {(corners[k][0] + 1) * 0.5f, (corners[k][1] + 1) * 0.5f});
        }
        const uint16_t b = uint16_t(f * 4);
        c.indices.insert(c.indices.end(), {b, uint16_t(b + 1), uint16_t(b + 2), b, uint16_t(b + 2), uint16_t(b + 3)});
    }
    return c;
}

Bytes encodeVertices(const Bytes& data, size_t stride) {
    Bytes out(meshopt_encodeVertexBufferBound(data.size() / stride, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), data.data(), data.size() / stride, stride));
    return out;
}

Bytes encodeTriangles(const std::vector<uint32_t>& indices) {
    Bytes out(meshopt_encodeIndexBufferBound(indices.size(), 65536));
    out.resize(meshopt_encodeIndexBuffer(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

// What a TRIANGLES stream decodes to: the same triangles, some starting at another corner (the codec rotates them),
// so the plain twins hold the decoded indices.
template <typename T>
Bytes decodedTriangles(const Bytes& stream, size_t count) {
    std::vector<T> out(count);
    if (meshopt_decodeIndexBuffer(out.data(), count, stream.data(), stream.size()) != 0) std::abort();
    Bytes b(count * sizeof(T));
    std::memcpy(b.data(), out.data(), b.size());
    return b;
}

Bytes encodeSequence(const std::vector<uint32_t>& indices) {
    Bytes out(meshopt_encodeIndexSequenceBound(indices.size(), 65536));
    out.resize(meshopt_encodeIndexSequence(out.data(), out.size(), indices.data(), indices.size()));
    return out;
}

// One compressed view: the stream (in buffers[0]) and the plain bytes it decodes to (in the fallback buffer).
struct View {
    Bytes stream, plain;
    size_t stride;
    std::string mode, filter;
    int target; // 34962 vertices, 34963 indices, 0 none
};

// The document: buffers[0] the streams, buffers[1] the data-less fallback, one bufferView per View.
struct Doc {
    json gltf;
    Bytes streams;
    std::vector<size_t> streamOffset; // of each view's stream in `streams`
};

Doc build(const std::vector<View>& views, json accessors, json primitive) {
    Doc d;
    json bufferViews = json::array();
    uint64_t plainOffset = 0;
    for (const View& v : views) {
        d.streamOffset.push_back(d.streams.size());
        json ext = {{"buffer", 0}, {"byteOffset", d.streams.size()}, {"byteLength", v.stream.size()},
                    {"byteStride", v.stride}, {"count", v.plain.size() / v.stride}, {"mode", v.mode}};
        if (!v.filter.empty()) ext["filter"] = v.filter;
        json view = {{"buffer", 1}, {"byteOffset", plainOffset}, {"byteLength", v.plain.size()},
                     {"extensions", {{"EXT_meshopt_compression", ext}}}};
        if (v.target == 34962) view["byteStride"] = v.stride;
        if (v.target) view["target"] = v.target;
        bufferViews.push_back(view);
        d.streams.insert(d.streams.end(), v.stream.begin(), v.stream.end());
        pad4(d.streams);
        plainOffset += (v.plain.size() + 3) & ~size_t(3);
    }
    d.gltf = {{"asset", {{"version", "2.0"}}}, {"scene", 0}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", {{{"mesh", 0}}}},
              {"meshes", {{{"primitives", {primitive}}}}}, {"accessors", accessors}, {"bufferViews", bufferViews},
              {"extensionsUsed", {"EXT_meshopt_compression"}}, {"extensionsRequired", {"EXT_meshopt_compression"}},
              {"buffers", {json::object(), {{"byteLength", plainOffset},
                                            {"extensions", {{"EXT_meshopt_compression", {{"fallback", true}}}}}}}}};
    return d;
}

// The same scene without the extension (the twin requires `extensions` instead): the views' plain bytes in one
// buffer, for the tests to compare against.
json plainTwin(const Doc& d, const std::vector<View>& views, const json& extensions = json::array()) {
    json twin = d.gltf;
    Bytes plain;
    for (size_t i = 0; i < views.size(); ++i) {
        twin["bufferViews"][i].erase("extensions");
        twin["bufferViews"][i]["buffer"] = 0;
        twin["bufferViews"][i]["byteOffset"] = plain.size();
        plain.insert(plain.end(), views[i].plain.begin(), views[i].plain.end());
        pad4(plain);
    }
    twin.erase("extensionsUsed");
    twin.erase("extensionsRequired");
    if (!extensions.empty()) twin["extensionsUsed"] = twin["extensionsRequired"] = extensions;
    twin["buffers"] = {{{"byteLength", plain.size()}, {"uri", dataUri(plain)}}};
    return twin;
}

void writeGltf(const std::string& name, Doc d) {
    d.gltf["buffers"][0] = {{"byteLength", std::max<size_t>(1, d.streams.size())}, {"uri", dataUri(d.streams)}};
    const std::string text = d.gltf.dump(1) + "\n";
    writeFile(outDir + "/" + name, Bytes(text.begin(), text.end()));
}

void writeGlb(const std::string& name, Doc d) {
    d.gltf["buffers"][0] = {{"byteLength", d.streams.size()}};
    std::string text = d.gltf.dump();
    text.append((4 - text.size() % 4) % 4, ' ');
    pad4(d.streams);
    Bytes out;
    auto u32 = [&](uint32_t v) { for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i))); };
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + d.streams.size()));
    u32(uint32_t(text.size()));
    u32(0x4E4F534A);
    out.insert(out.end(), text.begin(), text.end());
    u32(uint32_t(d.streams.size()));
    u32(0x004E4942);
    out.insert(out.end(), d.streams.begin(), d.streams.end());
    writeFile(outDir + "/" + name, out);
}

json accessor(int view, int componentType, size_t count, const char* type, bool normalized = false) {
    json a = {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}};
    if (normalized) a["normalized"] = true;
    return a;
}

// The float cube: positions and normals as ATTRIBUTES, indices as TRIANGLES.
std::vector<View> cubeViews() {
    const Cube c = cube();
    const std::vector<uint32_t> indices(c.indices.begin(), c.indices.end());
    return {{encodeVertices(bytesOf(c.positions), 12), bytesOf(c.positions), 12, "ATTRIBUTES", "", 34962},
            {encodeVertices(bytesOf(c.normals), 12), bytesOf(c.normals), 12, "ATTRIBUTES", "", 34962},
            {encodeTriangles(indices), decodedTriangles<uint16_t>(encodeTriangles(indices), indices.size()), 2, "TRIANGLES", "",
             34963}};
}

Doc cubeDoc(const std::vector<View>& views) {
    json accessors = {accessor(0, 5126, 24, "VEC3"), accessor(1, 5126, 24, "VEC3"), accessor(2, 5123, 36, "SCALAR")};
    accessors[0]["min"] = {-0.5, -0.5, -0.5};
    accessors[0]["max"] = {0.5, 0.5, 0.5};
    return build(views, accessors, {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}}}, {"indices", 2}});
}

// KHR_mesh_quantization and every filter: SHORT positions (a node scale dequantizes them), OCTAHEDRAL BYTE normals,
// EXPONENTIAL float UVs, u32 indices as an INDICES sequence, and a QUATERNION view no accessor reads (decoded all
// the same: a bufferView is decoded whoever reads it).
std::vector<View> filterViews() {
    const Cube c = cube();
    std::vector<int16_t> positions;
    for (size_t v = 0; v < 24; ++v) {
        for (int k = 0; k < 3; ++k) positions.push_back(int16_t(std::lround(c.positions[v * 3 + k] * 2000.0f)));
        positions.push_back(0); // stride 8: 4-byte aligned elements
    }
    std::vector<float> normals4, quats;
    for (size_t v = 0; v < 24; ++v) normals4.insert(normals4.end(), {c.normals[v * 3], c.normals[v * 3 + 1], c.normals[v * 3 + 2], 1.0f});
    for (int q = 0; q < 4; ++q) quats.insert(quats.end(), {0.0f, std::sin(q * 0.3f), 0.0f, std::cos(q * 0.3f)});
    Bytes octIn(24 * 4), expIn(24 * 8), quatIn(4 * 8);
    meshopt_encodeFilterOct(octIn.data(), 24, 4, 8, normals4.data());
    meshopt_encodeFilterExp(expIn.data(), 24, 8, 15, c.uvs.data());
    meshopt_encodeFilterQuat(quatIn.data(), 4, 8, 12, quats.data());
    // The plain twin holds what the filters decode to: the filter decoders are the reference.
    Bytes oct = octIn, exp = expIn, quat = quatIn;
    meshopt_decodeFilterOct(oct.data(), 24, 4);
    meshopt_decodeFilterExp(exp.data(), 24, 8);
    meshopt_decodeFilterQuat(quat.data(), 4, 8);
    const std::vector<uint32_t> indices(c.indices.begin(), c.indices.end());
    return {{encodeVertices(bytesOf(positions), 8), bytesOf(positions), 8, "ATTRIBUTES", "", 34962},
            {encodeVertices(octIn, 4), oct, 4, "ATTRIBUTES", "OCTAHEDRAL", 34962},
            {encodeVertices(expIn, 8), exp, 8, "ATTRIBUTES", "EXPONENTIAL", 34962},
            {encodeSequence(indices), bytesOf(indices), 4, "INDICES", "", 34963},
            {encodeVertices(quatIn, 8), quat, 8, "ATTRIBUTES", "QUATERNION", 0}};
}

Doc filterDoc(const std::vector<View>& views) {
    json accessors = {accessor(0, 5122, 24, "VEC3"), accessor(1, 5120, 24, "VEC3", true), accessor(2, 5126, 24, "VEC2"),
                      accessor(3, 5125, 36, "SCALAR")};
    accessors[0]["min"] = {-1000, -1000, -1000};
    accessors[0]["max"] = {1000, 1000, 1000};
    Doc d = build(views, accessors, {{"attributes", {{"POSITION", 0}, {"NORMAL", 1}, {"TEXCOORD_0", 2}}}, {"indices", 3}});
    d.gltf["nodes"][0]["scale"] = {0.0005, 0.0005, 0.0005};
    d.gltf["extensionsUsed"] = {"EXT_meshopt_compression", "KHR_mesh_quantization"};
    d.gltf["extensionsRequired"] = {"EXT_meshopt_compression", "KHR_mesh_quantization"};
    return d;
}

json& ext(Doc& d, size_t view) { return d.gltf["bufferViews"][view]["extensions"]["EXT_meshopt_compression"]; }

// A broken file: the cube with one change.
void broken(const std::string& name, const std::function<void(Doc&)>& change) {
    Doc d = cubeDoc(cubeViews());
    change(d);
    writeGltf(name, d);
}

void writeValid() {
    const std::vector<View> cv = cubeViews();
    writeGltf("cube.gltf", cubeDoc(cv));
    writeGlb("cube.glb", cubeDoc(cv));
    json twin = plainTwin(cubeDoc(cv), cv);
    std::string text = twin.dump(1) + "\n";
    writeFile(outDir + "/cube_plain.gltf", Bytes(text.begin(), text.end()));
    const std::vector<View> fv = filterViews();
    const Doc filters = filterDoc(fv);
    writeGlb("filters_quantized.glb", filters);
    twin = plainTwin(filters, fv, {"KHR_mesh_quantization"});
    text = twin.dump(1) + "\n";
    writeFile(outDir + "/filters_quantized_plain.gltf", Bytes(text.begin(), text.end()));
    // Not required, and the fallback buffer holds the uncompressed bytes: decoded all the same (same result).
    Doc optional = cubeDoc(cv);
    Bytes plain;
    for (const View& v : cv) {
        plain.insert(plain.end(), v.plain.begin(), v.plain.end());
        pad4(plain);
    }
    optional.gltf.erase("extensionsRequired");
    optional.gltf["buffers"][1]["uri"] = dataUri(plain);
    writeGltf("cube_optional_with_fallback_data.gltf", optional);
}

void writeStreamDamage() {
    broken("stream_truncated.gltf", [](Doc& d) { ext(d, 0)["byteLength"] = ext(d, 0)["byteLength"].get<size_t>() - 20; });
    broken("stream_bad_header.gltf", [](Doc& d) { d.streams[d.streamOffset[0]] = 0x50; });
    broken("stream_vertex_codec_v1.gltf", [](Doc& d) { d.streams[d.streamOffset[0]] = 0xa1; });
    broken("stream_index_bad_header.gltf", [](Doc& d) { d.streams[d.streamOffset[2]] = 0xa0; });
    // 4 more bytes before the tail: the decoder stops with bytes left between its data and the tail.
    broken("stream_bytes_left_over.gltf", [](Doc& d) {
        const size_t end = d.streamOffset[0] + ext(d, 0)["byteLength"].get<size_t>();
        d.streams.insert(d.streams.begin() + long(end - 32), 4, 0);
        ext(d, 0)["byteLength"] = ext(d, 0)["byteLength"].get<size_t>() + 4;
        for (size_t v = 1; v < d.streamOffset.size(); ++v) ext(d, v)["byteOffset"] = d.streamOffset[v] + 4;
    });
    broken("stream_past_buffer.gltf", [](Doc& d) { ext(d, 2)["byteLength"] = 4096; });
    // Triangles (0, 1, 7) with 3 vertices: the decoded indices go through the importer's index check.
    broken("index_out_of_range_after_decode.gltf", [](Doc& d) {
        const std::vector<uint32_t> bad = {0, 1, 2, 0, 2, 30};
        const Bytes stream = encodeTriangles(bad);
        ext(d, 2) = {{"buffer", 0}, {"byteOffset", d.streams.size()}, {"byteLength", stream.size()}, {"byteStride", 2},
                     {"count", 6}, {"mode", "TRIANGLES"}};
        d.streams.insert(d.streams.end(), stream.begin(), stream.end());
        d.gltf["bufferViews"][2]["byteLength"] = 12;
        d.gltf["accessors"][2]["count"] = 6;
    });
}

void writeLayoutDamage() {
    broken("count_overflow.gltf", [](Doc& d) { ext(d, 0)["count"] = uint64_t(1) << 62; });
    broken("count_mismatch.gltf", [](Doc& d) { ext(d, 0)["count"] = 23; });
    broken("count_zero.gltf", [](Doc& d) { ext(d, 0)["count"] = 0; });
    broken("stride_not_multiple_of_4.gltf", [](Doc& d) { ext(d, 0)["byteStride"] = 6; ext(d, 0)["count"] = 48; });
    broken("stride_over_256.gltf", [](Doc& d) { ext(d, 0)["byteStride"] = 260; });
    broken("stride_differs_from_bufferview.gltf", [](Doc& d) { ext(d, 0)["byteStride"] = 16; ext(d, 0)["count"] = 18; });
    broken("triangles_count_not_multiple_of_3.gltf", [](Doc& d) { ext(d, 2)["count"] = 35; });
    broken("triangles_stride_3.gltf", [](Doc& d) { ext(d, 2)["byteStride"] = 3; });
    broken("indices_stride_1.gltf", [](Doc& d) { ext(d, 2)["mode"] = "INDICES"; ext(d, 2)["byteStride"] = 1; });
    broken("filter_on_triangles.gltf", [](Doc& d) { ext(d, 2)["filter"] = "OCTAHEDRAL"; });
    broken("octahedral_stride_12.gltf", [](Doc& d) { ext(d, 1)["filter"] = "OCTAHEDRAL"; });
    broken("quaternion_stride_12.gltf", [](Doc& d) { ext(d, 1)["filter"] = "QUATERNION"; });
    broken("mode_unknown.gltf", [](Doc& d) { ext(d, 2)["mode"] = "STRIPS"; });
    broken("filter_unknown.gltf", [](Doc& d) { ext(d, 1)["filter"] = "COLOR"; }); // KHR_meshopt_compression's, not EXT's
    broken("mode_missing.gltf", [](Doc& d) { ext(d, 0).erase("mode"); });
    broken("count_not_integer.gltf", [](Doc& d) { ext(d, 0)["count"] = 24.5; });
    broken("source_buffer_out_of_range.gltf", [](Doc& d) { ext(d, 0)["buffer"] = 7; });
}

void writeFallbackDamage() {
    broken("fallback_without_uri_not_required.gltf", [](Doc& d) { d.gltf.erase("extensionsRequired"); });
    broken("fallback_used_by_plain_view.gltf", [](Doc& d) { d.gltf["bufferViews"][1].erase("extensions"); });
    broken("fallback_too_small.gltf", [](Doc& d) { d.gltf["buffers"][1]["byteLength"] = 300; });
    broken("fallback_flag_not_bool.gltf", [](Doc& d) { d.gltf["buffers"][1]["extensions"]["EXT_meshopt_compression"]["fallback"] = 1; });
    broken("fallback_over_budget.gltf", [](Doc& d) { d.gltf["buffers"][1]["byteLength"] = uint64_t(1) << 40; });
    broken("stream_in_fallback_buffer.gltf", [](Doc& d) { ext(d, 0)["buffer"] = 1; });
    // Without the marker, a data-less buffer of a file that requires the extension is a fallback all the same.
    broken("placeholder_without_marker.gltf", [](Doc& d) { d.gltf["buffers"][1].erase("extensions"); });
    broken("khr_meshopt_required.gltf", [](Doc& d) {
        d.gltf["extensionsUsed"] = {"KHR_meshopt_compression"};
        d.gltf["extensionsRequired"] = {"KHR_meshopt_compression"};
    });
}

// fuzz_meshopt's input: a 4-byte header (mode | filter << 2, stride / 4 - 1 or the index stride, count as u16) and
// the stream (tests/fuzz/fuzz_meshopt.cpp reads it back).
void writeSeeds() {
    int n = 0;
    auto seed = [&](const View& v, uint8_t mode, uint8_t filter) {
        const size_t count = v.plain.size() / v.stride;
        Bytes b = {uint8_t(mode | filter << 2), uint8_t(mode == 0 ? v.stride / 4 - 1 : v.stride), uint8_t(count), uint8_t(count >> 8)};
        b.insert(b.end(), v.stream.begin(), v.stream.end());
        writeFile(seedDir + "/seed-" + std::to_string(n++), b);
    };
    const std::vector<View> cv = cubeViews(), fv = filterViews();
    seed(cv[0], 0, 0);
    seed(cv[2], 1, 0);
    seed(fv[0], 0, 0);
    seed(fv[1], 0, 1);
    seed(fv[4], 0, 2);
    seed(fv[2], 0, 3);
    seed(fv[3], 2, 0);
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: make-meshopt-corpus CORPUS_DIR SEED_DIR\n");
        return 2;
    }
    outDir = argv[1];
    seedDir = argv[2];
    writeValid();
    writeStreamDamage();
    writeLayoutDamage();
    writeFallbackDamage();
    writeSeeds();
    return 0;
}
