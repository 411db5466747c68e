// A small fixed pool of worker threads for data-parallel loops on the frame's critical path (the object transform
// upload): parallelFor splits [0, n) into one contiguous range per thread, the caller runs the first, and returns
// when all are done. Workers sleep on a condition variable between loops. Standard library only (std::thread), so
// it builds wherever the library does. Chosen over oneTBB after measuring both (bench/upload, bench/RESULTS.md).
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace breach::platform {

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
    void parallelFor(size_t n, size_t minPerThread, const std::function<void(size_t, size_t)>& fn);

    // The logical cores the system reports (at least 1).
    static unsigned hardwareThreads();

private:
    void work(unsigned index);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(size_t, size_t)>* job_ = nullptr;
    size_t n_ = 0;
    unsigned parts_ = 0, pending_ = 0;
    uint64_t generation_ = 0;
    bool stop_ = false;
};

} // namespace breach::platform
