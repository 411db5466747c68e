// Direct renderer: upload per mesh; per frame the normal matrices of moved objects; per view a CPU cull and one
// draw per visible object.
#include "breach/render/direct_renderer.h"

#include "breach/scene/texture_mips.h"

#include "breach/gl/diagnostics.h"
#include "breach/gl/loader.h"
#include "breach/gl/shader.h"
#include "breach/profile/cpu_timer.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/bucket_state.h"
#include "breach/render/capabilities.h"
#include "breach/render/cull_reference.h"
#include "breach/render/draw_order.h"
#include "breach/render/pass_clock.h"
#include "breach/resources/gpu_scene.h"
#include "breach/resources/light_table.h"
#include "breach/resources/material_features.h"
#include "breach/resources/material_table.h"
#include "breach/resources/texture2d.h"
#include "shared/constants.h"

#include <glm/gtc/type_ptr.hpp>

namespace breach {

struct DirectRenderer::PerView : ViewState {
    std::array<std::vector<uint32_t>, kBucketCount> visible; // per bucket; blended ones back to front
    std::vector<double> distances;
    std::unique_ptr<ViewShadows> shadows; // a main view's shadow plan, shadow views and ShadowBlock
};

namespace {
glm::mat3 normalMatrix(const glm::dmat4& world) {
    glm::dmat3 m(world);
    double det = glm::determinant(m);
    // Degenerate (zero-scale) objects draw nothing visible; keep their normals finite.
    if (std::abs(det) < 1e-300) return glm::mat3(1.0f);
    return glm::mat3(glm::transpose(glm::inverse(m)));
}
} // namespace

// Interleaved position, normal[, uv][, uv1][, colour] in a VAO of its own: the layout a conventional renderer uses.
DirectRenderer::GpuMesh DirectRenderer::uploadMesh(const Mesh& m, GLuint ones) {
    GpuMesh g;
    g.mode = primitiveMode(m.topology);
    g.unlit = m.unlit();
    g.triangles = GLsizei(m.triangleCount());
    const size_t uv = 6, uv1 = uv + (m.hasUvs() ? 2 : 0), color = uv1 + (m.hasUvs1() ? 2 : 0);
    const size_t stride = color + (m.hasColors() ? 4 : 0);
    std::vector<float> v(m.positions.size() * stride);
    for (size_t i = 0; i < m.positions.size(); ++i) {
        float* o = &v[i * stride];
        o[0] = m.positions[i].x; o[1] = m.positions[i].y; o[2] = m.positions[i].z;
        glm::vec3 n = m.hasNormals() ? m.normals[i] : glm::vec3(0, 0, 1);
        o[3] = n.x; o[4] = n.y; o[5] = n.z;
        if (m.hasUvs()) { o[uv] = m.uvs[i].x; o[uv + 1] = m.uvs[i].y; }
        if (m.hasUvs1()) { o[uv1] = m.uvs1[i].x; o[uv1 + 1] = m.uvs1[i].y; }
        for (int k = 0; k < 4 && m.hasColors(); ++k) o[color + size_t(k)] = m.colors[i][k];
    }
    g.vertices = gl::createBuffer();
    glNamedBufferStorage(g.vertices.get(), GLsizeiptr(std::max<size_t>(4, v.size() * 4)),
                         v.empty() ? nullptr : v.data(), 0);
    g.indices = gl::createBuffer();
    glNamedBufferStorage(g.indices.get(), GLsizeiptr(std::max<size_t>(4, m.indices.size() * 4)),
                         m.indices.empty() ? nullptr : m.indices.data(), 0);
    g.indexCount = GLsizei(m.indices.size());
    g.vao = gl::createVertexArray();
    GLuint vao = g.vao.get();
    glVertexArrayVertexBuffer(vao, 0, g.vertices.get(), 0, GLsizei(stride * 4));
    glVertexArrayElementBuffer(vao, g.indices.get());
    auto attrib = [&](int location, GLint size, size_t offset, GLuint binding) {
        glEnableVertexArrayAttrib(vao, GLuint(location));
        glVertexArrayAttribFormat(vao, GLuint(location), size, GL_FLOAT, GL_FALSE, GLuint(offset * 4));
        glVertexArrayAttribBinding(vao, GLuint(location), binding);
    };
    attrib(gpu::kAttribPosition, 3, 0, 0);
    attrib(gpu::kAttribNormal, 3, 3, 0);
    if (m.hasUvs()) attrib(gpu::kAttribUv, 2, uv, 0);
    if (m.hasUvs1()) attrib(gpu::kAttribUv1, 2, uv1, 0);
    if (m.hasColors()) {
        attrib(gpu::kAttribColor, 4, color, 0);
    } else if (ones) { // stride 0: every vertex reads the one vec4 (ARB_vertex_attrib_binding)
        glVertexArrayVertexBuffer(vao, 1, ones, 0, 0);
        attrib(gpu::kAttribColor, 4, 0, 1);
    }
    return g;
}

bool DirectRenderer::init(const World& world, const RenderOptions& options, std::string& why) {
    const Scene& scene = world.scene();
    options_ = options;
    // Options for the GPU-driven renderer's pool and draw rungs mean nothing here: refused, not ignored
    // (render/capabilities.h).
    why = validate(name(), options);
    if (!why.empty()) return false;
    const VertexLayout layout = VertexLayout::forScene(scene, VertexFormat::Float32); // which attributes exist
    uv1_ = layout.hasUv1;
    lights_.create(scene);
    const gl::ContextInfo info = gl::queryContextInfo();
    if (options.shadows && sceneCastsShadows(scene)) // the casters' bounds' loops
        framePool_ = platform::TaskPool::forObjects(world.objectCount(), options.uploadThreads, lingerNs(options));
    if (!shadows_.create(world, options, info, framePool_.get(), why)) return false;
    // Only what the scene has is compiled in: the light loop where it has point/spot lights, each kind of map and
    // material extension where a drawn material uses it (materialShaderDefines, as the GPU-driven renderers), the
    // attributes some mesh has.
    std::vector<std::pair<std::string, std::string>> defines = {{"SCENE_LIGHTS", lights_.count() ? "1" : "0"},
                                                                {"SCENE_SHADOWS", shadows_.enabled() ? "1" : "0"},
                                                                {"VERTEX_HAS_UV1", layout.hasUv1 ? "1" : "0"},
                                                                {"VERTEX_HAS_COLOR", layout.hasColor ? "1" : "0"}};
    for (auto& d : materialShaderDefines(scene)) defines.push_back(d);
    program_ = gl::buildProgram({{GL_VERTEX_SHADER, "direct.vert"}, {GL_FRAGMENT_SHADER, "direct.frag"}}, defines, why);
    if (!program_) return false;
    if (shadows_.enabled()) {
        depthProgram_ = gl::buildProgram({{GL_VERTEX_SHADER, "direct.vert"}, {GL_FRAGMENT_SHADER, "direct_depth.frag"}},
                                         defines, why);
        if (!depthProgram_) return false;
    }
    frameUniforms_.create();
    frameUniforms_.write(makeFrameData(scene)); // the scene's lighting: written once

    meshes_.clear();
    meshes_.reserve(scene.meshes.size());
    ones_ = {};
    if (layout.hasColor) {
        const float one[4] = {1.0f, 1.0f, 1.0f, 1.0f};
        ones_ = gl::createBuffer();
        glNamedBufferStorage(ones_.get(), sizeof one, one, 0);
    }
    for (const Mesh& m : scene.meshes) meshes_.push_back(uploadMesh(m, ones_.get()));
    textures_.clear();
    // Chains the scene lacks are made with the plan its materials imply, as the material table does, so both
    // renderers sample the same levels even for a scene built in code.
    const std::vector<MipChainPlan> plans = planMipChains(scene);
    for (size_t i = 0; i < scene.textures.size(); ++i) textures_.push_back(uploadTexture2D(scene.textures[i], plans[i]));
    buckets_ = bucketObjects(scene);
    normalMatrices_.assign(scene.objects.size(), glm::mat3(1.0f));
    for (size_t i = 0; i < scene.objects.size(); ++i) normalMatrices_[i] = normalMatrix(world.transform(i));
    return true;
}

void DirectRenderer::updateScene(const World& world, const FrameContext& frame, FrameStats& stats) {
    frame_ = frame;
    // upload: what changed since the last frame (a conventional renderer keeps its per-object CPU state).
    CpuTimer t;
    if (world.allChanged()) {
        for (size_t i = 0; i < world.objectCount(); ++i) normalMatrices_[i] = normalMatrix(world.transform(i));
    } else {
        for (uint32_t i : world.changed()) normalMatrices_[i] = normalMatrix(world.transform(i));
    }
    shadows_.update(world);
    stats.times.upload += t.ms();
    stats.counters.objects = world.objectCount();
    if (world.undrawableCount() > 0 && !warnedUndrawable_) {
        warn(undrawableWarning(world.undrawableCount()));
        warnedUndrawable_ = true;
    }
}

void DirectRenderer::cull(const World& world, ViewGpu& view, FrameStats& stats) {
    const Scene& scene = world.scene();
    PerView& pv = view.state<PerView>(this);
    CpuTimer t;
    uint64_t visible = 0, triangles = 0;
    for (size_t b = 0; b < kBucketCount; ++b) {
        std::vector<uint32_t>& out = pv.visible[b];
        out.clear();
        pv.distances.clear();
        const bool blend = Bucket(b) == Bucket::Blend;
        for (uint32_t i : buckets_[b]) {
            const Mesh& mesh = scene.meshes[scene.objects[i].mesh];
            if (!world.drawable(i)) continue; // NaN/Inf transform: nowhere to draw it (warned in updateScene)
            if (options_.cull != CullMode::None && !objectInFrustum(view.view(), mesh, world.transform(i))) continue;
            out.push_back(i);
            if (blend) pv.distances.push_back(blendDistance(mesh, world.transform(i), view.view()));
            triangles += uint64_t(meshes_[scene.objects[i].mesh].triangles);
        }
        visible += out.size();
        if (blend) sortBackToFront(out, pv.distances);
    }
    stats.counters.visible = visible;
    stats.counters.triangles = triangles;
    stats.counters.cullCounted = true;
    stats.times.cull += t.ms();
    stats.passes.push_back(view.scope(Pass::Cull) + " (cpu)");
}

std::vector<Pass> DirectRenderer::viewPasses(const PerView& pv, const ViewGpu& view, BucketMask mask) const {
    std::vector<Pass> passes;
    if (shadows_.enabled()) passes.push_back(Pass::Shadows);
    passes.push_back(Pass::Draw);
    if (mask.has(Bucket::Blend) && !pv.visible[size_t(Bucket::Blend)].empty()) passes.push_back(Pass::Blended);
    if (OverlayPass::wanted(view, shadows_.enabled())) passes.push_back(Pass::Overlay);
    return passes;
}

void DirectRenderer::draw(const World& world, ViewGpu& view, const PassTarget& target, BucketMask mask,
                          FrameStats& stats) {
    PerView& pv = view.state<PerView>(this);
    // Objects are drawn camera-relative to the view's eye, in double (u_model); lights relative to the frame's anchor,
    // as the GPU-driven renderer keeps them, so they are rewritten only when the anchor moves, not every time the
    // camera does, and the shader's light - eye is the same float arithmetic in both renderers.
    view.updateUniforms(frame_.frame, frame_.anchor);
    lights_.update(frame_.anchor);
    // The view's passes, in order; each times itself (CPU into its stage, GPU under its scope name).
    ColorRun run;
    for (Pass p : viewPasses(pv, view, mask)) {
        switch (p) {
        case Pass::Shadows: shadowPasses(pv, view, world, stats); break;
        case Pass::Draw: case Pass::Blended: colorPass(p, run, pv, view, world, target, mask, stats); break;
        case Pass::Overlay: closeColor(run); overlayPass(pv, view, target, stats); break;
        default: break; // passes of the GPU-driven renderer only
        }
    }
    closeColor(run);
}

gl::StateScope& DirectRenderer::openColor(ColorRun& run, PerView& pv, ViewGpu& view, const PassTarget& target) {
    if (run.state) return *run.state;
    gl::StateScope& state = run.state.emplace();
    beginPass(state, target);
    setDrawState(state);
    frameUniforms_.bind(gpu::kFrameBinding);
    view.bindUniforms();
    if (lights_.count()) lights_.bind();
    if (shadows_.enabled()) shadows_.bindForShading(*pv.shadows);
    state.useProgram(program_.get());
    return state;
}

void DirectRenderer::closeColor(ColorRun& run) {
    if (run.state && shadows_.enabled()) shadows_.unbind();
    run.state.reset();
}

void DirectRenderer::colorPass(Pass pass, ColorRun& run, PerView& pv, ViewGpu& view, const World& world,
                               const PassTarget& target, BucketMask mask, FrameStats& stats) {
    PassClock clock(frame_.timer, view, pass, stats, &StageTimes::submit);
    gl::StateScope& state = openColor(run, pv, view, target);
    uint64_t draws = 0;
    for (size_t b = 0; b < kBucketCount; ++b) {
        const Bucket bucket = Bucket(b);
        if (pv.visible[b].empty() || !mask.has(bucket) || (bucket == Bucket::Blend) != (pass == Pass::Blended))
            continue;
        beginBlendState(state, bucket);
        for (uint32_t i : pv.visible[b]) draws += drawObject(state, world, view.view(), bucket, i, run.bound);
        endBucket(state, bucket);
    }
    stats.counters.drawCalls += draws;
}

void DirectRenderer::overlayPass(PerView& pv, ViewGpu& view, const PassTarget& target, FrameStats& stats) {
    PassClock clock(frame_.timer, view, Pass::Overlay, stats, &StageTimes::submit);
    overlay_.draw(view, target, shadows_, shadows_.enabled() ? pv.shadows.get() : nullptr);
}

uint64_t DirectRenderer::drawObject(gl::StateScope& state, const World& world, const View& v, Bucket bucket,
                                    uint32_t i, BoundTextures& bound) const {
    const Object& o = world.scene().objects[i];
    const Material& mat = world.scene().materials[o.material];
    const GpuMesh& gm = meshes_[o.mesh];
    if (gm.indexCount == 0) return 0;
    state.enable(GL_CULL_FACE, !(mat.doubleSided || isDoubleSided(bucket)));
    glm::dmat4 rel = world.transform(i);
    rel[3] -= glm::dvec4(v.eye, 0.0); // camera-relative translation, in double
    const glm::mat4 model(rel);
    glUniformMatrix4fv(gpu::kLocModel, 1, GL_FALSE, glm::value_ptr(model));
    glUniformMatrix3fv(gpu::kLocNormalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrices_[i]));
    const Mesh& mesh = world.scene().meshes[o.mesh];
    const MaterialMaps maps = materialMaps(mat, mesh);
    glUniform4fv(gpu::kLocBaseColor, 1, glm::value_ptr(mat.baseColor));
    glUniform1f(gpu::kLocAlphaCutoff, mat.alphaCutoff);
    const uint32_t flags = materialFlags(mat, maps) | (gm.unlit ? gpu::kMaterialUnlit : 0u);
    glUniform1ui(gpu::kLocMaterialFlags, flags);
    if (flags & gpu::kMaterialUvTransform) setUvTransforms(mat);
    if (uv1_) glUniform1ui(gpu::kLocUvSets, uvSetBits(mat)); // in the program where some mesh has TEXCOORD_1
    if (maps.occlusion) glUniform1f(gpu::kLocOcclusionStrength, mat.occlusionStrength);
    glUniform1ui(gpu::kLocObjectId, i);
    glUniform4f(gpu::kLocMetalRough, mat.metallic, mat.roughness, mat.normalScale, 0.0f);
    const glm::vec3 emissive = mat.emissive * mat.emissiveStrength;
    glUniform3fv(gpu::kLocEmissive, 1, glm::value_ptr(emissive));
    if (maps.baseColor) bindTexture(bound, 0, gpu::kBaseColorUnit, mat.baseColorTexture);
    if (maps.metalRough) bindTexture(bound, 1, gpu::kMetalRoughUnit, mat.metallicRoughnessTexture);
    if (maps.normal) bindTexture(bound, 2, gpu::kNormalMapUnit, mat.normalTexture);
    if (maps.emissive) bindTexture(bound, 3, gpu::kEmissiveUnit, mat.emissiveTexture);
    if (maps.occlusion) bindTexture(bound, 4, gpu::kOcclusionUnit, mat.occlusionTexture);
    if (flags & (gpu::kMaterialSpecular | gpu::kMaterialClearcoat)) setExtensions(mat, flags, mesh.hasUvs(), bound);
    bindVao(state, bound, gm);
    glDrawElements(gm.mode, gm.indexCount, GL_UNSIGNED_INT, nullptr);
    return 1;
}

