// Scene-lights files (docs/lights.md): a versioned JSON list of point and spot lights, and optionally a sun, that
// the harness (breach-headless --lights) and later the viewer add to any scene after loading it.
// Hardened like the glTF importer (../shared/ROBUSTNESS.md): size and nesting capped before parsing, duplicate
// and unknown keys rejected, every number checked finite and in range; one-line errors, "<file>: <path>: <why>".
#pragma once

#include "breach/assets/gltf_import.h" // ImportResult: ok, one-line error, warnings
#include "breach/scene/scene.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace breach {

struct LightsLimits {
    uint64_t maxFileBytes = 32ull << 20; // 65536 lights of ~300 bytes each fit
    uint32_t maxJsonDepth = 8;           // the schema nests 4 deep
    uint32_t maxLights = 65536;          // in the file, and point/spot lights in the scene after applyLights
};

struct LightsFile {
    std::string source;        // the file as named (for messages)
    std::optional<Light> sun;  // directional; when present it replaces the scene's directional lights
    std::vector<Light> lights; // point and spot, in file order
    bool replace = false;      // true: the file's lights replace the scene's point and spot lights
};

// Reads and validates path (a regular file, read without blocking on a FIFO). out is cleared first and left empty
// on failure.
ImportResult parseLightsFile(const std::string& path, LightsFile& out, const LightsLimits& limits = {});

// Same, from bytes in memory (for fuzzing and tests); displayName is the <file> of messages.
ImportResult parseLightsJson(const uint8_t* data, size_t size, const std::string& displayName, LightsFile& out,
                             const LightsLimits& limits = {});

// Adds the file's lights to scene: a sun replaces every directional light and becomes lights[0]; `replace` removes
// the scene's point and spot lights first; the file's lights are appended in order. Fails, leaving the scene as it
// was, when the scene would hold more than limits.maxLights point and spot lights.
ImportResult applyLights(const LightsFile& file, Scene& scene, const LightsLimits& limits = {});

// parseLightsFile + applyLights: what breach-headless and breach-viewer do with --lights after loading a scene.
ImportResult addLightsFile(const std::string& path, Scene& scene, const LightsLimits& limits = {});

} // namespace breach
