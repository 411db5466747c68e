// EXT_meshopt_compression's stream decode (assets/meshopt_decode.cpp): every mode and filter, inputs made by
// meshoptimizer's own encoders here, the decode compared bit for bit with the data (or, for the lossy filters, with
// meshoptimizer's filter decode of the encoded data); every layout rule and damaged stream gives its one line.
// Needs meshoptimizer (not in the Windows cross-build: tests/windows/CMakeLists.txt leaves this file out).
#include "breach/assets/detail/meshopt_decode.h"

#include <gtest/gtest.h>
#include <meshoptimizer.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace test_gltf_meshopt_cpp { // named, not anonymous: unity builds put several test files in one unit

using namespace breach::gltf;
using Bytes = std::vector<uint8_t>;

Bytes encodeVertices(const Bytes& data, size_t stride) {
    Bytes out(meshopt_encodeVertexBufferBound(data.size() / stride, stride));
    out.resize(meshopt_encodeVertexBuffer(out.data(), out.size(), data.data(), data.size() / stride, stride));
    return out;
}

// Decodes through the importer's entry point; fails the test on a message.
Bytes decode(const Bytes& stream, MeshoptLayout layout) {
    Bytes out(size_t(layout.count * layout.stride), 0xcd);
    const std::string why = decodeMeshoptStream(stream.data(), stream.size(), layout, out.data());
    EXPECT_EQ(why, "");
    return out;
}

// Vertex-like data: smooth, so the codec's deltas are small, with noise in the low bytes.
Bytes vertexData(size_t count, size_t stride, uint32_t seed) {
    std::mt19937 rng(seed);
    Bytes b(count * stride);
    for (size_t i = 0; i < count; ++i)
        for (size_t k = 0; k < stride; ++k) b[i * stride + k] = uint8_t(i * (k + 1) / 3 + (rng() & 7));
    return b;
}

TEST(MeshoptDecode, AttributesDecodeBitForBitAtEveryStride) {
    // Every stride of ATTRIBUTES (4..256 by 4), counts around the codec's 16-element groups and its block sizes.
    for (size_t stride = 4; stride <= 256; stride += 4) {
        for (size_t count : {1, 15, 16, 17, 257, 1000}) {
            const Bytes data = vertexData(count, stride, uint32_t(stride * 131 + count));
            const Bytes decoded = decode(encodeVertices(data, stride), {count, stride, MeshoptMode::Attributes, MeshoptFilter::None});
            ASSERT_EQ(decoded, data) << "stride " << stride << " count " << count;
        }
    }
}

template <typename T>
Bytes bytesOf(const std::vector<T>& v) {
    Bytes b(v.size() * sizeof(T));
    std::memcpy(b.data(), v.data(), b.size());
    return b;
}

// A triangle list meshoptimizer's index codec likes (a grid), as u32 and u16.
std::vector<uint32_t> gridTriangles(uint32_t side) {
    std::vector<uint32_t> t;
    for (uint32_t y = 0; y + 1 < side; ++y)
        for (uint32_t x = 0; x + 1 < side; ++x) {
            const uint32_t a = y * side + x, b = a + 1, c = a + side, d = c + 1;
            t.insert(t.end(), {a, b, c, b, d, c});
        }
    return t;
}

// The index codec keeps every triangle and its winding, but may start it at another corner (meshoptimizer rotates
// triangles for a better code): each decoded triangle is a rotation of the original one, in the same place.
void expectSameTriangles(const Bytes& decoded, size_t indexSize, const std::vector<uint32_t>& original) {
    ASSERT_EQ(decoded.size(), original.size() * indexSize);
    auto at = [&](size_t i) {
        uint32_t v = 0;
        std::memcpy(&v, &decoded[i * indexSize], indexSize);
        return v;
    };
    size_t rotated = 0;
    for (size_t t = 0; t < original.size(); t += 3) {
        const uint32_t a = at(t), b = at(t + 1), c = at(t + 2);
        const uint32_t* o = &original[t];
        const bool same = (a == o[0] && b == o[1] && c == o[2]) || (a == o[1] && b == o[2] && c == o[0]) ||
                          (a == o[2] && b == o[0] && c == o[1]);
        ASSERT_TRUE(same) << "triangle " << t / 3;
        rotated += a != o[0];
    }
    std::printf("%zu of %zu triangles start at another corner\n", rotated, original.size() / 3);
}