void DirectRenderer::setUvTransforms(const Material& m) {
    glm::vec4 rows[2 * kTextureSlotCount];
    writeUvTransforms(m, rows);
    glUniform4fv(gpu::kLocUvTransform, GLsizei(2 * kTextureSlotCount), glm::value_ptr(rows[0]));
}

void DirectRenderer::setExtensions(const Material& m, uint32_t flags, bool hasUvs, BoundTextures& bound) const {
    const MaterialExtMaps maps = materialExtMaps(m, hasUvs);
    glUniform1ui(gpu::kLocMaterialExtFlags, materialExtFlags(maps));
    // Each uniform exists only where a drawn material has its extension (materialShaderDefines).
    if (flags & gpu::kMaterialSpecular) glUniform4fv(gpu::kLocSpecular, 1, glm::value_ptr(specularParams(m.ext)));
    if (flags & gpu::kMaterialClearcoat) glUniform4fv(gpu::kLocClearcoat, 1, glm::value_ptr(clearcoatParams(m.ext)));
    const MaterialExtensions& e = m.ext;
    if (maps.specular) bindTexture(bound, 5, gpu::kSpecularUnit, e.specularTexture);
    if (maps.specularColor) bindTexture(bound, 6, gpu::kSpecularColorUnit, e.specularColorTexture);
    if (maps.clearcoat) bindTexture(bound, 7, gpu::kClearcoatUnit, e.clearcoatTexture);
    if (maps.clearcoatRoughness) bindTexture(bound, 8, gpu::kClearcoatRoughnessUnit, e.clearcoatRoughnessTexture);
    if (maps.clearcoatNormal) bindTexture(bound, 9, gpu::kClearcoatNormalUnit, e.clearcoatNormalTexture);
}

