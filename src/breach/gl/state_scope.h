// Saves each piece of GL state the first time a pass sets it through the scope and puts it back when the scope
// ends, so a pass leaves the context as it found it (an ImGui pass drawn after ours sees the caller's state).
// Only what a pass touches is queried (one glGet per item, at first touch), and a set that would not change the
// value is skipped, so the cost is a few calls per pass, flat in the scene size.
//
// Covered: the capabilities below, depth func/mask, clip control, blend func/equation, cull face mode, front
// face, polygon offset, program, vertex array, draw framebuffer, viewport, scissor box, clear colour/depth, and the draw-indirect
// and parameter buffer bindings. Indexed buffer binding points (UBO/SSBO bindings of shared/constants.h) are the
// library's and are not restored.
#pragma once

#include "breach/gl/gl.h"

#include <array>
#include <cstddef>

namespace breach::gl {

class StateScope {
public:
    StateScope() = default;
    ~StateScope();
    StateScope(const StateScope&) = delete;
    StateScope& operator=(const StateScope&) = delete;

    // cap: GL_DEPTH_TEST, GL_BLEND, GL_CULL_FACE, GL_SCISSOR_TEST, GL_FRAMEBUFFER_SRGB, GL_POLYGON_OFFSET_FILL or
    // GL_DEPTH_CLAMP.
    void enable(GLenum cap, bool on);
    void depthFunc(GLenum func);
    void depthMask(bool on);
    void clipControl(GLenum origin, GLenum depth);
    void blendFunc(GLenum srcRgb, GLenum dstRgb, GLenum srcAlpha, GLenum dstAlpha);
    void blendEquation(GLenum mode);
    void cullFace(GLenum mode);
    void frontFace(GLenum mode);
    void useProgram(GLuint program);
    void bindVertexArray(GLuint vao);
    void bindDrawFramebuffer(GLuint fbo);
    void viewport(GLint x, GLint y, GLsizei w, GLsizei h);
    void scissor(GLint x, GLint y, GLsizei w, GLsizei h);
    void clearColor(float r, float g, float b, float a);
    void clearDepth(double d);
    void polygonOffset(float factor, float units);
    // target: GL_DRAW_INDIRECT_BUFFER or GL_PARAMETER_BUFFER_ARB.
    void bindBuffer(GLenum target, GLuint buffer);

private:
    enum Item {
        kDepthTest, kBlend, kCullFaceOn, kScissorTest, kFramebufferSrgb, kPolygonOffsetFill, kDepthClamp, kDepthFunc, kDepthMask, kClipControl,
        kBlendFunc, kBlendEquation, kCullFaceMode, kFrontFace, kProgram, kVertexArray, kDrawFramebuffer, kViewport,
        kScissorBox, kClearColor, kClearDepth, kPolygonOffset, kDrawIndirectBuffer, kParameterBuffer, kItemCount
    };
    using Value = std::array<double, 4>; // ints, enums and floats alike (all exact in double)
    struct Slot {
        bool touched = false;
        Value saved{}, current{};
    };
    void set(Item item, const Value& v);
    static Value query(Item item);
    static void apply(Item item, const Value& v);

    std::array<Slot, kItemCount> slots_{};
};

} // namespace breach::gl
