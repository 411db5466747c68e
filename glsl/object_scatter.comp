#version 450 core
// Moves this frame's changed object records from the upload ring into the object buffer.
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(local_size_x = kScatterGroupSize) in;
layout(std430, binding = kUpdateBinding) readonly buffer Updates { ObjectUpdate updates[]; };
layout(std430, binding = kObjectBinding) writeonly buffer Objects { ObjectRecord objects[]; };
layout(location = kLocUpdateCount) uniform uint u_count;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    objects[updates[i].target.x] = updates[i].record;
}
