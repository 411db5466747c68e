// The shadow atlas's buddy allocator and the tile policy over it (sizes, the view budget, shrinking and dropping).
#include "breach/render/shadow_atlas_alloc.h"

#include "breach/render/shadow_math.h"

#include <algorithm>

namespace breach {

using shadow_detail::pow2Floor;

namespace {

uint32_t log2Exact(uint32_t v) {
    uint32_t l = 0;
    while ((1u << l) < v) ++l;
    return l;
}

// Morton offset (x in the even bits, y in the odd bits) -> texel corner.
void mortonDecode(uint64_t m, uint32_t& x, uint32_t& y) {
    x = y = 0;
    for (uint32_t b = 0; b < 32; ++b) {
        x |= uint32_t((m >> (2 * b)) & 1u) << b;
        y |= uint32_t((m >> (2 * b + 1)) & 1u) << b;
    }
}

// Per request: its side now, the side it may shrink to, the side it asked for (after capping), and whether it is
// still in the atlas.
struct TileSizes {
    std::vector<uint32_t> size, floorSize, wanted;
    std::vector<bool> kept;
};

// Sizes: powers of two in [minTile, atlas], never above a more important request's.
TileSizes cappedSizes(const std::vector<TileRequest>& requests, uint32_t atlas, uint32_t minTile) {
    const size_t n = requests.size();
    TileSizes t;
    t.size.resize(n);
    t.floorSize.resize(n);
    t.wanted.resize(n);
    t.kept.assign(n, false);
    uint32_t prev = atlas;
    for (size_t i = 0; i < n; ++i) {
        uint32_t s = std::clamp(pow2Floor(std::max<uint32_t>(1, requests[i].size)), minTile, atlas);
        s = std::min(s, prev);
        prev = s;
        t.size[i] = t.wanted[i] = s;
        t.floorSize[i] = std::min(s, std::max(minTile, pow2Floor(std::max<uint32_t>(1, requests[i].minSize))));
    }
    return t;
}

// The view budget: the first light that does not fit it and every less important one go.
void keepWithinViewBudget(const std::vector<TileRequest>& requests, uint32_t maxViews, std::vector<bool>& kept,
                          std::vector<TileAllocation>& out) {
    uint64_t views = 0;
    bool overBudget = false;
    for (size_t i = 0; i < requests.size(); ++i) {
        if (!overBudget && views + requests[i].views <= maxViews) {
            views += requests[i].views;
            kept[i] = true;
        } else {
            overBudget = true;
            out[i].outcome = TileOutcome::DroppedBudget;
        }
    }
}

// The area: halve the least important light that can shrink (keeping sizes in importance order), else drop
// the least important light. Power-of-two squares whose total area fits a power-of-two square always pack
// into it in decreasing size order, so the area alone decides.
void fitAtlasArea(const std::vector<TileRequest>& requests, uint32_t atlas, TileSizes& t,
                  std::vector<TileAllocation>& out) {
    const size_t n = requests.size();
    std::vector<uint32_t>& size = t.size;
    std::vector<bool>& kept = t.kept;
    const uint64_t atlasArea = uint64_t(atlas) * atlas;
    auto area = [&](size_t i) { return uint64_t(requests[i].views) * size[i] * size[i]; };
    uint64_t total = 0;
    for (size_t i = 0; i < n; ++i)
        if (kept[i]) total += area(i);
    while (total > atlasArea) {
        size_t shrink = n;
        uint32_t after = 0; // size of the next kept (less important) request, 0 if none
        for (size_t k = n; k-- > 0;) {
            if (!kept[k]) continue;
            if (size[k] > t.floorSize[k] && size[k] / 2 >= after) {
                shrink = k;
                break;
            }
            after = size[k];
        }
        if (shrink < n) {
            total -= area(shrink);
            size[shrink] /= 2;
            total += area(shrink);
            continue;
        }
        size_t last = n;
        for (size_t k = n; k-- > 0;)
            if (kept[k]) {
                last = k;
                break;
            }
        if (last == n) break; // nothing left (cannot happen while total > 0)
        total -= area(last);
        kept[last] = false;
        out[last].outcome = TileOutcome::DroppedAtlas;
    }
}

// Pack: largest tiles first, ties in importance order, then view order.
void packTiles(const std::vector<TileRequest>& requests, uint32_t atlas, const TileSizes& t,
               std::vector<TileAllocation>& out) {
    struct Tile {
        uint32_t size;
        size_t request;
        uint32_t view;
    };
    std::vector<Tile> tiles;
    for (size_t i = 0; i < requests.size(); ++i) {
        if (!t.kept[i]) continue;
        out[i].size = t.size[i];
        out[i].outcome = t.size[i] < t.wanted[i] ? TileOutcome::Shrunk : TileOutcome::Allocated;
        out[i].rects.resize(requests[i].views);
        for (uint32_t v = 0; v < requests[i].views; ++v) tiles.push_back({t.size[i], i, v});
    }
    std::stable_sort(tiles.begin(), tiles.end(), [](const Tile& a, const Tile& b) { return a.size > b.size; });
    ShadowAtlasAllocator alloc(atlas);
    for (const Tile& tile : tiles) {
        std::optional<AtlasRect> r = alloc.allocate(tile.size);
        if (!r) { // unreachable by the packing argument in fitAtlasArea; kept so that a failure is never silent
            out[tile.request].outcome = TileOutcome::DroppedAtlas;
            continue;
        }
        out[tile.request].rects[tile.view] = *r;
    }
}

} // namespace

ShadowAtlasAllocator::ShadowAtlasAllocator(uint32_t atlasSize) {
    size_ = std::max<uint32_t>(1, pow2Floor(atlasSize));
    levels_ = log2Exact(size_) + 1;
    free_.assign(levels_, {});
    free_[0].insert(0);
}

std::optional<AtlasRect> ShadowAtlasAllocator::allocate(uint32_t size) {
    if (size == 0 || size > size_ || (size & (size - 1)) != 0) return std::nullopt;
    const uint32_t level = log2Exact(size_ / size);
    int j = int(level);
    while (j >= 0 && free_[size_t(j)].empty()) --j;
    if (j < 0) return std::nullopt;
    uint64_t offset = *free_[size_t(j)].begin();
    free_[size_t(j)].erase(free_[size_t(j)].begin());
    while (uint32_t(j) < level) {
        ++j;
        const uint64_t side = size_ >> uint32_t(j), area = side * side;
        for (uint64_t q = 1; q < 4; ++q) free_[size_t(j)].insert(offset + q * area);
    }
    used_ += uint64_t(size) * size;
    AtlasRect r;
    mortonDecode(offset, r.x, r.y);
    r.size = size;
    return r;
}

std::vector<TileAllocation> allocateShadowTiles(const std::vector<TileRequest>& requests, uint32_t atlasSize,
                                                uint32_t minTile, uint32_t maxViews) {
    const uint32_t atlas = std::max<uint32_t>(1, pow2Floor(atlasSize));
    minTile = std::min(atlas, std::max<uint32_t>(1, pow2Floor(minTile)));
    std::vector<TileAllocation> out(requests.size());
    TileSizes sizes = cappedSizes(requests, atlas, minTile);
    keepWithinViewBudget(requests, maxViews, sizes.kept, out);
    fitAtlasArea(requests, atlas, sizes, out);
    packTiles(requests, atlas, sizes, out);
    for (TileAllocation& a : out)
        if (a.outcome == TileOutcome::DroppedAtlas || a.outcome == TileOutcome::DroppedBudget) {
            a.size = 0;
            a.rects.clear();
        }
    return out;
}

} // namespace breach
