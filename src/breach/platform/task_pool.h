// A small fixed pool of worker threads for data-parallel loops on the frame's critical path (the object transform
// upload): parallelFor splits [0, n) into one contiguous range per thread, runs them (the caller the first one, or,
// for a pool made with callerTakesPart = false, none: it waits), and returns when all are done. Workers sleep on a condition variable between loops. Standard library only (std::thread), so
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
    // threads: how many run a loop (1 = no workers: every loop runs on the caller). callerTakesPart: the caller is
    // one of them (threads - 1 workers), or it only waits while `threads` workers run the parts, so what it had in
    // its core's caches stays there (the upload's caller goes on to make GL calls, whose driver state the pack's
    // streaming would otherwise evict). A loop of one part always runs on the caller.
    explicit TaskPool(unsigned threads, bool callerTakesPart = true);
    ~TaskPool();
    TaskPool(const TaskPool&) = delete;
    TaskPool& operator=(const TaskPool&) = delete;

    unsigned threads() const { return threads_; }
    bool callerTakesPart() const { return callerTakesPart_; }

    // fn(begin, end) over [0, n): min(threads(), ceil(n / minPerThread)) contiguous parts of equal size, in order
    // of the thread index (part k covers [k n / parts, (k+1) n / parts)). Not re-entrant: one loop at a time.
    void parallelFor(size_t n, size_t minPerThread, const std::function<void(size_t, size_t)>& fn);

    // The logical cores the system reports (at least 1).
    static unsigned hardwareThreads();

private:
    void work(unsigned index);

    unsigned threads_ = 1;
    bool callerTakesPart_ = true;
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
