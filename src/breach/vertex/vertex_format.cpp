// Vertex packing for the mesh pool: octahedral normals, per-mesh UV streams, and the word layouts
// vertex_fetch.glsl reads.
#include "breach/vertex/vertex_format.h"
#include "breach/vertex/float_bits.h"

#include "breach/vertex/color_stream.h"

#include "shared/constants.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

static_assert(uint32_t(breach::UvFormat::None) == breach::gpu::kUvNone, "UvFormat::None == kUvNone");
static_assert(uint32_t(breach::UvFormat::Unorm16) == breach::gpu::kUvUnorm16, "UvFormat::Unorm16 == kUvUnorm16");
static_assert(uint32_t(breach::UvFormat::Float2) == breach::gpu::kUvFloat2, "UvFormat::Float2 == kUvFloat2");

namespace breach {

namespace {

uint16_t floatToHalf(float f) {
    const uint32_t x = floatBits(f);
    const uint32_t sign = (x >> 16) & 0x8000u;
    const uint32_t a = x & 0x7FFFFFFFu;
    if (a > 0x7F800000u) return uint16_t(sign | 0x7E00u);  // NaN stays NaN (quiet)
    if (a >= 0x477FF000u) return uint16_t(sign | 0x7C00u); // >= 65520 rounds to inf (65504 is the largest half)
    if (a < 0x38800000u) {
        // Below 2^-14: a half subnormal counts units of 2^-24. The scaling is exact, nearbyint rounds to even;
        // 1024 units is the smallest normal half, whose encoding is the same number.
        float units = std::nearbyint(bitsFloat(a) * 16777216.0f);
        return uint16_t(sign | uint32_t(units));
    }
    uint32_t h = (((a >> 23) - 112u) << 10) | ((a >> 13) & 0x3FFu);
    const uint32_t rest = a & 0x1FFFu;
    if (rest > 0x1000u || (rest == 0x1000u && (h & 1u))) ++h; // a carry into the exponent is still correct
    return uint16_t(sign | h);
}

float halfToFloat(uint16_t h) {
    const uint32_t sign = uint32_t(h & 0x8000u) << 16;
    const uint32_t e = (h >> 10) & 0x1Fu, m = h & 0x3FFu;
    if (e == 0) {
        float v = std::ldexp(float(m), -24);
        return sign ? -v : v;
    }
    if (e == 31) return bitsFloat(sign | 0x7F800000u | (m << 13));
    return bitsFloat(sign | ((e + 112u) << 23) | (m << 13));
}

uint32_t packSnorm2(int x, int y) { return (uint32_t(uint16_t(int16_t(x)))) | (uint32_t(uint16_t(int16_t(y))) << 16); }

float signNotZero(float v) { return v >= 0.0f ? 1.0f : -1.0f; }

// offset + float(code) * step, as fetchUv in vertex_fetch.glsl. The product is exact (step is a power of two) and
// so is the sum for every code the encoder writes (see chooseUvEncoding), so fusing into an fma changes nothing.
float decodeUvAxis(uint32_t code, float offset, float step) { return offset + float(code) * step; }

// The code whose decode is nearest to u: the rounded quotient and its two neighbours, judged by their decode.
uint32_t encodeUvAxis(float u, float offset, float step) {
    if (!(step > 0.0f)) return 0; // a flat axis: offset is every value
    const double q = std::nearbyint((double(u) - double(offset)) / double(step));
    const int q0 = int(std::clamp(q, 0.0, 65535.0));
    uint32_t best = uint32_t(q0);
    float bestErr = std::fabs(decodeUvAxis(best, offset, step) - u);
    for (int c : {q0 - 1, q0 + 1}) {
        if (c < 0 || c > 65535) continue;
        const float err = std::fabs(decodeUvAxis(uint32_t(c), offset, step) - u);
        if (err < bestErr) {
            bestErr = err;
            best = uint32_t(c);
        }
    }
    return best;
}

} // namespace

bool parseVertexFormat(const std::string& name, VertexFormat& out) {
    if (name == "packed") out = VertexFormat::Packed;
    else if (name == "float32") out = VertexFormat::Float32;
    else return false;
    return true;
}

const char* vertexFormatName(VertexFormat format) {
    return format == VertexFormat::Packed ? "packed" : "float32";
}

VertexLayout VertexLayout::make(VertexFormat format, bool hasUv, bool hasUv1, bool hasColor) {
    VertexLayout l;
    l.format = format;
    l.hasUv = hasUv;
    l.hasUv1 = hasUv1;
    l.hasColor = hasColor;
    l.strideWords = format == VertexFormat::Packed ? 4u : 6u;
    return l;
}

VertexLayout VertexLayout::forScene(const Scene& scene, VertexFormat format) {
    bool uv = std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return m.hasUvs(); });
    bool uv1 = std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return m.hasUvs1(); });
    bool color = std::any_of(scene.meshes.begin(), scene.meshes.end(), [](const Mesh& m) { return m.hasColors(); });
    return make(format, uv, uv1, color);
}

