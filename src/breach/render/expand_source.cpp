// The expand renderer's command source.
#include "breach/render/expand_source.h"

#include "breach/gl/loader.h"
#include "shared/constants.h"

namespace breach {

bool ExpandSource::create(const GpuScene& scene, DrawPath path, bool occlusion, std::string& why) {
    // path is expand's own rung (resolvePath: mdic): the cull compacts so the expansion finds each bucket's commands
    // and their count.
    if (!GpuCullSource::create(scene, path, occlusion, why) || !expander_.create(scene, why)) return false;
    vao_ = gl::createVertexArray();
    return true;
}

void ExpandSource::addDefines(Defines& defines) const {
    defines.push_back({"OBJECT_FROM_LIST", "0"});
    defines.push_back({"EXPANDED_INDICES", "1"});
}

void ExpandSource::programsBuilt(std::initializer_list<GLuint> programs) const {
    for (GLuint p : programs)
        if (p) glProgramUniform1ui(p, gpu::kLocExpandLocalBits, expander_.localBits());
}

void ExpandSource::cullView(SourceView& sv, const GpuScene& scene, const CullRequest& r, FrameStats& stats) const {
    GpuScope scope(r.timer, r.view.scope(Pass::Cull).c_str());
    scene.bindForCull();
    r.view.bindUniforms();
    View& v = static_cast<View&>(sv);
    culler_.dispatch(scene, v.outputs, r.cull, r.lodErrorPx, r.frame);
    expander_.dispatch(scene, v.outputs, v.expanded);
    stats.passes.push_back(r.view.scope(Pass::Cull));
}

void ExpandSource::submit(const SubmitContext& ctx, const GpuScene& scene, SourceView& sv, BucketMask mask,
                          uint64_t& draws, bool finish) const {
    (void)finish;
    const View& v = static_cast<const View&>(sv);
    // One indexed draw per bucket over its expanded indices; the vertex shader reads the cull's commands.
    ctx.state.bindVertexArray(vao_.get());
    glVertexArrayElementBuffer(vao_.get(), v.expanded.indexBuffer());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCommandBinding, v.outputs.commandBuffer());
    ctx.state.bindBuffer(GL_DRAW_INDIRECT_BUFFER, v.expanded.drawBuffer());
    const auto& buckets = scene.buckets();
    for (size_t k = 0; k < buckets.size(); ++k) {
        if (!mask.has(buckets[k].bucket)) continue;
        beginBucket(ctx.state, buckets[k].bucket);
        glDrawElementsIndirect(primitiveMode(buckets[k].bucket), GL_UNSIGNED_INT,
                               reinterpret_cast<const void*>(uintptr_t(k) * sizeof(gpu::DrawCommand)));
        ++draws;
        endBucket(ctx.state, buckets[k].bucket);
    }
    ctx.state.bindVertexArray(ctx.vao);
}

} // namespace breach
