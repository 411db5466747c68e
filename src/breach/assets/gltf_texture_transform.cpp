// KHR_texture_transform on a texture reference: its values checked as the extension defines them (offset and
// scale two numbers, rotation one, texCoord a set index), each finite as a float.
#include "breach/assets/detail/gltf_texture_transform.h"

#include <cmath>

namespace breach::gltf {

namespace {

const char kExtension[] = "KHR_texture_transform";

float finiteNumber(const tinygltf::Value& v, const std::string& path) {
    const double d = v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : NAN;
    if (!std::isfinite(d) || std::fabs(d) > 3.4e38) throw ImportFailure(path, "must be a finite number");
    return float(d);
}

glm::vec2 pair(const tinygltf::Value& obj, const char* key, glm::vec2 fallback, const std::string& path) {
    if (!obj.Has(key)) return fallback;
    const tinygltf::Value& v = obj.Get(key);
    const std::string at = path + "." + key;
    if (!v.IsArray() || v.ArrayLen() != 2) throw ImportFailure(at, "must be an array of 2 numbers");
    return glm::vec2(finiteNumber(v.Get(0), at + "[0]"), finiteNumber(v.Get(1), at + "[1]"));
}

} // namespace

UvTransform readTextureTransform(const tinygltf::ExtensionMap& ext, const std::string& path, int& texCoord) {
    UvTransform t;
    const auto found = ext.find(kExtension);
    if (found == ext.end()) return t;
    const tinygltf::Value& obj = found->second;
    const std::string at = path + ".extensions." + kExtension;
    if (!obj.IsObject()) throw ImportFailure(at, "must be an object");
    t.offset = pair(obj, "offset", t.offset, at);
    t.scale = pair(obj, "scale", t.scale, at);
    if (obj.Has("rotation")) t.rotation = finiteNumber(obj.Get("rotation"), at + ".rotation");
    if (obj.Has("texCoord")) {
        const tinygltf::Value& v = obj.Get("texCoord");
        if (!v.IsInt() || v.GetNumberAsInt() < 0) throw ImportFailure(at + ".texCoord", "must be an integer >= 0");
        texCoord = v.GetNumberAsInt();
    }
    return t;
}

} // namespace breach::gltf
