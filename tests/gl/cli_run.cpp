#include "cli_run.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace breach::test {

std::string slurp(const std::string& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool fileExists(const std::string& p) {
    std::error_code ec;
    return std::filesystem::exists(p, ec);
}

const std::string& tempDir() {
    static std::string dir = [] {
        std::string t = std::string(BREACH_BINARY_DIR) + "/cli-test-XXXXXX";
        char* d = mkdtemp(t.data());
        return d ? std::string(d) : std::string("/tmp");
    }();
    return dir;
}

CliRun run(const std::string& args) {
    const std::string o = tempDir() + "/stdout", e = tempDir() + "/stderr";
    const int st = std::system((args + " >" + o + " 2>" + e + " </dev/null").c_str());
    CliRun r;
    r.code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    r.out = slurp(o);
    r.err = slurp(e);
    return r;
}

} // namespace breach::test
