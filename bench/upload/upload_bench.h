// breach-upload-bench's parts: the inputs every table shares, one function per table (each prints its table as it
// measures and returns its rows), and the files the rows go to. upload_main.cpp says what the program measures.
#pragma once

#include "breach/gl/gl.h"
#include "breach/platform/task_pool.h"
#include "breach/profile/cpu_timer.h"
#include "breach/scene/object_transforms.h"

#include <tbb/task_arena.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace upload {

// The command line's settings and what every table reads and writes.
struct Setup {
    std::vector<uint64_t> objects;      // --objects
    std::vector<uint64_t> threadCounts; // --threads, ascending; the last is "the most threads"
    uint32_t reps = 30, gapMs = 4;      // --reps, --gap-ms
    unsigned cores = 0;                 // TaskPool::hardwareThreads()
    uint64_t most = 0;                  // the largest object count
    // Source: random affine transforms far from the origin (the values do not change the work).
    std::vector<breach::AffineTransform> world;
    std::vector<float> host;            // memcpy's source: records already made
    mutable std::vector<uint8_t> finite; // packTransforms' flags: written by every pack, read by none
    // The destination: one persistently mapped coherent buffer of `most` records, as StreamRing makes them.
    GLuint buffer = 0;
    GLsizeiptr bytes = 0;
    float* mapped = nullptr;

    // The wait before each run: --gap-ms, so worker threads are asleep at its start as they are in a frame loop.
    void gap() const {
        if (gapMs) std::this_thread::sleep_for(std::chrono::milliseconds(gapMs));
    }
};

double median(std::vector<double> v);

// The median time (ms) of Setup::reps runs of work, each after the gap, following two warm-up runs (page faults,
// thread start).
template <class Work>
double medianRun(const Setup& s, Work&& work) {
    std::vector<double> ms;
    for (uint32_t r = 0; r < s.reps + 2; ++r) {
        s.gap();
        breach::CpuTimer timer;
        work();
        if (r >= 2) ms.push_back(timer.ms());
    }
    return median(ms);
}

// part over [0, n) on oneTBB in t pieces of n / t (static partitioner), inside arena: the pool's split, on oneTBB.
void tbbFor(tbb::task_arena& arena, size_t n, unsigned t, const std::function<void(size_t, size_t)>& part);

// packTransforms of records [b, e) of s.world into dst + b records, with the anchor every table uses.
inline void pack(const Setup& s, size_t b, size_t e, float* dst, breach::TransformStores stores) {
    breach::packTransforms(s.world.data() + b, e - b, glm::dvec3(1.0, 2.0, 3.0), dst + b * breach::kTransformFloats,
                           s.finite.data() + b, stores);
}

struct WorkRow { // upload.csv
    uint64_t objects;
    std::string what, runner;
    unsigned threads;
    double ms, gbps, fraction;
};
struct SizeRow { // record_size.csv
    uint64_t objects;
    unsigned recordBytes, threads;
    double ms;
};
struct ForkRow { // forkjoin.csv
    unsigned threads;
    double poolMs, tbbMs;
};
struct AfterRow { // gl_after.csv
    uint64_t objects;
    std::string scenario;
    unsigned threads;
    double workMs, callsUs;
};
struct PlacementRow { // placement.csv
    uint64_t objects;
    std::string placement;
    unsigned threads;
    double packMs, copyCallUs, copyGpuMs;
};
struct BoundsRow { // caster_bounds.csv
    uint64_t objects;
    unsigned threads;
    double ms;
};

struct Results {
    std::vector<WorkRow> work;
    std::vector<SizeRow> sizes;
    std::vector<ForkRow> forks;
    std::vector<AfterRow> after;
    std::vector<PlacementRow> placements;
    std::vector<BoundsRow> bounds;
};

// The tables, in the order the program prints them. A failure (fork-join, placement) is the exit code after the
// error line; 0 otherwise.
std::vector<WorkRow> workTable(const Setup& s);
std::vector<SizeRow> recordSizeTable(const Setup& s);
int forkJoinTable(const Setup& s, std::vector<ForkRow>& out);
std::vector<AfterRow> glAfterTable(const Setup& s);
int placementTable(const Setup& s, std::vector<PlacementRow>& out);
std::vector<BoundsRow> casterBoundsTable(const Setup& s);

// upload.csv, record_size.csv, gl_after.csv, placement.csv, caster_bounds.csv, forkjoin.csv and upload.json in dir.
void writeResults(const std::string& dir, const Setup& s, const std::string& context, const Results& r);

} // namespace upload
