// What every renderer offers, as passes the caller sequences each frame:
//   init(world)              once: upload what the scene needs (meshes, materials, textures)
//   updateScene(world, frame) once per frame, before any view: what every view shares (changed object records)
//   cull(view)               per view: which objects this view draws, into the view's own outputs
//   draw(view, target)       per view: draws them into the caller's target (which buckets: a mask)
// render/frame_loop.h runs this sequence for the CLI, the benchmark, the tests and the viewer. No pass leaves GL
// state behind (gl/state_scope.h).
#pragma once

#include "breach/platform/task_pool.h"
#include "breach/profile/frame_report.h"
#include "breach/profile/frame_stats.h"
#include "breach/render/pass_target.h"
#include "breach/render/renderer_types.h"
#include "breach/render/view_gpu.h"
#include "breach/scene/buckets.h"
#include "breach/scene/world.h"

#include <cstdint>
#include <string>
#include <vector>

namespace breach {

class GpuTimer;

// What the caller decided for this frame.
struct FrameContext {
    uint64_t frame = 0;        // the caller's frame number: GPU times and late counters are keyed by it
    glm::dvec3 anchor{0.0};    // object-translation origin for the frame (the main view's, render/frame_loop.h)
    GpuTimer* timer = nullptr; // GPU pass scopes go here; nullptr times nothing
};

// Counters the GPU produced for an earlier frame of one view (GPU-driven renderer), read back without stalling.
struct LateCounters {
    uint64_t frame = 0;
    std::string view;
    uint64_t visible = 0, triangles = 0, overflow = 0;
    bool hasCull = true;       // false: an entry with only the light grid's counters
    bool hasLightGrid = false; // lights: the view's Forward+ light grid counters of that frame
    LightGridCounts lights;
    bool hasShadowCasters = false; // the casters the view's shadow views kept that frame, summed
    uint64_t shadowCasters = 0, shadowCasterTriangles = 0;
    uint64_t occluded = 0; // --cull occlusion: objects in the frustum found hidden (not drawn)
};

class Renderer {
public:
    virtual ~Renderer() = default;
    virtual const char* name() const = 0;
    // Uploads everything the scene needs; false + why on failure.
    virtual bool init(const World& world, const RenderOptions& options, std::string& why) = 0;
    // Once per frame, before any view's passes. Adds its CPU time to stats.times.upload.
    virtual void updateScene(const World& world, const FrameContext& frame, FrameStats& stats) = 0;
    // Culls view for the frame of the last updateScene. Adds to stats.times (package, cull); CPU-culling
    // renderers set stats.counters.visible/triangles here, the GPU-driven one reports them late.
    virtual void cull(const World& world, ViewGpu& view, FrameStats& stats) = 0;
    // Draws what the last cull of view kept, restricted to buckets, into target. Adds to stats.times.submit and
    // stats.counters.drawCalls.
    virtual void draw(const World& world, ViewGpu& view, const PassTarget& target, BucketMask buckets,
                      FrameStats& stats) = 0;
    // Counters of earlier frames of view that the GPU has finished (wait: all in flight).
    virtual std::vector<LateCounters> collectLateCounters(ViewGpu& view, bool wait) {
        (void)view;
        (void)wait;
        return {};
    }
    // The draw path in use after init (resolved from Auto), for reports.
    virtual std::string pathName() const { return "direct"; }
    // How the vertex shader reads vertices and objects: "pull" or "attributes" (GPU-driven renderers), "per-mesh"
    // (the direct renderer: a VAO per mesh, the object in uniforms).
    virtual std::string vertexFetchName() const { return "per-mesh"; }
    // How init stored the scene's meshes in a GPU mesh pool: as the words a package carried for the pool's format
    // (Mesh::poolVertices) or encoded from the floats. Zero for a renderer without a pool (direct keeps floats).
    struct PoolUploads {
        uint64_t stored = 0, converted = 0;
    };
    virtual PoolUploads poolUploads() const { return {}; }
    // The pool that splits the frame's loops over every object (the upload, the casters' bounds); nullptr where
    // the renderer has none. For reports (its threads, how often its workers' linger caught a loop).
    virtual const platform::TaskPool* framePool() const { return nullptr; }
    const FrameContext& frame() const { return frame_; }

protected:
    FrameContext frame_;
};

} // namespace breach