void DirectRenderer::bindTexture(BoundTextures& bound, int slot, int unit, int texture) const {
    const GLuint tex = textures_[size_t(texture)].get();
    if (tex == bound.textures[slot]) return;
    glBindTextureUnit(GLuint(unit), tex);
    bound.textures[slot] = tex;
}

void DirectRenderer::bindVao(gl::StateScope& state, BoundTextures& bound, const GpuMesh& gm) {
    if (gm.vao.get() == bound.vao) return;
    state.bindVertexArray(gm.vao.get());
    bound.vao = gm.vao.get();
}

void DirectRenderer::shadowPasses(PerView& pv, ViewGpu& view, const World& world, FrameStats& stats) {
    CpuTimer t;
    GpuScope scope(frame_.timer, view.scope(Pass::Shadows).c_str());
    const ShadowPlan& plan = shadows_.plan(pv.shadows, world, view, frame_);
    ViewShadows& vs = *pv.shadows;
    uint64_t draws = 0, casters = 0, triangles = 0;
    std::vector<uint32_t> visible;
    for (size_t k = 0; k < plan.views.size(); ++k) {
        ViewGpu& sv = vs.view(k);
        sv.updateUniforms(frame_.frame, frame_.anchor);
        shadowCasters(world, sv.view(), visible);
        gl::StateScope state;
        beginPass(state, shadows_.tileTarget(plan, k));
        setDrawState(state);
        ShadowRig::depthBias(state);
        sv.bindUniforms();
        frameUniforms_.bind(gpu::kFrameBinding);
        state.useProgram(depthProgram_.get());
        BoundTextures bound;
        for (uint32_t i : visible) {
            drawCaster(state, world, sv.view(), i, bound);
            ++draws;
            ++casters;
            triangles += uint64_t(meshes_[world.scene().objects[i].mesh].triangles);
        }
    }
    scope.end();
    recordShadowPass(plan, view, draws, true, casters, triangles, t.ms(), stats);
}

