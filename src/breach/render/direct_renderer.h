// The thesis's "default renderer": what a conventional GL application does. A VAO per mesh, per-object
// uniforms, textures bound per draw, one glDrawElements per visible object; its cull pass is the CPU
// double-precision reference (render/cull_reference.h), writing each view's visible lists.
// It is the reference image and the baseline of every speed-up, so it is correct and not slow on purpose:
// state changes are skipped when they repeat, and normal matrices are recomputed only for objects that moved.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/renderer.h"
#include "breach/render/shadow_pass.h"
#include "breach/resources/light_table.h"
#include "breach/resources/uniform_buffer.h"
#include "shared/frame.h"

#include <array>
#include <vector>

namespace breach {

class DirectRenderer final : public Renderer {
public:
    const char* name() const override { return "direct"; }
    bool init(const World& world, const RenderOptions& options, std::string& why) override;
    void updateScene(const World& world, const FrameContext& frame, FrameStats& stats) override;
    void cull(const World& world, ViewGpu& view, FrameStats& stats) override;
    void draw(const World& world, ViewGpu& view, const PassTarget& target, BucketMask buckets,
              FrameStats& stats) override;
    const platform::TaskPool* framePool() const override { return framePool_.get(); }

private:
    struct PerView; // visible lists of a view
    // Shadows: plan for the view, then per shadow view a CPU cull and one depth draw per caster into its tile.
    void shadowPasses(PerView& pv, ViewGpu& view, const World& world, FrameStats& stats);
    struct GpuMesh {
        gl::VertexArray vao;
        gl::Buffer vertices, indices;
        GLsizei indexCount = 0;
        bool hasUvs = false;
    };
    RenderOptions options_;
    gl::Program program_;
    gl::Program depthProgram_; // shadow depth passes
    bool shadows_ = false;
    ShadowAtlas atlas_;
    ShadowSettings shadowSettings_;
    std::unique_ptr<platform::TaskPool> framePool_; // the casters' bounds' (platform::uploadThreads at init)
    CasterBounds casterBounds_;                     // kept by updateScene
    UniformBuffer<gpu::FrameData> frameUniforms_;
    LightTable lights_; // relative to the frame's anchor
    std::vector<GpuMesh> meshes_;
    std::vector<gl::Texture> textures_;
    std::array<std::vector<uint32_t>, kBucketCount> buckets_;
    std::vector<glm::mat3> normalMatrices_;
    bool warnedUndrawable_ = false;
};

} // namespace breach
