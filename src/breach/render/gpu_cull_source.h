// "indirect": the renderer proper's command source. Compute culling per view (render/gpu_cull.h) writes
// DrawElementsIndirectCommands into the view's own buffers; one multi-draw per pipeline bucket on the rung:
//   mdic         compaction + glMultiDrawElementsIndirectCount (GL 4.6 or ARB_indirect_parameters)
//   mdi          every slot a command, instanceCount 0 when culled, glMultiDrawElementsIndirect
//   baseinstance mdi without ARB_shader_draw_parameters: object id through baseInstance as an instanced attribute
// Counters come back late (collect). The occlusion phases (render/occlusion.h) cull and draw through the same
// culler and submission, on outputs of their own.
#pragma once

#include "breach/render/command_source.h"

namespace breach {

class GpuCullSource : public CommandSource {
public:
    struct View : SourceView {
        CullOutputs outputs; // the view's commands, counts and counters
    };
    const char* name() const override { return "indirect"; }
    SourceKind kind() const override { return SourceKind::Gpu; }
    DrawPath defaultPath(const gl::ContextInfo& info) const override;
    bool create(const GpuScene& scene, DrawPath path, bool occlusion, std::string& why) override;
    void addDefines(Defines& defines) const override;
    std::unique_ptr<SourceView> makeView() const override { return std::make_unique<View>(); }
    void prepareView(SourceView& sv, const GpuScene& scene, const CullRequest& r, bool hasBlend) const override;
    void cullView(SourceView& sv, const GpuScene& scene, const CullRequest& r, FrameStats& stats) const override;
    void beginShadowCulls(const GpuScene& scene) const override { scene.bindForCull(); }
    void cullShadowView(SourceView& sv, const GpuScene& scene, const CullRequest& r, uint64_t& visible,
                        uint64_t& triangles) const override;
    bool countsOnCpu() const override { return false; }
    bool hasCommands(const SourceView& sv) const override { return bool(outputs(sv).commandBuffer()); }
    void submit(const SubmitContext& ctx, const GpuScene& scene, SourceView& sv, BucketMask mask, uint64_t& draws,
                bool finish) const override;
    std::vector<CullCounters> collect(SourceView& sv, bool wait) const override;

    // For the occlusion phases and the tests' command dumps.
    static CullOutputs& outputs(SourceView& sv) { return static_cast<View&>(sv).outputs; }
    static const CullOutputs& outputs(const SourceView& sv) { return static_cast<const View&>(sv).outputs; }
    const GpuCuller& culler() const { return culler_; }
    // One multi-draw per bucket of mask over cull's commands, on the rung ctx names.
    void submitOutputs(const SubmitContext& ctx, const GpuScene& scene, const CullOutputs& cull, BucketMask mask,
                       uint64_t& draws) const;

    // out sized for scene; with hasBlend its own slot list, the blended bucket in the view's order (also the
    // occlusion phase's late outputs).
    static void prepareOutputs(CullOutputs& out, const GpuScene& scene, const CullRequest& r, bool hasBlend);

protected:
    GpuCuller culler_;
};

} // namespace breach
