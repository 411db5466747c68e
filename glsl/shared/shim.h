// Lets one struct definition compile as GLSL and as C++ (glm types): the GPU data layout has one source.
#pragma once
#ifdef BREACH_GLSL
#define BREACH_NAMESPACE_BEGIN
#define BREACH_NAMESPACE_END
#define BREACH_CONST const
#else
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#define BREACH_NAMESPACE_BEGIN namespace breach::gpu { \
    using vec2 = glm::vec2; using vec3 = glm::vec3; using vec4 = glm::vec4; using mat4 = glm::mat4; \
    using uvec4 = glm::uvec4; using ivec4 = glm::ivec4; using uint = uint32_t;
#define BREACH_NAMESPACE_END }
#define BREACH_CONST constexpr
#endif
