// GL loading and the call counter behind glad's debug hooks.
#include "breach/gl/loader.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>

namespace breach::gl {
namespace {
std::atomic<uint64_t> g_calls{0};

std::atomic<bool> g_trace{false};

// Per-call profile: one context per thread is how the library uses GL, so the profile is the calling thread's.
thread_local bool t_profiling = false;
thread_local std::chrono::steady_clock::time_point t_callStart;
thread_local std::unordered_map<const char*, CallTime> t_profile; // glad passes each entry point's name literal

void countCall(const char* name, GLADapiproc, int, ...) {
    g_calls.fetch_add(1, std::memory_order_relaxed);
    if (g_trace.load(std::memory_order_relaxed)) std::fprintf(stderr, "gl: %s\n", name);
    if (t_profiling) t_callStart = std::chrono::steady_clock::now();
}
// glad's default post hook calls glGetError after every call, a pipeline stall on real drivers; errors are
// reported through KHR_debug instead (gl/debug.h).
void postCall(void*, const char* name, GLADapiproc, int, ...) {
    if (!t_profiling) return;
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t_callStart).count();
    CallTime& c = t_profile[name];
    ++c.calls;
    c.ns += ns;
}
} // namespace

bool loadGL(GLADloadfunc getProc, std::string& why) {
    int version = gladLoadGL(getProc);
    if (version == 0) {
        why = "could not load GL entry points";
        return false;
    }
    // BREACH_GL_TRACE=1: every GL call's name on stderr, to see what a frame's gl_calls are made of.
    const char* trace = std::getenv("BREACH_GL_TRACE");
    g_trace = trace && std::string(trace) == "1";
    gladSetGLPreCallback(countCall);
    gladSetGLPostCallback(postCall);
    int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major < 4 || (major == 4 && minor < 5)) {
        why = "OpenGL 4.5 core is required, the context has " + std::to_string(major) + "." + std::to_string(minor);
        return false;
    }
    return true;
}

uint64_t callCount() { return g_calls.load(std::memory_order_relaxed); }

void setCallProfiling(bool on) { t_profiling = on; }
void resetCallProfile() { t_profile.clear(); }
std::vector<CallTime> callProfile() {
    std::vector<CallTime> out;
    for (const auto& [name, c] : t_profile) {
        out.push_back(c);
        out.back().name = name;
    }
    std::sort(out.begin(), out.end(), [](const CallTime& a, const CallTime& b) { return a.ns > b.ns; });
    return out;
}

ContextInfo queryContextInfo() {
    ContextInfo info;
    auto str = [](GLenum e) {
        const GLubyte* s = glGetString(e);
        return s ? std::string(reinterpret_cast<const char*>(s)) : std::string();
    };
    info.version = str(GL_VERSION);
    info.renderer = str(GL_RENDERER);
    info.vendor = str(GL_VENDOR);
    info.glsl = str(GL_SHADING_LANGUAGE_VERSION);
    glGetIntegerv(GL_MAJOR_VERSION, &info.major);
    glGetIntegerv(GL_MINOR_VERSION, &info.minor);
    GLint n = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &n);
    for (GLint i = 0; i < n; ++i) {
        const GLubyte* e = glGetStringi(GL_EXTENSIONS, GLuint(i));
        if (e) info.extensions.insert(reinterpret_cast<const char*>(e));
    }
    return info;
}

} // namespace breach::gl
