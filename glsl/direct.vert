#version 450 core
// Direct renderer: classic vertex attributes and per-object uniforms, one glDrawElements per object.
#include "frame_block.glsl"

layout(location = kAttribPosition) in vec3 a_position;
layout(location = kAttribNormal) in vec3 a_normal;
layout(location = kAttribUv) in vec2 a_uv;

layout(location = kLocModel) uniform mat4 u_model;               // object -> camera-relative world
layout(location = kLocNormalMatrix) uniform mat3 u_normalMatrix; // inverse transpose of the world 3x3

out vec3 v_position; // camera-relative world (the eye at the origin)
out vec3 v_normal;
out vec2 v_uv;

void main() {
    vec4 p = u_model * vec4(a_position, 1.0);
    gl_Position = view.viewProj * p;
    v_position = p.xyz;
    v_normal = u_normalMatrix * a_normal;
    v_uv = a_uv;
}
