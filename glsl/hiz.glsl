// Reading the Hi-Z pyramid (render/depth_pyramid.h, glsl/depth_pyramid.comp). Reversed-Z: larger is nearer.

// The farthest (smallest) depth over level-0 pixels [lo, hi] (inclusive; clamped by the caller to the pyramid's
// level-0 size): read at the lowest level where the rectangle spans at most 2 texels per axis (2^level > its extent),
// the at most 4 texels covering it. Conservative: no pixel of the rectangle is farther than what this returns, since
// each level's texel is the minimum of every pixel it covers.
float hizFarthest(sampler2D pyramid, ivec2 lo, ivec2 hi, int levels) {
    ivec2 extent = max(hi - lo, ivec2(0));
    int m = max(extent.x, extent.y);
    int level = min(m == 0 ? 0 : findMSB(m) + 1, levels - 1);
    ivec2 a = lo >> level, b = hi >> level;
    float d = min(texelFetch(pyramid, a, level).r, texelFetch(pyramid, ivec2(b.x, a.y), level).r);
    return min(d, min(texelFetch(pyramid, ivec2(a.x, b.y), level).r, texelFetch(pyramid, b, level).r));
}
