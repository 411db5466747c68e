// The GPU-driven renderer (the thesis's core): all meshes in one pool pulled by gl_VertexID, objects and
// materials in storage buffers (resources/gpu_scene.h), per-view draw commands from its command source
// (render/command_source.h: the GPU cull, the expand method, or the CPU comparison variants) and one multi-draw
// per pipeline bucket. The CPU's per-frame work does not grow with the object count (only changed objects are
// uploaded, once per frame whatever the number of views; blended objects, if any, are ordered on the CPU per view:
// see draw order below).
//
// A view's frame is a list of passes (viewPasses), built from what the scene and options ask for and run in
// order, each timing itself:
//   shadows     (a light casts)         the shadow views' culls and depth draws into the atlas
//   depth       (point/spot lights)     the view's depth pre-pass (with occlusion: early set, pyramid, late cull,
//                                        late set)
//   lights      (point/spot lights)     the Forward+ light grid from that depth
//   draw        always                  the colour pass (with occlusion and no pre-pass: early set, pyramid, late
//                                        cull, late set)
// Draw order: buckets as the direct renderer (opaque, double-sided, masked, blended); inside a bucket object order,
// which the stable compaction preserves. Blended objects are sorted back to front on the CPU for each view and
// that view's slot order uploaded (O(blended) CPU work, none when the scene has no blending).
#pragma once

#include "breach/gl/handles.h"
#include "breach/gl/loader.h"
#include "breach/profile/cpu_timer.h"
#include "breach/render/command_source.h"
#include "breach/render/gpu_cull_source.h"
#include "breach/render/occlusion.h"
#include "breach/render/renderer.h"
#include "breach/render/shadow_rig.h"
#include "breach/resources/gpu_scene.h"

namespace breach {

class IndirectRenderer final : public Renderer {
public:
    // expand: the thesis's draw method (GPU source only): the cull's commands expanded into one index stream per
    // bucket, one glDrawElementsIndirect each (render/expand_source.h).
    explicit IndirectRenderer(SourceKind kind = SourceKind::Gpu, bool expand = false)
        : source_(makeCommandSource(kind, expand)) {}
    const char* name() const override { return source_->name(); }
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

    // The rung Auto picks on this driver for commands from `kind` (from measurements in bench/RESULTS.md).
    static DrawPath defaultPath(const gl::ContextInfo& info, SourceKind kind = SourceKind::Gpu);
    // The vertex fetch Auto picks on this driver (idem).
    static VertexFetch defaultFetch(const gl::ContextInfo& info);

private:
    struct PerView; // this renderer's state in a ViewGpu
    PerView& perView(ViewGpu& view);
    // The passes of a view's draw, in order (see the header comment): what this scene and these options ask for,
    // decided at init (passes_). A coming pass (skinning, environment prefilter, MSAA resolve, tone map) is one
    // more entry and one more case of runPass.
    enum class Pass { Shadows, Depth, Lights, Draw };
    std::vector<Pass> viewPasses() const;
    std::vector<Pass> passes_;
    void runPass(Pass pass, PerView& pv, ViewGpu& view, const World& world, const PassTarget& target,
                 BucketMask mask, FrameStats& stats);
    SubmitContext submitContext(gl::StateScope& state) const { return {state, vao_.get(), path_}; }
    bool initSource(const World& world, const RenderOptions& options, const gl::ContextInfo& info, std::string& why);
    bool buildPrograms(std::string& why);
    void buildVertexArray(const World& world);
    // The colour pass's state: target bound (and cleared as it says), raster state, scene and view bindings,
    // the colour program and what it reads (light grid, shadows), the vertex array.
    void beginColorPass(gl::StateScope& state, PerView& pv, ViewGpu& view, const PassTarget& target);
    void colorPass(PerView& pv, ViewGpu& view, const PassTarget& target, BucketMask mask, FrameStats& stats);
    // --cull occlusion: the view's occlusion state and late outputs made ready for this cull (package time).
    void prepareOcclusion(PerView& pv, const CullRequest& r, bool hasBlend);
    // --cull occlusion: the early phase of the view's cull (last frame's visible solids).
    void occlusionEarly(PerView& pv, const CullRequest& r, FrameStats& stats);
    // --cull occlusion: the view's pyramid (from depthTexture, the Forward+ pre-pass's depth of the viewport's
    // size, or else from target's depth), then the late cull phase. Once per cull: a frozen view reuses both.
    void occlusionLate(PerView& pv, ViewGpu& view, const PassTarget& target, GLuint depthTexture, FrameStats& stats);
    // Inside a pass that just drew the early set: the late phase (runLate: the view was culled this frame) and its
    // set, or, for a frozen view, the last cull's late set. scope (named scopeName) and the pass's CPU timer are
    // paused around the late phase, which times itself.
    void drawLateSet(gl::StateScope& state, PerView& pv, ViewGpu& view, const PassTarget& target, GLuint depthTexture,
                     bool runLate, BucketMask mask, GpuScope& scope, const std::string& scopeName, uint64_t& draws,
                     CpuTimer& passTimer, FrameStats& stats);
    uint32_t blendFirstSlot() const;
    // Forward+ (scenes with point/spot lights): depth of the opaque and masked buckets into the view's own depth
    // texture, then the light grid from it. The colour pass then reads the tiles.
    void depthPrepass(PerView& pv, ViewGpu& view, const PassTarget& target, BucketMask mask, FrameStats& stats);
    void lightGrid(PerView& pv, ViewGpu& view, BucketMask mask, FrameStats& stats);
    // Shadows (scenes with a casting light): plan for the view, then each shadow view's cull and depth multi-draw
    // per caster bucket into its atlas tile.
    void shadowPasses(PerView& pv, ViewGpu& view, const World& world, FrameStats& stats);
    CullRequest cullRequest(const World& world, ViewGpu& view, PerView& pv) const;
    void collectShadowCasters(PerView& pv, ViewGpu& view, bool wait, std::vector<LateCounters>& out);
    void collectLightGrid(PerView& pv, ViewGpu& view, bool wait, std::vector<LateCounters>& out);

    std::unique_ptr<CommandSource> source_;
    const GpuCullSource* gpuCull_ = nullptr; // source_ when it culls on the GPU (occlusion, command dumps)
    RenderOptions options_;
    DrawPath path_ = DrawPath::Mdi;
    // The frame's loops over every object (the full upload, the casters' bounds), sized by platform::uploadThreads
    // at init; declared before what borrows it.
    std::unique_ptr<platform::TaskPool> framePool_;
    GpuScene scene_;
    gl::Program program_;
    gl::Program depthProgram_; // the depth pre-pass and shadow depth passes; only with point/spot lights or shadows
    bool lightsTiled_ = false;
    bool occlusion_ = false; // --cull occlusion (GPU source only)
    ShadowRig shadows_;
    gl::VertexArray vao_;
    gl::Buffer objectIds_; // baseinstance rung: 0..N-1
    uint64_t poolGeneration_ = 0;
    VertexFetch fetch_ = VertexFetch::Pull;
    gl::Buffer attributeUvs_; // attribute fetch: a float2 UV per pool vertex (zeros for meshes without UVs)
    // Attribute fetch: binds the pool's vertex buffer and attributeUvs_ (rebuilt from the UV streams) to the VAO;
    // again whenever the pool's buffers are replaced.
    void attachPoolAttributes();
    void attachObjectAttributes();
};

} // namespace breach
