// Where the GPU-driven renderer's draw commands come from (render/indirect_renderer.h holds one, chosen by
// render/make_renderer.cpp): the thing the renderer names differ in, behind one small interface.
//   gpu_cull_source.h      "indirect": compute culling writes the view's commands on the GPU (rungs mdic, mdi,
//                          baseinstance; the occlusion phases)
//   expand_source.h        "expand": the same cull, its commands expanded into one index stream per bucket
//   cpu_commands_source.h  "mdi-cpu" (CPU cull, commands in a ring, one multi-draw per bucket) and "instanced"
//                          (CPU cull, one instanced draw per bucket and mesh)
// Everything else of a frame (the scene, programs, passes, shadows, lights) is the renderer's and the same for all.
#pragma once

#include "breach/gl/loader.h"
#include "breach/gl/state_scope.h"
#include "breach/profile/frame_stats.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/bucket_state.h"
#include "breach/render/gpu_cull.h"
#include "breach/render/renderer_types.h"
#include "breach/render/view_gpu.h"
#include "breach/resources/gpu_scene.h"
#include "breach/scene/buckets.h"
#include "breach/scene/world.h"

#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace breach {

// The sources the renderer names pick (render/make_renderer.cpp).
enum class SourceKind { Gpu, CpuMdi, CpuInstanced };

// A source's state in one view (commands, counts, readbacks); made by the source, kept in the renderer's view state.
struct SourceView {
    virtual ~SourceView() = default;
};

// What one cull of one view needs.
struct CullRequest {
    const World& world;
    ViewGpu& view;
    // The view's slot order per bucket (blended ones back to front from its eye).
    const std::array<std::vector<uint32_t>, kBucketCount>& order;
    bool cull = true;         // false: every object is kept (--cull none)
    float lodErrorPx = 0.0f;
    uint64_t frame = 0;
    GpuTimer* timer = nullptr;
};

// What a submission draws with: the pool's vertex array (bound by the caller; a source that binds another puts
// it back) and the multi-draw rung.
struct SubmitContext {
    gl::StateScope& state;
    GLuint vao = 0;
    DrawPath path = DrawPath::Mdi;
};

class CommandSource {
public:
    using Defines = std::vector<std::pair<std::string, std::string>>;
    virtual ~CommandSource() = default;
    // The renderer name ("indirect", "expand", "mdi-cpu", "instanced").
    virtual const char* name() const = 0;
    virtual SourceKind kind() const = 0;
    // The multi-draw rung Auto picks on this driver (from measurements: bench/RESULTS.md).
    virtual DrawPath defaultPath(const gl::ContextInfo& info) const = 0;
    // The rung the source draws on for the asked one (Auto: defaultPath). A renderer with one way of drawing
    // (expand, instanced) always says its own, the capability table's (RendererCaps::rung, render/capabilities.h).
    DrawPath resolvePath(DrawPath asked, const gl::ContextInfo& info) const;
    // How the report names the way it draws on the resolved rung: the rung's name, or a draw method of its own.
    virtual std::string pathName(DrawPath resolved) const { return drawPathName(resolved); }
    // Programs and buffers for scene (after its upload); path: the rung resolved from the options.
    virtual bool create(const GpuScene& scene, DrawPath path, bool occlusion, std::string& why) = 0;
    // The vertex shader's defines for where the object and its vertices come from.
    virtual void addDefines(Defines& defines) const = 0;
    // After the renderer built its programs (a source that sets their uniforms once).
    virtual void programsBuilt(std::initializer_list<GLuint> programs) const { (void)programs; }
    virtual std::unique_ptr<SourceView> makeView() const = 0;

    // Before a main view's cull, in its CPU "package" time: sizes the view's outputs for scene (hasBlend: the
    // view orders the blended bucket itself, r.order).
    virtual void prepareView(SourceView& sv, const GpuScene& scene, const CullRequest& r, bool hasBlend) const {
        (void)sv;
        (void)scene;
        (void)r;
        (void)hasBlend;
    }
    // A main view's cull: writes its commands. A source that culls on the CPU sets stats' visible, triangles and
    // cullCounted.
    virtual void cullView(SourceView& sv, const GpuScene& scene, const CullRequest& r, FrameStats& stats) const = 0;
    // Before a run of shadow views' cullShadowView calls (the scene's cull bindings once).
    virtual void beginShadowCulls(const GpuScene& scene) const { (void)scene; }
    // A shadow view's cull (its uniforms are current). CPU sources add the casters they kept to visible/triangles.
    virtual void cullShadowView(SourceView& sv, const GpuScene& scene, const CullRequest& r, uint64_t& visible,
                                uint64_t& triangles) const = 0;
    // Whether the view's counters (and shadow casters) are counted on the CPU in the frame (else: late, collect).
    virtual bool countsOnCpu() const = 0;
    // The view has commands to draw (it was culled at least once).
    virtual bool hasCommands(const SourceView& sv) const = 0;
    // Draws the view's commands for the buckets of mask; finish: the last submission of them this frame.
    virtual void submit(const SubmitContext& ctx, const GpuScene& scene, SourceView& sv, BucketMask mask,
                        uint64_t& draws, bool finish) const = 0;
    // The GPU cull's counters of earlier frames of this view (none for CPU sources: they count in the frame).
    virtual std::vector<CullCounters> collect(SourceView& sv, bool wait) const {
        (void)sv;
        (void)wait;
        return {};
    }
};

// The source of a renderer name's kind; expand: the GPU cull's commands expanded (Gpu only).
std::unique_ptr<CommandSource> makeCommandSource(SourceKind kind, bool expand);


} // namespace breach