std::vector<std::pair<std::string, std::string>> VertexLayout::shaderDefines() const {
    return {{"VERTEX_STRIDE", std::to_string(strideWords)},
            {"VERTEX_PACKED", format == VertexFormat::Packed ? "1" : "0"},
            {"VERTEX_HAS_UV", hasUv ? "1" : "0"},
            {"VERTEX_HAS_UV1", hasUv1 ? "1" : "0"},
            {"VERTEX_HAS_COLOR", hasColor ? "1" : "0"}};
}

namespace {

UvEncoding chooseUvStreamEncoding(const std::vector<glm::vec2>& uvs, VertexFormat format, float texelsPerUv) {
    UvEncoding e;
    if (uvs.empty()) return e;
    e.format = UvFormat::Float2;
    if (format != VertexFormat::Packed) return e;
    glm::vec2 lo(std::numeric_limits<float>::infinity()), hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec2& t : uvs) {
        if (!std::isfinite(t.x) || !std::isfinite(t.y)) return e; // float keeps them as they are
        lo = glm::min(lo, t);
        hi = glm::max(hi, t);
    }
    // Per axis a power-of-two step and an offset on the step's grid, at most twice the smallest step 16 bits allow.
    // Every decode offset + code * step is then a multiple of step, and the encoder's nearest one (within step / 2
    // of the UV) is a float: it is the UV itself where the UV's ulp is >= step, and needs no bits below step where
    // it is finer. So the float decode is exact arithmetic on CPU and GPU alike, and UVs on the grid (integers,
    // texel corners of power-of-two textures) decode to themselves.
    glm::vec2 offset, step;
    for (int a = 0; a < 2; ++a) {
        const double lowest = double(lo[a]), range = double(hi[a]) - lowest;
        double s = kMinUvStep;
        while (s * 65535.0 < range) s *= 2.0;
        double off = std::floor(lowest / s) * s;
        if (double(hi[a]) - off > s * 65535.0) { // the grid-aligned offset cost the top code
            s *= 2.0;
            off = std::floor(lowest / s) * s;
        }
        offset[a] = float(off); // exact: lo itself when its ulp is >= s, else lo cut to fewer significant bits
        step[a] = float(s);
    }
    const float texels = texelsPerUv > kMinTexelsPerUv ? texelsPerUv : kMinTexelsPerUv; // NaN too
    if (!(std::max(step.x, step.y) * 0.5f * texels <= kUvMaxErrorTexels)) return e;
    e.format = UvFormat::Unorm16;
    e.offset = offset;
    e.step = step;
    return e;
}

void appendUvStream(const std::vector<glm::vec2>& uvs, size_t n, const UvEncoding& encoding, std::vector<uint32_t>& out) {
    if (encoding.format == UvFormat::None) return;
    // One entry per vertex, so the shader never reads past the stream (Mesh promises uvs.size() == positions.size()).
    out.reserve(out.size() + n * encoding.wordsPerVertex());
    for (size_t i = 0; i < n; ++i) {
        const glm::vec2 t = i < uvs.size() ? uvs[i] : glm::vec2(0.0f);
        if (encoding.format == UvFormat::Unorm16) {
            out.push_back(encodeUvAxis(t.x, encoding.offset.x, encoding.step.x) |
                          (encodeUvAxis(t.y, encoding.offset.y, encoding.step.y) << 16));
        } else {
            out.push_back(floatBits(t.x));
            out.push_back(floatBits(t.y));
        }
    }
}

} // namespace

