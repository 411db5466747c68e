// The fixed worker pool.
#include "breach/platform/task_pool.h"

#include <algorithm>

namespace breach::platform {

TaskPool::TaskPool(unsigned threads) {
    for (unsigned k = 1; k < std::max(1u, threads); ++k) workers_.emplace_back([this, k] { work(k); });
}

TaskPool::~TaskPool() {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (std::thread& t : workers_) t.join();
}

unsigned TaskPool::hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

void TaskPool::parallelFor(size_t n, size_t minPerThread, const std::function<void(size_t, size_t)>& fn) {
    if (n == 0) return;
    const size_t byWork = (n + std::max<size_t>(1, minPerThread) - 1) / std::max<size_t>(1, minPerThread);
    const unsigned parts = unsigned(std::min<size_t>(threads(), byWork));
    if (parts <= 1) {
        fn(0, n);
        return;
    }
    {
        std::lock_guard<std::mutex> lock(mutex_);
        job_ = &fn;
        n_ = n;
        parts_ = parts;
        pending_ = parts - 1;
        ++generation_;
    }
    wake_.notify_all();
    fn(0, n / parts);
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [this] { return pending_ == 0; });
    job_ = nullptr;
}

void TaskPool::work(unsigned index) {
    uint64_t seen = 0;
    for (;;) {
        const std::function<void(size_t, size_t)>* job;
        size_t n;
        unsigned parts;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            job = job_;
            n = n_;
            parts = parts_;
        }
        if (index >= parts) continue; // this loop has fewer parts than threads
        (*job)(n * index / parts, n * (index + 1) / parts);
        std::lock_guard<std::mutex> lock(mutex_);
        if (--pending_ == 0) done_.notify_one();
    }
}

} // namespace breach::platform
