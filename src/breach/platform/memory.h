// The process heap's policy, where the C library lets a program set it.
#pragma once

#include <cstddef>

namespace breach::platform {

// Keeps up to `bytes` of freed memory at the top of the heap instead of returning it to the system. Mesa's
// llvmpipe allocates and frees its vertex buffers for every draw; with glibc's default trim threshold (128 KiB)
// each free above it shrank the heap (brk) and the next draw faulted fresh pages in: on the GPU-driven renderers'
// vertex-pulling draws that was a third of an llvmpipe frame (bench/RESULTS.md, issue #13). Process-wide and
// idempotent; returns false where the C library has no such setting (then it does nothing).
bool keepFreedHeapMemory(size_t bytes);

} // namespace breach::platform
