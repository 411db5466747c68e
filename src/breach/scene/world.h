// Per-frame world state over a Scene: current object transforms and which ones changed since the last upload.
#pragma once

#include "breach/scene/scene.h"

#include <vector>

namespace breach {

class World {
public:
    explicit World(const Scene& scene);

    const Scene& scene() const { return *scene_; }
    const glm::dmat4& transform(size_t object) const { return transforms_[object]; }
    size_t objectCount() const { return transforms_.size(); }

    // --animate: every object turns about its own bounding-sphere centre, at its own rate and axis, so every
    // object moves every frame (the fully dynamic case of the benchmark). Deterministic in t.
    void animate(double t);

    // Moves one object (an editor, a physics step); recorded as a change.
    void setTransform(size_t object, const glm::dmat4& world);

    // Objects changed since clearChanges() (all of them right after construction).
    const std::vector<uint32_t>& changed() const { return changed_; }
    bool allChanged() const { return allChanged_; }
    void clearChanges();

private:
    const Scene* scene_;
    std::vector<glm::dmat4> transforms_;
    std::vector<uint32_t> changed_;
    bool allChanged_ = true;
};

} // namespace breach
