// Forward+ light grid: the per-view buffers, the culling dispatch and its late counters.
#include "breach/render/light_grid.h"

#include "breach/gl/shader.h"
#include "breach/gl/state_scope.h"
#include "breach/resources/stream_ring.h"
#include "shared/constants.h"

#include <algorithm>

namespace breach {

namespace {
gl::Buffer storage(size_t bytes, GLbitfield flags) {
    gl::Buffer b = gl::createBuffer();
    glNamedBufferStorage(b.get(), GLsizeiptr(std::max<size_t>(bytes, 16)), nullptr, flags);
    return b;
}
// Finished frames kept for collect() when nobody asks (a caller that only wants lastStats()).
constexpr size_t kMaxFinished = 64;
} // namespace

LightGrid::~LightGrid() {
    if (mapped_) glUnmapNamedBuffer(readback_.get());
}

bool LightGrid::create(std::string& why) {
    program_ = gl::buildProgram({{GL_COMPUTE_SHADER, "light_cull.comp"}}, {}, why);
    if (!program_) return false;
    sampler_ = gl::createDepthFetchSampler();
    stats_ = storage(sizeof(StatsBlock), 0);
    const GLbitfield rb = GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    readback_ = storage(sizeof(StatsBlock) * kReadbackSlots, rb);
    mapped_ = static_cast<const StatsBlock*>(
        glMapNamedBufferRange(readback_.get(), 0, GLsizeiptr(sizeof(StatsBlock) * kReadbackSlots), rb));
    return mapped_ != nullptr;
}

void LightGrid::setBudget(uint32_t averagePerTile, bool grow) {
    averagePerTile_ = std::clamp<uint32_t>(averagePerTile, 1, gpu::kMaxLightsPerTile);
    grow_ = grow;
}

void LightGrid::allocateIndices(uint32_t capacity) {
    capacity_ = std::max<uint32_t>(capacity, 1);
    indices_ = storage(size_t(capacity_) * 4, 0);
}

void LightGrid::resize(uint32_t width, uint32_t height) {
    width_ = std::max<uint32_t>(width, 1);
    height_ = std::max<uint32_t>(height, 1);
    tilesX_ = (width_ + gpu::kLightTileSize - 1) / gpu::kLightTileSize;
    tilesY_ = (height_ + gpu::kLightTileSize - 1) / gpu::kLightTileSize;
    tiles_ = storage(size_t(tileCount()) * 8, 0);
    // Zero counts until the first build, so a draw that reads the grid early shades with no lights.
    const uint32_t zero = 0;
    glClearNamedBufferData(tiles_.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    allocateIndices(tileCount() * averagePerTile_);
    poll(true); // frames built at the old size keep their counters (the readback ring itself stays)
    nextReadback_ = 0;
    last_ = {};
    requestedSeen_ = 0;
}

void LightGrid::build(GLuint depthTexture, uint32_t lightCount, bool nearToFar, const View& view, uint64_t frame,
                      glm::ivec2 depthOrigin) {
    if (!program_) return;
    if (view.width != width_ || view.height != height_ || !tiles_) resize(view.width, view.height);
    poll(false);
    if (grow_ && requestedSeen_ > capacity_) {
        // The most a frame can ask for is every tile at its limit; grow with a quarter of headroom, never shrink.
        const uint64_t most = uint64_t(tileCount()) * gpu::kMaxLightsPerTile;
        allocateIndices(uint32_t(std::min<uint64_t>(most, uint64_t(requestedSeen_) * 5 / 4 + 1)));
    }
    requestedSeen_ = 0;

    const uint32_t zero = 0;
    glClearNamedBufferData(stats_.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightTileBinding, tiles_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightIndexBinding, indices_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightStatsBinding, stats_.get());
    glBindTextureUnit(GLuint(gpu::kLightDepthUnit), depthTexture);
    glBindSampler(GLuint(gpu::kLightDepthUnit), sampler_.get());

    // The tile's box in view space comes from the inverse projection (double, then float), the light centre in
    // view space from the rotation; the side and depth planes from ViewData.viewProj in the shader.
    const glm::mat4 viewFromClip(glm::inverse(view.projection));
    const glm::mat4 viewFromWorld(view.rotation);
    gl::StateScope state; // the program binding is the caller's again afterwards
    state.useProgram(program_.get());
    glUniform1ui(gpu::kLocLightCount, lightCount);
    glUniform1ui(gpu::kLocLightNearToFar, nearToFar ? 1u : 0u);
    glUniform1ui(gpu::kLocLightBudget, capacity_);
    glUniform2i(gpu::kLocLightDepthOrigin, depthOrigin.x, depthOrigin.y);
    glUniformMatrix4fv(gpu::kLocLightViewFromClip, 1, GL_FALSE, &viewFromClip[0][0]);
    glUniformMatrix4fv(gpu::kLocLightViewFromWorld, 1, GL_FALSE, &viewFromWorld[0][0]);
    glDispatchCompute(tilesX_, tilesY_, 1);
    // Draw shaders read the lists as storage buffers; the counter copy below and tests' reads are buffer updates.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);

    // Counters to the readback ring; a fence says when they are there. Never overwrite an unread slot.
    if (pending_.size() >= size_t(kReadbackSlots)) poll(true);
    const int slot = nextReadback_;
    nextReadback_ = (nextReadback_ + 1) % kReadbackSlots;
    glCopyNamedBufferSubData(stats_.get(), readback_.get(), 0, GLintptr(slot * sizeof(StatsBlock)),
                             sizeof(StatsBlock));
    Pending p{frame, slot, gl::Fence()};
    p.fence.insert();
    pending_.push_back(std::move(p));
}

void LightGrid::bindForDraw() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightTileBinding, tiles_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kLightIndexBinding, indices_.get());
}

void LightGrid::poll(bool wait) {
    while (!pending_.empty()) {
        Pending& p = pending_.front();
        if (wait) {
            if (!waitFence(p.fence.get(), StreamRing::kWaitNs, "light grid counters readback")) break;
        } else {
            const GLenum r = glClientWaitSync(p.fence.get(), 0, 0);
            if (r != GL_ALREADY_SIGNALED && r != GL_CONDITION_SATISFIED) break;
        }
        const StatsBlock& b = mapped_[p.slot];
        finished_.push_back({p.frame, b.stats, b.requested});
        if (finished_.size() > kMaxFinished) finished_.erase(finished_.begin());
        last_ = b.stats;
        requestedSeen_ = std::max(requestedSeen_, b.requested);
        pending_.pop_front();
    }
}

gpu::LightGridStats LightGrid::lastStats(bool wait) {
    poll(wait);
    return last_;
}

std::vector<LightGridCounters> LightGrid::collect(bool wait) {
    poll(wait);
    std::vector<LightGridCounters> out;
    out.swap(finished_);
    return out;
}

void LightGrid::readBack(std::vector<glm::uvec2>& tiles, std::vector<uint32_t>& indices) const {
    tiles.assign(tileCount(), glm::uvec2(0));
    indices.assign(capacity_, 0u);
    if (!tiles_) return;
    glGetNamedBufferSubData(tiles_.get(), 0, GLsizeiptr(tiles.size() * 8), tiles.data());
    glGetNamedBufferSubData(indices_.get(), 0, GLsizeiptr(indices.size() * 4), indices.data());
}

} // namespace breach
