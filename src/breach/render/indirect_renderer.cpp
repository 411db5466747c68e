// GPU-driven renderer: resource setup and the per-frame sequence upload -> cull -> multi-draw.
#include "breach/render/indirect_renderer.h"

#include "breach/gl/shader.h"
#include "breach/profile/cpu_timer.h"
#include "shared/constants.h"

namespace breach {

DrawPath IndirectRenderer::defaultPath(const gl::ContextInfo& info) {
    bool drawParams = info.has("GL_ARB_shader_draw_parameters") || info.major > 4 || (info.major == 4 && info.minor >= 6);
    if (!drawParams) return DrawPath::BaseInstance;
    // Plain MDI over every slot on both drivers measured: on NVIDIA the count draw cost ~0.33 ms of CPU from
    // 10 000 draws up while MDI stayed near 0.01 ms (../shared/GPU.md); on llvmpipe the count draw waits for the
    // compute result on the calling thread. bench/RESULTS.md has this project's own numbers.
    return DrawPath::Mdi;
}

std::string IndirectRenderer::pathName() const {
    switch (path_) {
    case DrawPath::Mdic: return "mdic";
    case DrawPath::BaseInstance: return "baseinstance";
    default: return "mdi";
    }
}

bool IndirectRenderer::init(const World& world, const RenderOptions& options, std::string& why) {
    const Scene& scene = world.scene();
    options_ = options;
    gl::ContextInfo info = gl::queryContextInfo();
    bool gl46 = info.major > 4 || (info.major == 4 && info.minor >= 6);
    bool hasCount = gl46 || info.has("GL_ARB_indirect_parameters");
    bool hasDrawParams = gl46 || info.has("GL_ARB_shader_draw_parameters");
    path_ = options.path == DrawPath::Auto ? defaultPath(info) : options.path;
    if (path_ == DrawPath::Mdic && !hasCount) {
        why = "--path mdic needs GL 4.6 or GL_ARB_indirect_parameters";
        return false;
    }
    if (path_ != DrawPath::BaseInstance && !hasDrawParams) {
        why = "--path " + pathName() + " needs GL_ARB_shader_draw_parameters (use --path baseinstance)";
        return false;
    }

    VertexLayout layout = VertexLayout::forScene(
        scene, options.vertexFormat == VertexFormatChoice::Float32 ? VertexFormat::Float32 : VertexFormat::Packed);
    std::vector<uint32_t> meshIds;
    if (!pool_.create(layout, 0, 0, why) || !pool_.uploadScene(scene, meshIds, why)) return false;
    poolGeneration_ = pool_.generation();

    TexturePath tp = options.textures == TextureChoice::Arrays     ? TexturePath::Arrays
                     : options.textures == TextureChoice::Bindless ? TexturePath::Bindless
                                                                   : TexturePath::Auto;
    if (!materials_.create(scene, tp, info.has("GL_ARB_bindless_texture"), why)) return false;

    std::vector<uint32_t> meshOf(scene.objects.size()), materialOf(scene.objects.size());
    for (size_t i = 0; i < scene.objects.size(); ++i) {
        meshOf[i] = meshIds[scene.objects[i].mesh];
        materialOf[i] = scene.objects[i].material;
    }
    if (!objects_.create(world, std::move(meshOf), std::move(materialOf), why)) return false;

    auto buckets = bucketObjects(scene);
    if (!culler_.create(buckets, path_ != DrawPath::Mdic, why)) return false;
    blendObjects_ = buckets[size_t(Bucket::Blend)];

    auto defines = layout.shaderDefines();
    for (auto& d : materials_.shaderDefines()) defines.push_back(d);
    defines.push_back({"OBJECT_FROM_ATTRIBUTE", path_ == DrawPath::BaseInstance ? "1" : "0"});
    program_ = gl::buildProgram({{GL_VERTEX_SHADER, "indirect.vert"}, {GL_FRAGMENT_SHADER, "indirect.frag"}},
                                defines, why);
    if (!program_) return false;
    frameUniforms_.create();

    vao_ = gl::createVertexArray();
    glVertexArrayElementBuffer(vao_.get(), pool_.indexBuffer());
    if (path_ == DrawPath::BaseInstance) {
        std::vector<uint32_t> ids(std::max<size_t>(1, scene.objects.size()));
        for (uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
        objectIds_ = gl::createBuffer();
        glNamedBufferStorage(objectIds_.get(), GLsizeiptr(ids.size() * 4), ids.data(), 0);
        glVertexArrayVertexBuffer(vao_.get(), 0, objectIds_.get(), 0, 4);
        glVertexArrayBindingDivisor(vao_.get(), 0, 1);
        glEnableVertexArrayAttrib(vao_.get(), 0);
        glVertexArrayAttribIFormat(vao_.get(), 0, 1, GL_UNSIGNED_INT, 0);
        glVertexArrayAttribBinding(vao_.get(), 0, 0);
    }
    if (objects_.skippedObjects() > 0) {
        // Reported by upload on the first frame; nothing to do here.
    }
    frame_ = 0;
    return true;
}

void IndirectRenderer::render(const World& world, const View& view, FrameCounters& counters, StageTimes& times) {
    const Scene& scene = world.scene();
    CpuTimer total, t;
    uint64_t calls0 = gl::callCount();

    // package: CPU ordering of blended objects (none in most scenes).
    if (!blendObjects_.empty()) {
        blendDistances_.resize(blendObjects_.size());
        for (size_t k = 0; k < blendObjects_.size(); ++k) {
            uint32_t i = blendObjects_[k];
            blendDistances_[k] = blendDistance(scene.meshes[scene.objects[i].mesh], world.transform(i), view);
        }
        sortBackToFront(blendObjects_, blendDistances_);
        culler_.reorderBucket(Bucket::Blend, blendObjects_);
    }
    times.package = t.ms();

    t.reset();
    if (!anchored_ || glm::length(view.eye - anchor_) > kRebaseDistance) {
        anchor_ = view.eye;
        anchored_ = true;
    }
    objects_.upload(world, anchor_);
    frameUniforms_.update(makeFrameData(scene, view, options_.debug, anchor_));
    times.upload = t.ms();

    t.reset();
    objects_.bind();
    pool_.bind();
    materials_.bind();
    culler_.dispatch(options_.cull != CullMode::None, frame_);
    times.cull = t.ms();

    t.reset();
    if (pool_.generation() != poolGeneration_) {
        glVertexArrayElementBuffer(vao_.get(), pool_.indexBuffer());
        poolGeneration_ = pool_.generation();
    }
    beginFrame(view);
    glUseProgram(program_.get());
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, culler_.commandBuffer());
    if (path_ == DrawPath::Mdic) glBindBuffer(GL_PARAMETER_BUFFER_ARB, culler_.drawCountBuffer());
    uint64_t draws = 0;
    const auto& buckets = culler_.buckets();
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CullBucket& b = buckets[k];
        bool blend = b.bucket == Bucket::Blend;
        bool twoSided = isDoubleSided(b.bucket) || blend; // blended: per-material sidedness is not per draw here
        if (twoSided) glDisable(GL_CULL_FACE);
        else glEnable(GL_CULL_FACE);
        if (blend) {
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }
        const void* offset = reinterpret_cast<const void*>(uintptr_t(b.firstSlot) * sizeof(gpu::DrawCommand));
        if (path_ == DrawPath::Mdic)
            glMultiDrawElementsIndirectCountARB(GL_TRIANGLES, GL_UNSIGNED_INT, offset, GLintptr(k * 4),
                                                GLsizei(b.objectCount), sizeof(gpu::DrawCommand));
        else
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, offset, GLsizei(b.objectCount),
                                        sizeof(gpu::DrawCommand));
        ++draws;
        if (blend) {
            glDisable(GL_BLEND);
            glDepthMask(GL_TRUE);
        }
    }
    glBindVertexArray(0);
    times.submit = t.ms();
    times.cpuTotal = total.ms();

    counters.objects = scene.objects.size();
    counters.drawCalls = draws;
    counters.glCalls = gl::callCount() - calls0;
    counters.visible = counters.triangles = 0; // GPU-made: arrive through collectLateCounters
    ++frame_;
}

