// Forward+ light grid of one view: a compute pass (glsl/light_cull.comp) that splits the view into
// kLightTileSize x kLightTileSize pixel tiles, bounds each tile in depth from the view's depth pre-pass and lists,
// per tile, the point and spot lights whose sphere can reach a surface in it. The lists (ascending light index,
// the same on every run) live in the view's own buffers; draw shaders read them through glsl/light_grid.glsl.
// What did not fit (the per-tile limit, the global index budget) is counted and read back late through a fence,
// like the cull counters, never silently.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/view.h"
#include "shared/gpu_records.h"

#include <deque>
#include <string>
#include <vector>

namespace breach {

struct LightGridCounters {
    uint64_t frame = 0;
    gpu::LightGridStats stats{};
    uint32_t requested = 0; // index entries the tiles asked for after the per-tile limit (> budget: some dropped)
};

class LightGrid {
public:
    // Index-list budget: tiles * this many entries (see docs/ARCHITECTURE.md, "Forward+ light grid": 2.1 MB of
    // indices at 1920x1080, 8.3 MB at 3840x2160). The index list grows past it to what a finished frame asked for
    // (requested * 5/4, at most tiles * kMaxLightsPerTile, the most any frame can need) when grow is on.
    static constexpr uint32_t kDefaultAverageLightsPerTile = 64;

    LightGrid() = default;
    LightGrid(const LightGrid&) = delete;
    LightGrid& operator=(const LightGrid&) = delete;
    ~LightGrid();

    // Builds the compute program (light_cull.comp); false + why on failure.
    bool create(std::string& why);
    // averagePerTile: the budget per tile (>= 1); grow: let the index list follow what finished frames needed.
    // Takes effect at the next resize.
    void setBudget(uint32_t averagePerTile, bool grow);

    // The view's size in pixels: tiles = ceil(size / kLightTileSize) across and down; sizes the tile records
    // (uvec2 per tile: offset into the index list, count) and the index list (tiles * average per tile). Counters
    // still in flight are dropped (they belong to the old size).
    void resize(uint32_t width, uint32_t height);

    // One dispatch, a workgroup per tile. Reads depthTexture (GL_DEPTH_COMPONENT32F, the view's pixels from
    // depthOrigin on; reversed-Z: 1 at the near plane, 0 = background; through the pass's own sampler at
    // kLightDepthUnit, so the texture's compare mode does not matter) and the first lightCount LightRecords at
    // kLightBinding; the view's UBO (ViewData of `view`, whose viewProj, eyeFromAnchor and viewport size the shader
    // reads) must be bound at kViewBinding, as for culling. nearToFar: a tile reaches from the camera near plane
    // to its farthest depth (background included, so to infinity where a pixel shows background), for surfaces
    // that are not in the depth (blended objects); otherwise from its nearest to its farthest surface depth, and a
    // tile without geometry gets no lights. Resizes first when view's size differs from the last resize. frame
    // keys the late counters. The program binding is restored (gl::StateScope); buffer bindings and the depth unit
    // are the library's and stay bound.
    void build(GLuint depthTexture, uint32_t lightCount, bool nearToFar, const View& view, uint64_t frame,
               glm::ivec2 depthOrigin = glm::ivec2(0));

    // Binds the tile records at kLightTileBinding and the index list at kLightIndexBinding for the draw.
    void bindForDraw() const;

    // Counters of the newest build the GPU has finished (zero before the first); wait: block until every build in
    // flight has finished, so this is the last build's.
    gpu::LightGridStats lastStats(bool wait = false);
    // Counters of every finished build since the last call, oldest first (wait: all in flight).
    std::vector<LightGridCounters> collect(bool wait);

    uint32_t tilesX() const { return tilesX_; }
    uint32_t tilesY() const { return tilesY_; }
    uint32_t tileCount() const { return tilesX_ * tilesY_; }
    uint32_t indexCapacity() const { return capacity_; }
    uint64_t tileBytes() const { return uint64_t(tileCount()) * 8; }
    uint64_t indexBytes() const { return uint64_t(capacity_) * 4; }

    // For tests: the last build's tile records and index list (waits for the GPU).
    void readBack(std::vector<glm::uvec2>& tiles, std::vector<uint32_t>& indices) const;

private:
    struct StatsBlock { // the shader's LightStats block: LightGridStats, then the allocation counter
        gpu::LightGridStats stats;
        uint32_t requested, unused[3];
    };
    static constexpr int kReadbackSlots = 4;
    struct Pending {
        uint64_t frame;
        int slot;
        gl::Fence fence;
    };
    void allocateIndices(uint32_t capacity);
    void poll(bool wait);

    gl::Program program_;
    gl::Sampler sampler_;
    gl::Buffer tiles_, indices_, stats_, readback_;
    const StatsBlock* mapped_ = nullptr;
    std::deque<Pending> pending_;
    std::vector<LightGridCounters> finished_;
    int nextReadback_ = 0;
    gpu::LightGridStats last_{};
    uint32_t width_ = 0, height_ = 0, tilesX_ = 0, tilesY_ = 0, capacity_ = 0;
    uint32_t averagePerTile_ = kDefaultAverageLightsPerTile;
    uint32_t requestedSeen_ = 0; // the most a build finished since the last growth check asked for
    bool grow_ = true;
};

} // namespace breach