UvEncoding chooseUvEncoding(const Mesh& mesh, VertexFormat format, float texelsPerUv) {
    return chooseUvStreamEncoding(mesh.uvs, format, texelsPerUv);
}

UvEncoding chooseUv1Encoding(const Mesh& mesh, VertexFormat format, float texelsPerUv) {
    return chooseUvStreamEncoding(mesh.uvs1, format, texelsPerUv);
}

PoolBytes poolBytes(const Scene& scene, VertexFormat format) {
    const VertexLayout layout = VertexLayout::forScene(scene, format);
    const std::vector<float> texels = meshTexelsPerUv(scene), texels1 = meshTexelsPerUv1(scene);
    PoolBytes b;
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const Mesh& m = scene.meshes[i];
        const uint64_t n = m.positions.size();
        b.vertices += n;
        b.vertexBytes += n * layout.strideWords * 4;
        if (layout.hasUv) b.uvBytes += n * chooseUvEncoding(m, format, texels[i]).wordsPerVertex() * 4;
        if (layout.hasUv1) b.uvBytes += n * chooseUv1Encoding(m, format, texels1[i]).wordsPerVertex() * 4;
        if (layout.hasColor) b.uvBytes += n * colorWordsPerVertex(chooseColorFormat(m, format)) * 4;
        b.indexBytes += uint64_t(m.indices.size()) * 4;
        for (const MeshLod& l : m.lods) b.indexBytes += uint64_t(l.indices.size()) * 4;
    }
    return b;
}

std::vector<float> meshTexelsPerUv(const Scene& scene) {
    std::vector<float> out(scene.meshes.size(), 0.0f);
    for (const Object& o : scene.objects) {
        if (o.mesh >= scene.meshes.size() || o.material >= scene.materials.size()) continue;
        if (!scene.meshes[o.mesh].hasUvs()) continue;
        const int tex = scene.materials[o.material].baseColorTexture;
        if (tex < 0 || size_t(tex) >= scene.textures.size()) continue;
        const Texture& t = scene.textures[size_t(tex)];
        out[o.mesh] = std::max(out[o.mesh], float(std::max(t.width, t.height)));
    }
    return out;
}

std::vector<float> meshTexelsPerUv1(const Scene& scene) {
    std::vector<float> out(scene.meshes.size(), 0.0f);
    for (const Object& o : scene.objects) {
        if (o.mesh >= scene.meshes.size() || o.material >= scene.materials.size()) continue;
        const Material& m = scene.materials[o.material];
        for (size_t k = 0; k < kTextureSlotCount; ++k) {
            const int tex = m.slotTexture(TextureSlot(k));
            if (m.texCoords[k] != 1 || tex < 0 || size_t(tex) >= scene.textures.size()) continue;
            const Texture& t = scene.textures[size_t(tex)];
            out[o.mesh] = std::max(out[o.mesh], float(std::max(t.width, t.height)));
        }
    }
    return out;
}

void appendUvs(const Mesh& mesh, const UvEncoding& encoding, std::vector<uint32_t>& out) {
    appendUvStream(mesh.uvs, mesh.positions.size(), encoding, out);
}

void appendUvs1(const Mesh& mesh, const UvEncoding& encoding, std::vector<uint32_t>& out) {
    appendUvStream(mesh.uvs1, mesh.positions.size(), encoding, out);
}

glm::vec2 decodeUv(const UvEncoding& encoding, const uint32_t* w) {
    switch (encoding.format) {
    case UvFormat::Unorm16:
        return {decodeUvAxis(w[0] & 0xFFFFu, encoding.offset.x, encoding.step.x),
                decodeUvAxis(w[0] >> 16, encoding.offset.y, encoding.step.y)};
    case UvFormat::Float2: return {bitsFloat(w[0]), bitsFloat(w[1])};
    default: return glm::vec2(0.0f);
    }
}

