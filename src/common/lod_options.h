// --simplify-lods N of the programs that build LOD chains when they load a scene (breach-headless, breach-viewer):
// the option's value (1..geometry::kMaxLodLevels, refused where the build has no meshoptimizer) and the chains it
// builds. Header-only, as common/cli.h; the programs link the package module (package/condition_geometry.h).
#pragma once

#include "common/cli.h"

#include "breach/package/condition_geometry.h"

#include <cstdint>
#include <string>

namespace breach::cli {

// The value of `option` (its name, for the error line): 0 with `levels` set, or exit code 2 after the one-line
// error ("error: <option>: <why>"), `levels` untouched.
inline int parseSimplifyLods(const std::string& option, const std::string& value, uint32_t& levels) {
    if (!parseUint(value, 1, geometry::kMaxLodLevels, levels))
        return fail(2, option, "expected a level count 1.." + std::to_string(geometry::kMaxLodLevels) + ", got '" + value + "'");
    if (!geometryConditioningAvailable())
        return fail(2, option, "LOD chains are built with meshoptimizer, which this build does not have (the Windows "
                               "build: Debian ships no meshoptimizer source); use a package conditioned with LODs");
    return 0;
}

// Up to `levels` LOD levels for every mesh of the scene, with the default ratio and error bound (they replace the
// chains a package conditioned with --simplify-lods brings).
inline LodStats simplifyLods(Scene& scene, uint32_t levels) {
    LodOptions lods;
    lods.levels = levels;
    return buildLods(scene, lods);
}

} // namespace breach::cli
