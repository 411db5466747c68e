// The per-frame UBO as a GLSL block.
#include "shared/constants.h"
#include "shared/frame.h"
layout(std140, binding = 0) uniform FrameBlock { FrameData frame; };
