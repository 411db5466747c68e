// A FIFO as a test fixture: the importers must refuse one without blocking on its open. Windows has no FIFOs in the
// file system, so there kHaveFifos is false, makeFifo fails and the FIFO checks are skipped, saying so.
#pragma once

#include <filesystem>
#include <string>

#if !defined(_WIN32)
#include <sys/stat.h>
#endif

namespace breach::test {

#if defined(_WIN32)
inline constexpr bool kHaveFifos = false;
inline bool makeFifo(const std::string&) { return false; }
#else
inline constexpr bool kHaveFifos = true;
inline bool makeFifo(const std::string& path) { return mkfifo(path.c_str(), 0600) == 0; }
#endif

// A new empty folder under the system's temporary folder, named prefix-<n>, removed by the caller.
inline std::string makeTempFolder(const std::string& prefix) {
    namespace fs = std::filesystem;
    for (unsigned n = 0;; ++n) {
        fs::path p = fs::temp_directory_path() / (prefix + "-" + std::to_string(n));
        std::error_code ec;
        if (fs::create_directory(p, ec)) return p.string();
        if (ec) return std::string();
    }
}

} // namespace breach::test
