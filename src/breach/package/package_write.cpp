// Scene -> .breach bytes (docs/package.md). Deterministic: sections in a fixed order, JSON keys sorted (nlohmann's
// object is a std::map), numbers printed as the shortest text that reads back to the same double, zero padding.
#include "breach/package/package.h"

#include "breach/platform/files.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <map>
#include <stdexcept>

namespace breach {

namespace {

using nlohmann::json;
using namespace package;

static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::vec2) == 8, "glm vectors are tightly packed floats");

struct WriteFailure : std::runtime_error {
    using std::runtime_error::runtime_error;
};

std::string at(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

json f3(const glm::vec3& v) { return json::array({double(v.x), double(v.y), double(v.z)}); }
json f4(const glm::vec4& v) { return json::array({double(v.x), double(v.y), double(v.z), double(v.w)}); }
json d3(const glm::dvec3& v) { return json::array({v.x, v.y, v.z}); }

const char* alphaModeName(AlphaMode m) {
    switch (m) {
    case AlphaMode::Mask: return "MASK";
    case AlphaMode::Blend: return "BLEND";
    default: return "OPAQUE";
    }
}

const char* lightTypeName(LightType t) {
    switch (t) {
    case LightType::Point: return "point";
    case LightType::Spot: return "spot";
    default: return "directional";
    }
}

template <typename T> void appendBytes(std::vector<uint8_t>& out, const std::vector<T>& v) {
    if (v.empty()) return;
    const size_t at = out.size();
    out.resize(at + v.size() * sizeof(T));
    std::memcpy(out.data() + at, v.data(), v.size() * sizeof(T));
}

uint64_t fnv1a(const std::vector<uint8_t>& bytes) {
    uint64_t h = 14695981039346656037ull;
    for (uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
    return h;
}

json meshJson(const Mesh& m, size_t i, uint64_t firstVertex, uint64_t firstNormal, uint64_t firstUv, uint64_t firstIndex) {
    const std::string path = at("meshes", i);
    const size_t n = m.positions.size();
    if (!m.normals.empty() && m.normals.size() != n)
        throw WriteFailure(path + ".normals: " + std::to_string(m.normals.size()) + " normals for " + std::to_string(n) + " vertices");
    if (!m.uvs.empty() && m.uvs.size() != n)
        throw WriteFailure(path + ".uvs: " + std::to_string(m.uvs.size()) + " uvs for " + std::to_string(n) + " vertices");
    if (m.indices.size() % 3 != 0)
        throw WriteFailure(path + ".indices: " + std::to_string(m.indices.size()) + " indices is not a triangle list");
    if (uint64_t(n) > 0xFFFFFFFFull) throw WriteFailure(path + ": more than 2^32 - 1 vertices");
    json j = {{"name", m.name},
              {"material", m.material},
              {"vertex_count", uint64_t(n)},
              {"index_count", uint64_t(m.indices.size())},
              {"positions", firstVertex},
              {"indices", firstIndex},
              {"bounds", {{"min", f3(m.bounds.min)}, {"max", f3(m.bounds.max)}}},
              {"sphere", {{"center", f3(m.sphere.center)}, {"radius", double(m.sphere.radius)}}}};
    if (m.hasNormals()) j["normals"] = firstNormal;
    if (m.hasUvs()) j["uvs"] = firstUv;
    return j;
}

json materialJson(const Material& m) {
    return {{"name", m.name},
            {"base_color", f4(m.baseColor)},
            {"base_color_texture", m.baseColorTexture},
            {"alpha_mode", alphaModeName(m.alphaMode)},
            {"alpha_cutoff", double(m.alphaCutoff)},
            {"double_sided", m.doubleSided},
            {"emissive", f3(m.emissive)},
            {"emissive_strength", double(m.emissiveStrength)},
            {"emissive_texture", m.emissiveTexture},
            {"metallic", double(m.metallic)},
            {"roughness", double(m.roughness)},
            {"metallic_roughness_texture", m.metallicRoughnessTexture},
            {"normal_texture", m.normalTexture},
            {"normal_scale", double(m.normalScale)}};
}

json objectJson(const Object& o, size_t i, const Scene& s) {
    if (o.mesh >= s.meshes.size())
        throw WriteFailure(at("objects", i) + ".mesh: index " + std::to_string(o.mesh) + " >= mesh count " + std::to_string(s.meshes.size()));
    if (o.material >= s.materials.size())
        throw WriteFailure(at("objects", i) + ".material: index " + std::to_string(o.material) + " >= material count " +
                           std::to_string(s.materials.size()));
    json world = json::array();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) world.push_back(o.world[c][r]); // column-major, as glTF
    return {{"name", o.name}, {"mesh", o.mesh}, {"material", o.material}, {"world", std::move(world)}};
}

json lightJson(const Light& l) {
    return {{"name", l.name},
            {"type", lightTypeName(l.type)},
            {"color", f3(l.color)},
            {"intensity", double(l.intensity)},
            {"range", double(l.range)},
            {"position", d3(l.position)},
            {"direction", f3(l.direction)},
            {"inner_cone", double(l.innerCone)},
            {"outer_cone", double(l.outerCone)},
            {"cast_shadows", l.castShadows}};
}

json cameraJson(const Camera& c) {
    return {{"name", c.name},
            {"position", d3(c.position)},
            {"forward", d3(c.forward)},
            {"up", d3(c.up)},
            {"yfov", double(c.yfov)},
            {"aspect", double(c.aspect)},
            {"znear", double(c.znear)},
            {"zfar", double(c.zfar)}};
}

void put32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + i] = uint8_t(v >> (8 * i));
}
void put64(std::vector<uint8_t>& b, size_t at, uint64_t v) {
    for (int i = 0; i < 8; ++i) b[at + i] = uint8_t(v >> (8 * i));
}

