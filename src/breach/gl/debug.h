// KHR_debug message routing: errors become counted, named failures (tests fail on any), the rest is filtered.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

namespace breach::gl {

struct DebugMessage {
    bool isError;       // GL_DEBUG_TYPE_ERROR or high severity
    std::string text;   // "<type>/<severity>: message"
};
using DebugHandler = std::function<void(const DebugMessage&)>;

// Enables synchronous debug output on the current context (needs a debug context or KHR_debug); messages of
// notification severity are dropped. Returns false when the context has no debug output.
bool installDebugOutput(DebugHandler handler);
uint64_t debugErrorCount();
std::string lastDebugError();

} // namespace breach::gl
