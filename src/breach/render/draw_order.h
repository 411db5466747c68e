// Which pipeline state an object is drawn with and in what order; both renderers follow it so they draw alike.
#pragma once

#include "breach/render/view.h"
#include "breach/scene/scene.h"

#include <array>
#include <cstdint>
#include <vector>

namespace breach {

// Opaque before alpha-tested before blended; blended last, back to front, without depth writes.
enum class Bucket : uint8_t { Opaque = 0, OpaqueDoubleSided, Mask, MaskDoubleSided, Blend, Count };
constexpr size_t kBucketCount = size_t(Bucket::Count);

Bucket bucketOf(const Material& m);
inline bool isDoubleSided(Bucket b) { return b == Bucket::OpaqueDoubleSided || b == Bucket::MaskDoubleSided; }

// Objects per bucket in object-index order.
std::array<std::vector<uint32_t>, kBucketCount> bucketObjects(const Scene& scene);

// Sort key of a blended object: distance from the eye to its world bounding-sphere centre.
double blendDistance(const Mesh& mesh, const glm::dmat4& world, const View& view);

// Sorts blended objects back to front by the distance of their world sphere centre to the eye (ties by index),
// in place. distances[i] belongs to objects[i].
void sortBackToFront(std::vector<uint32_t>& objects, std::vector<double>& distances);

} // namespace breach
