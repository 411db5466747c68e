// The GPU-driven renderer's state in one view (ViewGpu::state): its command source's outputs, its slot order,
// and what its passes keep between frames (the Forward+ depth and light grid, the shadow plan, the occlusion
// history), and one draw's pass run. Private to render/indirect_renderer.cpp, indirect_passes.cpp and
// indirect_occlusion_passes.cpp.
#pragma once

#include "breach/render/indirect_renderer.h"
#include "breach/render/light_grid.h"

#include <algorithm>
#include <optional>

namespace breach {

struct IndirectRenderer::PerView : ViewState {
    std::unique_ptr<SourceView> commands; // the command source's outputs for this view
    std::array<std::vector<uint32_t>, kBucketCount> order; // slot order per bucket (blended: back to front)
    std::vector<double> blendDistances;
    bool ordered = false;
    // Forward+: the view's depth pre-pass target and light grid (created on first use, sized to the viewport).
    struct Lighting {
        LightGrid grid;
        gl::Texture depth;
        gl::Framebuffer fbo;
        glm::ivec2 size{0, 0};
        void resize(glm::ivec2 viewport) {
            if (size == viewport) return;
            depth = gl::createTexture(GL_TEXTURE_2D);
            glTextureStorage2D(depth.get(), 1, GL_DEPTH_COMPONENT32F, viewport.x, viewport.y);
            glTextureParameteri(depth.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
            glTextureParameteri(depth.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
            fbo = gl::createFramebuffer();
            glNamedFramebufferTexture(fbo.get(), GL_DEPTH_ATTACHMENT, depth.get(), 0);
            glNamedFramebufferDrawBuffer(fbo.get(), GL_NONE);
            size = viewport;
        }
    };
    std::unique_ptr<Lighting> lighting;
    std::unique_ptr<ViewShadows> shadows; // a main view's shadow plan, shadow views and ShadowBlock
    // --cull occlusion: history, pyramid and the late phase's outputs (render/occlusion.h).
    std::unique_ptr<ViewOcclusion> occlusion;
    uint64_t culledFrame = ~0ull; // the frame of the last cull: its draw runs the late phase
    bool lateReady = false;       // the late outputs hold that cull's result (a frozen view draws them again)
    bool warnedNoPyramid = false;
};

// One view's draw in progress: its inputs, its pass list and the state its consecutive passes into one target
// share (openDepth, openColor).
struct IndirectRenderer::PassRun {
    PerView& pv;
    ViewGpu& view;
    const World& world;
    const PassTarget& target;
    BucketMask mask;
    FrameStats& stats;
    std::vector<Pass> passes;
    enum class Open { None, Depth, Color } open = Open::None;
    std::optional<gl::StateScope> state;
    bool rebind = false; // the late cull bound its buffers at the shared points since the target was opened
    bool has(Pass p) const { return std::find(passes.begin(), passes.end(), p) != passes.end(); }
};

} // namespace breach
