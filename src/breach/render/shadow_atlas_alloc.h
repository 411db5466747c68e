// The shadow atlas's tiles, GL-free: which texels of the one square depth atlas each shadow view draws to (the GL
// texture itself is ShadowAtlas in render/shadow_pass.h).
//
// Atlas: square, power of two, split into power-of-two square tiles by a buddy (quadtree) allocator. Requests come
// in importance order (render/shadow_plan.h ranks the lights); no light's tile is larger than a more important
// light's. When the tiles do not fit, the least important light that can shrink is halved (spot/point down to
// minTile; cascades keep their size) and, when none can, the least important light is dropped; a light past the
// view budget (maxViews) is dropped with every less important one.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <vector>

namespace breach {

struct AtlasRect {
    uint32_t x = 0, y = 0, size = 0; // texels; (x, y) is the lower-left corner, as glViewport takes it
    bool operator==(const AtlasRect& o) const { return x == o.x && y == o.y && size == o.size; }
};

// Buddy allocator over a square power-of-two atlas: a free block of the smallest level that holds the tile is
// split into four quadrants until it has the tile's size. Blocks are addressed in Morton (Z) order and the
// lowest free address of a level is taken first, so the same sequence of requests gives the same rectangles;
// tiles allocated in decreasing size never fragment (they fill the atlas while their total area fits).
class ShadowAtlasAllocator {
public:
    explicit ShadowAtlasAllocator(uint32_t atlasSize); // rounded down to a power of two, at least 1
    // A size x size tile (size a power of two, <= atlasSize); nullopt when no free block holds one.
    std::optional<AtlasRect> allocate(uint32_t size);
    uint32_t atlasSize() const { return size_; }
    uint64_t usedTexels() const { return used_; }

private:
    uint32_t size_ = 1;
    uint32_t levels_ = 1;                     // level 0: the whole atlas; level k: side size_ >> k
    std::vector<std::set<uint64_t>> free_;    // per level: Morton offsets (texel units) of free blocks
    uint64_t used_ = 0;
};

// One light's tiles, in importance order (most important first). size and minSize are rounded down to powers of
// two and clamped to [minTile, atlasSize]; a request is capped at the size of the request before it.
struct TileRequest {
    uint32_t views = 1;     // tiles of this light (1 spot, 6 point, N cascades), all of one size
    uint32_t size = 0;      // wanted side, texels
    uint32_t minSize = 0;   // it may be halved down to max(minSize, minTile); minSize >= size: never shrunk
};

enum class TileOutcome : uint8_t { Allocated, Shrunk, DroppedAtlas, DroppedBudget };

struct TileAllocation {
    TileOutcome outcome = TileOutcome::DroppedAtlas;
    uint32_t size = 0;                  // given side; 0 when dropped
    std::vector<AtlasRect> rects;       // one per view; empty when dropped
};

// Sizes, drops and rectangles for requests in importance order (see the header comment for the policy).
std::vector<TileAllocation> allocateShadowTiles(const std::vector<TileRequest>& requests, uint32_t atlasSize,
                                                uint32_t minTile, uint32_t maxViews);

} // namespace breach
