// The CPU-side comparison sources of the GPU-driven renderer (same GpuScene, same shaders; render/cpu_commands.h
// culls on the CPU and writes this frame's commands or instance lists into a ring):
//   "mdi-cpu"    one glMultiDrawElementsIndirect per bucket over the CPU's commands (AZDO style); rungs mdi and
//                baseinstance (its count is known on the CPU: no mdic)
//   "instanced"  one instanced draw per (bucket, mesh) with the CPU's object list (a careful conventional renderer)
// They count visible objects and shadow casters in the frame (no late counters).
#pragma once

#include "breach/render/command_source.h"
#include "breach/render/cpu_commands.h"

namespace breach {

class CpuCommandsSource : public CommandSource {
public:
    struct View : SourceView {
        CpuCommands commands;
    };
    DrawPath defaultPath(const gl::ContextInfo& info) const override;
    bool create(const GpuScene& scene, DrawPath path, bool occlusion, std::string& why) override;
    std::unique_ptr<SourceView> makeView() const override { return std::make_unique<View>(); }
    void cullView(SourceView& sv, const GpuScene& scene, const CullRequest& r, FrameStats& stats) const override;
    void cullShadowView(SourceView& sv, const GpuScene& scene, const CullRequest& r, uint64_t& visible,
                        uint64_t& triangles) const override;
    bool countsOnCpu() const override { return true; }
    bool hasCommands(const SourceView& sv) const override { return static_cast<const View&>(sv).commands.built(); }
    void submit(const SubmitContext& ctx, const GpuScene& scene, SourceView& sv, BucketMask mask, uint64_t& draws,
                bool finish) const override;

protected:
    virtual bool instanced() const = 0;
    // Binds the ring's slice for this view's draws.
    virtual void bindCommands(const SubmitContext& ctx, const CpuCommands& c) const = 0;
    // The draws of bucket k (which has some), in its primitive mode.
    virtual void drawBucket(const GpuScene& scene, const CpuCommands::BucketDraws& d, GLenum mode,
                            uint64_t& draws) const = 0;
    virtual bool empty(const CpuCommands::BucketDraws& d) const = 0;
};

class CpuMdiSource final : public CpuCommandsSource {
public:
    const char* name() const override { return "mdi-cpu"; }
    SourceKind kind() const override { return SourceKind::CpuMdi; }
    void addDefines(Defines& defines) const override;

private:
    bool instanced() const override { return false; }
    void bindCommands(const SubmitContext& ctx, const CpuCommands& c) const override;
    void drawBucket(const GpuScene& scene, const CpuCommands::BucketDraws& d, GLenum mode,
                    uint64_t& draws) const override;
    bool empty(const CpuCommands::BucketDraws& d) const override { return d.commandCount == 0; }
};

class CpuInstancedSource final : public CpuCommandsSource {
public:
    // Draws on its own rung (render/capabilities.h): plain instanced draws, no count, no draw id.
    const char* name() const override { return "instanced"; }
    SourceKind kind() const override { return SourceKind::CpuInstanced; }
    void addDefines(Defines& defines) const override;

private:
    bool instanced() const override { return true; }
    void bindCommands(const SubmitContext& ctx, const CpuCommands& c) const override;
    void drawBucket(const GpuScene& scene, const CpuCommands::BucketDraws& d, GLenum mode,
                    uint64_t& draws) const override;
    bool empty(const CpuCommands::BucketDraws& d) const override { return d.draws.empty(); }
};

} // namespace breach
