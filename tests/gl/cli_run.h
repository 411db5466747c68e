// Running the project's programs from a test as a user would: a shell command line, its exit code and what it
// printed. Shared by the CLI tests (test_cli.cpp, test_lights_cli.cpp).
#pragma once

#include <string>

namespace breach::test {

struct CliRun {
    int code = -1; // the exit code, or 128 + the signal that ended it
    std::string out, err;
};

// Runs args through the shell with stdin from /dev/null; stdout and stderr are captured through files in tempDir().
CliRun run(const std::string& args);
// A folder of this test process's own under the build tree (made on first use).
const std::string& tempDir();
std::string slurp(const std::string& path);
bool fileExists(const std::string& path);

} // namespace breach::test
