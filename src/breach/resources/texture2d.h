// One GL 2D texture per scene texture (the conventional path the direct renderer uses, and the bindless path's
// textures): every level uploaded from the CPU mip chain (scene/texture_mips.h), never made by the driver.
#pragma once

#include "breach/gl/handles.h"
#include "breach/scene/scene.h"
#include "breach/scene/texture_mips.h"

#include <vector>

namespace breach {

// The levels' storage is as many as the sampler reads: the whole chain where the min filter uses mipmaps, level 0
// alone where it does not. tex.mips is uploaded as it is; a texture without one (a scene built in code) gets
// buildMipChain(tex, plan) made here, so every driver shows the same pixels.
gl::Texture uploadTexture2D(const Texture& tex, const MipChainPlan& plan);
// Same, with the plan of the texture seen alone (planFromEncoding: no normal-map or alpha-test knowledge). Callers
// that have the scene pass planMipChains(scene)[i] instead, which is what loadScene gave the texture.
gl::Texture uploadTexture2D(const Texture& tex);

// glTF sampler state -> GL texture parameters (filters made valid, unknown wraps -> REPEAT). Texture arrays use
// it too, so both texture paths sample alike.
void applySamplerState(GLuint texture, const Texture& tex);

// The storage levels of tex (1 when its sampler reads level 0 only) and levels 1.. to upload: tex.mips, or
// scratch filled by buildMipChain when tex has none (the first byte of level 1; nullptr when only level 0 is stored).
uint32_t storageLevels(const Texture& tex);
const uint8_t* uploadChain(const Texture& tex, const MipChainPlan& plan, std::vector<uint8_t>& scratch);

} // namespace breach
