// Shadow atlas, per-view shadow state and the ShadowBlock the shading reads.
#include "breach/render/shadow_pass.h"

#include "breach/gl/shader.h"
#include "breach/render/view.h"
#include "shared/constants.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

namespace breach {

bool sceneCastsShadows(const Scene& scene) {
    bool sunSeen = false;
    for (const Light& l : scene.lights) {
        if (l.type == LightType::Directional) {
            if (!sunSeen && l.castShadows) return true;
            sunSeen = true;
        } else if (l.castShadows) {
            return true;
        }
    }
    return false;
}

uint32_t defaultShadowAtlasSize(const gl::ContextInfo& info) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    uint32_t size = info.software() ? 2048u : 4096u;
    while (size > 1 && size > uint32_t(std::max(1, maxSize))) size /= 2;
    return size;
}

gpu::ShadowRecord makeShadowRecord(const ShadowView& sv, uint32_t atlasSize, const glm::dvec3& anchor) {
    gpu::ShadowRecord r{};
    r.atlasMatrix = glm::mat4(shadowAtlasMatrix(sv, atlasSize));
    const double size = double(std::max<uint32_t>(1, sv.rect.size));
    // World size of one texel: the ortho box side / size, or 2 tan(half fov) / size per unit of distance.
    const double texel = sv.orthographic ? sv.texelWorld : 2.0 / (sv.view.projection[1][1] * size);
    r.eyeFromAnchor = glm::vec4(glm::vec3(sv.view.eye - anchor), float(texel));
    if (sv.kind == ShadowViewKind::Cascade)
        r.sphere = glm::vec4(glm::vec3(sv.sphereCenter - anchor), float(sv.sphereRadius));
    const double a = double(std::max<uint32_t>(1, atlasSize));
    r.rect = glm::vec4(float(sv.rect.x / a), float(sv.rect.y / a), float((sv.rect.x + sv.rect.size) / a),
                       float((sv.rect.y + sv.rect.size) / a));
    r.params = glm::uvec4(sv.orthographic ? gpu::kShadowOrthographic : gpu::kShadowPerspective, uint32_t(sv.kind), 0u, 0u);
    return r;
}

std::vector<uint8_t> makeShadowBlock(const ShadowPlan& plan, const Scene& scene, const glm::dvec3& anchor) {
    std::vector<uint8_t> bytes(kShadowBlockLightsOffset + 4 * std::max<size_t>(1, scene.lights.size()), 0);
    ShadowBlockHeader h;
    h.atlasSize = plan.atlasSize;
    h.viewCount = uint32_t(std::min<size_t>(plan.views.size(), gpu::kMaxShadowViews));
    std::vector<uint32_t> perLight(std::max<size_t>(1, scene.lights.size()), gpu::kNoShadow);
    for (size_t i = 0; i < plan.lights.size() && i < scene.lights.size(); ++i) {
        const LightShadow& ls = plan.lights[i];
        if (ls.status != ShadowStatus::Shadowed || ls.firstSlot < 0) continue;
        if (scene.lights[i].type == LightType::Directional) {
            h.sunFirst = uint32_t(ls.firstSlot);
            h.sunCount = ls.slotCount;
        } else {
            perLight[i] = uint32_t(ls.firstSlot) | (ls.slotCount << 16);
        }
    }
    std::memcpy(bytes.data(), &h, sizeof h);
    for (uint32_t k = 0; k < h.viewCount; ++k) {
        const gpu::ShadowRecord r = makeShadowRecord(plan.views[k], plan.atlasSize, anchor);
        std::memcpy(bytes.data() + 16 + k * sizeof(gpu::ShadowRecord), &r, sizeof r);
    }
    std::memcpy(bytes.data() + kShadowBlockLightsOffset, perLight.data(), perLight.size() * 4);
    return bytes;
}

