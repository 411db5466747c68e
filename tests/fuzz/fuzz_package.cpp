// libFuzzer target: the .breach package loader (src/breach/package, docs/package.md) from memory. Each input is tried
// as it is, and again with the header's file size and every in-range section's CRC-32 repaired, so that mutations
// reach the JSON and the array checks instead of stopping at a checksum. An accepted package must hold a Scene the
// renderer can trust, and must write and read back: anything else is a crash, so libFuzzer keeps the input.
#include "breach/package/package.h"
#include "breach/scene/texture_mips.h"
#include "breach/vertex/vertex_format.h"

#include <cmath>
#include <cstring>
#include <vector>

namespace {

breach::PackageLimits fuzzLimits() {
    breach::PackageLimits l; // smaller budgets keep each run fast; the limit logic is the same
    l.maxFileBytes = 1u << 20;
    l.maxTextureBytes = 4u << 20;
    l.maxTotalTextureBytes = 8u << 20;
    l.maxJsonValues = 1u << 16;
    return l;
}

void check(const breach::Scene& s) {
    for (const breach::Mesh& m : s.meshes) {
        const size_t n = m.positions.size();
        if ((!m.normals.empty() && m.normals.size() != n) || (!m.uvs.empty() && m.uvs.size() != n)) __builtin_trap();
        if ((!m.uvs1.empty() && m.uvs1.size() != n) || (!m.colors.empty() && m.colors.size() != n)) __builtin_trap();
        for (const glm::vec4& c : m.colors)
            if (!std::isfinite(c.r) || !std::isfinite(c.g) || !std::isfinite(c.b) || !std::isfinite(c.a)) __builtin_trap();
        if (m.indices.size() % 3 != 0) __builtin_trap();
        for (uint32_t i : m.indices)
            if (i >= n) __builtin_trap();
        for (const glm::vec3& p : m.positions)
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) __builtin_trap();
        if (m.material < -1 || m.material >= int(s.materials.size())) __builtin_trap();
        // LOD chains (scene.h's contract): triangle lists over the mesh's vertices, fewer indices each level,
        // errors finite, >= 0 and non-decreasing.
        size_t previousCount = m.indices.size();
        float previousError = 0.0f;
        for (const breach::MeshLod& l : m.lods) {
            if (l.indices.empty() || l.indices.size() % 3 != 0 || l.indices.size() >= previousCount) __builtin_trap();
            if (!std::isfinite(l.error) || l.error < previousError) __builtin_trap();
            for (uint32_t i : l.indices)
                if (i >= n) __builtin_trap();
            previousCount = l.indices.size();
            previousError = l.error;
        }
        // Pool words (what MeshPool uploads unconverted): sized for the mesh in their format, agreeing with its floats.
        if (m.poolVertices) {
            const breach::PoolVertices& p = *m.poolVertices;
            if (p.vertexWords.size() != n * breach::strideWords(p.format) * 4 || p.uvWords.size() != n * p.uv.wordsPerVertex() * 4)
                __builtin_trap();
            if (!breach::checkPoolVertices(m).empty()) __builtin_trap();
        }
    }
    for (const breach::Texture& t : s.textures)
        if (!t.mips.empty() && t.mips.size() != size_t(breach::mipChainBytes(t.width, t.height))) __builtin_trap();
    for (const breach::Object& o : s.objects) {
        if (o.mesh >= s.meshes.size() || o.material >= s.materials.size()) __builtin_trap();
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r)
                if (!std::isfinite(o.world[c][r])) __builtin_trap();
    }
    for (const breach::Texture& t : s.textures)
        if (t.width == 0 || t.height == 0 || t.rgba8.size() != size_t(t.width) * t.height * 4) __builtin_trap();
    for (const breach::Material& m : s.materials) {
        for (int t : {m.baseColorTexture, m.emissiveTexture, m.metallicRoughnessTexture, m.normalTexture, m.occlusionTexture})
            if (t < -1 || t >= int(s.textures.size())) __builtin_trap();
        for (uint8_t set : m.texCoords)
            if (set > 1) __builtin_trap();
        if (!(m.occlusionStrength >= 0.0f && m.occlusionStrength <= 1.0f)) __builtin_trap();
    }
}

void tryLoad(const uint8_t* data, size_t size) {
    breach::Scene scene;
    std::string why;
    if (!breach::loadPackageFromMemory(data, size, "fuzz.breach", scene, why, fuzzLimits())) {
        if (why.empty() || why.find('\n') != std::string::npos || !scene.meshes.empty() || !scene.objects.empty())
            __builtin_trap(); // one line, always, and nothing half-filled
        return;
    }
    check(scene);
    std::vector<uint8_t> again, twice;
    if (!breach::encodePackage(scene, again, why) || !breach::encodePackage(scene, twice, why) || again != twice)
        __builtin_trap();
    breach::Scene back;
    breach::PackageLimits roomy = fuzzLimits();
    roomy.maxFileBytes = 64u << 20; // the rewrite may be larger (padding, shared texels stored apart)
    roomy.maxJsonValues = 1u << 20;
    if (!breach::loadPackageFromMemory(again.data(), again.size(), "again.breach", back, why, roomy)) __builtin_trap();
}

uint32_t get32(const uint8_t* p) { uint32_t v; std::memcpy(&v, p, 4); return v; }
uint64_t get64(const uint8_t* p) { uint64_t v; std::memcpy(&v, p, 8); return v; }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    tryLoad(data, size);
    if (size < breach::package::kHeaderBytes) return 0;
    std::vector<uint8_t> fixed(data, data + size);
    const uint64_t fileSize = size;
    std::memcpy(fixed.data() + 16, &fileSize, 8);
    const uint32_t count = get32(fixed.data() + 12);
    if (count > 64 || breach::package::kHeaderBytes + uint64_t(count) * breach::package::kSectionEntryBytes > size) return 0;
    for (uint32_t i = 0; i < count; ++i) {
        uint8_t* e = fixed.data() + breach::package::kHeaderBytes + size_t(i) * breach::package::kSectionEntryBytes;
        const uint64_t offset = get64(e + 8), bytes = get64(e + 16);
        if (offset > size || bytes > size - offset) continue;
        const uint32_t crc = breach::package::crc32(fixed.data() + offset, size_t(bytes));
        std::memcpy(e + 24, &crc, 4);
    }
    if (std::memcmp(fixed.data(), data, size) != 0) tryLoad(fixed.data(), fixed.size());
    return 0;
}
