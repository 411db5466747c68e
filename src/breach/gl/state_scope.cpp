// GL state save/restore for passes.
#include "breach/gl/state_scope.h"

namespace breach::gl {

namespace {
GLenum capOf(int item) {
    switch (item) {
    case 0: return GL_DEPTH_TEST;
    case 1: return GL_BLEND;
    case 2: return GL_CULL_FACE;
    case 3: return GL_SCISSOR_TEST;
    case 5: return GL_POLYGON_OFFSET_FILL;
    case 6: return GL_DEPTH_CLAMP;
    default: return GL_FRAMEBUFFER_SRGB;
    }
}
GLint queryInt(GLenum pname) {
    GLint v = 0;
    glGetIntegerv(pname, &v);
    return v;
}
} // namespace

StateScope::~StateScope() {
    for (int i = 0; i < kItemCount; ++i)
        if (slots_[size_t(i)].touched && slots_[size_t(i)].current != slots_[size_t(i)].saved)
            apply(Item(i), slots_[size_t(i)].saved);
}

void StateScope::set(Item item, const Value& v) {
    Slot& s = slots_[size_t(item)];
    if (!s.touched) {
        s.saved = s.current = query(item);
        s.touched = true;
    }
    if (s.current == v) return;
    apply(item, v);
    s.current = v;
}

StateScope::Value StateScope::query(Item item) {
    Value v{};
    GLint i4[4] = {};
    GLfloat f4[4] = {};
    switch (item) {
    case kDepthTest: case kBlend: case kCullFaceOn: case kScissorTest: case kFramebufferSrgb: case kPolygonOffsetFill:
    case kDepthClamp:
        v[0] = glIsEnabled(capOf(item)) ? 1 : 0;
        break;
    case kDepthFunc: v[0] = queryInt(GL_DEPTH_FUNC); break;
    case kDepthMask: {
        GLboolean b = GL_TRUE;
        glGetBooleanv(GL_DEPTH_WRITEMASK, &b);
        v[0] = b ? 1 : 0;
        break;
    }
    case kClipControl: v[0] = queryInt(GL_CLIP_ORIGIN); v[1] = queryInt(GL_CLIP_DEPTH_MODE); break;
    case kBlendFunc:
        v[0] = queryInt(GL_BLEND_SRC_RGB); v[1] = queryInt(GL_BLEND_DST_RGB);
        v[2] = queryInt(GL_BLEND_SRC_ALPHA); v[3] = queryInt(GL_BLEND_DST_ALPHA);
        break;
    case kBlendEquation: v[0] = queryInt(GL_BLEND_EQUATION_RGB); v[1] = queryInt(GL_BLEND_EQUATION_ALPHA); break;
    case kCullFaceMode: v[0] = queryInt(GL_CULL_FACE_MODE); break;
    case kFrontFace: v[0] = queryInt(GL_FRONT_FACE); break;
    case kProgram: v[0] = queryInt(GL_CURRENT_PROGRAM); break;
    case kVertexArray: v[0] = queryInt(GL_VERTEX_ARRAY_BINDING); break;
    case kDrawFramebuffer: v[0] = queryInt(GL_DRAW_FRAMEBUFFER_BINDING); break;
    case kViewport:
    case kScissorBox:
        glGetIntegerv(item == kViewport ? GL_VIEWPORT : GL_SCISSOR_BOX, i4);
        for (int k = 0; k < 4; ++k) v[size_t(k)] = i4[k];
        break;
    case kClearColor:
        glGetFloatv(GL_COLOR_CLEAR_VALUE, f4);
        for (int k = 0; k < 4; ++k) v[size_t(k)] = f4[k];
        break;
    case kClearDepth: {
        GLdouble d = 0;
        glGetDoublev(GL_DEPTH_CLEAR_VALUE, &d);
        v[0] = d;
        break;
    }
    case kPolygonOffset:
        glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &f4[0]);
        glGetFloatv(GL_POLYGON_OFFSET_UNITS, &f4[1]);
        v[0] = f4[0];
        v[1] = f4[1];
        break;
    case kDrawIndirectBuffer: v[0] = queryInt(GL_DRAW_INDIRECT_BUFFER_BINDING); break;
    case kParameterBuffer: v[0] = queryInt(GL_PARAMETER_BUFFER_BINDING_ARB); break;
    case kItemCount: break;
    }
    return v;
}

