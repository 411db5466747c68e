// Offscreen render target: sRGB colour + 32-bit float depth (reversed-Z), with readback to an Image.
#pragma once

#include "breach/gl/handles.h"
#include "breach/image/image.h"

#include <string>

namespace breach {

class RenderTarget {
public:
    bool create(uint32_t width, uint32_t height, std::string& why);
    void bind() const; // binds the FBO, sets the viewport
    Image readColor() const; // waits for the GPU; rows top to bottom
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    GLuint framebuffer() const { return fbo_.get(); }

private:
    gl::Framebuffer fbo_;
    gl::Texture color_, depth_;
    uint32_t width_ = 0, height_ = 0;
};

} // namespace breach
