// GPU-driven renderer: resource setup, and the passes scene update -> per view (cull -> multi-draw).
#include "breach/render/indirect_renderer.h"

#include "breach/gl/shader.h"
#include "breach/platform/memory.h"
#include "breach/profile/cpu_timer.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/draw_order.h"
#include "breach/gl/diagnostics.h"
#include "breach/render/light_grid.h"
#include "breach/render/make_renderer.h"
#include "shared/constants.h"

#include <algorithm>
#include <stdexcept>

namespace breach {

namespace {
// Vertex buffer binding points of the renderer's VAO.
constexpr GLuint kPoolBinding = 0;        // attribute fetch: the pool's vertices
constexpr GLuint kUvAttributeBinding = 1; // attribute fetch: a UV per pool vertex
constexpr GLuint kTransformBinding = 2;   // attribute fetch: ObjectTransform per instance
constexpr GLuint kInfoBinding = 4;        // attribute fetch: ObjectInfo per instance
constexpr GLuint kObjectIdBinding = 3;    // baseinstance rung: the object id per instance
} // namespace

namespace {
BucketMask solidBuckets(BucketMask mask) {
    BucketMask solid;
    for (Bucket b : kSolidBuckets)
        if (mask.has(b)) solid = solid | BucketMask::of(b);
    return solid;
}
} // namespace

struct IndirectRenderer::PerView : ViewState {
    CullOutputs gpu;            // GPU source: the view's commands, counts and counters
    ExpandedIndices expanded;   // the expand renderer: those commands as one index stream per bucket
    CpuCommands cpu;            // CPU sources
    std::array<std::vector<uint32_t>, kBucketCount> order; // slot order per bucket (blended: back to front)
    std::vector<double> blendDistances;
    bool ordered = false;
    // Forward+: the view's depth pre-pass target and light grid (created on first use, sized to the viewport).
    struct Lighting {
        LightGrid grid;
        gl::Texture depth;
        gl::Framebuffer fbo;
        glm::ivec2 size{0, 0};
    };
    std::unique_ptr<Lighting> lighting;
    std::unique_ptr<ViewShadows> shadows; // a main view's shadow plan, shadow views and ShadowBlock
    // --cull occlusion: history, pyramid and the late phase's outputs (render/occlusion.h).
    std::unique_ptr<ViewOcclusion> occlusion;
    uint64_t culledFrame = ~0ull; // the frame of the last cull: its draw runs the late phase
    bool lateReady = false;       // the late outputs hold that cull's result (a frozen view draws them again)
    bool warnedNoPyramid = false;
};

VertexFetch IndirectRenderer::defaultFetch(const gl::ContextInfo& info) {
    // llvmpipe: the same 17.5 M triangles (16 000 objects, 320x180) in 1 075 ms pulled against 756 ms as attributes
    // (its vertex shader reads storage buffers lane by lane; vertex arrays are fetched in bulk). On the H100 pulling
    // is the faster: 15.4 against 16.8 ms at 16 000 objects, 55.5 against 60.3 at 64 000 (bench/RESULTS.md).
    return info.software() ? VertexFetch::Attributes : VertexFetch::Pull;
}

DrawPath IndirectRenderer::defaultPath(const gl::ContextInfo& info, CommandSource source) {
    const bool gl46 = info.major > 4 || (info.major == 4 && info.minor >= 6);
    if (!gl46 && !info.has("GL_ARB_shader_draw_parameters")) return DrawPath::BaseInstance;
    // llvmpipe: plain MDI over every slot; the count draw waits for the compute result on the calling thread (64 000
    // objects 3 846 against 4 351 ms a frame). A hardware driver with the count draw: compaction + count. On the H100
    // (2026-12-22, bench/RESULTS.md) its draw of nothing in view takes 0.31-1.14 ms of GPU where MDI walks one empty
    // command per slot (10.3 ms at 10^6), and its CPU stays at 0.031-0.042 ms from 1 000 to 10^6 objects (MDI:
    // 0.027-0.068); with objects in view the GPU frames are equal, the CPU at most 0.006 ms more (0.019 less at 10^6).
    // The CPU-command variants write their commands on the CPU and know the count: mdi is their top rung.
    if (source != CommandSource::Gpu || info.software() || (!gl46 && !info.has("GL_ARB_indirect_parameters")))
        return DrawPath::Mdi;
    return DrawPath::Mdic;
}

Renderer::PoolUploads IndirectRenderer::poolUploads() const {
    const MeshPool::PoolStats s = scene_.pool().stats();
    return {s.meshesStored, s.meshesConverted};
}

std::string IndirectRenderer::vertexFetchName() const { return breach::vertexFetchName(fetch_); }

std::string IndirectRenderer::pathName() const {
    if (expand_) return "expand";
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
    // llvmpipe frees and reallocates vertex buffers per draw; with the heap trimmed at each free, the pulling draws
    // spent a third of their frame faulting pages back in (platform/memory.h). 256 MiB of freed heap kept instead.
    if (info.software()) platform::keepFreedHeapMemory(size_t(256) << 20);
    bool gl46 = info.major > 4 || (info.major == 4 && info.minor >= 6);
    bool hasCount = gl46 || info.has("GL_ARB_indirect_parameters");
    bool hasDrawParams = gl46 || info.has("GL_ARB_shader_draw_parameters");
    // The CPU variants cannot honour every rung: asking for one they lack is an error, not a silent substitute.
    if (source_ == CommandSource::CpuInstanced && options.path != DrawPath::Auto) {
        why = "the instanced renderer has no multi-draw rung (--path must be auto)";
        return false;
    }
    if (source_ == CommandSource::CpuMdi && options.path == DrawPath::Mdic) {
        why = "mdi-cpu knows its draw count on the CPU: --path mdic is not one of its rungs (mdi, baseinstance)";
        return false;
    }
    path_ = options.path == DrawPath::Auto ? defaultPath(info, source_) : options.path;
    if (expand_) {
        // The cull compacts (as on the mdic rung) so the expansion finds each bucket's commands and their count.
        if (options.path != DrawPath::Auto) {
            why = "--renderer expand draws one index stream per bucket: it has no multi-draw rung to choose (--path)";
            return false;
        }
        if (options.vertexFetch == VertexFetch::Attributes) {
            why = "--renderer expand finds the object from each expanded index in the vertex shader: it pulls "
                  "(--vertex-fetch pull or auto)";
            return false;
        }
        if (options.cull == CullMode::Occlusion) {
            why = "--renderer expand culls the frustum only (--cull occlusion is the indirect renderer's)";
            return false;
        }
        path_ = DrawPath::Mdic;
    }
    const bool float32 = options.vertexFormat == VertexFormatChoice::Float32;
    fetch_ = options.vertexFetch != VertexFetch::Auto                          ? options.vertexFetch
             : float32 && source_ != CommandSource::CpuInstanced && !expand_ ? defaultFetch(info)
                                                                              : VertexFetch::Pull;
    if (fetch_ == VertexFetch::Attributes && !float32) {
        why = "--vertex-fetch attributes reads the float32 pool as vertex arrays; the packed pool's octahedral normals "
              "are decoded by pulling (--vertex-fetch pull, or --vertex-format float32)";
        return false;
    }
    if (fetch_ == VertexFetch::Attributes && source_ == CommandSource::CpuInstanced) {
        why = "--vertex-fetch attributes fetches the object's record at each command's baseInstance; the instanced "
              "renderer's instances come from a list (--vertex-fetch pull)";
        return false;
    }
    if (source_ == CommandSource::CpuInstanced) path_ = DrawPath::Mdi; // plain instanced draws; no count, no draw id
    if (path_ == DrawPath::Mdic && !hasCount && !expand_) {
        why = "--path mdic needs GL 4.6 or GL_ARB_indirect_parameters";
        return false;
    }
    if (source_ != CommandSource::CpuInstanced && path_ != DrawPath::BaseInstance && !hasDrawParams) {
        why = "--path " + pathName() + " needs GL_ARB_shader_draw_parameters (use --path baseinstance)";
        return false;
    }

    GpuSceneOptions so;
    so.vertexFormat = options.vertexFormat == VertexFormatChoice::Float32 ? VertexFormat::Float32 : VertexFormat::Packed;
    so.textures = options.textures == TextureChoice::Arrays     ? TexturePath::Arrays
                  : options.textures == TextureChoice::Bindless ? TexturePath::Bindless
                                                                : TexturePath::Auto;
    so.bindlessAvailable = info.has("GL_ARB_bindless_texture");
    framePool_ = platform::TaskPool::forObjects(world.objectCount(), options.uploadThreads, lingerNs(options));
    so.pool = framePool_.get();
    occlusion_ = options.cull == CullMode::Occlusion;
    if (occlusion_ && source_ != CommandSource::Gpu) {
        why = std::string("--cull occlusion needs the GPU cull: the ") + name() + " renderer builds its commands on the CPU";
        return false;
    }
    if (!scene_.create(world, so, why)) return false;
    poolGeneration_ = scene_.pool().generation();
    if (source_ == CommandSource::Gpu && !culler_.create(path_ != DrawPath::Mdic, occlusion_, why)) return false;
    if (expand_ && !expander_.create(scene_, why)) return false;
    if (occlusion_) {
        ViewOcclusion probe; // each view builds its own; a shader that does not build is an init error
        if (!probe.create(why)) return false;
    }

    auto defines = scene_.pool().layout().shaderDefines();
    for (auto& d : scene_.materials().shaderDefines()) defines.push_back(d);
    defines.push_back({"OBJECT_FROM_ATTRIBUTE", path_ == DrawPath::BaseInstance ? "1" : "0"});
    defines.push_back({"OBJECT_FROM_LIST", source_ == CommandSource::CpuInstanced ? "1" : "0"});
    defines.push_back({"VERTEX_FROM_ATTRIBUTES", fetch_ == VertexFetch::Attributes ? "1" : "0"});
    defines.push_back({"EXPANDED_INDICES", expand_ ? "1" : "0"});
    // Forward+ only where the scene has point/spot lights: no pre-pass, no light grid, no light code otherwise.
    lightsTiled_ = scene_.lights().count() > 0;
    defines.push_back({"SCENE_LIGHTS", lightsTiled_ ? "1" : "0"});
    defines.push_back({"LIGHTS_TILED", lightsTiled_ ? "1" : "0"});
    // Shadows only where a light casts them (and --shadows is not off): no atlas, no shadow pass, no lookups else.
    shadows_ = options.shadows && sceneCastsShadows(scene);
    if (expand_ && shadows_) {
        why = "--renderer expand expands the main view's commands only: a scene whose lights cast shadows needs "
              "--shadows off with it";
        return false;
    }
    defines.push_back({"SCENE_SHADOWS", shadows_ ? "1" : "0"});
    program_ = gl::buildProgram({{GL_VERTEX_SHADER, "indirect.vert"}, {GL_FRAGMENT_SHADER, "indirect.frag"}},
                                defines, why);
    if (!program_) return false;
    if (lightsTiled_ || shadows_) {
        depthProgram_ = gl::buildProgram(
            {{GL_VERTEX_SHADER, "indirect.vert"}, {GL_FRAGMENT_SHADER, "indirect_depth.frag"}}, defines, why);
        if (!depthProgram_) return false;
    }
    if (shadows_) {
        if (!atlas_.create(options.shadowAtlasSize ? options.shadowAtlasSize : defaultShadowAtlasSize(info), why))
            return false;
        shadowSettings_.atlasSize = atlas_.size();
        casterBounds_ = CasterBounds{framePool_.get()}; // this scene's tables and origin, also when init runs again
        casterBounds_.reset(world);
    }
    if (lightsTiled_) {
        LightGrid probe; // each view builds its own; a shader that does not build is an init error, not a frame's
        if (!probe.create(why)) return false;
    }

    if (expand_) {
        expandVao_ = gl::createVertexArray();
        for (GLuint p : {program_.get(), depthProgram_.get()})
            if (p) glProgramUniform1ui(p, gpu::kLocExpandLocalBits, expander_.localBits());
    }
    vao_ = gl::createVertexArray();
    glVertexArrayElementBuffer(vao_.get(), scene_.pool().indexBuffer());
    if (path_ == DrawPath::BaseInstance) {
        std::vector<uint32_t> ids(std::max<size_t>(1, scene.objects.size()));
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
        attachPoolAttributes();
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
    return true;
}

void IndirectRenderer::attachPoolAttributes() {
    const MeshPool& pool = scene_.pool();
    const VertexLayout& layout = pool.layout();
    glVertexArrayVertexBuffer(vao_.get(), kPoolBinding, pool.vertexBuffer(), 0, GLsizei(layout.strideWords * 4));
    for (GLuint a : {GLuint(gpu::kAttribPosition), GLuint(gpu::kAttribNormal)}) {
        glEnableVertexArrayAttrib(vao_.get(), a);
        glVertexArrayAttribFormat(vao_.get(), a, 3, GL_FLOAT, GL_FALSE, a == GLuint(gpu::kAttribPosition) ? 0 : 12);
        glVertexArrayAttribBinding(vao_.get(), a, kPoolBinding);
    }
    if (!layout.hasUv) return;
    // The float32 pool's UV streams are float2 per vertex, each mesh's at its own offset: copied on the GPU to the
    // vertex index they belong to, so one attribute array serves every draw (baseVertex indexes it like the pool).
    const GLsizeiptr bytes = GLsizeiptr(std::max<uint64_t>(1, pool.vertexCapacity()) * 8);
    attributeUvs_ = gl::createBuffer();
    glNamedBufferStorage(attributeUvs_.get(), bytes, nullptr, 0);
    const float zero[2] = {0.0f, 0.0f};
    glClearNamedBufferData(attributeUvs_.get(), GL_RG32F, GL_RG, GL_FLOAT, zero);
    for (uint32_t id = 0; id < pool.tableSize(); ++id) {
        const uint64_t n = pool.vertexCount(id);
        const gpu::MeshRecord& r = pool.record(id);
        if (n == 0 || r.uv.x != gpu::kUvFloat2) continue;
        glCopyNamedBufferSubData(pool.uvBuffer(), attributeUvs_.get(), GLintptr(uint64_t(r.uv.y) * 4),
                                 GLintptr(uint64_t(r.range.z) * 8), GLsizeiptr(n * 8));
    }
    const GLuint a = GLuint(gpu::kAttribUv);
    glVertexArrayVertexBuffer(vao_.get(), kUvAttributeBinding, attributeUvs_.get(), 0, 8);
    glEnableVertexArrayAttrib(vao_.get(), a);
    glVertexArrayAttribFormat(vao_.get(), a, 2, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vao_.get(), a, kUvAttributeBinding);
}

IndirectRenderer::PerView& IndirectRenderer::perView(ViewGpu& view) {
    PerView& pv = view.state<PerView>(this);
    if (!pv.ordered) {
        pv.order = scene_.bucketObjects();
        pv.ordered = true;
    }
    return pv;
}

void IndirectRenderer::updateScene(const World& world, const FrameContext& frame, FrameStats& stats) {
    frame_ = frame;
    CpuTimer t;
    GpuScope scope(frame.timer, "upload");
    scene_.update(world, frame.frame, frame.anchor);
    if (shadows_) casterBounds_.update(world);
    scope.end();
    stats.passes.push_back("upload");
    stats.times.upload += t.ms();
    stats.counters.objects = world.objectCount();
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
    if (source_ == CommandSource::Gpu) {
        pv.gpu.ensure(scene_, hasBlend);
        if (hasBlend) pv.gpu.reorderBucket(*scene_.findBucket(Bucket::Blend), blend);
        if (occlusion_) {
            if (!pv.occlusion) {
                pv.occlusion = std::make_unique<ViewOcclusion>();
                std::string why;
                if (!pv.occlusion->create(why)) throw std::runtime_error("occlusion: " + why); // built at init
            }
            CullOutputs& late = pv.occlusion->lateOutputs();
            late.ensure(scene_, hasBlend);
            if (hasBlend) late.reorderBucket(*scene_.findBucket(Bucket::Blend), blend);
        }
    }
    stats.times.package += t.ms();

    t.reset();
    view.updateUniforms(frame_.frame, frame_.anchor);
    const bool cullOn = options_.cull != CullMode::None;
    if (source_ == CommandSource::Gpu) {
        GpuScope scope(frame_.timer, view.cullScope().c_str());
        scene_.bindForCull();
        view.bindUniforms();
        if (occlusion_) {
            // The early phase; the late one runs in draw(), after the early draw made the depth it tests against.
            pv.occlusion->beginFrame(uint32_t(scene.objects.size()));
            const OcclusionPhase early = pv.occlusion->early(blendFirstSlot());
            culler_.dispatch(scene_, pv.gpu, true, options_.lodErrorPx, frame_.frame, &early);
            pv.culledFrame = frame_.frame;
            pv.lateReady = false;
        } else {
            culler_.dispatch(scene_, pv.gpu, cullOn, options_.lodErrorPx, frame_.frame);
            if (expand_) expander_.dispatch(scene_, pv.gpu, pv.expanded);
        }
        stats.passes.push_back(view.cullScope());
    } else {
        pv.cpu.build(world, view.view(), scene_, pv.order, source_ == CommandSource::CpuInstanced, cullOn,
                     stats.counters.visible, stats.counters.triangles);
        stats.counters.cullCounted = true;
    }
    stats.times.cull += t.ms();
}

void IndirectRenderer::draw(const World& world, ViewGpu& view, const PassTarget& target, BucketMask buckets,
                            FrameStats& stats) {
    PerView& pv = perView(view);
    // A view drawn before it was ever culled has nothing to draw (its outputs do not exist yet).
    if (source_ == CommandSource::Gpu ? !pv.gpu.commandBuffer() : !pv.cpu.built()) return;
    CpuTimer t;
    if (scene_.pool().generation() != poolGeneration_) {
        glVertexArrayElementBuffer(vao_.get(), scene_.pool().indexBuffer());
        if (fetch_ == VertexFetch::Attributes) attachPoolAttributes();
        poolGeneration_ = scene_.pool().generation();
    }
    view.updateUniforms(frame_.frame, frame_.anchor);
    const double shadowMs0 = stats.times.shadows; // the shadow passes count in shadows, not in submit
    const double cullMs0 = stats.times.cull;      // the late occlusion phase counts in cull
    if (shadows_) shadowPasses(pv, view, world, stats);
    if (lightsTiled_) lightPrepass(pv, view, target, buckets, stats);
    GpuScope scope(frame_.timer, view.drawScope().c_str());
    {
        gl::StateScope state;
        beginColorPass(state, pv, view, target);
        if (source_ != CommandSource::Gpu) {
            submitCpu(state, pv, buckets, stats.counters.drawCalls, true);
        } else if (!occlusion_) {
            submitGpu(state, pv.gpu, buckets, stats.counters.drawCalls, expand_ ? &pv.expanded : nullptr);
        } else {
            // Early set (solids visible last frame), then, once its depth is in the target, the late phase and
            // its set (newly visible solids, every visible blended object). With Forward+ the pre-pass ran both.
            submitGpu(state, pv.gpu, solidBuckets(buckets), stats.counters.drawCalls, expand_ ? &pv.expanded : nullptr);
            drawLateSet(state, pv, view, target, 0, !lightsTiled_ && pv.culledFrame == frame_.frame, buckets, scope,
                        view.drawScope(), stats.counters.drawCalls, stats);
        }
        if (shadows_) atlas_.unbind();
    }
    if (shadows_ && view.debugView() == DebugView::ShadowAtlas) atlas_.drawDebug(target, pv.shadows->block());
    scope.end();
    stats.passes.push_back(view.drawScope());
    stats.times.submit += t.ms() - (stats.times.shadows - shadowMs0) - (stats.times.cull - cullMs0);
}

uint32_t IndirectRenderer::blendFirstSlot() const {
    const CullBucket* b = scene_.findBucket(Bucket::Blend);
    return b ? b->firstSlot : scene_.slotCount();
}

void IndirectRenderer::beginColorPass(gl::StateScope& state, PerView& pv, ViewGpu& view, const PassTarget& target) {
    beginPass(state, target);
    setDrawState(state);
    scene_.bindForDraw();
    view.bindUniforms();
    state.useProgram(program_.get());
    if (lightsTiled_) {
        pv.lighting->grid.bindForDraw();
        glUniform2i(gpu::kLocViewportOrigin, target.viewport.x, target.viewport.y);
    }
    if (shadows_) {
        atlas_.bindForShading();
        pv.shadows->bind();
    }
    state.bindVertexArray(vao_.get());
}

void IndirectRenderer::drawLateSet(gl::StateScope& state, PerView& pv, ViewGpu& view, const PassTarget& target,
                                   GLuint depthTexture, bool runLate, BucketMask mask, GpuScope& scope,
                                   const std::string& scopeName, uint64_t& draws, FrameStats& stats) {
    if (runLate) {
        scope.end(); // the pass's GPU time resumes after the late phase, under the same name
        occlusionLate(pv, view, target, depthTexture, stats);
        scene_.bindForDraw(); // the cull bound its own buffers at the shared points
        view.bindUniforms();
        GpuScope late(frame_.timer, scopeName.c_str());
        submitGpu(state, pv.occlusion->lateOutputs(), mask, draws);
    } else if (pv.lateReady) {
        submitGpu(state, pv.occlusion->lateOutputs(), mask, draws); // a frozen view: its last cull's late set
    }
}

void IndirectRenderer::occlusionLate(PerView& pv, ViewGpu& view, const PassTarget& target, GLuint depthTexture,
                                     FrameStats& stats) {
    ViewOcclusion& occ = *pv.occlusion;
    CpuTimer t;
    {
        GpuScope scope(frame_.timer, view.hizScope().c_str());
        if (depthTexture) {
            occ.buildFromTexture(depthTexture, uint32_t(std::max(1, target.viewport.z)),
                                 uint32_t(std::max(1, target.viewport.w)));
        } else {
            std::string why;
            if (!occ.buildFromTarget(target, why) && !pv.warnedNoPyramid) {
                pv.warnedNoPyramid = true;
                warn("view " + view.name() + ": no occlusion culling (" + why + "); every object in the frustum is drawn");
            }
        }
        stats.passes.push_back(view.hizScope());
    }
    {
        GpuScope scope(frame_.timer, view.cullScope().c_str());
        scene_.bindForCull();
        view.bindUniforms();
        const OcclusionPhase late = occ.late(blendFirstSlot(), pv.gpu);
        culler_.dispatch(scene_, occ.lateOutputs(), true, options_.lodErrorPx, frame_.frame, &late);
        pv.lateReady = true;
    }
    stats.times.cull += t.ms();
}

void IndirectRenderer::lightPrepass(PerView& pv, ViewGpu& view, const PassTarget& target, BucketMask mask,
                                    FrameStats& stats) {
    if (!pv.lighting) {
        pv.lighting = std::make_unique<PerView::Lighting>();
        std::string why;
        if (!pv.lighting->grid.create(why)) throw std::runtime_error("light grid: " + why); // built at init
    }
    PerView::Lighting& L = *pv.lighting;
    const glm::ivec2 size(std::max(1, target.viewport.z), std::max(1, target.viewport.w));
    if (L.size != size) {
        L.depth = gl::createTexture(GL_TEXTURE_2D);
        glTextureStorage2D(L.depth.get(), 1, GL_DEPTH_COMPONENT32F, size.x, size.y);
        glTextureParameteri(L.depth.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(L.depth.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        L.fbo = gl::createFramebuffer();
        glNamedFramebufferTexture(L.fbo.get(), GL_DEPTH_ATTACHMENT, L.depth.get(), 0);
        glNamedFramebufferDrawBuffer(L.fbo.get(), GL_NONE);
        L.size = size;
    }
    {
        GpuScope scope(frame_.timer, view.depthScope().c_str());
        gl::StateScope state;
        PassTarget depthTarget = PassTarget::whole(L.fbo.get(), uint32_t(size.x), uint32_t(size.y));
        beginPass(state, depthTarget);
        setDrawState(state);
        scene_.bindForDraw();
        view.bindUniforms();
        state.useProgram(depthProgram_.get());
        state.bindVertexArray(vao_.get());
        // Blended objects are not in the depth: they are drawn over what is behind them.
        const BucketMask solid = solidBuckets(mask);
        uint64_t draws = 0;
        if (source_ == CommandSource::Gpu) submitGpu(state, pv.gpu, solid, draws, expand_ ? &pv.expanded : nullptr);
        else submitCpu(state, pv, solid, draws, false);
        // The pre-pass depth of the early set is the pyramid's source; the late set's depth joins it after.
        if (occlusion_)
            drawLateSet(state, pv, view, depthTarget, L.depth.get(), pv.culledFrame == frame_.frame, solid, scope,
                        view.depthScope(), draws, stats);
        stats.counters.drawCalls += draws;
        stats.passes.push_back(view.depthScope());
    }
    {
        GpuScope scope(frame_.timer, view.lightScope().c_str());
        gl::StateScope state;
        scene_.bindForDraw(); // the LightRecords
        view.bindUniforms();
        const bool hasBlend = scene_.findBucket(Bucket::Blend) != nullptr && mask.has(Bucket::Blend);
        L.grid.build(L.depth.get(), scene_.lights().count(), hasBlend, view.view(), frame_.frame);
        stats.passes.push_back(view.lightScope());
    }
}

void IndirectRenderer::shadowPasses(PerView& pv, ViewGpu& view, const World& world, FrameStats& stats) {
    CpuTimer t;
    GpuScope scope(frame_.timer, view.shadowScope().c_str());
    if (!pv.shadows) pv.shadows = std::make_unique<ViewShadows>();
    ViewShadows& vs = *pv.shadows;
    const ShadowPlan& plan = vs.update(world.scene(), view.view(), shadowSettings_, casterBounds_, frame_.anchor, frame_.frame,
                                         view.name());
    // Casters: every solid bucket, whatever the view draws (a view of blended objects still receives shadows);
    // blended objects cast none.
    BucketMask casters;
    for (Bucket b : kSolidBuckets) casters = casters | BucketMask::of(b);
    const bool cullOn = options_.cull != CullMode::None;
    uint64_t draws = 0, visible = 0, triangles = 0;
    // Every shadow view's cull first (the scene's cull bindings once), then every depth draw in one state scope:
    // the GL calls per shadow view are its uniforms, its dispatches and its multi-draws.
    if (source_ == CommandSource::Gpu && !plan.views.empty()) scene_.bindForCull();
    for (size_t k = 0; k < plan.views.size(); ++k) {
        ViewGpu& sv = vs.view(k);
        PerView& spv = perView(sv);
        sv.updateUniforms(frame_.frame, frame_.anchor);
        if (source_ == CommandSource::Gpu) {
            for (const CullCounters& c : GpuCuller::collect(spv.gpu, false))
                vs.addCasters(c.frame, c.stats.visible, c.stats.triangles);
            spv.gpu.ensure(scene_, false);
            sv.bindUniforms();
            culler_.dispatch(scene_, spv.gpu, cullOn, options_.lodErrorPx, frame_.frame);
        } else {
            spv.cpu.build(world, sv.view(), scene_, spv.order, source_ == CommandSource::CpuInstanced, cullOn, visible,
                          triangles);
        }
    }
    if (!plan.views.empty()) {
        gl::StateScope state;
        setDrawState(state);
        state.enable(GL_POLYGON_OFFSET_FILL, true);
        state.polygonOffset(kShadowSlopeBias, kShadowConstantBias);
        scene_.bindForDraw();
        state.useProgram(depthProgram_.get());
        state.bindVertexArray(vao_.get());
        for (size_t k = 0; k < plan.views.size(); ++k) {
            ViewGpu& sv = vs.view(k);
            PerView& spv = perView(sv);
            beginPass(state, atlas_.tileTarget(plan.views[k].rect));
            sv.bindUniforms();
            if (source_ == CommandSource::Gpu) submitGpu(state, spv.gpu, casters, draws);
            else submitCpu(state, spv, casters, draws, true);
        }
    }
    scope.end();
    // The GPU cull's caster counts come late (collectLateCounters); the CPU sources counted theirs.
    recordShadowPass(plan, view, draws, source_ != CommandSource::Gpu, visible, triangles, t.ms(), stats);
}

namespace {
void beginBucket(gl::StateScope& s, Bucket b) {
    bool blend = b == Bucket::Blend;
    s.enable(GL_CULL_FACE, !(isDoubleSided(b) || blend)); // blended: sidedness handled in indirect.frag
    if (blend) {
        s.enable(GL_BLEND, true);
        s.blendEquation(GL_FUNC_ADD);
        s.blendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        s.depthMask(false);
    }
}
void endBucket(gl::StateScope& s, Bucket b) {
    if (b == Bucket::Blend) {
        s.enable(GL_BLEND, false);
        s.depthMask(true);
    }
}
} // namespace

void IndirectRenderer::submitGpu(gl::StateScope& state, const CullOutputs& cull, BucketMask mask, uint64_t& draws,
                                 const ExpandedIndices* expanded) const {
    if (expanded) {
        // One indexed draw per bucket over its expanded indices; the vertex shader reads the cull's commands.
        state.bindVertexArray(expandVao_.get());
        glVertexArrayElementBuffer(expandVao_.get(), expanded->indexBuffer());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCommandBinding, cull.commandBuffer());
        state.bindBuffer(GL_DRAW_INDIRECT_BUFFER, expanded->drawBuffer());
        const auto& buckets = scene_.buckets();
        for (size_t k = 0; k < buckets.size(); ++k) {
            if (!mask.has(buckets[k].bucket)) continue;
            beginBucket(state, buckets[k].bucket);
            glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                                   reinterpret_cast<const void*>(uintptr_t(k) * sizeof(gpu::DrawCommand)));
            ++draws;
            endBucket(state, buckets[k].bucket);
        }
        state.bindVertexArray(vao_.get());
        return;
    }
    state.bindBuffer(GL_DRAW_INDIRECT_BUFFER, cull.commandBuffer());
    if (path_ == DrawPath::Mdic) state.bindBuffer(GL_PARAMETER_BUFFER_ARB, cull.drawCountBuffer());
    const auto& buckets = scene_.buckets();
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CullBucket& b = buckets[k];
        if (!mask.has(b.bucket)) continue;
        beginBucket(state, b.bucket);
        const void* offset = reinterpret_cast<const void*>(uintptr_t(b.firstSlot) * sizeof(gpu::DrawCommand));
        if (path_ == DrawPath::Mdic)
            glMultiDrawElementsIndirectCountARB(GL_TRIANGLES, GL_UNSIGNED_INT, offset, GLintptr(k * 4),
                                                GLsizei(b.objectCount), sizeof(gpu::DrawCommand));
        else
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT, offset, GLsizei(b.objectCount),
                                        sizeof(gpu::DrawCommand));
        ++draws;
        endBucket(state, b.bucket);
    }
}

