// Loads GL entry points for the current context and counts every GL call made through them.
// glad is generated with --debug, so each entry point runs a pre-call hook: the per-frame GL call count is a
// product metric here (an indirect frame must not issue more calls as the object count grows).
#pragma once

#include "breach/gl/gl.h"

#include <cstdint>
#include <set>
#include <string>
#include <vector>

namespace breach::gl {

// Loads entry points through getProc; false when GL 4.5 core is not there.
bool loadGL(GLADloadfunc getProc, std::string& why);

// GL calls made so far through the loader (monotonic, this thread's context).
uint64_t callCount();

// Per-call CPU time: while on, the loader's hooks time every GL call (steady_clock before and after, ~2 clock reads
// a call added to what is measured) and add it to that entry point's total. Off by default; the benchmark turns
// it on for its gl-profile rows. callProfile() lists the entry points called since resetCallProfile().
struct CallTime {
    std::string name;
    uint64_t calls = 0;
    double ns = 0.0;
};
void setCallProfiling(bool on);
void resetCallProfile();
std::vector<CallTime> callProfile(); // most time first

struct ContextInfo {
    std::string version, renderer, vendor, glsl;
    int major = 0, minor = 0;
    std::set<std::string> extensions;
    bool has(const std::string& ext) const { return extensions.count(ext) != 0; }
    // Mesa's software rasterisers (llvmpipe, softpipe): the GL "GPU" is this machine's CPU.
    bool software() const {
        return renderer.find("llvmpipe") != std::string::npos || renderer.find("softpipe") != std::string::npos;
    }
};
ContextInfo queryContextInfo();

} // namespace breach::gl
