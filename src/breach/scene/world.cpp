// World state: transforms and change tracking; the animation used by --animate.
#include "breach/scene/world.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <numeric>

namespace breach {

World::World(const Scene& scene) : scene_(&scene) {
    transforms_.reserve(scene.objects.size());
    for (const Object& o : scene.objects) transforms_.push_back(makeAffine(o.world));
    finite_.assign(transforms_.size(), 1);
    for (size_t i = 0; i < transforms_.size(); ++i) updateFinite(i);
    changed_.resize(transforms_.size());
    std::iota(changed_.begin(), changed_.end(), 0u);
}

void World::animate(double t) {
    const Scene& s = *scene_;
    changed_.resize(transforms_.size());
    for (size_t i = 0; i < transforms_.size(); ++i) {
        const Object& o = s.objects[i];
        const Mesh& m = s.meshes[o.mesh];
        glm::dvec3 c = glm::dvec3(o.world * glm::dvec4(glm::dvec3(m.sphere.center), 1.0));
        // Axis and rate from the index (golden-ratio hashing): varied, reproducible, no state.
        double h = double(i) * 0.6180339887498949;
        h -= double(uint64_t(h));
        glm::dvec3 axis = glm::normalize(glm::dvec3(std::cos(h * 6.283), 1.0, std::sin(h * 6.283)));
        double angle = t * (0.5 + h);
        glm::dmat4 r = glm::translate(glm::dmat4(1.0), c) * glm::rotate(glm::dmat4(1.0), angle, axis) *
                       glm::translate(glm::dmat4(1.0), -c);
        transforms_[i] = makeAffine(r * o.world);
        updateFinite(i);
        changed_[i] = uint32_t(i);
    }
    allChanged_ = true;
}

void World::updateFinite(size_t object) {
    bool ok = true;
    const AffineTransform& m = transforms_[object];
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) ok = ok && std::isfinite(m.linear[c][r]); // Inf where the double was beyond
    for (int r = 0; r < 3; ++r)
        ok = ok && std::isfinite(m.translation[r]) && std::abs(m.translation[r]) <= double(FLT_MAX);
    if (bool(finite_[object]) != ok) undrawable_ += ok ? size_t(-1) : 1;
    finite_[object] = ok ? 1 : 0;
}

void World::setTransform(size_t object, const glm::dmat4& world) {
    transforms_[object] = makeAffine(world);
    bool lastRowFinite = true;
    for (int c = 0; c < 4; ++c) lastRowFinite = lastRowFinite && std::isfinite(world[c][3]);
    // A NaN in the dropped row would otherwise go unseen: keep it where every reader of the 3x4 finds it.
    if (!lastRowFinite) transforms_[object].translation = glm::dvec3(std::numeric_limits<double>::quiet_NaN());
    updateFinite(object);
    if (!allChanged_) changed_.push_back(uint32_t(object));
}

void World::clearChanges() {
    changed_.clear();
    allChanged_ = false;
}

} // namespace breach
