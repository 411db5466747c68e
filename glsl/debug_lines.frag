#version 450 core
#include "shared/constants.h"

layout(location = kLocLineColor) uniform vec4 u_color;
layout(location = kFragColor) out vec4 o_color;

void main() { o_color = u_color; }