void StateScope::apply(Item item, const Value& v) {
    auto e = [&](size_t k) { return GLenum(v[k]); };
    switch (item) {
    case kDepthTest: case kBlend: case kCullFaceOn: case kScissorTest: case kFramebufferSrgb: case kPolygonOffsetFill:
    case kDepthClamp:
        if (v[0] != 0) glEnable(capOf(item));
        else glDisable(capOf(item));
        break;
    case kDepthFunc: glDepthFunc(e(0)); break;
    case kDepthMask: glDepthMask(v[0] != 0 ? GL_TRUE : GL_FALSE); break;
    case kClipControl: glClipControl(e(0), e(1)); break;
    case kBlendFunc: glBlendFuncSeparate(e(0), e(1), e(2), e(3)); break;
    case kBlendEquation: glBlendEquationSeparate(e(0), e(1)); break;
    case kCullFaceMode: glCullFace(e(0)); break;
    case kFrontFace: glFrontFace(e(0)); break;
    case kProgram: glUseProgram(e(0)); break;
    case kVertexArray: glBindVertexArray(e(0)); break;
    case kDrawFramebuffer: glBindFramebuffer(GL_DRAW_FRAMEBUFFER, e(0)); break;
    case kViewport: glViewport(GLint(v[0]), GLint(v[1]), GLsizei(v[2]), GLsizei(v[3])); break;
    case kScissorBox: glScissor(GLint(v[0]), GLint(v[1]), GLsizei(v[2]), GLsizei(v[3])); break;
    case kClearColor: glClearColor(float(v[0]), float(v[1]), float(v[2]), float(v[3])); break;
    case kClearDepth: glClearDepth(v[0]); break;
    case kPolygonOffset: glPolygonOffset(float(v[0]), float(v[1])); break;
    case kDrawIndirectBuffer: glBindBuffer(GL_DRAW_INDIRECT_BUFFER, e(0)); break;
    case kParameterBuffer: glBindBuffer(GL_PARAMETER_BUFFER_ARB, e(0)); break;
    case kItemCount: break;
    }
}

void StateScope::enable(GLenum cap, bool on) {
    Item item = cap == GL_DEPTH_TEST ? kDepthTest
                : cap == GL_BLEND    ? kBlend
                : cap == GL_CULL_FACE ? kCullFaceOn
                : cap == GL_SCISSOR_TEST ? kScissorTest
                : cap == GL_POLYGON_OFFSET_FILL ? kPolygonOffsetFill
                : cap == GL_DEPTH_CLAMP ? kDepthClamp
                                         : kFramebufferSrgb;
    set(item, {on ? 1.0 : 0.0, 0, 0, 0});
}
void StateScope::depthFunc(GLenum f) { set(kDepthFunc, {double(f), 0, 0, 0}); }
void StateScope::depthMask(bool on) { set(kDepthMask, {on ? 1.0 : 0.0, 0, 0, 0}); }
void StateScope::clipControl(GLenum o, GLenum d) { set(kClipControl, {double(o), double(d), 0, 0}); }
void StateScope::blendFunc(GLenum a, GLenum b, GLenum c, GLenum d) {
    set(kBlendFunc, {double(a), double(b), double(c), double(d)});
}
void StateScope::blendEquation(GLenum m) { set(kBlendEquation, {double(m), double(m), 0, 0}); }
void StateScope::cullFace(GLenum m) { set(kCullFaceMode, {double(m), 0, 0, 0}); }
void StateScope::frontFace(GLenum m) { set(kFrontFace, {double(m), 0, 0, 0}); }
void StateScope::useProgram(GLuint p) { set(kProgram, {double(p), 0, 0, 0}); }
void StateScope::bindVertexArray(GLuint v) { set(kVertexArray, {double(v), 0, 0, 0}); }
void StateScope::bindDrawFramebuffer(GLuint f) { set(kDrawFramebuffer, {double(f), 0, 0, 0}); }
void StateScope::viewport(GLint x, GLint y, GLsizei w, GLsizei h) {
    set(kViewport, {double(x), double(y), double(w), double(h)});
}
void StateScope::scissor(GLint x, GLint y, GLsizei w, GLsizei h) {
    set(kScissorBox, {double(x), double(y), double(w), double(h)});
}
void StateScope::clearColor(float r, float g, float b, float a) {
    set(kClearColor, {double(r), double(g), double(b), double(a)});
}
void StateScope::clearDepth(double d) { set(kClearDepth, {d, 0, 0, 0}); }
void StateScope::polygonOffset(float factor, float units) { set(kPolygonOffset, {double(factor), double(units), 0, 0}); }
void StateScope::bindBuffer(GLenum target, GLuint b) {
    set(target == GL_DRAW_INDIRECT_BUFFER ? kDrawIndirectBuffer : kParameterBuffer, {double(b), 0, 0, 0});
}

} // namespace breach::gl
