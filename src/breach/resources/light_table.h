// The scene's point and spot lights on the GPU (kLightBinding), as LightRecords relative to the frame's anchor.
// Directional lights stay in FrameData (the sun); this table is what the Forward+ tiles index.
#pragma once

#include "breach/gl/handles.h"
#include "breach/scene/scene.h"
#include "shared/gpu_records.h"

#include <vector>

namespace breach {

// A light without a range (KHR_lights_punctual: infinite) is given the distance where colour * intensity / d^2
// falls to kLightCutoff: below a thousandth of the radiance of a white surface under the default sun it changes
// no 8-bit pixel after tone mapping, and a finite sphere is what tile culling can test.
constexpr float kLightCutoff = 1.0f / 1024.0f;

// The range the shading and the culling use for light l (its own, or the cutoff range). Always > 0 and finite for a
// light with positive intensity; 0 for a light that emits nothing (it is left out of the table).
float effectiveLightRange(const Light& l);

// LightRecords of the scene's point and spot lights, in scene order, positions relative to anchor. Lights with no
// emission or non-finite data are left out (and counted by the caller through the size).
std::vector<gpu::LightRecord> makeLightRecords(const Scene& scene, const glm::dvec3& anchor);

class LightTable {
public:
    void create(const Scene& scene);
    // Rewrites the positions when the anchor moved (lights are static: 64 bytes a light per anchor move).
    void update(const glm::dvec3& anchor);
    void bind() const;
    uint32_t count() const { return count_; }
    GLuint buffer() const { return buffer_.get(); }

private:
    const Scene* scene_ = nullptr;
    gl::Buffer buffer_;
    uint32_t count_ = 0;
    glm::dvec3 anchor_{0.0};
    bool written_ = false;
};

} // namespace breach
