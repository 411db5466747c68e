// What both renderers' shadows share (render/shadow_pass.h has the parts): whether the scene gets shadows at all,
// the atlas and its settings, the casters' bounds kept each frame, the per-view plan at the start of a view's
// shadow pass, the depth bias of every shadow depth draw, and the colour pass's bindings. A renderer adds only how
// it culls and draws its casters.
#pragma once

#include "breach/gl/loader.h"
#include "breach/gl/state_scope.h"
#include "breach/render/renderer.h"
#include "breach/render/shadow_pass.h"

#include <memory>

namespace breach {

class ShadowRig {
public:
    // Shadows where options.shadows and a light of the scene casts them: the atlas (options' size, or the
    // driver's default), its settings and the casters' bounds (split over pool). Off otherwise: no atlas, nothing.
    bool create(const World& world, const RenderOptions& options, const gl::ContextInfo& info,
                platform::TaskPool* pool, std::string& why);
    bool enabled() const { return enabled_; }
    // Once per frame (updateScene): the casters' bounds where objects moved.
    void update(const World& world) {
        if (enabled_) casterBounds_.update(world);
    }
    // A view's shadow pass begins: its ViewShadows (made on first use) planned for this frame.
    const ShadowPlan& plan(std::unique_ptr<ViewShadows>& shadows, const World& world, const ViewGpu& view,
                           const FrameContext& frame) const;
    // Slope and constant depth bias of the shadow depth draws.
    static void depthBias(gl::StateScope& state);
    PassTarget tileTarget(const ShadowPlan& plan, size_t k) const { return atlas_.tileTarget(plan.views[k].rect); }
    // The colour pass reads the atlas and the view's ShadowBlock; unbind after its draws.
    void bindForShading(const ViewShadows& shadows) const;
    void unbind() const { atlas_.unbind(); }
    // The shadow-atlas debug view over target, when the view asks for it.
    void drawDebug(const ViewGpu& view, const PassTarget& target, const ViewShadows& shadows) const;

private:
    bool enabled_ = false;
    ShadowAtlas atlas_;
    ShadowSettings settings_;
    CasterBounds casterBounds_;
};

} // namespace breach
