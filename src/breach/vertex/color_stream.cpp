// COLOR_0 streams of the mesh pool: the per-mesh format choice, the words, their decode.
#include "breach/vertex/color_stream.h"
#include "breach/vertex/float_bits.h"

#include "shared/constants.h"

#include <cmath>
#include <cstring>

static_assert(uint32_t(breach::ColorFormat::None) == breach::gpu::kColorNone, "ColorFormat::None == kColorNone");
static_assert(uint32_t(breach::ColorFormat::Unorm8) == breach::gpu::kColorUnorm8, "ColorFormat::Unorm8 == kColorUnorm8");
static_assert(uint32_t(breach::ColorFormat::Unorm16) == breach::gpu::kColorUnorm16, "ColorFormat::Unorm16 == kColorUnorm16");
static_assert(uint32_t(breach::ColorFormat::Float4) == breach::gpu::kColorFloat4, "ColorFormat::Float4 == kColorFloat4");

namespace breach {

namespace {

// The nearest code of a component in [0, 1] (NaN and out-of-range values clamp; the chooser never sends them).
uint32_t unormCode(float c, float scale) {
    const float clamped = c >= 0.0f ? (c <= 1.0f ? c : 1.0f) : 0.0f;
    return uint32_t(std::nearbyint(double(clamped) * double(scale)));
}

// float(q) / scale: correctly rounded division, as GLSL's unpackUnorm (f / 255.0, f / 65535.0).
float unormValue(uint32_t q, float scale) { return float(q) / scale; }

bool onUnorm8Grid(float c) { return c >= 0.0f && c <= 1.0f && unormValue(unormCode(c, 255.0f), 255.0f) == c; }

} // namespace

ColorFormat chooseColorFormat(const Mesh& mesh, VertexFormat format) {
    if (!mesh.hasColors()) return ColorFormat::None;
    bool unorm8 = true, unit = true;
    for (const glm::vec4& c : mesh.colors)
        for (int k = 0; k < 4; ++k) {
            unorm8 = unorm8 && onUnorm8Grid(c[k]);
            unit = unit && c[k] >= 0.0f && c[k] <= 1.0f;
        }
    if (unorm8) return ColorFormat::Unorm8;
    if (unit && format == VertexFormat::Packed) return ColorFormat::Unorm16;
    return ColorFormat::Float4;
}

void appendColors(const Mesh& mesh, ColorFormat format, std::vector<uint32_t>& out) {
    if (format == ColorFormat::None) return;
    const size_t n = mesh.positions.size(); // one entry per vertex: the shader never reads past the stream
    out.reserve(out.size() + n * colorWordsPerVertex(format));
    for (size_t i = 0; i < n; ++i) {
        const glm::vec4 c = i < mesh.colors.size() ? mesh.colors[i] : glm::vec4(1.0f);
        switch (format) {
        case ColorFormat::Unorm8:
            out.push_back(unormCode(c.r, 255.0f) | unormCode(c.g, 255.0f) << 8 | unormCode(c.b, 255.0f) << 16 |
                          unormCode(c.a, 255.0f) << 24);
            break;
        case ColorFormat::Unorm16:
            out.push_back(unormCode(c.r, 65535.0f) | unormCode(c.g, 65535.0f) << 16);
            out.push_back(unormCode(c.b, 65535.0f) | unormCode(c.a, 65535.0f) << 16);
            break;
        default:
            for (int k = 0; k < 4; ++k) out.push_back(floatBits(c[k]));
            break;
        }
    }
}

glm::vec4 decodeColor(ColorFormat format, const uint32_t* w) {
    switch (format) {
    case ColorFormat::Unorm8:
        return {unormValue(w[0] & 0xFFu, 255.0f), unormValue((w[0] >> 8) & 0xFFu, 255.0f),
                unormValue((w[0] >> 16) & 0xFFu, 255.0f), unormValue(w[0] >> 24, 255.0f)};
    case ColorFormat::Unorm16:
        return {unormValue(w[0] & 0xFFFFu, 65535.0f), unormValue(w[0] >> 16, 65535.0f),
                unormValue(w[1] & 0xFFFFu, 65535.0f), unormValue(w[1] >> 16, 65535.0f)};
    case ColorFormat::Float4: return {bitsFloat(w[0]), bitsFloat(w[1]), bitsFloat(w[2]), bitsFloat(w[3])};
    default: return glm::vec4(1.0f);
    }
}

std::string checkColorWords(const Mesh& mesh, ColorFormat format, const Bytes& words) {
    if (mesh.hasColors() != (format != ColorFormat::None))
        return std::string("color format: ") + (mesh.hasColors() ? "none for a mesh with colours"
                                                                  : "a colour stream for a mesh without colours");
    const size_t n = mesh.positions.size(), per = colorWordsPerVertex(format);
    if (words.size() != n * per * 4)
        return "color words: " + std::to_string(words.size()) + " bytes, not the " + std::to_string(n * per * 4) +
               " of " + std::to_string(n) + " vertices";
    std::vector<uint32_t> w(per);
    for (size_t i = 0; i < n && per; ++i) {
        std::memcpy(w.data(), words.data() + i * per * 4, per * 4);
        const glm::vec4 d = decodeColor(format, w.data());
        for (int k = 0; k < 4; ++k) {
            const float c = mesh.colors[i][k];
            const bool ok = format == ColorFormat::Unorm16 ? std::fabs(double(d[k]) - double(c)) <= 0.5 / 65535.0 + 1e-7
                                                           : floatBits(d[k]) == floatBits(c);
            if (!ok) return "color words: vertex " + std::to_string(i) + "'s colour is not the mesh's";
        }
    }
    return {};
}

} // namespace breach
