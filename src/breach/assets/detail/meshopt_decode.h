// Private to the glTF importer: one EXT_meshopt_compression stream decoded into the bytes its bufferView stands for,
// by meshoptimizer's decoders (Debian's 0.18: vertex codec version 0, index codec versions 0 and 1). Every rule of
// the extension's layout is checked here before a decoder runs, because Debian builds meshoptimizer with its
// asserts on: a stride or count it does not expect aborts the process instead of returning an error.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace breach::gltf {

enum class MeshoptMode : uint8_t { Attributes, Triangles, Indices };
enum class MeshoptFilter : uint8_t { None, Octahedral, Quaternion, Exponential };

// The layout the extension object states: `count` elements of `stride` bytes.
struct MeshoptLayout {
    uint64_t count = 0;
    uint64_t stride = 0;
    MeshoptMode mode = MeshoptMode::Attributes;
    MeshoptFilter filter = MeshoptFilter::None;
};

// False when this build has no meshoptimizer (the MinGW cross-build): every compressed view is then refused.
bool haveMeshoptDecoder();

// "" when the layout obeys EXT_meshopt_compression's rules (count >= 1; ATTRIBUTES: stride a multiple of 4 in 4..256;
// TRIANGLES: count a multiple of 3; TRIANGLES and INDICES: stride 2 or 4 and no filter; OCTAHEDRAL: stride 4 or 8;
// QUATERNION: 8; EXPONENTIAL: a multiple of 4); else the broken rule, e.g. "byteStride 6 is not a multiple of 4".
std::string checkMeshoptLayout(const MeshoptLayout& layout);

// Decodes `size` bytes of a stream into out, which holds count * stride bytes (the caller checked that product
// against its budget). "" on success, else why ("truncated or malformed stream (meshopt_decodeVertexBuffer: -2)").
// Never reads outside data[0, size) or writes outside out[0, count * stride) whatever the bytes are.
std::string decodeMeshoptStream(const uint8_t* data, size_t size, const MeshoptLayout& layout, uint8_t* out);

const char* meshoptModeName(MeshoptMode mode);
const char* meshoptFilterName(MeshoptFilter filter);

} // namespace breach::gltf