glm::vec3 decodeOctahedral(uint32_t word) {
    // Mirrors vertex_fetch.glsl operation for operation (it is `precise` there, so no reassociation or fma):
    // unpackSnorm2x16, fold the lower hemisphere, then normalize as x * (1 / sqrt(dot(x, x))).
    const float ex = std::clamp(float(int16_t(word & 0xFFFFu)) / 32767.0f, -1.0f, 1.0f);
    const float ey = std::clamp(float(int16_t(word >> 16)) / 32767.0f, -1.0f, 1.0f);
    float x = ex, y = ey;
    const float z = 1.0f - std::fabs(ex) - std::fabs(ey);
    const float t = std::max(-z, 0.0f);
    x += x >= 0.0f ? -t : t;
    y += y >= 0.0f ? -t : t;
    const float len2 = x * x + y * y + z * z;
    const float inv = 1.0f / std::sqrt(len2);
    return {x * inv, y * inv, z * inv};
}

uint32_t encodeOctahedral(glm::vec3 n) {
    float l1 = std::fabs(n.x) + std::fabs(n.y) + std::fabs(n.z);
    if (!(l1 > 0.0f) || !std::isfinite(l1)) {
        n = glm::vec3(0.0f, 0.0f, 1.0f);
        l1 = 1.0f;
    }
    float px = n.x / l1, py = n.y / l1;
    if (n.z < 0.0f) {
        const float fx = (1.0f - std::fabs(py)) * signNotZero(px);
        const float fy = (1.0f - std::fabs(px)) * signNotZero(py);
        px = fx;
        py = fy;
    }
    // Rounding each coordinate alone is up to ~2x worse in angle than the best code among the 4 neighbours
    // (Cigolle et al. 2014, "precise" variant), so judge the candidates by their actual decode.
    const glm::dvec3 target = glm::normalize(glm::dvec3(n));
    const int x0 = int(std::floor(std::clamp(px, -1.0f, 1.0f) * 32767.0f));
    const int y0 = int(std::floor(std::clamp(py, -1.0f, 1.0f) * 32767.0f));
    uint32_t best = 0;
    double bestDot = -2.0;
    for (int dy = 0; dy <= 1; ++dy)
        for (int dx = 0; dx <= 1; ++dx) {
            const uint32_t w = packSnorm2(std::clamp(x0 + dx, -32767, 32767), std::clamp(y0 + dy, -32767, 32767));
            // Normalized in double: the float decode's length is off by ~1e-7, which would swamp the
            // 1 - cos(angle) ~ 1e-9 differences between candidates.
            const double d = glm::dot(glm::normalize(glm::dvec3(decodeOctahedral(w))), target);
            if (d > bestDot) {
                bestDot = d;
                best = w;
            }
        }
    return best;
}

uint32_t packHalf2(glm::vec2 v) { return uint32_t(floatToHalf(v.x)) | (uint32_t(floatToHalf(v.y)) << 16); }

glm::vec2 unpackHalf2(uint32_t word) {
    return {halfToFloat(uint16_t(word & 0xFFFFu)), halfToFloat(uint16_t(word >> 16))};
}

uint32_t packUnorm2(glm::vec2 v) {
    auto q = [](float f) { return uint32_t(std::nearbyint(std::clamp(f, 0.0f, 1.0f) * 65535.0f)); };
    return q(v.x) | (q(v.y) << 16);
}

glm::vec2 unpackUnorm2(uint32_t word) {
    return {float(word & 0xFFFFu) / 65535.0f, float(word >> 16) / 65535.0f};
}

