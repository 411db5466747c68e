// Fenced persistent ring.
#include "breach/resources/stream_ring.h"

#include "breach/gl/diagnostics.h"

#include <algorithm>

namespace breach {

bool waitFence(GLsync fence, uint64_t timeoutNs, const char* what, uint64_t* timeouts) {
    if (!fence) return true;
    // A frame the GPU has not finished after several tries means a hung or lost context; carrying on then would
    // overwrite memory the GPU may still read, so it is said, not hidden.
    constexpr int kTries = 6;
    for (int t = 0; t < kTries; ++t) {
        GLenum r = glClientWaitSync(fence, GL_SYNC_FLUSH_COMMANDS_BIT, GLuint64(timeoutNs));
        if (r == GL_ALREADY_SIGNALED || r == GL_CONDITION_SATISFIED) return true;
        if (timeouts) ++*timeouts;
        if (r == GL_WAIT_FAILED) {
            warn(std::string(what) + ": fence wait failed (GL_WAIT_FAILED); continuing without the GPU's result");
            return false;
        }
        warn(std::string(what) + ": GPU fence not signalled after " + std::to_string(timeoutNs / 1000000) +
             " ms (try " + std::to_string(t + 1) + " of " + std::to_string(kTries) + ")");
    }
    warn(std::string(what) + ": gave up waiting for the GPU; data it still reads may be overwritten");
    return false;
}

StreamRing::~StreamRing() {
    if (mapped_ && buffer_) glUnmapNamedBuffer(buffer_.get());
}

void StreamRing::wait(gl::Fence& f) {
    if (!f.get()) return;
    waitFence(f.get(), kWaitNs, "upload ring", &timeouts_);
    f.reset();
}

uint8_t* StreamRing::begin(size_t bytes) {
    bytes = (std::max<size_t>(bytes, 256) + 255) & ~size_t(255); // slice offsets stay SSBO-aligned everywhere
    if (bytes > sliceBytes_) {
        for (auto& f : fences_) wait(f);
        if (mapped_) glUnmapNamedBuffer(buffer_.get());
        // Grow with headroom so a slowly rising load does not reallocate every frame.
        size_t size = std::max(bytes, sliceBytes_ * 3 / 2);
        buffer_ = gl::createBuffer();
        const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
        // GL_CLIENT_STORAGE_BIT: the ring is in host memory anyway (the GPU copies it out); asking for client
        // storage got the NVIDIA driver's cached placement, whose GPU copy was 17-28% shorter for the same CPU time
        // (breach-upload-bench's placement table, bench/RESULTS.md).
        glNamedBufferStorage(buffer_.get(), GLsizeiptr(size * kSlices), nullptr, flags | GL_CLIENT_STORAGE_BIT);
        mapped_ = static_cast<uint8_t*>(glMapNamedBufferRange(buffer_.get(), 0, GLsizeiptr(size * kSlices), flags));
        sliceBytes_ = size;
    }
    slice_ = (slice_ + 1) % kSlices;
    wait(fences_[size_t(slice_)]);
    return mapped_ + sliceOffset();
}

void StreamRing::end(size_t written) {
    bytesWritten_ += written;
    fences_[size_t(slice_)].insert();
}

} // namespace breach
