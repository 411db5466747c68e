#include "breach/render/overlay_pass.h"

#include "breach/gl/diagnostics.h"

namespace breach {

bool OverlayPass::wanted(const ViewGpu& view, bool shadows) {
    return (shadows && view.debugView() == DebugView::ShadowAtlas) || !view.debugLines().empty();
}

void OverlayPass::draw(const ViewGpu& view, const PassTarget& target, const ShadowRig& rig,
                       const ViewShadows* shadows) {
    if (shadows) rig.drawDebug(view, target, *shadows);
    if (view.debugLines().empty() || failed_) return;
    if (!created_) {
        std::string why;
        created_ = lines_.create(why);
        failed_ = !created_;
        if (failed_) {
            warn("view " + view.name() + ": debug lines are not drawn (" + why + ")");
            return;
        }
    }
    for (const ViewGpu::LineSet& set : view.debugLines()) lines_.draw(view.view(), set.segments, set.color, target);
}

} // namespace breach
