// Names of debug views.
#include "breach/render/renderer_types.h"

#include "breach/platform/task_pool.h"

namespace breach {

bool parseDebugView(const std::string& name, DebugView& out) {
    static const struct { const char* n; DebugView v; } kViews[] = {
        {"none", DebugView::None},   {"normals", DebugView::Normals}, {"basecolor", DebugView::BaseColor},
        {"depth", DebugView::Depth}, {"objectid", DebugView::ObjectId}, {"uv", DebugView::Uv},
        {"light-tiles", DebugView::LightTiles}, {"shadow-atlas", DebugView::ShadowAtlas}};
    for (auto& v : kViews)
        if (name == v.n) {
            out = v.v;
            return true;
        }
    return false;
}

int64_t lingerNs(const RenderOptions& options) {
    return options.workerLingerUs > 0 ? options.workerLingerUs * 1000 : 0;
}

} // namespace breach
