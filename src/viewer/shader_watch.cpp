// Shader hot reload: the write times of the files under BREACH_GLSL_DIR.
#include "shader_watch.h"

namespace breach::viewer {

void ShaderWatch::start(const char* dir) {
    dir_ = dir;
    changed();
    lastCheck_ = std::chrono::steady_clock::now();
}

bool ShaderWatch::changedAt(std::chrono::steady_clock::time_point now) {
    if (std::chrono::duration<double>(now - lastCheck_).count() <= 0.5) return false;
    lastCheck_ = now;
    return changed();
}

bool ShaderWatch::changed() {
    if (!dir_ || !*dir_) return false;
    bool changed = false;
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(dir_, ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
        if (!it->is_regular_file(ec)) continue;
        auto t = it->last_write_time(ec);
        auto& known = times_[it->path().string()];
        if (known != std::filesystem::file_time_type{} && known != t) changed = true;
        known = t;
    }
    return changed;
}

} // namespace breach::viewer
