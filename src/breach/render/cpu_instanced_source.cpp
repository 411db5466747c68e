// "instanced": one instanced draw per (bucket, mesh) over the CPU's object list.
#include "breach/render/cpu_commands_source.h"

#include "breach/gl/loader.h"
#include "shared/constants.h"

namespace breach {

void CpuInstancedSource::addDefines(Defines& defines) const {
    defines.push_back({"OBJECT_FROM_LIST", "1"});
    defines.push_back({"EXPANDED_INDICES", "0"});
}

void CpuInstancedSource::bindCommands(const SubmitContext& ctx, const CpuCommands& c) const {
    (void)ctx;
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, gpu::kInstanceListBinding, c.buffer(), GLintptr(c.sliceOffset()),
                      GLsizeiptr(c.sliceBytes()));
}

void CpuInstancedSource::drawBucket(const GpuScene& scene, const CpuCommands::BucketDraws& d, GLenum mode,
                                    uint64_t& draws) const {
    for (const CpuCommands::Draw& dr : d.draws) {
        const gpu::MeshRecord& m = scene.pool().record(dr.mesh);
        glUniform1ui(gpu::kLocListOffset, dr.listOffset);
        glDrawElementsInstancedBaseVertex(mode, GLsizei(m.range.y), GL_UNSIGNED_INT,
                                          reinterpret_cast<const void*>(uintptr_t(m.range.x) * 4),
                                          GLsizei(dr.instances), GLint(m.range.z));
        ++draws;
    }
}

} // namespace breach
