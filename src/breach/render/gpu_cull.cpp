// GPU culling passes and their buffers.
#include "breach/render/gpu_cull.h"

#include "breach/gl/shader.h"
#include "shared/constants.h"

namespace breach {

namespace {
uint32_t padToGroup(uint32_t n) { return (n + gpu::kCullGroupSize - 1) / gpu::kCullGroupSize * gpu::kCullGroupSize; }

void storage(gl::Buffer& b, size_t bytes, const void* data, GLbitfield flags) {
    b = gl::createBuffer();
    glNamedBufferStorage(b.get(), GLsizeiptr(std::max<size_t>(bytes, 16)), data, flags);
}
} // namespace

GpuCuller::~GpuCuller() {
    if (mapped_) glUnmapNamedBuffer(readback_.get());
}

bool GpuCuller::create(const std::array<std::vector<uint32_t>, kBucketCount>& bucketObjects, bool directWrite,
                       std::string& why) {
    directWrite_ = directWrite;
    cull_ = gl::buildProgram({{GL_COMPUTE_SHADER, "cull.comp"}}, {}, why);
    if (!cull_) return false;
    scan_ = gl::buildProgram({{GL_COMPUTE_SHADER, "cull_scan.comp"}}, {}, why);
    if (!scan_) return false;
    write_ = gl::buildProgram({{GL_COMPUTE_SHADER, "cull_write.comp"}}, {}, why);
    if (!write_) return false;

    // Only buckets the scene has get slots, passes and draws.
    buckets_.clear();
    std::vector<uint32_t> list;
    for (size_t b = 0; b < kBucketCount; ++b) {
        const auto& objs = bucketObjects[b];
        if (objs.empty()) continue;
        CullBucket cb;
        cb.bucket = Bucket(b);
        cb.firstSlot = uint32_t(list.size());
        cb.objectCount = uint32_t(objs.size());
        cb.slotCount = padToGroup(cb.objectCount);
        list.insert(list.end(), objs.begin(), objs.end());
        list.resize(cb.firstSlot + cb.slotCount, gpu::kNoObject);
        buckets_.push_back(cb);
    }
    slotCount_ = uint32_t(list.size());
    groupCount_ = slotCount_ / gpu::kCullGroupSize;
    storage(cullList_, list.size() * 4, list.data(), GL_DYNAMIC_STORAGE_BIT);
    storage(slotRank_, list.size() * 4, nullptr, 0);
    storage(groupCount_buf_, size_t(groupCount_) * 4, nullptr, 0);
    storage(groupOffset_, size_t(groupCount_) * 4, nullptr, 0);
    storage(commands_, list.size() * sizeof(gpu::DrawCommand), nullptr, 0);
    storage(drawCounts_, gpu::kMaxBuckets * 4, nullptr, 0);
    storage(stats_, sizeof(gpu::CullStats), nullptr, 0);
    const GLbitfield rb = GL_MAP_READ_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    storage(readback_, sizeof(gpu::CullStats) * kReadbackSlots, nullptr, rb);
    mapped_ = static_cast<const gpu::CullStats*>(
        glMapNamedBufferRange(readback_.get(), 0, GLsizeiptr(sizeof(gpu::CullStats) * kReadbackSlots), rb));
    return true;
}

void GpuCuller::reorderBucket(Bucket b, const std::vector<uint32_t>& objects) {
    for (const CullBucket& cb : buckets_)
        if (cb.bucket == b && objects.size() == cb.objectCount)
            glNamedBufferSubData(cullList_.get(), GLintptr(cb.firstSlot) * 4, GLsizeiptr(objects.size() * 4),
                                 objects.data());
}

void GpuCuller::dispatch(bool cull, uint64_t frame) {
    if (slotCount_ == 0) return;
    const uint32_t zero = 0;
    glClearNamedBufferData(stats_.get(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCullListBinding, cullList_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kSlotPrefixBinding, slotRank_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kGroupCountBinding, groupCount_buf_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kGroupOffsetBinding, groupOffset_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCommandBinding, commands_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDrawCountBinding, drawCounts_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kStatsBinding, stats_.get());

    glUseProgram(cull_.get());
    glUniform1ui(0, slotCount_);
    glUniform1ui(1, cull ? 1u : 0u);
    glUniform1ui(2, directWrite_ ? 1u : 0u);
    glDispatchCompute(groupCount_, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);

    if (!directWrite_) {
        glm::uvec4 table[gpu::kMaxBuckets]{};
        for (size_t i = 0; i < buckets_.size(); ++i)
            table[i] = glm::uvec4(buckets_[i].firstSlot / gpu::kCullGroupSize, buckets_[i].slotCount / gpu::kCullGroupSize,
                                  buckets_[i].objectCount, buckets_[i].firstSlot);
        glUseProgram(scan_.get());
        glUniform1ui(0, uint32_t(buckets_.size()));
        glUniform4uiv(1, GLsizei(gpu::kMaxBuckets), &table[0].x);
        glDispatchCompute(1, 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        glUseProgram(write_.get());
        glUniform1ui(0, slotCount_);
        glUniform1ui(1, uint32_t(buckets_.size()));
        glUniform4uiv(2, GLsizei(gpu::kMaxBuckets), &table[0].x);
        glDispatchCompute(groupCount_, 1, 1);
    }
    glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);

    // Counters to the readback ring; a fence says when they are there.
    int slot = nextReadback_;
    nextReadback_ = (nextReadback_ + 1) % kReadbackSlots;
    if (pending_.size() >= size_t(kReadbackSlots)) collect(true); // never overwrite an unread slot
    glCopyNamedBufferSubData(stats_.get(), readback_.get(), 0, GLintptr(slot * sizeof(gpu::CullStats)),
                             sizeof(gpu::CullStats));
    Pending p{frame, slot, gl::Fence()};
    p.fence.insert();
    pending_.push_back(std::move(p));
}

std::vector<CullCounters> GpuCuller::collect(bool wait) {
    std::vector<CullCounters> out;
    while (!pending_.empty()) {
        Pending& p = pending_.front();
        GLenum r = glClientWaitSync(p.fence.get(), wait ? GL_SYNC_FLUSH_COMMANDS_BIT : 0,
                                    wait ? GLuint64(10) * 1000000000ull : 0);
        if (r != GL_ALREADY_SIGNALED && r != GL_CONDITION_SATISFIED) break;
        out.push_back({p.frame, mapped_[p.slot]});
        pending_.pop_front();
    }
    return out;
}

} // namespace breach
