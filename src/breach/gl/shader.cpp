// Shader preprocessing (#include, defines) and program building with readable error logs.
#include "breach/gl/shader.h"

#include <chrono>

#include "breach/gl/shader_sources.h"

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

namespace breach::gl {

std::optional<std::string> shaderSource(const std::string& path) {
    if (const char* dir = std::getenv("BREACH_GLSL_DIR"); dir && *dir) {
        std::ifstream in(std::string(dir) + "/" + path, std::ios::binary);
        if (in) {
            std::ostringstream ss;
            ss << in.rdbuf();
            return ss.str();
        }
    }
    for (const EmbeddedShader* s = kEmbeddedShaders; s->path; ++s)
        if (path == s->path) return std::string(s->text);
    return std::nullopt;
}

namespace {
// Every file is included once (they all carry #pragma once, which GLSL ignores), so `seen` doubles as the guard.
bool expand(const std::string& path, std::set<std::string>& stack, std::set<std::string>& seen, std::string& out,
            std::string& why) {
    if (stack.count(path)) {
        why = path + ": #include cycle";
        return false;
    }
    if (!seen.insert(path).second) return true;
    auto src = shaderSource(path);
    if (!src) {
        why = path + ": shader file not found";
        return false;
    }
    stack.insert(path);
    std::istringstream in(*src);
    std::string line;
    int lineNo = 0;
    // Includes are relative to glsl/ (not to the including file) so that glsl/shared/*.h reads the same from C++.
    while (std::getline(in, line)) {
        ++lineNo;
        size_t p = line.find_first_not_of(" \t");
        if (p != std::string::npos && line.compare(p, 8, "#include") == 0) {
            // <...> includes belong to the C++ side of the shared headers (inside #ifndef BREACH_GLSL).
            if (line.find('<', p) != std::string::npos && line.find('"', p) == std::string::npos) continue;
            size_t a = line.find('"', p), b = line.rfind('"');
            if (a == std::string::npos || b <= a) {
                why = path + ":" + std::to_string(lineNo) + ": malformed #include";
                return false;
            }
            if (!expand(line.substr(a + 1, b - a - 1), stack, seen, out, why)) return false;
            continue;
        }
        // C++ include guards and pragmas of the shared headers mean nothing to GLSL.
        if (p != std::string::npos && line.compare(p, 12, "#pragma once") == 0) continue;
        out += line;
        out += '\n';
    }
    stack.erase(path);
    return true;
}
} // namespace

bool preprocessShader(const std::string& path, const std::vector<std::pair<std::string, std::string>>& defines,
                      std::string& out, std::string& why) {
    std::string body;
    std::set<std::string> stack, seen;
    if (!expand(path, stack, seen, body, why)) return false;
    // #version must stay first; defines go right after it.
    size_t v = body.find("#version");
    if (v == std::string::npos) {
        why = path + ": no #version line";
        return false;
    }
    size_t eol = body.find('\n', v);
    std::string head = body.substr(0, eol + 1), rest = body.substr(eol + 1);
    out = head + "#define BREACH_GLSL 1\n";
    for (auto& [k, val] : defines) out += "#define " + k + " " + val + "\n";
    out += "#line 2\n" + rest;
    return true;
}

namespace {
thread_local double buildMs = 0; // programBuildMs: a steady clock, so gl/ needs nothing from profile/

// Adds the lifetime of the object to buildMs.
struct BuildClock {
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    ~BuildClock() { buildMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(); }
};
} // namespace

double programBuildMs() { return buildMs; }

Program buildProgram(const std::vector<ShaderStage>& stages,
                     const std::vector<std::pair<std::string, std::string>>& defines, std::string& why) {
    const BuildClock clock;
    Program program(glCreateProgram());
    std::vector<Shader> shaders;
    for (const ShaderStage& st : stages) {
        std::string src;
        if (!preprocessShader(st.path, defines, src, why)) return Program();
        Shader sh(glCreateShader(st.type));
        const char* text = src.c_str();
        glShaderSource(sh.get(), 1, &text, nullptr);
        glCompileShader(sh.get());
        GLint ok = 0;
        glGetShaderiv(sh.get(), GL_COMPILE_STATUS, &ok);
        if (!ok) {
            GLint len = 0;
            glGetShaderiv(sh.get(), GL_INFO_LOG_LENGTH, &len);
            std::string log(size_t(len > 0 ? len : 1), '\0');
            glGetShaderInfoLog(sh.get(), len, nullptr, log.data());
            why = st.path + ": compile failed: " + log.c_str();
            return Program();
        }
        glAttachShader(program.get(), sh.get());
        shaders.push_back(std::move(sh));
    }
    glLinkProgram(program.get());
    GLint ok = 0;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    for (auto& sh : shaders) glDetachShader(program.get(), sh.get());
    if (!ok) {
        GLint len = 0;
        glGetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &len);
        std::string log(size_t(len > 0 ? len : 1), '\0');
        glGetProgramInfoLog(program.get(), len, nullptr, log.data());
        why = stages.front().path + ": link failed: " + log.c_str();
        return Program();
    }
    return program;
}

} // namespace breach::gl
