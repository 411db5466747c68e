// A small UBO holding one std140 struct, updated whole with glNamedBufferSubData and bound at a fixed point.
#pragma once

#include "breach/gl/handles.h"

namespace breach {

template <class T>
class UniformBuffer {
public:
    void create() {
        buffer_ = gl::createBuffer();
        glNamedBufferStorage(buffer_.get(), sizeof(T), nullptr, GL_DYNAMIC_STORAGE_BIT);
    }
    void write(const T& data) { glNamedBufferSubData(buffer_.get(), 0, sizeof(T), &data); }
    void bind(GLuint binding) const { glBindBufferBase(GL_UNIFORM_BUFFER, binding, buffer_.get()); }
    explicit operator bool() const { return bool(buffer_); }

private:
    gl::Buffer buffer_;
};

} // namespace breach