TEST(MeshoptDecode, TrianglesDecodeToTheSameTrianglesInBothIndexSizesAndCodecVersions) {
    const std::vector<uint32_t> indices = gridTriangles(40);
    const std::vector<uint16_t> indices16(indices.begin(), indices.end());
    for (int version : {0, 1}) {
        meshopt_encodeIndexVersion(version);
        Bytes stream(meshopt_encodeIndexBufferBound(indices.size(), 1600));
        stream.resize(meshopt_encodeIndexBuffer(stream.data(), stream.size(), indices.data(), indices.size()));
        EXPECT_EQ(stream[0], 0xe0 | version);
        const Bytes wide = decode(stream, {indices.size(), 4, MeshoptMode::Triangles, MeshoptFilter::None});
        const Bytes narrow = decode(stream, {indices.size(), 2, MeshoptMode::Triangles, MeshoptFilter::None});
        expectSameTriangles(wide, 4, indices);
        expectSameTriangles(narrow, 2, indices);
        // Bit for bit what meshoptimizer's own decoder writes.
        std::vector<uint32_t> reference(indices.size());
        ASSERT_EQ(meshopt_decodeIndexBuffer(reference.data(), reference.size(), stream.data(), stream.size()), 0);
        EXPECT_EQ(wide, bytesOf(reference));
    }
    meshopt_encodeIndexVersion(1); // what gltfpack writes; nothing else in this binary encodes indices
}

TEST(MeshoptDecode, IndexSequencesDecodeBitForBit) {
    std::vector<uint32_t> sequence; // a line strip and some jumps: INDICES mode holds what TRIANGLES cannot
    for (uint32_t i = 0; i < 500; ++i) sequence.push_back(i % 7 == 0 ? i * 13 : i);
    const std::vector<uint16_t> sequence16(sequence.begin(), sequence.end());
    Bytes stream(meshopt_encodeIndexSequenceBound(sequence.size(), 7000));
    stream.resize(meshopt_encodeIndexSequence(stream.data(), stream.size(), sequence.data(), sequence.size()));
    EXPECT_EQ(decode(stream, {sequence.size(), 4, MeshoptMode::Indices, MeshoptFilter::None}), bytesOf(sequence));
    EXPECT_EQ(decode(stream, {sequence.size(), 2, MeshoptMode::Indices, MeshoptFilter::None}), bytesOf(sequence16));
}

// A filter: encode the floats with meshoptimizer's filter encoder, compress, decode through the importer; the result
// must equal meshoptimizer's filter decode of the uncompressed filter input, bit for bit (the filter is lossy: the
// floats themselves come back only within its precision, checked loosely after).
Bytes filterRoundTrip(MeshoptFilter filter, size_t count, size_t stride, const std::vector<float>& floats, int bits) {
    Bytes filtered(count * stride);
    if (filter == MeshoptFilter::Octahedral) meshopt_encodeFilterOct(filtered.data(), count, stride, bits, floats.data());
    if (filter == MeshoptFilter::Quaternion) meshopt_encodeFilterQuat(filtered.data(), count, stride, bits, floats.data());
    if (filter == MeshoptFilter::Exponential) meshopt_encodeFilterExp(filtered.data(), count, stride, bits, floats.data());
    Bytes expected = filtered;
    if (filter == MeshoptFilter::Octahedral) meshopt_decodeFilterOct(expected.data(), count, stride);
    if (filter == MeshoptFilter::Quaternion) meshopt_decodeFilterQuat(expected.data(), count, stride);
    if (filter == MeshoptFilter::Exponential) meshopt_decodeFilterExp(expected.data(), count, stride);
    const Bytes decoded = decode(encodeVertices(filtered, stride), {count, stride, MeshoptMode::Attributes, filter});
    EXPECT_EQ(decoded, expected) << meshoptFilterName(filter) << " stride " << stride;
    return decoded;
}

std::vector<float> unitVectors(size_t count, float w) {
    std::vector<float> v;
    for (size_t i = 0; i < count; ++i) {
        const float a = float(i) * 0.37f, b = float(i) * 0.11f;
        v.insert(v.end(), {std::cos(a) * std::sin(b), std::sin(a) * std::sin(b), std::cos(b), w});
    }
    return v;
}

TEST(MeshoptDecode, OctahedralFilterDecodesAsMeshoptimizerDoesAt8And16Bits) {
    const size_t count = 300;
    const std::vector<float> normals = unitVectors(count, 1.0f);
    const Bytes snorm8 = filterRoundTrip(MeshoptFilter::Octahedral, count, 4, normals, 8);
    const Bytes snorm16 = filterRoundTrip(MeshoptFilter::Octahedral, count, 8, normals, 16);
    for (size_t i = 0; i < count; ++i) { // XYZ as snorm8 / snorm16 near the input (the filter's precision)
        for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(int8_t(snorm8[i * 4 + size_t(k)]) / 127.0, normals[i * 4 + size_t(k)], 0.03);
            int16_t c;
            std::memcpy(&c, &snorm16[i * 8 + size_t(k) * 2], 2);
            EXPECT_NEAR(c / 32767.0, normals[i * 4 + size_t(k)], 1e-3);
        }
    }
}

