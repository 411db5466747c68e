// Renderer factory and option names.
#include "breach/render/make_renderer.h"

#include "breach/render/direct_renderer.h"
#include "breach/render/indirect_renderer.h"

namespace breach {

std::unique_ptr<Renderer> makeRenderer(const std::string& name, std::string& why) {
    if (name == "direct") return std::make_unique<DirectRenderer>();
    if (name == "indirect") return std::make_unique<IndirectRenderer>(CommandSource::Gpu);
    if (name == "mdi-cpu") return std::make_unique<IndirectRenderer>(CommandSource::CpuMdi);
    if (name == "instanced") return std::make_unique<IndirectRenderer>(CommandSource::CpuInstanced);
    if (name == "expand") return std::make_unique<IndirectRenderer>(CommandSource::Gpu, true);
    why = "unknown renderer '" + name + "' (direct, indirect, mdi-cpu, instanced, expand)";
    return nullptr;
}

bool parseCullMode(const std::string& s, CullMode& out) {
    if (s == "none") out = CullMode::None;
    else if (s == "frustum") out = CullMode::Frustum;
    else if (s == "occlusion") out = CullMode::Occlusion;
    else return false;
    return true;
}

bool parseDrawPath(const std::string& s, DrawPath& out) {
    if (s == "auto") out = DrawPath::Auto;
    else if (s == "mdic") out = DrawPath::Mdic;
    else if (s == "mdi") out = DrawPath::Mdi;
    else if (s == "baseinstance") out = DrawPath::BaseInstance;
    else return false;
    return true;
}

const char* cullModeName(CullMode c) {
    switch (c) {
    case CullMode::None: return "none";
    case CullMode::Occlusion: return "occlusion";
    default: return "frustum";
    }
}

bool parseVertexFetch(const std::string& s, VertexFetch& out) {
    if (s == "auto") out = VertexFetch::Auto;
    else if (s == "pull") out = VertexFetch::Pull;
    else if (s == "attributes") out = VertexFetch::Attributes;
    else return false;
    return true;
}

const char* vertexFetchName(VertexFetch f) {
    switch (f) {
    case VertexFetch::Pull: return "pull";
    case VertexFetch::Attributes: return "attributes";
    default: return "auto";
    }
}

const char* drawPathName(DrawPath p) {
    switch (p) {
    case DrawPath::Mdic: return "mdic";
    case DrawPath::Mdi: return "mdi";
    case DrawPath::BaseInstance: return "baseinstance";
    default: return "auto";
    }
}

} // namespace breach
