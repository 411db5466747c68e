// Scene -> .breach bytes (docs/package.md). Deterministic: sections in a fixed order, JSON keys sorted (nlohmann's
// object is a std::map), numbers printed as the shortest text that reads back to the same double, zero padding.
#include "breach/package/package.h"

#include "breach/platform/files.h"
#include "breach/strictjson/strict_json.h"
#include "breach/scene/texture_mips.h"
#include "breach/vertex/vertex_format.h"

#include <nlohmann/json.hpp>

#include <cmath>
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

void appendBytes(std::vector<uint8_t>& out, const void* data, size_t size) {
    if (size == 0) return;
    const size_t at = out.size();
    out.resize(at + size);
    std::memcpy(out.data() + at, data, size);
}
template <typename T> void appendBytes(std::vector<uint8_t>& out, const std::vector<T>& v) {
    appendBytes(out, v.data(), v.size() * sizeof(T));
}
void appendBytes(std::vector<uint8_t>& out, const Bytes& b) { appendBytes(out, b.data(), b.size()); }

// Candidate finder for textures that share texels (equal bytes are confirmed by comparison): the CRC, 8 bytes a step.
uint64_t textureHash(const Texture& t) {
    return uint64_t(crc32(t.rgba8.data(), t.rgba8.size())) << 32 | crc32(t.mips.data(), t.mips.size());
}

// The chain's rules as the reader checks them (docs/package.md), so that what this writes always reads back.
void checkLods(const Mesh& m, const std::string& path) {
    const uint64_t maxLods = PackageLimits{}.maxLodsPerMesh; // what a default reader accepts
    if (m.lods.size() > maxLods)
        throw WriteFailure(path + ".lods: " + std::to_string(m.lods.size()) + " levels, over the limit of " +
                           std::to_string(maxLods));
    size_t previous = m.indices.size();
    float previousError = 0.0f;
    for (size_t k = 0; k < m.lods.size(); ++k) {
        const MeshLod& l = m.lods[k];
        const std::string p = path + ".lods[" + std::to_string(k) + "]";
        if (l.indices.size() % 3 != 0 || l.indices.empty() || l.indices.size() >= previous)
            throw WriteFailure(p + ".indices: " + std::to_string(l.indices.size()) +
                               " indices: not a non-empty triangle list with fewer indices than the level before");
        if (!(std::isfinite(l.error) && l.error >= previousError))
            throw WriteFailure(p + ".error: not finite, negative or less than the level before's");
        for (size_t k2 = 0; k2 < l.indices.size(); ++k2)
            if (l.indices[k2] >= m.positions.size())
                throw WriteFailure(p + ".indices: index " + std::to_string(l.indices[k2]) + " at " + std::to_string(k2) +
                                   " >= vertex count " + std::to_string(m.positions.size()));
        previous = l.indices.size();
        previousError = l.error;
    }
}

const char* uvFormatName(UvFormat f) {
    switch (f) {
    case UvFormat::Unorm16: return "unorm16";
    case UvFormat::Float2: return "float2";
    default: return "none";
    }
}

const char* colorFormatName(ColorFormat f) {
    switch (f) {
    case ColorFormat::Unorm8: return "unorm8";
    case ColorFormat::Unorm16: return "unorm16";
    case ColorFormat::Float4: return "float4";
    default: return "none";
    }
}

// Where a mesh's elements start in each array section (elements, not bytes; pool words in words).
struct MeshFirsts {
    uint64_t vertex = 0, normal = 0, uv = 0, uv1 = 0, color = 0, index = 0, poolWord = 0, poolUvWord = 0;
};

