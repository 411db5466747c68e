#include "breach/resources/light_table.h"

#include "shared/constants.h"

#include <algorithm>
#include <cmath>

namespace breach {

namespace {
bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
} // namespace

float effectiveLightRange(const Light& l) {
    const float peak = std::max({l.color.r, l.color.g, l.color.b}) * l.intensity;
    if (!(peak > 0.0f) || !std::isfinite(peak)) return 0.0f;
    const float cutoffRange = std::sqrt(peak / kLightCutoff);
    return l.range > 0.0f && std::isfinite(l.range) ? l.range : cutoffRange;
}

std::vector<gpu::LightRecord> makeLightRecords(const Scene& scene, const glm::dvec3& anchor) {
    std::vector<gpu::LightRecord> out;
    for (size_t li = 0; li < scene.lights.size(); ++li) {
        const Light& l = scene.lights[li];
        if (l.type == LightType::Directional) continue;
        const float range = effectiveLightRange(l);
        if (range <= 0.0f || !finite3(l.position) || !finite3(l.color)) continue;
        gpu::LightRecord r{};
        r.positionRange = glm::vec4(glm::vec3(l.position - anchor), range);
        r.colorSpotScale = glm::vec4(l.color * l.intensity, 0.0f);
        r.directionSpotOffset = glm::vec4(0.0f, 0.0f, -1.0f, 1.0f);
        r.params = glm::uvec4(gpu::kLightPoint, uint32_t(li), 0u, 0u);
        if (l.type == LightType::Spot) {
            glm::vec3 d = l.direction;
            const float len = glm::length(d);
            d = len > 0.0f && std::isfinite(len) ? d / len : glm::vec3(0.0f, 0.0f, -1.0f);
            // KHR_lights_punctual's smooth cone: clamp(cd * scale + offset, 0, 1)^2 with cd = dot(spot dir, -L).
            const float cosOuter = std::cos(l.outerCone);
            const float cosInner = std::cos(std::min(l.innerCone, l.outerCone));
            const float scale = 1.0f / std::max(1e-4f, cosInner - cosOuter);
            r.colorSpotScale.w = scale;
            r.directionSpotOffset = glm::vec4(d, -cosOuter * scale);
            r.params.x = gpu::kLightSpot;
        }
        out.push_back(r);
    }
    return out;
}

void LightTable::create(const Scene& scene) {
    scene_ = &scene;
    const auto records = makeLightRecords(scene, glm::dvec3(0.0));
    count_ = uint32_t(records.size());
    buffer_ = gl::createBuffer();
    glNamedBufferStorage(buffer_.get(), GLsizeiptr(std::max<size_t>(records.size(), 1) * sizeof(gpu::LightRecord)),
                         nullptr, GL_DYNAMIC_STORAGE_BIT);
    written_ = false;
}

void LightTable::update(const glm::dvec3& anchor) {
    if (!scene_ || count_ == 0 || (written_ && anchor == anchor_)) return;
    const auto records = makeLightRecords(*scene_, anchor);
    glNamedBufferSubData(buffer_.get(), 0, GLsizeiptr(records.size() * sizeof(gpu::LightRecord)), records.data());
    anchor_ = anchor;
    written_ = true;
}

void LightTable::bind() const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightBinding, buffer_.get()); }

} // namespace breach
