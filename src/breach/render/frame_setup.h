// Frame state every renderer shares: GL pipeline defaults (reversed-Z, sRGB) and the per-frame UBO contents.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/renderer.h"
#include "shared/frame.h"

namespace breach {

// Lighting of a frame: the scene's first directional light, else a default sun.
// anchor: the GPU-driven renderer's object-translation origin (ObjectRecord); the direct renderer passes the eye.
gpu::FrameData makeFrameData(const Scene& scene, const View& view, DebugView debug, const glm::dvec3& anchor);

// Clear to the background and set the depth/raster state (GL_GREATER against a 0 clear, ZERO_TO_ONE clip).
void beginFrame(const View& view);

// The UBO at kFrameBinding.
class FrameUniforms {
public:
    void create();
    void update(const gpu::FrameData& data);
private:
    gl::Buffer buffer_;
};

} // namespace breach
