// Mip chains made on the CPU (no GL): the same pixels on every driver, offline in a package or at load. Level
// sizes are GL's (max(1, floor(size / 2^level)), floor(log2(max(w, h))) + 1 levels); Texture::mips holds levels
// 1.. tightly packed, rows top to bottom like rgba8.
#pragma once

#include "breach/scene/scene.h"

#include <cstdint>
#include <vector>

namespace breach {

// How a texture's texels are filtered, from what its materials sample it as (planMipChains).
enum class TextureUsage : uint8_t {
    Color,  // sRGB-encoded colour: RGB filtered in linear light, re-encoded to sRGB
    Linear, // data (metallic-roughness, masks): filtered as stored
    Normal, // tangent-space normal map: decoded to [-1, 1], filtered, renormalised, re-encoded
};

// No alpha test: alpha is filtered like any linear channel.
constexpr float kNoAlphaTest = -1.0f;

// What generateMipChains does for one texture.
struct MipChainPlan {
    TextureUsage usage = TextureUsage::Color;
    // Texel alpha at and above which an alpha-tested material keeps a fragment (its alphaCutoff over its base colour
    // factor's alpha), kNoAlphaTest if none: each level's alpha is then scaled so the fraction of texels that pass
    // is level 0's.
    float alphaCutoff = kNoAlphaTest;
};

uint32_t mipLevelCount(uint32_t width, uint32_t height);
inline uint32_t mipLevelSize(uint32_t size, uint32_t level) {
    return level >= 32 || (size >> level) == 0 ? 1u : size >> level;
}
// Byte offset of level (1..count) in Texture::mips; level == count gives the chain's size.
uint64_t mipLevelOffset(uint32_t width, uint32_t height, uint32_t level);
inline uint64_t mipChainBytes(uint32_t width, uint32_t height) {
    return mipLevelOffset(width, height, mipLevelCount(width, height));
}

// Whether the sampler reads levels above 0 (the min filter is one of the four *_MIPMAP_* ones, or not a valid
// filter at all, which applySamplerState turns into LINEAR_MIPMAP_LINEAR) and there are any.
bool usesMipmaps(const Texture& t);
// Whether t.mips is a whole chain for t's size (a 1x1 texture has an empty one).
inline bool hasMipChain(const Texture& t) { return t.mips.size() == mipChainBytes(t.width, t.height); }

// Levels 1.. of t (t.rgba8 is level 0, width * height * 4 bytes) as Texture::mips holds them. Deterministic: the
// same bytes on every run and machine for the same input.
std::vector<uint8_t> buildMipChain(const Texture& t, const MipChainPlan& plan);
void generateMipChain(Texture& t, const MipChainPlan& plan);

// The plan of every texture from the materials that reference it (one per Scene::textures entry).
std::vector<MipChainPlan> planMipChains(const Scene& scene);
// The plan of a texture seen alone, from its encoding (no material to say more): Color or Linear, no alpha test.
MipChainPlan planFromEncoding(const Texture& t);
// Gives every texture whose sampler uses mipmaps and that has no chain yet (hasMipChain false) its chain, by
// planMipChains. Textures that carry a chain (a package's) are left as they are, so calling it again does nothing.
void generateMipChains(Scene& scene);

} // namespace breach
