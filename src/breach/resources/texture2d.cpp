// 2D texture upload: every level from the CPU mip chain, and the glTF sampler state.
#include "breach/resources/texture2d.h"

namespace breach {

void applySamplerState(GLuint texture, const Texture& tex) {
    bool mipmapped = tex.minFilter == GL_NEAREST_MIPMAP_NEAREST || tex.minFilter == GL_LINEAR_MIPMAP_NEAREST ||
                     tex.minFilter == GL_NEAREST_MIPMAP_LINEAR || tex.minFilter == GL_LINEAR_MIPMAP_LINEAR;
    GLenum minF = (tex.minFilter == GL_NEAREST || tex.minFilter == GL_LINEAR || mipmapped) ? tex.minFilter
                                                                                          : GL_LINEAR_MIPMAP_LINEAR;
    GLenum magF = tex.magFilter == GL_NEAREST ? GL_NEAREST : GL_LINEAR;
    auto wrap = [](uint32_t w) -> GLenum {
        return (w == GL_CLAMP_TO_EDGE || w == GL_MIRRORED_REPEAT) ? GLenum(w) : GLenum(GL_REPEAT);
    };
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GLint(minF));
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GLint(magF));
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GLint(wrap(tex.wrapS)));
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GLint(wrap(tex.wrapT)));
}

uint32_t storageLevels(const Texture& tex) {
    // A NEAREST or LINEAR min filter never reads above level 0 (texture completeness needs only the base level).
    return usesMipmaps(tex) ? mipLevelCount(tex.width, tex.height) : 1u;
}

const uint8_t* uploadChain(const Texture& tex, const MipChainPlan& plan, std::vector<uint8_t>& scratch) {
    scratch.clear();
    if (storageLevels(tex) <= 1) return nullptr;
    if (hasMipChain(tex)) return tex.mips.data();
    scratch = buildMipChain(tex, plan);
    return scratch.empty() ? nullptr : scratch.data();
}

gl::Texture uploadTexture2D(const Texture& tex, const MipChainPlan& plan) {
    gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
    const uint32_t levels = storageLevels(tex);
    glTextureStorage2D(t.get(), GLsizei(levels), tex.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GLsizei(tex.width),
                       GLsizei(tex.height));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Images are stored top row first; glTF UV (0,0) is the top-left corner, so uploading rows in file order
    // makes v = 0 the first row, which is what texture(uv) then samples. No flip. Every level likewise.
    glTextureSubImage2D(t.get(), 0, 0, 0, GLsizei(tex.width), GLsizei(tex.height), GL_RGBA, GL_UNSIGNED_BYTE,
                        tex.rgba8.data());
    std::vector<uint8_t> scratch;
    const uint8_t* chain = uploadChain(tex, plan, scratch);
    for (uint32_t l = 1; l < levels && chain; ++l)
        glTextureSubImage2D(t.get(), GLint(l), 0, 0, GLsizei(mipLevelSize(tex.width, l)),
                            GLsizei(mipLevelSize(tex.height, l)), GL_RGBA, GL_UNSIGNED_BYTE,
                            chain + mipLevelOffset(tex.width, tex.height, l));
    applySamplerState(t.get(), tex);
    return t;
}

gl::Texture uploadTexture2D(const Texture& tex) { return uploadTexture2D(tex, planFromEncoding(tex)); }

} // namespace breach
