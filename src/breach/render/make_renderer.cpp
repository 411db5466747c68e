// Renderer factory.
#include "breach/render/make_renderer.h"

#include "breach/render/direct_renderer.h"
#include "breach/render/indirect_renderer.h"

namespace breach {

std::unique_ptr<Renderer> makeRenderer(const std::string& name, std::string& why) {
    if (name == "direct") return std::make_unique<DirectRenderer>();
    if (name == "indirect") return std::make_unique<IndirectRenderer>(SourceKind::Gpu);
    if (name == "mdi-cpu") return std::make_unique<IndirectRenderer>(SourceKind::CpuMdi);
    if (name == "instanced") return std::make_unique<IndirectRenderer>(SourceKind::CpuInstanced);
    if (name == "expand") return std::make_unique<IndirectRenderer>(SourceKind::Gpu, true);
    why = "unknown renderer '" + name + "' (" + rendererNames() + ")";
    return nullptr;
}

} // namespace breach
