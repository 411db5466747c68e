// One view of a frame on the GPU: its camera, its own UBO (matrices, frustum planes, viewport, the offset of the
// eye from the frame's anchor, debug view) and its own cull outputs, which the renderer that culls it keeps here
// (commands, draw counts, counters and the back-to-front order of blended objects for the GPU-driven renderer;
// the visible lists for the direct one). Created, resized and destroyed by the caller; any number of views read
// one GpuScene per frame without touching each other. Room for a depth pyramid and last frame's visibility:
// they are per-view renderer state too.
#pragma once

#include "breach/render/pass.h"
#include "breach/render/renderer_types.h"
#include "breach/render/view.h"
#include "breach/resources/uniform_buffer.h"
#include "shared/frame.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace breach {

// Per-view data a renderer keeps in the view (its cull outputs). resize: the view's viewport changed.
class ViewState {
public:
    virtual ~ViewState() = default;
    virtual void resize(uint32_t width, uint32_t height) {
        (void)width;
        (void)height;
    }
};

class ViewGpu {
public:
    // name: used in GPU timer scopes ("cull.<name>", "draw.<name>": scope) and late counters.
    explicit ViewGpu(std::string name, DebugView debug = DebugView::None);
    ViewGpu(const ViewGpu&) = delete;
    ViewGpu& operator=(const ViewGpu&) = delete;

    const std::string& name() const { return name_; }
    // The timer scope and report name of this view's pass p: "<pass>.<name>" (render/pass.h).
    const std::string& scope(Pass p) const { return scopes_[size_t(p)]; }

    // The camera for the coming frames; a new size regrows the renderer's size-dependent state.
    void setView(const View& view);
    // Same camera, new viewport size (the projection keeps its field of view and takes the new aspect).
    void resize(uint32_t width, uint32_t height);
    const View& view() const { return view_; }
    void setDebugView(DebugView d) {
        debug_ = d;
        dirty_ = true;
    }
    DebugView debugView() const { return debug_; }
    // Line segments the renderer's overlay pass draws over this view's frame (the viewer's frozen culling frustum):
    // pairs of world points, one colour per set, kept until replaced. None: no overlay pass for them.
    struct LineSet {
        std::vector<glm::dvec3> segments;
        glm::vec4 color{1.0f};
    };
    void setDebugLines(std::vector<LineSet> sets) { lines_ = std::move(sets); }
    const std::vector<LineSet>& debugLines() const { return lines_; }

    // Writes the UBO for this frame (anchor: the frame's object-translation origin). Once per frame: later calls
    // with the same frame number write nothing, unless the view changed in between.
    void updateUniforms(uint64_t frame, const glm::dvec3& anchor);
    void bindUniforms() const;
    const gpu::ViewData& uniforms() const { return data_; }

    // The renderer's state in this view, created on first use; a different renderer replaces it.
    template <class T>
    T& state(const void* owner) {
        if (owner_ != owner || !state_) {
            state_ = std::make_unique<T>();
            owner_ = owner;
        }
        return static_cast<T&>(*state_);
    }

private:
    std::string name_;
    std::array<std::string, kPassCount> scopes_;
    View view_;
    DebugView debug_;
    std::vector<LineSet> lines_;
    UniformBuffer<gpu::ViewData> ubo_;
    gpu::ViewData data_{};
    uint64_t uploadedFrame_ = ~0ull;
    glm::dvec3 uploadedAnchor_{0.0};
    bool dirty_ = true;
    std::unique_ptr<ViewState> state_;
    const void* owner_ = nullptr;
};

// The ViewData of a view: camera-relative matrices, planes and eye - anchor.
gpu::ViewData makeViewData(const View& view, DebugView debug, const glm::dvec3& anchor);

} // namespace breach
