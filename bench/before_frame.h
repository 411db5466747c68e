// What a variant does before each frame, outside the timing (VariantSpec::beforeFrame and gapMs): a sleeping or
// spinning gap, then for some of the gap rows a dynamic upload's memory traffic, or parts of its ring writes, copy and
// fence, without the upload itself.
#pragma once

#include "sweep.h"

#include "breach/gl/gl.h"
#include "breach/platform/task_pool.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace bench {

class BeforeFrameWork {
public:
    // objects: the scene's object count (the upload's size). Makes the buffers the work needs (a current GL context).
    BeforeFrameWork(const VariantSpec& v, size_t objects);
    ~BeforeFrameWork();
    BeforeFrameWork(const BeforeFrameWork&) = delete;
    BeforeFrameWork& operator=(const BeforeFrameWork&) = delete;

    // Before one frame. profiling: the GL call profile is on; the copy and the fence are left out of it.
    void run(bool profiling);

private:
    void gap() const;
    void traffic();
    void copy(bool profiling);

    BeforeFrame what_;
    uint32_t gapMs_;
    size_t objects_;
    bool ringWrite_ = false, ringCopy_ = false, ringFence_ = false;
    // SpinTraffic: the memory traffic of a full dynamic upload, without the upload (a static frame after it).
    std::unique_ptr<breach::platform::TaskPool> trafficPool_;
    std::vector<uint8_t> trafficSrc_, trafficDst_;
    // SpinRing*: the upload's writes into mapped memory and its copy, without the upload.
    GLuint ring_ = 0, device_ = 0;
    uint8_t* mapped_ = nullptr;
    GLsync fence_ = nullptr;
};

} // namespace bench
