// What a window-system GL context needs from the operating system, without GL: a hidden native window with a pixel
// format on its drawing surface, and symbols from a system library. context/wgl.cpp builds the Windows context on
// these (the WGL entry points come from opengl32.dll through librarySymbol), so no Windows header is included
// outside platform/. Elsewhere the window is not available and the library calls use dlopen/dlsym.
#pragma once

#include <string>

namespace breach::platform {

// A hidden, never shown 1x1 window and its device context, with a double-buffered 32-bit RGBA pixel format that
// supports OpenGL set on it (the format a WGL context is created against; rendering goes to an FBO). Windows only:
// elsewhere create() fails saying so.
class HiddenGlWindow {
public:
    HiddenGlWindow() = default;
    ~HiddenGlWindow();
    HiddenGlWindow(const HiddenGlWindow&) = delete;
    HiddenGlWindow& operator=(const HiddenGlWindow&) = delete;

    bool create(std::string& why);
    void* deviceContext() const { return dc_; } // the HDC; nullptr before create()
    int pixelFormat() const { return format_; }

private:
    [[maybe_unused]] void* window_ = nullptr; // HWND (Windows only)
    void* dc_ = nullptr;     // HDC
    int format_ = 0;
};

// A system shared library, loaded on first use and kept for the process ("opengl32.dll", "libGL.so.1").
// nullptr + why when it cannot be loaded.
void* loadSystemLibrary(const char* name, std::string& why);
// A symbol of a library from loadSystemLibrary, or nullptr.
void* librarySymbol(void* library, const char* name);

} // namespace breach::platform
