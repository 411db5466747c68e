// 2D texture upload with glGenerateMipmap and the glTF sampler state.
#include "breach/resources/texture2d.h"

#include <algorithm>

namespace breach {

int mipLevelCount(uint32_t w, uint32_t h) {
    int levels = 1;
    for (uint32_t s = std::max(w, h); s > 1; s >>= 1) ++levels;
    return levels;
}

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

gl::Texture uploadTexture2D(const Texture& tex) {
    gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
    int levels = mipLevelCount(tex.width, tex.height);
    glTextureStorage2D(t.get(), levels, tex.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, GLsizei(tex.width),
                       GLsizei(tex.height));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // Images are stored top row first; glTF UV (0,0) is the top-left corner, so uploading rows in file order
    // makes v = 0 the first row, which is what texture(uv) then samples. No flip.
    glTextureSubImage2D(t.get(), 0, 0, 0, GLsizei(tex.width), GLsizei(tex.height), GL_RGBA, GL_UNSIGNED_BYTE,
                        tex.rgba8.data());
    if (levels > 1) glGenerateTextureMipmap(t.get());
    applySamplerState(t.get(), tex);
    return t;
}

} // namespace breach
