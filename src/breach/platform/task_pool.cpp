// The fixed worker pool.
#include "breach/platform/task_pool.h"

#include <algorithm>
#include <chrono>

#if defined(__linux__)
#include <pthread.h>
#include <sched.h>
#endif

#if defined(__x86_64__) || defined(_M_X64) || defined(__i386__)
#include <immintrin.h>
#define BREACH_CPU_RELAX() _mm_pause()
#else
#define BREACH_CPU_RELAX() std::this_thread::yield()
#endif

namespace breach::platform {

unsigned uploadThreads(size_t n, unsigned cores, unsigned requested) {
    unsigned most = requested > 0 ? requested : (cores <= 2 ? 1u : cores - 1);
    size_t byWork = std::max<size_t>(1, n / kUploadMinPerThread);
    return unsigned(std::max<size_t>(1, std::min<size_t>(most, byWork)));
}

int runOnAnotherCore(const std::function<void()>& fn, bool spinWait) {
    int avoided = -1;
#if defined(__linux__)
    cpu_set_t allowed;
    CPU_ZERO(&allowed);
    const int here = sched_getcpu();
    if (here >= 0 && here < CPU_SETSIZE && sched_getaffinity(0, sizeof allowed, &allowed) == 0 &&
        CPU_ISSET(here, &allowed) && CPU_COUNT(&allowed) > 1) {
        CPU_CLR(here, &allowed);
        avoided = here;
    }
#endif
    std::atomic<bool> done{false};
    std::thread t([&] {
#if defined(__linux__)
        // Set by the thread itself before fn: the kernel moves it off a CPU it may no longer use at once.
        if (avoided >= 0 && pthread_setaffinity_np(pthread_self(), sizeof allowed, &allowed) != 0) avoided = -1;
#endif
        fn();
        done.store(true, std::memory_order_release);
    });
    if (spinWait)
        while (!done.load(std::memory_order_acquire)) BREACH_CPU_RELAX();
    t.join();
    return avoided;
}

namespace {
int64_t nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

// Spins (pausing the core) until done() or ns have passed; returns done()'s last answer. The clock is read every
// 64 tries. The caller's wait for its workers and a worker's linger for the next loop.
template <class Done>
bool spinFor(int64_t ns, Done done) {
    const int64_t until = nowNs() + ns;
    for (unsigned spin = 1;; ++spin) {
        if (done()) return true;
        if (spin % 64 == 0 && nowNs() >= until) return false;
        BREACH_CPU_RELAX();
    }
}
} // namespace

TaskPool::TaskPool(unsigned threads, int64_t lingerNs) : cores_(hardwareThreads()), linger_(std::max<int64_t>(0, lingerNs)) {
    slots_ = std::make_unique<std::atomic<uint64_t>[]>(std::max(1u, threads));
    for (unsigned k = 0; k < std::max(1u, threads); ++k) slots_[k].store(claimed(0), std::memory_order_relaxed);
    for (unsigned k = 1; k < std::max(1u, threads); ++k) {
        workers_.push_back(std::make_unique<Worker>());
        Worker& w = *workers_.back();
        w.thread = std::thread([this, &w, k] { work(w, k); });
    }
}

TaskPool::~TaskPool() {
    stop_.store(true, std::memory_order_relaxed);
    for (auto& w : workers_) {
        { std::lock_guard<std::mutex> lock(w->mutex); } // a worker between its predicate check and its sleep
        w->wake.notify_one();
    }
    for (auto& w : workers_) w->thread.join();
}

unsigned TaskPool::hardwareThreads() { return std::max(1u, std::thread::hardware_concurrency()); }

std::unique_ptr<TaskPool> TaskPool::forObjects(size_t n, unsigned requested, int64_t lingerNs) {
    return std::make_unique<TaskPool>(uploadThreads(n, hardwareThreads(), requested), lingerNs);
}

void TaskPool::runPart(unsigned k) {
    const unsigned parts = parts_; // read before the count: once it is full the caller may start the next loop
    (*job_)(n_ * k / parts, n_ * (k + 1) / parts);
    if (finished_.fetch_add(1, std::memory_order_acq_rel) + 1 == parts) {
        std::lock_guard<std::mutex> lock(doneMutex_); // orders the notify after a caller's predicate check
        done_.notify_one();
    }
}

void TaskPool::planLinger(unsigned parts) {
    const int64_t start = nowNs(); // the intervals between loop starts decide what the workers do after this one
    if (lastStartNs_ >= 0) {
        intervals_[intervalCount_ % kLingerHistory] = start - lastStartNs_;
        ++intervalCount_;
    }
    lastStartNs_ = start;
    // After this loop the workers spin for the next one where loops come within the linger time of each other;
    // where they come regularly (the last intervals within 1.5x of each other) but farther apart, they sleep until
    // half the linger time before the shortest of those intervals has passed again, then spin until half the linger
    // after the longest would have.
    const bool known = parts <= cores_ && intervalCount_ >= kLingerHistory;
    int64_t shortest = known ? intervals_[0] : 0, longest = shortest;
    for (unsigned k = 1; known && k < kLingerHistory; ++k) {
        shortest = std::min(shortest, intervals_[k]);
        longest = std::max(longest, intervals_[k]);
    }
    const bool frequent = known && longest <= linger_;
    const bool regular = known && !frequent && 2 * longest <= 3 * shortest;
    lingerAfter_.store(frequent ? linger_ : 0, std::memory_order_relaxed);
    aheadSpin_.store(regular ? linger_ + (longest - shortest) : 0, std::memory_order_relaxed);
    wakeAt_.store(regular ? start + shortest - linger_ / 2 : 0, std::memory_order_relaxed);
}

unsigned TaskPool::parallelFor(size_t n, size_t minPerThread, const std::function<void(size_t, size_t)>& fn) {
    if (n == 0) return 0;
    const size_t byWork = (n + std::max<size_t>(1, minPerThread) - 1) / std::max<size_t>(1, minPerThread);
    const unsigned parts = unsigned(std::min<size_t>(threads(), byWork));
    if (parts <= 1) {
        fn(0, n);
        return 1;
    }
    if (linger_ > 0) planLinger(parts);
    job_ = &fn;
    n_ = n;
    parts_ = parts;
    ++generation_;
    finished_.store(0, std::memory_order_relaxed);
    for (unsigned k = 1; k < parts; ++k) slots_[k].store(open(generation_), std::memory_order_relaxed);
    for (unsigned k = 1; k < parts; ++k) {
        Worker& w = *workers_[k - 1];
        {
            // Publishes the job and the slots to the worker, asleep (the mutex) or spinning (the release store).
            std::lock_guard<std::mutex> lock(w.mutex);
            w.generation.store(generation_, std::memory_order_release);
        }
        w.wake.notify_one();
    }
    runPart(0);
    // The parts whose worker has not woken yet run here, last first (the last woken first): the loop never waits
    // for a sleeping thread to start, only for the parts that have started.
    for (unsigned k = parts - 1; k >= 1; --k) {
        uint64_t expect = open(generation_);
        if (slots_[k].compare_exchange_strong(expect, claimed(generation_), std::memory_order_acq_rel)) runPart(k);
    }
    // Spinning only pays where every part has a core; on an oversubscribed machine it would take the core of a
    // worker that is running a part.
    if (parts <= cores_) spinFor(kSpinNs, [&] { return finished_.load(std::memory_order_acquire) == parts; });
    if (finished_.load(std::memory_order_acquire) != parts) {
        std::unique_lock<std::mutex> lock(doneMutex_);
        done_.wait(lock, [&] { return finished_.load(std::memory_order_acquire) == parts; });
    }
    job_ = nullptr;
    return parts;
}

unsigned parallelFor(TaskPool* pool, size_t n, size_t minPerThread, const std::function<void(size_t, size_t)>& fn) {
    if (pool) return pool->parallelFor(n, minPerThread, fn);
    if (n == 0) return 0;
    fn(0, n);
    return 1;
}

void TaskPool::work(Worker& w, unsigned index) {
    uint64_t seen = 0;
    int64_t spinNs = 0, wakeAtNs = 0, aheadSpinNs = 0;
    const auto event = [&] {
        return stop_.load(std::memory_order_relaxed) || w.generation.load(std::memory_order_relaxed) != seen;
    };
    for (;;) {
        bool spinning = false;
        if (spinNs == 0 && wakeAtNs > 0) { // regular loops: asleep until shortly before the next one is due
            std::unique_lock<std::mutex> lock(w.mutex);
            const auto at = std::chrono::steady_clock::time_point(std::chrono::nanoseconds(wakeAtNs));
            if (!w.wake.wait_until(lock, at, event)) {
                wakesAhead_.fetch_add(1, std::memory_order_relaxed);
                spinNs = aheadSpinNs;
            }
            wakeAtNs = 0; // an event before then is handled below, as after any wait
        }
        if (spinNs > 0) { // the next loop may come soon: watch for it without sleeping
            lingers_.fetch_add(1, std::memory_order_relaxed);
            spinFor(spinNs, [&] {
                return stop_.load(std::memory_order_relaxed) || w.generation.load(std::memory_order_acquire) != seen;
            });
            if (stop_.load(std::memory_order_relaxed)) return;
            spinning = w.generation.load(std::memory_order_acquire) != seen;
            spinNs = 0;
        }
        if (!spinning) {
            std::unique_lock<std::mutex> lock(w.mutex);
            w.wake.wait(lock, event);
            if (stop_.load(std::memory_order_relaxed)) return;
        }
        seen = w.generation.load(std::memory_order_acquire);
        // Its part, unless the caller took it first. A worker that wakes after the loop ended finds its slot
        // claimed (or opened for a later loop, whose generation it will see next) and touches nothing else.
        uint64_t expect = open(seen);
        if (slots_[index].compare_exchange_strong(expect, claimed(seen), std::memory_order_acq_rel)) {
            if (spinning) takenSpinning_.fetch_add(1, std::memory_order_relaxed);
            runPart(index);
        }
        spinNs = lingerAfter_.load(std::memory_order_relaxed);
        wakeAtNs = spinNs ? 0 : wakeAt_.load(std::memory_order_relaxed);
        aheadSpinNs = aheadSpin_.load(std::memory_order_relaxed);
    }
}

} // namespace breach::platform