void DirectRenderer::shadowCasters(const World& world, const View& v, std::vector<uint32_t>& visible) const {
    // The CPU reference cull against the light's frustum (blended objects cast no shadow: the GPU-driven
    // renderer's caster buckets).
    const Scene& scene = world.scene();
    visible.clear();
    for (Bucket b : kSolidBuckets)
        for (uint32_t i : buckets_[size_t(b)]) {
            if (!world.drawable(i) || meshes_[scene.objects[i].mesh].indexCount == 0) continue;
            const Mesh& mesh = scene.meshes[scene.objects[i].mesh];
            if (options_.cull != CullMode::None && !objectInFrustum(v, mesh, world.transform(i))) continue;
            visible.push_back(i);
        }
}

void DirectRenderer::drawCaster(gl::StateScope& state, const World& world, const View& v, uint32_t i,
                                BoundTextures& bound) const {
    const Object& o = world.scene().objects[i];
    const Material& mat = world.scene().materials[o.material];
    const GpuMesh& gm = meshes_[o.mesh];
    state.enable(GL_CULL_FACE, !(mat.doubleSided || isDoubleSided(triangleBucketOf(mat))));
    glm::dmat4 rel = world.transform(i);
    rel[3] -= glm::dvec4(v.eye, 0.0);
    const glm::mat4 model(rel);
    glUniformMatrix4fv(gpu::kLocModel, 1, GL_FALSE, glm::value_ptr(model));
    const bool masked = mat.alphaMode == AlphaMode::Mask;
    const Mesh& mesh = world.scene().meshes[o.mesh];
    const bool textured = masked && mat.samples(TextureSlot::BaseColor, mesh);
    const bool transformed = textured && !mat.uvTransforms[size_t(TextureSlot::BaseColor)].identity();
    glUniform1ui(gpu::kLocMaterialFlags, (masked ? gpu::kMaterialAlphaMask : 0u) | (textured ? gpu::kMaterialTextured : 0u) |
                                             (transformed ? gpu::kMaterialUvTransform : 0u));
    if (transformed) setUvTransforms(mat);
    if (textured && uv1_) glUniform1ui(gpu::kLocUvSets, uvSetBits(mat));
    if (masked) {
        glUniform4fv(gpu::kLocBaseColor, 1, glm::value_ptr(mat.baseColor));
        glUniform1f(gpu::kLocAlphaCutoff, mat.alphaCutoff);
    }
    if (textured) bindTexture(bound, 0, gpu::kBaseColorUnit, mat.baseColorTexture);
    bindVao(state, bound, gm);
    glDrawElements(GL_TRIANGLES, gm.indexCount, GL_UNSIGNED_INT, nullptr);
}

} // namespace breach
