// A small fixed pool of worker threads for data-parallel loops on the frame's critical path (the object transform
// upload, the shadow casters' bounds): parallelFor splits [0, n) into one contiguous range per thread, the caller
// runs the first, and returns when all are done. Standard library only (std::thread), so it builds wherever the
// library does. Chosen over oneTBB after measuring both (bench/upload, bench/RESULTS.md).
//
// Each worker sleeps on its own mutex and condition variable, and the caller wakes only the workers a loop uses, one
// by one: with one shared mutex every woken worker had to take it in turn to leave its wait, a convoy that cost a
// 15-thread loop ~0.13 ms on the H100 host whatever its size (memcpy of 3 MB on 15 threads 0.166 ms, on 1 thread
// 0.385). Completion is an atomic count; the caller spins on it a short while (its own part takes as long as the
// others', so they finish about when it does) before it sleeps.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace breach::platform {

// Threads for a frame's loops over every object (the full transform upload, the shadow casters' bounds) of n objects
// on a machine with `cores` logical cores: 1 on 2 cores or fewer (the GL driver's own threads, llvmpipe's rasteriser
// among them, need the other), else up to cores - 1, one per kUploadMinPerThread objects. requested > 0 overrides the
// core count (RenderOptions::uploadThreads, the bench's thread sweep). 4 096: on the H100 host (16 cores) packing
// 64 000 records took 0.402 ms on 4 pool threads, 0.266 on 8 and 0.208 on 15 (breach-upload-bench, runs 4 ms apart
// so every loop wakes its workers; bench/RESULTS.md): more threads paid down to 4 267 records each. It was 16 384
// (3 threads at 64 000) when the frame rows were measured.
constexpr size_t kUploadMinPerThread = 4096;
unsigned uploadThreads(size_t n, unsigned cores, unsigned requested);

class TaskPool {
public:
    // threads: how many run a loop, the caller included (1 = no workers: every loop runs on the caller).
    explicit TaskPool(unsigned threads);
    ~TaskPool();
    TaskPool(const TaskPool&) = delete;
    TaskPool& operator=(const TaskPool&) = delete;

    unsigned threads() const { return unsigned(workers_.size()) + 1; }

    // fn(begin, end) over [0, n): min(threads(), ceil(n / minPerThread)) contiguous parts of equal size, in order
    // of the thread index (part k covers [k n / parts, (k+1) n / parts)). Not re-entrant: one loop at a time.
    // Returns the number of parts (0 for an empty range).
    unsigned parallelFor(size_t n, size_t minPerThread, const std::function<void(size_t, size_t)>& fn);

    // The logical cores the system reports (at least 1).
    static unsigned hardwareThreads();

    // How long the caller spins on the workers' completion before it sleeps.
    static constexpr int64_t kSpinNs = 200000;

private:
    struct Worker {
        std::mutex mutex;
        std::condition_variable wake;
        uint64_t generation = 0; // the loop it was last woken for (under mutex)
        bool stop = false;
        std::thread thread;
    };
    void work(Worker& w, unsigned index);

    std::vector<std::unique_ptr<Worker>> workers_;
    // The loop being run: written by the caller before it wakes the workers (under each one's mutex, which orders
    // the writes before the worker's reads), read only by the workers it woke.
    const std::function<void(size_t, size_t)>* job_ = nullptr;
    size_t n_ = 0;
    unsigned parts_ = 0;
    uint64_t generation_ = 0;
    unsigned cores_ = 1;
    std::atomic<unsigned> pending_{0}; // woken workers still running their part
    std::mutex doneMutex_;
    std::condition_variable done_;
};

} // namespace breach::platform
