// Per-frame world state over a Scene: current object transforms and which ones changed since the last upload.
#pragma once

#include "breach/scene/object_transforms.h"
#include "breach/scene/scene.h"

#include <vector>

namespace breach {

class World {
public:
    explicit World(const Scene& scene);

    const Scene& scene() const { return *scene_; }
    // Object -> world. Stored as an AffineTransform (64 bytes an object: the translation in double, the linear part
    // rounded to float, the precision every renderer draws with; the last row (0, 0, 0, 1) implied): the dynamic
    // upload reads every one of them each frame, and that read is most of its memory traffic. transform() gives
    // back the translation as set and each linear entry as the nearest float to the one set.
    glm::dmat4 transform(size_t object) const { return toMat4(transforms_[object]); }
    const AffineTransform* affine() const { return transforms_.data(); } // objectCount() of them, for bulk readers
    size_t objectCount() const { return transforms_.size(); }

    // --animate: every object turns about its own bounding-sphere centre, at its own rate and axis, so every
    // object moves every frame (the fully dynamic case of the benchmark). Deterministic in t.
    void animate(double t);

    // Moves one object (an editor, a physics step); recorded as a change. world is affine: its last row is not kept,
    // except that a non-finite value there makes the object undrawable, as one anywhere else does.
    void setTransform(size_t object, const glm::dmat4& world);

    // False when the object's transform has a NaN, an Inf or a value beyond float range: every renderer skips
    // such an object (it has no place to be drawn) and warns once per scene.
    bool drawable(size_t object) const { return finite_[object] != 0; }
    size_t undrawableCount() const { return undrawable_; }

    // Objects changed since clearChanges() (all of them right after construction).
    const std::vector<uint32_t>& changed() const { return changed_; }
    bool allChanged() const { return allChanged_; }
    void clearChanges();

private:
    const Scene* scene_;
    std::vector<AffineTransform> transforms_;
    std::vector<uint8_t> finite_;
    size_t undrawable_ = 0;
    void updateFinite(size_t object);
    std::vector<uint32_t> changed_;
    bool allChanged_ = true;
};

} // namespace breach
