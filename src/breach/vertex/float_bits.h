// A float's bits as a pool word and back (what GLSL's floatBitsToUint / uintBitsToFloat do), for the vertex streams.
#pragma once

#include <cstdint>
#include <cstring>

namespace breach {

inline uint32_t floatBits(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

inline float bitsFloat(uint32_t u) {
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}

} // namespace breach
