// Where the ring's memory is (issue #13: at 64 000 objects even a plain memcpy of the records into the mapped ring
// wrote fewer bytes a second than for 10^6 on the H200 host; measured: see bench/RESULTS.md, section "2026-12-22
// 12:02-12:16 UTC ... where the ring lives"). The driver places a
// buffer from its storage and mapping flags: write-only coherent (StreamRing's flags before it asked for client
// storage) may be uncached, write-combined memory; adding GL_MAP_READ_BIT or GL_CLIENT_STORAGE_BIT may give cached
// memory that the writes reach at cache speed. For each placement, a ring of StreamRing::kSlices slices written in
// turn, as a frame loop does: the pack of each count on 1 and on the most threads (CPU ms), then the GPU's copy of
// that slice into device memory (the copy call's CPU time and its GPU time from a GL_TIME_ELAPSED query), glFinish
// outside the timing (placement.csv).
#include "upload_bench.h"

#include "common/cli.h"

#include "breach/resources/stream_ring.h"

#include <cstdio>

namespace upload {

using namespace breach;

namespace {

struct Placement {
    const char* name;
    GLbitfield storage, map;
    bool flush; // non-coherent: glFlushMappedNamedBufferRange after the writes
    TransformStores stores = TransformStores::Streaming;
};

constexpr int kRingSlices = StreamRing::kSlices;

// The ring's pack and copy of n records on t threads, kRingSlices + reps times (the first pass over the ring: page
// faults, warm-up).
PlacementRow measure(const Setup& s, const Placement& k, GLuint ring, uint8_t* base, GLsizeiptr slice, GLuint device,
                     GLuint query, uint64_t n, unsigned t) {
    platform::TaskPool pool(t);
    std::vector<double> packMs, callUs, gpuMs;
    for (uint32_t r = 0; r < s.reps + kRingSlices; ++r) {
        const int sl = int(r % kRingSlices);
        float* dst = reinterpret_cast<float*>(base + slice * sl);
        s.gap();
        CpuTimer timer;
        pool.parallelFor(n, 1, [&](size_t b, size_t e) { pack(s, b, e, dst, k.stores); });
        if (k.flush) glFlushMappedNamedBufferRange(ring, slice * sl, GLsizeiptr(n * kTransformBytes));
        const double pm = timer.ms();
        CpuTimer call;
        glBeginQuery(GL_TIME_ELAPSED, query);
        glCopyNamedBufferSubData(ring, device, slice * sl, 0, GLsizeiptr(n * kTransformBytes));
        glEndQuery(GL_TIME_ELAPSED);
        const double cu = call.ms() * 1000.0;
        glFinish();
        GLuint64 ns = 0;
        glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
        if (r >= uint32_t(kRingSlices)) {
            packMs.push_back(pm);
            callUs.push_back(cu);
            gpuMs.push_back(double(ns) * 1e-6);
        }
    }
    return {n, k.name, t, median(packMs), median(callUs), median(gpuMs)};
}

} // namespace

int placementTable(const Setup& s, std::vector<PlacementRow>& placements) {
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
    GLuint device = 0, query = 0;
    glCreateBuffers(1, &device);
    glNamedBufferStorage(device, s.bytes, nullptr, 0);
    glCreateQueries(GL_TIME_ELAPSED, 1, &query);
    std::printf("\nRing placement (a ring of %d slices; pack CPU ms, copy call us, copy GPU ms):\n", kRingSlices);
    std::printf("%-9s %-22s %7s %10s %12s %12s\n", "objects", "placement", "threads", "pack ms", "copy call us",
                "copy GPU ms");
    for (const Placement& k : kinds) {
        for (uint64_t n : s.objects) {
            const GLsizeiptr slice = (GLsizeiptr(n * kTransformBytes) + 255) & ~GLsizeiptr(255);
            GLuint ring = 0;
            glCreateBuffers(1, &ring);
            glNamedBufferStorage(ring, slice * kRingSlices, nullptr, k.storage);
            auto* base = static_cast<uint8_t*>(glMapNamedBufferRange(ring, 0, slice * kRingSlices, k.map));
            if (!base) return cli::fail(2, "context", std::string("glMapNamedBufferRange failed for ") + k.name);
            for (uint64_t tc : {uint64_t(1), s.threadCounts.back()}) {
                placements.push_back(measure(s, k, ring, base, slice, device, query, n, unsigned(tc)));
                const PlacementRow& p = placements.back();
                std::printf("%-9llu %-22s %7u %10.4f %12.2f %12.4f\n", (unsigned long long)n, k.name, p.threads,
                            p.packMs, p.copyCallUs, p.copyGpuMs);
            }
            glUnmapNamedBuffer(ring);
            glDeleteBuffers(1, &ring);
        }
    }
    glDeleteQueries(1, &query);
    glDeleteBuffers(1, &device);
    return 0;
}

} // namespace upload
