// Direct renderer: upload per mesh, then per frame cull on the CPU and issue one draw per object.
#include "breach/render/direct_renderer.h"

#include "breach/gl/loader.h"
#include "breach/gl/shader.h"
#include "breach/profile/cpu_timer.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/cull_reference.h"
#include "breach/resources/texture2d.h"
#include "shared/constants.h"

#include <glm/gtc/type_ptr.hpp>

namespace breach {

namespace {
glm::mat3 normalMatrix(const glm::dmat4& world) {
    glm::dmat3 m(world);
    double det = glm::determinant(m);
    // Degenerate (zero-scale) objects draw nothing visible; keep their normals finite.
    if (std::abs(det) < 1e-300) return glm::mat3(1.0f);
    return glm::mat3(glm::transpose(glm::inverse(m)));
}
} // namespace

bool DirectRenderer::init(const World& world, const RenderOptions& options, std::string& why) {
    const Scene& scene = world.scene();
    options_ = options;
    program_ = gl::buildProgram({{GL_VERTEX_SHADER, "direct.vert"}, {GL_FRAGMENT_SHADER, "direct.frag"}}, {}, why);
    if (!program_) return false;
    frameUniforms_.create();

    meshes_.clear();
    meshes_.reserve(scene.meshes.size());
    for (const Mesh& m : scene.meshes) {
        GpuMesh g;
        g.hasUvs = m.hasUvs();
        // Interleaved position, normal[, uv]: the layout a conventional renderer uses.
        size_t stride = 6 + (g.hasUvs ? 2 : 0);
        std::vector<float> v(m.positions.size() * stride);
        for (size_t i = 0; i < m.positions.size(); ++i) {
            float* o = &v[i * stride];
            o[0] = m.positions[i].x; o[1] = m.positions[i].y; o[2] = m.positions[i].z;
            glm::vec3 n = m.hasNormals() ? m.normals[i] : glm::vec3(0, 0, 1);
            o[3] = n.x; o[4] = n.y; o[5] = n.z;
            if (g.hasUvs) { o[6] = m.uvs[i].x; o[7] = m.uvs[i].y; }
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
        glEnableVertexArrayAttrib(vao, 0);
        glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
        glVertexArrayAttribBinding(vao, 0, 0);
        glEnableVertexArrayAttrib(vao, 1);
        glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, 12);
        glVertexArrayAttribBinding(vao, 1, 0);
        if (g.hasUvs) {
            glEnableVertexArrayAttrib(vao, 2);
            glVertexArrayAttribFormat(vao, 2, 2, GL_FLOAT, GL_FALSE, 24);
            glVertexArrayAttribBinding(vao, 2, 0);
        }
        meshes_.push_back(std::move(g));
    }
    textures_.clear();
    for (const Texture& t : scene.textures) textures_.push_back(uploadTexture2D(t));
    buckets_ = bucketObjects(scene);
    normalMatrices_.assign(scene.objects.size(), glm::mat3(1.0f));
    for (size_t i = 0; i < scene.objects.size(); ++i) normalMatrices_[i] = normalMatrix(world.transform(i));
    return true;
}

void DirectRenderer::render(const World& world, const View& view, FrameCounters& counters, StageTimes& times) {
    const Scene& scene = world.scene();
    CpuTimer total;
    uint64_t calls0 = gl::callCount();

    // upload: what changed since the last frame (a conventional renderer keeps its per-object CPU state).
    CpuTimer t;
    if (world.allChanged()) {
        for (size_t i = 0; i < scene.objects.size(); ++i) normalMatrices_[i] = normalMatrix(world.transform(i));
    } else {
        for (uint32_t i : world.changed()) normalMatrices_[i] = normalMatrix(world.transform(i));
    }
    frameUniforms_.update(makeFrameData(scene, view, options_.debug, view.eye));
    times.upload = t.ms();

    GpuScope drawScope(gpuTimer_, "draw");
    beginFrame(view);
    glUseProgram(program_.get());

    double cullMs = 0.0, submitMs = 0.0;
    uint64_t draws = 0, visibleCount = 0, triangles = 0;
    GLuint boundTexture = 0, boundVao = 0;
    int cullState = -1; // -1 unknown, 0 off, 1 back
    for (size_t b = 0; b < kBucketCount; ++b) {
        Bucket bucket = Bucket(b);
        // cull: CPU frustum test per object (double, camera-relative).
        t.reset();
        visible_.clear();
        distances_.clear();
        for (uint32_t i : buckets_[b]) {
            const Mesh& mesh = scene.meshes[scene.objects[i].mesh];
            if (options_.cull != CullMode::None && !objectInFrustum(view, mesh, world.transform(i))) continue;
            visible_.push_back(i);
            if (bucket == Bucket::Blend) distances_.push_back(blendDistance(mesh, world.transform(i), view));
        }
        if (bucket == Bucket::Blend) sortBackToFront(visible_, distances_);
        cullMs += t.ms();

        if (visible_.empty()) continue;
        t.reset();
        bool blend = bucket == Bucket::Blend;
        if (blend) {
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);
        }
        for (uint32_t i : visible_) {
            const Object& o = scene.objects[i];
            const Material& mat = scene.materials[o.material];
            const GpuMesh& gm = meshes_[o.mesh];
            if (gm.indexCount == 0) continue;
            int wantCull = (mat.doubleSided || isDoubleSided(bucket)) ? 0 : 1;
            if (wantCull != cullState) {
                if (wantCull) glEnable(GL_CULL_FACE);
                else glDisable(GL_CULL_FACE);
                cullState = wantCull;
            }
            glm::dmat4 rel = world.transform(i);
            rel[3] -= glm::dvec4(view.eye, 0.0); // camera-relative translation, in double
            glm::mat4 model(rel);
            glUniformMatrix4fv(0, 1, GL_FALSE, glm::value_ptr(model));
            glUniformMatrix3fv(1, 1, GL_FALSE, glm::value_ptr(normalMatrices_[i]));
            uint32_t flags = 0;
            bool textured = mat.baseColorTexture >= 0 && gm.hasUvs;
            if (textured) flags |= gpu::kMaterialTextured;
            if (mat.alphaMode == AlphaMode::Mask) flags |= gpu::kMaterialAlphaMask;
            if (mat.alphaMode == AlphaMode::Blend) flags |= gpu::kMaterialAlphaBlend;
            if (mat.doubleSided) flags |= gpu::kMaterialDoubleSided;
            glUniform4fv(4, 1, glm::value_ptr(mat.baseColor));
            glUniform1f(5, mat.alphaCutoff);
            glUniform1ui(6, flags);
            glUniform1ui(7, i);
            if (textured) {
                GLuint tex = textures_[size_t(mat.baseColorTexture)].get();
                if (tex != boundTexture) {
                    glBindTextureUnit(0, tex);
                    boundTexture = tex;
                }
            }
            if (gm.vao.get() != boundVao) {
                glBindVertexArray(gm.vao.get());
                boundVao = gm.vao.get();
            }
            glDrawElements(GL_TRIANGLES, gm.indexCount, GL_UNSIGNED_INT, nullptr);
            ++draws;
            triangles += uint64_t(gm.indexCount / 3);
        }
        visibleCount += visible_.size();
        if (blend) {
            glDisable(GL_BLEND);
            glDepthMask(GL_TRUE);
        }
        submitMs += t.ms();
    }
    glBindVertexArray(0);
    drawScope.end();

    times.package = 0.0; // the direct renderer builds no draw packages
    times.cull = cullMs;
    times.submit = submitMs;
    times.cpuTotal = total.ms();
    counters.objects = scene.objects.size();
    counters.visible = visibleCount;
    counters.drawCalls = draws;
    counters.triangles = triangles;
    counters.glCalls = gl::callCount() - calls0;
}

} // namespace breach
