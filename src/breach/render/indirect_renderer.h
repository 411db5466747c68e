// The GPU-driven renderer (the thesis's core): all meshes in one pool pulled by gl_VertexID, objects and
// materials in storage buffers (resources/gpu_scene.h), compute culling per view that writes
// DrawElementsIndirectCommands into the view's own buffers, and one multi-draw per pipeline bucket. The CPU's
// per-frame work does not grow with the object count (only changed objects are uploaded, once per frame
// whatever the number of views; blended objects, if any, are ordered on the CPU per view: see draw order below).
//
// Capability ladder, each rung selectable with --path:
//   mdic         compaction + glMultiDrawElementsIndirectCount (GL 4.6 or ARB_indirect_parameters)
//   mdi          every slot a command, instanceCount 0 when culled, glMultiDrawElementsIndirect
//   baseinstance mdi without ARB_shader_draw_parameters: object id through baseInstance as an instanced attribute
// Draw order: buckets as the direct renderer (opaque, double-sided, masked, blended); inside a bucket object order,
// which the stable compaction preserves. Blended objects are sorted back to front on the CPU for each view and
// that view's slot order uploaded (O(blended) CPU work, none when the scene has no blending).
#pragma once

#include "breach/gl/handles.h"
#include "breach/gl/loader.h"
#include "breach/render/cpu_commands.h"
#include "breach/render/gpu_cull.h"
#include "breach/render/index_expansion.h"
#include "breach/render/occlusion.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/renderer.h"
#include "breach/render/shadow_pass.h"
#include "breach/resources/gpu_scene.h"

namespace breach {

// Where draw commands come from: the GPU (the renderer proper) or, for the benchmark's comparison, the CPU.
enum class CommandSource { Gpu, CpuMdi, CpuInstanced };

class IndirectRenderer final : public Renderer {
public:
    // expand: the thesis's draw method (GPU source only): the cull's commands expanded into one index stream per
    // bucket, one glDrawElementsIndirect each (render/index_expansion.h).
    explicit IndirectRenderer(CommandSource source = CommandSource::Gpu, bool expand = false)
        : source_(source), expand_(expand && source == CommandSource::Gpu) {}
    const char* name() const override {
        return expand_ ? "expand"
               : source_ == CommandSource::Gpu ? "indirect"
               : source_ == CommandSource::CpuMdi ? "mdi-cpu"
                                                  : "instanced";
    }
    bool init(const World& world, const RenderOptions& options, std::string& why) override;
    void updateScene(const World& world, const FrameContext& frame, FrameStats& stats) override;
    void cull(const World& world, ViewGpu& view, FrameStats& stats) override;
    void draw(const World& world, ViewGpu& view, const PassTarget& target, BucketMask buckets,
              FrameStats& stats) override;
    std::vector<LateCounters> collectLateCounters(ViewGpu& view, bool wait) override;
    std::string pathName() const override;
    std::string vertexFetchName() const override;
    PoolUploads poolUploads() const override;
    const platform::TaskPool* framePool() const override { return framePool_.get(); }

    // For tests: the command buffer and per-bucket counts of the view's last cull (waits for the GPU).
    struct CommandDump {
        std::vector<gpu::DrawCommand> commands; // per bucket, the commands the draw consumed
        std::vector<uint32_t> bucketDraws;      // draws per bucket (count buffer, or non-zero instances in MDI)
    };
    CommandDump dumpCommands(ViewGpu& view);
    const GpuScene& scene() const { return scene_; }

    // The rung Auto picks on this driver for commands from `source` (from measurements in bench/RESULTS.md).
    static DrawPath defaultPath(const gl::ContextInfo& info, CommandSource source = CommandSource::Gpu);
    // The vertex fetch Auto picks on this driver (idem).
    static VertexFetch defaultFetch(const gl::ContextInfo& info);

private:
    struct PerView; // this renderer's state in a ViewGpu
    PerView& perView(ViewGpu& view);
    // expanded: the expand renderer's indices of that cull (one indexed draw per bucket instead of a multi-draw).
    void submitGpu(gl::StateScope& state, const CullOutputs& cull, BucketMask mask, uint64_t& draws,
                   const ExpandedIndices* expanded = nullptr) const;
    // The colour pass's state: target bound (and cleared as it says), raster state, scene and view bindings,
    // the colour program and what it reads (light grid, shadows), the vertex array.
    void beginColorPass(gl::StateScope& state, PerView& pv, ViewGpu& view, const PassTarget& target);
    // --cull occlusion: the view's pyramid (from depthTexture, the Forward+ pre-pass's depth of the viewport's
    // size, or else from target's depth), then the late cull phase. Once per cull: a frozen view reuses both.
    void occlusionLate(PerView& pv, ViewGpu& view, const PassTarget& target, GLuint depthTexture, FrameStats& stats);
    // Inside a pass that just drew the early set: the late phase (runLate: the view was culled this frame) and its
    // set, or, for a frozen view, the last cull's late set. scope (named scopeName) is ended and resumed around it.
    void drawLateSet(gl::StateScope& state, PerView& pv, ViewGpu& view, const PassTarget& target, GLuint depthTexture,
                     bool runLate, BucketMask mask, GpuScope& scope, const std::string& scopeName, uint64_t& draws,
                     FrameStats& stats);
    uint32_t blendFirstSlot() const;
    // finish: the last submission of this view's CPU commands in the frame (releases their ring slice).
    void submitCpu(gl::StateScope& state, PerView& pv, BucketMask mask, uint64_t& draws, bool finish) const;
    // Forward+ (scenes with point/spot lights): depth of the opaque and masked buckets into the view's own depth
    // texture, then the light grid from it. The colour pass then reads the tiles.
    void lightPrepass(PerView& pv, ViewGpu& view, const PassTarget& target, BucketMask mask, FrameStats& stats);
    // Shadows (scenes with a casting light): plan for the view, then each shadow view's GPU cull (CPU build for
    // the CPU sources) and depth multi-draw per caster bucket into its atlas tile.
    void shadowPasses(PerView& pv, ViewGpu& view, const World& world, FrameStats& stats);

    CommandSource source_;
    bool expand_ = false;
    IndexExpander expander_;
    gl::VertexArray expandVao_; // the expand renderer's draws: the view's expanded indices as element buffer
    RenderOptions options_;
    DrawPath path_ = DrawPath::Mdi;
    // The frame's loops over every object (the full upload, the casters' bounds), sized by platform::uploadThreads
    // at init; declared before what borrows it.
    std::unique_ptr<platform::TaskPool> framePool_;
    GpuScene scene_;
    GpuCuller culler_;
    gl::Program program_;
    gl::Program depthProgram_; // the depth pre-pass and shadow depth passes; only with point/spot lights or shadows
    bool lightsTiled_ = false;
    bool shadows_ = false;
    bool occlusion_ = false; // --cull occlusion (GPU source only)
    ShadowAtlas atlas_;
    ShadowSettings shadowSettings_;
    CasterBounds casterBounds_; // kept by updateScene
    gl::VertexArray vao_;
    gl::Buffer objectIds_; // baseinstance rung: 0..N-1
    uint64_t poolGeneration_ = 0;
    VertexFetch fetch_ = VertexFetch::Pull;
    gl::Buffer attributeUvs_; // attribute fetch: a float2 UV per pool vertex (zeros for meshes without UVs)
    // Attribute fetch: binds the pool's vertex buffer and attributeUvs_ (rebuilt from the UV streams) to the VAO;
    // again whenever the pool's buffers are replaced.
    void attachPoolAttributes();
};

} // namespace breach
