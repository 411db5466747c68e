// GPU-driven renderer: resource setup, the scene update, each view's cull and its late counters. The passes of
// a view's draw are in render/indirect_passes.cpp.
#include "breach/render/indirect_renderer.h"

#include "breach/gl/diagnostics.h"
#include "breach/gl/shader.h"
#include "breach/platform/memory.h"
#include "breach/profile/cpu_timer.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/capabilities.h"
#include "breach/render/draw_order.h"
#include "breach/render/indirect_view.h"
#include "breach/render/light_grid.h"
#include "shared/constants.h"

#include <algorithm>
#include <stdexcept>

namespace breach {

VertexFetch IndirectRenderer::defaultFetch(const gl::ContextInfo& info) {
    // A software rasteriser draws vertex arrays faster than pulled vertices (its vertex shader reads storage
    // buffers lane by lane); a hardware GPU pulls faster. Measured: bench/RESULTS.md, section
    // "2026-12-15 17:25 UTC, this machine ...: dynamic upload, GPU-idle rows, vertex fetch (issue #13)".
    return info.software() ? VertexFetch::Attributes : VertexFetch::Pull;
}

DrawPath IndirectRenderer::defaultPath(const gl::ContextInfo& info, SourceKind kind) {
    return makeCommandSource(kind, false)->defaultPath(info);
}

Renderer::PoolUploads IndirectRenderer::poolUploads() const {
    const MeshPool::PoolStats s = scene_.pool().stats();
    return {s.meshesStored, s.meshesConverted};
}

std::string IndirectRenderer::vertexFetchName() const { return breach::vertexFetchName(fetch_); }

std::string IndirectRenderer::pathName() const {
    return source_->pathName(path_ == DrawPath::Auto ? DrawPath::Mdi : path_);
}

bool IndirectRenderer::init(const World& world, const RenderOptions& options, std::string& why) {
    options_ = options;
    const gl::ContextInfo info = gl::queryContextInfo();
    // llvmpipe frees and reallocates vertex buffers per draw; with the heap trimmed at each free, the pulling draws
    // spent much of their frame faulting pages back in (platform/memory.h): freed heap is kept instead.
    if (info.software()) platform::keepFreedHeapMemory(size_t(256) << 20);
    if (!initSource(world, options, info, why)) return false;
    lightsTiled_ = scene_.lights().count() > 0; // Forward+ only where the scene has point/spot lights
    if (!shadows_.create(world, options, info, framePool_.get(), why)) return false;
    if (!buildPrograms(why)) return false;
    if (lightsTiled_) {
        LightGrid probe; // each view builds its own; a shader that does not build is an init error, not a frame's
        if (!probe.create(why)) return false;
    }
    buildVertexArray(world);
    return true;
}

bool IndirectRenderer::initSource(const World& world, const RenderOptions& options, const gl::ContextInfo& info,
                                  std::string& why) {
    // What the renderer name takes is decided in one place (render/capabilities.h), for every program and here.
    const std::string name = source_->name();
    why = validate(name, options);
    if (why.empty()) why = validateScene(name, options, sceneCastsShadows(world.scene()));
    path_ = source_->resolvePath(options.path, info);
    if (why.empty()) why = validateOnDriver(name, path_, driverFacts(info));
    if (!why.empty()) return false;
    const bool float32 = options.vertexFormat == VertexFormatChoice::Float32;
    const bool attributesOk = findRenderer(name)->fetches & optionBit(VertexFetch::Attributes);
    fetch_ = options.vertexFetch != VertexFetch::Auto ? options.vertexFetch
             : float32 && attributesOk               ? defaultFetch(info)
                                                     : VertexFetch::Pull;
    occlusion_ = options.cull == CullMode::Occlusion;
    GpuSceneOptions so;
    so.vertexFormat = options.vertexFormat == VertexFormatChoice::Float32 ? VertexFormat::Float32 : VertexFormat::Packed;
    so.textures = options.textures == TextureChoice::Arrays     ? TexturePath::Arrays
                  : options.textures == TextureChoice::Bindless ? TexturePath::Bindless
                                                                : TexturePath::Auto;
    so.bindlessAvailable = info.has("GL_ARB_bindless_texture");
    framePool_ = platform::TaskPool::forObjects(world.objectCount(), options.uploadThreads, lingerNs(options));
    so.pool = framePool_.get();
    if (!scene_.create(world, so, why)) return false;
    poolGeneration_ = scene_.pool().generation();
    if (!source_->create(scene_, path_, occlusion_, why)) return false;
    gpuCull_ = dynamic_cast<const GpuCullSource*>(source_.get());
    if (occlusion_) {
        ViewOcclusion probe; // each view builds its own; a shader that does not build is an init error
        if (!probe.create(why)) return false;
    }
    return true;
}

bool IndirectRenderer::buildPrograms(std::string& why) {
    auto defines = scene_.pool().layout().shaderDefines();
    for (auto& d : scene_.materials().shaderDefines()) defines.push_back(d);
    defines.push_back({"OBJECT_FROM_ATTRIBUTE", path_ == DrawPath::BaseInstance ? "1" : "0"});
    source_->addDefines(defines);
    defines.push_back({"VERTEX_FROM_ATTRIBUTES", fetch_ == VertexFetch::Attributes ? "1" : "0"});
    defines.push_back({"SCENE_LIGHTS", lightsTiled_ ? "1" : "0"});
    defines.push_back({"LIGHTS_TILED", lightsTiled_ ? "1" : "0"});
    // Shadows only where a light casts them (and --shadows is not off): no atlas, no shadow pass, no lookups else.
    defines.push_back({"SCENE_SHADOWS", shadows_.enabled() ? "1" : "0"});
    program_ = gl::buildProgram({{GL_VERTEX_SHADER, "indirect.vert"}, {GL_FRAGMENT_SHADER, "indirect.frag"}},
                                defines, why);
    if (!program_) return false;
    if (lightsTiled_ || shadows_.enabled()) {
        depthProgram_ = gl::buildProgram(
            {{GL_VERTEX_SHADER, "indirect.vert"}, {GL_FRAGMENT_SHADER, "indirect_depth.frag"}}, defines, why);
        if (!depthProgram_) return false;
    }
    source_->programsBuilt({program_.get(), depthProgram_.get()});
    return true;
}

namespace {
// Vertex buffer binding points of the renderer's VAO.
constexpr GLuint kPoolBinding = 0;        // attribute fetch: the pool's vertices
constexpr GLuint kUvAttributeBinding = 1; // attribute fetch: a UV per pool vertex
constexpr GLuint kTransformBinding = 2;   // attribute fetch: ObjectTransform per instance
constexpr GLuint kInfoBinding = 4;        // attribute fetch: ObjectInfo per instance
constexpr GLuint kObjectIdBinding = 3;    // baseinstance rung: the object id per instance
constexpr GLuint kUv1AttributeBinding = 5;   // attribute fetch: a TEXCOORD_1 per pool vertex
constexpr GLuint kColorAttributeBinding = 6; // attribute fetch: a COLOR_0 per pool vertex
} // namespace

void IndirectRenderer::buildVertexArray(const World& world) {
    vao_ = gl::createVertexArray();
    glVertexArrayElementBuffer(vao_.get(), scene_.pool().indexBuffer());
    if (path_ == DrawPath::BaseInstance) {
        std::vector<uint32_t> ids(std::max<size_t>(1, world.scene().objects.size()));
        for (uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
        objectIds_ = gl::createBuffer();
        glNamedBufferStorage(objectIds_.get(), GLsizeiptr(ids.size() * 4), ids.data(), 0);
        const GLuint a = GLuint(gpu::kAttribObject);
        glVertexArrayVertexBuffer(vao_.get(), kObjectIdBinding, objectIds_.get(), 0, 4);
        glVertexArrayBindingDivisor(vao_.get(), kObjectIdBinding, 1);
        glEnableVertexArrayAttrib(vao_.get(), a);
        glVertexArrayAttribIFormat(vao_.get(), a, 1, GL_UNSIGNED_INT, 0);
        glVertexArrayAttribBinding(vao_.get(), a, kObjectIdBinding);
    }
    if (fetch_ == VertexFetch::Attributes) {
        attachPoolAttributes(world.scene());
        attachObjectAttributes();
    }
}

// The object's transform rows and info, one element per instance: fetched at the command's baseInstance.
void IndirectRenderer::attachObjectAttributes() {
    // The object's transform rows and info, one element per instance: fetched at the command's baseInstance.
    const ObjectBuffer& objects = scene_.objects();
    glVertexArrayVertexBuffer(vao_.get(), kTransformBinding, objects.buffer(), 0, GLsizei(sizeof(gpu::ObjectTransform)));
    glVertexArrayBindingDivisor(vao_.get(), kTransformBinding, 1);
    for (GLuint row = 0; row < 3; ++row) {
        const GLuint a = GLuint(gpu::kAttribObjectRow0) + row;
        glEnableVertexArrayAttrib(vao_.get(), a);
        glVertexArrayAttribFormat(vao_.get(), a, 4, GL_FLOAT, GL_FALSE, row * 16);
        glVertexArrayAttribBinding(vao_.get(), a, kTransformBinding);
    }
    glVertexArrayVertexBuffer(vao_.get(), kInfoBinding, objects.infoBuffer(), 0, GLsizei(sizeof(gpu::ObjectInfo)));
    glVertexArrayBindingDivisor(vao_.get(), kInfoBinding, 1);
    const GLuint info = GLuint(gpu::kAttribObjectInfo);
    glEnableVertexArrayAttrib(vao_.get(), info);
    glVertexArrayAttribIFormat(vao_.get(), info, 4, GL_UNSIGNED_INT, 0);
    glVertexArrayAttribBinding(vao_.get(), info, kInfoBinding);
}

void IndirectRenderer::attachPoolAttributes(const Scene& scene) {
    const MeshPool& pool = scene_.pool();
    const VertexLayout& layout = pool.layout();
    glVertexArrayVertexBuffer(vao_.get(), kPoolBinding, pool.vertexBuffer(), 0, GLsizei(layout.strideWords * 4));
    for (GLuint a : {GLuint(gpu::kAttribPosition), GLuint(gpu::kAttribNormal)}) {
        glEnableVertexArrayAttrib(vao_.get(), a);
        glVertexArrayAttribFormat(vao_.get(), a, 3, GL_FLOAT, GL_FALSE, a == GLuint(gpu::kAttribPosition) ? 0 : 12);
        glVertexArrayAttribBinding(vao_.get(), a, kPoolBinding);
    }
    if (layout.hasUv) attachUvAttribute(attributeUvs_, gpu::kAttribUv, kUvAttributeBinding, false);
    if (layout.hasUv1) attachUvAttribute(attributeUvs1_, gpu::kAttribUv1, kUv1AttributeBinding, true);
    if (layout.hasColor) attachColorAttribute(scene);
}

// The float32 pool's UV streams are float2 per vertex, each mesh's at its own offset: copied on the GPU to the
// vertex index they belong to, so one attribute array serves every draw (baseVertex indexes it like the pool).
void IndirectRenderer::attachUvAttribute(gl::Buffer& buffer, int location, GLuint binding, bool set1) {
    const MeshPool& pool = scene_.pool();
    const GLsizeiptr bytes = GLsizeiptr(std::max<uint64_t>(1, pool.vertexCapacity()) * 8);
    buffer = gl::createBuffer();
    glNamedBufferStorage(buffer.get(), bytes, nullptr, 0);
    const float zero[2] = {0.0f, 0.0f};
    glClearNamedBufferData(buffer.get(), GL_RG32F, GL_RG, GL_FLOAT, zero);
    for (uint32_t id = 0; id < pool.tableSize(); ++id) {
        const uint64_t n = pool.vertexCount(id);
        const gpu::MeshRecord& r = pool.record(id);
        const uint32_t format = set1 ? r.streams.z : r.uv.x, first = set1 ? r.streams.w : r.uv.y;
        if (n == 0 || format != gpu::kUvFloat2) continue;
        glCopyNamedBufferSubData(pool.uvBuffer(), buffer.get(), GLintptr(uint64_t(first) * 4),
                                 GLintptr(uint64_t(r.range.z) * 8), GLsizeiptr(n * 8));
    }
    const GLuint a = GLuint(location);
    glVertexArrayVertexBuffer(vao_.get(), binding, buffer.get(), 0, 8);
    glEnableVertexArrayAttrib(vao_.get(), a);
    glVertexArrayAttribFormat(vao_.get(), a, 2, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao_.get(), a, binding);
}

// COLOR_0 as a float4 per pool vertex, 1 where a mesh has none: the float32 pool's Float4 streams are copied as the
// UVs are; its Unorm8 streams are the exact codes of the mesh's floats (vertex/color_stream.h), so the attribute
// holds those floats, uploaded from the Scene, as pulling decodes them.
void IndirectRenderer::attachColorAttribute(const Scene& scene) {
    const MeshPool& pool = scene_.pool();
    const GLsizeiptr bytes = GLsizeiptr(std::max<uint64_t>(1, pool.vertexCapacity()) * 16);
    attributeColors_ = gl::createBuffer();
    glNamedBufferStorage(attributeColors_.get(), bytes, nullptr, GL_DYNAMIC_STORAGE_BIT);
    const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glClearNamedBufferData(attributeColors_.get(), GL_RGBA32F, GL_RGBA, GL_FLOAT, one);
    const std::vector<uint32_t>& poolMesh = scene_.meshOfObject();
    std::vector<bool> done(pool.tableSize(), false);
    for (size_t i = 0; i < scene.objects.size() && i < poolMesh.size(); ++i) {
        const uint32_t id = poolMesh[i];
        const Mesh& mesh = scene.meshes[scene.objects[i].mesh];
        if (id >= done.size() || done[id] || pool.colorFormat(id) == ColorFormat::None) continue;
        done[id] = true;
        glNamedBufferSubData(attributeColors_.get(), GLintptr(uint64_t(pool.record(id).range.z) * 16),
                             GLsizeiptr(mesh.colors.size() * 16), mesh.colors.data());
    }
    const GLuint a = GLuint(gpu::kAttribColor);
    glVertexArrayVertexBuffer(vao_.get(), kColorAttributeBinding, attributeColors_.get(), 0, 16);
    glEnableVertexArrayAttrib(vao_.get(), a);
    glVertexArrayAttribFormat(vao_.get(), a, 4, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao_.get(), a, kColorAttributeBinding);
}

IndirectRenderer::PerView& IndirectRenderer::perView(ViewGpu& view) {
    PerView& pv = view.state<PerView>(this);
    if (!pv.ordered) {
        pv.order = scene_.bucketObjects();
        pv.ordered = true;
    }
    if (!pv.commands) pv.commands = source_->makeView();
    return pv;
}

void IndirectRenderer::updateScene(const World& world, const FrameContext& frame, FrameStats& stats) {
    frame_ = frame;
    CpuTimer t;
    GpuScope scope(frame.timer, "upload");
    scene_.update(world, frame.frame, frame.anchor);
    shadows_.update(world);
    scope.end();
    stats.passes.push_back("upload");
    stats.times.upload += t.ms();
    stats.counters.objects = world.objectCount();
}

CullRequest IndirectRenderer::cullRequest(const World& world, ViewGpu& view, PerView& pv) const {
    return CullRequest{world, view, pv.order, options_.cull != CullMode::None, options_.lodErrorPx, frame_.frame,
                       frame_.timer};
}

void IndirectRenderer::cull(const World& world, ViewGpu& view, FrameStats& stats) {
    const Scene& scene = world.scene();
    PerView& pv = perView(view);
    CpuTimer t;
    // package: this view's back-to-front order of blended objects (none in most scenes).
    auto& blend = pv.order[size_t(Bucket::Blend)];
    const bool hasBlend = !blend.empty();
    if (hasBlend) {
        pv.blendDistances.resize(blend.size());
        for (size_t k = 0; k < blend.size(); ++k) {
            uint32_t i = blend[k];
            pv.blendDistances[k] = blendDistance(scene.meshes[scene.objects[i].mesh], world.transform(i), view.view());
        }
        sortBackToFront(blend, pv.blendDistances);
    }
    const CullRequest r = cullRequest(world, view, pv);
    source_->prepareView(*pv.commands, scene_, r, hasBlend);
    if (occlusion_) prepareOcclusion(pv, r, hasBlend);
    stats.times.package += t.ms();

    t.reset();
    view.updateUniforms(frame_.frame, frame_.anchor);
    if (occlusion_) occlusionEarly(pv, r, stats); // its late phase is a pass of the draw
    else source_->cullView(*pv.commands, scene_, r, stats);
    stats.times.cull += t.ms();
}

void IndirectRenderer::prepareOcclusion(PerView& pv, const CullRequest& r, bool hasBlend) {
    if (!pv.occlusion) {
        pv.occlusion = std::make_unique<ViewOcclusion>();
        std::string why;
        if (!pv.occlusion->create(why)) throw std::runtime_error("occlusion: " + why); // built at init
    }
    GpuCullSource::prepareOutputs(pv.occlusion->lateOutputs(), scene_, r, hasBlend);
}

void IndirectRenderer::occlusionEarly(PerView& pv, const CullRequest& r, FrameStats& stats) {
    GpuScope scope(frame_.timer, r.view.scope(Pass::Cull).c_str());
    scene_.bindForCull();
    r.view.bindUniforms();
    pv.occlusion->beginFrame(uint32_t(r.world.scene().objects.size()));
    const OcclusionPhase early = pv.occlusion->early(blendFirstSlot());
    gpuCull_->culler().dispatch(scene_, GpuCullSource::outputs(*pv.commands), true, options_.lodErrorPx,
                                frame_.frame, &early);
    pv.culledFrame = frame_.frame;
    pv.lateReady = false;
    stats.passes.push_back(r.view.scope(Pass::Cull));
}

uint32_t IndirectRenderer::blendFirstSlot() const {
    const CullBucket* b = scene_.findBucket(Bucket::Blend);
    return b ? b->firstSlot : scene_.slotCount();
}

std::vector<LateCounters> IndirectRenderer::collectLateCounters(ViewGpu& view, bool wait) {
    std::vector<LateCounters> out;
    PerView& pv = perView(view);
    // CPU sources count their culling on the CPU and report it with the frame (their collect has nothing).
    // With occlusion the late phase reads back the frame's counters (the early phase's added in).
    const std::vector<CullCounters> cull = pv.occlusion ? GpuCuller::collect(pv.occlusion->lateOutputs(), wait)
                                                        : source_->collect(*pv.commands, wait);
    for (const CullCounters& c : cull) {
        LateCounters lc;
        lc.frame = c.frame;
        lc.view = view.name();
        lc.visible = c.stats.visible;
        lc.triangles = c.stats.triangles;
        lc.overflow = c.stats.overflow;
        lc.occluded = c.stats.occluded;
        out.push_back(lc);
    }
    if (pv.shadows) collectShadowCasters(pv, view, wait, out);
    if (pv.lighting) collectLightGrid(pv, view, wait, out);
    return out;
}

void IndirectRenderer::collectShadowCasters(PerView& pv, ViewGpu& view, bool wait, std::vector<LateCounters>& out) {
    ViewShadows& vs = *pv.shadows;
    for (size_t k = 0; k < vs.createdViews(); ++k)
        for (const CullCounters& c : source_->collect(*perView(vs.view(k)).commands, wait))
            vs.addCasters(c.frame, c.stats.visible, c.stats.triangles);
    for (const ShadowCasterCounts& s : vs.takeCompleteCasters(wait)) {
        LateCounters c;
        c.frame = s.frame;
        c.view = view.name();
        c.hasCull = false;
        c.hasShadowCasters = true;
        c.shadowCasters = s.visible;
        c.shadowCasterTriangles = s.triangles;
        out.push_back(c);
    }
}

void IndirectRenderer::collectLightGrid(PerView& pv, ViewGpu& view, bool wait, std::vector<LateCounters>& out) {
    for (const LightGridCounters& g : pv.lighting->grid.collect(wait)) {
        const LightGridCounts counts{g.stats.indexCount, g.stats.droppedLights, g.stats.tilesOverLimit,
                                     g.stats.maxTileLights};
        // Cull counts of the same frame come in their own entry above; this one only carries the light grid.
        auto same = std::find_if(out.begin(), out.end(), [&](const LateCounters& o) { return o.frame == g.frame; });
        if (same != out.end()) {
            same->hasLightGrid = true;
            same->lights = counts;
            continue;
        }
        LateCounters c;
        c.frame = g.frame;
        c.view = view.name();
        c.hasCull = false;
        c.hasLightGrid = true;
        c.lights = counts;
        out.push_back(c);
    }
}

IndirectRenderer::CommandDump IndirectRenderer::dumpCommands(ViewGpu& view) {
    CommandDump d;
    if (!gpuCull_) return d; // CPU sources: no GPU command buffer
    const CullOutputs& out = GpuCullSource::outputs(*perView(view).commands);
    glFinish();
    const auto& buckets = scene_.buckets();
    std::vector<uint32_t> counts(gpu::kMaxBuckets, 0);
    if (path_ == DrawPath::Mdic)
        glGetNamedBufferSubData(out.drawCountBuffer(), 0, GLsizeiptr(counts.size() * 4), counts.data());
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CullBucket& b = buckets[k];
        std::vector<gpu::DrawCommand> cmds(b.objectCount);
        glGetNamedBufferSubData(out.commandBuffer(), GLintptr(b.firstSlot * sizeof(gpu::DrawCommand)),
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
