// The renderers' shared shadow set-up.
#include "breach/render/shadow_rig.h"

namespace breach {

bool ShadowRig::create(const World& world, const RenderOptions& options, const gl::ContextInfo& info,
                       platform::TaskPool* pool, std::string& why) {
    enabled_ = options.shadows && sceneCastsShadows(world.scene());
    if (!enabled_) return true;
    if (!atlas_.create(options.shadowAtlasSize ? options.shadowAtlasSize : defaultShadowAtlasSize(info), why))
        return false;
    settings_.atlasSize = atlas_.size();
    casterBounds_ = CasterBounds{pool}; // this scene's tables and origin, also when init runs again
    casterBounds_.reset(world);
    return true;
}

const ShadowPlan& ShadowRig::plan(std::unique_ptr<ViewShadows>& shadows, const World& world, const ViewGpu& view,
                                  const FrameContext& frame) const {
    if (!shadows) shadows = std::make_unique<ViewShadows>();
    return shadows->update(world.scene(), view.view(), settings_, casterBounds_, frame.anchor, frame.frame,
                           view.name());
}

void ShadowRig::depthBias(gl::StateScope& state) {
    state.enable(GL_POLYGON_OFFSET_FILL, true);
    state.polygonOffset(kShadowSlopeBias, kShadowConstantBias);
}

void ShadowRig::bindForShading(const ViewShadows& shadows) const {
    atlas_.bindForShading();
    shadows.bind();
}

void ShadowRig::drawDebug(const ViewGpu& view, const PassTarget& target, const ViewShadows& shadows) const {
    if (view.debugView() == DebugView::ShadowAtlas) atlas_.drawDebug(target, shadows.block());
}

} // namespace breach
