#include "before_frame.h"

#include "breach/gl/loader.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <thread>

namespace bench {

BeforeFrameWork::BeforeFrameWork(const VariantSpec& v, size_t objects)
    : what_(v.beforeFrame), gapMs_(v.gapMs), objects_(objects) {
    ringWrite_ = what_ == BeforeFrame::SpinRingWrites || what_ == BeforeFrame::SpinRingWritesCopy ||
                 what_ == BeforeFrame::SpinRingWritesCopyFence;
    ringCopy_ = what_ == BeforeFrame::SpinRingWritesCopy || what_ == BeforeFrame::SpinRingCopy ||
                what_ == BeforeFrame::SpinRingWritesCopyFence;
    ringFence_ = what_ == BeforeFrame::SpinRingWritesCopyFence;
    if (what_ == BeforeFrame::SpinTraffic || ringWrite_) {
        trafficPool_ = breach::platform::TaskPool::forObjects(objects, v.options.uploadThreads, breach::lingerNs(v.options));
        trafficSrc_.assign(objects * 64, 1);
        trafficDst_.assign(objects * 48, 0);
    }
    if (ringWrite_ || ringCopy_) {
        const GLsizeiptr bytes = GLsizeiptr(std::max<size_t>(1, objects) * 48);
        const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
        glCreateBuffers(1, &ring_);
        glNamedBufferStorage(ring_, bytes, nullptr, flags | GL_CLIENT_STORAGE_BIT); // StreamRing's flags
        mapped_ = static_cast<uint8_t*>(glMapNamedBufferRange(ring_, 0, bytes, flags));
        glCreateBuffers(1, &device_);
        glNamedBufferStorage(device_, bytes, nullptr, 0);
    }
}

BeforeFrameWork::~BeforeFrameWork() {
    if (fence_) glDeleteSync(fence_);
    if (ring_) {
        glUnmapNamedBuffer(ring_);
        glDeleteBuffers(1, &ring_);
        glDeleteBuffers(1, &device_);
    }
}

void BeforeFrameWork::run(bool profiling) {
    gap();
    if (trafficPool_) traffic();
    if (ringCopy_ && ring_) copy(profiling);
}

void BeforeFrameWork::gap() const {
    if (!gapMs_ || what_ == BeforeFrame::Nothing) return;
    if (what_ == BeforeFrame::Sleep) {
        std::this_thread::sleep_for(std::chrono::milliseconds(gapMs_));
        return;
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(gapMs_);
    while (std::chrono::steady_clock::now() < until) {}
}

void BeforeFrameWork::traffic() {
    uint8_t* dst = ringWrite_ && mapped_ ? mapped_ : trafficDst_.data();
    const uint8_t* src = trafficSrc_.data();
    trafficPool_->parallelFor(objects_, breach::platform::kUploadMinPerThread, [&](size_t b, size_t e) {
        for (size_t i = b; i < e; ++i) std::memcpy(dst + i * 48, src + i * 64, 48);
    });
}

void BeforeFrameWork::copy(bool profiling) {
    if (profiling) breach::gl::setCallProfiling(false); // not one of the frame's calls
    glCopyNamedBufferSubData(ring_, device_, 0, 0, GLsizeiptr(objects_ * 48));
    if (ringFence_) { // what ObjectBuffer::upload and StreamRing::end issue after the copy
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        if (fence_) glDeleteSync(fence_);
        fence_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    }
    if (profiling) breach::gl::setCallProfiling(true);
}

} // namespace bench
