// WGL headless context (Windows): a hidden window with an OpenGL pixel format (platform/native_window.h), a
// legacy context made only to reach wglCreateContextAttribsARB, then the core 4.6 or 4.5 context the renderer
// uses; rendering goes to an FBO, the window is never shown. The WGL entry points are taken from opengl32.dll by
// name, so this file needs no Windows header (x86-64 Windows has one calling convention, so the plain function
// pointer types below are the WINAPI ones). GL entry points: wglGetProcAddress, then opengl32.dll's exports for the
// GL 1.1 functions that wglGetProcAddress does not return.
#include "breach/context/context.h"

#include "breach/context/detail/extensions.h"
#include "breach/gl/loader.h"
#include "breach/platform/native_window.h"

#include <cstdint>
#include <cstring>

namespace breach::context {
namespace {
// WGL_ARB_create_context and WGL_ARB_create_context_profile.
constexpr int WGL_CONTEXT_MAJOR_VERSION_ARB = 0x2091;
constexpr int WGL_CONTEXT_MINOR_VERSION_ARB = 0x2092;
constexpr int WGL_CONTEXT_FLAGS_ARB = 0x2094;
constexpr int WGL_CONTEXT_PROFILE_MASK_ARB = 0x9126;
constexpr int WGL_CONTEXT_DEBUG_BIT_ARB = 0x0001;
constexpr int WGL_CONTEXT_CORE_PROFILE_BIT_ARB = 0x0001;

using CreateContextFn = void* (*)(void* dc);
using DeleteContextFn = int (*)(void* glrc);
using MakeCurrentFn = int (*)(void* dc, void* glrc);
using GetProcAddressFn = void* (*)(const char* name);
using CreateContextAttribsFn = void* (*)(void* dc, void* share, const int* attribs);
using GetExtensionsStringFn = const char* (*)(void* dc);

struct Wgl {
    void* opengl32 = nullptr;
    CreateContextFn createContext = nullptr;
    DeleteContextFn deleteContext = nullptr;
    MakeCurrentFn makeCurrent = nullptr;
    GetProcAddressFn getProcAddress = nullptr;
};
Wgl g_wgl; // the process's opengl32.dll entry points (loaded once, never unloaded)

template <class F> F symbol(const char* name) { return reinterpret_cast<F>(platform::librarySymbol(g_wgl.opengl32, name)); }

bool loadWgl(std::string& why) {
    if (g_wgl.opengl32) return true;
    void* lib = platform::loadSystemLibrary("opengl32.dll", why);
    if (!lib) return false;
    g_wgl.opengl32 = lib;
    g_wgl.createContext = symbol<CreateContextFn>("wglCreateContext");
    g_wgl.deleteContext = symbol<DeleteContextFn>("wglDeleteContext");
    g_wgl.makeCurrent = symbol<MakeCurrentFn>("wglMakeCurrent");
    g_wgl.getProcAddress = symbol<GetProcAddressFn>("wglGetProcAddress");
    if (!g_wgl.createContext || !g_wgl.deleteContext || !g_wgl.makeCurrent || !g_wgl.getProcAddress) {
        why = "opengl32.dll lacks the WGL 1.0 entry points";
        g_wgl = {};
        return false;
    }
    return true;
}

// wglGetProcAddress returns 0, 1, 2, 3 or -1 for a name it does not know, depending on the driver.
void* wglProc(const char* name) {
    void* p = g_wgl.getProcAddress(name);
    auto v = reinterpret_cast<intptr_t>(p);
    if (v == 0 || v == 1 || v == 2 || v == 3 || v == -1) return nullptr;
    return p;
}

GLADapiproc glProc(const char* name) {
    void* p = wglProc(name);
    if (!p) p = platform::librarySymbol(g_wgl.opengl32, name); // GL 1.1 lives in opengl32.dll itself
    return reinterpret_cast<GLADapiproc>(p);
}

class WGLContextImpl final : public HeadlessContext {
public:
    platform::HiddenGlWindow window;
    void* glrc = nullptr;
    std::string how;
    ~WGLContextImpl() override {
        if (glrc) {
            g_wgl.makeCurrent(nullptr, nullptr);
            g_wgl.deleteContext(glrc);
        }
    }
    Backend backend() const override { return Backend::WGL; }
    std::string description() const override { return how; }
};
} // namespace

std::unique_ptr<HeadlessContext> createWGLContext(bool debug, std::string& why) {
    if (!loadWgl(why)) return nullptr;
    auto c = std::make_unique<WGLContextImpl>();
    if (!c->window.create(why)) return nullptr;
    void* dc = c->window.deviceContext();

    // A legacy context, current only while the ARB entry points are looked up (they need a current context).
    void* legacy = g_wgl.createContext(dc);
    if (!legacy || !g_wgl.makeCurrent(dc, legacy)) {
        why = "wglCreateContext/wglMakeCurrent failed for the pixel format's legacy context";
        if (legacy) g_wgl.deleteContext(legacy);
        return nullptr;
    }
    auto createAttribs = reinterpret_cast<CreateContextAttribsFn>(wglProc("wglCreateContextAttribsARB"));
    auto extensionsString = reinterpret_cast<GetExtensionsStringFn>(wglProc("wglGetExtensionsStringARB"));
    const char* wglExts = extensionsString ? extensionsString(dc) : nullptr;
    g_wgl.makeCurrent(nullptr, nullptr);
    g_wgl.deleteContext(legacy);
    if (!createAttribs || (wglExts && !hasExtension(wglExts, "WGL_ARB_create_context_profile"))) {
        why = "the driver has no WGL_ARB_create_context_profile (a core profile context cannot be made)";
        return nullptr;
    }
    int minorMade = 0;
    for (int minor : {6, 5}) {
        const int attribs[] = {WGL_CONTEXT_MAJOR_VERSION_ARB, 4, WGL_CONTEXT_MINOR_VERSION_ARB, minor,
                               WGL_CONTEXT_PROFILE_MASK_ARB, WGL_CONTEXT_CORE_PROFILE_BIT_ARB, WGL_CONTEXT_FLAGS_ARB,
                               debug ? WGL_CONTEXT_DEBUG_BIT_ARB : 0, 0};
        c->glrc = createAttribs(dc, nullptr, attribs);
        if (c->glrc) {
            minorMade = minor;
            break;
        }
    }
    if (!c->glrc) {
        why = "wglCreateContextAttribsARB failed for OpenGL 4.5 core";
        return nullptr;
    }
    if (!g_wgl.makeCurrent(dc, c->glrc)) {
        why = "wglMakeCurrent failed for the core context";
        return nullptr;
    }
    c->how = "WGL 4." + std::to_string(minorMade) + " core (hidden window, pixel format " +
             std::to_string(c->window.pixelFormat()) + ")";
    if (!gl::loadGL(glProc, why)) return nullptr;
    return c;
}

} // namespace breach::context
