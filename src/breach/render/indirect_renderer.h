// The GPU-driven renderer (the thesis's core): all meshes in one pool pulled by gl_VertexID, objects and
// materials in storage buffers, compute culling that writes DrawElementsIndirectCommands, and one multi-draw
// per pipeline bucket. The CPU's per-frame work does not grow with the object count (only changed objects are
// uploaded; blended objects, if any, are ordered on the CPU: see draw order below).
//
// Capability ladder (DESIGN.md), each rung selectable with --path:
//   mdic         compaction + glMultiDrawElementsIndirectCount (GL 4.6 or ARB_indirect_parameters)
//   mdi          every slot a command, instanceCount 0 when culled, glMultiDrawElementsIndirect
//   baseinstance mdi without ARB_shader_draw_parameters: object id through baseInstance as an instanced attribute
// Draw order: buckets as the direct renderer (opaque, double-sided, masked, blended); inside a bucket object order,
// which the stable compaction preserves. Blended objects are sorted back to front on the CPU each frame and their
// slot order uploaded (O(blended) CPU work, none when the scene has no blending); the GPU keeps that order.
#pragma once

#include "breach/gl/handles.h"
#include "breach/gl/loader.h"
#include "breach/render/cpu_commands.h"
#include "breach/render/frame_setup.h"
#include "breach/render/gpu_cull.h"
#include "breach/render/renderer.h"
#include "breach/resources/material_table.h"
#include "breach/resources/mesh_pool.h"
#include "breach/resources/object_buffer.h"

namespace breach {

// Where draw commands come from: the GPU (the renderer proper) or, for the benchmark's comparison, the CPU.
enum class CommandSource { Gpu, CpuMdi, CpuInstanced };

class IndirectRenderer final : public Renderer {
public:
    explicit IndirectRenderer(CommandSource source = CommandSource::Gpu) : source_(source) {}
    const char* name() const override {
        return source_ == CommandSource::Gpu ? "indirect" : source_ == CommandSource::CpuMdi ? "mdi-cpu" : "instanced";
    }
    bool init(const World& world, const RenderOptions& options, std::string& why) override;
    void render(const World& world, const View& view, FrameCounters& counters, StageTimes& times) override;
    std::vector<LateCounters> collectLateCounters(bool wait) override;
    std::string pathName() const override;

    // For tests: the command buffer and per-bucket counts of the last frame (waits for the GPU).
    struct CommandDump {
        std::vector<gpu::DrawCommand> commands; // per bucket, the commands the draw consumed
        std::vector<uint32_t> bucketDraws;      // draws per bucket (count buffer, or non-zero instances in MDI)
    };
    CommandDump dumpCommands() const;
    const MeshPool& meshPool() const { return pool_; }
    const GpuCuller& culler() const { return culler_; }

    // The object-translation origin follows the camera in steps: once the eye is this far from it, every record
    // is rewritten relative to the eye. Float positions within this distance of the anchor resolve ~1e-5 units.
    static constexpr double kRebaseDistance = 128.0;

    // The rung Auto picks on this driver (from measurements in bench/RESULTS.md).
    static DrawPath defaultPath(const gl::ContextInfo& info);

private:
    void beginBucket(Bucket b) const;
    void endBucket(Bucket b) const;
    void submitGpu();
    void submitCpu();

    CommandSource source_;
    CpuCommands cpu_;
    std::array<std::vector<uint32_t>, kBucketCount> bucketLists_;
    uint64_t cpuVisible_ = 0, cpuTriangles_ = 0;
    RenderOptions options_;
    DrawPath path_ = DrawPath::Mdi;
    MeshPool pool_;
    MaterialTable materials_;
    ObjectBuffer objects_;
    GpuCuller culler_;
    FrameUniforms frameUniforms_;
    gl::Program program_;
    gl::VertexArray vao_;
    gl::Buffer objectIds_; // baseinstance rung: 0..N-1
    uint64_t poolGeneration_ = 0;
    uint64_t frame_ = 0, draws_ = 0;
    glm::dvec3 anchor_{0.0};
    bool anchored_ = false;
    std::vector<double> blendDistances_;
};

} // namespace breach
