// Scene source dispatch: file extension or the synthetic: prefix.
#include "breach/assets/scene_source.h"

#include "breach/assets/synthetic.h"
#include "breach/package/package.h"
#include "breach/scene/texture_mips.h"

#include <algorithm>

namespace breach {

namespace {
// Shading uses every point and spot light and the first directional light: say so where a scene has more
// directional lights, which change nothing in the image, rather than drop them silently.
void warnUnshadedLights(const Scene& s, const std::string& spec, ImportResult& r) {
    size_t directional = 0;
    for (const Light& l : s.lights) directional += l.type == LightType::Directional;
    if (directional > 1)
        r.warnings.push_back(spec + ": lights: " + std::to_string(directional - 1) +
                             " directional light(s) after the first are not shaded by this build");
}

bool endsWith(const std::string& s, const std::string& suffix) {
    if (s.size() < suffix.size()) return false;
    return std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(),
                      [](char a, char b) { return std::tolower((unsigned char)a) == std::tolower((unsigned char)b); });
}
ImportResult loadSource(const std::string& spec, Scene& out) {
    ImportResult r;
    out = Scene{};
    const std::string prefix = "synthetic:";
    if (spec.rfind(prefix, 0) == 0) {
        SyntheticParams p;
        std::string why;
        if (!parseSyntheticSpec(spec.substr(prefix.size()), p, why)) {
            r.error = spec + ": " + why;
            return r;
        }
        out = makeSyntheticScene(p);
        r.ok = true;
        warnUnshadedLights(out, spec, r);
        return r;
    }
    if (endsWith(spec, ".gltf") || endsWith(spec, ".glb")) {
        r = importGltf(spec, out);
        if (r.ok) warnUnshadedLights(out, spec, r);
        return r;
    }
    if (endsWith(spec, ".breach")) {
        // Everything was validated when the package was written and is validated again here (package/package.h).
        if (!loadPackage(spec, out, r.error)) return r;
        r.ok = true;
        warnUnshadedLights(out, spec, r);
        return r;
    }
    r.error = spec + ": scene: unknown scene type (expected .gltf, .glb, .breach or synthetic:objects=N,meshes=M)";
    return r;
}
} // namespace

ImportResult loadScene(const std::string& spec, Scene& out) {
    ImportResult r = loadSource(spec, out);
    // Every source leaves here with the mip chains its samplers need (scene/texture_mips.h), made on the CPU once, so
    // glTF, GLB, synthetic and package scenes upload the same levels on every driver and breach-condition stores
    // what a glTF load would make. Textures that already carry a chain (a package's) are skipped, not remade.
    if (r.ok) generateMipChains(out);
    return r;
}

} // namespace breach
