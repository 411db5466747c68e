// What a smaller record would save (issue #13 names position + quaternion + scale as the alternative to the 48-byte
// 3x4): memcpy of each count's records at 24 (position, snorm16 quaternion, uniform scale), 32, 40 and 48 bytes into
// the mapped buffer, on 1 and on the most threads, runs --gap-ms apart. Bytes over time is the write rate at that
// size; if the 64 000-object rows do not fall with the bytes, the record size is not the limit (record_size.csv).
#include "upload_bench.h"

#include <cstdio>
#include <cstring>

namespace upload {

std::vector<SizeRow> recordSizeTable(const Setup& s) {
    std::vector<SizeRow> sizes;
    std::printf("\nmemcpy by record size (into the mapped buffer):\n%-9s %7s %7s %10s %9s\n", "objects", "bytes",
                "threads", "ms median", "GB/s");
    for (uint64_t n : s.objects) {
        for (uint64_t tc : {uint64_t(1), s.threadCounts.back()}) {
            const unsigned t = unsigned(tc);
            breach::platform::TaskPool pool(t);
            for (unsigned rb : {24u, 32u, 40u, 48u}) {
                auto* dst = reinterpret_cast<uint8_t*>(s.mapped);
                const auto* src = reinterpret_cast<const uint8_t*>(s.host.data());
                const double ms = medianRun(s, [&] {
                    pool.parallelFor(n, 1, [&](size_t b, size_t e) { std::memcpy(dst + b * rb, src + b * rb, (e - b) * rb); });
                });
                sizes.push_back({n, rb, t, ms});
                std::printf("%-9llu %7u %7u %10.4f %9.2f\n", (unsigned long long)n, rb, t, ms, double(n) * rb / (ms * 1e6));
            }
            if (t == 1 && s.threadCounts.back() == 1) break;
        }
    }
    return sizes;
}

} // namespace upload
