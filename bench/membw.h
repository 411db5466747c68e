// The memory-bandwidth limit of the object upload, measured in the benchmark's own run: memcpy from host memory into
// a persistently mapped coherent GL buffer (what the upload ring is), split over threads as the upload splits it.
#pragma once

#include <cstddef>

namespace bench {

// GB/s (1e9 bytes) of memcpy of `bytes` into a fresh mapped buffer on `threads` threads (the library's TaskPool):
// the median of 9 runs 4 ms apart (so workers start asleep, as in a frame loop), after two warm-up runs. Needs a
// current GL context. 0 when the buffer cannot be mapped.
double mappedMemcpyGBps(size_t bytes, unsigned threads);

} // namespace bench
