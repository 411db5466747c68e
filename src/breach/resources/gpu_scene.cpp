// GPU scene: upload at creation, object records once per frame.
#include "breach/resources/gpu_scene.h"

#include "breach/resources/light_table.h"
#include "shared/constants.h"

namespace breach {

namespace {
uint32_t padToGroup(uint32_t n) { return (n + gpu::kCullGroupSize - 1) / gpu::kCullGroupSize * gpu::kCullGroupSize; }
} // namespace

gpu::FrameData makeFrameData(const Scene& scene) {
    gpu::FrameData f{};
    glm::vec3 dir = glm::normalize(glm::vec3(-0.35f, -0.8f, -0.5f));
    // The default sun: 2.6 pi lux, so that a white Lambert surface facing it reflects radiance 2.6 (the brightness
    // of the Lambert-only shading before metallic-roughness). A scene's own directional light is taken as it says.
    glm::vec3 radiance(2.6f * 3.14159265f);
    for (const Light& l : scene.lights)
        if (l.type == LightType::Directional) {
            dir = glm::normalize(l.direction);
            radiance = l.color * l.intensity;
            break;
        }
    f.sunDirection = glm::vec4(dir, 0.0f);
    f.sunRadiance = glm::vec4(radiance, 0.0f);
    // Ambient: a sky term that follows the sun (the default sun gives the ambient radiance (0.30, 0.31, 0.35) the
    // shading always had), so a scene lit at dusk by its own lamps is not flattened by a fixed ambient.
    const float sky = (radiance.r + radiance.g + radiance.b) / 3.0f / (2.6f * 3.14159265f);
    f.ambient = glm::vec4(glm::vec3(0.30f, 0.31f, 0.35f) * sky, 0.0f);
    f.params = glm::uvec4(uint32_t(scene.objects.size()), uint32_t(makeLightRecords(scene, glm::dvec3(0.0)).size()), 0u, 0u);
    return f;
}

bool GpuScene::create(const World& world, const GpuSceneOptions& options, std::string& why) {
    const Scene& scene = world.scene();
    VertexLayout layout = VertexLayout::forScene(scene, options.vertexFormat);
    if (!pool_.create(layout, 0, 0, why) || !pool_.uploadScene(scene, meshOf_, why)) return false;
    if (!materials_.create(scene, options.textures, options.bindlessAvailable, why)) return false;

    std::vector<uint32_t> meshOf(scene.objects.size());
    std::vector<gpu::ObjectInfo> infos(scene.objects.size());
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        meshOf[i] = meshOf_[o.mesh];
        const gpu::MeshRecord& r = pool_.record(meshOf[i]);
        const uint32_t flags = scene.meshes[o.mesh].unlit() ? gpu::kObjectUnlit : 0u;
        // ObjectInfo.uvFormat: TEXCOORD_0's and TEXCOORD_1's formats.
        infos[i] = {meshOf[i], o.material, flags, r.uv.x | r.streams.z << 8};
    }
    meshOf_ = meshOf;
    if (!objects_.create(world, std::move(infos), options.pool, why)) return false;

    frameUniforms_.create();
    frameUniforms_.write(makeFrameData(scene)); // lights are part of the scene: written once
    lights_.create(scene);

    // Cull layout: only buckets the scene has get slots, passes and draws.
    bucketLists_ = breach::bucketObjects(scene);
    buckets_.clear();
    std::vector<uint32_t> list;
    std::vector<gpu::BucketRecord> table;
    for (size_t b = 0; b < kBucketCount; ++b) {
        const auto& objs = bucketLists_[b];
        if (objs.empty()) continue;
        CullBucket cb;
        cb.bucket = Bucket(b);
        cb.firstSlot = uint32_t(list.size());
        cb.objectCount = uint32_t(objs.size());
        cb.slotCount = padToGroup(cb.objectCount);
        list.insert(list.end(), objs.begin(), objs.end());
        list.resize(cb.firstSlot + cb.slotCount, gpu::kNoObject);
        buckets_.push_back(cb);
        table.push_back({cb.firstSlot / gpu::kCullGroupSize, cb.slotCount / gpu::kCullGroupSize, cb.objectCount,
                         cb.firstSlot});
    }
    slotCount_ = uint32_t(list.size());
    cullList_ = gl::createBuffer();
    glNamedBufferStorage(cullList_.get(), GLsizeiptr(std::max<size_t>(list.size() * 4, 16)),
                         list.empty() ? nullptr : list.data(), 0);
    bucketTable_ = gl::createBuffer();
    glNamedBufferStorage(bucketTable_.get(), GLsizeiptr(std::max<size_t>(table.size(), 1) * sizeof(gpu::BucketRecord)),
                         table.empty() ? nullptr : table.data(), 0);
    frame_ = 0;
    return true;
}

void GpuScene::update(const World& world, uint64_t frame, const glm::dvec3& anchor) {
    frame_ = frame;
    anchor_ = anchor;
    objects_.upload(world, anchor);
    lights_.update(anchor);
}

void GpuScene::bindForCull() const {
    objects_.bind();
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kMeshBinding, pool_.meshTable());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kMeshLodBinding, pool_.lodTable()); // LOD selection
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kBucketBinding, bucketTable_.get());
}

void GpuScene::bindForDraw() const {
    objects_.bind();
    // Vertex pool, UV streams and the mesh table: the vertex shader finds a mesh's UV stream through its record.
    pool_.bind();
    materials_.bind();
    frameUniforms_.bind(gpu::kFrameBinding);
    if (lights_.count()) lights_.bind();
}

const CullBucket* GpuScene::findBucket(Bucket b) const {
    for (const CullBucket& cb : buckets_)
        if (cb.bucket == b) return &cb;
    return nullptr;
}

} // namespace breach
