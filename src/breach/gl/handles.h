// Move-only owners of GL object names: glDelete* runs in the destructor, so an early return leaks nothing.
#pragma once

#include "breach/gl/gl.h"

#include <utility>

namespace breach::gl {

template <void (*Delete)(GLuint)>
class Handle {
public:
    Handle() = default;
    explicit Handle(GLuint id) : id_(id) {}
    ~Handle() { reset(); }
    Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = std::exchange(o.id_, 0);
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;

    GLuint get() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset() {
        if (id_) Delete(id_);
        id_ = 0;
    }

private:
    GLuint id_ = 0;
};

namespace detail {
inline void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
inline void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void deleteRenderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void deleteProgram(GLuint id) { glDeleteProgram(id); }
inline void deleteShader(GLuint id) { glDeleteShader(id); }
inline void deleteQuery(GLuint id) { glDeleteQueries(1, &id); }
inline void deleteSampler(GLuint id) { glDeleteSamplers(1, &id); }
} // namespace detail

using Buffer = Handle<detail::deleteBuffer>;
using VertexArray = Handle<detail::deleteVertexArray>;
using Texture = Handle<detail::deleteTexture>;
using Framebuffer = Handle<detail::deleteFramebuffer>;
using Renderbuffer = Handle<detail::deleteRenderbuffer>;
using Program = Handle<detail::deleteProgram>;
using Shader = Handle<detail::deleteShader>;
using Query = Handle<detail::deleteQuery>;
using Sampler = Handle<detail::deleteSampler>;

inline Buffer createBuffer() { GLuint id = 0; glCreateBuffers(1, &id); return Buffer(id); }
inline VertexArray createVertexArray() { GLuint id = 0; glCreateVertexArrays(1, &id); return VertexArray(id); }
inline Texture createTexture(GLenum target) { GLuint id = 0; glCreateTextures(target, 1, &id); return Texture(id); }
// A sampler for texelFetch of a depth texture (the light grid's tile bounds, the Hi-Z pyramid's level 0): texelFetch
// ignores filtering, but a depth texture read through a sampler2D must not compare.
inline Sampler createDepthFetchSampler() {
    GLuint id = 0;
    glCreateSamplers(1, &id);
    glSamplerParameteri(id, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    glSamplerParameteri(id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glSamplerParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return Sampler(id);
}
inline Framebuffer createFramebuffer() { GLuint id = 0; glCreateFramebuffers(1, &id); return Framebuffer(id); }
inline Query createQuery(GLenum target) { GLuint id = 0; glCreateQueries(target, 1, &id); return Query(id); }

// Fence sync objects are pointers, not names.
class Fence {
public:
    Fence() = default;
    ~Fence() { reset(); }
    Fence(Fence&& o) noexcept : sync_(std::exchange(o.sync_, nullptr)) {}
    Fence& operator=(Fence&& o) noexcept {
        if (this != &o) { reset(); sync_ = std::exchange(o.sync_, nullptr); }
        return *this;
    }
    Fence(const Fence&) = delete;
    Fence& operator=(const Fence&) = delete;
    void insert() { reset(); sync_ = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0); }
    GLsync get() const { return sync_; }
    void reset() { if (sync_) glDeleteSync(sync_); sync_ = nullptr; }
private:
    GLsync sync_ = nullptr;
};

} // namespace breach::gl
