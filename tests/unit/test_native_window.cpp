// platform/native_window: the system pieces the WGL context is built on, on the system the test runs on (Linux here,
// Windows under Wine in tests/windows): system libraries load and name their symbols, a missing one says why, and the
// hidden window gets an OpenGL pixel format on Windows and refuses elsewhere.
#include "breach/platform/native_window.h"

#include <gtest/gtest.h>

using namespace breach::platform;

TEST(NativeWindow, SystemLibrariesLoadAndNameTheirSymbols) {
#if defined(_WIN32)
    const char* lib = "kernel32.dll";
    const char* sym = "GetTickCount";
#else
    const char* lib = "libc.so.6";
    const char* sym = "strlen";
#endif
    std::string why;
    void* h = loadSystemLibrary(lib, why);
    ASSERT_NE(h, nullptr) << why;
    EXPECT_NE(librarySymbol(h, sym), nullptr);
    EXPECT_EQ(librarySymbol(h, "breach_no_such_symbol"), nullptr);
    EXPECT_EQ(librarySymbol(nullptr, sym), nullptr);
    EXPECT_EQ(loadSystemLibrary("breach-no-such-library.dll", why), nullptr);
    EXPECT_EQ(why.rfind("cannot load breach-no-such-library.dll: ", 0), 0u) << why;
}

TEST(NativeWindow, HiddenWindowHasAnOpenGlPixelFormatOnWindowsOnly) {
    HiddenGlWindow w;
    std::string why;
#if defined(_WIN32)
    ASSERT_TRUE(w.create(why)) << why;
    EXPECT_NE(w.deviceContext(), nullptr);
    EXPECT_GT(w.pixelFormat(), 0);
    HiddenGlWindow second; // the window class is registered once per process; a second window still works
    EXPECT_TRUE(second.create(why)) << why;
#else
    EXPECT_FALSE(w.create(why));
    EXPECT_EQ(why, "a hidden WGL window needs Windows");
    EXPECT_EQ(w.deviceContext(), nullptr);
#endif
}