void appendVertices(const Mesh& mesh, const VertexLayout& layout, std::vector<uint32_t>& out) {
    const size_t n = mesh.positions.size();
    out.reserve(out.size() + n * layout.strideWords);
    const bool normals = mesh.normals.size() == n;
    for (size_t i = 0; i < n; ++i) {
        const glm::vec3& p = mesh.positions[i];
        const glm::vec3 nrm = normals ? mesh.normals[i] : glm::vec3(0.0f, 0.0f, 1.0f);
        out.push_back(floatBits(p.x));
        out.push_back(floatBits(p.y));
        out.push_back(floatBits(p.z));
        if (layout.format == VertexFormat::Packed) {
            out.push_back(encodeOctahedral(nrm));
        } else {
            out.push_back(floatBits(nrm.x));
            out.push_back(floatBits(nrm.y));
            out.push_back(floatBits(nrm.z));
        }
    }
}

namespace {

Bytes wordBytes(const std::vector<uint32_t>& words) {
    std::vector<uint8_t> b(words.size() * 4);
    if (!b.empty()) std::memcpy(b.data(), words.data(), b.size()); // little-endian host (docs/package.md)
    return Bytes(std::move(b));
}

uint32_t wordAt(const Bytes& b, size_t i) {
    uint32_t w;
    std::memcpy(&w, b.data() + i * 4, 4);
    return w;
}

bool isPowerOfTwo(float f) {
    int e = 0;
    return std::isfinite(f) && f > 0.0f && std::frexp(f, &e) == 0.5f;
}

} // namespace

PoolVertices encodePoolVertices(const Mesh& mesh, const VertexLayout& layout, float texelsPerUv, float texelsPerUv1) {
    PoolVertices p;
    p.format = layout.format;
    p.uv = layout.hasUv ? chooseUvEncoding(mesh, layout.format, texelsPerUv) : UvEncoding{};
    p.uv1 = layout.hasUv1 ? chooseUv1Encoding(mesh, layout.format, texelsPerUv1) : UvEncoding{};
    p.color = layout.hasColor ? chooseColorFormat(mesh, layout.format) : ColorFormat::None;
    std::vector<uint32_t> words;
    appendVertices(mesh, layout, words);
    p.vertexWords = wordBytes(words);
    words.clear();
    appendUvs(mesh, p.uv, words);
    p.uvWords = wordBytes(words);
    words.clear();
    appendUvs1(mesh, p.uv1, words);
    p.uv1Words = wordBytes(words);
    words.clear();
    appendColors(mesh, p.color, words);
    p.colorWords = wordBytes(words);
    return p;
}

void encodePoolVertices(Scene& scene, VertexFormat format) {
    const VertexLayout layout = VertexLayout::forScene(scene, format);
    const std::vector<float> texels = meshTexelsPerUv(scene), texels1 = meshTexelsPerUv1(scene);
    for (size_t i = 0; i < scene.meshes.size(); ++i)
        scene.meshes[i].poolVertices = encodePoolVertices(scene.meshes[i], layout, texels[i], texels1[i]);
}

bool poolVerticesFit(const Mesh& mesh, const VertexLayout& layout) {
    return mesh.poolVertices && mesh.poolVertices->format == layout.format &&
           (layout.hasUv || mesh.poolVertices->uv.format == UvFormat::None) &&
           (layout.hasUv1 || mesh.poolVertices->uv1.format == UvFormat::None) &&
           (layout.hasColor || mesh.poolVertices->color == ColorFormat::None);
}

