// The thesis's "default renderer": what a conventional GL application does. A VAO per mesh, per-object
// uniforms, textures bound per draw, one glDrawElements per visible object (CPU frustum culling).
// It is the reference image and the baseline of every speed-up, so it is correct and not slow on purpose:
// state changes are skipped when they repeat, and normal matrices are recomputed only for objects that moved.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/draw_order.h"
#include "breach/render/frame_setup.h"
#include "breach/render/renderer.h"

#include <vector>

namespace breach {

class DirectRenderer final : public Renderer {
public:
    const char* name() const override { return "direct"; }
    bool init(const World& world, const RenderOptions& options, std::string& why) override;
    void render(const World& world, const View& view, FrameCounters& counters, StageTimes& times) override;

private:
    struct GpuMesh {
        gl::VertexArray vao;
        gl::Buffer vertices, indices;
        GLsizei indexCount = 0;
        bool hasUvs = false;
    };
    RenderOptions options_;
    gl::Program program_;
    FrameUniforms frameUniforms_;
    std::vector<GpuMesh> meshes_;
    std::vector<gl::Texture> textures_;
    std::array<std::vector<uint32_t>, kBucketCount> buckets_;
    std::vector<glm::mat3> normalMatrices_;
    // Per frame, kept to avoid reallocation.
    std::vector<uint32_t> visible_;
    std::vector<double> distances_;
};

} // namespace breach
