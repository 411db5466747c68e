// The GPU cull's command source.
#include "breach/render/gpu_cull_source.h"

#include "breach/gl/loader.h"

namespace breach {

DrawPath GpuCullSource::defaultPath(const gl::ContextInfo& info) const {
    const bool gl46 = info.major > 4 || (info.major == 4 && info.minor >= 6);
    if (!gl46 && !info.has("GL_ARB_shader_draw_parameters")) return DrawPath::BaseInstance;
    // A software rasteriser: plain MDI over every slot (the count draw waits for the compute result on the calling
    // thread). A hardware driver with the count draw: compaction + count (its draw of nothing in view is the
    // cheap one at 10^6 objects). Measured: bench/RESULTS.md, section "2026-12-22 06:45-07:12 UTC, NVIDIA H100 ...:
    // issues #12 and #13".
    if (info.software() || (!gl46 && !info.has("GL_ARB_indirect_parameters"))) return DrawPath::Mdi;
    return DrawPath::Mdic;
}

bool GpuCullSource::create(const GpuScene& scene, DrawPath path, bool occlusion, std::string& why) {
    (void)scene;
    return culler_.create(path != DrawPath::Mdic, occlusion, why);
}

void GpuCullSource::addDefines(Defines& defines) const {
    defines.push_back({"OBJECT_FROM_LIST", "0"});
    defines.push_back({"EXPANDED_INDICES", "0"});
}

void GpuCullSource::prepareOutputs(CullOutputs& out, const GpuScene& scene, const CullRequest& r, bool hasBlend) {
    out.ensure(scene, hasBlend);
    if (hasBlend) out.reorderBucket(*scene.findBucket(Bucket::Blend), r.order[size_t(Bucket::Blend)]);
}

void GpuCullSource::prepareView(SourceView& sv, const GpuScene& scene, const CullRequest& r, bool hasBlend) const {
    prepareOutputs(outputs(sv), scene, r, hasBlend);
}

void GpuCullSource::cullView(SourceView& sv, const GpuScene& scene, const CullRequest& r, FrameStats& stats) const {
    GpuScope scope(r.timer, r.view.scope(Pass::Cull).c_str());
    scene.bindForCull();
    r.view.bindUniforms();
    culler_.dispatch(scene, outputs(sv), r.cull, r.lodErrorPx, r.frame);
    stats.passes.push_back(r.view.scope(Pass::Cull));
}

void GpuCullSource::cullShadowView(SourceView& sv, const GpuScene& scene, const CullRequest& r, uint64_t& visible,
                                   uint64_t& triangles) const {
    (void)visible; // the GPU's casters arrive late (collect)
    (void)triangles;
    CullOutputs& out = outputs(sv);
    out.ensure(scene, false);
    r.view.bindUniforms();
    culler_.dispatch(scene, out, r.cull, r.lodErrorPx, r.frame);
}

void GpuCullSource::submit(const SubmitContext& ctx, const GpuScene& scene, SourceView& sv, BucketMask mask,
                           uint64_t& draws, bool finish) const {
    (void)finish;
    submitOutputs(ctx, scene, outputs(sv), mask, draws);
}

void GpuCullSource::submitOutputs(const SubmitContext& ctx, const GpuScene& scene, const CullOutputs& cull,
                                  BucketMask mask, uint64_t& draws) const {
    ctx.state.bindBuffer(GL_DRAW_INDIRECT_BUFFER, cull.commandBuffer());
    if (ctx.path == DrawPath::Mdic) ctx.state.bindBuffer(GL_PARAMETER_BUFFER_ARB, cull.drawCountBuffer());
    const auto& buckets = scene.buckets();
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CullBucket& b = buckets[k];
        if (!mask.has(b.bucket)) continue;
        beginBucket(ctx.state, b.bucket);
        const void* offset = reinterpret_cast<const void*>(uintptr_t(b.firstSlot) * sizeof(gpu::DrawCommand));
        if (ctx.path == DrawPath::Mdic)
            glMultiDrawElementsIndirectCountARB(primitiveMode(b.bucket), GL_UNSIGNED_INT, offset, GLintptr(k * 4),
                                                GLsizei(b.objectCount), sizeof(gpu::DrawCommand));
        else
            glMultiDrawElementsIndirect(primitiveMode(b.bucket), GL_UNSIGNED_INT, offset, GLsizei(b.objectCount),
                                        sizeof(gpu::DrawCommand));
        ++draws;
        endBucket(ctx.state, b.bucket);
    }
}

std::vector<CullCounters> GpuCullSource::collect(SourceView& sv, bool wait) const {
    return GpuCuller::collect(outputs(sv), wait);
}

} // namespace breach
