// Backend choice for headless contexts.
#include "breach/context/context.h"

#include "breach/context/detail/extensions.h"

#include <cstring>

namespace breach::context {

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

bool parseBackend(const std::string& name, Backend& out) {
    if (name == "auto") out = Backend::Auto;
    else if (name == "osmesa") out = Backend::OSMesa;
    else if (name == "egl") out = Backend::EGL;
    else if (name == "wgl") out = Backend::WGL;
    else return false;
    return true;
}

const char* backendName(Backend b) {
    switch (b) {
    case Backend::OSMesa: return "osmesa";
    case Backend::EGL: return "egl";
    case Backend::WGL: return "wgl";
    default: return "auto";
    }
}

std::unique_ptr<HeadlessContext> createHeadlessContext(Backend backend, bool debug, std::string& why) {
    if (backend == Backend::OSMesa) return createOSMesaContext(debug, why);
    if (backend == Backend::EGL) return createEGLContext(debug, why);
    if (backend == Backend::WGL) return createWGLContext(debug, why);
#if defined(_WIN32)
    return createWGLContext(debug, why);
#else
    std::string eglWhy, osWhy;
    if (auto c = createEGLContext(debug, eglWhy)) return c;
    if (auto c = createOSMesaContext(debug, osWhy)) return c;
    why = "no headless GL 4.5 context: egl: " + eglWhy + "; osmesa: " + osWhy;
    return nullptr;
#endif
}

} // namespace breach::context
