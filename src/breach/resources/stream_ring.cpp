// Fenced persistent ring.
#include "breach/resources/stream_ring.h"

#include <algorithm>

namespace breach {

namespace {
constexpr GLuint64 kWaitNs = GLuint64(10) * 1000000000ull;
}

StreamRing::~StreamRing() {
    if (mapped_ && buffer_) glUnmapNamedBuffer(buffer_.get());
}

uint8_t* StreamRing::begin(size_t bytes) {
    bytes = (std::max<size_t>(bytes, 256) + 255) & ~size_t(255); // slice offsets stay SSBO-aligned everywhere
    if (bytes > sliceBytes_) {
        for (auto& f : fences_)
            if (f.get()) glClientWaitSync(f.get(), GL_SYNC_FLUSH_COMMANDS_BIT, kWaitNs);
        for (auto& f : fences_) f.reset();
        if (mapped_) glUnmapNamedBuffer(buffer_.get());
        // Grow with headroom so a slowly rising load does not reallocate every frame.
        size_t size = std::max(bytes, sliceBytes_ * 3 / 2);
        buffer_ = gl::createBuffer();
        const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
        glNamedBufferStorage(buffer_.get(), GLsizeiptr(size * kSlices), nullptr, flags);
        mapped_ = static_cast<uint8_t*>(glMapNamedBufferRange(buffer_.get(), 0, GLsizeiptr(size * kSlices), flags));
        sliceBytes_ = size;
    }
    slice_ = (slice_ + 1) % kSlices;
    gl::Fence& f = fences_[size_t(slice_)];
    if (f.get()) {
        glClientWaitSync(f.get(), GL_SYNC_FLUSH_COMMANDS_BIT, kWaitNs);
        f.reset();
    }
    return mapped_ + sliceOffset();
}

void StreamRing::end() { fences_[size_t(slice_)].insert(); }

} // namespace breach
