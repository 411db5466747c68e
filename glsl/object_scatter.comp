#version 450 core
// Moves this frame's changed object transforms from the upload ring into the object buffer, and their flags into
// the info buffer (non-finite transforms are flagged kObjectSkip there).
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(local_size_x = kScatterGroupSize) in;
layout(std430, binding = kUpdateBinding) readonly buffer Updates { ObjectUpdate updates[]; };
layout(std430, binding = kObjectBinding) writeonly buffer Objects { ObjectTransform objects[]; };
layout(std430, binding = kObjectInfoBinding) buffer ObjectInfos { ObjectInfo objectInfos[]; };
layout(location = kLocUpdateCount) uniform uint u_count;

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= u_count) return;
    uint object = updates[i].target.x;
    objects[object] = updates[i].transform;
    objectInfos[object].flags = updates[i].target.y;
}
