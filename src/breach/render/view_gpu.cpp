// Per-view GPU state.
#include "breach/render/view_gpu.h"

#include "shared/constants.h"

#include <algorithm>

namespace breach {

gpu::ViewData makeViewData(const View& view, DebugView debug, const glm::dvec3& anchor) {
    gpu::ViewData d{};
    d.viewProj = view.viewProj;
    d.eyeFromAnchor = glm::vec4(glm::vec3(view.eye - anchor), 0.0f);
    d.params = glm::uvec4(uint32_t(debug), uint32_t(view.planeCount), view.width, view.height);
    for (int i = 0; i < 6; ++i) {
        const Plane& p = view.planes[size_t(i)];
        d.planes[i] = i < view.planeCount ? glm::vec4(glm::vec3(p.n), float(p.d)) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    }
    // Perspective projections put -z in w (projection[2][3] = -1); orthographic ones have 0 there. Either way
    // projection[1][1] maps a world length (at distance 1, or anywhere) to half the viewport's height.
    const bool perspective = view.projection[2][3] != 0.0;
    d.lod = glm::vec4(float(0.5 * double(view.height) * view.projection[1][1]), perspective ? 1.0f : 0.0f,
                      perspective ? std::max(view.znear, 0.0f) : 0.0f, 0.0f);
    return d;
}

ViewGpu::ViewGpu(std::string name, DebugView debug)
    : name_(std::move(name)), debug_(debug) {
    for (size_t p = 0; p < kPassCount; ++p) scopes_[p] = std::string(passName(Pass(p))) + "." + name_;
}

void ViewGpu::setView(const View& view) {
    bool resized = view.width != view_.width || view.height != view_.height;
    view_ = view;
    dirty_ = true;
    if (resized && state_) state_->resize(view.width, view.height);
}

void ViewGpu::resize(uint32_t width, uint32_t height) { setView(resizeView(view_, width, height)); }

void ViewGpu::updateUniforms(uint64_t frame, const glm::dvec3& anchor) {
    if (!ubo_) ubo_.create();
    if (frame == uploadedFrame_ && anchor == uploadedAnchor_ && !dirty_) return;
    data_ = makeViewData(view_, debug_, anchor);
    ubo_.write(data_);
    uploadedFrame_ = frame;
    uploadedAnchor_ = anchor;
    dirty_ = false;
}

void ViewGpu::bindUniforms() const { ubo_.bind(gpu::kViewBinding); }

} // namespace breach
