// Index expansion: the expand renderer's per-view passes.
#include "breach/render/index_expansion.h"

#include "breach/gl/diagnostics.h"
#include "breach/gl/shader.h"

#include <algorithm>

namespace breach {

bool IndexExpander::create(const GpuScene& scene, std::string& why) {
    scan_ = gl::buildProgram({{GL_COMPUTE_SHADER, "expand_scan.comp"}}, {}, why);
    if (!scan_) return false;
    write_ = gl::buildProgram({{GL_COMPUTE_SHADER, "expand_write.comp"}}, {}, why);
    if (!write_) return false;
    // Low bits: the largest mesh's vertices; high bits: the cull slot. Both must fit one 32-bit index.
    uint64_t maxVertices = 1;
    const MeshPool& pool = scene.pool();
    for (uint32_t id = 0; id < pool.tableSize(); ++id) maxVertices = std::max(maxVertices, pool.vertexCount(id));
    localBits_ = 0;
    while ((uint64_t(1) << localBits_) < maxVertices) ++localBits_;
    const uint64_t slots = std::max<uint64_t>(1, scene.slotCount());
    if (localBits_ >= 32 || slots > (uint64_t(1) << (32 - localBits_)) - 1) {
        why = "--renderer expand: " + std::to_string(slots) + " cull slots and meshes of up to " +
              std::to_string(maxVertices) + " vertices do not fit one 32-bit index ((slot << " +
              std::to_string(localBits_) + ") | vertex)";
        return false;
    }
    // Regions: every index the bucket's objects can draw at level 0 (LOD levels are shorter).
    GLint64 maxBlock = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &maxBlock);
    const uint64_t limit = uint64_t(std::max<GLint64>(maxBlock, 4)) / 4;
    std::vector<uint64_t> need(scene.buckets().size(), 0);
    const auto& lists = scene.bucketObjects();
    for (size_t k = 0; k < scene.buckets().size(); ++k)
        for (uint32_t object : lists[size_t(scene.buckets()[k].bucket)])
            need[k] += pool.record(scene.meshOfObject()[object]).range.y;
    uint64_t total = 0;
    for (uint64_t n : need) total += n;
    const double scale = total > limit ? double(limit) / double(total) : 1.0;
    if (total > limit)
        warn("--renderer expand: the scene's objects can draw " + std::to_string(total) +
             " indices, one index buffer binding holds " + std::to_string(limit) +
             " (GL_MAX_SHADER_STORAGE_BLOCK_SIZE): each bucket's region is cut in proportion, and a frame's indices "
             "past it are not drawn");
    regions_ = {};
    capacity_ = 0;
    for (size_t k = 0; k < need.size(); ++k) {
        const uint64_t cap = std::min<uint64_t>(uint64_t(double(need[k]) * scale), limit - capacity_);
        regions_[k] = glm::uvec2(uint32_t(capacity_), uint32_t(cap));
        capacity_ += cap;
    }
    // The layout is the scene's and fixed from here on: the passes' uniforms are set once, not per frame.
    const uint32_t slotCount = std::max<uint32_t>(1, scene.slotCount());
    rowGroups_ = std::min<uint32_t>(slotCount, 65535u);
    glProgramUniform2uiv(scan_.get(), gpu::kLocExpandRegions, GLsizei(gpu::kMaxBuckets), &regions_[0].x);
    glProgramUniform2uiv(write_.get(), gpu::kLocExpandRegions, GLsizei(gpu::kMaxBuckets), &regions_[0].x);
    glProgramUniform1ui(write_.get(), gpu::kLocSlotCount, scene.slotCount());
    glProgramUniform1ui(write_.get(), gpu::kLocBucketCount, GLuint(scene.buckets().size()));
    glProgramUniform1ui(write_.get(), gpu::kLocExpandLocalBits, localBits_);
    glProgramUniform1ui(write_.get(), gpu::kLocExpandRowGroups, rowGroups_);
    return true;
}

void IndexExpander::dispatch(const GpuScene& scene, const CullOutputs& cull, ExpandedIndices& out) const {
    const uint32_t slots = scene.slotCount();
    if (!out.indices_ || out.slotCount_ != slots) {
        out.indices_ = gl::createBuffer();
        glNamedBufferStorage(out.indices_.get(), GLsizeiptr(std::max<uint64_t>(1, capacity_) * 4), nullptr, 0);
        out.offsets_ = gl::createBuffer();
        glNamedBufferStorage(out.offsets_.get(), GLsizeiptr(std::max<uint32_t>(1, slots) * 4), nullptr, 0);
        out.draws_ = gl::createBuffer();
        glNamedBufferStorage(out.draws_.get(), GLsizeiptr(gpu::kMaxBuckets * sizeof(gpu::DrawCommand)), nullptr, 0);
        out.slotCount_ = slots;
    }
    const GLuint buckets = GLuint(scene.buckets().size());
    GLint previous = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &previous);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDrawCountBinding, cull.drawCountBuffer());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCommandBinding, cull.commandBuffer());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kExpandOffsetBinding, out.offsets_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kExpandDrawBinding, out.draws_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kPoolIndexBinding, scene.pool().indexBuffer());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kExpandIndexBinding, out.indices_.get());
    // The bucket table is bound by the cull (GpuScene::bindForCull); the cull's writes must be visible first.
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glUseProgram(scan_.get());
    glDispatchCompute(buckets, 1, 1);
    glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
    glUseProgram(write_.get());
    glDispatchCompute(rowGroups_, (std::max<uint32_t>(1, slots) + rowGroups_ - 1) / rowGroups_, 1);
    // The draw reads the indices as an element array and the draws as indirect commands.
    glMemoryBarrier(GL_ELEMENT_ARRAY_BARRIER_BIT | GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
    glUseProgram(GLuint(previous));
}

} // namespace breach
