// Object transform upload through the persistent ring; infos at creation and on finiteness changes.
#include "breach/resources/object_buffer.h"

#include "breach/gl/diagnostics.h"
#include "breach/gl/shader.h"
#include "breach/scene/object_transforms.h"
#include "shared/constants.h"

#include <algorithm>
#include <atomic>
#include <cstring>

namespace breach {

static_assert(sizeof(gpu::ObjectTransform) == kTransformBytes, "packTransforms writes gpu::ObjectTransform");

bool makeObjectTransform(const AffineTransform& world, const glm::dvec3& anchor, gpu::ObjectTransform& out) {
    uint8_t finite = 0;
    packTransformsScalar(&world, 1, anchor, &out.row0.x, &finite);
    return finite != 0;
}

std::string undrawableWarning(size_t objects) {
    return std::to_string(objects) + " object(s) have non-finite transforms (NaN, Inf or beyond float range) and are "
                                     "not drawn";
}

// The flags of object i with its finiteness: the fixed ones kept, kObjectSkip where the transform is not finite.
static uint32_t flagsFor(const gpu::ObjectInfo& info, bool finite) {
    return (info.flags & ~gpu::kObjectSkip) | (finite ? 0u : gpu::kObjectSkip);
}

bool ObjectBuffer::create(const World& world, std::vector<gpu::ObjectInfo> infos, platform::TaskPool* pool,
                          std::string& why) {
    count_ = uint32_t(world.objectCount());
    pool_ = pool;
    scatter_ = gl::buildProgram({{GL_COMPUTE_SHADER, "object_scatter.comp"}}, {}, why);
    if (!scatter_) return false;
    info_ = std::move(infos);
    info_.resize(count_);
    for (gpu::ObjectInfo& info : info_) info.flags = flagsFor(info, true);
    finite_.assign(count_, 1);
    transforms_ = gl::createBuffer();
    glNamedBufferStorage(transforms_.get(), GLsizeiptr(std::max<size_t>(1, count_) * sizeof(gpu::ObjectTransform)),
                         nullptr, 0);
    infos_ = gl::createBuffer();
    glNamedBufferStorage(infos_.get(), GLsizeiptr(std::max<size_t>(1, count_) * sizeof(gpu::ObjectInfo)),
                         count_ ? info_.data() : nullptr, GL_DYNAMIC_STORAGE_BIT);
    first_ = true;
    skipped_ = 0;
    return true;
}

void ObjectBuffer::writeFlags(uint32_t first, uint32_t end) {
    for (uint32_t i = first; i < end; ++i) info_[i].flags = flagsFor(info_[i], finite_[i] != 0);
    glNamedBufferSubData(infos_.get(), GLintptr(first * sizeof(gpu::ObjectInfo)),
                         GLsizeiptr((end - first) * sizeof(gpu::ObjectInfo)), info_.data() + first);
}

uint32_t ObjectBuffer::upload(const World& world, const glm::dvec3& anchor) {
    const std::vector<uint32_t>& changed = world.changed();
    bool full = first_ || anchor != anchor_ || world.allChanged() || changed.size() * 10 >= size_t(count_) * 8;
    anchor_ = anchor;
    size_t n = full ? count_ : changed.size();
    if (n == 0 || count_ == 0) return 0;
    size_t need = full ? n * sizeof(gpu::ObjectTransform) : n * sizeof(gpu::ObjectUpdate);
    uint8_t* dst = ring_.begin(need);
    size_t sliceOffset = ring_.sliceOffset();
    if (full) {
        // Sequential streaming writes, one contiguous part per thread. Each part also finds the objects whose
        // finiteness changed (their flags are the only part of ObjectInfo that ever changes).
        std::atomic<size_t> bad{0};
        std::atomic<uint32_t> lo{count_}, hi{0};
        float* out = reinterpret_cast<float*>(dst);
        const AffineTransform* src = world.affine();
        scratch_.resize(count_);
        const auto part = [&](size_t b, size_t e) {
            bad += packTransforms(src + b, e - b, anchor_, out + b * kTransformFloats, scratch_.data() + b);
            if (std::memcmp(scratch_.data() + b, finite_.data() + b, e - b) == 0) return;
            size_t first = b, last = e;
            while (scratch_[first] == finite_[first]) ++first;
            while (scratch_[last - 1] == finite_[last - 1]) --last;
            uint32_t l = lo.load(), h = hi.load();
            while (uint32_t(first) < l && !lo.compare_exchange_weak(l, uint32_t(first))) {}
            while (uint32_t(last) > h && !hi.compare_exchange_weak(h, uint32_t(last))) {}
        };
        lastThreads_ = platform::parallelFor(pool_, n, platform::kUploadMinPerThread, part);
        finite_.swap(scratch_);
        skipped_ = uint32_t(bad.load());
        if (lo.load() < hi.load()) writeFlags(lo.load(), hi.load());
        glCopyNamedBufferSubData(ring_.buffer(), transforms_.get(), GLintptr(sliceOffset), 0,
                                 GLsizeiptr(n * sizeof(gpu::ObjectTransform)));
    } else {
        auto* up = reinterpret_cast<gpu::ObjectUpdate*>(dst);
        for (size_t k = 0; k < n; ++k) {
            uint32_t i = changed[k];
            gpu::ObjectUpdate u;
            const bool ok = makeObjectTransform(world.affine()[i], anchor_, u.transform);
            u.target = glm::uvec4(i, flagsFor(info_[i], ok), 0u, 0u);
            std::memcpy(&up[k], &u, sizeof u); // one sequential write per update into the mapped slice
            if (finite_[i] != uint8_t(ok)) {
                skipped_ += ok ? uint32_t(-1) : 1u;
                finite_[i] = uint8_t(ok);
                info_[i].flags = u.target.y; // the scatter pass writes it on the GPU
            }
        }
        GLint previous = 0; // the scene update is a pass too: it leaves the caller's program bound
        glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
        glUseProgram(scatter_.get());
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, gpu::kUpdateBinding, ring_.buffer(), GLintptr(sliceOffset),
                          GLsizeiptr(n * sizeof(gpu::ObjectUpdate)));
        bind();
        glUniform1ui(gpu::kLocUpdateCount, uint32_t(n));
        glDispatchCompute(GLuint((n + gpu::kScatterGroupSize - 1) / gpu::kScatterGroupSize), 1, 1);
        glUseProgram(GLuint(previous));
    }
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    ring_.end(need);
    first_ = false;
    if (skipped_ > 0 && !warned_) {
        warn(undrawableWarning(std::max<size_t>(skipped_, world.undrawableCount())));
        warned_ = true;
    }
    return uint32_t(n);
}

void ObjectBuffer::bind() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kObjectBinding, transforms_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kObjectInfoBinding, infos_.get());
}

} // namespace breach
