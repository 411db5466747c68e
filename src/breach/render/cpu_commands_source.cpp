// What the CPU sources share: the CPU cull into the view's ring, and the per-bucket submission loop.
#include "breach/render/cpu_commands_source.h"

#include "breach/gl/loader.h"

namespace breach {

DrawPath CpuCommandsSource::defaultPath(const gl::ContextInfo& info) const {
    const bool gl46 = info.major > 4 || (info.major == 4 && info.minor >= 6);
    // The commands are written on the CPU, which knows their count: mdi is the top rung.
    return !gl46 && !info.has("GL_ARB_shader_draw_parameters") ? DrawPath::BaseInstance : DrawPath::Mdi;
}

bool CpuCommandsSource::create(const GpuScene& scene, DrawPath path, bool occlusion, std::string& why) {
    (void)scene;
    (void)path;
    (void)occlusion;
    (void)why;
    return true;
}

void CpuCommandsSource::cullView(SourceView& sv, const GpuScene& scene, const CullRequest& r,
                                 FrameStats& stats) const {
    static_cast<View&>(sv).commands.build(r.world, r.view.view(), scene, r.order, instanced(), r.cull,
                                          stats.counters.visible, stats.counters.triangles);
    stats.counters.cullCounted = true;
    stats.passes.push_back(r.view.scope(Pass::Cull) + " (cpu)"); // no GPU work: no timer scope
}

void CpuCommandsSource::cullShadowView(SourceView& sv, const GpuScene& scene, const CullRequest& r,
                                       uint64_t& visible, uint64_t& triangles) const {
    uint64_t v = 0, t = 0;
    static_cast<View&>(sv).commands.build(r.world, r.view.view(), scene, r.order, instanced(), r.cull, v, t);
    visible += v; // every shadow view's casters, summed
    triangles += t;
}

void CpuCommandsSource::submit(const SubmitContext& ctx, const GpuScene& scene, SourceView& sv, BucketMask mask,
                               uint64_t& draws, bool finish) const {
    CpuCommands& c = static_cast<View&>(sv).commands;
    bindCommands(ctx, c);
    const auto& buckets = scene.buckets();
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CpuCommands::BucketDraws& d = c.bucket(k);
        if (!mask.has(buckets[k].bucket) || empty(d)) continue;
        beginBucket(ctx.state, buckets[k].bucket);
        drawBucket(scene, d, primitiveMode(buckets[k].bucket), draws);
        endBucket(ctx.state, buckets[k].bucket);
    }
    if (finish) c.finish();
}

} // namespace breach
