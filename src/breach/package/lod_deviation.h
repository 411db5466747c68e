// How far a LOD level of a mesh strays from its level 0, measured on the surfaces (not meshoptimizer's quadric
// estimate, which bounds neither the distance nor what shading sees): buildLods stores what this finds.
#pragma once

#include "breach/scene/scene.h"

#include <cstdint>
#include <vector>

namespace breach {

struct LodDeviation {
    // Object space, both ways: from level 0's surface (the vertices the level dropped) to the level's nearest surface
    // point, and from the level's surface (its triangles' centroids) to level 0's. Samples, not a Hausdorff bound.
    float distance = 0.0f;
    // The largest angle (radians) between the interpolated normal at a sample and the interpolated normal of the
    // other surface near it: the smallest angle among its points within sameSurface of the nearest one (a crease
    // has two faces at distance 0, a thin plate two faces a thickness apart). 0 for a mesh without normals (the
    // renderers shade it flat).
    float normalRadians = 0.0f;
    // The normal deviation as a length: at each sample, its angle (radians) times the longest edge of the triangle
    // that interpolates the deviating normals (a wrong normal spread over a large triangle shades a large area
    // wrong, like a surface tilted over that length). buildLods stores the larger of this and distance.
    float shadingLength = 0.0f;
};

// level: a triangle list over mesh's vertices (MeshLod::indices). sameSurface: object-space distance within which
// points of the other surface count as the same place for the normal match (buildLods: meshopt's error estimate);
// at least a millionth of the mesh's extent. Deterministic.
LodDeviation measureLodDeviation(const Mesh& mesh, const std::vector<uint32_t>& level, float sameSurface = 0.0f);

} // namespace breach
