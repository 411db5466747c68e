// Shader hot reload: with BREACH_GLSL_DIR set, the viewer checks the files under it (at most every half second)
// and re-creates the renderer from them when one changed; when they do not compile the running renderer stays and
// the error shows in the panel.
#pragma once

#include <chrono>
#include <filesystem>
#include <map>
#include <string>

namespace breach::viewer {

class ShaderWatch {
public:
    // dir: the folder to watch (BREACH_GLSL_DIR; nullptr or empty: nothing is watched). Reads the files' times now.
    void start(const char* dir);
    // True when half a second has passed since the last look and a file under the folder changed since then.
    bool changedAt(std::chrono::steady_clock::time_point now);

private:
    // Whether a file known from the last look has another write time now (the times are remembered).
    bool changed();

    const char* dir_ = nullptr;
    std::map<std::string, std::filesystem::file_time_type> times_;
    std::chrono::steady_clock::time_point lastCheck_;
};

} // namespace breach::viewer
