// "expand": the thesis's draw method. The GPU cull's compacted commands (as on the mdic rung) expanded into one
// index stream per bucket (render/index_expansion.h), drawn with one glDrawElementsIndirect each; the vertex shader
// finds the object from the expanded index. Frustum culling only, main views only (no shadow views).
#pragma once

#include "breach/render/gpu_cull_source.h"
#include "breach/render/index_expansion.h"

namespace breach {

class ExpandSource final : public GpuCullSource {
public:
    struct View : GpuCullSource::View {
        ExpandedIndices expanded; // the cull's commands as one index stream per bucket
    };
    // Draws on its own rung (render/capabilities.h): compacted commands and their count, as on the mdic rung,
    // without the count draw.
    const char* name() const override { return "expand"; }
    std::string pathName(DrawPath resolved) const override { // the thesis's draw method, whatever rung it culls for
        (void)resolved;
        return "expand";
    }
    bool create(const GpuScene& scene, DrawPath path, bool occlusion, std::string& why) override;
    void addDefines(Defines& defines) const override;
    void programsBuilt(std::initializer_list<GLuint> programs) const override;
    std::unique_ptr<SourceView> makeView() const override { return std::make_unique<View>(); }
    void cullView(SourceView& sv, const GpuScene& scene, const CullRequest& r, FrameStats& stats) const override;
    void submit(const SubmitContext& ctx, const GpuScene& scene, SourceView& sv, BucketMask mask, uint64_t& draws,
                bool finish) const override;

private:
    IndexExpander expander_;
    gl::VertexArray vao_; // the view's expanded indices as element buffer
};

} // namespace breach
