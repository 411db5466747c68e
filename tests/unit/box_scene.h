// Scenes of boxes for the GL-free shadow tests: one unit cube mesh, each object a box scaled and placed by its
// world matrix.
#pragma once

#include "breach/scene/scene.h"

namespace breach::test {

inline Mesh unitCube() {
    Mesh m;
    m.name = "cube";
    for (int i = 0; i < 8; ++i) m.positions.emplace_back(i & 1 ? 0.5f : -0.5f, i & 2 ? 0.5f : -0.5f, i & 4 ? 0.5f : -0.5f);
    m.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
    computeBounds(m);
    return m;
}

// A box of size (world units) centred on center; the scene's first mesh is the unit cube (added if absent).
inline void addBox(Scene& s, const glm::dvec3& center, const glm::dvec3& size) {
    if (s.meshes.empty()) {
        s.meshes.push_back(unitCube());
        s.materials.push_back(Material{});
    }
    Object o;
    o.mesh = 0;
    o.material = 0;
    o.world = glm::dmat4(1.0);
    o.world[0][0] = size.x;
    o.world[1][1] = size.y;
    o.world[2][2] = size.z;
    o.world[3] = glm::dvec4(center, 1.0);
    s.objects.push_back(o);
}

} // namespace breach::test
