// The per-frame object transform upload's CPU half: World transforms (column-major double 3x4 affine,
// glm::dmat4x3: 96 bytes, the last row (0, 0, 0, 1) implied) into the 48-byte records the shaders read
// (gpu::ObjectTransform: rows of the 3x4 affine, translation - anchor in w), written
// sequentially with streaming stores, finiteness checked on the way. GL-free, so unit tests compare it with the
// scalar reference and the benchmark measures it against memcpy.
#pragma once

#include <glm/mat4x3.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>

namespace breach {

constexpr size_t kTransformFloats = 12; // floats per record: 3 rows of 4
constexpr size_t kTransformBytes = kTransformFloats * sizeof(float);

// Writes records [0, count) of world into out (count * 12 floats; 16-byte aligned out gets non-temporal stores).
// A record is finite when its 12 floats are (a double beyond float range becomes Inf on conversion); a non-finite
// record is written as zeros, so no NaN ever reaches the GPU, and finite[i] says which (1 finite, 0 not). Returns
// the number of non-finite records. The SSE2 path and packTransformsScalar give the same bits (both round each
// double once to nearest float, translation after the double subtraction).
size_t packTransforms(const glm::dmat4x3* world, size_t count, const glm::dvec3& anchor, float* out, uint8_t* finite);
size_t packTransformsScalar(const glm::dmat4x3* world, size_t count, const glm::dvec3& anchor, float* out,
                            uint8_t* finite);

} // namespace breach
