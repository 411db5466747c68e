// The occlusion test of the late cull phase (render/occlusion.h): an object's box, projected to a screen rectangle
// and its nearest depth, against the farthest depth of the view's Hi-Z pyramid over that rectangle. Conservative
// in every step: a box that reaches in front of the near plane (or behind the eye) is never occluded; the rectangle
// holds every pixel whose centre the box can cover, plus one pixel for rounding and sub-pixel snapping; the
// nearest depth is raised by a relative 1e-5 before it is compared; anything non-finite counts as visible.
#include "hiz.glsl"

// A camera-relative world box (centre c, half extents e along the world axes) through viewProj (reversed-Z,
// clip depth 0..1) onto a size.x x size.y viewport. Returns false when the box reaches in front of the near plane
// or behind the eye (no rectangle then: it is visible). Else lo/hi: the pixel rectangle [floor(min), floor(max)]
// of the projected corners widened by one pixel (not clamped); nearest: the largest corner depth.
bool projectBox(vec3 c, vec3 e, mat4 viewProj, vec2 size, out vec2 lo, out vec2 hi, out float nearest) {
    vec4 C = viewProj * vec4(c, 1.0);
    vec4 X = viewProj[0] * e.x, Y = viewProj[1] * e.y, Z = viewProj[2] * e.z;
    vec2 mn = vec2(1e30), mx = vec2(-1e30);
    nearest = 0.0;
    for (int k = 0; k < 8; ++k) {
        vec4 p = C + ((k & 1) != 0 ? X : -X) + ((k & 2) != 0 ? Y : -Y) + ((k & 4) != 0 ? Z : -Z);
        if (!(p.w > 0.0) || !(p.z < p.w)) return false; // behind the eye, or nearer than the near plane (depth 1)
        vec3 ndc = p.xyz / p.w;
        mn = min(mn, ndc.xy);
        mx = max(mx, ndc.xy);
        nearest = max(nearest, ndc.z);
    }
    lo = floor((mn * 0.5 + 0.5) * size) - 1.0;
    hi = floor((mx * 0.5 + 0.5) * size) + 1.0;
    return true;
}

// True when every pixel the box can cover already holds something nearer than all of it: the pyramid (levels
// levels, level 0 the view's size.x x size.y depth padded to powers of two) says the farthest depth over the
// rectangle is nearer than the box's nearest point. A rectangle wholly off the viewport counts as visible (the
// frustum test kept it; rounding, not occlusion, put it there).
bool boxOccluded(vec3 c, vec3 e, mat4 viewProj, ivec2 size, sampler2D pyramid, int levels) {
    vec2 lo, hi;
    float nearest;
    if (!projectBox(c, e, viewProj, vec2(size), lo, hi, nearest)) return false;
    if (!(lo.x <= hi.x && lo.y <= hi.y) || any(isinf(lo)) || any(isinf(hi))) return false;
    vec2 lim = vec2(size - 1);
    vec2 a = clamp(lo, vec2(0.0), lim), b = clamp(hi, vec2(0.0), lim);
    if (hi.x < 0.0 || hi.y < 0.0 || lo.x > lim.x || lo.y > lim.y) return false;
    float farthest = hizFarthest(pyramid, ivec2(a), ivec2(b), levels);
    return nearest * (1.0 + 1e-5) < farthest;
}
