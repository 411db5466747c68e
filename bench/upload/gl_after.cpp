// GL calls right after the upload's work (issue #13: on the H100 host every GL call of a frame in which all objects
// moved ran 5-7x slower than in a static frame). One fixed sequence of cheap state calls (no draw, no wait) is timed
// on this thread after each of: nothing but the gap, the pack on the most threads, the ring's GPU copy alone, the
// pack and the copy (what a dynamic frame does), memcpy of the same bytes between host buffers on as many threads,
// and GPU work queued that is still running when the calls come. glFinish after each sequence, outside the timing,
// so every one starts with the GPU idle (gl_after.csv).
#include "upload_bench.h"

#include <cstdio>
#include <cstring>
#include <utility>

namespace upload {

using namespace breach;

namespace {

// The GL objects the sequence and the scenarios use.
class Targets {
public:
    explicit Targets(GLsizeiptr bytes) {
        glCreateBuffers(1, &device);
        glNamedBufferStorage(device, bytes, nullptr, 0);
        glCreateRenderbuffers(1, &colour_);
        glNamedRenderbufferStorage(colour_, GL_RGBA8, 256, 256);
        glCreateFramebuffers(1, &fbo);
        glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
        glCreateRenderbuffers(1, &big_);
        glNamedRenderbufferStorage(big_, GL_RGBA32F, 2048, 2048);
        glCreateFramebuffers(1, &bigFbo);
        glNamedFramebufferRenderbuffer(bigFbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, big_);
    }
    ~Targets() {
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &colour_);
        glDeleteFramebuffers(1, &bigFbo);
        glDeleteRenderbuffers(1, &big_);
        glDeleteBuffers(1, &device);
    }
    Targets(const Targets&) = delete;
    Targets& operator=(const Targets&) = delete;

    GLuint device = 0, fbo = 0, bigFbo = 0; // the copy's destination, a 256x256 RGBA8 and a 2048x2048 RGBA32F target
    const float clear[4] = {0.1f, 0.2f, 0.3f, 1.0f};

    // The 24 calls timed: 10 glGetIntegerv, a bind, a clear, a bind, 10 glBindBufferBase, a fence made and deleted.
    void sequence() const {
        GLint v = 0;
        for (int k = 0; k < 10; ++k) glGetIntegerv(GL_CURRENT_PROGRAM, &v);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glClearNamedFramebufferfv(fbo, GL_COLOR, 0, clear);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        for (GLuint k = 0; k < 10; ++k) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, k, device);
        GLsync sync = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
        glDeleteSync(sync);
    }

private:
    GLuint colour_ = 0, big_ = 0;
};

using Scenarios = std::vector<std::pair<std::string, std::function<void()>>>;

// What comes before the calls, for n objects on the pool's threads.
Scenarios scenarios(const Setup& s, const Targets& g, platform::TaskPool& pool, uint64_t n,
                    std::vector<float>& hostDst) {
    const GLsizeiptr recordBytes = GLsizeiptr(n * kTransformBytes);
    auto packAll = [&s, &pool, n] {
        pool.parallelFor(n, 1, [&](size_t b, size_t e) { pack(s, b, e, s.mapped, TransformStores::Streaming); });
    };
    auto copy = [&s, &g, recordBytes] { glCopyNamedBufferSubData(s.buffer, g.device, 0, 0, recordBytes); };
    return {
        {"nothing", [] {}},
        {"pack", packAll},
        {"copy", copy},
        {"pack+copy", [packAll, copy] { packAll(); copy(); }},
        {"memcpy", [&s, &pool, &hostDst, n] {
             pool.parallelFor(n, 1, [&](size_t b, size_t e) {
                 std::memcpy(hostDst.data() + b * kTransformFloats, s.host.data() + b * kTransformFloats,
                             (e - b) * kTransformBytes);
             });
         }},
        // The GPU still working when the calls come (is that what slows them in a dynamic frame, where the CPU never
        // sleeps in the pacing until the GPU is idle, as it does in a static one?): clears of a 2048x2048 RGBA32F
        // target queued, no CPU work, no wait.
        {"gpu-busy", [&g] {
             for (int k = 0; k < 8; ++k) glClearNamedFramebufferfv(g.bigFbo, GL_COLOR, 0, g.clear);
         }},
    };
}

// The scenario's median time and the calls' median time after it.
AfterRow measure(const Setup& s, const Targets& g, uint64_t n, unsigned t, const std::string& name,
                 const std::function<void()>& work) {
    std::vector<double> workMs, callsUs;
    for (uint32_t r = 0; r < s.reps + 2; ++r) {
        s.gap();
        CpuTimer w;
        work();
        const double wm = w.ms();
        CpuTimer c;
        g.sequence();
        const double cu = c.ms() * 1000.0;
        glFinish();
        if (r >= 2) {
            workMs.push_back(wm);
            callsUs.push_back(cu);
        }
    }
    return {n, name, t, median(workMs), median(callsUs)};
}

} // namespace

std::vector<AfterRow> glAfterTable(const Setup& s) {
    std::vector<AfterRow> after;
    const Targets g(s.bytes);
    std::vector<float> hostDst(s.most * kTransformFloats);
    const unsigned t = unsigned(s.threadCounts.back());
    platform::TaskPool pool(t);
    std::printf("\nGL calls after the upload's work (%u threads; 24 state calls, no draw):\n", t);
    std::printf("%-9s %-12s %10s %12s\n", "objects", "after", "work ms", "GL calls us");
    for (uint64_t n : s.objects) {
        for (const auto& [name, work] : scenarios(s, g, pool, n, hostDst)) {
            after.push_back(measure(s, g, n, t, name, work));
            std::printf("%-9llu %-12s %10.4f %12.2f\n", (unsigned long long)n, name.c_str(), after.back().workMs,
                        after.back().callsUs);
        }
    }
    return after;
}

} // namespace upload
