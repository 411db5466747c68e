// The GPU-driven renderer (the thesis's core): all meshes in one pool pulled by gl_VertexID, objects and
// materials in storage buffers (resources/gpu_scene.h), per-view draw commands from its command source
// (render/command_source.h: the GPU cull, the expand method, or the CPU comparison variants) and one multi-draw
// per pipeline bucket. The CPU's per-frame work does not grow with the object count (only changed objects are
// uploaded, once per frame whatever the number of views; blended objects, if any, are ordered on the CPU per view:
// see draw order below).
//
// A view's frame is a list of passes (render/pass.h), built each frame by viewPasses from what the scene, the
// options and the view ask for, and run in order; each times itself under its own scope:
//   shadows                  a light casts: the shadow views' culls and depth draws into the atlas
//   depth [hiz cull-late] [depth-late] lights
//                            point/spot lights (Forward+): the solids' depth pre-pass; with occlusion the pyramid
//                            is built from it, the late phase culled against it and the late set added to it; then
//                            the light grid from that depth
//   draw                     the solid buckets (with occlusion: the early set)
//   [hiz cull-late]          occlusion without Forward+: pyramid from the colour target's depth, then the late phase
//   [draw-late]              occlusion: the late set's solids
//   [blend]                  the scene has blended objects: back to front, over the solids
//   [overlay]                the shadow-atlas debug view or the view's debug lines
// Consecutive passes into one target (the pre-pass depth, the colour target) share its GL state scope: the pass
// list costs no state calls the frame did not need. A frozen view (drawn, not culled, this frame) skips hiz and
// cull-late and draws its last cull's late set.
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
#include "breach/render/overlay_pass.h"
#include "breach/render/pass.h"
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
    struct PassRun; // one view's draw in progress: what its passes share (render/indirect_view.h)
    std::vector<Pass> viewPasses(const PerView& pv, const ViewGpu& view, BucketMask mask) const;
    void runPass(Pass pass, PassRun& run);
    SubmitContext submitContext(gl::StateScope& state) const { return {state, vao_.get(), path_}; }
    bool initSource(const World& world, const RenderOptions& options, const gl::ContextInfo& info, std::string& why);
    bool buildPrograms(std::string& why);
    void buildVertexArray(const World& world);
    // The state of consecutive passes into one target, opened by the first of them: the Forward+ pre-pass depth
    // (depth program) or the colour target (bound and cleared as it says, the colour program and what it reads:
    // light grid, shadows). closeTarget puts the caller's state back.
    gl::StateScope& openDepth(PassRun& run);
    gl::StateScope& openColor(PassRun& run);
    void closeTarget(PassRun& run);
    // Before a draw: the scene's and view's bindings again where a compute pass (the late cull) took them.
    void rebindForDraw(PassRun& run);
    // --cull occlusion: the view's occlusion state and late outputs made ready for this cull (package time).
    void prepareOcclusion(PerView& pv, const CullRequest& r, bool hasBlend);
    // --cull occlusion: the early phase of the view's cull (last frame's visible solids).
    void occlusionEarly(PerView& pv, const CullRequest& r, FrameStats& stats);
    uint32_t blendFirstSlot() const;
    // The passes (render/indirect_passes.cpp, indirect_occlusion_passes.cpp).
    void depthPass(PassRun& run, Pass pass);  // Depth, LateDepth
    void hizPass(PassRun& run);               // from the pre-pass depth, else from the colour target's
    void lateCullPass(PassRun& run);
    void lightGridPass(PassRun& run);
    void colorPass(PassRun& run, Pass pass);  // Draw, LateDraw, Blended
    void overlayPass(PassRun& run);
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
    OverlayPass overlay_;
    gl::VertexArray vao_;
    gl::Buffer objectIds_; // baseinstance rung: 0..N-1
    uint64_t poolGeneration_ = 0;
    VertexFetch fetch_ = VertexFetch::Pull;
    gl::Buffer attributeUvs_; // attribute fetch: a float2 UV per pool vertex (zeros for meshes without UVs)
    gl::Buffer attributeUvs1_;   // attribute fetch: a float2 TEXCOORD_1 per pool vertex (zeros without)
    gl::Buffer attributeColors_; // attribute fetch: a float4 COLOR_0 per pool vertex (ones without)
    // Attribute fetch: binds the pool's vertex buffer and attributeUvs_ (rebuilt from the UV streams) to the VAO,
    // with TEXCOORD_1 and COLOR_0 where the layout has them; again whenever the pool's buffers are replaced.
    void attachPoolAttributes(const Scene& scene);
    void attachUvAttribute(gl::Buffer& buffer, int location, GLuint binding, bool set1);
    void attachColorAttribute(const Scene& scene);
    void attachObjectAttributes();
};

} // namespace breach
