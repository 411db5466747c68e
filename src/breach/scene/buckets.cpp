// Pipeline buckets.
#include "breach/scene/buckets.h"

namespace breach {

Bucket bucketOf(const Mesh& mesh, const Material& m) {
    if (mesh.topology == Topology::Lines) return Bucket::Lines;
    if (mesh.topology == Topology::Points) return Bucket::Points;
    return triangleBucketOf(m);
}

Bucket triangleBucketOf(const Material& m) {
    switch (m.alphaMode) {
    case AlphaMode::Blend: return Bucket::Blend;
    case AlphaMode::Mask: return m.doubleSided ? Bucket::MaskDoubleSided : Bucket::Mask;
    default: return m.doubleSided ? Bucket::OpaqueDoubleSided : Bucket::Opaque;
    }
}

std::array<std::vector<uint32_t>, kBucketCount> bucketObjects(const Scene& scene) {
    std::array<std::vector<uint32_t>, kBucketCount> out;
    for (uint32_t i = 0; i < scene.objects.size(); ++i)
        out[size_t(bucketOf(scene.meshes[scene.objects[i].mesh], scene.materials[scene.objects[i].material]))].push_back(i);
    return out;
}

} // namespace breach
