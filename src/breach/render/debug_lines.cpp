// Debug line pass.
#include "breach/render/debug_lines.h"

#include "breach/gl/shader.h"
#include "shared/constants.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>

namespace breach {

bool DebugLines::create(std::string& why) {
    program_ = gl::buildProgram({{GL_VERTEX_SHADER, "debug_lines.vert"}, {GL_FRAGMENT_SHADER, "debug_lines.frag"}}, {},
                                why);
    vao_ = gl::createVertexArray();
    return bool(program_);
}

void DebugLines::draw(const View& view, const std::vector<glm::dvec3>& segments, const glm::vec4& color,
                      PassTarget target) {
    if (segments.empty() || !program_) return;
    std::vector<glm::vec4> rel(segments.size());
    for (size_t i = 0; i < segments.size(); ++i) rel[i] = glm::vec4(glm::vec3(segments[i] - view.eye), 1.0f);
    const size_t bytes = rel.size() * sizeof(glm::vec4);
    if (bytes > capacity_) {
        points_ = gl::createBuffer();
        capacity_ = std::max<size_t>(bytes, 4096);
        glNamedBufferStorage(points_.get(), GLsizeiptr(capacity_), nullptr, GL_DYNAMIC_STORAGE_BIT);
    }
    glNamedBufferSubData(points_.get(), 0, GLsizeiptr(bytes), rel.data());
    target.color = LoadOp::Load;
    target.depth = LoadOp::Load;
    gl::StateScope state;
    beginPass(state, target);
    setDrawState(state);
    state.enable(GL_DEPTH_TEST, false);
    state.enable(GL_CULL_FACE, false);
    state.useProgram(program_.get());
    state.bindVertexArray(vao_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDebugLineBinding, points_.get());
    glUniformMatrix4fv(gpu::kLocLineViewProj, 1, GL_FALSE, glm::value_ptr(view.viewProj));
    glUniform4fv(gpu::kLocLineColor, 1, glm::value_ptr(color));
    glDrawArrays(GL_LINES, 0, GLsizei(rel.size()));
}

std::vector<glm::dvec3> frustumEdges(const View& v, double farDistance) {
    // Camera space: forward -Z; rotation is world -> view, so its transpose takes view directions to world.
    const glm::dmat3 toWorld = glm::transpose(glm::dmat3(v.rotation));
    const double aspect = double(v.width) / double(v.height), ty = std::tan(double(v.yfov) * 0.5), tx = ty * aspect;
    const double dn = double(v.znear), df = v.zfar > v.znear ? double(v.zfar) : farDistance;
    glm::dvec3 c[8];
    for (int i = 0; i < 8; ++i) {
        double d = (i & 4) ? df : dn, sx = (i & 1) ? 1.0 : -1.0, sy = (i & 2) ? 1.0 : -1.0;
        c[i] = v.eye + toWorld * glm::dvec3(sx * tx * d, sy * ty * d, -d);
    }
    const int edges[12][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7}, {7, 6}, {6, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    std::vector<glm::dvec3> out;
    for (auto& e : edges) {
        out.push_back(c[e[0]]);
        out.push_back(c[e[1]]);
    }
    return out;
}

} // namespace breach
