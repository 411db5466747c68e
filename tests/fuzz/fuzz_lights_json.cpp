// libFuzzer target: the scene-lights parser (docs/lights.md) from memory, then applyLights on a small scene. An
// accepted file must give lights the renderer can trust: anything else is a crash, so libFuzzer keeps the input.
#include "breach/assets/lights_json.h"

#include <cmath>

namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check(const breach::Light& l) {
    const bool ok = finite(l.color) && l.color.x >= 0 && l.color.y >= 0 && l.color.z >= 0 && l.color.x <= 1 &&
                    l.color.y <= 1 && l.color.z <= 1 && std::isfinite(l.intensity) && l.intensity >= 0 &&
                    std::isfinite(l.range) && l.range >= 0 && std::isfinite(l.position.x) && std::isfinite(l.position.y) &&
                    std::isfinite(l.position.z) && finite(l.direction) &&
                    std::fabs(glm::length(l.direction) - 1.0f) < 1e-5f && l.innerCone >= 0 && l.innerCone < l.outerCone &&
                    l.outerCone <= 1.5707964f && l.name.size() <= 1024;
    if (!ok) __builtin_trap();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    breach::LightsFile file;
    const breach::ImportResult r = breach::parseLightsJson(data, size, "fuzz.json", file);
    if (!r.ok) {
        if (r.error.empty() || r.error.find('\n') != std::string::npos) __builtin_trap(); // one line, always
        return 0;
    }
    if (file.sun) {
        check(*file.sun);
        if (file.sun->type != breach::LightType::Directional) __builtin_trap();
    }
    for (const breach::Light& l : file.lights) {
        check(l);
        if (l.type == breach::LightType::Directional) __builtin_trap();
    }
    breach::Scene scene;
    breach::Light sceneSun, scenePoint;
    scenePoint.type = breach::LightType::Point;
    scene.lights = {sceneSun, scenePoint};
    const size_t punctual = (file.replace ? 0 : 1) + file.lights.size();
    const bool applied = breach::applyLights(file, scene).ok;
    if (applied != (punctual <= 65536)) __builtin_trap();
    // The scene keeps one directional light: its own, or the file's sun in its place.
    if (applied && scene.lights.size() != 1 + punctual) __builtin_trap();
    return 0;
}
