// CPU culling and command building for the comparison variants.
#include "breach/render/cpu_commands.h"

#include "breach/render/cull_reference.h"
#include "shared/constants.h"

#include <cstring>

namespace breach {

void CpuCommands::build(const World& world, const View& view, const GpuScene& scene,
                        const std::array<std::vector<uint32_t>, kBucketCount>& order, bool instanced, bool cull,
                        uint64_t& visible, uint64_t& triangles) {
    const Scene& s = world.scene();
    const std::vector<CullBucket>& buckets = scene.buckets();
    const MeshPool& pool = scene.pool();
    const std::vector<uint32_t>& meshOf = scene.meshOfObject();
    draws_.resize(buckets.size());
    perMesh_.resize(pool.tableSize());
    size_t capacity = 0;
    for (const CullBucket& b : buckets) capacity += b.objectCount;
    size_t bytes = capacity * (instanced ? sizeof(uint32_t) : sizeof(gpu::DrawCommand));
    uint8_t* base = ring_.begin(bytes);
    visible = triangles = 0;
    size_t cursor = 0; // commands or list entries written so far
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CullBucket& cb = buckets[k];
        BucketDraws& out = draws_[k];
        out.draws.clear();
        out.commandCount = 0;
        out.commandOffset = ring_.sliceOffset() + cursor * sizeof(gpu::DrawCommand);
        const bool blend = cb.bucket == Bucket::Blend;
        touchedMeshes_.clear();
        for (uint32_t i : order[size_t(cb.bucket)]) {
            const Object& o = s.objects[i];
            if (!world.drawable(i)) continue; // NaN/Inf transform: nowhere to draw it (warned by the object upload)
            if (cull && !objectInFrustum(view, s.meshes[o.mesh], world.transform(i))) continue;
            const gpu::MeshRecord& m = pool.record(meshOf[i]);
            if (m.range.y == 0) continue;
            ++visible;
            if (m.range.w == gpu::kTopologyTriangles) triangles += m.range.y / 3;
            if (!instanced) {
                gpu::DrawCommand c{m.range.y, 1, m.range.x, m.range.z, i};
                std::memcpy(base + cursor * sizeof(c), &c, sizeof(c));
                ++cursor;
                ++out.commandCount;
            } else if (blend) {
                reinterpret_cast<uint32_t*>(base)[cursor] = i;
                out.draws.push_back({meshOf[i], uint32_t(cursor), 1});
                ++cursor;
            } else {
                auto& list = perMesh_[meshOf[i]];
                if (list.empty()) touchedMeshes_.push_back(meshOf[i]);
                list.push_back(i);
            }
        }
        if (instanced && !blend) {
            // Meshes in first-seen order, objects in bucket order within each mesh.
            for (uint32_t mesh : touchedMeshes_) {
                auto& list = perMesh_[mesh];
                std::memcpy(base + cursor * 4, list.data(), list.size() * 4);
                out.draws.push_back({mesh, uint32_t(cursor), uint32_t(list.size())});
                cursor += list.size();
                list.clear();
            }
        }
    }
    written_ = cursor * (instanced ? sizeof(uint32_t) : sizeof(gpu::DrawCommand));
}

} // namespace breach
