// A persistently mapped, coherent buffer in kSlices slices, each guarded by a fence: the CPU writes slice k while
// the GPU still reads the slices of the frames before it. One slice more than the frames a swap chain (or the
// benchmark's pacing) keeps in flight, so a GPU-bound frame waits in the pacing, not inside the passes: with 3
// slices the CPU-command variants measured the GPU's frame time as their own CPU time. Used for per-frame data
// that the CPU produces (object updates, CPU-written draw commands, instance lists).
#pragma once

#include "breach/gl/handles.h"

#include <array>
#include <cstddef>
#include <cstdint>

namespace breach {

class StreamRing {
public:
    static constexpr int kSlices = 4;

    // Starts the next slice with room for bytes (grows the ring, after the GPU is done with it, when needed);
    // waits on that slice's fence, which the spare slice makes rare. Returns where to write.
    uint8_t* begin(size_t bytes);
    // Fences the slice: call after the GL commands that read it are issued. written: bytes the caller wrote.
    void end(size_t written);
    GLuint buffer() const { return buffer_.get(); }
    size_t sliceOffset() const { return size_t(slice_) * sliceBytes_; }
    size_t sliceBytes() const { return sliceBytes_; }
    // Bytes written into the ring so far (what crossed from CPU to GPU memory through it).
    uint64_t bytesWritten() const { return bytesWritten_; }
    // Fence waits that did not finish within kWaitNs (each also raised as a warning).
    uint64_t waitTimeouts() const { return timeouts_; }
    ~StreamRing();

    static constexpr uint64_t kWaitNs = 10ull * 1000000000ull;

private:
    void wait(gl::Fence& fence);

    gl::Buffer buffer_;
    uint8_t* mapped_ = nullptr;
    size_t sliceBytes_ = 0;
    std::array<gl::Fence, kSlices> fences_;
    int slice_ = 0;
    uint64_t bytesWritten_ = 0, timeouts_ = 0;
};

// Waits for fence with the flush bit, retrying a few times; every wait that expires, and a wait that fails, is
// raised as a warning naming what waited. Returns false when the fence never signalled.
bool waitFence(GLsync fence, uint64_t timeoutNs, const char* what, uint64_t* timeouts = nullptr);

} // namespace breach
