// A main view's shadow lookups (render/shadow_pass.h makeShadowBlock): which shadow views this frame has, where
// each one's tile is in the atlas and how a surface point maps into it, and which views belong to which light.
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(std430, binding = kShadowBinding) readonly buffer Shadows {
    uvec4 shadowHeader;                    // x: the sun's first cascade or kNoShadow, y: its cascades, z: atlas side,
                                           // w: shadow views in use
    ShadowRecord shadowViews[kMaxShadowViews];
    uint lightShadows[];                   // per Scene::lights index: first view | views << 16, or kNoShadow
};
