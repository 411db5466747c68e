// Mapped-buffer memcpy bandwidth.
#include "membw.h"

#include "breach/gl/gl.h"
#include "breach/platform/task_pool.h"
#include "breach/profile/cpu_timer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <thread>
#include <vector>

namespace bench {

double mappedMemcpyGBps(size_t bytes, unsigned threads) {
    std::vector<unsigned char> host(bytes, 1);
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    glNamedBufferStorage(buffer, GLsizeiptr(bytes), nullptr, flags);
    auto* mapped = static_cast<unsigned char*>(glMapNamedBufferRange(buffer, 0, GLsizeiptr(bytes), flags));
    double gbps = 0.0;
    if (mapped) {
        breach::platform::TaskPool pool(threads);
        std::vector<double> ms;
        for (int r = 0; r < 11; ++r) {
            std::this_thread::sleep_for(std::chrono::milliseconds(4));
            breach::CpuTimer t;
            pool.parallelFor(bytes / 64, 1, [&](size_t b, size_t e) {
                std::memcpy(mapped + b * 64, host.data() + b * 64, (e - b) * 64);
            });
            if (r >= 2) ms.push_back(t.ms());
        }
        std::sort(ms.begin(), ms.end());
        gbps = double(bytes / 64 * 64) / (ms[ms.size() / 2] * 1e6);
        glUnmapNamedBuffer(buffer);
    }
    glDeleteBuffers(1, &buffer);
    return gbps;
}

} // namespace bench