void IndirectRenderer::submitCpu(gl::StateScope& state, PerView& pv, BucketMask mask, uint64_t& draws,
                                 bool finish) const {
    const auto& buckets = scene_.buckets();
    const CpuCommands& cpu = pv.cpu;
    if (source_ == CommandSource::CpuMdi) state.bindBuffer(GL_DRAW_INDIRECT_BUFFER, cpu.buffer());
    else
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, gpu::kInstanceListBinding, cpu.buffer(),
                          GLintptr(cpu.sliceOffset()), GLsizeiptr(cpu.sliceBytes()));
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CpuCommands::BucketDraws& d = cpu.bucket(k);
        if (!mask.has(buckets[k].bucket)) continue;
        if (source_ == CommandSource::CpuMdi ? d.commandCount == 0 : d.draws.empty()) continue;
        beginBucket(state, buckets[k].bucket);
        if (source_ == CommandSource::CpuMdi) {
            glMultiDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                                        reinterpret_cast<const void*>(uintptr_t(d.commandOffset)),
                                        GLsizei(d.commandCount), sizeof(gpu::DrawCommand));
            ++draws;
        } else {
            for (const CpuCommands::Draw& dr : d.draws) {
                const gpu::MeshRecord& m = scene_.pool().record(dr.mesh);
                glUniform1ui(gpu::kLocListOffset, dr.listOffset);
                glDrawElementsInstancedBaseVertex(GL_TRIANGLES, GLsizei(m.range.y), GL_UNSIGNED_INT,
                                                  reinterpret_cast<const void*>(uintptr_t(m.range.x) * 4),
                                                  GLsizei(dr.instances), GLint(m.range.z));
                ++draws;
            }
        }
        endBucket(state, buckets[k].bucket);
    }
    if (finish) pv.cpu.finish();
}

