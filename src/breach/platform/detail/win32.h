// Private to platform/ on Windows: <windows.h> as platform/ includes it (no min/max macros, no rarely used parts),
// and the system's message for an error code.
#pragma once

#if defined(_WIN32)
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX
#endif
#include <windows.h>

#include <string>

namespace breach::platform {
// FormatMessage's text for `code` (a GetLastError value), without the trailing period and line break, then the
// number: "The system cannot find the file specified (2)".
std::string win32ErrorText(DWORD code);
} // namespace breach::platform
#endif
