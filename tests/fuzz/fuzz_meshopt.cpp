// libFuzzer target: one EXT_meshopt_compression bufferView decode (assets/meshopt_decode.cpp), the layout rules and
// meshoptimizer's decoders and filters behind them. Input: a 4-byte header, then the stream.
//   byte 0: mode (bits 0-1; 3 is no mode and must be refused by the caller's parse, so it is skipped here),
//           filter (bits 2-3), raw stride (bit 4: byte 1 is the stride as is, so the layout check sees any value)
//   byte 1: the stride: (b + 1) * 4 for ATTRIBUTES, b for the index modes (or raw)
//   bytes 2-3: the element count, little-endian
// Seeds: tests/fuzz/seeds-meshopt (written by tests/corpus/meshopt/make_meshopt_corpus.cpp). Debian's meshoptimizer is
// not instrumented, so coverage stops at its entry points; what this checks is that no input makes the decode
// abort (its asserts are compiled in), crash, or touch memory outside the stream and the output.
#include "breach/assets/detail/meshopt_decode.h"

#include <cstring>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace breach::gltf;
    if (size < 4) return 0;
    const uint8_t mode = data[0] & 3;
    if (mode == 3) return 0;
    MeshoptLayout layout;
    layout.mode = MeshoptMode(mode);
    layout.filter = MeshoptFilter((data[0] >> 2) & 3);
    layout.stride = (data[0] & 0x10) || mode != 0 ? data[1] : (uint64_t(data[1]) + 1) * 4;
    layout.count = uint64_t(data[2]) | uint64_t(data[3]) << 8;
    if (layout.count * layout.stride > (4u << 20)) return 0; // the importer's budget check; keeps each run fast
    // The stream in a buffer of its own size, so that ASan sees any read past its end.
    std::vector<uint8_t> stream(data + 4, data + size);
    // Bit 5: the output one byte into its allocation, as a bufferView at an odd offset (decoded aside and copied).
    const size_t skew = (data[0] & 0x20) ? 1 : 0;
    std::vector<uint8_t> out(size_t(layout.count * layout.stride) + skew);
    uint8_t* target = out.data() + skew;
    const std::string why = decodeMeshoptStream(stream.data(), stream.size(), layout, target);
    if (why.find('\n') != std::string::npos) __builtin_trap(); // messages are one line
    return 0;
}
