// Small helpers shared by the shadow planning files (shadow_atlas_alloc, shadow_cameras, shadow_cascades,
// shadow_plan); not part of their API.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace breach::shadow_detail {

// The largest power of two <= v (at most 2^31); 0 for 0.
inline uint32_t pow2Floor(uint64_t v) {
    if (v == 0) return 0;
    uint64_t p = 1;
    while (p * 2 <= v && p < (1ull << 31)) p *= 2;
    return uint32_t(p);
}

inline bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// The world up of a light camera looking along unitDirection: +Y, or +Z within about 8 degrees of the Y axis.
inline glm::dvec3 stableUp(const glm::dvec3& unitDirection) {
    return std::abs(unitDirection.y) > 0.99 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(0.0, 1.0, 0.0);
}

} // namespace breach::shadow_detail
