// GPU culling passes and their per-view buffers.
#include "breach/render/gpu_cull.h"

#include "breach/gl/shader.h"
#include "breach/gl/state_scope.h"
#include "breach/resources/stream_ring.h"
#include "shared/constants.h"

namespace breach {

namespace {
void storage(gl::Buffer& b, size_t bytes, const void* data, GLbitfield flags) {
    b = gl::createBuffer();
    glNamedBufferStorage(b.get(), GLsizeiptr(std::max<size_t>(bytes, 16)), data, flags);
}
} // namespace

CullOutputs::~CullOutputs() {
    if (mapped_) glUnmapNamedBuffer(readback_.get());
}

void CullOutputs::ensure(const GpuScene& scene, bool ownList) {
    if (scene_ == &scene && slotCount_ == scene.slotCount() && bool(ownList_) == ownList) return;
    drainPending(); // the frames culled with the old layout keep their counters
    if (mapped_) glUnmapNamedBuffer(readback_.get());
    mapped_ = nullptr;
    nextReadback_ = 0;
    scene_ = &scene;
    slotCount_ = scene.slotCount();
    const size_t slots = slotCount_, groups = scene.groupCount();
    if (ownList) {
        storage(ownList_, slots * 4, nullptr, GL_DYNAMIC_STORAGE_BIT);
        glCopyNamedBufferSubData(scene.cullList(), ownList_.get(), 0, 0, GLsizeiptr(slots * 4));
    } else {
        ownList_.reset();
    }
    storage(slotRank_, slots * 4, nullptr, 0);
    storage(groupCount_, groups * 4, nullptr, 0);
    storage(groupOffset_, groups * 4, nullptr, 0);
    storage(commands_, slots * sizeof(gpu::DrawCommand), nullptr, 0);
    storage(drawCounts_, gpu::kMaxBuckets * 4, nullptr, 0);
    storage(stats_, sizeof(gpu::CullStats), nullptr, 0);
    const GLbitfield rb = GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    storage(readback_, sizeof(gpu::CullStats) * kReadbackSlots, nullptr, rb);
    mapped_ = static_cast<const gpu::CullStats*>(
        glMapNamedBufferRange(readback_.get(), 0, GLsizeiptr(sizeof(gpu::CullStats) * kReadbackSlots), rb));
}

void CullOutputs::drainPending() {
    for (CullCounters& c : GpuCuller::collect(*this, true)) ready_.push_back(c);
    // A caller that never collects (it only draws) must not grow this without bound: the newest frames stay.
    constexpr size_t kMaxReady = 256;
    if (ready_.size() > kMaxReady) ready_.erase(ready_.begin(), ready_.end() - long(kMaxReady));
}

void CullOutputs::reorderBucket(const CullBucket& b, const std::vector<uint32_t>& objects) {
    if (ownList_ && objects.size() == b.objectCount)
        glNamedBufferSubData(ownList_.get(), GLintptr(b.firstSlot) * 4, GLsizeiptr(objects.size() * 4), objects.data());
}

bool GpuCuller::create(bool directWrite, bool occlusion, std::string& why) {
    directWrite_ = directWrite;
    cull_ = gl::buildProgram({{GL_COMPUTE_SHADER, "cull.comp"}}, {}, why);
    if (!cull_) return false;
    if (occlusion) {
        cullOcclusion_ = gl::buildProgram({{GL_COMPUTE_SHADER, "cull.comp"}}, {{"CULL_OCCLUSION", "1"}}, why);
        if (!cullOcclusion_) return false;
    }
    scan_ = gl::buildProgram({{GL_COMPUTE_SHADER, "cull_scan.comp"}}, {}, why);
    if (!scan_) return false;
    write_ = gl::buildProgram({{GL_COMPUTE_SHADER, "cull_write.comp"}}, {}, why);
    return bool(write_);
}

void GpuCuller::dispatch(const GpuScene& scene, CullOutputs& out, bool cull, float lodErrorPx, uint64_t frame,
                         const OcclusionPhase* occlusion) const {
    const GLuint slotCount = scene.slotCount(), groups = scene.groupCount();
    const GLuint bucketCount = GLuint(scene.buckets().size());
    if (slotCount == 0) return;
    const uint32_t zero = 0;
    if (occlusion && occlusion->late && occlusion->early)
        glCopyNamedBufferSubData(occlusion->early->stats_.get(), out.stats_.get(), 0, 0, sizeof(gpu::CullStats));
    else
        glClearNamedBufferData(out.stats_.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCullListBinding, out.list(scene));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kSlotPrefixBinding, out.slotRank_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kGroupCountBinding, out.groupCount_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kGroupOffsetBinding, out.groupOffset_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCommandBinding, out.commands_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDrawCountBinding, out.drawCounts_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kStatsBinding, out.stats_.get());

