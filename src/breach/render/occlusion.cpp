// Two-phase occlusion culling state of a view (occlusion.h).
#include "breach/render/occlusion.h"

#include "breach/gl/state_scope.h"

#include <algorithm>
#include <vector>

namespace breach {

bool ViewOcclusion::create(std::string& why) { return pyramid_.create(why); }

void ViewOcclusion::beginFrame(uint32_t objects) {
    if (objects != objects_ || !history_[0]) {
        objects_ = objects;
        const std::vector<uint32_t> zeros(std::max<uint32_t>(objects, 1), 0u);
        for (gl::Buffer& h : history_) {
            h = gl::createBuffer();
            glNamedBufferStorage(h.get(), GLsizeiptr(zeros.size() * 4), zeros.data(), 0);
        }
        cur_ = 0;
        return;
    }
    cur_ = 1 - cur_;
}

OcclusionPhase ViewOcclusion::early(uint32_t blendFirstSlot) const {
    OcclusionPhase p;
    p.late = false;
    p.history = historyBuffer(false);
    p.historyOut = historyBuffer(true);
    p.pyramid = pyramid_.texture();
    p.blendFirstSlot = blendFirstSlot;
    return p;
}

OcclusionPhase ViewOcclusion::late(uint32_t blendFirstSlot, const CullOutputs& earlyOutputs) const {
    OcclusionPhase p = early(blendFirstSlot);
    p.late = true;
    p.pyramidLevels = pyramidValid_ ? pyramid_.levels() : 0;
    p.early = &earlyOutputs;
    return p;
}

void ViewOcclusion::buildFromTexture(GLuint depthTexture, uint32_t width, uint32_t height) {
    pyramid_.build(depthTexture, width, height);
    pyramidValid_ = true;
}

bool ViewOcclusion::buildFromTarget(const PassTarget& target, std::string& why) {
    pyramidValid_ = false;
    const GLuint fb = target.framebuffer;
    const GLenum attachment = fb == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
    GLint type = GL_NONE, bits = 0, stencil = 0, component = GL_NONE, samples = 0;
    glGetNamedFramebufferAttachmentParameteriv(fb, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &type);
    if (type != GL_NONE) {
        glGetNamedFramebufferAttachmentParameteriv(fb, attachment, GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &bits);
        glGetNamedFramebufferAttachmentParameteriv(fb, attachment, GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &component);
        glGetNamedFramebufferAttachmentParameteriv(fb, fb == 0 ? GL_STENCIL : GL_DEPTH_ATTACHMENT,
                                                   GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencil);
    }
    glGetNamedFramebufferParameteriv(fb, GL_SAMPLES, &samples);
    if (type == GL_NONE || bits == 0) {
        why = "the target has no depth buffer";
        return false;
    }
    if (samples > 1) {
        why = "the target's depth is multisampled";
        return false;
    }
    const glm::ivec4 vp = target.viewport;
    const glm::ivec2 size(std::max(1, vp.z), std::max(1, vp.w));
    // A depth-only 2D texture (RenderTarget's): the pyramid reads its viewport rectangle in place. No draw is in
    // flight while the compute pass reads it, so this is no feedback loop; the copy below cost ~0.2 ms at 1080p on
    // the H100 (bench/RESULTS.md).
    if (type == GL_TEXTURE) {
        GLint name = 0, level = -1, layered = GL_TRUE;
        glGetNamedFramebufferAttachmentParameteriv(fb, attachment, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &name);
        glGetNamedFramebufferAttachmentParameteriv(fb, attachment, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &level);
        glGetNamedFramebufferAttachmentParameteriv(fb, attachment, GL_FRAMEBUFFER_ATTACHMENT_LAYERED, &layered);
        GLint target2d = 0, internal = 0, w = 0, h = 0;
        if (name > 0) {
            glGetTextureParameteriv(GLuint(name), GL_TEXTURE_TARGET, &target2d);
            glGetTextureLevelParameteriv(GLuint(name), 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
            glGetTextureLevelParameteriv(GLuint(name), 0, GL_TEXTURE_WIDTH, &w);
            glGetTextureLevelParameteriv(GLuint(name), 0, GL_TEXTURE_HEIGHT, &h);
        }
        const bool depthOnly = internal == GL_DEPTH_COMPONENT32F || internal == GL_DEPTH_COMPONENT24 ||
                               internal == GL_DEPTH_COMPONENT16 || internal == GL_DEPTH_COMPONENT32;
        const bool inside = vp.x >= 0 && vp.y >= 0 && vp.x + size.x <= w && vp.y + size.y <= h;
        if (name > 0 && level == 0 && !layered && target2d == GL_TEXTURE_2D && depthOnly && inside) {
            pyramid_.build(GLuint(name), uint32_t(size.x), uint32_t(size.y), vp.x, vp.y);
            pyramidValid_ = true;
            return true;
        }
    }
    // The copy's format must be the target's (a depth blit copies between equal formats only).
    GLenum format = 0;
    if (component == GL_FLOAT) format = stencil ? GL_DEPTH32F_STENCIL8 : GL_DEPTH_COMPONENT32F;
    else if (bits == 24) format = stencil ? GL_DEPTH24_STENCIL8 : GL_DEPTH_COMPONENT24;
    else if (bits == 16 && !stencil) format = GL_DEPTH_COMPONENT16;
    else if (bits == 32 && !stencil) format = GL_DEPTH_COMPONENT32;
    if (!format) {
        why = "the target's depth format (" + std::to_string(bits) + " bits, stencil " + std::to_string(stencil) +
              ") has no copy format here";
        return false;
    }
    if (!depth_ || format != depthFormat_ || size != depthSize_) {
        depth_ = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(depth_.get(), 1, format, size.x, size.y);
        glTextureParameteri(depth_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(depth_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        depthFbo_ = gl::createFramebuffer();
        const bool hasStencil = format == GL_DEPTH32F_STENCIL8 || format == GL_DEPTH24_STENCIL8;
        glNamedFramebufferTexture(depthFbo_.get(), hasStencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                  depth_.get(), 0);
        glNamedFramebufferDrawBuffer(depthFbo_.get(), GL_NONE);
        glNamedFramebufferReadBuffer(depthFbo_.get(), GL_NONE);
        depthFormat_ = format;
        depthSize_ = size;
    }
    {
        gl::StateScope state;
        state.enable(GL_SCISSOR_TEST, false); // blits obey the scissor test
        glBlitNamedFramebuffer(fb, depthFbo_.get(), vp.x, vp.y, vp.x + size.x, vp.y + size.y, 0, 0, size.x, size.y,
                               GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    }
    pyramid_.build(depth_.get(), uint32_t(size.x), uint32_t(size.y));
    pyramidValid_ = true;
    return true;
}

} // namespace breach
