// EGL headless context: device platform first (first device that initialises), then Mesa's surfaceless
// platform, then the default display (the path that worked on the NVIDIA H100 server: bench/RESULTS.md).
// The context is surfaceless (EGL_KHR_surfaceless_context); rendering goes to an FBO.
#include "breach/context/context.h"

#include "breach/context/detail/extensions.h"
#include "breach/gl/loader.h"

#include <glad/egl.h>

#include <cstring>
#include <vector>

#include "breach/platform/libraries.h"

namespace breach::context {
namespace {
class EGLContextImpl final : public HeadlessContext {
public:
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::string how;
    ~EGLContextImpl() override {
        if (display != EGL_NO_DISPLAY) {
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
            eglTerminate(display);
        }
        // Frees this thread's EGL state (Mesa allocates it on first use; without this LSan reports it).
        eglReleaseThread();
    }
    Backend backend() const override { return Backend::EGL; }
    std::string description() const override { return how; }
};

// Sanitizer builds only: glvnd unloads Mesa's EGL vendor and DRI driver at exit, before LeakSanitizer reports,
// so Mesa's own small exit-time leaks show up with unresolvable frames that no suppression can name. Keeping the
// already-loaded Mesa objects mapped keeps their symbols, and tests/lsan.supp names them.
void pinDriverLibraries() {
#if defined(__SANITIZE_ADDRESS__)
    platform::keepLoadedLibrariesMapped({"mesa", "_dri.so", "gallium"});
#endif
}

// Returns true with a current context on display d.
bool makeContext(EGLContextImpl& c, EGLDisplay d, bool debug, std::string& why) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(d, &major, &minor)) {
        why = "eglInitialize failed";
        return false;
    }
    // Reload with the display so that display extensions (and 1.5 entry points) resolve.
    gladLoaderLoadEGL(d);
    const char* exts = eglQueryString(d, EGL_EXTENSIONS);
    if (!hasExtension(exts, "EGL_KHR_surfaceless_context")) {
        why = "display lacks EGL_KHR_surfaceless_context";
        eglTerminate(d);
        return false;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "eglBindAPI(EGL_OPENGL_API) failed";
        eglTerminate(d);
        return false;
    }
    const EGLint cfgAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_DONT_CARE,
                                 EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
    EGLConfig cfg = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(d, cfgAttribs, &cfg, 1, &n) || n < 1) cfg = nullptr; // EGL_KHR_no_config_context path
    for (int wantMinor : {6, 5}) {
        const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, wantMinor,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE, EGL_NONE};
        c.context = eglCreateContext(d, cfg, EGL_NO_CONTEXT, ctxAttribs);
        if (c.context != EGL_NO_CONTEXT) break;
    }
    if (c.context == EGL_NO_CONTEXT) {
        why = "eglCreateContext failed for OpenGL 4.5 core";
        eglTerminate(d);
        return false;
    }
    if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c.context)) {
        why = "eglMakeCurrent (surfaceless) failed";
        eglDestroyContext(d, c.context);
        c.context = EGL_NO_CONTEXT;
        eglTerminate(d);
        return false;
    }
    c.display = d;
    return true;
}
} // namespace

std::unique_ptr<HeadlessContext> createEGLContext(bool debug, std::string& why) {
    if (!gladLoaderLoadEGL(EGL_NO_DISPLAY)) {
        why = "libEGL not found";
        return nullptr;
    }
    auto c = std::make_unique<EGLContextImpl>();
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    std::string tried;
    if (hasExtension(client, "EGL_EXT_platform_device") && eglQueryDevicesEXT) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        if (eglQueryDevicesEXT(16, devices, &count)) {
            for (EGLint i = 0; i < count; ++i) {
                EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                std::string w;
                if (d != EGL_NO_DISPLAY && makeContext(*c, d, debug, w)) {
                    const char* dexts = eglQueryDeviceStringEXT ? eglQueryDeviceStringEXT(devices[i], EGL_EXTENSIONS) : nullptr;
                    c->how = "EGL device " + std::to_string(i) + (dexts ? std::string(" (") + dexts + ")" : "");
                    break;
                }
                tried += "device " + std::to_string(i) + ": " + (w.empty() ? "no display" : w) + "; ";
            }
        }
    }
    if (c->display == EGL_NO_DISPLAY && hasExtension(client, "EGL_MESA_platform_surfaceless")) {
        EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        std::string w;
        if (d != EGL_NO_DISPLAY && makeContext(*c, d, debug, w)) c->how = "EGL surfaceless (Mesa)";
        else tried += "surfaceless: " + (w.empty() ? std::string("no display") : w) + "; ";
    }
    if (c->display == EGL_NO_DISPLAY) {
        EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
        std::string w;
        if (d != EGL_NO_DISPLAY && makeContext(*c, d, debug, w)) c->how = "EGL default display";
        else tried += "default: " + (w.empty() ? std::string("no display") : w);
    }
    if (c->display == EGL_NO_DISPLAY) {
        why = tried.empty() ? "no EGL display" : tried;
        return nullptr;
    }
    pinDriverLibraries();
    if (!gl::loadGL(reinterpret_cast<GLADloadfunc>(eglGetProcAddress), why)) return nullptr;
    return c;
}

} // namespace breach::context
