// The per-frame and per-view UBOs as GLSL blocks (layouts in shared/frame.h).
#include "shared/constants.h"
#include "shared/frame.h"
layout(std140, binding = kFrameBinding) uniform FrameBlock { FrameData frame; };
layout(std140, binding = kViewBinding) uniform ViewBlock { ViewData view; };
