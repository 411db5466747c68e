// Shadow maps as passes: every frame, each main view plans its shadows (render/shadow_plan.h: which lights, which
// light cameras, which atlas tiles), then each shadow view is a ViewGpu of its own that the renderer culls and draws
// depth-only into its tile of the renderer's one depth atlas, before the main view's colour pass reads them. The
// GPU-driven renderer culls each shadow view with the compute cull and draws it with one multi-draw per bucket, so
// the CPU cost of the shadow passes is per shadow view, not per object; the direct renderer culls on the CPU and
// draws per object (its reference image). Both shade through the same lookups (glsl/shadow.glsl).
//
// The views of one frame share the atlas one after another (view A's shadows, A's colour pass, then B's): GL orders
// the passes, and each view's plan is fitted to its own camera (two views == each alone).
#pragma once

#include "breach/gl/handles.h"
#include "breach/gl/loader.h"
#include "breach/platform/task_pool.h"
#include "breach/profile/frame_stats.h"
#include "breach/render/pass_target.h"
#include "breach/render/shadow_plan.h"
#include "breach/render/view_gpu.h"
#include "breach/scene/world.h"
#include "shared/gpu_records.h"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace breach {

// Depth bias of the shadow depth passes (glPolygonOffset; negative: reversed Z, away from the light is smaller) and
// the shading's normal offset, in texels of the tile at the receiver: what keeps lit surfaces free of acne.
constexpr float kShadowSlopeBias = -2.0f;
constexpr float kShadowConstantBias = -2.0f;

// The scene has a light whose shadow the shading would use: its first directional light (the sun the shading
// uses), or a point or spot light, with Light::castShadows.
bool sceneCastsShadows(const Scene& scene);

// The atlas side for a context: 4096 texels (64 MiB of 32-bit depth), 2048 on a software rasteriser (llvmpipe,
// softpipe: a quarter of the fill work), never more than GL_MAX_TEXTURE_SIZE.
uint32_t defaultShadowAtlasSize(const gl::ContextInfo& info);

// The layout of the ShadowBlock SSBO (glsl/shadow.glsl), GL-free so that tests can check it against the plan.
struct ShadowBlockHeader {
    uint32_t sunFirst = gpu::kNoShadow; // the sun's first cascade view, or kNoShadow
    uint32_t sunCount = 0;              // its cascades
    uint32_t atlasSize = 0;
    uint32_t viewCount = 0;
};
// header (16 B), kMaxShadowViews ShadowRecords, then one uint per Scene::lights entry: first view | views << 16, or
// kNoShadow. anchor: the frame's (the records' positions are relative to it).
std::vector<uint8_t> makeShadowBlock(const ShadowPlan& plan, const Scene& scene, const glm::dvec3& anchor);
gpu::ShadowRecord makeShadowRecord(const ShadowView& sv, uint32_t atlasSize, const glm::dvec3& anchor);
constexpr size_t kShadowBlockLightsOffset = 16 + sizeof(gpu::ShadowRecord) * gpu::kMaxShadowViews;

// The renderer's depth atlas: a square DEPTH_COMPONENT32F texture and its framebuffer, a comparison sampler for
// the shading (bilinear PCF), and the debug view that shows it.
class ShadowAtlas {
public:
    // size: rounded down to a power of two; false + why past GL_MAX_TEXTURE_SIZE.
    bool create(uint32_t size, std::string& why);
    explicit operator bool() const { return bool(depth_); }
    uint32_t size() const { return size_; }
    // The target of one tile: the atlas framebuffer, the tile as viewport, depth cleared inside it.
    PassTarget tileTarget(const AtlasRect& rect) const;
    // Binds the atlas with its comparison sampler to kShadowAtlasUnit.
    void bindForShading() const;
    void unbind() const; // the comparison sampler off kShadowAtlasUnit (a caller's texture there samples as usual)
    // The shadow-atlas debug view: the atlas, fitted square into target's viewport, depth as grey (black: nothing
    // drawn), and the outline of every tile of the view's plan (block: that view's ShadowBlock) in its light's
    // colour by kind (spot yellow, cube face cyan, cascade magenta).
    void drawDebug(const PassTarget& target, GLuint block) const;

private:
    uint32_t size_ = 0;
    gl::Texture depth_;
    gl::Framebuffer fbo_;
    gl::Sampler compare_;
    gl::Program debug_;
    gl::VertexArray emptyVao_;
};

