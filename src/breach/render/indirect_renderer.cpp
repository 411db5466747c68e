// GPU-driven renderer: resource setup and the per-frame sequence upload -> cull -> multi-draw.
#include "breach/render/indirect_renderer.h"

#include "breach/gl/shader.h"
#include "breach/profile/cpu_timer.h"
#include "breach/profile/gpu_timer.h"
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
    if (source_ == CommandSource::CpuInstanced) path_ = DrawPath::Mdi; // plain instanced draws; no count, no draw id
    if (source_ == CommandSource::CpuMdi && path_ == DrawPath::Mdic) path_ = DrawPath::Mdi; // the CPU knows the count
    if (path_ == DrawPath::Mdic && !hasCount) {
        why = "--path mdic needs GL 4.6 or GL_ARB_indirect_parameters";
        return false;
    }
    if (source_ != CommandSource::CpuInstanced && path_ != DrawPath::BaseInstance && !hasDrawParams) {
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

    bucketLists_ = bucketObjects(scene);
    if (!culler_.create(bucketLists_, path_ != DrawPath::Mdic, why)) return false;
    if (source_ != CommandSource::Gpu) {
        std::vector<uint32_t> meshOfObject(scene.objects.size());
        for (size_t i = 0; i < scene.objects.size(); ++i) meshOfObject[i] = meshIds[scene.objects[i].mesh];
        cpu_.create(source_ == CommandSource::CpuInstanced, culler_.buckets(), std::move(meshOfObject),
                    pool_.tableSize());
    }

    auto defines = layout.shaderDefines();
    for (auto& d : materials_.shaderDefines()) defines.push_back(d);
    defines.push_back({"OBJECT_FROM_ATTRIBUTE", path_ == DrawPath::BaseInstance ? "1" : "0"});
    defines.push_back({"OBJECT_FROM_LIST", source_ == CommandSource::CpuInstanced ? "1" : "0"});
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
    auto& blend = bucketLists_[size_t(Bucket::Blend)];
    if (!blend.empty()) {
        blendDistances_.resize(blend.size());
        for (size_t k = 0; k < blend.size(); ++k) {
            uint32_t i = blend[k];
            blendDistances_[k] = blendDistance(scene.meshes[scene.objects[i].mesh], world.transform(i), view);
        }
        sortBackToFront(blend, blendDistances_);
        if (source_ == CommandSource::Gpu) culler_.reorderBucket(Bucket::Blend, blend);
    }
    times.package = t.ms();

    t.reset();
    if (!anchored_ || glm::length(view.eye - anchor_) > kRebaseDistance) {
        anchor_ = view.eye;
        anchored_ = true;
    }
    GpuScope uploadScope(gpuTimer_, "upload");
    objects_.upload(world, anchor_);
    frameUniforms_.update(makeFrameData(scene, view, options_.debug, anchor_));
    uploadScope.end();
    times.upload = t.ms();

    t.reset();
    objects_.bind();
    pool_.bind();
    materials_.bind();
    if (source_ == CommandSource::Gpu) {
        GpuScope cullScope(gpuTimer_, "cull");
        culler_.dispatch(options_.cull != CullMode::None, frame_);
    } else {
        cpu_.build(world, view, pool_, bucketLists_, options_.cull != CullMode::None, cpuVisible_, cpuTriangles_);
    }
    times.cull = t.ms();

    t.reset();
    if (pool_.generation() != poolGeneration_) {
        glVertexArrayElementBuffer(vao_.get(), pool_.indexBuffer());
        poolGeneration_ = pool_.generation();
    }
    GpuScope drawScope(gpuTimer_, "draw");
    beginFrame(view);
    glUseProgram(program_.get());
    glBindVertexArray(vao_.get());
    uint64_t draws0 = draws_;
    if (source_ == CommandSource::Gpu) submitGpu();
    else submitCpu();
    glBindVertexArray(0);
    drawScope.end();
    times.submit = t.ms();
    times.cpuTotal = total.ms();

    counters.objects = scene.objects.size();
    counters.drawCalls = draws_ - draws0;
    counters.glCalls = gl::callCount() - calls0;
    // GPU-made counters arrive through collectLateCounters; the CPU variants know theirs now.
    counters.visible = source_ == CommandSource::Gpu ? 0 : cpuVisible_;
    counters.triangles = source_ == CommandSource::Gpu ? 0 : cpuTriangles_;
    ++frame_;
}

void IndirectRenderer::beginBucket(Bucket b) const {
    bool blend = b == Bucket::Blend;
    if (isDoubleSided(b) || blend) glDisable(GL_CULL_FACE); // blended: sidedness handled in indirect.frag
    else glEnable(GL_CULL_FACE);
    if (blend) {
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);
    }
}

void IndirectRenderer::endBucket(Bucket b) const {
    if (b == Bucket::Blend) {
        glDisable(GL_BLEND);
        glDepthMask(GL_TRUE);
    }
}

void IndirectRenderer::submitGpu() {
    glBindBuffer(GL_DRAW_INDIRECT_BUFFER, culler_.commandBuffer());
    if (path_ == DrawPath::Mdic) glBindBuffer(GL_PARAMETER_BUFFER_ARB, culler_.drawCountBuffer());
    const auto& buckets = culler_.buckets();
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CullBucket& b = buckets[k];
        beginBucket(b.bucket);
        const void* offset = reinterpret_cast<const void*>(uintptr_t(b.firstSlot) * sizeof(gpu::DrawCommand));
        if (path_ == DrawPath::Mdic)
            glMultiDrawElementsIndirectCountARB(GL_TRIANGLES, GL_UNSIGNED_INT, offset, GLintptr(k * 4),
                                                GLsizei(b.objectCount), sizeof(gpu::DrawCommand));
        else
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, offset, GLsizei(b.objectCount),
                                        sizeof(gpu::DrawCommand));
        ++draws_;
        endBucket(b.bucket);
    }
}

void IndirectRenderer::submitCpu() {
    const auto& buckets = culler_.buckets();
    if (source_ == CommandSource::CpuMdi) glBindBuffer(GL_DRAW_INDIRECT_BUFFER, cpu_.buffer());
    else
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, gpu::kInstanceListBinding, cpu_.buffer(),
                          GLintptr(cpu_.sliceOffset()), GLsizeiptr(cpu_.sliceBytes()));
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CpuCommands::BucketDraws& d = cpu_.bucket(k);
        if (source_ == CommandSource::CpuMdi ? d.commandCount == 0 : d.draws.empty()) continue;
        beginBucket(buckets[k].bucket);
        if (source_ == CommandSource::CpuMdi) {
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                                        reinterpret_cast<const void*>(uintptr_t(d.commandOffset)),
                                        GLsizei(d.commandCount), sizeof(gpu::DrawCommand));
            ++draws_;
        } else {
            for (const CpuCommands::Draw& dr : d.draws) {
                const gpu::MeshRecord& m = pool_.record(dr.mesh);
                glUniform1ui(1, dr.listOffset);
                glDrawElementsInstancedBaseVertex(GL_TRIANGLES, GLsizei(m.range.y), GL_UNSIGNED_INT,
                                                  reinterpret_cast<const void*>(uintptr_t(m.range.x) * 4),
                                                  GLsizei(dr.instances), GLint(m.range.z));
                ++draws_;
            }
        }
        endBucket(buckets[k].bucket);
    }
    cpu_.finish();
}

std::vector<Renderer::LateCounters> IndirectRenderer::collectLateCounters(bool wait) {
    std::vector<LateCounters> out;
    if (source_ != CommandSource::Gpu) return out; // counted on the CPU, reported with the frame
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