    gl::StateScope state; // the program binding is the caller's again afterwards
    state.useProgram(occlusion ? cullOcclusion_.get() : cull_.get());
    glUniform1ui(gpu::kLocSlotCount, slotCount);
    glUniform1ui(gpu::kLocCullEnabled, cull || occlusion ? 1u : 0u);
    glUniform1ui(gpu::kLocDirectWrite, directWrite_ ? 1u : 0u);
    glUniform1f(gpu::kLocLodErrorPx, lodErrorPx);
    if (occlusion) {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kHistoryBinding, occlusion->history);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kHistoryOutBinding, occlusion->historyOut);
        glUniform1ui(gpu::kLocCullPhase, occlusion->late ? gpu::kCullPhaseLate : gpu::kCullPhaseEarly);
        glUniform1ui(gpu::kLocBlendFirstSlot, occlusion->blendFirstSlot);
        const bool hiz = occlusion->late && occlusion->pyramid && occlusion->pyramidLevels > 0;
        glUniform1i(gpu::kLocHizLevels, hiz ? GLint(occlusion->pyramidLevels) : 0);
        // A texture is bound at the unit in every phase (the sampler must name a complete texture); read only late.
        glBindTextureUnit(GLuint(gpu::kHizPyramidUnit), occlusion->pyramid);
    }
    glDispatchCompute(groups, 1, 1);
    if (occlusion) glBindTextureUnit(GLuint(gpu::kHizPyramidUnit), 0);

    if (!directWrite_) {
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        state.useProgram(scan_.get());
        glUniform1ui(gpu::kLocBucketCount, bucketCount);
        glDispatchCompute(1, 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        state.useProgram(write_.get());
        glUniform1ui(gpu::kLocSlotCount, slotCount);
        glUniform1ui(gpu::kLocBucketCount, bucketCount);
        glDispatchCompute(groups, 1, 1);
    }
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    if (occlusion && !occlusion->late) return; // the late phase reads the counters back, early's included

    // Counters to the readback ring; a fence says when they are there. Never overwrite an unread slot: the oldest
    // frames are read now and kept for the caller's next collect.
    if (out.pending_.size() >= size_t(CullOutputs::kReadbackSlots)) out.drainPending();
    int slot = out.nextReadback_;
    out.nextReadback_ = (out.nextReadback_ + 1) % CullOutputs::kReadbackSlots;
    glCopyNamedBufferSubData(out.stats_.get(), out.readback_.get(), 0, GLintptr(slot * sizeof(gpu::CullStats)),
                             sizeof(gpu::CullStats));
    CullOutputs::Pending p{frame, slot, gl::Fence()};
    p.fence.insert();
    out.pending_.push_back(std::move(p));
}

std::vector<CullCounters> GpuCuller::collect(CullOutputs& out, bool wait) {
    std::vector<CullCounters> result;
    result.swap(out.ready_);
    while (!out.pending_.empty()) {
        CullOutputs::Pending& p = out.pending_.front();
        if (wait) {
            if (!waitFence(p.fence.get(), StreamRing::kWaitNs, "cull counters readback")) break;
        } else {
            GLenum r = glClientWaitSync(p.fence.get(), 0, 0);
            if (r != GL_ALREADY_SIGNALED && r != GL_CONDITION_SATISFIED) break;
        }
        result.push_back({p.frame, out.mapped_[p.slot]});
        out.pending_.pop_front();
    }
    return result;
}

} // namespace breach
