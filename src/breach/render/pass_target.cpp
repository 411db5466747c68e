// Pass targets.
#include "breach/render/pass_target.h"

namespace breach {

void setDrawState(gl::StateScope& s) {
    s.clipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    s.enable(GL_DEPTH_TEST, true);
    s.depthFunc(GL_GREATER);
    s.depthMask(true);
    s.enable(GL_BLEND, false);
    s.enable(GL_CULL_FACE, true);
    s.cullFace(GL_BACK);
    s.frontFace(GL_CCW);
}

void beginPass(gl::StateScope& s, const PassTarget& t) {
    s.bindDrawFramebuffer(t.framebuffer);
    s.enable(GL_FRAMEBUFFER_SRGB, t.srgbEncode);
    s.viewport(t.viewport.x, t.viewport.y, t.viewport.z, t.viewport.w);
    GLbitfield clear = (t.color == LoadOp::Clear ? GL_COLOR_BUFFER_BIT : 0u) |
                       (t.depth == LoadOp::Clear ? GL_DEPTH_BUFFER_BIT : 0u);
    if (!clear) return;
    // Clears ignore the viewport but obey the scissor: scissor to the rectangle so a view clears only its own.
    s.enable(GL_SCISSOR_TEST, true);
    s.scissor(t.viewport.x, t.viewport.y, t.viewport.z, t.viewport.w);
    if (clear & GL_COLOR_BUFFER_BIT) s.clearColor(t.clearColor.r, t.clearColor.g, t.clearColor.b, t.clearColor.a);
    if (clear & GL_DEPTH_BUFFER_BIT) {
        s.clearDepth(0.0); // reversed Z: 0 is the far plane
        s.depthMask(true);
    }
    glClear(clear);
    s.enable(GL_SCISSOR_TEST, false);
}

} // namespace breach
