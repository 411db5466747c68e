// breach-upload-bench: the fully dynamic frame's CPU work in isolation. For each object count, into a persistently
// mapped coherent GL buffer (what the upload ring is), it times in one process:
//   memcpy    48 bytes an object copied from host memory: the bandwidth limit of writing the records
//   pack      packTransforms (scene/object_transforms.h): the World's 64-byte AffineTransforms in (double
//             translation, float linear part), 48-byte records out with streaming stores
//   pack-c    the same with plain stores (TransformStores::Cached)
// each on 1 thread and, split the same way, on the library's TaskPool and on oneTBB (tbb::parallel_for over a
// task_arena of that many threads, static partitioner), for every thread count asked. A row's fraction is the
// memcpy time of the same bytes on the same threads over its time. Runs are --gap-ms apart (default 4: the rest of a
// frame), so worker threads are asleep at the start of each as they are in a frame loop: back to back, a pool
// whose workers still spin would show no wake-up cost. Then, on the most threads asked: memcpy of records of 24-48
// bytes (what a smaller record would save); the same 24 cheap GL state calls timed right after each part of a
// dynamic frame's upload (nothing, the pack, the ring's GPU copy, both, a host memcpy of the same bytes) and after
// queuing GPU work that is still running when they come; the ring's pack and GPU copy for each memory placement the
// storage flags can ask for (and two of them written with plain stores); CasterBounds::reset (shadow casters' bounds) over a synthetic scene of each count; the
// fork-join of an empty loop on the pool and oneTBB (the floor of any split loop). Prints the tables; writes
// upload.csv, record_size.csv, gl_after.csv, placement.csv, caster_bounds.csv, forkjoin.csv and upload.json into --out.
// Exit codes: 0 success, 2 bad arguments or no GL context.
#include "common/cli.h"

#include "breach/assets/synthetic.h"
#include "breach/context/context.h"
#include "breach/gl/gl.h"
#include "breach/platform/task_pool.h"
#include "breach/profile/cpu_timer.h"
#include "breach/render/shadow_pass.h"
#include "breach/resources/object_buffer.h"
#include "breach/resources/stream_ring.h"
#include "breach/scene/object_transforms.h"

#include <nlohmann/json.hpp>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

using namespace breach;

namespace {

const char* kUsage =
    "usage: breach-upload-bench [--objects N,N,...] [--threads T,T,...] [--reps R] [--gap-ms G] "
    "[--backend auto|osmesa|egl|wgl] --out DIR\n";

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// part over [0, n) on oneTBB in t pieces of n / t (static partitioner), inside arena: the pool's split, on oneTBB.
void tbbFor(tbb::task_arena& arena, size_t n, unsigned t, const std::function<void(size_t, size_t)>& part) {
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, n, std::max<size_t>(1, n / t)),
                          [&](const tbb::blocked_range<size_t>& range) { part(range.begin(), range.end()); },
                          tbb::static_partitioner());
    });
}

bool parseList(const std::string& s, uint64_t lo, uint64_t hi, std::vector<uint64_t>& out) {
    std::stringstream ss(s);
    std::string item;
    out.clear();
    while (std::getline(ss, item, ',')) {
        uint32_t v = 0;
        if (!cli::parseUint(item, uint32_t(lo), uint32_t(hi), v)) return false;
        out.push_back(v);
    }
    return !out.empty();
}

struct Row {
    uint64_t objects;
    std::string what, runner;
    unsigned threads;
    double ms, gbps, fraction;
};

} // namespace

