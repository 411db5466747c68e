#include "breach/scene/uv_transform.h"

#include <cmath>

namespace breach {

std::array<glm::vec3, 2> UvTransform::rows() const {
    // T * R * S with R = [cos sin; -sin cos] (the extension's matrix): column j of R*S is R's column j times scale j.
    const double c = std::cos(double(rotation)), s = std::sin(double(rotation));
    const double sx = scale.x, sy = scale.y;
    return {glm::vec3(float(c * sx), float(s * sy), offset.x), glm::vec3(float(-s * sx), float(c * sy), offset.y)};
}

} // namespace breach
