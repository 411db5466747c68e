// Everything one World keeps on the GPU for the GPU-driven renderer: the mesh pool, the material table and its
// textures, the object records, the frame UBO (lighting) and the cull layout (which cull slot holds which
// object, grouped by pipeline bucket). The caller updates it once per frame, before any view is culled or
// drawn; views (render/view_gpu.h) only read it, so any number of views share one upload.
#pragma once

#include "breach/resources/light_table.h"
#include "breach/resources/material_table.h"
#include "breach/resources/mesh_pool.h"
#include "breach/resources/object_buffer.h"
#include "breach/resources/uniform_buffer.h"
#include "breach/scene/buckets.h"
#include "breach/scene/world.h"
#include "breach/vertex/vertex_format.h"
#include "shared/constants.h"
#include "shared/frame.h"

#include <array>
#include <string>
#include <vector>

namespace breach {

// One pipeline bucket's run of cull slots: a whole number of workgroups, so none straddles two buckets.
struct CullBucket {
    Bucket bucket;
    uint32_t firstSlot = 0;   // multiple of kCullGroupSize; also the bucket's first command
    uint32_t slotCount = 0;   // padded
    uint32_t objectCount = 0; // real objects (the draw's maxdrawcount)
};

struct GpuSceneOptions {
    VertexFormat vertexFormat = VertexFormat::Float32; // RenderOptions' default (render/renderer_types.h)
    TexturePath textures = TexturePath::Auto;
    bool bindlessAvailable = false;
    platform::TaskPool* pool = nullptr; // the renderer's frame pool (ObjectBuffer::create)
};

// The lighting of a scene: its first directional light, else a default sun.
gpu::FrameData makeFrameData(const Scene& scene);

class GpuScene {
public:
    // Uploads meshes, materials and textures, sizes the object buffer and builds the cull layout. false + why.
    bool create(const World& world, const GpuSceneOptions& options, std::string& why);

    // Once per frame: the object records that changed since the last update (all of them when the anchor moved,
    // the object-translation origin the caller chose for this frame from its main view).
    void update(const World& world, uint64_t frame, const glm::dvec3& anchor);

    // Binds what the cull passes read (objects, mesh table, LOD table, bucket table) or what the draw pass reads (objects,
    // vertex pool, UV streams, mesh table, materials + textures, frame UBO).
    void bindForCull() const;
    void bindForDraw() const;

    uint64_t frame() const { return frame_; }
    const glm::dvec3& anchor() const { return anchor_; }
    const MeshPool& pool() const { return pool_; }
    const MaterialTable& materials() const { return materials_; }
    const ObjectBuffer& objects() const { return objects_; }
    const LightTable& lights() const { return lights_; }
    // Pool mesh id of every scene object.
    const std::vector<uint32_t>& meshOfObject() const { return meshOf_; }

    // Cull layout.
    const std::vector<CullBucket>& buckets() const { return buckets_; }
    const std::array<std::vector<uint32_t>, kBucketCount>& bucketObjects() const { return bucketLists_; }
    uint32_t slotCount() const { return slotCount_; }
    uint32_t groupCount() const { return slotCount_ / gpu::kCullGroupSize; }
    GLuint cullList() const { return cullList_.get(); } // object per slot (kNoObject pads)
    const CullBucket* findBucket(Bucket b) const;

private:
    MeshPool pool_;
    MaterialTable materials_;
    ObjectBuffer objects_;
    LightTable lights_;
    UniformBuffer<gpu::FrameData> frameUniforms_;
    std::vector<uint32_t> meshOf_;
    std::vector<CullBucket> buckets_;
    std::array<std::vector<uint32_t>, kBucketCount> bucketLists_;
    uint32_t slotCount_ = 0;
    gl::Buffer cullList_, bucketTable_;
    uint64_t frame_ = 0;
    glm::dvec3 anchor_{0.0};
};

} // namespace breach
