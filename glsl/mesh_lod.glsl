// The LOD table (one MeshLodRecord per level after level 0, MeshRecord.lod = first record, level count) and the
// index range of a chosen level: shared by cull pass 1 (which chooses) and pass 3 (which writes the command).
#include "shared/constants.h"
#include "shared/gpu_records.h"

layout(std430, binding = kMeshLodBinding) readonly buffer MeshLods { MeshLodRecord meshLods[]; };

// Index range (x first, y count) of level `level` of m (0: m.range.xy).
uvec2 lodRange(MeshRecord m, uint level) {
    if (level == 0u) return m.range.xy;
    MeshLodRecord l = meshLods[m.lod.x + level - 1u];
    return uvec2(l.firstIndex, l.indexCount);
}