TEST(MeshoptDecode, QuaternionFilterDecodesAsMeshoptimizerDoes) {
    std::vector<float> q = unitVectors(200, 0.0f);
    for (size_t i = 0; i < q.size(); i += 4) { // unit quaternions: (v sin t, cos t)
        const float t = float(i) * 0.01f;
        for (int k = 0; k < 3; ++k) q[i + size_t(k)] *= std::sin(t);
        q[i + 3] = std::cos(t);
    }
    for (int bits : {4, 12, 16}) filterRoundTrip(MeshoptFilter::Quaternion, 200, 8, q, bits);
}

TEST(MeshoptDecode, ExponentialFilterDecodesAsMeshoptimizerDoesAtEveryStride) {
    for (size_t stride : {4, 8, 12, 16, 256}) {
        const size_t count = 97, n = stride / 4;
        std::vector<float> values(count * n);
        for (size_t i = 0; i < values.size(); ++i) values[i] = std::ldexp(float(i % 13) - 6.5f, int(i % 9) - 4);
        const Bytes decoded = filterRoundTrip(MeshoptFilter::Exponential, count, stride, values, 23);
        for (size_t i = 0; i < values.size(); ++i) {
            float f;
            std::memcpy(&f, &decoded[i * 4], 4);
            EXPECT_EQ(f, values[i]) << i; // 23 mantissa bits hold these exactly
        }
    }
}

MeshoptLayout layout(uint64_t count, uint64_t stride, MeshoptMode mode, MeshoptFilter filter = MeshoptFilter::None) {
    return {count, stride, mode, filter};
}

TEST(MeshoptDecode, LayoutRulesOfTheSpecification) {
    using M = MeshoptMode;
    using F = MeshoptFilter;
    EXPECT_EQ(checkMeshoptLayout(layout(0, 4, M::Attributes)), "count must be at least 1");
    EXPECT_EQ(checkMeshoptLayout(layout(1, 6, M::Attributes)), "byteStride 6 must be a multiple of 4 in 4..256 for mode ATTRIBUTES");
    EXPECT_EQ(checkMeshoptLayout(layout(1, 0, M::Attributes)), "byteStride 0 must be a multiple of 4 in 4..256 for mode ATTRIBUTES");
    EXPECT_EQ(checkMeshoptLayout(layout(1, 260, M::Attributes)), "byteStride 260 must be a multiple of 4 in 4..256 for mode ATTRIBUTES");
    EXPECT_EQ(checkMeshoptLayout(layout(1, 256, M::Attributes)), "");
    EXPECT_EQ(checkMeshoptLayout(layout(4, 2, M::Triangles)), "count 4 is not a multiple of 3 for mode TRIANGLES");
    EXPECT_EQ(checkMeshoptLayout(layout(3, 8, M::Triangles)), "byteStride 8 must be 2 or 4 for mode TRIANGLES");
    EXPECT_EQ(checkMeshoptLayout(layout(4, 1, M::Indices)), "byteStride 1 must be 2 or 4 for mode INDICES");
    EXPECT_EQ(checkMeshoptLayout(layout(4, 2, M::Indices)), ""); // INDICES: any count
    EXPECT_EQ(checkMeshoptLayout(layout(3, 4, M::Triangles, F::Exponential)), "filter EXPONENTIAL is not allowed for mode TRIANGLES");
    EXPECT_EQ(checkMeshoptLayout(layout(3, 4, M::Indices, F::Octahedral)), "filter OCTAHEDRAL is not allowed for mode INDICES");
    EXPECT_EQ(checkMeshoptLayout(layout(1, 12, M::Attributes, F::Octahedral)), "byteStride 12 must be 4 or 8 for filter OCTAHEDRAL");
    EXPECT_EQ(checkMeshoptLayout(layout(1, 4, M::Attributes, F::Quaternion)), "byteStride 4 must be 8 for filter QUATERNION");
    EXPECT_EQ(checkMeshoptLayout(layout(1, 252, M::Attributes, F::Exponential)), "");
    // A layout the rules refuse never reaches a decoder (Debian's meshoptimizer asserts its preconditions).
    const Bytes stream(64, 0);
    Bytes out(6);
    EXPECT_EQ(decodeMeshoptStream(stream.data(), stream.size(), layout(1, 6, M::Attributes), out.data()),
              "byteStride 6 must be a multiple of 4 in 4..256 for mode ATTRIBUTES");
}

