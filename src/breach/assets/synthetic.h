// The thesis's synthetic scenes: M distinct procedural meshes spread over N objects, deterministic for a seed.
#pragma once

#include "breach/scene/scene.h"

#include <cstdint>
#include <string>

namespace breach {

struct SyntheticParams {
    uint32_t objects = 1000;
    uint32_t meshes = 10;
    uint32_t seed = 1;
    uint32_t lights = 0;   // point lights scattered over the scene (for shading work); 0 = one directional light
};

// Parses "objects=N,meshes=M[,seed=S][,lights=L]" (the part after "synthetic:"). false + why on bad input.
bool parseSyntheticSpec(const std::string& spec, SyntheticParams& out, std::string& why);

// Builds the scene. Same params -> bit-identical scene on every machine (own PRNG, no std:: distributions).
Scene makeSyntheticScene(const SyntheticParams& params);

} // namespace breach
