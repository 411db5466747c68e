// Vertex attribute storage formats: glTF 2.0 3.7.2.1's table, and KHR_mesh_quantization's, which adds 8- and 16-bit
// integers (normalized or not) for positions and UVs and normalized ones for normals and tangents. Integer storage
// is converted to float at import (the Scene holds floats); gltfpack's outputs use it by default.
#include "breach/assets/detail/gltf_quantization.h"

#include "breach/assets/detail/gltf_validate.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>

namespace breach::gltf {

namespace {

// One bit per (componentType, normalized) storage.
enum Storage : uint32_t {
    kFloat = 1u << 0,
    kByte = 1u << 1, kByteNorm = 1u << 2, kUbyte = 1u << 3, kUbyteNorm = 1u << 4,
    kShort = 1u << 5, kShortNorm = 1u << 6, kUshort = 1u << 7, kUshortNorm = 1u << 8,
};
constexpr uint32_t kAnyInteger = kByte | kByteNorm | kUbyte | kUbyteNorm | kShort | kShortNorm | kUshort | kUshortNorm;

uint32_t storageOf(const tinygltf::Accessor& a) {
    const bool n = a.normalized;
    switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return kFloat; // `normalized` on a float is meaningless; read as before
    case TINYGLTF_COMPONENT_TYPE_BYTE: return n ? kByteNorm : kByte;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return n ? kUbyteNorm : kUbyte;
    case TINYGLTF_COMPONENT_TYPE_SHORT: return n ? kShortNorm : kShort;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return n ? kUshortNorm : kUshort;
    default: return 0; // UNSIGNED_INT is for indices only
    }
}

struct AttributeRule {
    int type;                  // TINYGLTF_TYPE_VEC2/3/4
    int otherType;             // a second legal type (COLOR_n: VEC3 or VEC4), else 0
    uint32_t core, quantized;  // legal storages without / with KHR_mesh_quantization
    const char *coreText, *quantizedText;
};

// The specifications' tables. The TEXCOORD core text is the importer's message from before quantization.
bool ruleFor(const std::string& name, AttributeRule& rule) {
    static const AttributeRule kPosition{TINYGLTF_TYPE_VEC3, 0, kFloat, kFloat | kAnyInteger, "VEC3 FLOAT",
                                         "VEC3 FLOAT or BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT, normalized or not"};
    static const AttributeRule kNormal{TINYGLTF_TYPE_VEC3, 0, kFloat, kFloat | kByteNorm | kShortNorm, "VEC3 FLOAT",
                                       "VEC3 FLOAT or normalized BYTE/SHORT"};
    static const AttributeRule kTangent{TINYGLTF_TYPE_VEC4, 0, kFloat, kFloat | kByteNorm | kShortNorm, "VEC4 FLOAT",
                                        "VEC4 FLOAT or normalized BYTE/SHORT"};
    static const AttributeRule kTexcoord{TINYGLTF_TYPE_VEC2, 0, kFloat | kUbyteNorm | kUshortNorm, kFloat | kAnyInteger,
                                         "VEC2 FLOAT or normalized UNSIGNED_BYTE/SHORT",
                                         "VEC2 FLOAT or BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT, normalized or not"};
    // KHR_mesh_quantization leaves COLOR_n as the core specification has it.
    static const AttributeRule kColor{TINYGLTF_TYPE_VEC4, TINYGLTF_TYPE_VEC3, kFloat | kUbyteNorm | kUshortNorm,
                                      kFloat | kUbyteNorm | kUshortNorm,
                                      "VEC3 or VEC4 FLOAT or normalized UNSIGNED_BYTE/SHORT",
                                      "VEC3 or VEC4 FLOAT or normalized UNSIGNED_BYTE/SHORT"};
    if (name == "POSITION") rule = kPosition;
    else if (name == "NORMAL") rule = kNormal;
    else if (name == "TANGENT") rule = kTangent;
    else if (name.compare(0, 9, "TEXCOORD_") == 0) rule = kTexcoord;
    else if (name.compare(0, 6, "COLOR_") == 0) rule = kColor;
    else return false;
    return true;
}

template <typename T>
T loadLe(const uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v); // little-endian host, unaligned bytes
    return v;
}

} // namespace

bool usesMeshQuantization(const tinygltf::Model& model) {
    return std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_mesh_quantization") !=
           model.extensionsUsed.end();
}

void requireAttributeFormat(const std::string& name, const tinygltf::Accessor& a, bool quantized, const std::string& path) {
    AttributeRule rule{};
    if (!ruleFor(name, rule)) return;
    const uint32_t storage = storageOf(a);
    const bool typeOk = a.type == rule.type || (rule.otherType != 0 && a.type == rule.otherType);
    if (typeOk && (storage & (quantized ? rule.quantized : rule.core))) return;
    const size_t components = elementSize(a) / std::max<size_t>(1, componentSize(a.componentType));
    std::string why = std::string("must be ") + (quantized ? rule.quantizedText : rule.coreText) + ", got " +
                      (a.normalized ? "normalized " : "") + componentTypeName(a.componentType) + " with " +
                      std::to_string(components) + " components";
    if (!quantized && typeOk && (storage & rule.quantized)) why += " (allowed by KHR_mesh_quantization, which the file does not use)";
    throw ImportFailure(path, why);
}

double readStoredComponent(const uint8_t* p, int componentType, bool normalized) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return loadLe<float>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return loadLe<uint32_t>(p); // indices: never normalized
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? p[0] / 255.0 : p[0];
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        const uint16_t c = loadLe<uint16_t>(p);
        return normalized ? c / 65535.0 : c;
    }
    // Signed: -128 and -32768 would decode below -1, hence the clamp (KHR_mesh_quantization's int-to-float table).
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const int8_t c = loadLe<int8_t>(p);
        return normalized ? std::max(c / 127.0, -1.0) : c;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
        const int16_t c = loadLe<int16_t>(p);
        return normalized ? std::max(c / 32767.0, -1.0) : c;
    }
    default: return 0.0;
    }
}

const char* componentTypeName(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "?";
    }
}

} // namespace breach::gltf
