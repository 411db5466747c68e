// Shared libraries the process has loaded.
#pragma once

#include <initializer_list>

namespace breach::platform {

// Keeps every loaded shared library whose file name contains one of `nameParts` mapped until the process exits,
// even when its loader later unloads it. Sanitizer builds use it so that LeakSanitizer, which reports at exit, can
// still name the frames of drivers that are unloaded before then. A no-op where the system has no such notion.
void keepLoadedLibrariesMapped(std::initializer_list<const char*> nameParts);

} // namespace breach::platform