// The mesh's pool words (Mesh::poolVertices) as its "pool" object, after the reader's own check of them. Its
// streams follow each other in UVSW: TEXCOORD_0, TEXCOORD_1, COLOR_0; the keys of the latter two are present only
// for a mesh that has them (a package without them is the bytes it was before they existed).
json poolJson(const Mesh& m, const std::string& path, uint64_t firstWord, uint64_t firstUvWord) {
    const PoolVertices& p = *m.poolVertices;
    if (const std::string why = checkPoolVertices(m); !why.empty()) throw WriteFailure(path + ".pool: " + why);
    json j = {{"format", vertexFormatName(p.format)}, {"vertex_words", firstWord}, {"uv_format", uvFormatName(p.uv.format)}};
    if (p.uv.format != UvFormat::None) j["uv_words"] = firstUvWord;
    if (p.uv.format == UvFormat::Unorm16) {
        j["uv_offset"] = json::array({double(p.uv.offset.x), double(p.uv.offset.y)});
        j["uv_step"] = json::array({double(p.uv.step.x), double(p.uv.step.y)});
    }
    uint64_t next = firstUvWord + p.uvWords.size() / 4;
    if (p.uv1.format != UvFormat::None) {
        j["uv1_format"] = uvFormatName(p.uv1.format);
        j["uv1_words"] = next;
        next += p.uv1Words.size() / 4;
    }
    if (p.uv1.format == UvFormat::Unorm16) {
        j["uv1_offset"] = json::array({double(p.uv1.offset.x), double(p.uv1.offset.y)});
        j["uv1_step"] = json::array({double(p.uv1.step.x), double(p.uv1.step.y)});
    }
    if (p.color != ColorFormat::None) {
        j["color_format"] = colorFormatName(p.color);
        j["color_words"] = next;
    }
    return j;
}

void checkPerVertex(size_t size, size_t n, const std::string& path, const char* what) {
    if (size != 0 && size != n)
        throw WriteFailure(path + "." + what + ": " + std::to_string(size) + " " + what + " for " + std::to_string(n) +
                           " vertices");
}

json meshJson(const Mesh& m, size_t i, const MeshFirsts& first, bool index16) {
    const std::string path = at("meshes", i);
    const size_t n = m.positions.size();
    checkPerVertex(m.normals.size(), n, path, "normals");
    checkPerVertex(m.uvs.size(), n, path, "uvs");
    checkPerVertex(m.uvs1.size(), n, path, "uvs1");
    checkPerVertex(m.colors.size(), n, path, "colors");
    if (m.indices.size() % indicesPerPrimitive(m.topology) != 0)
        throw WriteFailure(path + ".indices: " + std::to_string(m.indices.size()) + " indices is not a " +
                           topologyName(m.topology) + " list");
    if (!m.isTriangles() && !m.lods.empty()) throw WriteFailure(path + ".lods: a chain of LOD levels on " + topologyName(m.topology));
    if (uint64_t(n) > 0xFFFFFFFFull) throw WriteFailure(path + ": more than 2^32 - 1 vertices");
    json j = {{"name", m.name},
              {"material", m.material},
              {"vertex_count", uint64_t(n)},
              {"index_count", uint64_t(m.indices.size())},
              {"positions", first.vertex},
              {"indices", first.index},
              {"index_size", index16 ? 2 : 4},
              {"bounds", {{"min", f3(m.bounds.min)}, {"max", f3(m.bounds.max)}}},
              {"sphere", {{"center", f3(m.sphere.center)}, {"radius", double(m.sphere.radius)}}}};
    if (m.hasNormals()) j["normals"] = first.normal;
    if (m.hasUvs()) j["uvs"] = first.uv;
    if (m.hasUvs1()) j["uvs1"] = first.uv1;
    if (m.hasColors()) j["colors"] = first.color;
    if (!m.isTriangles()) j["topology"] = topologyName(m.topology); // absent: triangles, as before points and lines
    if (m.poolVertices) j["pool"] = poolJson(m, path, first.poolWord, first.poolUvWord);
    // Present only for a mesh with a chain: a package without LODs is the bytes it was before LODs existed.
    checkLods(m, path);
    if (!m.lods.empty()) {
        json lods = json::array();
        uint64_t at = first.index + m.indices.size(); // each level right after the one before, in the same section
        for (const MeshLod& l : m.lods) {
            lods.push_back({{"indices", at}, {"index_count", uint64_t(l.indices.size())}, {"error", double(l.error)}});
            at += l.indices.size();
        }
        j["lods"] = std::move(lods);
    }
    return j;
}

