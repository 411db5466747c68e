// Opening scenes: the --lights file and --simplify-lods chains on every one, later ones on another thread.
#include "scene_loader.h"

#include "common/lod_options.h"

#include "breach/assets/lights_json.h"

#include <chrono>

namespace breach::viewer {

ImportResult loadInto(const std::string& spec, const std::string& lights, uint32_t simplifyLods, Scene& scene) {
    ImportResult r = loadScene(spec, scene);
    if (r.ok && simplifyLods > 0) cli::simplifyLods(scene, simplifyLods);
    if (r.ok && !lights.empty()) {
        ImportResult l = addLightsFile(lights, scene);
        if (!l.ok) {
            l.warnings.insert(l.warnings.begin(), r.warnings.begin(), r.warnings.end());
            scene = Scene{};
            return l;
        }
    }
    return r;
}

void SceneLoader::start(const std::string& spec) {
    name_ = spec;
    loading_ = std::async(std::launch::async, [spec, lightsFile = lights_, lods = simplifyLods_] {
        auto s = std::make_unique<Scene>();
        ImportResult r = loadInto(spec, lightsFile, lods, *s);
        return std::make_pair(std::move(r), std::move(s));
    });
}

bool SceneLoader::ready() const {
    return loading_.valid() && loading_.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
}

} // namespace breach::viewer