namespace {

// One UV stream's format, size and decode parameters (`what`: "uv" or "uv1", the messages' prefix); "" when right.
std::string checkUvLayout(const std::vector<glm::vec2>& uvs, size_t n, const UvEncoding& e, const Bytes& words,
                          const std::string& what) {
    const bool has = !uvs.empty();
    if (has != (e.format != UvFormat::None))
        return what + " format: " + (has ? "none for a mesh with UVs" : "a UV stream for a mesh without UVs");
    if (words.size() != n * e.wordsPerVertex() * 4)
        return what + " words: " + std::to_string(words.size()) + " bytes, not the " +
               std::to_string(n * e.wordsPerVertex() * 4) + " of " + std::to_string(n) + " vertices";
    if (e.format == UvFormat::Unorm16)
        for (int a = 0; a < 2; ++a)
            if (!std::isfinite(e.offset[a]) || std::fabs(e.offset[a]) > 0x1p100f || !isPowerOfTwo(e.step[a]) ||
                double(e.step[a]) < kMinUvStep || e.step[a] > 0x1p64f)
                return what + " decode: offset must be finite (|offset| <= 2^100) and step a power of two in [2^-40, 2^64]";
    return {};
}

// Its words against the floats (after checkUvLayout).
std::string checkUvValues(const std::vector<glm::vec2>& uvs, size_t n, const UvEncoding& e, const Bytes& words,
                          const std::string& what) {
    for (size_t i = 0; i < n; ++i) {
        if (e.format == UvFormat::Float2) {
            if (wordAt(words, 2 * i) != floatBits(uvs[i].x) || wordAt(words, 2 * i + 1) != floatBits(uvs[i].y))
                return what + " words: vertex " + std::to_string(i) + "'s UV is not the mesh's";
        } else if (e.format == UvFormat::Unorm16) {
            const uint32_t code = wordAt(words, i);
            const glm::vec2 d = decodeUv(e, &code);
            for (int a = 0; a < 2; ++a)
                if (!(std::fabs(double(d[a]) - double(uvs[i][a])) <= 0.5 * double(e.step[a])))
                    return what + " words: vertex " + std::to_string(i) + "'s UV decodes more than half a step from the mesh's";
        }
    }
    return {};
}

} // namespace

std::string checkPoolVertices(const Mesh& mesh) {
    if (!mesh.poolVertices) return {};
    const PoolVertices& p = *mesh.poolVertices;
    const size_t n = mesh.positions.size();
    const uint32_t stride = strideWords(p.format);
    if (p.vertexWords.size() != n * stride * 4)
        return "vertex words: " + std::to_string(p.vertexWords.size()) + " bytes, not the " +
               std::to_string(n * stride * 4) + " of " + std::to_string(n) + " " + vertexFormatName(p.format) + " vertices";
    if (std::string why = checkUvLayout(mesh.uvs, n, p.uv, p.uvWords, "uv"); !why.empty()) return why;
    const bool normals = mesh.normals.size() == n;
    for (size_t i = 0; i < n; ++i) {
        const glm::vec3& pos = mesh.positions[i];
        const glm::vec3 nrm = normals ? mesh.normals[i] : glm::vec3(0.0f, 0.0f, 1.0f);
        const size_t w = i * stride;
        if (wordAt(p.vertexWords, w) != floatBits(pos.x) || wordAt(p.vertexWords, w + 1) != floatBits(pos.y) ||
            wordAt(p.vertexWords, w + 2) != floatBits(pos.z))
            return "vertex words: vertex " + std::to_string(i) + "'s position is not the mesh's";
        if (p.format == VertexFormat::Float32) {
            if (wordAt(p.vertexWords, w + 3) != floatBits(nrm.x) || wordAt(p.vertexWords, w + 4) != floatBits(nrm.y) ||
                wordAt(p.vertexWords, w + 5) != floatBits(nrm.z))
                return "vertex words: vertex " + std::to_string(i) + "'s normal is not the mesh's";
        } else {
            // The encoder's code is within ~0.003 degrees of the normal; a tenth of a degree is far outside that.
            const float len = glm::length(nrm);
            if (len > 0.5f && !(glm::dot(decodeOctahedral(wordAt(p.vertexWords, w + 3)), nrm / len) >= 0.9999985f))
                return "vertex words: vertex " + std::to_string(i) + "'s normal is more than 0.1 degrees from the mesh's";
        }
    }
    if (std::string why = checkUvValues(mesh.uvs, n, p.uv, p.uvWords, "uv"); !why.empty()) return why;
    if (std::string why = checkUvLayout(mesh.uvs1, n, p.uv1, p.uv1Words, "uv1"); !why.empty()) return why;
    if (std::string why = checkUvValues(mesh.uvs1, n, p.uv1, p.uv1Words, "uv1"); !why.empty()) return why;
    return checkColorWords(mesh, p.color, p.colorWords);
}

} // namespace breach
