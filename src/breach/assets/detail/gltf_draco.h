// Private to the glTF importer: KHR_draco_mesh_compression, decoded by Debian's libdraco (when compiled in:
// cmake/optional_decoders.cmake). Not tinygltf's TINYGLTF_ENABLE_DRACO path: that code runs inside the parse, before
// any reference is checked, indexes bufferViews/buffers/attributes unchecked, dereferences a missing attribute id,
// overwrites the accessors' counts with the stream's instead of checking them, and truncates indices to the
// accessor's width; Debian's libtinygltf is not built with it either.
#pragma once

#include "breach/assets/detail/gltf_guard.h"

#include <cstdint>

namespace breach::gltf {

// Decodes each primitive's draco stream and points the primitive's attributes and indices at new accessors over new
// buffers holding the decoded data in the old accessors' layout (tightly packed), so gltf_mesh reads it like any
// other primitive. The old accessors stay as they were (they may be shared). Runs after validateModel: references
// and bufferView ranges are checked; what this appends is valid by construction.
// Checked, each a one-line failure naming "meshes[m].primitives[p].extensions.KHR_draco_mesh_compression": the
// extension's bufferView and attribute names, the decoded bytes the accessors describe against
// limits.maxDecodedGeometryBytes (before draco runs), draco's own decode, every mapped attribute present in the
// stream with the accessor's count, componentType and component count, every index below the vertex count and
// within the indices accessor's type, and the face count against the indices accessor.
// Without draco compiled in this does nothing: a file that requires the extension was refused earlier, one that
// merely uses it is read from its uncompressed fallback accessors.
void decodeDracoPrimitives(tinygltf::Model& model, const ImportLimits& limits);

// The triangle count an edgebreaker stream declares, before anything is decoded; 0 when unreadable (draco then
// fails on the same bytes), for sequential streams (their decoder holds the count to the bytes left, 3 a triangle),
// or without draco. decodeDracoPrimitives holds it to the accessors' count first, because draco 1.5.5's edgebreaker
// decoder sizes its corner table from it before reading a single triangle: a 110-byte stream (found by fuzz_draco
// against an instrumented build of draco's source) made it ask for 3.8 GB; draco 1.5.7 has the same code.
uint64_t dracoDeclaredFaces(const uint8_t* bytes, size_t size);

} // namespace breach::gltf
