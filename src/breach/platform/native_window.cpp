// Win32 (user32, gdi32, kernel32) for the WGL context; dlopen elsewhere.
#include "breach/platform/native_window.h"

#include "breach/platform/detail/win32.h"

#if !defined(_WIN32)
#include <dlfcn.h>
#endif

namespace breach::platform {

#if defined(_WIN32)
namespace {
constexpr const char* kWindowClass = "breach-hidden-gl-window";

std::string lastErrorText() { return win32ErrorText(GetLastError()); }
} // namespace

std::string win32ErrorText(DWORD code) {
    char buf[512] = {};
    DWORD n = FormatMessageA(FORMAT_MESSAGE_FROM_SYSTEM | FORMAT_MESSAGE_IGNORE_INSERTS, nullptr, code, 0, buf,
                             sizeof buf, nullptr);
    while (n && (buf[n - 1] == '\n' || buf[n - 1] == '\r' || buf[n - 1] == ' ' || buf[n - 1] == '.')) buf[--n] = 0;
    return (n ? std::string(buf) : std::string("error")) + " (" + std::to_string(unsigned(code)) + ")";
}

HiddenGlWindow::~HiddenGlWindow() {
    if (dc_) ReleaseDC(static_cast<HWND>(window_), static_cast<HDC>(dc_));
    if (window_) DestroyWindow(static_cast<HWND>(window_));
}

bool HiddenGlWindow::create(std::string& why) {
    HINSTANCE instance = GetModuleHandleA(nullptr);
    WNDCLASSA wc = {};
    wc.style = CS_OWNDC; // the context keeps its device context for the window's life
    wc.lpfnWndProc = DefWindowProcA;
    wc.hInstance = instance;
    wc.lpszClassName = kWindowClass;
    if (!RegisterClassA(&wc) && GetLastError() != ERROR_CLASS_ALREADY_EXISTS) {
        why = "RegisterClass failed: " + lastErrorText();
        return false;
    }
    HWND w = CreateWindowExA(0, kWindowClass, "breach", WS_OVERLAPPEDWINDOW | WS_CLIPSIBLINGS | WS_CLIPCHILDREN, 0, 0,
                             1, 1, nullptr, nullptr, instance, nullptr);
    if (!w) {
        why = "CreateWindowEx failed: " + lastErrorText();
        return false;
    }
    window_ = w;
    HDC dc = GetDC(w);
    if (!dc) {
        why = "GetDC failed: " + lastErrorText();
        return false;
    }
    dc_ = dc;
    PIXELFORMATDESCRIPTOR pfd = {};
    pfd.nSize = sizeof pfd;
    pfd.nVersion = 1;
    pfd.dwFlags = PFD_DRAW_TO_WINDOW | PFD_SUPPORT_OPENGL | PFD_DOUBLEBUFFER;
    pfd.iPixelType = PFD_TYPE_RGBA;
    pfd.cColorBits = 32;
    pfd.cAlphaBits = 8;
    pfd.cDepthBits = 24;
    pfd.cStencilBits = 8;
    pfd.iLayerType = PFD_MAIN_PLANE;
    int format = ChoosePixelFormat(dc, &pfd);
    if (!format) {
        why = "ChoosePixelFormat found no OpenGL pixel format: " + lastErrorText();
        return false;
    }
    if (!SetPixelFormat(dc, format, &pfd)) {
        why = "SetPixelFormat failed: " + lastErrorText();
        return false;
    }
    format_ = format;
    return true;
}

void* loadSystemLibrary(const char* name, std::string& why) {
    HMODULE m = LoadLibraryA(name);
    if (!m) why = std::string("cannot load ") + name + ": " + lastErrorText();
    return reinterpret_cast<void*>(m);
}

void* librarySymbol(void* library, const char* name) {
    return library ? reinterpret_cast<void*>(GetProcAddress(static_cast<HMODULE>(library), name)) : nullptr;
}
#else
HiddenGlWindow::~HiddenGlWindow() = default;

bool HiddenGlWindow::create(std::string& why) {
    why = "a hidden WGL window needs Windows";
    return false;
}

void* loadSystemLibrary(const char* name, std::string& why) {
    void* h = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char* e = dlerror();
        why = std::string("cannot load ") + name + ": " + (e ? e : "dlopen failed");
    }
    return h;
}

void* librarySymbol(void* library, const char* name) { return library ? dlsym(library, name) : nullptr; }
#endif

} // namespace breach::platform
