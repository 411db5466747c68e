// The fixed worker pool.
#include "breach/platform/task_pool.h"

#include <algorithm>
#include <chrono>

#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
#include <immintrin.h>
#define BREACH_CPU_RELAX() _mm_pause()
#else
#define BREACH_CPU_RELAX() std::this_thread::yield()
#endif

namespace breach::platform {

TaskPool::TaskPool(unsigned threads) : cores_(hardwareThreads()) {
    for (unsigned k = 1; k < std::max(1u, threads); ++k) {
        workers_.push_back(std::make_unique<Worker>());
        Worker& w = *workers_.back();
        w.thread = std::thread([this, &w, k] { work(w, k); });
    }
}

TaskPool::~TaskPool() {
    for (auto& w : workers_) {
        {
            std::lock_guard<std::mutex> lock(w->mutex);
            w->stop = true;
        }
        w->wake.notify_one();
    }
    for (auto& w : workers_) w->thread.join();
}

unsigned uploadThreads(size_t n, unsigned cores, unsigned requested) {
    unsigned most = requested > 0 ? requested : (cores <= 2 ? 1u : cores - 1);
    size_t byWork = std::max<size_t>(1, n / kUploadMinPerThread);
    return unsigned(std::max<size_t>(1, std::min<size_t>(most, byWork)));
}

unsigned TaskPool::hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

unsigned TaskPool::parallelFor(size_t n, size_t minPerThread, const std::function<void(size_t, size_t)>& fn) {
    if (n == 0) return 0;
    const size_t byWork = (n + std::max<size_t>(1, minPerThread) - 1) / std::max<size_t>(1, minPerThread);
    const unsigned parts = unsigned(std::min<size_t>(threads(), byWork));
    if (parts <= 1) {
        fn(0, n);
        return 1;
    }
    job_ = &fn;
    n_ = n;
    parts_ = parts;
    ++generation_;
    pending_.store(parts - 1, std::memory_order_relaxed);
    for (unsigned k = 1; k < parts; ++k) {
        Worker& w = *workers_[k - 1];
        {
            std::lock_guard<std::mutex> lock(w.mutex);
            w.generation = generation_;
        }
        w.wake.notify_one();
    }
    fn(0, n / parts);
    // Spinning only pays where every part has a core; on an oversubscribed machine it would take the core of a
    // worker that has yet to run.
    if (parts <= cores_) {
        const auto until = std::chrono::steady_clock::now() + std::chrono::nanoseconds(kSpinNs);
        for (unsigned spin = 1; pending_.load(std::memory_order_acquire) != 0; ++spin) {
            BREACH_CPU_RELAX();
            if (spin % 64 == 0 && std::chrono::steady_clock::now() >= until) break;
        }
    }
    if (pending_.load(std::memory_order_acquire) != 0) {
        std::unique_lock<std::mutex> lock(doneMutex_);
        done_.wait(lock, [this] { return pending_.load(std::memory_order_acquire) == 0; });
    }
    job_ = nullptr;
    return parts;
}

void TaskPool::work(Worker& w, unsigned index) {
    uint64_t seen = 0;
    for (;;) {
        {
            std::unique_lock<std::mutex> lock(w.mutex);
            w.wake.wait(lock, [&] { return w.stop || w.generation != seen; });
            if (w.stop) return;
            seen = w.generation;
        }
        // Woken only for loops with a part for this index (index < parts_).
        (*job_)(n_ * index / parts_, n_ * (index + 1) / parts_);
        if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard<std::mutex> lock(doneMutex_); // orders the notify after a caller's predicate check
            done_.notify_one();
        }
    }
}

} // namespace breach::platform
