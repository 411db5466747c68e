#include "breach/platform/libraries.h"

#if defined(__linux__)
#include <cstring>
#include <dlfcn.h>
#include <link.h>
#include <vector>
#endif

namespace breach::platform {

#if defined(__linux__)
void keepLoadedLibrariesMapped(std::initializer_list<const char*> nameParts) {
    std::vector<const char*> parts(nameParts);
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* data) {
            const auto& wanted = *static_cast<std::vector<const char*>*>(data);
            const char* n = info->dlpi_name;
            if (!n) return 0;
            for (const char* part : wanted)
                if (std::strstr(n, part)) {
                    // RTLD_NOLOAD: only libraries already loaded; RTLD_NODELETE: never unmapped.
                    dlopen(n, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
                    break;
                }
            return 0;
        },
        &parts);
}
#else
void keepLoadedLibrariesMapped(std::initializer_list<const char*>) {}
#endif

} // namespace breach::platform
