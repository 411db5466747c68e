// The scenes breach-viewer opens: the first one at start, and later ones (dropped files, rebuilt synthetic scenes)
// on another thread (assets/ needs no GL) while the window keeps drawing the current one. Every scene gets the
// --lights file and, with --simplify-lods N, LOD chains.
#pragma once

#include "breach/assets/scene_source.h"

#include <cstdint>
#include <future>
#include <memory>
#include <string>
#include <utility>

namespace breach::viewer {

// `spec` into `scene`, with the lights file (if any) added and, with simplifyLods > 0, LOD chains built. A lights
// file that does not read makes the result its error (the scene's warnings first) and leaves `scene` empty.
ImportResult loadInto(const std::string& spec, const std::string& lights, uint32_t simplifyLods, Scene& scene);

// One load at a time on another thread.
class SceneLoader {
public:
    using Loaded = std::pair<ImportResult, std::unique_ptr<Scene>>;

    SceneLoader(std::string lights, uint32_t simplifyLods) : lights_(std::move(lights)), simplifyLods_(simplifyLods) {}
    // Starts loading `spec` (a load still running is waited for first, as a std::future's assignment does).
    void start(const std::string& spec);
    bool busy() const { return loading_.valid(); }
    bool ready() const;
    // The finished load (ready() was true); busy() is false after.
    Loaded take() { return loading_.get(); }
    // What the last start() loads.
    const std::string& name() const { return name_; }
    void wait() const {
        if (loading_.valid()) loading_.wait();
    }

private:
    std::string lights_;
    uint32_t simplifyLods_;
    std::future<Loaded> loading_;
    std::string name_;
};

} // namespace breach::viewer
