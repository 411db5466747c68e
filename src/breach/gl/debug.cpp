// KHR_debug callback: synchronous so that the failing call is on the stack when a test breaks on it.
#include "breach/gl/debug.h"

#include "breach/gl/gl.h"

#include <mutex>

namespace breach::gl {
namespace {
DebugHandler g_handler;
uint64_t g_errors = 0;
std::string g_last;
std::mutex g_mutex;

const char* typeName(GLenum t) {
    switch (t) {
    case GL_DEBUG_TYPE_ERROR: return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined";
    case GL_DEBUG_TYPE_PORTABILITY: return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    default: return "other";
    }
}
const char* severityName(GLenum s) {
    switch (s) {
    case GL_DEBUG_SEVERITY_HIGH: return "high";
    case GL_DEBUG_SEVERITY_MEDIUM: return "medium";
    case GL_DEBUG_SEVERITY_LOW: return "low";
    default: return "notification";
    }
}

void GLAD_API_PTR onMessage(GLenum, GLenum type, GLuint, GLenum severity, GLsizei length, const GLchar* message,
                            const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
    DebugMessage m;
    m.isError = type == GL_DEBUG_TYPE_ERROR || type == GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR;
    m.text = std::string(typeName(type)) + "/" + severityName(severity) + ": " +
             (length >= 0 ? std::string(message, size_t(length)) : std::string(message));
    DebugHandler h;
    {
        std::lock_guard<std::mutex> lock(g_mutex);
        if (m.isError) {
            ++g_errors;
            g_last = m.text;
        }
        h = g_handler;
    }
    if (h) h(m);
}
} // namespace

bool installDebugOutput(DebugHandler handler) {
    {
        std::lock_guard<std::mutex> lock(g_mutex);
        g_handler = std::move(handler);
    }
    if (!glDebugMessageCallback) return false;
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onMessage, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr, GL_FALSE);
    return true;
}

uint64_t debugErrorCount() {
    std::lock_guard<std::mutex> lock(g_mutex);
    return g_errors;
}
std::string lastDebugError() {
    std::lock_guard<std::mutex> lock(g_mutex);
    return g_last;
}

} // namespace breach::gl