TEST(MeshoptDecode, DamagedStreamsGiveOneLine) {
    const Bytes data = vertexData(100, 12, 7);
    const Bytes stream = encodeVertices(data, 12);
    const MeshoptLayout attributes = layout(100, 12, MeshoptMode::Attributes);
    Bytes out(1200);
    auto why = [&](const Bytes& s, MeshoptLayout l = {}) {
        if (l.count == 0) l = attributes;
        out.assign(size_t(l.count * l.stride), 0);
        return decodeMeshoptStream(s.data(), s.size(), l, out.data());
    };
    Bytes bad = stream;
    bad[0] = 0x41;
    EXPECT_EQ(why(bad), "header byte 0x41 is not 0xa0 (meshopt_decodeVertexBuffer)");
    bad[0] = 0xa1;
    EXPECT_EQ(why(bad), "bitstream version 1 (header byte 0xa1): meshoptimizer 0.18 decodes version 0 only (meshopt_decodeVertexBuffer)");
    EXPECT_EQ(why(Bytes(stream.begin(), stream.end() - 40)),
              "stream of " + std::to_string(stream.size() - 40) + " bytes is truncated or malformed (meshopt_decodeVertexBuffer returned -2)");
    EXPECT_EQ(why(Bytes()), "stream of 0 bytes is truncated or malformed (meshopt_decodeVertexBuffer returned -2)");
    // Every prefix fails cleanly (the whole stream decodes).
    for (size_t n = 0; n < stream.size(); ++n) EXPECT_NE(why(Bytes(stream.begin(), stream.begin() + long(n))), "") << n;
    EXPECT_EQ(why(stream), "");
    const std::vector<uint32_t> tris = gridTriangles(5);
    Bytes index(meshopt_encodeIndexBufferBound(tris.size(), 25));
    index.resize(meshopt_encodeIndexBuffer(index.data(), index.size(), tris.data(), tris.size()));
    const MeshoptLayout triangles = layout(tris.size(), 4, MeshoptMode::Triangles);
    index[0] = 0xe2;
    EXPECT_EQ(why(index, triangles), "bitstream version 2 (header byte 0xe2): meshoptimizer 0.18 decodes versions 0 and 1 (meshopt_decodeIndexBuffer)");
    index[0] = 0xd1; // a sequence header on a triangle stream
    EXPECT_EQ(why(index, triangles), "header byte 0xd1 is not 0xe0 (meshopt_decodeIndexBuffer)");
}

TEST(MeshoptDecode, MisalignedOutputDecodesTheSameBytes) {
    // A bufferView at an odd byteOffset: decoded aside and copied (no misaligned 16/32-bit stores).
    const std::vector<uint32_t> tris = gridTriangles(8);
    Bytes stream(meshopt_encodeIndexBufferBound(tris.size(), 64));
    stream.resize(meshopt_encodeIndexBuffer(stream.data(), stream.size(), tris.data(), tris.size()));
    Bytes out(tris.size() * 4 + 3, 0xee);
    ASSERT_EQ(decodeMeshoptStream(stream.data(), stream.size(), layout(tris.size(), 4, MeshoptMode::Triangles), out.data() + 1), "");
    std::vector<uint32_t> reference(tris.size());
    ASSERT_EQ(meshopt_decodeIndexBuffer(reference.data(), reference.size(), stream.data(), stream.size()), 0);
    EXPECT_EQ(Bytes(out.begin() + 1, out.end() - 2), bytesOf(reference));
    EXPECT_EQ(out[0], 0xee);
    EXPECT_EQ(out[out.size() - 2], 0xee); // nothing written past the view
}

TEST(MeshoptDecode, RandomStreamsNeverCrash) {
    // What the fuzzer does (tests/fuzz/fuzz_meshopt.cpp), a little, in every unit run.
    std::mt19937 rng(31);
    for (int i = 0; i < 3000; ++i) {
        const MeshoptMode mode = MeshoptMode(rng() % 3);
        const MeshoptFilter filter = MeshoptFilter(rng() % 4);
        const uint64_t stride = mode == MeshoptMode::Attributes ? 4 * (1 + rng() % 64) : 2 + 2 * (rng() % 2);
        const uint64_t count = 1 + rng() % 300;
        Bytes stream(rng() % 2048);
        for (uint8_t& b : stream) b = uint8_t(rng());
        if (!stream.empty()) stream[0] = mode == MeshoptMode::Attributes ? 0xa0 : mode == MeshoptMode::Triangles ? 0xe1 : 0xd1;
        Bytes out(size_t(count * stride));
        const std::string why = decodeMeshoptStream(stream.data(), stream.size(), {count, stride, mode, filter}, out.data());
        EXPECT_EQ(why.find('\n'), std::string::npos);
    }
}

} // namespace test_gltf_meshopt_cpp
