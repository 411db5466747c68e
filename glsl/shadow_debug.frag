#version 450 core
// The shadow-atlas debug view (render/shadow_pass.h): the atlas fitted square into the viewport, depth as grey
// (reversed Z: black where nothing was drawn, brighter nearer the light), each tile of the view's plan outlined
// in the colour of its kind (spot yellow, cube face cyan, cascade magenta). Outside the square: dark grey.
#include "shadow_block.glsl"

layout(location = 0) uniform ivec4 u_viewport; // x, y, width, height
layout(binding = kShadowAtlasUnit) uniform sampler2D u_atlas;
layout(location = kFragColor) out vec4 o_color;

void main() {
    vec2 p = gl_FragCoord.xy - vec2(u_viewport.xy);
    float side = float(min(u_viewport.z, u_viewport.w));
    vec2 origin = 0.5 * (vec2(u_viewport.zw) - vec2(side));
    vec2 uv = (p - origin) / side;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) {
        o_color = vec4(0.02, 0.02, 0.02, 1.0);
        return;
    }
    float d = texture(u_atlas, uv).r;
    vec3 c = vec3(d > 0.0 ? 0.15 + 0.85 * sqrt(d) : 0.0);
    float px = 1.0 / side; // one screen pixel in atlas coordinates
    for (uint k = 0u; k < shadowHeader.w; ++k) {
        vec4 r = shadowViews[k].rect;
        bool inside = all(greaterThanEqual(uv, r.xy)) && all(lessThan(uv, r.zw));
        bool edge = inside && (any(lessThan(uv - r.xy, vec2(px))) || any(lessThan(r.zw - uv, vec2(px))));
        if (edge) {
            uint kind = shadowViews[k].params.y;
            c = kind == 0u ? vec3(1.0, 0.85, 0.1) : kind == 1u ? vec3(0.1, 0.9, 1.0) : vec3(1.0, 0.2, 0.9);
        }
    }
    o_color = vec4(c, 1.0);
}
