// Warnings the library raises at run time (a fence wait that timed out, objects skipped for non-finite
// transforms): one line each, to stderr unless the application routes them elsewhere (tests count them).
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace breach {

using WarningHandler = std::function<void(const std::string&)>;

// Replaces the handler (nullptr restores the default, "warning: <text>" on stderr); returns the previous one.
WarningHandler setWarningHandler(WarningHandler handler);
void warn(const std::string& text);
// Warnings raised so far in this process.
uint64_t warningCount();

} // namespace breach
