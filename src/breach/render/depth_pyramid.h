// Hi-Z depth pyramid of one view (issue #12's occlusion test reads it): a compute pass per level
// (glsl/depth_pyramid.comp) from the view's reversed-Z depth texture into an r32f texture whose level 0 is the depth
// padded with 0 (far) to powers of two per axis and whose every texel above is the minimum (farthest depth) of the
// 2x2 below. Texel x of level L covers exactly level-0 pixels [x 2^L, (x + 1) 2^L) at any view size: odd and
// non-power-of-two sizes need no special footprint, at the cost of up to 4x the texels of the depth (a 1920x1080
// view: 2048x1024 texels, 8 MiB, 10.7 MiB with its levels). glsl/hiz.glsl reads it (hizFarthest), conservatively.
#pragma once

#include "breach/gl/handles.h"

#include <cstdint>
#include <string>

namespace breach {

class DepthPyramid {
public:
    // Builds the compute program; false + why on failure.
    bool create(std::string& why);
    // Makes the pyramid of the width x height rectangle of depthTexture whose lower-left texel is (originX,
    // originY) (level 0 read with texelFetch); reallocates when the size changes. Ends with the barriers that make
    // it readable by texelFetch.
    void build(GLuint depthTexture, uint32_t width, uint32_t height, int originX = 0, int originY = 0);

    GLuint texture() const { return pyramid_.get(); }
    uint32_t levels() const { return levels_; }
    uint32_t width() const { return width_; }   // level 0 (a power of two)
    uint32_t height() const { return height_; }
    uint64_t bytes() const;                     // GPU memory of every level

private:
    gl::Program program_;
    gl::Sampler sampler_;
    gl::Texture pyramid_;
    uint32_t sourceWidth_ = 0, sourceHeight_ = 0, width_ = 0, height_ = 0, levels_ = 0;
};

// The smallest power of two >= n (n >= 1).
uint32_t nextPowerOfTwo(uint32_t n);

} // namespace breach
