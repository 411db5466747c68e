// The Windows build has no OSMesa or EGL backend (Mesa's OSMesa and libEGL are Linux libraries here; Windows GL
// drivers come through WGL): asking for one says so instead of failing to link.
#include "breach/context/context.h"

namespace breach::context {
#if defined(_WIN32)
std::unique_ptr<HeadlessContext> createOSMesaContext(bool, std::string& why) {
    why = "the osmesa backend is not built for Windows (use wgl)";
    return nullptr;
}
std::unique_ptr<HeadlessContext> createEGLContext(bool, std::string& why) {
    why = "the egl backend is not built for Windows (use wgl)";
    return nullptr;
}
#endif
} // namespace breach::context
