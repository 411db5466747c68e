// The helpers every table shares.
#include "upload_bench.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

#include <algorithm>

namespace upload {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void tbbFor(tbb::task_arena& arena, size_t n, unsigned t, const std::function<void(size_t, size_t)>& part) {
    arena.execute([&] {
        tbb::parallel_for(tbb::blocked_range<size_t>(0, n, std::max<size_t>(1, n / t)),
                          [&](const tbb::blocked_range<size_t>& range) { part(range.begin(), range.end()); },
                          tbb::static_partitioner());
    });
}

} // namespace upload
