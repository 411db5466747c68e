// Object record upload through the persistent ring.
#include "breach/resources/object_buffer.h"

#include "breach/gl/diagnostics.h"
#include "breach/gl/shader.h"
#include "shared/constants.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace breach {

gpu::ObjectRecord makeObjectRecord(const glm::dmat4& world, const glm::dvec3& anchor, uint32_t mesh,
                                   uint32_t material) {
    gpu::ObjectRecord r{};
    bool finite = true;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) finite = finite && std::isfinite(world[c][k]);
    // glm is column-major: world[c][r]. Rows of the linear part go into row0..2.
    r.row0 = glm::vec4(float(world[0][0]), float(world[1][0]), float(world[2][0]), 0.0f);
    r.row1 = glm::vec4(float(world[0][1]), float(world[1][1]), float(world[2][1]), 0.0f);
    r.row2 = glm::vec4(float(world[0][2]), float(world[1][2]), float(world[2][2]), 0.0f);
    r.translation = glm::vec4(glm::vec3(glm::dvec3(world[3]) - anchor), 0.0f);
    for (int k = 0; k < 3; ++k)
        finite = finite && std::isfinite(r.row0[k]) && std::isfinite(r.row1[k]) && std::isfinite(r.row2[k]) &&
                 std::isfinite(r.translation[k]);
    r.ids = glm::uvec4(mesh, material, finite ? 0u : gpu::kObjectSkip, 0u);
    if (!finite) {
        // Never reaches a draw: the cull pass drops it; zeroed so no NaN is ever read on the GPU.
        r.row0 = r.row1 = r.row2 = r.translation = glm::vec4(0.0f);
    }
    return r;
}

std::string undrawableWarning(size_t objects) {
    return std::to_string(objects) + " object(s) have non-finite transforms (NaN, Inf or beyond float range) and are "
                                     "not drawn";
}

bool ObjectBuffer::create(const World& world, std::vector<uint32_t> meshOfObject,
                          std::vector<uint32_t> materialOfObject, std::string& why) {
    count_ = uint32_t(world.objectCount());
    mesh_ = std::move(meshOfObject);
    material_ = std::move(materialOfObject);
    scatter_ = gl::buildProgram({{GL_COMPUTE_SHADER, "object_scatter.comp"}}, {}, why);
    if (!scatter_) return false;
    objects_ = gl::createBuffer();
    glNamedBufferStorage(objects_.get(), GLsizeiptr(std::max<size_t>(1, count_) * sizeof(gpu::ObjectRecord)), nullptr,
                         0);
    first_ = true;
    return true;
}

uint32_t ObjectBuffer::upload(const World& world, const glm::dvec3& anchor) {
    const std::vector<uint32_t>& changed = world.changed();
    bool full = first_ || anchor != anchor_ || world.allChanged() || changed.size() * 10 >= size_t(count_) * 8;
    anchor_ = anchor;
    size_t n = full ? count_ : changed.size();
    if (n == 0 || count_ == 0) return 0;
    size_t need = full ? n * sizeof(gpu::ObjectRecord) : n * sizeof(gpu::ObjectUpdate);
    uint8_t* dst = ring_.begin(need);
    size_t sliceOffset = ring_.sliceOffset();
    if (full) {
        auto* rec = reinterpret_cast<gpu::ObjectRecord*>(dst);
        skipped_ = 0;
        for (uint32_t i = 0; i < count_; ++i) {
            rec[i] = makeObjectRecord(world.transform(i), anchor_, mesh_[i], material_[i]);
            skipped_ += (rec[i].ids.z & gpu::kObjectSkip) ? 1u : 0u;
        }
        glCopyNamedBufferSubData(ring_.buffer(), objects_.get(), GLintptr(sliceOffset), 0,
                                 GLsizeiptr(n * sizeof(gpu::ObjectRecord)));
    } else {
        auto* up = reinterpret_cast<gpu::ObjectUpdate*>(dst);
        for (size_t k = 0; k < n; ++k) {
            uint32_t i = changed[k];
            up[k].target = glm::uvec4(i, 0, 0, 0);
            up[k].record = makeObjectRecord(world.transform(i), anchor_, mesh_[i], material_[i]);
            // A partial update only learns about the objects it rewrites: enough to warn, not to count them all.
            if (up[k].record.ids.z & gpu::kObjectSkip) skipped_ = std::max(skipped_, 1u);
        }
        GLint previous = 0; // the scene update is a pass too: it leaves the caller's program bound
        glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
        glUseProgram(scatter_.get());
        glBindBufferRange(GL_SHADER_STORAGE_BUFFER, gpu::kUpdateBinding, ring_.buffer(), GLintptr(sliceOffset),
                          GLsizeiptr(n * sizeof(gpu::ObjectUpdate)));
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kObjectBinding, objects_.get());
        glUniform1ui(gpu::kLocUpdateCount, uint32_t(n));
        glDispatchCompute(GLuint((n + gpu::kScatterGroupSize - 1) / gpu::kScatterGroupSize), 1, 1);
        glUseProgram(GLuint(previous));
    }
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    ring_.end(need);
    first_ = false;
    if (skipped_ > 0 && !warned_) {
        warn(undrawableWarning(std::max<size_t>(skipped_, world.undrawableCount())));
        warned_ = true;
    }
    return uint32_t(n);
}

void ObjectBuffer::bind() const { glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kObjectBinding, objects_.get()); }

} // namespace breach
