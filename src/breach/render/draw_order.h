// Back-to-front order of blended objects, per view (each view sorts from its own eye).
#pragma once

#include "breach/render/view.h"
#include "breach/scene/buckets.h"

#include <vector>

namespace breach {

// Sort key of a blended object: distance from the eye to its world bounding-sphere centre.
double blendDistance(const Mesh& mesh, const glm::dmat4& world, const View& view);

// Sorts blended objects back to front by the distance of their world sphere centre to the eye (ties by index),
// in place. distances[i] belongs to objects[i].
void sortBackToFront(std::vector<uint32_t>& objects, std::vector<double>& distances);

} // namespace breach