// World bounds of the drawable objects where they are now, at the cost of the objects that changed: each moved
// object's box grows them (they never shrink while the renderer lives: conservative for the cascades' fit and
// their pull-back toward the light); every object changed: recomputed. origin(): the first bounds' minimum corner,
// fixed for the renderer's life (ShadowSettings::snapOrigin).
class CasterBounds {
public:
    // pool: the renderer's frame pool (it outlives these bounds), or null: one thread.
    explicit CasterBounds(platform::TaskPool* pool = nullptr) : pool_(pool) {}
    // Every object (a renderer's init, or a frame in which every object changed), split over the pool; the same
    // bounds on any number of threads (min and max do not depend on the order).
    void reset(const World& world);
    void update(const World& world);
    const glm::dvec3& min() const { return min_; }
    const glm::dvec3& max() const { return max_; }
    const glm::dvec3& origin() const { return origin_; }

private:
    static constexpr uint32_t kNoBox = ~0u;
    void prepare(const World& world); // the per-object and per-mesh tables below, once per scene
    void settleOrigin(); // origin_ := the first non-empty bounds' minimum
    // Grows [lo, hi] (empty while lo.x > hi.x) by the objects [begin, end).
    void grow(const World& world, size_t begin, size_t end, glm::dvec3& lo, glm::dvec3& hi) const;
    glm::dvec3 min_{1.0}, max_{0.0}; // empty
    glm::dvec3 origin_{0.0};
    bool originSet_ = false;
    // Per object its mesh (kNoBox: no positions, nothing to bound); per mesh its local box as centre and half
    // extent. A box's world bounds are then the transformed centre +- |linear| * half: two matrix-vector products
    // on the World's transform, without reading the scene's Object records every frame.
    const Scene* scene_ = nullptr;
    std::vector<uint32_t> mesh_;
    std::vector<glm::dvec3> centre_, half_;
    platform::TaskPool* pool_ = nullptr;
};

// What a view's shadow pass reports: the plan's counts, the pass name "shadows.<view> (N views)", its draws and CPU
// ms; casters when the renderer counted them on the CPU (hasCasters), else they come late (LateCounters).
void recordShadowPass(const ShadowPlan& plan, const ViewGpu& view, uint64_t draws, bool hasCasters, uint64_t casters,
                      uint64_t casterTriangles, double cpuMs, FrameStats& stats);

// Counters of the casters the shadow views' culls kept, summed over a frame's shadow views (late on the GPU).
struct ShadowCasterCounts {
    uint64_t frame = 0;
    uint64_t visible = 0, triangles = 0;
    uint32_t views = 0;       // shadow views whose counts are in (complete when == the frame's view count)
    uint32_t expected = 0;
};

// One main view's shadows: this frame's plan, a ViewGpu per shadow view (named "<main>.shadow<k>") and the
// ShadowBlock its colour pass reads.
class ViewShadows {
public:
    // Plans for mainView and writes the block (only the bytes that changed since the last frame are uploaded).
    const ShadowPlan& update(const Scene& scene, const View& mainView, const ShadowSettings& settings,
                             const CasterBounds& bounds, const glm::dvec3& anchor, uint64_t frame,
                             const std::string& mainName);
    const ShadowPlan& plan() const { return plan_; }
    ViewGpu& view(size_t k) { return *views_[k]; }
    size_t createdViews() const { return views_.size(); } // the most shadow views any frame had (kept for reuse)
    GLuint block() const { return block_.get(); }
    void bind() const;
    // The late caster counts: the shadow views add theirs as they arrive; complete frames are taken out in order.
    void addCasters(uint64_t frame, uint64_t visible, uint64_t triangles);
    std::vector<ShadowCasterCounts> takeCompleteCasters(bool all);

private:
    ShadowPlan plan_;
    std::vector<std::unique_ptr<ViewGpu>> views_;
    gl::Buffer block_;
    size_t blockCapacity_ = 0;
    std::vector<uint8_t> uploaded_;
    std::map<uint64_t, ShadowCasterCounts> casters_;
};

} // namespace breach
