// Where the tests find the real scenes of ../shared/scenes (never copied into the repository): the one place in the
// C++ tests that names that folder (scenes.one_lookup holds every other file to it).
//   BREACH_SCENES_DIR (environment): another folder in its place; scripts/test's lone pass points it at an empty
//   folder to show that every test reading a shared scene skips, saying so, on a clone that has none.
// Each lookup prints one "[shared-scene] <relative path>" line, present or not, so that pass can find those tests.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <sys/stat.h>

namespace breach::test {

inline std::string sharedScenesDir() {
    const char* env = std::getenv("BREACH_SCENES_DIR");
    return env && *env ? std::string(env) : std::string(BREACH_SOURCE_DIR) + "/../shared/scenes";
}

// Prints the lookup's line. A lookup outside a test (a parameter list built at static initialisation) would print in
// every test of the binary and make the lone pass rerun them all: it stops the program instead.
inline void announceSharedScene(const std::string& relative) {
    if (!::testing::UnitTest::GetInstance()->current_test_info()) {
        std::fprintf(stderr, "shared scene %s looked up outside a test: look it up in the test body\n", relative.c_str());
        std::abort();
    }
    std::printf("[shared-scene] %s\n", relative.c_str());
    std::fflush(stdout);
}

// Path of relative under the shared scenes, or "" when the file is absent (the caller then skips, saying so).
inline std::string sharedScene(const std::string& relative) {
    announceSharedScene(relative);
    const std::string p = sharedScenesDir() + "/" + relative;
    struct stat st {};
    return stat(p.c_str(), &st) == 0 ? p : std::string();
}

// The same path whether the file is there or not (for tests that report the absent path themselves).
inline std::string sharedScenePath(const std::string& relative) {
    announceSharedScene(relative);
    return sharedScenesDir() + "/" + relative;
}

} // namespace breach::test