// KHR_texture_transform per slot as [offset x, offset y, scale x, scale y, rotation]; absent where all are identity
// (a package of a scene without transforms has the same bytes as before they existed).
void addUvTransforms(json& j, const Material& m) {
    bool any = false;
    json slots = json::array();
    // The occlusion slot's transform is written only where it is not the identity: 4 arrays otherwise, as before.
    const size_t count = m.uvTransforms[size_t(TextureSlot::Occlusion)].identity() ? 4 : kTextureSlotCount;
    for (size_t k = 0; k < count; ++k) {
        const UvTransform& t = m.uvTransforms[k];
        any = any || !t.identity();
        slots.push_back({double(t.offset.x), double(t.offset.y), double(t.scale.x), double(t.scale.y), double(t.rotation)});
    }
    if (any) j["uv_transforms"] = std::move(slots);
}

// The glTF material extensions (unlit, ior, specular, clearcoat), every field; absent where the material has none of
// them (a package of a scene without them has the same bytes as before they existed).
void addMaterialExtensions(json& j, const Material& m) {
    const MaterialExtensions& e = m.ext;
    if (e == MaterialExtensions{}) return;
    j["extensions"] = {{"unlit", e.unlit},
                       {"ior", double(e.ior)},
                       {"specular", double(e.specular)},
                       {"specular_color", f3(e.specularColor)},
                       {"specular_texture", e.specularTexture},
                       {"specular_color_texture", e.specularColorTexture},
                       {"clearcoat", double(e.clearcoat)},
                       {"clearcoat_roughness", double(e.clearcoatRoughness)},
                       {"clearcoat_texture", e.clearcoatTexture},
                       {"clearcoat_roughness_texture", e.clearcoatRoughnessTexture},
                       {"clearcoat_normal_texture", e.clearcoatNormalTexture},
                       {"clearcoat_normal_scale", double(e.clearcoatNormalScale)}};
}

