// The CPU, double-precision frustum test every renderer's culling is measured against: sphere first, then the
// world-space box where the sphere touches a plane (the same two tests cull_common.glsl runs in float).
#pragma once

#include "breach/render/view.h"

namespace breach {

bool objectInFrustum(const View& view, const Mesh& mesh, const glm::dmat4& world);

} // namespace breach
