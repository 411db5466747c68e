// Shared frame state.
#include "breach/render/frame_setup.h"

#include "shared/constants.h"

namespace breach {

gpu::FrameData makeFrameData(const Scene& scene, const View& view, DebugView debug, const glm::dvec3& anchor) {
    gpu::FrameData f{};
    f.viewProj = view.viewProj;
    glm::vec3 dir = glm::normalize(glm::vec3(-0.35f, -0.8f, -0.5f));
    glm::vec3 radiance(2.6f);
    for (const Light& l : scene.lights)
        if (l.type == LightType::Directional) {
            dir = glm::normalize(l.direction);
            radiance = l.color * l.intensity;
            break;
        }
    f.sunDirection = glm::vec4(dir, 0.0f);
    f.sunRadiance = glm::vec4(radiance, 0.0f);
    f.ambient = glm::vec4(0.30f, 0.31f, 0.35f, 0.0f);
    f.params = glm::uvec4(uint32_t(debug), uint32_t(scene.objects.size()), uint32_t(view.planeCount), 0u);
    f.eyeFromAnchor = glm::vec4(glm::vec3(view.eye - anchor), 0.0f);
    for (int i = 0; i < 6; ++i) {
        const Plane& p = view.planes[size_t(i)];
        f.planes[i] = i < view.planeCount ? glm::vec4(glm::vec3(p.n), float(p.d)) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    }
    return f;
}

void beginFrame(const View& view) {
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glEnable(GL_FRAMEBUFFER_SRGB);
    glViewport(0, 0, GLsizei(view.width), GLsizei(view.height));
    glClearColor(0.030f, 0.036f, 0.048f, 1.0f);
    glClearDepth(0.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void FrameUniforms::create() {
    buffer_ = gl::createBuffer();
    glNamedBufferStorage(buffer_.get(), sizeof(gpu::FrameData), nullptr, GL_DYNAMIC_STORAGE_BIT);
}

void FrameUniforms::update(const gpu::FrameData& data) {
    glNamedBufferSubData(buffer_.get(), 0, sizeof(data), &data);
    glBindBufferBase(GL_UNIFORM_BUFFER, gpu::kFrameBinding, buffer_.get());
}

} // namespace breach