uint64_t alignUp(uint64_t v) { return (v + kAlignment - 1) / kAlignment * kAlignment; }

void encode(const Scene& s, std::vector<uint8_t>& out) {
    std::vector<uint8_t> pos, nrm, uv, idx, texl;
    json meshes = json::array(), materials = json::array(), textures = json::array(), objects = json::array(),
         lights = json::array(), cameras = json::array();
    uint64_t vertices = 0, normals = 0, uvs = 0, indices = 0;
    for (size_t i = 0; i < s.meshes.size(); ++i) {
        const Mesh& m = s.meshes[i];
        meshes.push_back(meshJson(m, i, vertices, normals, uvs, indices));
        appendBytes(pos, m.positions);
        appendBytes(nrm, m.normals);
        appendBytes(uv, m.uvs);
        appendBytes(idx, m.indices);
        vertices += m.positions.size();
        normals += m.normals.size();
        uvs += m.uvs.size();
        indices += m.indices.size();
    }
    for (const Material& m : s.materials) materials.push_back(materialJson(m));
    // Textures with identical pixels (one glTF image used as sRGB colour and as linear data) share one texel range.
    std::multimap<uint64_t, size_t> seen; // hash -> texture whose bytes were stored
    std::vector<uint64_t> offsets(s.textures.size(), 0);
    for (size_t i = 0; i < s.textures.size(); ++i) {
        const Texture& t = s.textures[i];
        if (uint64_t(t.width) * t.height * 4 != t.rgba8.size())
            throw WriteFailure(at("textures", i) + ": " + std::to_string(t.rgba8.size()) + " bytes for " +
                               std::to_string(t.width) + "x" + std::to_string(t.height) + " rgba8 texels");
        const uint64_t h = fnv1a(t.rgba8);
        bool shared = false;
        for (auto [it, end] = seen.equal_range(h); it != end; ++it) {
            if (s.textures[it->second].rgba8 == t.rgba8) {
                offsets[i] = offsets[it->second];
                shared = true;
                break;
            }
        }
        if (!shared) {
            texl.resize(alignUp(texl.size()), 0); // each range 16-byte aligned inside TEXL, for later direct uploads
            offsets[i] = texl.size();
            appendBytes(texl, t.rgba8);
            seen.emplace(h, i);
        }
        textures.push_back({{"name", t.name},
                            {"width", t.width},
                            {"height", t.height},
                            {"format", "rgba8"},
                            {"srgb", t.srgb},
                            {"wrap_s", t.wrapS},
                            {"wrap_t", t.wrapT},
                            {"min_filter", t.minFilter},
                            {"mag_filter", t.magFilter},
                            {"texel_offset", offsets[i]},
                            {"texel_bytes", uint64_t(t.rgba8.size())}});
    }
    for (size_t i = 0; i < s.objects.size(); ++i) objects.push_back(objectJson(s.objects[i], i, s));
    for (const Light& l : s.lights) lights.push_back(lightJson(l));
    for (const Camera& c : s.cameras) cameras.push_back(cameraJson(c));

    const json doc = {{"breach_package", kVersion}, {"source", s.source}, {"meshes", std::move(meshes)},
                      {"materials", std::move(materials)}, {"textures", std::move(textures)},
                      {"objects", std::move(objects)}, {"lights", std::move(lights)}, {"cameras", std::move(cameras)}};
    const std::string text = doc.dump(); // throws on names that are not UTF-8
    std::vector<uint8_t> jsonBytes(text.begin(), text.end());

    // Fixed order; empty array sections are left out (an absent section reads as an empty one).
    std::vector<std::pair<uint32_t, const std::vector<uint8_t>*>> sections = {{kJson, &jsonBytes}};
    for (auto [kind, bytes] : {std::pair<uint32_t, const std::vector<uint8_t>*>{kPositions, &pos}, {kNormals, &nrm},
                               {kUvs, &uv}, {kIndices, &idx}, {kTexels, &texl}})
        if (!bytes->empty()) sections.emplace_back(kind, bytes);

    uint64_t offset = alignUp(kHeaderBytes + kSectionEntryBytes * sections.size());
    std::vector<uint64_t> starts;
    for (auto& [kind, bytes] : sections) {
        offset = alignUp(offset);
        starts.push_back(offset);
        offset += bytes->size();
    }
    out.assign(size_t(offset), 0);
    std::memcpy(out.data(), kMagic, 8);
    put32(out, 8, kVersion);
    put32(out, 12, uint32_t(sections.size()));
    put64(out, 16, offset);
    for (size_t i = 0; i < sections.size(); ++i) {
        const auto& [kind, bytes] = sections[i];
        const size_t e = kHeaderBytes + kSectionEntryBytes * i;
        put32(out, e, kind);
        put32(out, e + 4, 0); // flags
        put64(out, e + 8, starts[i]);
        put64(out, e + 16, bytes->size());
        put32(out, e + 24, crc32(bytes->data(), bytes->size()));
        put32(out, e + 28, 0); // reserved
        if (!bytes->empty()) std::memcpy(out.data() + starts[i], bytes->data(), bytes->size());
    }
}

} // namespace

bool encodePackage(const Scene& scene, std::vector<uint8_t>& out, std::string& why) {
    out.clear();
    try {
        encode(scene, out);
        return true;
    } catch (const WriteFailure& e) {
        why = std::string("package: ") + e.what();
    } catch (const std::bad_alloc&) {
        why = "package: out of memory";
    } catch (const std::exception& e) {
        why = std::string("package: json: ") + e.what();
    }
    out.clear();
    return false;
}

bool writePackage(const Scene& scene, const std::string& path, std::string& why) {
    std::vector<uint8_t> bytes;
    std::string reason;
    if (!encodePackage(scene, bytes, reason) || !platform::writeFileAtomically(path, bytes.data(), bytes.size(), reason)) {
        why = path + ": " + reason;
        return false;
    }
    return true;
}

} // namespace breach
