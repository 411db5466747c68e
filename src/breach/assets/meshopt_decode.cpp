// EXT_meshopt_compression's three bitstreams (Appendix A) and four filters (Appendix B), decoded by meshoptimizer.
// The decoders are bounded by their input (they return an error on a short or malformed stream) but assert their
// preconditions, so checkMeshoptLayout runs first. What a decoder returns is turned into the reason, naming the
// header byte where that is what is wrong.
#include "breach/assets/detail/meshopt_decode.h"

#if BREACH_HAVE_MESHOPTIMIZER
#include <meshoptimizer.h>
#endif

#include <cstdio>
#include <cstring>
#include <vector>

namespace breach::gltf {

namespace {

std::string meshoptHex(uint8_t b) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%02x", b);
    return text;
}

struct MeshoptCodec {
    const char* function; // the meshoptimizer call, for the message
    uint8_t header;       // high nibble of the first byte
    int maxVersion;       // low nibble 0..maxVersion
};

MeshoptCodec meshoptCodec(MeshoptMode mode) {
    switch (mode) {
    case MeshoptMode::Attributes: return {"meshopt_decodeVertexBuffer", 0xa0, 0}; // 0.18 has no vertex codec v1
    case MeshoptMode::Triangles: return {"meshopt_decodeIndexBuffer", 0xe0, 1};
    case MeshoptMode::Indices: return {"meshopt_decodeIndexSequence", 0xd0, 1};
    }
    return {"?", 0, 0};
}

// The decoders' return codes (meshoptimizer 0.18): -1 header or version, -2 the stream ends too early or is too short
// for the count, -3 bytes left between the decoded data and the tail.
std::string meshoptFailure(const MeshoptCodec& codec, int rc, const uint8_t* data, size_t size) {
    if (rc == -1 && size > 0) {
        const uint8_t first = data[0];
        if ((first & 0xf0) != codec.header)
            return "header byte " + meshoptHex(first) + " is not " + meshoptHex(codec.header) + " (" + codec.function + ")";
        return "bitstream version " + std::to_string(first & 0x0f) + " (header byte " + meshoptHex(first) +
               "): meshoptimizer 0.18 decodes " + (codec.maxVersion == 0 ? "version 0 only" : "versions 0 and 1") + " (" +
               codec.function + ")";
    }
    const std::string where = " (" + std::string(codec.function) + " returned " + std::to_string(rc) + ")";
    if (rc == -3) return "stream of " + std::to_string(size) + " bytes has bytes left over after its data" + where;
    return "stream of " + std::to_string(size) + " bytes is truncated or malformed" + where;
}

} // namespace

bool haveMeshoptDecoder() { return BREACH_HAVE_MESHOPTIMIZER != 0; }

const char* meshoptModeName(MeshoptMode mode) {
    switch (mode) {
    case MeshoptMode::Attributes: return "ATTRIBUTES";
    case MeshoptMode::Triangles: return "TRIANGLES";
    case MeshoptMode::Indices: return "INDICES";
    }
    return "?";
}

const char* meshoptFilterName(MeshoptFilter filter) {
    switch (filter) {
    case MeshoptFilter::None: return "NONE";
    case MeshoptFilter::Octahedral: return "OCTAHEDRAL";
    case MeshoptFilter::Quaternion: return "QUATERNION";
    case MeshoptFilter::Exponential: return "EXPONENTIAL";
    }
    return "?";
}

std::string checkMeshoptLayout(const MeshoptLayout& l) {
    const std::string stride = "byteStride " + std::to_string(l.stride);
    const std::string mode = std::string(" for mode ") + meshoptModeName(l.mode);
    if (l.count == 0) return "count must be at least 1";
    if (l.mode == MeshoptMode::Attributes) {
        if (l.stride == 0 || l.stride > 256 || l.stride % 4 != 0) return stride + " must be a multiple of 4 in 4..256" + mode;
    } else {
        if (l.stride != 2 && l.stride != 4) return stride + " must be 2 or 4" + mode;
        if (l.filter != MeshoptFilter::None) return std::string("filter ") + meshoptFilterName(l.filter) + " is not allowed" + mode;
        if (l.mode == MeshoptMode::Triangles && l.count % 3 != 0)
            return "count " + std::to_string(l.count) + " is not a multiple of 3" + mode;
    }
    const std::string filter = std::string(" for filter ") + meshoptFilterName(l.filter);
    if (l.filter == MeshoptFilter::Octahedral && l.stride != 4 && l.stride != 8) return stride + " must be 4 or 8" + filter;
    if (l.filter == MeshoptFilter::Quaternion && l.stride != 8) return stride + " must be 8" + filter;
    // EXPONENTIAL needs a multiple of 4, which ATTRIBUTES already requires.
    return "";
}

std::string decodeMeshoptStream(const uint8_t* data, size_t size, const MeshoptLayout& layout, uint8_t* out) {
    if (std::string broken = checkMeshoptLayout(layout); !broken.empty()) return broken;
#if BREACH_HAVE_MESHOPTIMIZER
    const MeshoptCodec codec = meshoptCodec(layout.mode);
    const size_t count = size_t(layout.count), stride = size_t(layout.stride);
    // The decoders store indices and filtered values as 16/32-bit words: a bufferView at an odd offset is decoded
    // aside and copied, rather than written through misaligned pointers.
    if (reinterpret_cast<uintptr_t>(out) % 4 != 0) {
        std::vector<uint8_t> aligned(count * stride);
        std::string why = decodeMeshoptStream(data, size, layout, aligned.data());
        if (why.empty()) std::memcpy(out, aligned.data(), aligned.size());
        return why;
    }
    int rc = 0;
    switch (layout.mode) {
    case MeshoptMode::Attributes: rc = meshopt_decodeVertexBuffer(out, count, stride, data, size); break;
    case MeshoptMode::Triangles: rc = meshopt_decodeIndexBuffer(out, count, stride, data, size); break;
    case MeshoptMode::Indices: rc = meshopt_decodeIndexSequence(out, count, stride, data, size); break;
    }
    if (rc != 0) return meshoptFailure(codec, rc, data, size);
    // Filters run in place on the decoded elements (Appendix B); their inputs are any bit patterns, so no check.
    switch (layout.filter) {
    case MeshoptFilter::None: break;
    case MeshoptFilter::Octahedral: meshopt_decodeFilterOct(out, count, stride); break;
    case MeshoptFilter::Quaternion: meshopt_decodeFilterQuat(out, count, stride); break;
    case MeshoptFilter::Exponential: meshopt_decodeFilterExp(out, count, stride); break;
    }
    return "";
#else
    (void)data, (void)size, (void)out;
    return "this build has no meshoptimizer to decode the stream";
#endif
}

} // namespace breach::gltf
