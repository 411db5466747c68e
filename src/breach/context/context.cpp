// Backend choice for headless contexts.
#include "breach/context/context.h"

namespace breach::context {

bool parseBackend(const std::string& name, Backend& out) {
    if (name == "auto") out = Backend::Auto;
    else if (name == "osmesa") out = Backend::OSMesa;
    else if (name == "egl") out = Backend::EGL;
    else return false;
    return true;
}

const char* backendName(Backend b) {
    switch (b) {
    case Backend::OSMesa: return "osmesa";
    case Backend::EGL: return "egl";
    default: return "auto";
    }
}

std::unique_ptr<HeadlessContext> createHeadlessContext(Backend backend, bool debug, std::string& why) {
    if (backend == Backend::OSMesa) return createOSMesaContext(debug, why);
    if (backend == Backend::EGL) return createEGLContext(debug, why);
    std::string eglWhy, osWhy;
    if (auto c = createEGLContext(debug, eglWhy)) return c;
    if (auto c = createOSMesaContext(debug, osWhy)) return c;
    why = "no headless GL 4.5 context: egl: " + eglWhy + "; osmesa: " + osWhy;
    return nullptr;
}

} // namespace breach::context
