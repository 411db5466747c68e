#version 450 core
// Debug lines (render/debug_lines.h): camera-relative positions from a small SSBO, one vertex each.
#include "shared/constants.h"

layout(std430, binding = kDebugLineBinding) readonly buffer Points { vec4 points[]; };
layout(location = kLocLineViewProj) uniform mat4 u_viewProj;

void main() { gl_Position = u_viewProj * vec4(points[gl_VertexID].xyz, 1.0); }
