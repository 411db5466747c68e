// Forward+ light grid (render/light_grid.h) against its double-precision reference (light_grid_reference.h), on the
// depth of real frames: synthetic scenes drawn by the GPU-driven renderer from random views (inside the geometry,
// far away, with a finite far plane, looking away), random light sets of 20, 256 and 4096 point and spot lights.
// Every light that reaches a surface point of a tile is in that tile's list (no miss over all frames), lists are
// ascending and duplicate-free and the same on a second run, the false-positive rate stays under a measured bound,
// tiles without geometry get nothing; per-tile overflow and the global budget are counted exactly; nearToFar lists
// lights in the free space in front of a tile's nearest surface. Prints the rates, the pass's time on this driver
// and the buffers' memory (tests/README.md has the numbers).
#include "gl_test.h"
#include "light_grid_reference.h"

#include "breach/gl/handles.h"
#include "breach/gl/shader.h"
#include "breach/profile/frame_report.h"
#include "breach/render/frame_loop.h"
#include "breach/render/light_grid.h"
#include "breach/render/make_renderer.h"
#include "breach/resources/light_table.h"
#include "shared/constants.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>

using namespace breach;
using namespace breach::test;

namespace {

using Rng = std::mt19937_64;
double uni(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
glm::dvec3 uni3(Rng& rng, double lo, double hi) { return {uni(rng, lo, hi), uni(rng, lo, hi), uni(rng, lo, hi)}; }
glm::dvec3 unitVector(Rng& rng) {
    std::normal_distribution<double> g;
    glm::dvec3 v(g(rng), g(rng), g(rng));
    return v / std::max(glm::length(v), 1e-12);
}

// A colour + float depth framebuffer of its own, so the test reads the depth texture the pass reads.
struct DepthTarget {
    gl::Framebuffer fbo;
    gl::Texture color, depth;
    uint32_t width = 0, height = 0;

    void create(uint32_t w, uint32_t h) {
        width = w;
        height = h;
        color = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(color.get(), 1, GL_RGBA8, GLsizei(w), GLsizei(h));
        depth = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(depth.get(), 1, GL_DEPTH_COMPONENT32F, GLsizei(w), GLsizei(h));
        fbo = gl::createFramebuffer();
        glNamedFramebufferTexture(fbo.get(), GL_COLOR_ATTACHMENT0, color.get(), 0);
        glNamedFramebufferTexture(fbo.get(), GL_DEPTH_ATTACHMENT, depth.get(), 0);
        EXPECT_EQ(glCheckNamedFramebufferStatus(fbo.get(), GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
    }
    std::vector<float> readDepth() const { // rows bottom to top
        std::vector<float> d(size_t(width) * height);
        glGetTextureImage(depth.get(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(d.size() * 4), d.data());
        return d;
    }
};

// One scene drawn by the GPU-driven renderer, through the frame loop, into a DepthTarget.
class SceneDepth {
public:
    explicit SceneDepth(const std::string& spec) : scene_(loadOrFail(spec)), world_(scene_), view_("main") {
        std::string why;
        renderer_ = makeRenderer("indirect", why);
        EXPECT_TRUE(renderer_) << why;
        if (!renderer_) return;
        EXPECT_TRUE(renderer_->init(world_, RenderOptions{}, why)) << why;
        loop_ = std::make_unique<FrameLoop>(*renderer_);
    }
    const Scene& scene() const { return scene_; }
    ViewGpu& view() { return view_; }
    glm::dvec3 anchor() const { return loop_->anchor(); }

    // Draws frame `frame` from v into target (sized for v); the view's UBO then holds v and the frame's anchor.
    void draw(const View& v, DepthTarget& target, uint64_t frame) {
        if (target.width != v.width || target.height != v.height) target.create(v.width, v.height);
        drawInto(v, target, glm::ivec2(0), frame);
    }
    // The same into the rectangle of a larger target that starts at origin (lower left).
    void drawInto(const View& v, const DepthTarget& target, glm::ivec2 origin, uint64_t frame) {
        view_.setView(v);
        PassTarget pt = PassTarget::whole(target.fbo.get(), target.width, target.height);
        pt.viewport = glm::ivec4(origin, int(v.width), int(v.height));
        loop_->render(world_, frame, {{&view_, pt}});
    }

private:
    Scene scene_;
    World world_;
    ViewGpu view_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<FrameLoop> loop_;
};

void bounds(const Scene& s, glm::dvec3& mn, glm::dvec3& mx) { s.worldBounds(mn, mx); }

enum ViewKind { kInside, kFar, kFarPlane, kAway, kViewKinds };
const char* const kViewKindNames[kViewKinds] = {"inside", "far", "finite far plane", "looking away"};

View randomView(Rng& rng, const Scene& s, uint32_t w, uint32_t h, ViewKind kind) {
    glm::dvec3 mn, mx;
    bounds(s, mn, mx);
    const glm::dvec3 c = 0.5 * (mn + mx), ext = mx - mn;
    const double size = glm::length(ext);
    const glm::dvec3 up(0, 1, 0);
    const float fov = float(uni(rng, 35.0, 85.0) * M_PI / 180.0);
    auto inBox = [&](double lo, double hi) { return mn + ext * uni3(rng, lo, hi); };
    switch (kind) {
    case kInside: return makeView(inBox(0.1, 0.9), inBox(0.0, 1.0), up, fov, w, h);
    case kFar: {
        const glm::dvec3 eye = c + unitVector(rng) * size * uni(rng, 0.8, 3.0);
        return makeView(eye, c + ext * uni3(rng, -0.2, 0.2), up, fov, w, h);
    }
    case kFarPlane: {
        const glm::dvec3 eye = inBox(0.1, 0.9);
        const float zfar = float(size * uni(rng, 0.1, 0.4));
        return makeView(eye, inBox(0.0, 1.0), up, fov, w, h, float(size * 1e-3), zfar);
    }
    default: {
        const glm::dvec3 eye = c + unitVector(rng) * size * 1.5;
        return makeView(eye, eye + (eye - c), up, fov, w, h);
    }
    }
}

// n point and spot lights in and around the scene's bounds (25% beyond each side). Ranges log-uniform from
// 1e-3 of the scene's diagonal to rmax of it, 2% of them up to 1.5 diagonals (huge: they reach every tile), 5%
// without a range (KHR's infinite range: the cutoff range of a small intensity, resources/light_table.h).
std::vector<Light> randomLights(Rng& rng, const Scene& s, size_t n, double rmax) {
    glm::dvec3 mn, mx;
    bounds(s, mn, mx);
    const glm::dvec3 ext = mx - mn;
    const double size = glm::length(ext);
    std::vector<Light> out(n);
    for (Light& l : out) {
        l.type = uni(rng, 0, 1) < 0.5 ? LightType::Point : LightType::Spot;
        l.position = mn + ext * uni3(rng, -0.25, 1.25);
        l.color = glm::vec3(uni3(rng, 0.2, 1.0));
        l.intensity = float(uni(rng, 0.5, 20.0));
        const double k = uni(rng, 0, 1);
        if (k < 0.02) l.range = float(size * uni(rng, 0.3, 1.5));
        else if (k < 0.07) {
            l.range = 0.0f;
            l.intensity = float(std::pow(10.0, uni(rng, -6.0, -3.0)));
        } else l.range = float(size * std::pow(10.0, uni(rng, -3.0, std::log10(rmax))));
        l.direction = glm::vec3(unitVector(rng));
        l.outerCone = float(uni(rng, 0.1, 1.4));
        l.innerCone = l.outerCone * float(uni(rng, 0.0, 1.0));
    }
    return out;
}

// Lights on the GPU at kLightBinding, as the LightTable makes them: positions relative to the frame's anchor.
struct LightSet {
    std::vector<gpu::LightRecord> records;
    gl::Buffer buffer;

    void upload(const std::vector<Light>& lights, const glm::dvec3& anchor) {
        Scene holder;
        holder.lights = lights;
        records = makeLightRecords(holder, anchor);
        EXPECT_EQ(records.size(), lights.size());
        buffer = gl::createBuffer();
        glNamedBufferStorage(buffer.get(), GLsizeiptr(std::max<size_t>(records.size(), 1) * sizeof(gpu::LightRecord)),
                             records.empty() ? nullptr : records.data(), 0);
    }
    uint32_t count() const { return uint32_t(records.size()); }
};

struct GridLists {
    std::vector<std::vector<uint32_t>> lists; // per tile, as the GPU wrote them
    gpu::LightGridStats stats{};
    uint32_t requested = 0;
    uint32_t capacity = 0;
};

GridLists buildAndRead(LightGrid& grid, SceneDepth& sd, const DepthTarget& target, const LightSet& lights,
                       bool nearToFar, uint64_t frame, glm::ivec2 depthOrigin = glm::ivec2(0)) {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightBinding, lights.buffer.get());
    sd.view().bindUniforms();
    grid.build(target.depth.get(), lights.count(), nearToFar, sd.view().view(), frame, depthOrigin);
    GridLists out;
    std::vector<LightGridCounters> counters = grid.collect(true);
    EXPECT_FALSE(counters.empty());
    if (!counters.empty()) {
        EXPECT_EQ(counters.back().frame, frame);
        out.stats = counters.back().stats;
        out.requested = counters.back().requested;
    }
    out.capacity = grid.indexCapacity();
    std::vector<glm::uvec2> tiles;
    std::vector<uint32_t> indices;
    grid.readBack(tiles, indices);
    out.lists.resize(tiles.size());
    for (size_t t = 0; t < tiles.size(); ++t) {
        const glm::uvec2 oc = tiles[t];
        if (oc.y == 0) continue;
        if (uint64_t(oc.x) + oc.y > indices.size()) {
            ADD_FAILURE() << "tile " << t << " reaches past the index list: " << oc.x << " + " << oc.y;
            continue;
        }
        out.lists[t].assign(indices.begin() + oc.x, indices.begin() + oc.x + oc.y);
    }
    return out;
}

bool contains(const std::vector<uint32_t>& sorted, uint32_t v) {
    return std::binary_search(sorted.begin(), sorted.end(), v);
}

struct Tally {
    uint64_t frames = 0, tiles = 0, emptyTiles = 0, tilesAtLimit = 0;
    // Over the tiles under the per-tile limit:
    uint64_t touching = 0, listed = 0, falsePositives = 0, accepted = 0, overAccepted = 0;
    uint64_t misses = 0, acceptedMissing = 0, beyondBorderline = 0; // must stay 0 (at-limit tiles included)
    uint64_t maxTile = 0;
};

// Checks one build against the reference and adds to tally. A tile under the limit must list every light the
// reference says touches its surface or passes the double tile test, and nothing beyond the test's float margin;
// a tile at the limit lists the lowest indices of what the GPU accepted, so it must hold every such light up to
// its last entry. The counters must lie within what the reference allows (exact where nothing is borderline).
void compare(const GridLists& g, const LightGridReference& ref, uint32_t lightCount, bool nearToFar, Tally& tally,
             const std::string& what) {
    ASSERT_EQ(g.lists.size(), ref.touching.size()) << what;
    const uint32_t limit = gpu::kMaxLightsPerTile;
    uint64_t listed = 0, maxListed = 0, overLo = 0, overHi = 0, droppedLo = 0, droppedHi = 0, maxLo = 0, maxHi = 0;
    for (size_t t = 0; t < g.lists.size(); ++t) {
        const std::vector<uint32_t>& l = g.lists[t];
        for (size_t k = 0; k < l.size(); ++k) {
            ASSERT_LT(l[k], lightCount) << what << " tile " << t;
            if (k > 0) {
                ASSERT_LT(l[k - 1], l[k]) << what << " tile " << t << ": not ascending or a duplicate";
            }
        }
        if (!nearToFar && !ref.hasGeometry[t]) {
            EXPECT_TRUE(l.empty()) << what << " tile " << t << " has no geometry but " << l.size() << " lights";
        }
        tally.emptyTiles += ref.hasGeometry[t] ? 0 : 1;
        const uint64_t lo = ref.accepted[t].size(), hi = lo + ref.borderline[t].size();
        overLo += lo > limit ? 1 : 0;
        overHi += hi > limit ? 1 : 0;
        droppedLo += lo > limit ? lo - limit : 0;
        droppedHi += hi > limit ? hi - limit : 0;
        maxLo = std::max(maxLo, lo);
        maxHi = std::max(maxHi, hi);
        listed += l.size();
        maxListed = std::max<uint64_t>(maxListed, l.size());
        const bool atLimit = l.size() == limit;
        const uint32_t last = atLimit ? l.back() : ~0u; // at the limit: lights up to here are complete
        for (uint32_t i : ref.touching[t])
            if (i <= last && !contains(l, i) && ++tally.misses <= 10)
                ADD_FAILURE() << what << " tile " << t << ": light " << i
                              << " reaches a surface point but is missing";
        for (uint32_t i : ref.accepted[t])
            if (i <= last && !contains(l, i) && ++tally.acceptedMissing <= 10)
                ADD_FAILURE() << what << " tile " << t << ": light " << i
                              << " passes the double tile test but is missing";
        for (uint32_t i : l)
            if (!contains(ref.accepted[t], i) && !contains(ref.borderline[t], i) && ++tally.beyondBorderline <= 10)
                ADD_FAILURE() << what << " tile " << t << ": light " << i
                              << " is listed but fails the tile test by more than the float margin";
        if (atLimit) {
            ++tally.tilesAtLimit;
            continue;
        }
        for (uint32_t i : l) {
            tally.falsePositives += contains(ref.touching[t], i) ? 0 : 1;
            tally.overAccepted += contains(ref.accepted[t], i) ? 0 : 1;
        }
        tally.touching += ref.touching[t].size();
        tally.accepted += ref.accepted[t].size();
        tally.listed += l.size();
        tally.maxTile = std::max<uint64_t>(tally.maxTile, l.size());
    }
    tally.tiles += g.lists.size();
    ++tally.frames;
    EXPECT_EQ(g.stats.indexCount, listed) << what;
    EXPECT_EQ(g.requested, listed) << what;
    EXPECT_GE(g.stats.tilesOverLimit, overLo) << what;
    EXPECT_LE(g.stats.tilesOverLimit, overHi) << what;
    EXPECT_GE(g.stats.droppedLights, droppedLo) << what;
    EXPECT_LE(g.stats.droppedLights, droppedHi) << what;
    EXPECT_GE(g.stats.maxTileLights, std::max(maxLo, maxListed)) << what;
    EXPECT_LE(g.stats.maxTileLights, maxHi) << what;
}

class LightGridTest : public GlTest {};

// The sizes the random frames cycle through: non-square, odd, one smaller than a tile.
const std::pair<uint32_t, uint32_t> kSizes[] = {{257, 131}, {320, 240}, {13, 9}, {200, 150}, {96, 200}};

} // namespace

TEST_F(LightGridTest, ListsEveryLightThatReachesASurfaceOfItsTile) {
    struct Case {
        size_t lights;
        double rmax;          // of the scene's diagonal
        // Bounds: 1.5 x what llvmpipe measured (tests/README.md). Depth-bounded tiles: false positives / listed.
        // nearToFar tiles reach in front of every surface, so most of what they list touches no opaque surface
        // by design: their bound is on listed / touching pairs instead.
        double maxFalsePositive, maxListedPerTouchingNearToFar;
    };
    // Ranges shrink with the count; the far views of 4096 lights still fill some tiles past the limit.
    const Case cases[] = {{20, 1.0, 0.044 * 1.5, 2.90 * 1.5}, {256, 0.3, 0.105 * 1.5, 2.22 * 1.5},
                          {4096, 0.05, 0.147 * 1.5, 3.22 * 1.5}};
    const uint32_t kFramesPerCase = 10;
    std::string why;
    LightGrid grid;
    ASSERT_TRUE(grid.create(why)) << why;
    grid.setBudget(gpu::kMaxLightsPerTile, false); // no budget drops here: the budget has its own test
    uint64_t frame = 0;
    for (const Case& c : cases) {
        Tally tally[2]; // without, with nearToFar
        double listedPerTile = 0;
        for (uint32_t f = 0; f < kFramesPerCase; ++f) {
            Rng rng(1000 * c.lights + f);
            SceneDepth sd("synthetic:objects=400,meshes=8,seed=" + std::to_string(1 + f % 3));
            const auto [w, h] = kSizes[f % std::size(kSizes)];
            const ViewKind kind = ViewKind(f % kViewKinds);
            const View v = randomView(rng, sd.scene(), w, h, kind);
            DepthTarget target;
            sd.draw(v, target, frame);
            LightSet lights;
            lights.upload(randomLights(rng, sd.scene(), c.lights, c.rmax), sd.anchor());
            const std::vector<float> depth = target.readDepth();
            std::vector<std::vector<uint32_t>> depthBounded;
            for (bool nearToFar : {false, true}) {
                const std::string what = std::to_string(c.lights) + " lights, frame " + std::to_string(f) + " (" +
                                         kViewKindNames[kind] + ", " + std::to_string(w) + "x" + std::to_string(h) +
                                         (nearToFar ? ", nearToFar)" : ")");
                SCOPED_TRACE(what);
                const LightGridReference ref =
                    computeLightGridReference(v, sd.anchor(), depth, lights.records, nearToFar);
                const GridLists a = buildAndRead(grid, sd, target, lights, nearToFar, frame++);
                const GridLists b = buildAndRead(grid, sd, target, lights, nearToFar, frame++);
                ASSERT_EQ(grid.tilesX(), ref.tilesX);
                ASSERT_EQ(grid.tilesY(), ref.tilesY);
                // Run 2 == run 1: every tile's list and every counter (the tiles' places in the index list follow
                // the order the GPU finishes tiles in; what a tile holds does not).
                EXPECT_EQ(a.lists, b.lists);
                EXPECT_EQ(std::memcmp(&a.stats, &b.stats, sizeof(a.stats)), 0);
                compare(a, ref, lights.count(), nearToFar, tally[nearToFar], what);
                if (!nearToFar) {
                    depthBounded = a.lists;
                    listedPerTile += double(a.stats.indexCount) / double(ref.tilesX * ref.tilesY);
                    if (kind == kAway) {
                        EXPECT_EQ(a.stats.indexCount, 0u) << "a view of nothing lists nothing";
                    }
                } else {
                    // A larger volume per tile: whatever the depth-bounded tile lists, this one lists too.
                    for (size_t t = 0; t < a.lists.size(); ++t)
                        if (a.lists[t].size() < gpu::kMaxLightsPerTile) {
                            EXPECT_TRUE(std::includes(a.lists[t].begin(), a.lists[t].end(), depthBounded[t].begin(),
                                                      depthBounded[t].end()))
                                << "tile " << t;
                        }
                }
            }
        }
        for (int m = 0; m < 2; ++m) {
            const Tally& t = tally[m];
            const double fp = t.listed ? double(t.falsePositives) / double(t.listed) : 0.0;
            const double method =
                t.accepted ? double(t.accepted - std::min(t.accepted, t.touching)) / double(t.accepted) : 0.0;
            std::printf("%zu lights%s: %llu frames, %llu tiles (%llu without geometry, %llu at the limit); under the "
                        "limit, (tile, light) pairs touching a surface %llu, listed %llu, missed %llu; false positives "
                        "%llu = %.1f%% of listed (double tile test alone %.1f%%; float margins add %llu); lights per "
                        "tile max %llu",
                        c.lights, m ? " (nearToFar)" : "", (unsigned long long)t.frames, (unsigned long long)t.tiles,
                        (unsigned long long)t.emptyTiles, (unsigned long long)t.tilesAtLimit,
                        (unsigned long long)t.touching,
                        (unsigned long long)t.listed, (unsigned long long)t.misses,
                        (unsigned long long)t.falsePositives, 100.0 * fp, 100.0 * method,
                        (unsigned long long)t.overAccepted, (unsigned long long)t.maxTile);
            if (m == 0) std::printf(", mean %.2f", listedPerTile / kFramesPerCase);
            else std::printf(", listed / touching %.2f", double(t.listed) / double(std::max<uint64_t>(t.touching, 1)));
            std::printf("\n");
            EXPECT_EQ(t.misses, 0u);
            EXPECT_EQ(t.acceptedMissing, 0u);
            EXPECT_EQ(t.beyondBorderline, 0u);
            if (m == 0) {
                EXPECT_LT(fp, c.maxFalsePositive);
            } else {
                EXPECT_LT(double(t.listed) / double(t.touching), c.maxListedPerTouchingNearToFar);
            }
        }
    }
}

namespace {

// A view of one object from close by, so the middle of the image is covered by a surface: the spot the overflow
// and nearToFar tests put their lights at. Returns the surface point under the centre pixel (world) in spot.
View closeUpView(const Scene& s, uint32_t object, uint32_t w, uint32_t h, double& objectRadius) {
    const Object& o = s.objects[object];
    glm::dvec3 c;
    worldSphere(s.meshes[o.mesh], o.world, c, objectRadius);
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.3, 0.5, 1.0));
    return makeView(c + dir * (objectRadius * 4.0), c, glm::dvec3(0, 1, 0), float(50.0 * M_PI / 180.0), w, h);
}

// The surface point of pixel (x, y) in camera-relative world coordinates, from the depth the GPU wrote.
glm::dvec3 surfacePoint(const View& v, const std::vector<float>& depth, uint32_t x, uint32_t y) {
    const double d = depth[size_t(y) * v.width + x];
    const glm::dvec4 h = glm::inverse(glm::dmat4(v.viewProj)) *
                         glm::dvec4(2.0 * (x + 0.5) / v.width - 1.0, 2.0 * (y + 0.5) / v.height - 1.0, d, 1.0);
    return glm::dvec3(h) / h.w;
}

// Lights the reference calls borderline somewhere (float may decide them either way).
std::vector<uint32_t> borderlineLights(const LightGridReference& ref) {
    std::vector<uint32_t> out;
    for (const auto& b : ref.borderline) out.insert(out.end(), b.begin(), b.end());
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

} // namespace

namespace {
// The scene's depth from v into target, and the surface point at the middle pixel (false: nothing there).
bool surfaceSpot(SceneDepth& sd, const View& v, DepthTarget& target, std::vector<float>& depth, glm::dvec3& spot) {
    sd.draw(v, target, 0);
    depth = target.readDepth();
    if (!(depth[size_t(v.height / 2) * v.width + v.width / 2] > 0.0f)) return false;
    spot = v.eye + surfacePoint(v, depth, v.width / 2, v.height / 2);
    return true;
}

// The overflow tests' close-up of the scene and its middle surface point, with what the depth pass left.
struct CloseUp {
    double radius = 0;
    View view;
    DepthTarget target;
    std::vector<float> depth;
    glm::dvec3 spot{0.0};
};
bool closeUpSpot(SceneDepth& sd, CloseUp& c) {
    c.view = closeUpView(sd.scene(), 7, 257, 131, c.radius);
    return surfaceSpot(sd, c.view, c.target, c.depth, c.spot);
}

// A light near the spot, reaching a fraction of the close-up's radius (the crowd that overflows the tiles there).
void placeAtSpot(Rng& rng, Light& l, const glm::dvec3& spot, double radius) {
    l.position = spot + uni3(rng, -0.05, 0.05) * radius;
    l.range = float(radius * uni(rng, 0.3, 0.6));
}
} // namespace

TEST_F(LightGridTest, PerTileOverflowIsCountedExactlyAndKeepsTheLowestIndices) {
    // 600 lights all around one surface spot (so the tiles around it touch far more than kMaxLightsPerTile) among
    // 100 small ones elsewhere, in shuffled order. Lights the reference calls borderline in any tile are moved until
    // there are none: then the tile test decides every (tile, light) pair the same in float and in double, and the
    // counters and lists can be predicted exactly.
    SceneDepth sd("synthetic:objects=400,meshes=8,seed=2");
    CloseUp c;
    ASSERT_TRUE(closeUpSpot(sd, c)) << "the object is not in the middle";
    const View& v = c.view;
    const std::vector<float>& depth = c.depth;
    Rng rng(77);
    std::vector<Light> lights = randomLights(rng, sd.scene(), 700, 0.01);
    std::vector<uint32_t> order(lights.size());
    for (uint32_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    for (uint32_t k = 0; k < 600; ++k) placeAtSpot(rng, lights[order[k]], c.spot, c.radius);
    LightSet set;
    LightGridReference ref;
    int moves = 0;
    for (int attempt = 0;; ++attempt) {
        ASSERT_LT(attempt, 50) << "could not place the lights away from every tile's borderline";
        set.upload(lights, sd.anchor());
        ref = computeLightGridReference(v, sd.anchor(), depth, set.records, false);
        const std::vector<uint32_t> b = borderlineLights(ref);
        if (b.empty()) break;
        for (uint32_t i : b) {
            ++moves;
            if (std::find(order.begin(), order.begin() + 600, i) != order.begin() + 600) placeAtSpot(rng, lights[i], c.spot, c.radius);
            else lights[i].position += glm::dvec3(uni3(rng, -1.0, 1.0)) * 1e-3 * c.radius;
        }
    }
    uint32_t over = 0, maxTile = 0;
    uint64_t dropped = 0, written = 0;
    for (const auto& a : ref.accepted) {
        const uint32_t n = uint32_t(a.size());
        over += n > gpu::kMaxLightsPerTile ? 1 : 0;
        dropped += n > gpu::kMaxLightsPerTile ? n - gpu::kMaxLightsPerTile : 0;
        written += std::min(n, gpu::kMaxLightsPerTile);
        maxTile = std::max(maxTile, n);
    }
    ASSERT_GT(over, 0u) << "the spot does not overflow a tile";

    std::string why;
    LightGrid grid;
    ASSERT_TRUE(grid.create(why)) << why;
    grid.setBudget(gpu::kMaxLightsPerTile, false);
    const GridLists g = buildAndRead(grid, sd, c.target, set, false, 1);
    EXPECT_EQ(g.stats.tilesOverLimit, over);
    EXPECT_EQ(g.stats.droppedLights, dropped);
    EXPECT_EQ(g.stats.maxTileLights, maxTile);
    EXPECT_EQ(g.stats.indexCount, written);
    EXPECT_EQ(g.requested, written);
    for (size_t t = 0; t < ref.accepted.size(); ++t) {
        const auto& a = ref.accepted[t];
        const std::vector<uint32_t> lowest(a.begin(), a.begin() + std::min<size_t>(a.size(), gpu::kMaxLightsPerTile));
        EXPECT_EQ(g.lists[t], lowest) << "tile " << t << " (" << a.size() << " lights touch it)";
    }
    std::printf("overflow: %u tiles over the limit, %llu (tile, light) pairs dropped, %u lights at most in a tile, "
                "%d borderline moves to make the prediction exact\n",
                over, (unsigned long long)dropped, maxTile, moves);
}

// The same overflow through the renderer and the frame report (README: "lights past a tile's list are dropped and
// counted in the frame report"): the scene itself carries the 700 lights, the indirect renderer builds the main view's
// grid from its own depth pre-pass, and the report's light_grid says dropped = the reference's exact count of the
// (tile, light) pairs past kMaxLightsPerTile, on every frame once the index list has grown to what frames need.
TEST_F(LightGridTest, PerTileOverflowIsCountedInTheFrameReport) {
    const char* spec = "synthetic:objects=400,meshes=8,seed=2";
    SceneDepth sd(spec);
    CloseUp c;
    ASSERT_TRUE(closeUpSpot(sd, c)) << "the object is not in the middle";
    const View& v = c.view;
    const std::vector<float>& probeDepth = c.depth;
    const double radius = c.radius;
    Rng rng(78);
    std::vector<Light> lights = randomLights(rng, sd.scene(), 700, 0.01);
    for (uint32_t k = 0; k < 600; ++k) placeAtSpot(rng, lights[k], c.spot, radius);
    // Away from every tile's borderline (on the depth without lights, which the pre-pass must reproduce): then
    // float and double decide every (tile, light) pair alike and the count is exact.
    for (int attempt = 0;; ++attempt) {
        ASSERT_LT(attempt, 50) << "could not place the lights away from every tile's borderline";
        LightSet set;
        set.upload(lights, sd.anchor());
        const std::vector<uint32_t> b =
            borderlineLights(computeLightGridReference(v, sd.anchor(), probeDepth, set.records, false));
        if (b.empty()) break;
        for (uint32_t i : b) lights[i].position += glm::dvec3(uni3(rng, -1.0, 1.0)) * 1e-2 * radius;
    }

    Scene lit = loadOrFail(spec);
    for (const Material& m : lit.materials)
        ASSERT_NE(m.alphaMode, AlphaMode::Blend) << "a blended object would make the grid near-to-far";
    lit.lights.insert(lit.lights.end(), lights.begin(), lights.end());
    World world(lit);
    std::string why;
    std::unique_ptr<Renderer> renderer = makeRenderer("indirect", why);
    ASSERT_TRUE(renderer) << why;
    ASSERT_TRUE(renderer->init(world, RenderOptions{}, why)) << why;
    FrameLoop loop(*renderer);
    ViewGpu view("main");
    view.setView(v);
    DepthTarget target;
    target.create(v.width, v.height);
    FrameReport report;
    const uint64_t kFrames = 4;
    for (uint64_t f = 0; f < kFrames; ++f) {
        report.add(loop.render(world, f, {{&view, PassTarget::whole(target.fbo.get(), v.width, v.height)}}));
        loop.collect(report, {&view}, true); // each frame's counters back before the next: the list grows at once
    }
    const std::vector<gpu::LightRecord> records = makeLightRecords(lit, loop.anchor());
    ASSERT_EQ(records.size(), lights.size());
    const LightGridReference ref = computeLightGridReference(v, loop.anchor(), target.readDepth(), records, false);
    ASSERT_TRUE(borderlineLights(ref).empty()) << "the pre-pass depth is not the probe's: a light became borderline";
    uint64_t over = 0, dropped = 0, maxTile = 0, written = 0;
    for (const auto& a : ref.accepted) {
        over += a.size() > gpu::kMaxLightsPerTile;
        dropped += a.size() > gpu::kMaxLightsPerTile ? a.size() - gpu::kMaxLightsPerTile : 0;
        written += std::min<size_t>(a.size(), gpu::kMaxLightsPerTile);
        maxTile = std::max<uint64_t>(maxTile, a.size());
    }
    ASSERT_GT(dropped, 0u) << "the spot does not overflow a tile";
    const nlohmann::json frames = nlohmann::json::parse(report.toJson(RunInfo{}))["frames"];
    ASSERT_EQ(frames.size(), kFrames);
    for (uint64_t f = 0; f < kFrames; ++f) { // the default budget (64 a tile, 9 792 entries here) holds frame 0 too
        SCOPED_TRACE("frame " + std::to_string(f));
        const nlohmann::json& g = frames[f]["views"]["main"]["light_grid"];
        ASSERT_TRUE(g.is_object()) << frames[f].dump();
        EXPECT_EQ(g["dropped"].get<uint64_t>(), dropped);
        EXPECT_EQ(g["tiles_over_limit"].get<uint64_t>(), over);
        EXPECT_EQ(g["max_per_tile"].get<uint64_t>(), maxTile);
        EXPECT_EQ(g["listed"].get<uint64_t>(), written);
    }
    std::printf("frame report: %llu (tile, light) pairs dropped in %llu tiles (the reference: %llu in %llu), %llu at "
                "most in a tile, %llu listed; frame 0 dropped %llu\n",
                (unsigned long long)frames[kFrames - 1]["views"]["main"]["light_grid"]["dropped"].get<uint64_t>(),
                (unsigned long long)frames[kFrames - 1]["views"]["main"]["light_grid"]["tiles_over_limit"].get<uint64_t>(),
                (unsigned long long)dropped, (unsigned long long)over, (unsigned long long)maxTile,
                (unsigned long long)written,
                (unsigned long long)frames[0]["views"]["main"]["light_grid"]["dropped"].get<uint64_t>());
}

TEST_F(LightGridTest, GlobalBudgetDropsAreCountedAndTheIndexListGrowsToWhatFramesNeeded) {
    SceneDepth sd("synthetic:objects=400,meshes=8,seed=3");
    Rng rng(5);
    const View v = randomView(rng, sd.scene(), 320, 240, kFar);
    DepthTarget target;
    sd.draw(v, target, 0);
    LightSet set;
    set.upload(randomLights(rng, sd.scene(), 4096, 0.05), sd.anchor());
    std::string why;
    LightGrid full, small, growing;
    ASSERT_TRUE(full.create(why) && small.create(why) && growing.create(why)) << why;
    full.setBudget(gpu::kMaxLightsPerTile, false);
    small.setBudget(2, false);
    growing.setBudget(2, true);
    const GridLists all = buildAndRead(full, sd, target, set, false, 1);
    const GridLists cut = buildAndRead(small, sd, target, set, false, 1);
    ASSERT_EQ(all.stats.droppedLights, 0u);
    ASSERT_GT(all.requested, cut.capacity) << "the budget is not exceeded";
    EXPECT_EQ(cut.capacity, small.tileCount() * 2);
    EXPECT_EQ(cut.requested, all.requested);
    EXPECT_EQ(cut.stats.indexCount, cut.capacity); // allocations are contiguous: exactly the budget is filled
    EXPECT_EQ(cut.stats.droppedLights, all.requested - cut.capacity);
    EXPECT_EQ(cut.stats.tilesOverLimit, 0u);
    EXPECT_EQ(cut.stats.maxTileLights, all.stats.maxTileLights);
    uint64_t kept = 0;
    for (size_t t = 0; t < all.lists.size(); ++t) {
        const auto& a = all.lists[t];
        const auto& c = cut.lists[t];
        kept += c.size();
        ASSERT_LE(c.size(), a.size());
        EXPECT_TRUE(std::equal(c.begin(), c.end(), a.begin()))
            << "tile " << t << ": a cut list keeps the lowest indices";
    }
    EXPECT_EQ(kept, cut.capacity);

    // Growing: the first frame drops what did not fit; once its counters are back the next build has room.
    const GridLists first = buildAndRead(growing, sd, target, set, false, 1);
    EXPECT_GT(first.stats.droppedLights, 0u);
    const GridLists second = buildAndRead(growing, sd, target, set, false, 2);
    EXPECT_EQ(second.stats.droppedLights, 0u);
    EXPECT_EQ(second.capacity, all.requested * 5 / 4 + 1);
    EXPECT_EQ(second.lists, all.lists);
    std::printf("budget: %u entries asked for, %u of budget -> %u dropped; grown to %u for the next frame\n",
                all.requested, cut.capacity, cut.stats.droppedLights, second.capacity);
}

TEST_F(LightGridTest, NearToFarListsALightInTheFreeSpaceInFrontOfATilesSurface) {
    SceneDepth sd("synthetic:objects=400,meshes=8,seed=2");
    double radius = 0;
    const View v = closeUpView(sd.scene(), 7, 200, 150, radius);
    DepthTarget target;
    sd.draw(v, target, 0);
    const std::vector<float> depth = target.readDepth();
    // The middle tile, covered by the object in every pixel.
    const uint32_t T = gpu::kLightTileSize, tx = (v.width / 2) / T, ty = (v.height / 2) / T;
    float nearest = 0.0f;
    for (uint32_t y = ty * T; y < (ty + 1) * T; ++y)
        for (uint32_t x = tx * T; x < (tx + 1) * T; ++x) {
            ASSERT_GT(depth[size_t(y) * v.width + x], 0.0f) << "the middle tile is not covered";
            nearest = std::max(nearest, depth[size_t(y) * v.width + x]);
        }
    // Halfway to the tile's nearest surface along the ray through its middle, a sphere a tenth of that deep: it
    // touches no surface of the tile, but a blended surface drawn in front of the object would be lit by it.
    const double zNearest = double(v.znear) / double(nearest); // view depth (infinite reversed-Z: d = znear / z)
    const glm::dvec4 h = glm::inverse(glm::dmat4(v.viewProj)) *
                         glm::dvec4(2.0 * (tx + 0.5) * T / v.width - 1.0, 2.0 * (ty + 0.5) * T / v.height - 1.0,
                                    double(nearest), 1.0);
    const glm::dvec3 onSurface = glm::dvec3(h) / h.w; // camera-relative, at view depth zNearest
    Rng rng(9);
    std::vector<Light> lights = randomLights(rng, sd.scene(), 20, 0.01);
    const uint32_t special = 7;
    lights[special].position = v.eye + onSurface * 0.5;
    lights[special].range = float(0.1 * zNearest);
    LightSet set;
    set.upload(lights, sd.anchor());
    const size_t tile = size_t(ty) * ((v.width + T - 1) / T) + tx;
    const LightGridReference ref = computeLightGridReference(v, sd.anchor(), depth, set.records, false);
    ASSERT_FALSE(contains(ref.touching[tile], special)) << "the light reaches the tile's surface";

    std::string why;
    LightGrid grid;
    ASSERT_TRUE(grid.create(why)) << why;
    const GridLists bounded = buildAndRead(grid, sd, target, set, false, 1);
    const GridLists nearToFar = buildAndRead(grid, sd, target, set, true, 2);
    EXPECT_FALSE(contains(bounded.lists[tile], special)) << "the tile's depth bounds should exclude the light";
    EXPECT_TRUE(contains(nearToFar.lists[tile], special)) << "nearToFar must list a light in front of the surface";
}

TEST_F(LightGridTest, AViewInARectangleOfALargerTargetReadsItsOwnPixels) {
    // A 200x150 view drawn at (60, 50) in a 320x240 target, built with that depth origin, lists what the same view
    // drawn into a target of its own lists (the same pixels, shifted by whole pixels).
    SceneDepth sd("synthetic:objects=400,meshes=8,seed=1");
    Rng rng(11);
    const View v = randomView(rng, sd.scene(), 200, 150, kInside);
    DepthTarget alone, large;
    sd.draw(v, alone, 0);
    LightSet set;
    set.upload(randomLights(rng, sd.scene(), 256, 0.3), sd.anchor());
    std::string why;
    LightGrid grid;
    ASSERT_TRUE(grid.create(why)) << why;
    const GridLists a = buildAndRead(grid, sd, alone, set, false, 1);
    large.create(320, 240);
    sd.drawInto(v, large, glm::ivec2(60, 50), 2);
    const GridLists b = buildAndRead(grid, sd, large, set, false, 2, glm::ivec2(60, 50));
    EXPECT_GT(a.stats.indexCount, 0u);
    EXPECT_EQ(a.lists, b.lists);
}

TEST_F(LightGridTest, DrawShadersFindTheirTileAndTheHeatColours) {
    // glsl/tests/light_grid_lookup.comp includes light_grid.glsl as a draw shader does: breachTileLights for every
    // pixel of a 257x131 view (17 x 9 tiles, partial ones at the right and top) and breachHeatColor for 0..299.
    SceneDepth sd("synthetic:objects=400,meshes=8,seed=1");
    Rng rng(3);
    const View v = randomView(rng, sd.scene(), 257, 131, kInside);
    DepthTarget target;
    sd.draw(v, target, 0);
    LightSet set;
    set.upload(randomLights(rng, sd.scene(), 256, 0.3), sd.anchor());
    std::string why;
    LightGrid grid;
    ASSERT_TRUE(grid.create(why)) << why;
    const GridLists g = buildAndRead(grid, sd, target, set, false, 1);
    std::vector<glm::uvec2> tiles;
    std::vector<uint32_t> indices;
    grid.readBack(tiles, indices);

    gl::Program program = gl::buildProgram({{GL_COMPUTE_SHADER, "tests/light_grid_lookup.comp"}}, {}, why);
    ASSERT_TRUE(program) << why;
    const uint32_t pixels = v.width * v.height, colours = 300;
    gl::Buffer out = gl::createBuffer();
    glNamedBufferStorage(out.get(), GLsizeiptr((pixels * 3 + colours * 3) * 4), nullptr, GL_DYNAMIC_STORAGE_BIT);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestOutputBinding, out.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightBinding, set.buffer.get());
    grid.bindForDraw();
    sd.view().bindUniforms();
    glUseProgram(program.get());
    glUniform1ui(gpu::kLocTestCount, pixels);
    glDispatchCompute((pixels + colours + 63) / 64, 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glUseProgram(0);
    std::vector<uint32_t> words(pixels * 3 + colours * 3);
    glGetNamedBufferSubData(out.get(), 0, GLsizeiptr(words.size() * 4), words.data());
    const uint32_t T = gpu::kLightTileSize;
    for (uint32_t y = 0; y < v.height; ++y)
        for (uint32_t x = 0; x < v.width; ++x) {
            const size_t p = size_t(y) * v.width + x, t = size_t(y / T) * grid.tilesX() + x / T;
            const uint32_t* w = &words[p * 3];
            ASSERT_EQ(w[0], tiles[t].x) << x << "," << y;
            ASSERT_EQ(w[1], tiles[t].y) << x << "," << y;
            ASSERT_EQ(w[2], tiles[t].y ? g.lists[t][0] : ~0u) << x << "," << y;
        }
    auto colour = [&](uint32_t n) {
        glm::vec3 c;
        std::memcpy(&c, &words[pixels * 3 + n * 3], 12);
        return c;
    };
    auto luma = [](glm::vec3 c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; };
    EXPECT_EQ(colour(0), glm::vec3(0.0f));
    for (uint32_t n = 2; n <= 64; ++n) EXPECT_GT(luma(colour(n)), luma(colour(n - 1))) << n << " lights";
    EXPECT_GT(luma(colour(1)), 0.0f);
    for (uint32_t n = 65; n < gpu::kMaxLightsPerTile; ++n) EXPECT_EQ(colour(n), colour(64)) << n << " lights";
    const glm::vec3 atLimit = colour(gpu::kMaxLightsPerTile);
    EXPECT_EQ(atLimit, glm::vec3(0.0f, 1.0f, 1.0f));
    for (uint32_t n = 1; n < gpu::kMaxLightsPerTile; ++n) EXPECT_GT(glm::length(colour(n) - atLimit), 0.3f) << n;
}

TEST_F(LightGridTest, LeavesTheCallersProgramAndMeasuresTheBuild) {
    // The pass restores the program binding through gl::StateScope (it binds buffers and the depth unit, the
    // library's binding points); timings of the pass at 1280x720 and the buffers' memory for tests/README.md.
    SceneDepth sd("synthetic:objects=2000,meshes=10,seed=1");
    View v;
    std::string why;
    ASSERT_TRUE(makeViewFromArgument("gltf", sd.scene(), 1280, 720, v, why)) << why;
    DepthTarget target;
    sd.draw(v, target, 0);
    gl::Program caller = gl::buildProgram({{GL_COMPUTE_SHADER, "tests/light_grid_lookup.comp"}}, {}, why);
    ASSERT_TRUE(caller) << why;
    LightGrid grid;
    ASSERT_TRUE(grid.create(why)) << why;
    uint64_t frame = 1;
    const std::pair<size_t, double> counts[] = {{20, 1.0}, {256, 0.3}, {4096, 0.05}};
    for (auto [n, rmax] : counts) {
        Rng rng(n);
        LightSet set;
        set.upload(randomLights(rng, sd.scene(), n, rmax), sd.anchor());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightBinding, set.buffer.get());
        sd.view().bindUniforms();
        // CPU wall time around the build with glFinish on both sides: llvmpipe's timer queries do not time compute
        // dispatches (0 through EGL).
        std::vector<double> wallMs;
        for (int run = 0; run < 6; ++run) {
            glUseProgram(caller.get());
            glFinish();
            const auto t0 = std::chrono::steady_clock::now();
            grid.build(target.depth.get(), set.count(), false, v, frame++);
            glFinish();
            const double wall =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            GLint program = 0;
            glGetIntegerv(GL_CURRENT_PROGRAM, &program);
            EXPECT_EQ(GLuint(program), caller.get());
            if (run == 0) continue; // warm-up (shader compile on first use)
            wallMs.push_back(wall);
        }
        glUseProgram(0);
        std::sort(wallMs.begin(), wallMs.end());
        const gpu::LightGridStats s = grid.lastStats(true);
        EXPECT_EQ(s.droppedLights, 0u);
        std::printf("1280x720, %zu lights: build %.1f ms (median of 5, min %.1f, max %.1f); %u indices (%.2f per "
                    "tile), max %u in a tile\n",
                    n, wallMs[2], wallMs[0], wallMs[4], s.indexCount, double(s.indexCount) / grid.tileCount(),
                    s.maxTileLights);
    }
    for (auto [w, h] : {std::pair<uint32_t, uint32_t>{1920, 1080}, {3840, 2160}}) {
        LightGrid g;
        g.resize(w, h);
        std::printf("%ux%u: %u tiles; tile records %llu bytes, index list %llu bytes (%u per tile), worst case "
                    "(every tile at its limit) %llu bytes\n",
                    w, h, g.tileCount(), (unsigned long long)g.tileBytes(), (unsigned long long)g.indexBytes(),
                    LightGrid::kDefaultAverageLightsPerTile,
                    (unsigned long long)(uint64_t(g.tileCount()) * gpu::kMaxLightsPerTile * 4));
    }
}
