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
    // Clears ignore the viewport but obey the scissor: a rectangle is cleared through a scissor of its own, a
    // whole framebuffer with the scissor off (a caller's scissor must not clip it). The draws that follow run
    // unscissored either way.
    if (t.coversFramebuffer()) {
        s.enable(GL_SCISSOR_TEST, false);
    } else {
        s.enable(GL_SCISSOR_TEST, true);
        s.scissor(t.viewport.x, t.viewport.y, t.viewport.z, t.viewport.w);
    }
    // glClearNamedFramebuffer takes the values as arguments: no clear-colour state to save and restore.
    if (t.depth == LoadOp::Clear) {
        const GLfloat far = 0.0f; // reversed Z: 0 is the far plane
        s.depthMask(true);
        glClearNamedFramebufferfv(t.framebuffer, GL_DEPTH, 0, &far);
    }
    if (t.color == LoadOp::Clear) glClearNamedFramebufferfv(t.framebuffer, GL_COLOR, 0, &t.clearColor.r);
    s.enable(GL_SCISSOR_TEST, false);
}

} // namespace breach