std::vector<Renderer::LateCounters> IndirectRenderer::collectLateCounters(bool wait) {
    std::vector<LateCounters> out;
    for (const CullCounters& c : culler_.collect(wait))
        out.push_back({c.frame, c.stats.visible, c.stats.triangles, c.stats.overflow});
    return out;
}

IndirectRenderer::CommandDump IndirectRenderer::dumpCommands() const {
    CommandDump d;
    glFinish();
    const auto& buckets = culler_.buckets();
    std::vector<uint32_t> counts(gpu::kMaxBuckets, 0);
    if (path_ == DrawPath::Mdic)
        glGetNamedBufferSubData(culler_.drawCountBuffer(), 0, GLsizeiptr(counts.size() * 4), counts.data());
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CullBucket& b = buckets[k];
        std::vector<gpu::DrawCommand> cmds(b.objectCount);
        glGetNamedBufferSubData(culler_.commandBuffer(), GLintptr(b.firstSlot * sizeof(gpu::DrawCommand)),
                                GLsizeiptr(cmds.size() * sizeof(gpu::DrawCommand)), cmds.data());
        uint32_t n = 0;
        if (path_ == DrawPath::Mdic) {
            n = counts[k];
            cmds.resize(std::min<size_t>(n, cmds.size()));
        } else {
            for (auto& c : cmds) n += c.instanceCount ? 1u : 0u;
        }
        d.bucketDraws.push_back(n);
        d.commands.insert(d.commands.end(), cmds.begin(), cmds.end());
    }
    return d;
}

} // namespace breach
