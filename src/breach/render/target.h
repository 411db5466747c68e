// Offscreen render target: sRGB colour + 32-bit float depth (reversed-Z), with readback to an Image. Passes draw
// into it through a PassTarget (render/pass_target.h); nothing here changes GL state for longer than a call.
#pragma once

#include "breach/gl/handles.h"
#include "breach/image/image.h"
#include "breach/render/pass_target.h"

#include <string>

namespace breach {

class RenderTarget {
public:
    bool create(uint32_t width, uint32_t height, std::string& why);
    // The whole target, cleared first (the usual first pass of a frame).
    PassTarget passTarget() const { return PassTarget::whole(fbo_.get(), width_, height_); }
    Image readColor() const; // waits for the GPU; rows top to bottom; restores the bindings it changes
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    GLuint framebuffer() const { return fbo_.get(); }

private:
    gl::Framebuffer fbo_;
    gl::Texture color_, depth_;
    uint32_t width_ = 0, height_ = 0;
};

} // namespace breach
