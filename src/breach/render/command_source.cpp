// The command sources' factory: the one place that maps a source kind to its implementation; and the rung a
// source draws on.
#include "breach/render/command_source.h"

#include "breach/render/capabilities.h"
#include "breach/render/cpu_commands_source.h"
#include "breach/render/expand_source.h"
#include "breach/render/gpu_cull_source.h"

namespace breach {

std::unique_ptr<CommandSource> makeCommandSource(SourceKind kind, bool expand) {
    switch (kind) {
    case SourceKind::CpuMdi: return std::make_unique<CpuMdiSource>();
    case SourceKind::CpuInstanced: return std::make_unique<CpuInstancedSource>();
    default: break;
    }
    if (expand) return std::make_unique<ExpandSource>();
    return std::make_unique<GpuCullSource>();
}

DrawPath CommandSource::resolvePath(DrawPath asked, const gl::ContextInfo& info) const {
    const RendererCaps* caps = findRenderer(name());
    if (caps && caps->rung.path != DrawPath::Auto) return caps->rung.path;
    return asked == DrawPath::Auto ? defaultPath(info) : asked;
}

} // namespace breach
