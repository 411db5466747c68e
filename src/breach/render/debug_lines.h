// A debug pass that draws line segments over a view's frame (the viewer's frozen culling frustum, later bounds or
// light volumes). Points are world positions in double, made camera-relative here like every other draw; the
// pass loads the target's colour and leaves GL state as it found it.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/pass_target.h"
#include "breach/render/view.h"

#include <string>
#include <vector>

namespace breach {

class DebugLines {
public:
    bool create(std::string& why);
    // segments: pairs of world points. Drawn without depth test, on top of what the target holds.
    void draw(const View& view, const std::vector<glm::dvec3>& segments, const glm::vec4& color, PassTarget target);

private:
    gl::Program program_;
    gl::VertexArray vao_; // core profile draws need one, even without attributes
    gl::Buffer points_;
    size_t capacity_ = 0;
};

// The 12 edges of view's frustum as world segments, cut at depth farDistance where the far plane is infinite.
std::vector<glm::dvec3> frustumEdges(const View& view, double farDistance);

} // namespace breach