std::vector<LateCounters> IndirectRenderer::collectLateCounters(ViewGpu& view, bool wait) {
    std::vector<LateCounters> out;
    PerView& pv = perView(view);
    // CPU sources count their culling on the CPU and report it with the frame.
    // With occlusion the late phase reads back the frame's counters (the early phase's added in).
    if (source_ == CommandSource::Gpu)
        for (const CullCounters& c : GpuCuller::collect(pv.occlusion ? pv.occlusion->lateOutputs() : pv.gpu, wait)) {
            LateCounters lc;
            lc.frame = c.frame;
            lc.view = view.name();
            lc.visible = c.stats.visible;
            lc.triangles = c.stats.triangles;
            lc.overflow = c.stats.overflow;
            lc.occluded = c.stats.occluded;
            out.push_back(lc);
        }
    if (pv.shadows) {
        ViewShadows& vs = *pv.shadows;
        for (size_t k = 0; k < vs.createdViews(); ++k)
            for (const CullCounters& c : GpuCuller::collect(perView(vs.view(k)).gpu, wait))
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
    if (pv.lighting)
        for (const LightGridCounters& g : pv.lighting->grid.collect(wait)) {
            LateCounters c;
            c.frame = g.frame;
            c.view = view.name();
            // Cull counts of the same frame come in their own entry above; this one only carries the light grid.
            auto same = std::find_if(out.begin(), out.end(), [&](const LateCounters& o) { return o.frame == g.frame; });
            if (same != out.end()) {
                same->hasLightGrid = true;
                same->lights = {g.stats.indexCount, g.stats.droppedLights, g.stats.tilesOverLimit, g.stats.maxTileLights};
                continue;
            }
            c.hasCull = false;
            c.hasLightGrid = true;
            c.lights = {g.stats.indexCount, g.stats.droppedLights, g.stats.tilesOverLimit, g.stats.maxTileLights};
            out.push_back(c);
        }
    return out;
}

IndirectRenderer::CommandDump IndirectRenderer::dumpCommands(ViewGpu& view) {
    CommandDump d;
    const PerView& pv = perView(view);
    glFinish();
    const auto& buckets = scene_.buckets();
    std::vector<uint32_t> counts(gpu::kMaxBuckets, 0);
    if (path_ == DrawPath::Mdic)
        glGetNamedBufferSubData(pv.gpu.drawCountBuffer(), 0, GLsizeiptr(counts.size() * 4), counts.data());
    for (size_t k = 0; k < buckets.size(); ++k) {
        const CullBucket& b = buckets[k];
        std::vector<gpu::DrawCommand> cmds(b.objectCount);
        glGetNamedBufferSubData(pv.gpu.commandBuffer(), GLintptr(b.firstSlot * sizeof(gpu::DrawCommand)),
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