json materialJson(const Material& m) {
    json j = {{"name", m.name},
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
    addUvTransforms(j, m);
    // Occlusion and texture coordinate sets: present only where they differ from the defaults (none; all set 0).
    if (m.occlusionTexture >= 0 || m.occlusionStrength != 1.0f) {
        j["occlusion_texture"] = m.occlusionTexture;
        j["occlusion_strength"] = double(m.occlusionStrength);
    }
    if (m.texCoords != std::array<uint8_t, kTextureSlotCount>{}) {
        json sets = json::array();
        for (uint8_t t : m.texCoords) sets.push_back(int(t));
        j["tex_coords"] = std::move(sets);
    }
    addMaterialExtensions(j, m);
    return j;
}

void checkObject(const Object& o, size_t i, const Scene& s) {
    if (o.mesh >= s.meshes.size())
        throw WriteFailure(at("objects", i) + ".mesh: index " + std::to_string(o.mesh) + " >= mesh count " + std::to_string(s.meshes.size()));
    if (o.material >= s.materials.size())
        throw WriteFailure(at("objects", i) + ".material: index " + std::to_string(o.material) + " >= material count " +
                           std::to_string(s.materials.size()));
    if (o.name.size() > 0xFFFFFFFFu) throw WriteFailure(at("objects", i) + ".name: longer than 2^32 - 1 bytes");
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

// The array sections of a package being written (each a section of its own; empty ones are left out).
struct Sections {
    std::vector<uint8_t> pos, nrm, uv, uv1, col, idx2, idx4, texl, objs, names, poolWords, poolUvWords;
};

// Level 0, then its LOD levels, in the mesh's index section: u16 where every index fits (half the index bytes on
// disk; the loader widens them for the u32 pool).
void storeIndices(const std::vector<uint32_t>& v, bool index16, Sections& out, uint64_t& indices16,
                  uint64_t& indices32) {
    if (index16) {
        const size_t base = out.idx2.size();
        out.idx2.resize(base + v.size() * 2);
        for (size_t k = 0; k < v.size(); ++k) {
            out.idx2[base + 2 * k] = uint8_t(v[k]);
            out.idx2[base + 2 * k + 1] = uint8_t(v[k] >> 8);
        }
        indices16 += v.size();
    } else {
        appendBytes(out.idx4, v);
        indices32 += v.size();
    }
}

json encodeMeshes(const Scene& s, Sections& out) {
    json meshes = json::array();
    MeshFirsts first;
    uint64_t indices16 = 0, indices32 = 0;
    for (size_t i = 0; i < s.meshes.size(); ++i) {
        const Mesh& m = s.meshes[i];
        const bool index16 = m.positions.size() <= kMaxIndex16Vertices;
        first.index = index16 ? indices16 : indices32;
        first.poolWord = out.poolWords.size() / 4;
        first.poolUvWord = out.poolUvWords.size() / 4;
        meshes.push_back(meshJson(m, i, first, index16));
        if (m.poolVertices) {
            appendBytes(out.poolWords, m.poolVertices->vertexWords);
            appendBytes(out.poolUvWords, m.poolVertices->uvWords);
            appendBytes(out.poolUvWords, m.poolVertices->uv1Words);
            appendBytes(out.poolUvWords, m.poolVertices->colorWords);
        }
        appendBytes(out.pos, m.positions);
        appendBytes(out.nrm, m.normals);
        appendBytes(out.uv, m.uvs);
        appendBytes(out.uv1, m.uvs1);
        appendBytes(out.col, m.colors);
        for (size_t k = 0; k < m.indices.size(); ++k) // LOD levels are checked in meshJson
            if (m.indices[k] >= m.positions.size())
                throw WriteFailure(at("meshes", i) + ".indices: index " + std::to_string(m.indices[k]) + " at " +
                                   std::to_string(k) + " >= vertex count " + std::to_string(m.positions.size()));
        storeIndices(m.indices, index16, out, indices16, indices32);
        for (const MeshLod& l : m.lods) storeIndices(l.indices, index16, out, indices16, indices32);
        first.vertex += m.positions.size();
        first.normal += m.normals.size();
        first.uv += m.uvs.size();
        first.uv1 += m.uvs1.size();
        first.color += m.colors.size();
    }
    return meshes;
}

void checkTexture(const Texture& t, size_t i) {
    if (uint64_t(t.width) * t.height * 4 != t.rgba8.size())
        throw WriteFailure(at("textures", i) + ": " + std::to_string(t.rgba8.size()) + " bytes for " +
                           std::to_string(t.width) + "x" + std::to_string(t.height) + " rgba8 texels");
    if (!t.mips.empty() && !hasMipChain(t))
        throw WriteFailure(at("textures", i) + ".mips: " + std::to_string(t.mips.size()) + " bytes, not the " +
                           std::to_string(mipChainBytes(t.width, t.height)) + " of a whole chain");
}

json encodeTextures(const Scene& s, std::vector<uint8_t>& texl) {
    json textures = json::array();
    // Textures with identical pixels (one glTF image used as sRGB colour and as linear data) share one texel range.
    std::multimap<uint64_t, size_t> seen; // hash -> texture whose bytes were stored
    std::vector<uint64_t> offsets(s.textures.size(), 0);
    for (size_t i = 0; i < s.textures.size(); ++i) {
        const Texture& t = s.textures[i];
        checkTexture(t, i);
        // A texture stores level 0 alone or its whole chain (a 1x1 texture's chain is empty: one level either way).
        const uint32_t levels = t.mips.empty() ? 1u : mipLevelCount(t.width, t.height);
        const uint64_t h = textureHash(t);
        bool shared = false;
        for (auto [it, end] = seen.equal_range(h); it != end; ++it) {
            if (s.textures[it->second].rgba8 == t.rgba8 && s.textures[it->second].mips == t.mips) {
                offsets[i] = offsets[it->second];
                shared = true;
                break;
            }
        }
        if (!shared) {
            texl.resize(alignUp(texl.size()), 0); // each range 16-byte aligned inside TEXL, for later direct uploads
            offsets[i] = texl.size();
            appendBytes(texl, t.rgba8);
            appendBytes(texl, t.mips);
            seen.emplace(h, i);
        }
        textures.push_back({{"name", t.name},         {"width", t.width},         {"height", t.height},
                            {"format", "rgba8"},      {"srgb", t.srgb},           {"wrap_s", t.wrapS},
                            {"wrap_t", t.wrapT},      {"min_filter", t.minFilter}, {"mag_filter", t.magFilter},
                            {"levels", levels},       {"texel_offset", offsets[i]},
                            {"texel_bytes", uint64_t(t.rgba8.size() + t.mips.size())}});
    }
    return textures;
}

void encodeObjects(const Scene& s, Sections& out) {
    out.objs.resize(s.objects.size() * sizeof(ObjectRecord));
    for (size_t i = 0; i < s.objects.size(); ++i) {
        const Object& o = s.objects[i];
        checkObject(o, i, s);
        ObjectRecord r{};
        r.mesh = o.mesh;
        r.material = o.material;
        r.nameBytes = uint32_t(o.name.size());
        r.reserved = 0;
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) r.world[c * 4 + k] = o.world[c][k];
        std::memcpy(out.objs.data() + i * sizeof(ObjectRecord), &r, sizeof r); // little-endian host (docs/package.md)
        out.names.insert(out.names.end(), o.name.begin(), o.name.end());
    }
    // NAME must be UTF-8 like every other name (the JSON dump throws on anything else), by the check the reader makes.
    for (size_t i = 0; i < s.objects.size(); ++i)
        if (!strictjson::validUtf8(reinterpret_cast<const uint8_t*>(s.objects[i].name.data()), s.objects[i].name.size()))
            throw WriteFailure(at("objects", i) + ".name: not UTF-8");
}

// Header, section table and the sections, each 16-byte aligned, in a fixed order.
void assemble(const std::vector<std::pair<uint32_t, const std::vector<uint8_t>*>>& sections, std::vector<uint8_t>& out) {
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

void encode(const Scene& s, std::vector<uint8_t>& out) {
    Sections sec;
    json meshes = encodeMeshes(s, sec), materials = json::array(), lights = json::array(), cameras = json::array();
    for (const Material& m : s.materials) materials.push_back(materialJson(m));
    json textures = encodeTextures(s, sec.texl);
    encodeObjects(s, sec);
    for (const Light& l : s.lights) lights.push_back(lightJson(l));
    for (const Camera& c : s.cameras) cameras.push_back(cameraJson(c));
    const json doc = {{"breach_package", kVersion}, {"source", s.source}, {"meshes", std::move(meshes)},
                      {"materials", std::move(materials)}, {"textures", std::move(textures)},
                      {"object_count", uint64_t(s.objects.size())}, {"lights", std::move(lights)},
                      {"cameras", std::move(cameras)}};
    const std::string text = doc.dump(); // throws on names that are not UTF-8
    std::vector<uint8_t> jsonBytes(text.begin(), text.end());
    // Fixed order; empty array sections are left out (an absent section reads as an empty one).
    std::vector<std::pair<uint32_t, const std::vector<uint8_t>*>> sections = {{kJson, &jsonBytes}};
    for (auto [kind, bytes] : {std::pair<uint32_t, const std::vector<uint8_t>*>{kPositions, &sec.pos},
                               {kNormals, &sec.nrm}, {kUvs, &sec.uv}, {kUvs1, &sec.uv1}, {kColors, &sec.col},
                               {kIndices16, &sec.idx2}, {kIndices, &sec.idx4},
                               {kPoolVertices, &sec.poolWords}, {kPoolUvs, &sec.poolUvWords}, {kTexels, &sec.texl},
                               {kObjects, &sec.objs}, {kNames, &sec.names}})
        if (!bytes->empty()) sections.emplace_back(kind, bytes);
    assemble(sections, out);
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
