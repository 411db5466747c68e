# Toolchain: Windows x86-64 executables from Linux with Debian's MinGW-w64 (g++-mingw-w64-x86-64-posix: the posix
# thread model, which std::thread and std::mutex need). Used by the `windows` preset; the binaries run on Windows and
# under Wine (scripts/test-windows).
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(BREACH_MINGW_PREFIX x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${BREACH_MINGW_PREFIX}-gcc-posix)
set(CMAKE_CXX_COMPILER ${BREACH_MINGW_PREFIX}-g++-posix)
set(CMAKE_RC_COMPILER ${BREACH_MINGW_PREFIX}-windres)
set(CMAKE_FIND_ROOT_PATH /usr/${BREACH_MINGW_PREFIX})
# Programs from the build machine, libraries and headers only from the MinGW root: the Linux ones in /usr/include
# and /usr/lib are for another system. The header-only Debian packages the Windows build uses are staged one by one
# (cmake/windows_deps.cmake), never the whole of /usr/include.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
# Self-contained .exe files: no libstdc++-6.dll, libgcc_s_seh-1.dll or libwinpthread-1.dll to ship next to them.
set(CMAKE_EXE_LINKER_FLAGS_INIT "-static")
# Tests run the .exe files through Wine (CTest and gtest_discover_tests use the emulator).
find_program(BREACH_WINE NAMES wine64 wine PATHS /usr/lib/wine NO_CMAKE_FIND_ROOT_PATH)
if(BREACH_WINE)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${BREACH_WINE})
endif()
