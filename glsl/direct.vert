#version 450 core
// Direct renderer: classic vertex attributes and per-object uniforms, one glDrawElements per object.
#include "frame_block.glsl"

layout(location = kAttribPosition) in vec3 a_position;
layout(location = kAttribNormal) in vec3 a_normal;
layout(location = kAttribUv) in vec2 a_uv;
#if VERTEX_HAS_UV1
layout(location = kAttribUv1) in vec2 a_uv1;
#endif
#if VERTEX_HAS_COLOR
layout(location = kAttribColor) in vec4 a_color; // 1 for meshes without COLOR_0 (a stride-0 buffer of ones)
#endif

layout(location = kLocModel) uniform mat4 u_model;               // object -> camera-relative world
layout(location = kLocNormalMatrix) uniform mat3 u_normalMatrix; // inverse transpose of the world 3x3

out vec3 v_position; // camera-relative world (the eye at the origin)
out vec3 v_normal;
out vec2 v_uv;
#if VERTEX_HAS_UV1
out vec2 v_uv1;
#endif
#if VERTEX_HAS_COLOR
out vec4 v_color;
#endif

void main() {
    vec4 p = u_model * vec4(a_position, 1.0);
    gl_Position = view.viewProj * p;
    v_position = p.xyz;
    v_normal = u_normalMatrix * a_normal;
    v_uv = a_uv;
#if VERTEX_HAS_UV1
    v_uv1 = a_uv1;
#endif
#if VERTEX_HAS_COLOR
    v_color = a_color;
#endif
}
