// OSMesa core-profile context (Mesa's software rasteriser); rendering goes to the renderer's FBO, so the
// OSMesa colour buffer is a 1x1 placeholder that only satisfies OSMesaMakeCurrent.
#include "breach/context/context.h"

#include "breach/gl/loader.h"

#include <GL/osmesa.h>

#include <vector>

namespace breach::context {
namespace {
class OSMesaContextImpl final : public HeadlessContext {
public:
    OSMesaContext ctx = nullptr;
    std::vector<unsigned char> buffer = std::vector<unsigned char>(4, 0);
    int major = 0, minor = 0;
    ~OSMesaContextImpl() override {
        if (ctx) OSMesaDestroyContext(ctx);
    }
    Backend backend() const override { return Backend::OSMesa; }
    std::string description() const override {
        return "OSMesa " + std::to_string(major) + "." + std::to_string(minor) + " core";
    }
};
} // namespace

std::unique_ptr<HeadlessContext> createOSMesaContext(bool debug, std::string& why) {
    auto c = std::make_unique<OSMesaContextImpl>();
    // Ask for the newest core version first; OSMesa returns a context >= the requested one or fails.
    for (int minor : {6, 5}) {
        const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                               OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 4,
                               OSMESA_CONTEXT_MINOR_VERSION, minor, 0};
        (void)debug; // OSMesa has no debug-context flag; Mesa's KHR_debug works on every context.
        c->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
        if (c->ctx) {
            c->major = 4;
            c->minor = minor;
            break;
        }
    }
    if (!c->ctx) {
        why = "OSMesaCreateContextAttribs failed for a 4.5 core profile";
        return nullptr;
    }
    if (!OSMesaMakeCurrent(c->ctx, c->buffer.data(), GL_UNSIGNED_BYTE, 1, 1)) {
        why = "OSMesaMakeCurrent failed";
        return nullptr;
    }
    if (!gl::loadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress), why)) return nullptr;
    return c;
}

} // namespace breach::context
