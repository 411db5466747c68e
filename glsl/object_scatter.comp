#version 450 core
// Moves this frame's changed object records from the upload ring into the object buffer.
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(local_size_x = 64) in; // kScatterGroupSize
layout(std430, binding = 12) readonly buffer Updates { ObjectUpdate updates[]; };   // kUpdateBinding
layout(std430, binding = 2) writeonly buffer Objects { ObjectRecord objects[]; };   // kObjectBinding
layout(location = 0) uniform uint u_count;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    objects[updates[i].target.x] = updates[i].record;
}
