#version 450 core
// Hi-Z depth pyramid (render/depth_pyramid.h), one level per dispatch. Level 0 is the view's reversed-Z depth,
// padded with 0 (the far plane: it hides nothing) up to powers of two per axis; each level above holds the minimum,
// the farthest depth, of the 2x2 texels below it (at an axis already 1 texel wide, of the 1 or 2 there). So texel x
// of level L covers exactly level-0 pixels [x 2^L, (x + 1) 2^L): every pixel lies under one texel per level whatever
// the view's size, which is how odd and non-power-of-two sizes stay conservative.
#include "shared/constants.h"

layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = kHizDepthUnit) uniform sampler2D u_depth;
layout(r32f, binding = kHizBelowImage) uniform readonly image2D u_below;
layout(r32f, binding = kHizLevelImage) uniform writeonly image2D u_level;
layout(location = kLocHizMode) uniform uint u_mode;
layout(location = kLocHizSourceSize) uniform ivec2 u_sourceSize;
layout(location = kLocHizSourceOrigin) uniform ivec2 u_sourceOrigin; // the view's lower-left pixel in the texture

void main() {
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    ivec2 size = imageSize(u_level);
    if (p.x >= size.x || p.y >= size.y) return;
    float d;
    if (u_mode == 0u) {
        d = (p.x < u_sourceSize.x && p.y < u_sourceSize.y) ? texelFetch(u_depth, u_sourceOrigin + p, 0).r : 0.0;
    } else {
        ivec2 below = imageSize(u_below);
        ivec2 q = min(2 * p, below - 1), r = min(2 * p + 1, below - 1);
        d = min(min(imageLoad(u_below, q).r, imageLoad(u_below, ivec2(r.x, q.y)).r),
                min(imageLoad(u_below, ivec2(q.x, r.y)).r, imageLoad(u_below, r).r));
    }
    imageStore(u_level, p, vec4(d));
}
