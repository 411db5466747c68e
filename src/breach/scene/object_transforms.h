// The per-frame object transform upload's CPU half: World transforms (AffineTransform: double translation, float
// linear part, 64 bytes) into the 48-byte records the shaders read (gpu::ObjectTransform: rows of the 3x4 affine,
// translation - anchor in w), written sequentially with streaming stores, finiteness checked on the way. GL-free, so
// unit tests compare it with the scalar reference and the benchmark measures it against memcpy.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>

namespace breach {

constexpr size_t kTransformFloats = 12; // floats per record: 3 rows of 4
constexpr size_t kTransformBytes = kTransformFloats * sizeof(float);

// An object's transform as the World keeps it: the translation in double (a position far from the origin stays exact
// until it is made relative to the anchor), the linear 3x3 already rounded to float, which is the precision every
// renderer draws it with (the GPU record's rows, the direct path's model matrix). 64 bytes, where a double 3x4 is 96:
// the dynamic upload reads every one of them each frame and is bound by that traffic. The last row of the 4x4 is
// (0, 0, 0, 1), implied.
struct AffineTransform {
    glm::dvec3 translation{0.0};
    glm::mat3 linear{1.0f}; // column-major, as glm: linear[column][row]
    float unused = 0.0f;    // pads to 64 bytes; the kernel's last linear load reads it (and discards it)
};
static_assert(sizeof(AffineTransform) == 64, "AffineTransform is one 64-byte line");

// m's affine part: each linear entry rounded once to nearest float (beyond float range: +-Inf, NaN stays NaN), the
// translation kept in double. The last row is not looked at (World::setTransform checks it).
AffineTransform makeAffine(const glm::dmat4& m);
// Back to a 4x4: the float linear entries widened exactly, the translation as kept, the last row (0, 0, 0, 1).
glm::dmat4 toMat4(const AffineTransform& a);

// How packTransforms writes 16-byte aligned output: non-temporal (streaming) stores that bypass the caches, or
// plain stores. Unaligned output always gets plain stores.
enum class TransformStores { Streaming, Cached };

// Writes records [0, count) of world into out (count * 12 floats; 16-byte aligned out gets `stores`).
// A record is finite when its 12 floats are (a translation beyond float range becomes Inf on conversion); a non-finite
// record is written as zeros, so no NaN ever reaches the GPU, and finite[i] says which (1 finite, 0 not). Returns
// the number of non-finite records. The SSE2 path and packTransformsScalar give the same bits: the linear floats as
// stored, the translation rounded once to nearest float after the double subtraction. For an AffineTransform made
// by makeAffine(m), the record is bit for bit the one made from m's doubles directly (one rounding either way).
size_t packTransforms(const AffineTransform* world, size_t count, const glm::dvec3& anchor, float* out,
                      uint8_t* finite, TransformStores stores = TransformStores::Streaming);
size_t packTransformsScalar(const AffineTransform* world, size_t count, const glm::dvec3& anchor, float* out,
                            uint8_t* finite);

} // namespace breach
