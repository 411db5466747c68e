// The floor of any loop split over sleeping workers: one empty part per thread, runs --gap-ms apart, on the pool and
// on oneTBB. Whatever a frame's split loop does, it costs at least this (wake-ups and the join; forkjoin.csv).
#include "upload_bench.h"

#include "common/cli.h"

#include <atomic>
#include <cstdio>

namespace upload {

int forkJoinTable(const Setup& s, std::vector<ForkRow>& forks) {
    std::printf("\nFork-join of an empty loop (one empty part per thread):\n%7s %10s %10s\n", "threads", "pool ms",
                "oneTBB ms");
    for (uint64_t tc : s.threadCounts) {
        const unsigned t = unsigned(tc);
        if (t < 2) continue;
        breach::platform::TaskPool pool(t);
        tbb::task_arena arena{int(t)};
        std::atomic<unsigned> parts{0};
        const std::function<void(size_t, size_t)> empty = [&](size_t, size_t) {
            parts.fetch_add(1, std::memory_order_relaxed);
        };
        std::vector<double> poolMs, tbbMs;
        for (uint32_t r = 0; r < s.reps + 2; ++r) {
            for (int lib = 0; lib < 2; ++lib) {
                s.gap();
                breach::CpuTimer timer;
                if (lib == 0) {
                    pool.parallelFor(t, 1, empty);
                } else {
                    tbbFor(arena, t, t, empty);
                }
                if (r >= 2) (lib == 0 ? poolMs : tbbMs).push_back(timer.ms());
            }
        }
        if (parts.load() != 2 * (s.reps + 2) * t) return breach::cli::fail(2, "fork-join", "a loop lost a part");
        forks.push_back({t, median(poolMs), median(tbbMs)});
        std::printf("%7u %10.4f %10.4f\n", t, forks.back().poolMs, forks.back().tbbMs);
    }
    return 0;
}

} // namespace upload
