// Hi-Z depth pyramid (depth_pyramid.h).
#include "breach/render/depth_pyramid.h"

#include "breach/gl/shader.h"
#include "breach/gl/state_scope.h"
#include "shared/constants.h"

#include <algorithm>

namespace breach {

uint32_t nextPowerOfTwo(uint32_t n) {
    uint32_t p = 1;
    while (p < n && p < (1u << 31)) p <<= 1;
    return p;
}

bool DepthPyramid::create(std::string& why) {
    program_ = gl::buildProgram({{GL_COMPUTE_SHADER, "depth_pyramid.comp"}}, {}, why);
    if (!program_) return false;
    sampler_ = gl::createDepthFetchSampler();
    return true;
}

uint64_t DepthPyramid::bytes() const {
    uint64_t b = 0;
    for (uint32_t l = 0; l < levels_; ++l) b += uint64_t(std::max(width_ >> l, 1u)) * std::max(height_ >> l, 1u) * 4;
    return b;
}

void DepthPyramid::build(GLuint depthTexture, uint32_t width, uint32_t height, int originX, int originY) {
    if (!pyramid_ || width != sourceWidth_ || height != sourceHeight_) {
        sourceWidth_ = width;
        sourceHeight_ = height;
        width_ = nextPowerOfTwo(std::max(width, 1u));
        height_ = nextPowerOfTwo(std::max(height, 1u));
        levels_ = 1;
        while ((std::max(width_, height_) >> (levels_ - 1)) > 1) ++levels_;
        pyramid_ = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(pyramid_.get(), GLsizei(levels_), GL_R32F, GLsizei(width_), GLsizei(height_));
        glTextureParameteri(pyramid_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
        glTextureParameteri(pyramid_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    gl::StateScope state; // the program binding is the caller's again afterwards
    state.useProgram(program_.get());
    glBindTextureUnit(GLuint(gpu::kHizDepthUnit), depthTexture);
    glBindSampler(GLuint(gpu::kHizDepthUnit), sampler_.get());
    glUniform2i(gpu::kLocHizSourceSize, GLint(width), GLint(height));
    glUniform2i(gpu::kLocHizSourceOrigin, originX, originY);
    for (uint32_t l = 0; l < levels_; ++l) {
        const uint32_t w = std::max(width_ >> l, 1u), h = std::max(height_ >> l, 1u);
        if (l <= 1) glUniform1ui(gpu::kLocHizMode, l == 0 ? 0u : 1u); // uniforms stay with the program
        if (l > 0) glBindImageTexture(GLuint(gpu::kHizBelowImage), pyramid_.get(), GLint(l - 1), GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
        glBindImageTexture(GLuint(gpu::kHizLevelImage), pyramid_.get(), GLint(l), GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
        glDispatchCompute((w + 7) / 8, (h + 7) / 8, 1);
        glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT); // the next level reads this one
    }
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT); // readers fetch it as a texture
    glBindSampler(GLuint(gpu::kHizDepthUnit), 0);
    glBindTextureUnit(GLuint(gpu::kHizDepthUnit), 0);
    glBindImageTexture(GLuint(gpu::kHizBelowImage), 0, 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32F);
    glBindImageTexture(GLuint(gpu::kHizLevelImage), 0, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
}

} // namespace breach
