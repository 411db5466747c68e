#version 450 core
// Direct renderer: classic vertex attributes and per-object uniforms, one glDrawElements per object.
#include "frame_block.glsl"

layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;

layout(location = 0) uniform mat4 u_model;        // object -> camera-relative world
layout(location = 1) uniform mat3 u_normalMatrix; // inverse transpose of the world 3x3

out vec3 v_normal;
out vec2 v_uv;

void main() {
    vec4 p = u_model * vec4(a_position, 1.0);
    gl_Position = frame.viewProj * p;
    v_normal = u_normalMatrix * a_normal;
    v_uv = a_uv;
}
