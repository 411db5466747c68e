// .breach -> Scene (docs/package.md): the header and section table, every range, the padding and every checksum
// first; then the JSON section (size, nesting and value count guarded, duplicate keys rejected, a strict schema);
// then every cross reference and array range; only then the bytes are copied, one memcpy per mesh attribute and per
// texture. The only passes over array data are the checks the renderer relies on (indices below the vertex count,
// finite floats). Nothing reaches `out` unless the whole file is accepted.
#include "breach/package/package.h"
#include "breach/strictjson/strict_json.h"

#include "breach/platform/files.h"
#include "breach/scene/texture_mips.h"
#include "breach/vertex/vertex_format.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <set>
#include <stdexcept>

namespace breach {

namespace {

using nlohmann::json;
using strictjson::KeyChecker;
using strictjson::escaped;
using strictjson::member;
using strictjson::validUtf8;
using namespace package;

struct Failure : std::runtime_error {
    std::string path;
    Failure(std::string where, const std::string& why) : std::runtime_error(why), path(std::move(where)) {}
};



std::string at(const std::string& array, size_t i) { return array + "[" + std::to_string(i) + "]"; }
std::string hex32(uint32_t v) {
    char b[16];
    std::snprintf(b, sizeof b, "0x%08x", v);
    return b;
}

uint32_t get32(const uint8_t* p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24; }
uint64_t get64(const uint8_t* p) { return uint64_t(get32(p)) | uint64_t(get32(p + 4)) << 32; }

// ---- container ----------------------------------------------------------------------------------------------

struct Container {
    uint32_t version = 0;
    std::vector<Section> sections;
    // The known sections (null when absent, which reads as empty).
    const Section* byKind(uint32_t kind) const {
        for (const Section& s : sections)
            if (s.kind == kind) return &s;
        return nullptr;
    }
};

std::string sectionPath(size_t i, uint32_t kind) { return at("sections", i) + " (" + fourccName(kind) + ")"; }

bool knownKind(uint32_t kind) {
    return kind == kJson || kind == kPositions || kind == kNormals || kind == kUvs || kind == kIndices16 ||
           kind == kIndices || kind == kTexels || kind == kObjects || kind == kNames || kind == kPoolVertices ||
           kind == kPoolUvs || kind == kUvs1 || kind == kColors;
}

uint64_t elementSize(uint32_t kind) {
    if (kind == kPositions || kind == kNormals) return 12;
    if (kind == kUvs || kind == kUvs1) return 8;
    if (kind == kColors) return 16;
    if (kind == kIndices || kind == kPoolVertices || kind == kPoolUvs) return 4;
    if (kind == kIndices16) return 2;
    if (kind == kObjects) return sizeof(ObjectRecord);
    return 1;
}

Container readContainer(const uint8_t* data, size_t size, const PackageLimits& limits) {
    Container c;
    if (size > limits.maxFileBytes)
        throw Failure("file", std::to_string(size) + " bytes, over the limit of " + std::to_string(limits.maxFileBytes));
    if (size < kHeaderBytes)
        throw Failure("file", std::to_string(size) + " bytes, shorter than the " + std::to_string(kHeaderBytes) + "-byte header");
    if (std::memcmp(data, kMagic, 8) != 0) throw Failure("header", "not a breach package (the magic is not BREACHPK)");
    c.version = get32(data + 8);
    if (c.version != kVersion)
        throw Failure("header", "version " + std::to_string(c.version) + " is not supported (this build reads version " +
                                    std::to_string(kVersion) + ")");
    const uint32_t count = get32(data + 12);
    const uint64_t fileSize = get64(data + 16);
    if (fileSize != size)
        throw Failure("header", "the header says " + std::to_string(fileSize) + " bytes, the file has " + std::to_string(size) +
                                    (size < fileSize ? " (truncated)" : ""));
    if (count < 1 || count > limits.maxSections)
        throw Failure("header", std::to_string(count) + " sections, expected 1.." + std::to_string(limits.maxSections));
    const uint64_t tableEnd = kHeaderBytes + uint64_t(kSectionEntryBytes) * count;
    if (tableEnd > size)
        throw Failure("header", "the section table (" + std::to_string(count) + " entries) ends at byte " +
                                    std::to_string(tableEnd) + ", past the end of the file");
    uint64_t previousEnd = tableEnd;
    std::string previous = "the section table";
    for (uint32_t i = 0; i < count; ++i) {
        const uint8_t* e = data + kHeaderBytes + size_t(kSectionEntryBytes) * i;
        Section s;
        s.kind = get32(e);
        s.flags = get32(e + 4);
        s.offset = get64(e + 8);
        s.size = get64(e + 16);
        s.crc = get32(e + 24);
        const uint32_t reserved = get32(e + 28);
        const std::string path = sectionPath(i, s.kind);
        if (reserved != 0) throw Failure(path, "reserved field is " + hex32(reserved) + ", not 0");
        if (s.flags & ~kFlagRequired) throw Failure(path, "unknown flags " + hex32(s.flags));
        if (!knownKind(s.kind) && (s.flags & kFlagRequired))
            throw Failure(path, "section kind is marked required and is unknown to this build");
        if (s.offset % kAlignment != 0)
            throw Failure(path, "offset " + std::to_string(s.offset) + " is not a multiple of " + std::to_string(kAlignment));
        if (s.offset > size || s.size > size - s.offset)
            throw Failure(path, "offset " + std::to_string(s.offset) + " + size " + std::to_string(s.size) +
                                    " runs past the end of the file (" + std::to_string(size) + " bytes)");
        if (s.offset < previousEnd)
            throw Failure(path, "offset " + std::to_string(s.offset) + " overlaps " + previous + ", which ends at " +
                                    std::to_string(previousEnd) + " (sections are in increasing offset, without overlap)");
        for (uint64_t b = previousEnd; b < s.offset; ++b)
            if (data[b] != 0) throw Failure(path, "padding byte " + std::to_string(b) + " before the section is not 0");
        if (knownKind(s.kind)) {
            for (size_t k = 0; k < c.sections.size(); ++k)
                if (c.sections[k].kind == s.kind)
                    throw Failure(path, "a second " + fourccName(s.kind) + " section (" + at("sections", k) + " is one)");
            if (s.size % elementSize(s.kind) != 0)
                throw Failure(path, "size " + std::to_string(s.size) + " is not a multiple of " +
                                        std::to_string(elementSize(s.kind)) + "-byte elements");
        }
        previousEnd = s.offset + s.size;
        previous = at("sections", i) + " (" + fourccName(s.kind) + ")";
        c.sections.push_back(s);
    }
    if (previousEnd != size)
        throw Failure("header", "the file has " + std::to_string(size - previousEnd) + " bytes after the last section");
    for (size_t i = 0; i < c.sections.size(); ++i) {
        const Section& s = c.sections[i];
        const uint32_t crc = crc32(data + s.offset, size_t(s.size));
        if (crc != s.crc)
            throw Failure(sectionPath(i, s.kind), "CRC-32 of the bytes is " + hex32(crc) + ", the section table says " + hex32(s.crc));
    }
    if (!c.byKind(kJson)) throw Failure("sections", "no JSON section");
    return c;
}

// ---- JSON -----------------------------------------------------------------------------------------------------

// A byte scan for [ and { outside strings before any parser recurses (nlohmann recurses per level).
void checkJsonDepth(const uint8_t* data, size_t size, uint32_t maxDepth) {
    uint32_t depth = 0;
    bool inString = false, escape = false;
    for (size_t i = 0; i < size; ++i) {
        const uint8_t ch = data[i];
        if (inString) {
            if (escape) escape = false;
            else if (ch == '\\') escape = true;
            else if (ch == '"') inString = false;
        } else if (ch == '"') {
            inString = true;
        } else if (ch == '[' || ch == '{') {
            if (++depth > maxDepth)
                throw Failure("json", "nested deeper than " + std::to_string(maxDepth) + " levels at byte " + std::to_string(i));
        } else if ((ch == ']' || ch == '}') && depth > 0) {
            --depth;
        }
    }
}


const json* find(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

const json& required(const json& object, const std::string& path, const char* key) {
    const json* v = find(object, key);
    if (!v) throw Failure(member(path, key), "required property missing");
    return *v;
}

void expectObject(const json& v, const std::string& path, std::initializer_list<const char*> keys) {
    if (!v.is_object()) throw Failure(path, "expected an object");
    for (const auto& item : v.items()) {
        bool known = false;
        for (const char* k : keys) known = known || item.key() == k;
        if (known) continue;
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        throw Failure(member(path, escaped(item.key())), "unknown key (expected " + list + ")");
    }
}

const json& array(const json& object, const std::string& path, const char* key, uint64_t max) {
    const json& v = required(object, path, key);
    if (!v.is_array()) throw Failure(member(path, key), "expected an array");
    if (v.size() > max)
        throw Failure(member(path, key), std::to_string(v.size()) + " elements, over the limit of " + std::to_string(max));
    return v;
}

uint64_t unsignedValue(const json& v, const std::string& path, uint64_t max) {
    if (v.is_number_unsigned()) {
        const uint64_t u = v.get<uint64_t>();
        if (u > max) throw Failure(path, std::to_string(u) + " is over the limit of " + std::to_string(max));
        return u;
    }
    if (v.is_number_integer()) throw Failure(path, std::to_string(v.get<int64_t>()) + " is negative");
    throw Failure(path, "expected an integer 0.." + std::to_string(max));
}

uint64_t unsignedKey(const json& o, const std::string& path, const char* key, uint64_t max) {
    return unsignedValue(required(o, path, key), member(path, key), max);
}

// An index into an array of `count` things: 0..count-1, or -1 (none) where optional.
int64_t reference(const json& o, const std::string& path, const char* key, uint64_t count, const char* what, bool optional) {
    const json& v = required(o, path, key);
    const std::string p = member(path, key);
    if (!v.is_number_integer()) throw Failure(p, optional ? "expected an integer, -1 for none" : "expected an integer");
    if (v.is_number_unsigned()) {
        const uint64_t u = v.get<uint64_t>();
        if (u >= count) throw Failure(p, "index " + std::to_string(u) + " >= " + what + " count " + std::to_string(count));
        return int64_t(u);
    }
    const int64_t i = v.get<int64_t>();
    if (i == -1 && optional) return -1;
    throw Failure(p, "index " + std::to_string(i) + " is negative" + (optional ? " (and not -1)" : ""));
}

std::string text(const json& o, const std::string& path, const char* key) {
    const json& v = required(o, path, key);
    if (!v.is_string()) throw Failure(member(path, key), "expected a string");
    return v.get<std::string>();
}

// A mesh's "topology": "lines" or "points" (triangles leave the key out, so "triangles" is refused as well).
Topology topologyKey(const json& o, const std::string& path) {
    const std::string t = text(o, path, "topology");
    if (t == topologyName(Topology::Lines)) return Topology::Lines;
    if (t == topologyName(Topology::Points)) return Topology::Points;
    throw Failure(member(path, "topology"), "\"" + t + "\" is not \"lines\" or \"points\"");
}

bool flag(const json& o, const std::string& path, const char* key) {
    const json& v = required(o, path, key);
    if (!v.is_boolean()) throw Failure(member(path, key), "expected true or false");
    return v.get<bool>();
}

bool finiteAsFloat(double v) { return std::isfinite(v) && std::fabs(v) <= double(FLT_MAX); }

double numberValue(const json& v, const std::string& path, bool asFloat) {
    const char* expected = asFloat ? "expected a number, finite as a float" : "expected a finite number";
    if (!v.is_number()) throw Failure(path, expected);
    const double d = v.get<double>();
    if (asFloat ? !finiteAsFloat(d) : !std::isfinite(d)) throw Failure(path, expected);
    return d;
}

float floatKey(const json& o, const std::string& path, const char* key) {
    return float(numberValue(required(o, path, key), member(path, key), true));
}

// n numbers (floats or doubles) into out.
void numbers(const json& o, const std::string& path, const char* key, size_t n, bool asFloat, double* out) {
    const json& v = required(o, path, key);
    const std::string p = member(path, key);
    if (!v.is_array() || v.size() != n)
        throw Failure(p, "expected " + std::to_string(n) + " numbers" + (asFloat ? ", finite as floats" : ", finite"));
    for (size_t i = 0; i < n; ++i) {
        const json& e = v[i];
        if (!e.is_number())
            throw Failure(p, "expected " + std::to_string(n) + " numbers" + (asFloat ? ", finite as floats" : ", finite"));
        const double d = e.get<double>();
        if (asFloat ? !finiteAsFloat(d) : !std::isfinite(d))
            throw Failure(p, "value " + std::to_string(i) + " is not finite" + (asFloat ? " as a float" : ""));
        out[i] = d;
    }
}

glm::vec3 vec3Key(const json& o, const std::string& path, const char* key) {
    double d[3];
    numbers(o, path, key, 3, true, d);
    return glm::vec3(float(d[0]), float(d[1]), float(d[2]));
}

glm::dvec3 dvec3Key(const json& o, const std::string& path, const char* key) {
    double d[3];
    numbers(o, path, key, 3, false, d);
    return glm::dvec3(d[0], d[1], d[2]);
}

void inUnitRange(float v, const std::string& path) {
    if (!(v >= 0 && v <= 1)) throw Failure(path, "must be in 0..1");
}

void atLeastZero(float v, const std::string& path) {
    if (!(v >= 0)) throw Failure(path, "is negative");
}

// ---- the document ---------------------------------------------------------------------------------------------

// What the JSON says of one array section: its bytes and element count, and how many elements the meshes claimed.
struct ArraySection {
    const uint8_t* bytes = nullptr;
    uint64_t elements = 0;
    uint64_t claimed = 0;
    uint64_t stride = 1;
    const char* name = "";
};

ArraySection arraySection(const uint8_t* data, const Container& c, uint32_t kind, const char* name) {
    ArraySection a;
    a.name = name;
    a.stride = elementSize(kind);
    if (const Section* s = c.byKind(kind)) {
        a.bytes = data + s->offset;
        a.elements = s->size / elementSize(kind);
    }
    return a;
}

// Checks that [first, first + count) lies inside the section; returns a pointer to the first element.
const uint8_t* range(ArraySection& a, uint64_t first, uint64_t count, const std::string& path, const char* what) {
    if (first > a.elements || count > a.elements - first)
        throw Failure(path, what + std::string(" ") + std::to_string(first) + ".." + std::to_string(first) + "+" +
                                std::to_string(count) + " run past " + a.name + " (" + std::to_string(a.elements) + " " + what + ")");
    if (count > a.elements - a.claimed)
        throw Failure(path, "the meshes claim more " + std::string(what) + " than " + a.name + " holds (" +
                                std::to_string(a.elements) + ")");
    a.claimed += count;
    return a.bytes + first * a.stride;
}

template <typename T> void copyFinite(std::vector<T>& out, const uint8_t* src, uint64_t count, const std::string& path) {
    out.resize(size_t(count));
    if (count) std::memcpy(out.data(), src, size_t(count) * sizeof(T));
    const float* f = reinterpret_cast<const float*>(out.data());
    const size_t n = size_t(count) * (sizeof(T) / sizeof(float));
    for (size_t i = 0; i < n; ++i)
        if (!std::isfinite(f[i])) throw Failure(path, "element " + std::to_string(i / (sizeof(T) / sizeof(float))) + " is not finite");
}

// The pool's indices are u32 (one index type per multi-draw): u16 ones are widened here, in the same pass as the
// range check the renderer relies on. out is sized already.
void copyIndices(std::vector<uint32_t>& out, const uint8_t* x, uint64_t indexSize, uint64_t vertices, const std::string& path) {
    uint32_t worst = 0;
    size_t worstAt = 0;
    if (indexSize == 2) {
        for (size_t k = 0; k < out.size(); ++k) {
            const uint32_t e = uint32_t(x[2 * k]) | uint32_t(x[2 * k + 1]) << 8;
            out[k] = e;
            if (e >= worst) {
                if (e >= vertices && worst < vertices) worstAt = k;
                worst = std::max(worst, e);
            }
        }
    } else if (!out.empty()) {
        std::memcpy(out.data(), x, out.size() * 4);
        for (size_t k = 0; k < out.size(); ++k) {
            const uint32_t e = out[k];
            if (e >= vertices && worst < vertices) worstAt = k;
            worst = std::max(worst, e);
        }
    }
    if (!out.empty() && worst >= vertices)
        throw Failure(path, "index " + std::to_string(out[worstAt]) + " at " + std::to_string(worstAt) + " >= vertex count " +
                                std::to_string(vertices));
}

// A float as the shortest text that reads back as the same double (as the JSON writer prints it).
std::string shortest(float f) { return json(double(f)).dump(); }

// Bytes of the package: borrowed from its mapping when keeper holds one (loadPackage), else copied (from memory the
// caller owns).
Bytes packageBytes(const uint8_t* first, uint64_t size, const std::shared_ptr<const void>& keeper) {
    if (keeper) return Bytes::borrow(first, size_t(size), keeper);
    return Bytes(std::vector<uint8_t>(first, first + size));
}

// A mesh's array sections (the claims of every mesh count against them).
struct MeshSections {
    ArraySection pos, nrm, uv, uv1, col, idx2, idx4, poolWords, poolUvWords;
};

UvFormat uvFormatKey(const json& v, const std::string& path, const char* key) {
    const std::string name = text(v, path, key);
    if (name == "none") return UvFormat::None;
    if (name == "unorm16") return UvFormat::Unorm16;
    if (name == "float2") return UvFormat::Float2;
    throw Failure(member(path, key), "'" + escaped(name) + "' is not none, unorm16 or float2");
}

// One UV stream of a pool object: `prefix` "uv" or "uv1" names its keys (<prefix>_words, _offset, _step).
void readPoolUvStream(const json& v, const std::string& path, const std::string& prefix, uint64_t n, UvEncoding& e,
                      Bytes& out, ArraySection& uvWords, const std::shared_ptr<const void>& keeper) {
    const std::string wordsKey = prefix + "_words", offsetKey = prefix + "_offset", stepKey = prefix + "_step";
    if (e.format != UvFormat::None) {
        const uint64_t count = n * e.wordsPerVertex();
        const uint8_t* u = range(uvWords, unsignedKey(v, path, wordsKey.c_str(), UINT64_MAX), count,
                                 member(path, wordsKey.c_str()), "words");
        out = packageBytes(u, count * 4, keeper);
    } else if (find(v, wordsKey.c_str())) {
        throw Failure(member(path, wordsKey.c_str()), "present for " + prefix + "_format none");
    }
    if (e.format == UvFormat::Unorm16) {
        double d[2];
        numbers(v, path, offsetKey.c_str(), 2, true, d);
        e.offset = glm::vec2(float(d[0]), float(d[1]));
        numbers(v, path, stepKey.c_str(), 2, true, d);
        e.step = glm::vec2(float(d[0]), float(d[1]));
    } else {
        for (const std::string& key : {offsetKey, stepKey})
            if (find(v, key.c_str()))
                throw Failure(member(path, key.c_str()), "present for " + prefix + "_format " +
                                                             (e.format == UvFormat::None ? "none" : "float2"));
    }
}

// The optional COLOR_0 stream of a pool object (absent: none).
void readPoolColors(const json& v, const std::string& path, uint64_t n, PoolVertices& p, ArraySection& uvWords,
                    const std::shared_ptr<const void>& keeper) {
    if (!find(v, "color_format")) {
        if (find(v, "color_words")) throw Failure(member(path, "color_words"), "present without color_format");
        return;
    }
    const std::string name = text(v, path, "color_format");
    if (name == "unorm8") p.color = ColorFormat::Unorm8;
    else if (name == "unorm16") p.color = ColorFormat::Unorm16;
    else if (name == "float4") p.color = ColorFormat::Float4;
    else throw Failure(member(path, "color_format"), "'" + escaped(name) + "' is not unorm8, unorm16 or float4");
    const uint64_t count = n * colorWordsPerVertex(p.color);
    const uint8_t* c = range(uvWords, unsignedKey(v, path, "color_words", UINT64_MAX), count, member(path, "color_words"), "words");
    p.colorWords = packageBytes(c, count * 4, keeper);
}

// A mesh's "pool" object: its vertices in a mesh-pool format, checked against the floats already read into m.
void readPool(const json& v, const std::string& path, Mesh& m, ArraySection& words, ArraySection& uvWords,
              const std::shared_ptr<const void>& keeper) {
    expectObject(v, path, {"format", "vertex_words", "uv_format", "uv_words", "uv_offset", "uv_step", "uv1_format",
                           "uv1_words", "uv1_offset", "uv1_step", "color_format", "color_words"});
    PoolVertices p;
    const std::string format = text(v, path, "format");
    if (!parseVertexFormat(format, p.format))
        throw Failure(member(path, "format"), "'" + escaped(format) + "' is not packed or float32");
    p.uv.format = uvFormatKey(v, path, "uv_format");
    const uint64_t n = m.positions.size();
    const uint64_t count = n * strideWords(p.format);
    const uint8_t* w = range(words, unsignedKey(v, path, "vertex_words", UINT64_MAX), count, member(path, "vertex_words"), "words");
    p.vertexWords = packageBytes(w, count * 4, keeper);
    readPoolUvStream(v, path, "uv", n, p.uv, p.uvWords, uvWords, keeper);
    // TEXCOORD_1 (optional: absent = none, as in every package before it).
    if (find(v, "uv1_format")) p.uv1.format = uvFormatKey(v, path, "uv1_format");
    readPoolUvStream(v, path, "uv1", n, p.uv1, p.uv1Words, uvWords, keeper);
    readPoolColors(v, path, n, p, uvWords, keeper);
    m.poolVertices = std::move(p);
    if (const std::string why = checkPoolVertices(m); !why.empty()) throw Failure(path, why);
}

Mesh readMesh(const json& v, size_t i, const Scene& s, MeshSections& sec, const PackageLimits& limits,
              const std::shared_ptr<const void>& keeper) {
    const std::string path = at("meshes", i);
    expectObject(v, path, {"name", "material", "vertex_count", "index_count", "positions", "normals", "uvs", "uvs1",
                           "colors", "indices", "index_size", "bounds", "sphere", "lods", "pool", "topology"});
    Mesh m;
    m.name = text(v, path, "name");
    m.material = int(reference(v, path, "material", s.materials.size(), "material", true));
    if (find(v, "topology")) m.topology = topologyKey(v, path);
    const uint64_t vertices = unsignedKey(v, path, "vertex_count", limits.maxVerticesPerMesh);
    const uint64_t indices = unsignedKey(v, path, "index_count", limits.maxIndicesPerMesh);
    const uint32_t per = indicesPerPrimitive(m.topology);
    if (indices % per != 0)
        throw Failure(member(path, "index_count"), std::to_string(indices) + " is not a multiple of " + std::to_string(per));
    const uint64_t indexSize = unsignedKey(v, path, "index_size", 4);
    if (indexSize != 2 && indexSize != 4) throw Failure(member(path, "index_size"), std::to_string(indexSize) + " is not 2 or 4");
    if (indexSize == 2 && vertices > kMaxIndex16Vertices)
        throw Failure(member(path, "index_size"), "2-byte indices for " + std::to_string(vertices) +
                                                      " vertices (at most " + std::to_string(kMaxIndex16Vertices) + ")");
    const json& bounds = required(v, path, "bounds");
    expectObject(bounds, member(path, "bounds"), {"min", "max"});
    m.bounds.min = vec3Key(bounds, member(path, "bounds"), "min");
    m.bounds.max = vec3Key(bounds, member(path, "bounds"), "max");
    const json& sphere = required(v, path, "sphere");
    expectObject(sphere, member(path, "sphere"), {"center", "radius"});
    m.sphere.center = vec3Key(sphere, member(path, "sphere"), "center");
    m.sphere.radius = floatKey(sphere, member(path, "sphere"), "radius");
    atLeastZero(m.sphere.radius, member(path, "sphere.radius"));

    const uint8_t* p = range(sec.pos, unsignedKey(v, path, "positions", UINT64_MAX), vertices, member(path, "positions"), "vertices");
    auto optional = [&](ArraySection& a, const char* key) -> const uint8_t* {
        return find(v, key) ? range(a, unsignedKey(v, path, key, UINT64_MAX), vertices, member(path, key), key) : nullptr;
    };
    const uint8_t* n = optional(sec.nrm, "normals");
    const uint8_t* t = optional(sec.uv, "uvs");
    const uint8_t* t1 = optional(sec.uv1, "uvs1");
    const uint8_t* col = optional(sec.col, "colors");
    ArraySection& indexSection = indexSize == 2 ? sec.idx2 : sec.idx4;
    const uint8_t* x = range(indexSection, unsignedKey(v, path, "indices", UINT64_MAX), indices, member(path, "indices"), "indices");

    // The LOD chain (optional: absent = none): its ranges count against the same section claim as level 0's.
    std::vector<const uint8_t*> lodBytes;
    if (find(v, "lods")) {
        if (!m.isTriangles()) throw Failure(member(path, "lods"), std::string("LOD levels on ") + topologyName(m.topology));
        const json& chain = array(v, path, "lods", limits.maxLodsPerMesh);
        if (chain.empty()) throw Failure(member(path, "lods"), "empty (a mesh without levels leaves the key out)");
        uint64_t previous = indices;
        float previousError = 0.0f;
        for (size_t k = 0; k < chain.size(); ++k) {
            const json& l = chain[k];
            const std::string lp = at(member(path, "lods"), k);
            expectObject(l, lp, {"indices", "index_count", "error"});
            const uint64_t count = unsignedKey(l, lp, "index_count", limits.maxIndicesPerMesh);
            if (count % 3 != 0) throw Failure(member(lp, "index_count"), std::to_string(count) + " is not a multiple of 3");
            MeshLod lod;
            lod.error = floatKey(l, lp, "error");
            atLeastZero(lod.error, member(lp, "error"));
            if (lod.error < previousError)
                throw Failure(member(lp, "error"), shortest(lod.error) + " is less than the " + shortest(previousError) +
                                                       " of the level before");
            if (count == 0) throw Failure(member(lp, "index_count"), "0 (a level has at least one triangle)");
            if (count >= previous)
                throw Failure(member(lp, "index_count"), std::to_string(count) + " is not less than the " +
                                                             std::to_string(previous) + " of the level before");
            lodBytes.push_back(range(indexSection, unsignedKey(l, lp, "indices", UINT64_MAX), count, member(lp, "indices"), "indices"));
            lod.indices.resize(size_t(count));
            m.lods.push_back(std::move(lod));
            previous = count;
            previousError = m.lods.back().error;
        }
    }

    copyFinite(m.positions, p, vertices, member(path, "positions"));
    if (n) copyFinite(m.normals, n, vertices, member(path, "normals"));
    if (t) copyFinite(m.uvs, t, vertices, member(path, "uvs"));
    if (t1) copyFinite(m.uvs1, t1, vertices, member(path, "uvs1"));
    if (col) copyFinite(m.colors, col, vertices, member(path, "colors"));
    m.indices.resize(size_t(indices));
    copyIndices(m.indices, x, indexSize, vertices, member(path, "indices"));
    for (size_t k = 0; k < m.lods.size(); ++k)
        copyIndices(m.lods[k].indices, lodBytes[k], indexSize, vertices, member(at(member(path, "lods"), k), "indices"));
    if (const json* pool = find(v, "pool")) readPool(*pool, member(path, "pool"), m, sec.poolWords, sec.poolUvWords, keeper);
    return m;
}

// [offset x, offset y, scale x, scale y, rotation] per texture slot (package_write.cpp's addUvTransforms).
// Packages before occlusion textures have 4 (the occlusion slot's transform is then the identity).
void readUvTransforms(const json& v, const std::string& path, Material& m) {
    if (!v.is_array() || (v.size() != kTextureSlotCount && v.size() != kTextureSlotCount - 1))
        throw Failure(path, "expected " + std::to_string(kTextureSlotCount - 1) + " or " +
                                std::to_string(kTextureSlotCount) + " transforms");
    for (size_t k = 0; k < v.size(); ++k) {
        const json& e = v[k];
        const std::string p = at(path, k);
        double t[5];
        if (!e.is_array() || e.size() != 5) throw Failure(p, "expected 5 numbers, finite as floats");
        for (size_t c = 0; c < 5; ++c) {
            t[c] = e[c].is_number() ? e[c].get<double>() : NAN;
            if (!finiteAsFloat(t[c])) throw Failure(p, "value " + std::to_string(c) + " is not finite as a float");
        }
        m.uvTransforms[k].offset = glm::vec2(float(t[0]), float(t[1]));
        m.uvTransforms[k].scale = glm::vec2(float(t[2]), float(t[3]));
        m.uvTransforms[k].rotation = float(t[4]);
    }
}

// package_write.cpp's addMaterialExtensions: every key, the ranges the glTF importer allows.
MaterialExtensions readMaterialExtensions(const json& v, const std::string& path, uint64_t textures) {
    expectObject(v, path, {"unlit", "ior", "specular", "specular_color", "specular_texture", "specular_color_texture",
                           "clearcoat", "clearcoat_roughness", "clearcoat_texture", "clearcoat_roughness_texture",
                           "clearcoat_normal_texture", "clearcoat_normal_scale"});
    MaterialExtensions e;
    e.unlit = flag(v, path, "unlit");
    e.ior = floatKey(v, path, "ior");
    if (!(e.ior == 0 || e.ior >= 1)) throw Failure(member(path, "ior"), "must be 0 or >= 1");
    e.specular = floatKey(v, path, "specular");
    inUnitRange(e.specular, member(path, "specular"));
    e.specularColor = vec3Key(v, path, "specular_color");
    for (int k = 0; k < 3; ++k) atLeastZero(e.specularColor[k], member(path, "specular_color"));
    e.specularTexture = int(reference(v, path, "specular_texture", textures, "texture", true));
    e.specularColorTexture = int(reference(v, path, "specular_color_texture", textures, "texture", true));
    e.clearcoat = floatKey(v, path, "clearcoat");
    inUnitRange(e.clearcoat, member(path, "clearcoat"));
    e.clearcoatRoughness = floatKey(v, path, "clearcoat_roughness");
    inUnitRange(e.clearcoatRoughness, member(path, "clearcoat_roughness"));
    e.clearcoatTexture = int(reference(v, path, "clearcoat_texture", textures, "texture", true));
    e.clearcoatRoughnessTexture = int(reference(v, path, "clearcoat_roughness_texture", textures, "texture", true));
    e.clearcoatNormalTexture = int(reference(v, path, "clearcoat_normal_texture", textures, "texture", true));
    e.clearcoatNormalScale = floatKey(v, path, "clearcoat_normal_scale");
    return e;
}

Material readMaterial(const json& v, size_t i, uint64_t textures) {
    const std::string path = at("materials", i);
    expectObject(v, path, {"name", "base_color", "base_color_texture", "alpha_mode", "alpha_cutoff", "double_sided", "emissive",
                           "emissive_strength", "emissive_texture", "metallic", "roughness", "metallic_roughness_texture",
                           "normal_texture", "normal_scale", "uv_transforms", "occlusion_texture", "occlusion_strength",
                           "tex_coords", "extensions"});
    Material m;
    m.name = text(v, path, "name");
    double c[4];
    numbers(v, path, "base_color", 4, true, c);
    m.baseColor = glm::vec4(float(c[0]), float(c[1]), float(c[2]), float(c[3]));
    m.baseColorTexture = int(reference(v, path, "base_color_texture", textures, "texture", true));
    const std::string mode = text(v, path, "alpha_mode");
    if (mode == "OPAQUE") m.alphaMode = AlphaMode::Opaque;
    else if (mode == "MASK") m.alphaMode = AlphaMode::Mask;
    else if (mode == "BLEND") m.alphaMode = AlphaMode::Blend;
    else throw Failure(member(path, "alpha_mode"), "'" + escaped(mode) + "' is not OPAQUE, MASK or BLEND");
    m.alphaCutoff = floatKey(v, path, "alpha_cutoff");
    atLeastZero(m.alphaCutoff, member(path, "alpha_cutoff"));
    m.doubleSided = flag(v, path, "double_sided");
    m.emissive = vec3Key(v, path, "emissive");
    m.emissiveStrength = floatKey(v, path, "emissive_strength");
    atLeastZero(m.emissiveStrength, member(path, "emissive_strength"));
    m.emissiveTexture = int(reference(v, path, "emissive_texture", textures, "texture", true));
    m.metallic = floatKey(v, path, "metallic");
    inUnitRange(m.metallic, member(path, "metallic"));
    m.roughness = floatKey(v, path, "roughness");
    inUnitRange(m.roughness, member(path, "roughness"));
    m.metallicRoughnessTexture = int(reference(v, path, "metallic_roughness_texture", textures, "texture", true));
    m.normalTexture = int(reference(v, path, "normal_texture", textures, "texture", true));
    m.normalScale = floatKey(v, path, "normal_scale");
    if (const json* t = find(v, "uv_transforms")) readUvTransforms(*t, member(path, "uv_transforms"), m);
    // Optional (packages before them: no occlusion texture, every slot on TEXCOORD_0), present together.
    if (find(v, "occlusion_texture") || find(v, "occlusion_strength")) {
        m.occlusionTexture = int(reference(v, path, "occlusion_texture", textures, "texture", true));
        m.occlusionStrength = floatKey(v, path, "occlusion_strength");
        inUnitRange(m.occlusionStrength, member(path, "occlusion_strength"));
    }
    if (const json* sets = find(v, "tex_coords")) {
        if (!sets->is_array() || sets->size() != kTextureSlotCount)
            throw Failure(member(path, "tex_coords"), "expected " + std::to_string(kTextureSlotCount) + " sets (0 or 1)");
        for (size_t k = 0; k < kTextureSlotCount; ++k) {
            const json& e = (*sets)[k];
            if (!e.is_number_unsigned() || e.get<uint64_t>() > 1)
                throw Failure(at(member(path, "tex_coords"), k), "expected 0 or 1");
            m.texCoords[k] = uint8_t(e.get<uint64_t>());
        }
    }
    if (const json* e = find(v, "extensions")) m.ext = readMaterialExtensions(*e, member(path, "extensions"), textures);
    return m;
}

uint32_t glEnum(const json& o, const std::string& path, const char* key, std::initializer_list<uint32_t> allowed) {
    const uint64_t v = unsignedKey(o, path, key, UINT32_MAX);
    for (uint32_t a : allowed)
        if (v == a) return a;
    std::string list;
    for (uint32_t a : allowed) list += (list.empty() ? "" : ", ") + std::to_string(a);
    throw Failure(member(path, key), std::to_string(v) + " is not one of " + list);
}

Texture readTexture(const json& v, size_t i, const ArraySection& texl, uint64_t& total, const PackageLimits& limits,
                    const std::shared_ptr<const void>& keeper) {
    const std::string path = at("textures", i);
    expectObject(v, path, {"name", "width", "height", "format", "srgb", "wrap_s", "wrap_t", "min_filter", "mag_filter",
                           "levels", "texel_offset", "texel_bytes"});
    Texture t;
    t.name = text(v, path, "name");
    t.width = uint32_t(unsignedKey(v, path, "width", limits.maxTextureDimension));
    t.height = uint32_t(unsignedKey(v, path, "height", limits.maxTextureDimension));
    if (t.width == 0 || t.height == 0) throw Failure(path, "width and height must be at least 1");
    const std::string format = text(v, path, "format");
    if (format != "rgba8") throw Failure(member(path, "format"), "'" + escaped(format) + "' is not rgba8");
    t.srgb = flag(v, path, "srgb");
    t.wrapS = glEnum(v, path, "wrap_s", {33071, 33648, 10497});
    t.wrapT = glEnum(v, path, "wrap_t", {33071, 33648, 10497});
    t.minFilter = glEnum(v, path, "min_filter", {9728, 9729, 9984, 9985, 9986, 9987});
    t.magFilter = glEnum(v, path, "mag_filter", {9728, 9729});
    const uint32_t fullChain = mipLevelCount(t.width, t.height);
    const uint64_t levels = unsignedKey(v, path, "levels", UINT32_MAX);
    if (levels != 1 && levels != fullChain)
        throw Failure(member(path, "levels"), std::to_string(levels) + " is neither 1 nor the whole chain of " +
                                                  std::to_string(fullChain) + " levels");
    const uint64_t level0 = uint64_t(t.width) * t.height * 4;
    const uint64_t bytes = level0 + (levels > 1 ? mipChainBytes(t.width, t.height) : 0);
    const uint64_t offset = unsignedKey(v, path, "texel_offset", UINT64_MAX);
    const uint64_t size = unsignedKey(v, path, "texel_bytes", UINT64_MAX);
    if (size != bytes)
        throw Failure(member(path, "texel_bytes"), std::to_string(size) + " != the " + std::to_string(bytes) + " bytes of " +
                                                       std::to_string(levels) + " rgba8 level(s) of " +
                                                       std::to_string(t.width) + "x" + std::to_string(t.height));
    if (bytes > limits.maxTextureBytes)
        throw Failure(path, std::to_string(bytes) + " bytes, over the limit of " + std::to_string(limits.maxTextureBytes));
    if (total + bytes > limits.maxTotalTextureBytes)
        throw Failure(path, "scene textures take " + std::to_string(total + bytes) + " bytes, over the limit of " +
                                std::to_string(limits.maxTotalTextureBytes));
    total += bytes;
    if (offset > texl.elements || bytes > texl.elements - offset)
        throw Failure(path, "texels " + std::to_string(offset) + "+" + std::to_string(bytes) + " run past TEXL (" +
                                std::to_string(texl.elements) + " bytes)");
    t.rgba8 = packageBytes(texl.bytes + offset, level0, keeper);
    if (levels > 1) t.mips = packageBytes(texl.bytes + offset + level0, bytes - level0, keeper);
    return t;
}

void readObjects(const json& doc, const uint8_t* data, const Container& c, const PackageLimits& limits, Scene& s) {
    const uint64_t count = unsignedKey(doc, "", "object_count", limits.maxObjects);
    const ArraySection objs = arraySection(data, c, kObjects, "OBJS");
    const ArraySection names = arraySection(data, c, kNames, "NAME");
    if (objs.elements != count)
        throw Failure("object_count", std::to_string(count) + " objects, OBJS holds " + std::to_string(objs.elements));
    s.objects.resize(size_t(count));
    uint64_t nameAt = 0;
    for (size_t i = 0; i < count; ++i) {
        ObjectRecord r;
        std::memcpy(&r, objs.bytes + i * sizeof(ObjectRecord), sizeof r); // little-endian host (docs/package.md)
        const std::string path = at("objects", i);
        if (r.mesh >= s.meshes.size())
            throw Failure(member(path, "mesh"), "index " + std::to_string(r.mesh) + " >= mesh count " + std::to_string(s.meshes.size()));
        if (r.material >= s.materials.size())
            throw Failure(member(path, "material"), "index " + std::to_string(r.material) + " >= material count " +
                                                        std::to_string(s.materials.size()));
        if (r.reserved != 0) throw Failure(path, "reserved field is " + hex32(r.reserved) + ", not 0");
        if (r.nameBytes > names.elements - nameAt)
            throw Failure(member(path, "name"), std::to_string(r.nameBytes) + " bytes at " + std::to_string(nameAt) +
                                                    " run past NAME (" + std::to_string(names.elements) + " bytes)");
        const uint8_t* name = names.bytes + nameAt;
        if (!validUtf8(name, r.nameBytes)) throw Failure(member(path, "name"), "not UTF-8");
        nameAt += r.nameBytes;
        Object& o = s.objects[i];
        o.name.assign(reinterpret_cast<const char*>(name), r.nameBytes);
        o.mesh = r.mesh;
        o.material = r.material;
        for (int k = 0; k < 16; ++k)
            if (!std::isfinite(r.world[k])) throw Failure(member(path, "world"), "value " + std::to_string(k) + " is not finite");
        for (int col = 0; col < 4; ++col)
            for (int row = 0; row < 4; ++row) o.world[col][row] = r.world[col * 4 + row];
    }
    if (nameAt != names.elements)
        throw Failure("objects", "the names take " + std::to_string(nameAt) + " bytes, NAME holds " + std::to_string(names.elements));
}

Light readLight(const json& v, size_t i) {
    const std::string path = at("lights", i);
    expectObject(v, path, {"name", "type", "color", "intensity", "range", "position", "direction", "inner_cone", "outer_cone",
                           "cast_shadows"});
    Light l;
    l.name = text(v, path, "name");
    const std::string type = text(v, path, "type");
    if (type == "directional") l.type = LightType::Directional;
    else if (type == "point") l.type = LightType::Point;
    else if (type == "spot") l.type = LightType::Spot;
    else throw Failure(member(path, "type"), "'" + escaped(type) + "' is not directional, point or spot");
    l.color = vec3Key(v, path, "color");
    l.intensity = floatKey(v, path, "intensity");
    atLeastZero(l.intensity, member(path, "intensity"));
    l.range = floatKey(v, path, "range");
    atLeastZero(l.range, member(path, "range"));
    l.position = dvec3Key(v, path, "position");
    l.direction = vec3Key(v, path, "direction");
    l.innerCone = floatKey(v, path, "inner_cone");
    l.outerCone = floatKey(v, path, "outer_cone");
    if (l.type == LightType::Spot && !(l.innerCone >= 0 && l.innerCone < l.outerCone && l.outerCone <= 1.5707964f))
        throw Failure(path, "needs 0 <= inner_cone < outer_cone <= pi/2");
    l.castShadows = flag(v, path, "cast_shadows");
    return l;
}

Camera readCamera(const json& v, size_t i) {
    const std::string path = at("cameras", i);
    expectObject(v, path, {"name", "position", "forward", "up", "yfov", "aspect", "znear", "zfar"});
    Camera c;
    c.name = text(v, path, "name");
    c.position = dvec3Key(v, path, "position");
    c.forward = dvec3Key(v, path, "forward");
    c.up = dvec3Key(v, path, "up");
    c.yfov = floatKey(v, path, "yfov");
    if (!(c.yfov > 0 && c.yfov < 3.1415927f)) throw Failure(member(path, "yfov"), "must be in (0, pi)");
    c.aspect = floatKey(v, path, "aspect");
    atLeastZero(c.aspect, member(path, "aspect"));
    c.znear = floatKey(v, path, "znear");
    if (!(c.znear > 0)) throw Failure(member(path, "znear"), "must be > 0");
    c.zfar = floatKey(v, path, "zfar");
    if (c.zfar != 0 && !(c.zfar > c.znear)) throw Failure(member(path, "zfar"), "must be 0 (infinite) or > znear");
    return c;
}

json parseJson(const uint8_t* data, const Section& s, const PackageLimits& limits) {
    const uint8_t* text = data + s.offset;
    const size_t size = size_t(s.size);
    if (s.size > limits.maxJsonBytes)
        throw Failure("json", std::to_string(s.size) + " bytes, over the limit of " + std::to_string(limits.maxJsonBytes));
    checkJsonDepth(text, size, limits.maxJsonDepth);
    KeyChecker keys(limits.maxJsonValues);
    if (!json::sax_parse(text, text + size, &keys)) throw Failure(keys.errorPath, keys.errorWhy);
    return json::parse(text, text + size);
}

void readDocument(const json& doc, const uint8_t* data, const Container& c, const PackageLimits& limits, Scene& s,
                  const std::shared_ptr<const void>& keeper) {
    if (!doc.is_object()) throw Failure("json", "the document is not an object");
    // The version first: a later version's new keys are not "unknown" to the reader of that version.
    const json& version = required(doc, "", "breach_package");
    if (!version.is_number_integer()) throw Failure("breach_package", "expected the integer " + std::to_string(kVersion));
    if (!version.is_number_unsigned() || version.get<uint64_t>() != kVersion)
        throw Failure("breach_package", version.dump() + " is not supported (this build reads version " + std::to_string(kVersion) + ")");
    expectObject(doc, "", {"breach_package", "source", "meshes", "materials", "textures", "object_count", "lights", "cameras"});
    text(doc, "", "source");
    const json& meshes = array(doc, "", "meshes", limits.maxMeshes);
    const json& materials = array(doc, "", "materials", limits.maxMaterials);
    const json& textures = array(doc, "", "textures", limits.maxTextures);
    const json& lights = array(doc, "", "lights", limits.maxLights);
    const json& cameras = array(doc, "", "cameras", limits.maxCameras);

    const ArraySection texl = arraySection(data, c, kTexels, "TEXL");
    uint64_t textureBytes = 0;
    s.textures.reserve(textures.size());
    for (size_t i = 0; i < textures.size(); ++i) s.textures.push_back(readTexture(textures[i], i, texl, textureBytes, limits, keeper));
    s.materials.reserve(materials.size());
    for (size_t i = 0; i < materials.size(); ++i) s.materials.push_back(readMaterial(materials[i], i, s.textures.size()));
    MeshSections sec{arraySection(data, c, kPositions, "POS3"),  arraySection(data, c, kNormals, "NRM3"),
                     arraySection(data, c, kUvs, "UV_2"),        arraySection(data, c, kUvs1, "UV12"),
                     arraySection(data, c, kColors, "COL4"),     arraySection(data, c, kIndices16, "IDX2"),
                     arraySection(data, c, kIndices, "IDX4"),    arraySection(data, c, kPoolVertices, "VTXW"),
                     arraySection(data, c, kPoolUvs, "UVSW")};
    s.meshes.reserve(meshes.size());
    for (size_t i = 0; i < meshes.size(); ++i) s.meshes.push_back(readMesh(meshes[i], i, s, sec, limits, keeper));
    readObjects(doc, data, c, limits, s);
    s.lights.reserve(lights.size());
    for (size_t i = 0; i < lights.size(); ++i) s.lights.push_back(readLight(lights[i], i));
    s.cameras.reserve(cameras.size());
    for (size_t i = 0; i < cameras.size(); ++i) s.cameras.push_back(readCamera(cameras[i], i));
}

// One line whatever the file name holds (quoted bytes are escaped already; this is the backstop).
std::string failLine(const std::string& file, const std::string& path, const std::string& why) {
    return escaped(file + ": " + path + ": " + why, std::string::npos);
}

template <typename F> bool guarded(const std::string& displayName, std::string& why, F&& body) {
    std::string path, reason;
    try {
        body();
        return true;
    } catch (const Failure& e) {
        path = e.path;
        reason = e.what();
    } catch (const std::bad_alloc&) {
        path = "document";
        reason = "out of memory";
    } catch (const std::exception& e) {
        path = "document";
        reason = std::string("reader failed: ") + e.what();
    }
    why = failLine(displayName, path, reason);
    return false;
}

double msSinceStart(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

bool load(const uint8_t* data, size_t size, const std::string& displayName, Scene& out, std::string& why,
          const PackageLimits& limits, PackageLoadTimes& times, const std::shared_ptr<const void>& keeper) {
    out = Scene{};
    return guarded(displayName, why, [&] {
        auto t = std::chrono::steady_clock::now();
        const Container c = readContainer(data, size, limits);
        times.checkMs = msSinceStart(t);
        t = std::chrono::steady_clock::now();
        const json doc = parseJson(data, *c.byKind(kJson), limits);
        times.jsonMs = msSinceStart(t);
        t = std::chrono::steady_clock::now();
        Scene scene;
        readDocument(doc, data, c, limits, scene, keeper);
        scene.source = displayName;
        out = std::move(scene);
        times.copyMs = msSinceStart(t);
    });
}

json vec(const double* v, size_t n) {
    json a = json::array();
    for (size_t i = 0; i < n; ++i) a.push_back(v[i]);
    return a;
}

} // namespace

bool loadPackageFromMemory(const uint8_t* data, size_t size, const std::string& displayName, Scene& out, std::string& why,
                           const PackageLimits& limits) {
    PackageLoadTimes times;
    return load(data, size, displayName, out, why, limits, times, nullptr);
}

bool loadPackage(const std::string& path, Scene& out, std::string& why, PackageLoadTimes& times, const PackageLimits& limits) {
    out = Scene{};
    times = PackageLoadTimes{};
    const auto t = std::chrono::steady_clock::now();
    // Shared: the Scene's texels (and pool-layout vertices) borrow from the mapping, which lives as long as they do.
    auto file = std::make_shared<platform::MappedFile>();
    std::string reason;
    if (!file->open(path, limits.maxFileBytes, reason)) {
        why = failLine(path, "file", reason);
        return false;
    }
    times.mapMs = msSinceStart(t);
    return load(file->data(), file->size(), path, out, why, limits, times, file);
}

bool loadPackage(const std::string& path, Scene& out, std::string& why, const PackageLimits& limits) {
    PackageLoadTimes times;
    return loadPackage(path, out, why, times, limits);
}

bool readSectionTable(const uint8_t* data, size_t size, const std::string& displayName,
                      std::vector<Section>& out, std::string& why, const PackageLimits& limits) {
    out.clear();
    return guarded(displayName, why, [&] { out = readContainer(data, size, limits).sections; });
}

bool inspectPackage(const uint8_t* data, size_t size, const std::string& displayName, PackageContents& out, std::string& why,
                    const PackageLimits& limits) {
    out = PackageContents{};
    Scene scene;
    if (!loadPackageFromMemory(data, size, displayName, scene, why, limits)) return false;
    return guarded(displayName, why, [&] {
        const Container c = readContainer(data, size, limits);
        const Section& j = *c.byKind(kJson);
        out.version = c.version;
        out.fileSize = size;
        out.sections = c.sections;
        // The object table as the JSON array a reader expects to see (docs/package.md), from the validated Scene.
        json doc = json::parse(data + j.offset, data + j.offset + j.size);
        json objects = json::array();
        for (const Object& o : scene.objects) {
            double w[16];
            for (int col = 0; col < 4; ++col)
                for (int row = 0; row < 4; ++row) w[col * 4 + row] = o.world[col][row];
            objects.push_back({{"name", o.name}, {"mesh", o.mesh}, {"material", o.material}, {"world", vec(w, 16)}});
        }
        doc["objects"] = std::move(objects);
        out.json = doc.dump();
    });
}

} // namespace breach
