// Heap policy: glibc's mallopt; elsewhere nothing.
#include "breach/platform/memory.h"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace breach::platform {

bool keepFreedHeapMemory(size_t bytes) {
#if defined(__GLIBC__)
    return mallopt(M_TRIM_THRESHOLD, int(bytes > size_t(INT_MAX) ? INT_MAX : bytes)) == 1;
#else
    (void)bytes;
    return false;
#endif
}

} // namespace breach::platform
