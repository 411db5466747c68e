// Where a pass draws, as the caller says it: which framebuffer (an FBO or the default one), which rectangle of
// it, and whether colour and depth are cleared first or kept (so a second view can draw into a corner of the
// first one's target, or a later pass onto an earlier one's depth).
#pragma once

#include "breach/gl/state_scope.h"

#include <glm/glm.hpp>

namespace breach {

enum class LoadOp : uint8_t { Clear, Load };

// The background every renderer clears to (linear).
constexpr glm::vec4 kBackgroundColor{0.030f, 0.036f, 0.048f, 1.0f};

struct PassTarget {
    GLuint framebuffer = 0;            // 0: the default framebuffer (a window's back buffer)
    glm::ivec4 viewport{0, 0, 1, 1};   // x, y, width, height in pixels; origin lower left
    LoadOp color = LoadOp::Clear, depth = LoadOp::Clear; // clears cover the viewport rectangle only
    glm::vec4 clearColor = kBackgroundColor;
    // Linear shading is encoded to sRGB on write (GL_FRAMEBUFFER_SRGB). Takes effect where the colour buffer is
    // sRGB (RenderTarget's is; a window's default framebuffer is when it was created sRGB-capable).
    bool srgbEncode = true;
    // The framebuffer's size where known (whole() sets it; 0 x 0 = unknown): a viewport that covers it all is
    // cleared without a scissor rectangle.
    glm::ivec2 framebufferSize{0, 0};

    static PassTarget whole(GLuint framebuffer, uint32_t width, uint32_t height) {
        PassTarget t;
        t.framebuffer = framebuffer;
        t.viewport = glm::ivec4(0, 0, int(width), int(height));
        t.framebufferSize = glm::ivec2(int(width), int(height));
        return t;
    }
    bool coversFramebuffer() const {
        return viewport == glm::ivec4(0, 0, framebufferSize.x, framebufferSize.y) && framebufferSize.x > 0;
    }
};

// Binds the target, sets its viewport and performs its clears, all through scope (restored when it ends).
void beginPass(gl::StateScope& scope, const PassTarget& target);

// The raster state every draw pass of the library starts from: reversed-Z (clip depth 0..1, GL_GREATER against
// a 0 clear, depth writes on), back faces culled (counter-clockwise front), no blending.
void setDrawState(gl::StateScope& scope);

} // namespace breach
