// One entry point for every scene source the CLI accepts: a glTF file, a .breach package, or "synthetic:...".
#pragma once

#include "breach/assets/gltf_import.h"
#include "breach/scene/scene.h"

#include <string>

namespace breach {

// spec: "path.gltf" | "path.glb" | "path.breach" | "synthetic:objects=N,meshes=M[,seed=S][,lights=L]"
// On success every texture whose sampler uses mipmaps has its chain (generateMipChains, scene/texture_mips.h).
ImportResult loadScene(const std::string& spec, Scene& out);

} // namespace breach
