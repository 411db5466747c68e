// Shader text by path relative to glsl/: the embedded copy, or the file under $BREACH_GLSL_DIR when that is set.
#pragma once

#include <optional>
#include <string>

namespace breach::gl {

struct EmbeddedShader {
    const char* path;
    const char* text;
};
extern const EmbeddedShader kEmbeddedShaders[]; // terminated by {nullptr, nullptr}

std::optional<std::string> shaderSource(const std::string& path);

} // namespace breach::gl