bool ShadowAtlas::create(uint32_t size, std::string& why) {
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (size > uint32_t(std::max(1, maxSize))) {
        why = "shadow atlas of " + std::to_string(size) + " texels: the driver's GL_MAX_TEXTURE_SIZE is " +
              std::to_string(maxSize);
        return false;
    }
    // A power of two, as the plan's buddy allocator takes it (ShadowSettings::atlasSize is rounded down the same way).
    size_ = 1;
    while (size_ * 2 <= std::max<uint32_t>(1, size)) size_ *= 2;
    depth_ = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(depth_.get(), 1, GL_DEPTH_COMPONENT32F, GLsizei(size_), GLsizei(size_));
    // The texture's own parameters: plain depth reads (the debug view); the shading samples through compare_.
    glTextureParameteri(depth_.get(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(depth_.get(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTextureParameteri(depth_.get(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(depth_.get(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    fbo_ = gl::createFramebuffer();
    glNamedFramebufferTexture(fbo_.get(), GL_DEPTH_ATTACHMENT, depth_.get(), 0);
    glNamedFramebufferDrawBuffer(fbo_.get(), GL_NONE);
    glNamedFramebufferReadBuffer(fbo_.get(), GL_NONE);
    const GLenum st = glCheckNamedFramebufferStatus(fbo_.get(), GL_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE) {
        why = "shadow atlas " + std::to_string(size_) + "x" + std::to_string(size_) + ": framebuffer incomplete";
        return false;
    }
    GLuint sampler = 0;
    glCreateSamplers(1, &sampler);
    compare_ = gl::Sampler(sampler);
    // Reversed Z: a receiver is lit where its depth is at least the stored one (nearer the light or equal).
    glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    debug_ = gl::buildProgram({{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shadow_debug.frag"}}, {},
                              why);
    if (!debug_) return false;
    emptyVao_ = gl::createVertexArray();
    return true;
}

PassTarget ShadowAtlas::tileTarget(const AtlasRect& rect) const {
    PassTarget t = PassTarget::whole(fbo_.get(), size_, size_);
    t.viewport = glm::ivec4(int(rect.x), int(rect.y), int(rect.size), int(rect.size));
    t.color = LoadOp::Load;
    t.depth = LoadOp::Clear;
    t.srgbEncode = false;
    return t;
}

void ShadowAtlas::bindForShading() const {
    glBindTextureUnit(GLuint(gpu::kShadowAtlasUnit), depth_.get());
    glBindSampler(GLuint(gpu::kShadowAtlasUnit), compare_.get());
}

void ShadowAtlas::unbind() const { glBindSampler(GLuint(gpu::kShadowAtlasUnit), 0); }

void ShadowAtlas::drawDebug(const PassTarget& target, GLuint block) const {
    gl::StateScope state;
    PassTarget t = target;
    t.depth = LoadOp::Load;
    beginPass(state, t);
    state.enable(GL_DEPTH_TEST, false);
    state.enable(GL_CULL_FACE, false);
    state.enable(GL_BLEND, false);
    state.useProgram(debug_.get());
    state.bindVertexArray(emptyVao_.get());
    glBindTextureUnit(GLuint(gpu::kShadowAtlasUnit), depth_.get());
    glBindSampler(GLuint(gpu::kShadowAtlasUnit), 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kShadowBinding, block);
    glUniform4i(0, target.viewport.x, target.viewport.y, target.viewport.z, target.viewport.w);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void recordShadowPass(const ShadowPlan& plan, const ViewGpu& view, uint64_t draws, bool hasCasters, uint64_t casters,
                      uint64_t casterTriangles, double cpuMs, FrameStats& stats) {
    stats.counters.drawCalls += draws;
    ShadowCounts& s = stats.shadows;
    s.ran = true;
    s.views = plan.views.size();
    s.lights = plan.shadowedLights;
    s.dropped = plan.droppedLights();
    s.atlasTexels = plan.usedTexels;
    s.hasCasters = hasCasters;
    s.casters = hasCasters ? casters : 0;
    s.casterTriangles = hasCasters ? casterTriangles : 0;
    stats.passes.push_back(view.scope(Pass::Shadows) + " (" + std::to_string(plan.views.size()) + " views)");
    stats.times.shadows += cpuMs;
}

void CasterBounds::prepare(const World& world) {
    const Scene& scene = world.scene();
    if (scene_ == &scene && mesh_.size() == world.objectCount()) return;
    scene_ = &scene;
    centre_.resize(scene.meshes.size());
    half_.resize(scene.meshes.size());
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Aabb& b = scene.meshes[m].bounds;
        centre_[m] = (glm::dvec3(b.min) + glm::dvec3(b.max)) * 0.5;
        half_[m] = (glm::dvec3(b.max) - glm::dvec3(b.min)) * 0.5;
    }
    mesh_.resize(world.objectCount());
    for (size_t i = 0; i < mesh_.size(); ++i) {
        const uint32_t m = scene.objects[i].mesh;
        mesh_[i] = m < scene.meshes.size() && !scene.meshes[m].positions.empty() ? m : kNoBox;
    }
}

namespace {
void merge(glm::dvec3& lo, glm::dvec3& hi, const glm::dvec3& boxLo, const glm::dvec3& boxHi) {
    if (lo.x > hi.x) {
        lo = boxLo;
        hi = boxHi;
    } else {
        lo = glm::min(lo, boxLo);
        hi = glm::max(hi, boxHi);
    }
}
} // namespace

void CasterBounds::grow(const World& world, size_t begin, size_t end, glm::dvec3& lo, glm::dvec3& hi) const {
    const AffineTransform* affine = world.affine();
    for (size_t i = begin; i < end; ++i) {
        const uint32_t m = mesh_[i];
        if (m == kNoBox || !world.drawable(i)) continue;
        const AffineTransform& a = affine[i];
        glm::dvec3 centre = a.translation, half(0.0);
        for (int c = 0; c < 3; ++c) { // std::fabs, not glm::abs: glm's is a branch, which random signs mispredict
            const glm::dvec3 column(a.linear[c]);
            centre += column * centre_[m][c];
            half += glm::dvec3(std::fabs(column.x), std::fabs(column.y), std::fabs(column.z)) * half_[m][c];
        }
        merge(lo, hi, centre - half, centre + half);
    }
}

void CasterBounds::settleOrigin() {
    if (!originSet_ && min_.x <= max_.x) {
        origin_ = min_;
        originSet_ = true;
    }
}

void CasterBounds::reset(const World& world) {
    prepare(world);
    min_ = glm::dvec3(1.0), max_ = glm::dvec3(0.0);
    const size_t n = world.objectCount();
    std::mutex mutex;
    platform::parallelFor(pool_, n, platform::kUploadMinPerThread, [&](size_t b, size_t e) {
        glm::dvec3 lo(1.0), hi(0.0);
        grow(world, b, e, lo, hi);
        if (lo.x > hi.x) return;
        std::lock_guard<std::mutex> lock(mutex);
        merge(min_, max_, lo, hi);
    });
    settleOrigin();
}

void CasterBounds::update(const World& world) {
    if (world.allChanged()) {
        reset(world);
        return;
    }
    prepare(world);
    for (uint32_t i : world.changed()) grow(world, i, size_t(i) + 1, min_, max_);
    settleOrigin();
}

const ShadowPlan& ViewShadows::update(const Scene& scene, const View& mainView, const ShadowSettings& settings,
                                      const CasterBounds& bounds, const glm::dvec3& anchor, uint64_t frame,
                                      const std::string& mainName) {
    ShadowSettings st = settings;
    st.snapOrigin = bounds.origin();
    plan_ = planShadows(scene, mainView, st, bounds.min(), bounds.max());
    while (views_.size() < plan_.views.size())
        views_.push_back(std::make_unique<ViewGpu>(mainName + ".shadow" + std::to_string(views_.size())));
    for (size_t k = 0; k < plan_.views.size(); ++k) views_[k]->setView(plan_.views[k].view);
    if (!plan_.views.empty()) casters_[frame].expected = uint32_t(plan_.views.size());
    // A frame whose counts never complete (a view culled with nothing to count) must not pile up.
    while (casters_.size() > 16) casters_.erase(casters_.begin());

    const std::vector<uint8_t> bytes = makeShadowBlock(plan_, scene, anchor);
    if (!block_ || blockCapacity_ < bytes.size()) {
        block_ = gl::createBuffer();
        glNamedBufferStorage(block_.get(), GLsizeiptr(bytes.size()), bytes.data(), GL_DYNAMIC_STORAGE_BIT);
        blockCapacity_ = bytes.size();
        uploaded_ = bytes;
        return plan_;
    }
    // Upload the header and the records in use, and the per-light slots only when they changed.
    const size_t used = 16 + sizeof(gpu::ShadowRecord) * plan_.views.size();
    if (std::memcmp(bytes.data(), uploaded_.data(), used) != 0)
        glNamedBufferSubData(block_.get(), 0, GLsizeiptr(used), bytes.data());
    const size_t lightBytes = bytes.size() - kShadowBlockLightsOffset;
    if (std::memcmp(bytes.data() + kShadowBlockLightsOffset, uploaded_.data() + kShadowBlockLightsOffset, lightBytes) != 0)
        glNamedBufferSubData(block_.get(), GLintptr(kShadowBlockLightsOffset), GLsizeiptr(lightBytes),
                             bytes.data() + kShadowBlockLightsOffset);
    uploaded_ = bytes;
    return plan_;
}

void ViewShadows::bind() const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kShadowBinding, block_.get()); }

void ViewShadows::addCasters(uint64_t frame, uint64_t visible, uint64_t triangles) {
    auto it = casters_.find(frame);
    if (it == casters_.end()) return; // older than what is kept
    it->second.frame = frame;
    it->second.visible += visible;
    it->second.triangles += triangles;
    ++it->second.views;
}

std::vector<ShadowCasterCounts> ViewShadows::takeCompleteCasters(bool all) {
    std::vector<ShadowCasterCounts> out;
    while (!casters_.empty()) {
        auto it = casters_.begin();
        if (!all && it->second.views < it->second.expected) break;
        if (it->second.views > 0) {
            out.push_back(it->second);
            out.back().frame = it->first;
        }
        casters_.erase(it);
    }
    return out;
}

} // namespace breach
