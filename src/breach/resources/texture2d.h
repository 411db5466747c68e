// One GL 2D texture per scene texture (the conventional path the direct renderer uses): sRGB, full mip chain.
#pragma once

#include "breach/gl/handles.h"
#include "breach/scene/scene.h"

namespace breach {

gl::Texture uploadTexture2D(const Texture& tex);

// glTF sampler state -> GL texture parameters (filters made valid, unknown wraps -> REPEAT). Texture arrays use
// it too, so both texture paths sample alike.
void applySamplerState(GLuint texture, const Texture& tex);

// Number of mip levels of a full chain for w x h.
int mipLevelCount(uint32_t w, uint32_t h);

} // namespace breach
