// Scene-lights files (docs/lights.md): guards before parsing (size, nesting), a SAX pass that rejects duplicate
// keys and reports syntax errors, then a strict schema walk over the document. Nothing reaches `out` unless the
// whole file is accepted.
#include "breach/assets/lights_json.h"

#include "breach/strictjson/strict_json.h"

#include "breach/assets/detail/gltf_guard.h"
#include "breach/platform/files.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <set>

namespace breach {

namespace {

using nlohmann::json;
using strictjson::KeyChecker;
using strictjson::escaped;
using strictjson::member;
using gltf::ImportFailure;

constexpr double kMaxCoordinate = 1e9; // metres from the origin (scenes 10^7 away are tested)
constexpr double kMaxIntensity = 1e9;  // candela (point, spot) or lux (sun)
constexpr double kMaxRange = 1e9;      // metres
constexpr double kHalfPi = 1.5707963267948966;
constexpr size_t kMaxName = 256;       // bytes
// JSON values (objects, arrays, numbers, strings ...) a light may take: one with every key has 20; a file may hold
// this many per allowed light, plus as many again for the top level and the sun.
constexpr uint64_t kValuesPerLight = 32;


std::string num(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", v);
    return buffer;
}



const json* find(const json& object, const char* key) {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
}

void rejectUnknownKeys(const json& object, const std::string& path, std::initializer_list<const char*> keys) {
    for (const auto& item : object.items()) {
        bool known = false;
        for (const char* k : keys) known = known || item.key() == k;
        if (known) continue;
        std::string list;
        for (const char* k : keys) list += (list.empty() ? "" : ", ") + std::string(k);
        throw ImportFailure(member(path, escaped(item.key())), "unknown key (expected " + list + ")");
    }
}

const json& required(const json& object, const std::string& path, const char* key) {
    const json* v = find(object, key);
    if (!v) throw ImportFailure(member(path, key), "required property missing");
    return *v;
}

glm::dvec3 finite3(const json& v, const std::string& path) {
    glm::dvec3 r(0.0);
    if (!v.is_array() || v.size() != 3) throw ImportFailure(path, "expected 3 finite numbers");
    for (int i = 0; i < 3; ++i) {
        if (!v[size_t(i)].is_number()) throw ImportFailure(path, "expected 3 finite numbers");
        r[i] = v[size_t(i)].get<double>();
        if (!std::isfinite(r[i])) throw ImportFailure(path, "expected 3 finite numbers");
    }
    return r;
}

glm::dvec3 position(const json& v, const std::string& path) {
    const glm::dvec3 p = finite3(v, path);
    for (int i = 0; i < 3; ++i)
        if (std::fabs(p[i]) > kMaxCoordinate) throw ImportFailure(path, "expected 3 finite numbers in -1e9..1e9");
    return p;
}

glm::vec3 color(const json& v, const std::string& path) {
    const glm::dvec3 c = finite3(v, path);
    for (int i = 0; i < 3; ++i)
        if (!(c[i] >= 0 && c[i] <= 1)) throw ImportFailure(path, "expected 3 numbers in 0..1");
    return glm::vec3(c);
}

// Unit vector where the light points; scaled by its largest component first, so neither 1e-300 nor 1e300 over- or
// underflows on the way.
glm::vec3 direction(const json& v, const std::string& path) {
    const glm::dvec3 d = finite3(v, path);
    const double largest = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
    if (largest == 0) throw ImportFailure(path, "must not be the zero vector");
    const glm::dvec3 scaled = d / largest;
    return glm::vec3(scaled / glm::length(scaled));
}

double number(const json& v, const std::string& path, const char* expected) {
    if (!v.is_number()) throw ImportFailure(path, std::string("expected ") + expected);
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw ImportFailure(path, std::string("expected ") + expected);
    return d;
}

float intensity(const json& v, const std::string& path) {
    const double i = number(v, path, "a number in 0..1e9");
    if (!(i >= 0 && i <= kMaxIntensity)) throw ImportFailure(path, "expected a number in 0..1e9");
    return float(i);
}

bool boolean(const json& v, const std::string& path) {
    if (!v.is_boolean()) throw ImportFailure(path, "expected true or false");
    return v.get<bool>();
}

std::string name(const json& v, const std::string& path) {
    static const char* const kExpected = "expected a string of at most 256 bytes without control characters";
    if (!v.is_string()) throw ImportFailure(path, kExpected);
    const std::string& s = v.get_ref<const std::string&>();
    if (s.size() > kMaxName) throw ImportFailure(path, kExpected);
    for (char c : s)
        if (uint8_t(c) < 0x20 || uint8_t(c) == 0x7f) throw ImportFailure(path, kExpected);
    return s;
}

std::string baseName(const std::string& file) {
    const size_t slash = file.find_last_of('/');
    return slash == std::string::npos ? file : file.substr(slash + 1);
}

Light parseSun(const json& v) {
    const std::string path = "sun";
    if (!v.is_object()) throw ImportFailure(path, "expected an object");
    rejectUnknownKeys(v, path, {"name", "direction", "color", "intensity", "castShadows"});
    Light sun;
    sun.type = LightType::Directional;
    sun.name = "sun";
    sun.castShadows = true;
    if (const json* n = find(v, "name")) sun.name = name(*n, member(path, "name"));
    sun.direction = direction(required(v, path, "direction"), member(path, "direction"));
    if (const json* c = find(v, "color")) sun.color = color(*c, member(path, "color"));
    if (const json* i = find(v, "intensity")) sun.intensity = intensity(*i, member(path, "intensity"));
    if (const json* s = find(v, "castShadows")) sun.castShadows = boolean(*s, member(path, "castShadows"));
    return sun;
}

Light parseLight(const json& v, size_t index, const std::string& file) {
    const std::string path = "lights[" + std::to_string(index) + "]";
    if (!v.is_object()) throw ImportFailure(path, "expected an object");
    rejectUnknownKeys(v, path, {"name", "type", "position", "color", "intensity", "range", "direction", "innerConeAngle",
                                "outerConeAngle", "castShadows"});
    Light l;
    const json& type = required(v, path, "type");
    const std::string typeName = type.is_string() ? type.get<std::string>() : std::string();
    if (typeName == "point") {
        l.type = LightType::Point;
    } else if (typeName == "spot") {
        l.type = LightType::Spot;
    } else {
        std::string why = "expected \"point\" or \"spot\"";
        if (type.is_string()) why += ", got '" + escaped(typeName) + "'";
        if (typeName == "directional") why += " (the directional light of a lights file is its \"sun\")";
        throw ImportFailure(member(path, "type"), why);
    }
    l.name = baseName(file) + ":" + path;
    if (const json* n = find(v, "name")) {
        const std::string given = name(*n, member(path, "name"));
        if (!given.empty()) l.name = given;
    }
    l.position = position(required(v, path, "position"), member(path, "position"));
    if (const json* c = find(v, "color")) l.color = color(*c, member(path, "color"));
    if (const json* i = find(v, "intensity")) l.intensity = intensity(*i, member(path, "intensity"));
    if (const json* r = find(v, "range")) {
        const double range = number(*r, member(path, "range"), "a number > 0 and <= 1e9");
        if (!(range > 0 && range <= kMaxRange)) throw ImportFailure(member(path, "range"), "expected a number > 0 and <= 1e9");
        l.range = float(range);
    }
    if (l.type == LightType::Spot) {
        l.direction = direction(required(v, path, "direction"), member(path, "direction"));
        double inner = 0.0, outer = kHalfPi / 2;
        if (const json* a = find(v, "innerConeAngle")) inner = number(*a, member(path, "innerConeAngle"), "a number");
        if (const json* a = find(v, "outerConeAngle")) outer = number(*a, member(path, "outerConeAngle"), "a number");
        if (!(inner >= 0 && inner < outer && outer <= kHalfPi))
            throw ImportFailure(path, "needs 0 <= innerConeAngle < outerConeAngle <= pi/2, got " + num(inner) + " and " + num(outer));
        l.innerCone = float(inner);
        l.outerCone = float(outer);
    } else {
        if (find(v, "direction")) throw ImportFailure(member(path, "direction"), "only spot lights have a direction");
        for (const char* cone : {"innerConeAngle", "outerConeAngle"})
            if (find(v, cone)) throw ImportFailure(member(path, cone), "only spot lights have cone angles");
    }
    if (const json* s = find(v, "castShadows")) l.castShadows = boolean(*s, member(path, "castShadows"));
    return l;
}

void parseDocument(const uint8_t* data, size_t size, const std::string& file, const LightsLimits& limits, LightsFile& out) {
    if (size > limits.maxFileBytes)
        throw ImportFailure("file", std::to_string(size) + " bytes, over the limit of " + std::to_string(limits.maxFileBytes));
    gltf::checkJsonDepth(data, size, limits.maxJsonDepth);
    KeyChecker keys(uint64_t(limits.maxLights) * kValuesPerLight + kValuesPerLight,
                    " (" + std::to_string(kValuesPerLight) + " per light allowed)");
    if (!json::sax_parse(data, data + size, &keys)) throw ImportFailure(keys.errorPath, keys.errorWhy);
    const json doc = json::parse(data, data + size);
    if (!doc.is_object()) throw ImportFailure("json", "the document is not an object");
    // The version first: a later version's new keys are not "unknown" to the reader of that version.
    const json& version = required(doc, "", "version");
    if (version.is_number_unsigned()) {
        if (version.get<uint64_t>() != 1)
            throw ImportFailure("version", std::to_string(version.get<uint64_t>()) + " is not supported (this build reads version 1)");
    } else if (version.is_number_integer()) {
        throw ImportFailure("version", std::to_string(version.get<int64_t>()) + " is not supported (this build reads version 1)");
    } else {
        throw ImportFailure("version", "expected the integer 1");
    }
    rejectUnknownKeys(doc, "", {"version", "description", "sun", "lights", "replace"});
    if (const json* d = find(doc, "description"); d && !d->is_string()) throw ImportFailure("description", "expected a string");
    if (const json* s = find(doc, "sun")) out.sun = parseSun(*s);
    if (const json* r = find(doc, "replace")) out.replace = boolean(*r, "replace");
    if (const json* lights = find(doc, "lights")) {
        if (!lights->is_array()) throw ImportFailure("lights", "expected an array of objects");
        if (lights->size() > limits.maxLights)
            throw ImportFailure("lights", std::to_string(lights->size()) + " lights, over the limit of " +
                                              std::to_string(limits.maxLights));
        out.lights.reserve(lights->size());
        for (size_t i = 0; i < lights->size(); ++i) out.lights.push_back(parseLight((*lights)[i], i, file));
    }
}

// One line whatever the file name and the message hold (quoted bytes are escaped already; this is the backstop).
ImportResult fail(const std::string& file, const std::string& path, const std::string& why) {
    ImportResult r;
    r.error = escaped(file + ": " + path + ": " + why, std::string::npos);
    return r;
}

} // namespace

ImportResult parseLightsJson(const uint8_t* data, size_t size, const std::string& displayName, LightsFile& out,
                             const LightsLimits& limits) {
    out = LightsFile{};
    std::string path, why;
    try {
        LightsFile file;
        file.source = displayName;
        parseDocument(data, size, displayName, limits, file);
        out = std::move(file);
        ImportResult ok;
        ok.ok = true;
        return ok;
    } catch (const ImportFailure& e) {
        path = e.path;
        why = e.what();
    } catch (const std::bad_alloc&) {
        path = "document";
        why = "out of memory";
    } catch (const std::exception& e) {
        path = "document";
        why = std::string("parser failed: ") + e.what();
    }
    return fail(displayName, path, why);
}

ImportResult parseLightsFile(const std::string& path, LightsFile& out, const LightsLimits& limits) {
    out = LightsFile{};
    std::vector<uint8_t> bytes;
    std::string why;
    if (!platform::readWholeFile(path, limits.maxFileBytes, bytes, why)) return fail(path, "file", why);
    return parseLightsJson(bytes.data(), bytes.size(), path, out, limits);
}

ImportResult applyLights(const LightsFile& file, Scene& scene, const LightsLimits& limits) {
    std::vector<Light> lights;
    if (file.sun) lights.push_back(*file.sun);
    size_t punctual = 0;
    for (const Light& l : scene.lights) {
        const bool directional = l.type == LightType::Directional;
        if (directional ? bool(file.sun) : file.replace) continue;
        lights.push_back(l);
        punctual += directional ? 0 : 1;
    }
    punctual += file.lights.size();
    if (punctual > limits.maxLights)
        return fail(file.source, "lights", "the scene would have " + std::to_string(punctual) +
                                               " point and spot lights, over the limit of " + std::to_string(limits.maxLights));
    lights.insert(lights.end(), file.lights.begin(), file.lights.end());
    scene.lights = std::move(lights);
    ImportResult ok;
    ok.ok = true;
    return ok;
}

ImportResult addLightsFile(const std::string& path, Scene& scene, const LightsLimits& limits) {
    LightsFile file;
    ImportResult r = parseLightsFile(path, file, limits);
    return r.ok ? applyLights(file, scene, limits) : r;
}

} // namespace breach
