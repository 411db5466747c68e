// FBO with SRGB8_ALPHA8 colour (shading is linear, GL_FRAMEBUFFER_SRGB encodes) and DEPTH_COMPONENT32F.
#include "breach/render/target.h"

#include <algorithm>

namespace breach {

bool RenderTarget::create(uint32_t width, uint32_t height, std::string& why) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (width == 0 || height == 0 || width > uint32_t(maxSize) || height > uint32_t(maxSize)) {
        why = "size " + std::to_string(width) + "x" + std::to_string(height) + " outside 1.." +
              std::to_string(maxSize);
        return false;
    }
    width_ = width;
    height_ = height;
    color_ = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(color_.get(), 1, GL_SRGB8_ALPHA8, GLsizei(width), GLsizei(height));
    depth_ = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(depth_.get(), 1, GL_DEPTH_COMPONENT32F, GLsizei(width), GLsizei(height));
    fbo_ = gl::createFramebuffer();
    glNamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, color_.get(), 0);
    glNamedFramebufferTexture(fbo_.get(), GL_DEPTH_ATTACHMENT, depth_.get(), 0);
    GLenum st = glCheckNamedFramebufferStatus(fbo_.get(), GL_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE) {
        why = "framebuffer incomplete (status 0x" + std::to_string(st) + ")";
        return false;
    }
    return true;
}

Image RenderTarget::readColor() const {
    Image img;
    img.width = width_;
    img.height = height_;
    img.rgba.resize(size_t(width_) * height_ * 4);
    std::vector<uint8_t> raw(img.rgba.size());
    // With GL_FRAMEBUFFER_SRGB on, some drivers decode sRGB on readback; the PNG wants the stored bytes.
    GLboolean srgb = glIsEnabled(GL_FRAMEBUFFER_SRGB);
    GLint pack = 4, readFbo = 0;
    glGetIntegerv(GL_PACK_ALIGNMENT, &pack);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFbo);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glNamedFramebufferReadBuffer(fbo_.get(), GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_.get());
    glReadPixels(0, 0, GLsizei(width_), GLsizei(height_), GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(readFbo));
    glPixelStorei(GL_PACK_ALIGNMENT, pack);
    if (srgb) glEnable(GL_FRAMEBUFFER_SRGB);
    // GL rows are bottom to top.
    size_t row = size_t(width_) * 4;
    for (uint32_t y = 0; y < height_; ++y)
        std::copy_n(&raw[size_t(height_ - 1 - y) * row], row, &img.rgba[size_t(y) * row]);
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255; // frames are opaque
    return img;
}

} // namespace breach
