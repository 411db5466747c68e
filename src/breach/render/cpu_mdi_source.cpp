// "mdi-cpu": the CPU's commands, one multi-draw per bucket.
#include "breach/render/cpu_commands_source.h"

#include "breach/gl/loader.h"

namespace breach {

void CpuMdiSource::addDefines(Defines& defines) const {
    defines.push_back({"OBJECT_FROM_LIST", "0"});
    defines.push_back({"EXPANDED_INDICES", "0"});
}

void CpuMdiSource::bindCommands(const SubmitContext& ctx, const CpuCommands& c) const {
    ctx.state.bindBuffer(GL_DRAW_INDIRECT_BUFFER, c.buffer());
}

void CpuMdiSource::drawBucket(const GpuScene& scene, const CpuCommands::BucketDraws& d, GLenum mode,
                                    uint64_t& draws) const {
    (void)scene;
    glMultiDrawElementsIndirect(mode, GL_UNSIGNED_INT, reinterpret_cast<const void*>(uintptr_t(d.commandOffset)),
                                GLsizei(d.commandCount), sizeof(gpu::DrawCommand));
    ++draws;
}

} // namespace breach