int main(int argc, char** argv) {
    std::vector<uint64_t> objects{64000, 250000, 1000000};
    std::vector<uint64_t> threadCounts;
    uint32_t reps = 30, gapMs = 4;
    std::string outDir;
    context::Backend backend = context::Backend::Auto;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (i + 1 >= argc) return cli::fail(2, a, "needs a value");
        std::string v = argv[++i];
        if (a == "--objects") {
            if (!parseList(v, 1, 4000000, objects)) return cli::fail(2, a, "expected counts 1..4000000, got '" + v + "'");
        } else if (a == "--threads") {
            if (!parseList(v, 1, 256, threadCounts)) return cli::fail(2, a, "expected counts 1..256, got '" + v + "'");
        } else if (a == "--reps") {
            if (!cli::parseUint(v, 1, 10000, reps)) return cli::fail(2, a, "expected 1..10000, got '" + v + "'");
        } else if (a == "--gap-ms") {
            if (!cli::parseUint(v, 0, 1000, gapMs)) return cli::fail(2, a, "expected 0..1000, got '" + v + "'");
        } else if (a == "--backend") {
            if (!context::parseBackend(v, backend)) return cli::fail(2, a, "expected auto, osmesa, egl or wgl, got '" + v + "'");
        } else if (a == "--out") {
            outDir = v;
        } else {
            return cli::fail(2, "arguments", "unknown argument '" + a + "'");
        }
    }
    if (outDir.empty()) return cli::fail(2, "arguments", "--out DIR is required");
    const unsigned cores = platform::TaskPool::hardwareThreads();
    if (threadCounts.empty()) {
        for (unsigned t = 1; t < cores; t *= 2) threadCounts.push_back(t);
        threadCounts.push_back(std::max(1u, cores - 1));
        std::sort(threadCounts.begin(), threadCounts.end());
        threadCounts.erase(std::unique(threadCounts.begin(), threadCounts.end()), threadCounts.end());
    }

    std::string why;
    auto ctx = context::createHeadlessContext(backend, false, why);
    if (!ctx) return cli::fail(2, "context", why);
    const uint64_t most = *std::max_element(objects.begin(), objects.end());

    // Source: random affine transforms far from the origin (the values do not change the work).
    std::vector<AffineTransform> world(most);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1e4, 1e4);
    for (auto& a : world) { // every entry of the 3x4 set: no identity to start from
        glm::dmat4 m(1.0);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] = u(rng);
        a = makeAffine(m);
    }
    std::vector<float> host(most * kTransformFloats, 1.0f); // memcpy's source: records already made
    std::vector<uint8_t> finite(most);

    // The destination: one persistently mapped coherent buffer, as StreamRing makes them.
    GLuint buffer = 0;
    glCreateBuffers(1, &buffer);
    const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    const GLsizeiptr bytes = GLsizeiptr(most * kTransformBytes);
    glNamedBufferStorage(buffer, bytes, nullptr, flags);
    auto* mapped = static_cast<float*>(glMapNamedBufferRange(buffer, 0, bytes, flags));
    if (!mapped) return cli::fail(2, "context", "glMapNamedBufferRange failed");

    using Part = std::function<void(size_t, size_t)>;
    std::vector<Row> rows;
    std::printf("%-9s %-7s %-5s %7s %10s %9s %9s\n", "objects", "work", "lib", "threads", "ms median", "GB/s", "memcpy/x");
    for (uint64_t n : objects) {
        const double recordBytes = double(n) * double(kTransformBytes);
        std::vector<double> memcpyMs(threadCounts.size() + 1, 0.0);
        for (size_t ti = 0; ti < threadCounts.size(); ++ti) {
            const unsigned t = unsigned(threadCounts[ti]);
            platform::TaskPool pool(t);
            tbb::task_arena arena{int(t)};
            auto work = [&](const std::string& what) -> Part {
                if (what == "memcpy")
                    return [&](size_t b, size_t e) {
                        std::memcpy(mapped + b * kTransformFloats, host.data() + b * kTransformFloats,
                                    (e - b) * kTransformBytes);
                    };
                const TransformStores stores = what == "pack" ? TransformStores::Streaming : TransformStores::Cached;
                return [&, stores](size_t b, size_t e) {
                    packTransforms(world.data() + b, e - b, glm::dvec3(1.0, 2.0, 3.0), mapped + b * kTransformFloats,
                                   finite.data() + b, stores);
                };
            };
            // pack: the library's (streaming stores); pack-c: the same with plain stores, which keep the records in
            // the caches (memcpy of this size uses plain stores too).
            for (const std::string what : {"memcpy", "pack", "pack-c"}) {
                const Part part = work(what);
                for (const std::string lib : {"pool", "tbb"}) {
                    if (t == 1 && lib == "tbb") continue; // one thread is one thread: the pool runs it inline
                    std::vector<double> ms;
                    for (uint32_t r = 0; r < reps + 2; ++r) {
                        if (gapMs) std::this_thread::sleep_for(std::chrono::milliseconds(gapMs));
                        CpuTimer timer;
                        if (lib == "pool") {
                            pool.parallelFor(n, 1, part);
                        } else {
                            tbbFor(arena, n, t, part);
                        }
                        if (r >= 2) ms.push_back(timer.ms()); // two warm-up runs (page faults, thread start)
                    }
                    const double m = median(ms);
                    if (what == "memcpy" && lib == "pool") memcpyMs[ti] = m;
                    Row row{n, what, t == 1 ? "1 thread" : lib, t, m, recordBytes / (m * 1e6),
                            memcpyMs[ti] > 0.0 ? memcpyMs[ti] / m : 0.0};
                    rows.push_back(row);
                    std::printf("%-9llu %-7s %-5s %7u %10.4f %9.2f %9.2f\n", (unsigned long long)n, what.c_str(),
                                row.runner == "1 thread" ? "-" : lib.c_str(), t, m, row.gbps, row.fraction);
                }
            }
        }
    }
    // What a smaller record would save (issue #13 names position + quaternion + scale as the alternative to the
    // 48-byte 3x4): memcpy of each count's records at 24 (position, snorm16 quaternion, uniform scale), 32, 40 and 48
    // bytes into the mapped buffer, on 1 and on the most threads, runs --gap-ms apart. Bytes over time is the
    // write rate at that size; if the 64 000-object rows do not fall with the bytes, the record size is not the limit.
    struct SizeRow {
        uint64_t objects;
        unsigned recordBytes, threads;
        double ms;
    };
    std::vector<SizeRow> sizes;
    std::printf("\nmemcpy by record size (into the mapped buffer):\n%-9s %7s %7s %10s %9s\n", "objects", "bytes",
                "threads", "ms median", "GB/s");
    for (uint64_t n : objects) {
        for (uint64_t tc : {uint64_t(1), threadCounts.back()}) {
            const unsigned t = unsigned(tc);
            platform::TaskPool pool(t);
            for (unsigned rb : {24u, 32u, 40u, 48u}) {
                auto* dst = reinterpret_cast<uint8_t*>(mapped);
                const auto* src = reinterpret_cast<const uint8_t*>(host.data());
                std::vector<double> ms;
                for (uint32_t r = 0; r < reps + 2; ++r) {
                    if (gapMs) std::this_thread::sleep_for(std::chrono::milliseconds(gapMs));
                    CpuTimer timer;
                    pool.parallelFor(n, 1, [&](size_t b, size_t e) { std::memcpy(dst + b * rb, src + b * rb, (e - b) * rb); });
                    if (r >= 2) ms.push_back(timer.ms());
                }
                sizes.push_back({n, rb, t, median(ms)});
                std::printf("%-9llu %7u %7u %10.4f %9.2f\n", (unsigned long long)n, rb, t, sizes.back().ms,
                            double(n) * rb / (sizes.back().ms * 1e6));
            }
            if (t == 1 && threadCounts.back() == 1) break;
        }
    }
    // The floor of any loop split over sleeping workers: one empty part per thread, runs --gap-ms apart, on the pool
    // and on oneTBB. Whatever a frame's split loop does, it costs at least this (wake-ups and the join).
    struct ForkRow {
        unsigned threads;
        double poolMs, tbbMs;
    };
    std::vector<ForkRow> forks;
    std::printf("\nFork-join of an empty loop (one empty part per thread):\n%7s %10s %10s\n", "threads", "pool ms",
                "oneTBB ms");
    for (uint64_t tc : threadCounts) {
        const unsigned t = unsigned(tc);
        if (t < 2) continue;
        platform::TaskPool pool(t);
        tbb::task_arena arena{int(t)};
        std::atomic<unsigned> parts{0};
        const Part empty = [&](size_t, size_t) { parts.fetch_add(1, std::memory_order_relaxed); };
        std::vector<double> poolMs, tbbMs;
        for (uint32_t r = 0; r < reps + 2; ++r) {
            for (int lib = 0; lib < 2; ++lib) {
                if (gapMs) std::this_thread::sleep_for(std::chrono::milliseconds(gapMs));
                CpuTimer timer;
                if (lib == 0) {
                    pool.parallelFor(t, 1, empty);
                } else {
                    tbbFor(arena, t, t, empty);
                }
                if (r >= 2) (lib == 0 ? poolMs : tbbMs).push_back(timer.ms());
            }
        }
        if (parts.load() != 2 * (reps + 2) * t) return cli::fail(2, "fork-join", "a loop lost a part");
        forks.push_back({t, median(poolMs), median(tbbMs)});
        std::printf("%7u %10.4f %10.4f\n", t, forks.back().poolMs, forks.back().tbbMs);
    }

    // GL calls right after the upload's work (issue #13: on the H100 host every GL call of a frame in which all objects
    // moved ran 5-7x slower than in a static frame). One fixed sequence of cheap state calls (no draw, no wait) is
    // timed on this thread after each of: nothing but the gap, the pack on the most threads, the ring's GPU copy
    // alone, the pack and the copy (what a dynamic frame does), memcpy of the same bytes between host buffers on as
    // many threads. glFinish after each sequence, outside the timing, so every one starts with the GPU idle.
    struct AfterRow {
        uint64_t objects;
        std::string scenario;
        unsigned threads;
        double workMs, callsUs;
    };
    std::vector<AfterRow> after;
    {
        GLuint device = 0, fbo = 0, colour = 0;
        glCreateBuffers(1, &device);
        glNamedBufferStorage(device, bytes, nullptr, 0);
        glCreateRenderbuffers(1, &colour);
        glNamedRenderbufferStorage(colour, GL_RGBA8, 256, 256);
        glCreateFramebuffers(1, &fbo);
        glNamedFramebufferRenderbuffer(fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
        std::vector<float> hostDst(most * kTransformFloats);
        GLuint bigFbo = 0, big = 0;
        glCreateRenderbuffers(1, &big);
        glNamedRenderbufferStorage(big, GL_RGBA32F, 2048, 2048);
        glCreateFramebuffers(1, &bigFbo);
        glNamedFramebufferRenderbuffer(bigFbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, big);
        const float clear[4] = {0.1f, 0.2f, 0.3f, 1.0f};
        auto sequence = [&] {
            GLint v = 0;
            for (int k = 0; k < 10; ++k) glGetIntegerv(GL_CURRENT_PROGRAM, &v);
            glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            glClearNamedFramebufferfv(fbo, GL_COLOR, 0, clear);
            glBindFramebuffer(GL_FRAMEBUFFER, 0);
            for (GLuint k = 0; k < 10; ++k) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, k, device);
            GLsync sync = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
            glDeleteSync(sync);
        };
        const unsigned t = unsigned(threadCounts.back());
        platform::TaskPool pool(t);
        std::printf("\nGL calls after the upload's work (%u threads; 24 state calls, no draw):\n", t);
        std::printf("%-9s %-12s %10s %12s\n", "objects", "after", "work ms", "GL calls us");
        for (uint64_t n : objects) {
            const GLsizeiptr recordBytes = GLsizeiptr(n * kTransformBytes);
            auto pack = [&] {
                pool.parallelFor(n, 1, [&](size_t b, size_t e) {
                    packTransforms(world.data() + b, e - b, glm::dvec3(1.0, 2.0, 3.0), mapped + b * kTransformFloats,
                                   finite.data() + b);
                });
            };
            auto copy = [&] { glCopyNamedBufferSubData(buffer, device, 0, 0, recordBytes); };
            const std::vector<std::pair<std::string, std::function<void()>>> scenarios = {
                {"nothing", [] {}},
                {"pack", pack},
                {"copy", copy},
                {"pack+copy", [&] { pack(); copy(); }},
                {"memcpy", [&] {
                     pool.parallelFor(n, 1, [&](size_t b, size_t e) {
                         std::memcpy(hostDst.data() + b * kTransformFloats, host.data() + b * kTransformFloats,
                                     (e - b) * kTransformBytes);
                     });
                 }},
                // The GPU still working when the calls come (is that what slows them in a dynamic frame, where the
                // CPU never sleeps in the pacing until the GPU is idle, as it does in a static one?): clears of a
                // 2048x2048 RGBA32F target queued, no CPU work, no wait.
                {"gpu-busy", [&] {
                     for (int k = 0; k < 8; ++k) glClearNamedFramebufferfv(bigFbo, GL_COLOR, 0, clear);
                 }},
            };
            for (const auto& [name, work] : scenarios) {
                std::vector<double> workMs, callsUs;
                for (uint32_t r = 0; r < reps + 2; ++r) {
                    if (gapMs) std::this_thread::sleep_for(std::chrono::milliseconds(gapMs));
                    CpuTimer w;
                    work();
                    const double wm = w.ms();
                    CpuTimer c;
                    sequence();
                    const double cu = c.ms() * 1000.0;
                    glFinish();
                    if (r >= 2) {
                        workMs.push_back(wm);
                        callsUs.push_back(cu);
                    }
                }
                after.push_back({n, name, t, median(workMs), median(callsUs)});
                std::printf("%-9llu %-12s %10.4f %12.2f\n", (unsigned long long)n, name.c_str(), after.back().workMs,
                            after.back().callsUs);
            }
        }
        glDeleteFramebuffers(1, &fbo);
        glDeleteRenderbuffers(1, &colour);
        glDeleteFramebuffers(1, &bigFbo);
        glDeleteRenderbuffers(1, &big);
        glDeleteBuffers(1, &device);
    }
    // Where the ring's memory is (issue #13: at 64 000 objects even a plain memcpy of the records into the mapped
    // ring ran at 13-18 GB/s on the H200 host, against 64-80 GB/s for 10^6). The driver places a buffer from its
    // storage and mapping flags: write-only coherent (StreamRing's flags before it asked for client storage) may be
    // uncached, write-combined memory; adding GL_MAP_READ_BIT or GL_CLIENT_STORAGE_BIT may give cached memory that
    // the writes reach at cache speed. For each placement, a ring of StreamRing::kSlices slices written in turn, as a
    // frame loop does: the pack of each count on 1 and on the most threads (CPU ms), then the GPU's copy of that
    // slice into device memory (the copy call's CPU time and its GPU time from a GL_TIME_ELAPSED query), glFinish
    // outside the timing.
    struct PlacementRow {
        uint64_t objects;
        std::string placement;
        unsigned threads;
        double packMs, copyCallUs, copyGpuMs;
    };
    std::vector<PlacementRow> placements;
    {
        struct Placement {
            const char* name;
            GLbitfield storage, map;
            bool flush; // non-coherent: glFlushMappedNamedBufferRange after the writes
            TransformStores stores = TransformStores::Streaming;
        };
        const GLbitfield wp = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT;
        const Placement kinds[] = {
            {"write-coherent", wp | GL_MAP_COHERENT_BIT, wp | GL_MAP_COHERENT_BIT, false},
            {"read-write-coherent", wp | GL_MAP_COHERENT_BIT | GL_MAP_READ_BIT, wp | GL_MAP_COHERENT_BIT | GL_MAP_READ_BIT,
             false},
            {"client-coherent", wp | GL_MAP_COHERENT_BIT | GL_CLIENT_STORAGE_BIT, wp | GL_MAP_COHERENT_BIT, false},
            {"write-flush", wp, wp | GL_MAP_FLUSH_EXPLICIT_BIT, true},
            // The ring's placement (client storage) and the default one, written with plain stores instead.
            {"client-coherent plain", wp | GL_MAP_COHERENT_BIT | GL_CLIENT_STORAGE_BIT, wp | GL_MAP_COHERENT_BIT, false,
             TransformStores::Cached},
            {"write-coherent plain", wp | GL_MAP_COHERENT_BIT, wp | GL_MAP_COHERENT_BIT, false, TransformStores::Cached},
        };
        constexpr int kRingSlices = StreamRing::kSlices;
        GLuint device = 0, query = 0;
        glCreateBuffers(1, &device);
        glNamedBufferStorage(device, bytes, nullptr, 0);
        glCreateQueries(GL_TIME_ELAPSED, 1, &query);
        std::printf("\nRing placement (a ring of %d slices; pack CPU ms, copy call us, copy GPU ms):\n", kRingSlices);
        std::printf("%-9s %-22s %7s %10s %12s %12s\n", "objects", "placement", "threads", "pack ms", "copy call us",
                    "copy GPU ms");
        for (const Placement& k : kinds) {
            for (uint64_t n : objects) {
                const GLsizeiptr slice = (GLsizeiptr(n * kTransformBytes) + 255) & ~GLsizeiptr(255);
                GLuint ring = 0;
                glCreateBuffers(1, &ring);
                glNamedBufferStorage(ring, slice * kRingSlices, nullptr, k.storage);
                auto* base = static_cast<uint8_t*>(glMapNamedBufferRange(ring, 0, slice * kRingSlices, k.map));
                if (!base) return cli::fail(2, "context", std::string("glMapNamedBufferRange failed for ") + k.name);
                for (uint64_t tc : {uint64_t(1), threadCounts.back()}) {
                    const unsigned t = unsigned(tc);
                    platform::TaskPool pool(t);
                    std::vector<double> packMs, callUs, gpuMs;
                    for (uint32_t r = 0; r < reps + kRingSlices; ++r) {
                        const int s = int(r % kRingSlices);
                        float* dst = reinterpret_cast<float*>(base + slice * s);
                        if (gapMs) std::this_thread::sleep_for(std::chrono::milliseconds(gapMs));
                        CpuTimer timer;
                        pool.parallelFor(n, 1, [&](size_t b, size_t e) {
                            packTransforms(world.data() + b, e - b, glm::dvec3(1.0, 2.0, 3.0), dst + b * kTransformFloats,
                                           finite.data() + b, k.stores);
                        });
                        if (k.flush) glFlushMappedNamedBufferRange(ring, slice * s, GLsizeiptr(n * kTransformBytes));
                        const double pm = timer.ms();
                        CpuTimer call;
                        glBeginQuery(GL_TIME_ELAPSED, query);
                        glCopyNamedBufferSubData(ring, device, slice * s, 0, GLsizeiptr(n * kTransformBytes));
                        glEndQuery(GL_TIME_ELAPSED);
                        const double cu = call.ms() * 1000.0;
                        glFinish();
                        GLuint64 ns = 0;
                        glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
                        if (r >= uint32_t(kRingSlices)) { // the first pass over the ring: page faults, warm-up
                            packMs.push_back(pm);
                            callUs.push_back(cu);
                            gpuMs.push_back(double(ns) * 1e-6);
                        }
                    }
                    placements.push_back({n, k.name, t, median(packMs), median(callUs), median(gpuMs)});
                    const PlacementRow& p = placements.back();
                    std::printf("%-9llu %-22s %7u %10.4f %12.2f %12.4f\n", (unsigned long long)n, k.name, t, p.packMs,
                                p.copyCallUs, p.copyGpuMs);
                }
                glUnmapNamedBuffer(ring);
                glDeleteBuffers(1, &ring);
            }
        }
        glDeleteQueries(1, &query);
        glDeleteBuffers(1, &device);
    }
    // The other per-object CPU pass of a dynamic frame in a scene whose lights cast shadows: CasterBounds::reset over
    // the World (every object's box through its transform), on the synthetic scene of each count with every object
    // moved, on 1 thread and on the automatic count (uploadThreads, as the renderer runs it).
    struct BoundsRow {
        uint64_t objects;
        unsigned threads;
        double ms;
    };
    std::vector<BoundsRow> bounds;
    std::printf("\nCasterBounds::reset, every object moved:\n%-9s %7s %10s %12s\n", "objects", "threads", "ms median",
                "ns / object");
    for (uint64_t n : objects) {
        SyntheticParams sp;
        sp.objects = uint32_t(n);
        const Scene scene = makeSyntheticScene(sp);
        World w(scene);
        w.animate(0.5);
        const unsigned automatic = platform::uploadThreads(n, cores, 0);
        for (unsigned t : {1u, automatic}) {
            platform::TaskPool pool(t);
            CasterBounds cb(&pool);
            std::vector<double> ms;
            for (uint32_t r = 0; r < reps + 2; ++r) {
                if (gapMs) std::this_thread::sleep_for(std::chrono::milliseconds(gapMs));
                CpuTimer timer;
                cb.reset(w);
                if (r >= 2) ms.push_back(timer.ms());
            }
            bounds.push_back({n, t, median(ms)});
            std::printf("%-9llu %7u %10.4f %12.2f\n", (unsigned long long)n, t, bounds.back().ms,
                        bounds.back().ms * 1e6 / double(n));
            if (automatic == 1) break; // the automatic count is 1 here: one row
        }
    }
    glUnmapNamedBuffer(buffer);
    glDeleteBuffers(1, &buffer);

    std::filesystem::create_directories(outDir);
    std::ofstream csv(outDir + "/upload.csv");
    csv << "objects,work,runner,threads,ms_median,record_gbps,memcpy_over_this,record_bytes,cores,context\n";
    nlohmann::json js;
    js["cores"] = cores;
    js["context"] = ctx->description();
    js["record_bytes"] = kTransformBytes;
    js["source_bytes"] = sizeof(AffineTransform);
    js["gap_ms"] = gapMs;
    for (const Row& r : rows) {
        csv << r.objects << ',' << r.what << ',' << r.runner << ',' << r.threads << ',' << r.ms << ',' << r.gbps << ','
            << r.fraction << ',' << kTransformBytes << ',' << cores << ",\"" << ctx->description() << "\"\n";
        js["rows"].push_back({{"objects", r.objects}, {"work", r.what}, {"runner", r.runner}, {"threads", r.threads},
                              {"ms_median", r.ms}, {"record_gbps", r.gbps}, {"memcpy_over_this", r.fraction}});
    }
    std::ofstream afterCsv(outDir + "/gl_after.csv");
    afterCsv << "objects,after,threads,work_ms_median,gl_calls_us_median,cores,context\n";
    for (const AfterRow& a : after) {
        afterCsv << a.objects << ',' << a.scenario << ',' << a.threads << ',' << a.workMs << ',' << a.callsUs << ','
                 << cores << ",\"" << ctx->description() << "\"\n";
        js["gl_after"].push_back({{"objects", a.objects}, {"after", a.scenario}, {"threads", a.threads},
                                  {"work_ms_median", a.workMs}, {"gl_calls_us_median", a.callsUs}});
    }
    std::ofstream boundsCsv(outDir + "/caster_bounds.csv");
    boundsCsv << "objects,threads,ms_median,ns_per_object,cores,context\n";
    for (const BoundsRow& b : bounds) {
        boundsCsv << b.objects << ',' << b.threads << ',' << b.ms << ',' << b.ms * 1e6 / double(b.objects) << ','
                  << cores << ",\"" << ctx->description() << "\"\n";
        js["caster_bounds"].push_back({{"objects", b.objects}, {"threads", b.threads}, {"ms_median", b.ms}});
    }
    std::ofstream forkCsv(outDir + "/forkjoin.csv");
    forkCsv << "threads,pool_ms_median,tbb_ms_median,cores,context\n";
    for (const ForkRow& f : forks) {
        forkCsv << f.threads << ',' << f.poolMs << ',' << f.tbbMs << ',' << cores << ",\"" << ctx->description() << "\"\n";
        js["fork_join"].push_back({{"threads", f.threads}, {"pool_ms_median", f.poolMs}, {"tbb_ms_median", f.tbbMs}});
    }
    std::ofstream sizeCsv(outDir + "/record_size.csv");
    sizeCsv << "objects,record_bytes,threads,memcpy_ms_median,gbps,cores,context\n";
    for (const SizeRow& z : sizes) {
        sizeCsv << z.objects << ',' << z.recordBytes << ',' << z.threads << ',' << z.ms << ','
                << double(z.objects) * z.recordBytes / (z.ms * 1e6) << ',' << cores << ",\"" << ctx->description() << "\"\n";
        js["record_size"].push_back({{"objects", z.objects}, {"record_bytes", z.recordBytes}, {"threads", z.threads},
                                     {"memcpy_ms_median", z.ms}});
    }
    std::ofstream placeCsv(outDir + "/placement.csv");
    placeCsv << "objects,placement,threads,pack_ms_median,copy_call_us_median,copy_gpu_ms_median,cores,context\n";
    for (const PlacementRow& p : placements) {
        placeCsv << p.objects << ',' << p.placement << ',' << p.threads << ',' << p.packMs << ',' << p.copyCallUs << ','
                 << p.copyGpuMs << ',' << cores << ",\"" << ctx->description() << "\"\n";
        js["placement"].push_back({{"objects", p.objects}, {"placement", p.placement}, {"threads", p.threads},
                                   {"pack_ms_median", p.packMs}, {"copy_call_us_median", p.copyCallUs},
                                   {"copy_gpu_ms_median", p.copyGpuMs}});
    }
    std::ofstream(outDir + "/upload.json") << js.dump(2) << "\n";
    std::printf("cores %u, %s, runs %u ms apart; GB/s = 48-byte records written per second; memcpy/x = memcpy of the same bytes on the "
                "same threads (pool) over this row's time\n",
                cores, ctx->description().c_str(), gapMs);
    return 0;
}
