// Headless GL contexts (OSMesa and EGL on Linux, WGL on Windows) behind one interface; the library never shows a
// window (WGL's hidden one is only a pixel format's carrier), the viewer brings its own.
#pragma once

#include <memory>
#include <string>

namespace breach::context {

enum class Backend { Auto, OSMesa, EGL, WGL };

bool parseBackend(const std::string& name, Backend& out);
const char* backendName(Backend b);

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    virtual Backend backend() const = 0;
    // How the context was made, e.g. "EGL device 0 (EGL_MESA_device_software)" or "OSMesa 4.5 core".
    virtual std::string description() const = 0;
};

// Creates a GL 4.5+ core context, makes it current on this thread and loads GL entry points.
// Auto: on Linux EGL first (GPU servers, Mesa without OSMesa), then OSMesa; on Windows WGL. nullptr + why when none
// works, or when the backend is not one of this system's (OSMesa and EGL are not built for Windows; WGL needs it).
// debug: ask for a debug context (KHR_debug output is then guaranteed).
std::unique_ptr<HeadlessContext> createHeadlessContext(Backend backend, bool debug, std::string& why);

std::unique_ptr<HeadlessContext> createOSMesaContext(bool debug, std::string& why);
std::unique_ptr<HeadlessContext> createEGLContext(bool debug, std::string& why);
std::unique_ptr<HeadlessContext> createWGLContext(bool debug, std::string& why);

} // namespace breach::context
