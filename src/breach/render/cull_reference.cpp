// Double-precision reference frustum test.
#include "breach/render/cull_reference.h"

#include <cmath>

namespace breach {

bool objectInFrustum(const View& view, const Mesh& mesh, const glm::dmat4& world) {
    glm::dvec3 c;
    double r;
    worldSphere(mesh, world, c, r);
    c -= view.eye;
    bool straddles = false;
    for (int i = 0; i < view.planeCount; ++i) {
        const Plane& p = view.planes[size_t(i)];
        double d = glm::dot(p.n, c) + p.d;
        if (d < -r) return false;
        straddles = straddles || d < r;
    }
    if (!straddles) return true;
    glm::dmat3 lin(world);
    glm::dvec3 bc = lin * glm::dvec3(mesh.bounds.center()) + glm::dvec3(world[3]) - view.eye;
    glm::dvec3 h = 0.5 * glm::dvec3(mesh.bounds.extent());
    glm::dmat3 a;
    for (int col = 0; col < 3; ++col)
        for (int row = 0; row < 3; ++row) a[col][row] = std::abs(lin[col][row]);
    glm::dvec3 e = a * h;
    for (int i = 0; i < view.planeCount; ++i) {
        const Plane& p = view.planes[size_t(i)];
        glm::dvec3 an(std::abs(p.n.x), std::abs(p.n.y), std::abs(p.n.z));
        if (glm::dot(p.n, bc) + p.d < -glm::dot(an, e)) return false;
    }
    return true;
}

} // namespace breach
