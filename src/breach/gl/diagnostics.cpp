// Warning routing.
#include "breach/gl/diagnostics.h"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace breach {

namespace {
std::mutex g_mutex;
WarningHandler g_handler;
std::atomic<uint64_t> g_count{0};
} // namespace

WarningHandler setWarningHandler(WarningHandler handler) {
    std::lock_guard<std::mutex> lock(g_mutex);
    std::swap(g_handler, handler);
    return handler;
}

void warn(const std::string& text) {
    ++g_count;
    std::lock_guard<std::mutex> lock(g_mutex);
    if (g_handler) g_handler(text);
    else std::fprintf(stderr, "warning: %s\n", text.c_str());
}

uint64_t warningCount() { return g_count.load(); }

} // namespace breach
