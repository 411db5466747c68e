// CPU reference for the Forward+ light grid (render/light_grid.h, glsl/light_cull.comp), in double, from the
// depth buffer the GPU read. Two answers per tile:
//   touching  the exact set: lights whose sphere contains the surface point of at least one of the tile's pixels
//             (each pixel's depth unprojected at its centre through the view's matrix, in double). A conservative
//             culling must list all of these; whatever else it lists is a false positive.
//   accepted  what the tile-volume test the shader runs (side and depth planes from viewProj's rows, the view-space
//             box of the frustum piece) accepts in double without margins: the method's own looseness, with float
//             taken out. borderline: lights the same test accepts only once the sphere is grown by several times
//             the shader's float margins; there float may decide either way, everywhere else the GPU must agree.
#pragma once

#include "breach/render/view.h"
#include "shared/gpu_records.h"

#include <vector>

namespace breach::test {

struct LightGridReference {
    uint32_t tilesX = 0, tilesY = 0;                 // tile t = ty * tilesX + tx, from the lower-left corner
    std::vector<uint8_t> hasGeometry;                // some pixel of the tile has depth > 0
    std::vector<std::vector<uint32_t>> touching;     // ascending light indices
    std::vector<std::vector<uint32_t>> accepted;
    std::vector<std::vector<uint32_t>> borderline;
};

// depth: view.width * view.height floats, rows bottom to top (glReadPixels / glGetTextureImage order).
// lights: the records the GPU read (positions relative to anchor, the frame's anchor).
// nearToFar: the tile volume reaches from the near plane to the farthest depth, background included (the GPU's
// nearToFar mode); touching does not depend on it.
LightGridReference computeLightGridReference(const View& view, const glm::dvec3& anchor,
                                             const std::vector<float>& depth,
                                             const std::vector<gpu::LightRecord>& lights, bool nearToFar);

} // namespace breach::test
