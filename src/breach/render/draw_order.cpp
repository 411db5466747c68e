// Blend ordering.
#include "breach/render/draw_order.h"

#include <algorithm>
#include <numeric>

namespace breach {

double blendDistance(const Mesh& mesh, const glm::dmat4& world, const View& view) {
    glm::dvec3 c;
    double r;
    worldSphere(mesh, world, c, r);
    return glm::length(c - view.eye);
}

void sortBackToFront(std::vector<uint32_t>& objects, std::vector<double>& distances) {
    std::vector<size_t> order(objects.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (distances[a] != distances[b]) return distances[a] > distances[b];
        return objects[a] < objects[b];
    });
    std::vector<uint32_t> o(objects.size());
    std::vector<double> d(objects.size());
    for (size_t i = 0; i < order.size(); ++i) {
        o[i] = objects[order[i]];
        d[i] = distances[order[i]];
    }
    objects.swap(o);
    distances.swap(d);
}

} // namespace breach
