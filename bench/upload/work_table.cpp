// The main table: memcpy, pack and pack-c of each object count on 1 thread and, split the same way, on the
// TaskPool and on oneTBB, for every thread count asked (upload.csv).
#include "upload_bench.h"

#include <cstdio>
#include <cstring>

namespace upload {

using namespace breach;

namespace {

using Part = std::function<void(size_t, size_t)>;

// memcpy of records already made, or the pack with streaming (pack) or plain (pack-c) stores, into the mapped buffer.
Part work(const Setup& s, const std::string& what) {
    if (what == "memcpy")
        return [&s](size_t b, size_t e) {
            std::memcpy(s.mapped + b * kTransformFloats, s.host.data() + b * kTransformFloats, (e - b) * kTransformBytes);
        };
    const TransformStores stores = what == "pack" ? TransformStores::Streaming : TransformStores::Cached;
    return [&s, stores](size_t b, size_t e) { pack(s, b, e, s.mapped, stores); };
}

} // namespace

std::vector<WorkRow> workTable(const Setup& s) {
    std::vector<WorkRow> rows;
    std::printf("%-9s %-7s %-5s %7s %10s %9s %9s\n", "objects", "work", "lib", "threads", "ms median", "GB/s", "memcpy/x");
    for (uint64_t n : s.objects) {
        const double recordBytes = double(n) * double(kTransformBytes);
        std::vector<double> memcpyMs(s.threadCounts.size() + 1, 0.0);
        for (size_t ti = 0; ti < s.threadCounts.size(); ++ti) {
            const unsigned t = unsigned(s.threadCounts[ti]);
            platform::TaskPool pool(t);
            tbb::task_arena arena{int(t)};
            // pack: the library's (streaming stores); pack-c: the same with plain stores, which keep the records in
            // the caches (memcpy of this size uses plain stores too).
            for (const std::string what : {"memcpy", "pack", "pack-c"}) {
                const Part part = work(s, what);
                for (const std::string lib : {"pool", "tbb"}) {
                    if (t == 1 && lib == "tbb") continue; // one thread is one thread: the pool runs it inline
                    const bool onPool = lib == "pool";
                    const double m = medianRun(s, [&] {
                        if (onPool) {
                            pool.parallelFor(n, 1, part);
                        } else {
                            tbbFor(arena, n, t, part);
                        }
                    });
                    if (what == "memcpy" && onPool) memcpyMs[ti] = m;
                    WorkRow row{n, what, t == 1 ? "1 thread" : lib, t, m, recordBytes / (m * 1e6),
                                memcpyMs[ti] > 0.0 ? memcpyMs[ti] / m : 0.0};
                    rows.push_back(row);
                    std::printf("%-9llu %-7s %-5s %7u %10.4f %9.2f %9.2f\n", (unsigned long long)n, what.c_str(),
                                row.runner == "1 thread" ? "-" : lib.c_str(), t, m, row.gbps, row.fraction);
                }
            }
        }
    }
    return rows;
}

} // namespace upload
