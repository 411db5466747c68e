// Builds GL programs from glsl/ files, resolving #include itself (core GLSL has none) and prepending #defines.
#pragma once

#include "breach/gl/handles.h"

#include <string>
#include <utility>
#include <vector>

namespace breach::gl {

struct ShaderStage {
    GLenum type;        // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER
    std::string path;   // relative to glsl/, e.g. "direct.vert"
};

// Source with includes expanded and defines inserted after #version; false + why on a missing file or a cycle.
bool preprocessShader(const std::string& path, const std::vector<std::pair<std::string, std::string>>& defines,
                      std::string& out, std::string& why);

// Milliseconds this thread has spent in buildProgram so far (preprocess, compile, link, status queries), for the
// startup report: the difference across Renderer::init is its shader build. Drivers that compile lazily (llvmpipe
// JITs variants at first draw) do part of the work later, in the first frame.
double programBuildMs();

// Compiles and links; on failure returns an empty Program and why holds the info log with the file name.
Program buildProgram(const std::vector<ShaderStage>& stages,
                     const std::vector<std::pair<std::string, std::string>>& defines, std::string& why);

} // namespace breach::gl
