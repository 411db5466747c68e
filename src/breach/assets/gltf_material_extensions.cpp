// KHR_materials_unlit, KHR_materials_ior, KHR_materials_specular and KHR_materials_clearcoat as the importer fills
// MaterialExtensions: ranges from the extensions' JSON schemas, every number finite as a float.
#include "breach/assets/detail/gltf_material_extensions.h"

#include "breach/assets/detail/gltf_validate.h"

namespace breach::gltf {

namespace {

// A number member of an extension object, or `fallback` where it is absent.
double number(const tinygltf::Value& obj, const char* key, double fallback, const std::string& path) {
    if (!obj.Has(key)) return fallback;
    const tinygltf::Value& v = obj.Get(key);
    const double d = v.IsNumber() || v.IsInt() ? v.GetNumberAsDouble() : NAN;
    if (!finiteAsFloat(d)) throw ImportFailure(path + "." + key, "must be a finite number");
    return d;
}

double unitNumber(const tinygltf::Value& obj, const char* key, double fallback, const std::string& path) {
    const double d = number(obj, key, fallback, path);
    if (d < 0 || d > 1) throw ImportFailure(path + "." + key, "must be in 0..1");
    return d;
}

const tinygltf::Value* extensionObject(const tinygltf::Material& src, const char* name, const std::string& path) {
    const auto found = src.extensions.find(name);
    if (found == src.extensions.end()) return nullptr;
    if (!found->second.IsObject()) throw ImportFailure(path + ".extensions." + name, "must be an object");
    return &found->second;
}

int textureMember(const tinygltf::Value& obj, const char* key, const std::string& path, bool srgb,
                  const ExtensionTexture& texture, float* scale = nullptr) {
    if (!obj.Has(key)) return -1;
    return texture(obj.Get(key), path + "." + key, srgb, scale);
}

void readSpecular(const tinygltf::Value& obj, const std::string& at, const ExtensionTexture& texture,
                  MaterialExtensions& ext) {
    ext.specular = float(unitNumber(obj, "specularFactor", 1.0, at));
    if (obj.Has("specularColorFactor")) {
        const tinygltf::Value& c = obj.Get("specularColorFactor");
        const std::string cp = at + ".specularColorFactor";
        if (!c.IsArray() || c.ArrayLen() != 3) throw ImportFailure(cp, "must be an array of 3 numbers");
        for (int k = 0; k < 3; ++k) {
            const double d = c.Get(k).IsNumber() || c.Get(k).IsInt() ? c.Get(k).GetNumberAsDouble() : NAN;
            const std::string kp = cp + "[" + std::to_string(k) + "]";
            if (!finiteAsFloat(d)) throw ImportFailure(kp, "must be a finite number");
            if (d < 0) throw ImportFailure(kp, "must be >= 0");
            ext.specularColor[k] = float(d);
        }
    }
    ext.specularTexture = textureMember(obj, "specularTexture", at, false, texture);
    ext.specularColorTexture = textureMember(obj, "specularColorTexture", at, true, texture);
}

void readClearcoat(const tinygltf::Value& obj, const std::string& at, const ExtensionTexture& texture,
                   MaterialExtensions& ext) {
    ext.clearcoat = float(unitNumber(obj, "clearcoatFactor", 0.0, at));
    ext.clearcoatRoughness = float(unitNumber(obj, "clearcoatRoughnessFactor", 0.0, at));
    ext.clearcoatTexture = textureMember(obj, "clearcoatTexture", at, false, texture);
    ext.clearcoatRoughnessTexture = textureMember(obj, "clearcoatRoughnessTexture", at, false, texture);
    ext.clearcoatNormalTexture = textureMember(obj, "clearcoatNormalTexture", at, false, texture, &ext.clearcoatNormalScale);
}

} // namespace

int checkExtensionTextureInfo(const tinygltf::Value& info, const std::string& path, size_t textureCount, float* scale) {
    if (!info.IsObject()) throw ImportFailure(path, "must be an object");
    if (!info.Has("index") || !info.Get("index").IsInt()) throw ImportFailure(path + ".index", "must be an integer");
    const int index = info.Get("index").GetNumberAsInt();
    if (index < 0 || size_t(index) >= textureCount)
        throw ImportFailure(path + ".index", "texture " + std::to_string(index) + " does not exist (" +
                                                 std::to_string(textureCount) + " textures)");
    int texCoord = 0;
    if (info.Has("texCoord")) {
        const tinygltf::Value& t = info.Get("texCoord");
        if (!t.IsInt() || t.GetNumberAsInt() < 0) throw ImportFailure(path + ".texCoord", "must be an integer >= 0");
        texCoord = t.GetNumberAsInt();
    }
    if (scale) *scale = float(number(info, "scale", 1.0, path));
    return texCoord;
}

MaterialExtensions readMaterialExtensions(const tinygltf::Material& src, const std::string& path,
                                          const ExtensionTexture& texture) {
    MaterialExtensions ext;
    const std::string prefix = path + ".extensions.";
    if (const tinygltf::Value* unlit = extensionObject(src, "KHR_materials_unlit", path)) {
        (void)unlit;
        // The extension's rule: base colour (and vertex colour) only; the other properties are the fallback for
        // viewers without it and are not read here. The extensions below are excluded with it by their specs.
        ext.unlit = true;
        return ext;
    }
    if (const tinygltf::Value* ior = extensionObject(src, "KHR_materials_ior", path)) {
        const std::string at = prefix + "KHR_materials_ior";
        const double v = number(*ior, "ior", 1.5, at);
        if (!(v == 0 || v >= 1)) throw ImportFailure(at + ".ior", "must be 0 or >= 1");
        ext.ior = float(v);
    }
    if (const tinygltf::Value* spec = extensionObject(src, "KHR_materials_specular", path))
        readSpecular(*spec, prefix + "KHR_materials_specular", texture, ext);
    if (const tinygltf::Value* coat = extensionObject(src, "KHR_materials_clearcoat", path))
        readClearcoat(*coat, prefix + "KHR_materials_clearcoat", texture, ext);
    return ext;
}

} // namespace breach::gltf
