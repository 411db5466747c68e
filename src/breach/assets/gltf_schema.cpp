// Table-driven type checks of the glTF JSON (the part of the glTF 2.0 schema the importer reads), plus the checks
// on extensionsRequired and on buffer/image sources, which must run before tinygltf loads anything.
#include "breach/assets/detail/gltf_schema.h"
#include "breach/assets/detail/gltf_extensions.h"
#include "breach/assets/detail/gltf_meshopt.h"

#include <climits>

namespace breach::gltf {

namespace {

using nlohmann::json;

enum class Kind { End, String, Index, Count, Number, Bool, Object, NumberArray, IndexArray, StringArray, ObjectArray, IndexMap };

struct Field {
    const char* key;
    Kind kind;
    bool required;
    const Field* fields; // members of an Object, or of each element of an ObjectArray
};

constexpr Field kEnd{nullptr, Kind::End, false, nullptr};

const Field kTextureInfo[] = {{"index", Kind::Index, true, nullptr}, {"texCoord", Kind::Index, false, nullptr},
                              {"scale", Kind::Number, false, nullptr}, {"strength", Kind::Number, false, nullptr}, kEnd};
const Field kPbr[] = {{"baseColorFactor", Kind::NumberArray, false, nullptr},
                      {"baseColorTexture", Kind::Object, false, kTextureInfo},
                      {"metallicFactor", Kind::Number, false, nullptr}, {"roughnessFactor", Kind::Number, false, nullptr},
                      {"metallicRoughnessTexture", Kind::Object, false, kTextureInfo}, kEnd};
const Field kMaterial[] = {{"pbrMetallicRoughness", Kind::Object, false, kPbr},
                           {"normalTexture", Kind::Object, false, kTextureInfo},
                           {"occlusionTexture", Kind::Object, false, kTextureInfo},
                           {"emissiveTexture", Kind::Object, false, kTextureInfo},
                           {"emissiveFactor", Kind::NumberArray, false, nullptr}, {"alphaMode", Kind::String, false, nullptr},
                           {"alphaCutoff", Kind::Number, false, nullptr}, {"doubleSided", Kind::Bool, false, nullptr}, kEnd};
const Field kDraco[] = {{"bufferView", Kind::Index, true, nullptr}, {"attributes", Kind::IndexMap, true, nullptr}, kEnd};
const Field kPrimitiveExtensions[] = {{"KHR_draco_mesh_compression", Kind::Object, false, kDraco}, kEnd};
const Field kPrimitive[] = {{"attributes", Kind::IndexMap, true, nullptr}, {"indices", Kind::Index, false, nullptr},
                            {"material", Kind::Index, false, nullptr}, {"mode", Kind::Count, false, nullptr},
                            {"targets", Kind::ObjectArray, false, nullptr},
                            {"extensions", Kind::Object, false, kPrimitiveExtensions}, kEnd};
const Field kMesh[] = {{"primitives", Kind::ObjectArray, true, kPrimitive}, {"weights", Kind::NumberArray, false, nullptr}, kEnd};
const Field kLightRef[] = {{"light", Kind::Index, true, nullptr}, kEnd};
const Field kNodeExtensions[] = {{"KHR_lights_punctual", Kind::Object, false, kLightRef}, kEnd};
const Field kNode[] = {{"camera", Kind::Index, false, nullptr}, {"children", Kind::IndexArray, false, nullptr},
                       {"skin", Kind::Index, false, nullptr}, {"matrix", Kind::NumberArray, false, nullptr},
                       {"mesh", Kind::Index, false, nullptr}, {"rotation", Kind::NumberArray, false, nullptr},
                       {"scale", Kind::NumberArray, false, nullptr}, {"translation", Kind::NumberArray, false, nullptr},
                       {"weights", Kind::NumberArray, false, nullptr}, {"extensions", Kind::Object, false, kNodeExtensions}, kEnd};
const Field kScene[] = {{"nodes", Kind::IndexArray, false, nullptr}, kEnd};
const Field kSparseIndices[] = {{"bufferView", Kind::Index, true, nullptr}, {"byteOffset", Kind::Index, false, nullptr},
                                {"componentType", Kind::Count, true, nullptr}, kEnd};
const Field kSparseValues[] = {{"bufferView", Kind::Index, true, nullptr}, {"byteOffset", Kind::Index, false, nullptr}, kEnd};
const Field kSparse[] = {{"count", Kind::Index, true, nullptr}, {"indices", Kind::Object, true, kSparseIndices},
                         {"values", Kind::Object, true, kSparseValues}, kEnd};
const Field kAccessor[] = {{"bufferView", Kind::Index, false, nullptr}, {"byteOffset", Kind::Count, false, nullptr},
                           {"componentType", Kind::Count, true, nullptr}, {"normalized", Kind::Bool, false, nullptr},
                           {"count", Kind::Count, true, nullptr}, {"type", Kind::String, true, nullptr},
                           {"max", Kind::NumberArray, false, nullptr}, {"min", Kind::NumberArray, false, nullptr},
                           {"sparse", Kind::Object, false, kSparse}, kEnd};
const Field kBufferView[] = {{"buffer", Kind::Index, true, nullptr}, {"byteOffset", Kind::Count, false, nullptr},
                             {"byteLength", Kind::Count, true, nullptr}, {"byteStride", Kind::Count, false, nullptr},
                             {"target", Kind::Count, false, nullptr}, kEnd};
const Field kBuffer[] = {{"uri", Kind::String, false, nullptr}, {"byteLength", Kind::Count, true, nullptr}, kEnd};
const Field kImage[] = {{"uri", Kind::String, false, nullptr}, {"mimeType", Kind::String, false, nullptr},
                        {"bufferView", Kind::Index, false, nullptr}, kEnd};
const Field kWebp[] = {{"source", Kind::Index, true, nullptr}, kEnd};
const Field kTextureExtensions[] = {{"EXT_texture_webp", Kind::Object, false, kWebp}, kEnd};
const Field kTexture[] = {{"sampler", Kind::Index, false, nullptr}, {"source", Kind::Index, false, nullptr},
                          {"extensions", Kind::Object, false, kTextureExtensions}, kEnd};
const Field kSampler[] = {{"magFilter", Kind::Count, false, nullptr}, {"minFilter", Kind::Count, false, nullptr},
                          {"wrapS", Kind::Count, false, nullptr}, {"wrapT", Kind::Count, false, nullptr}, kEnd};
const Field kPerspective[] = {{"aspectRatio", Kind::Number, false, nullptr}, {"yfov", Kind::Number, true, nullptr},
                              {"zfar", Kind::Number, false, nullptr}, {"znear", Kind::Number, true, nullptr}, kEnd};
const Field kOrthographic[] = {{"xmag", Kind::Number, true, nullptr}, {"ymag", Kind::Number, true, nullptr},
                               {"zfar", Kind::Number, true, nullptr}, {"znear", Kind::Number, true, nullptr}, kEnd};
const Field kCamera[] = {{"type", Kind::String, true, nullptr}, {"perspective", Kind::Object, false, kPerspective},
                         {"orthographic", Kind::Object, false, kOrthographic}, kEnd};
const Field kSpot[] = {{"innerConeAngle", Kind::Number, false, nullptr}, {"outerConeAngle", Kind::Number, false, nullptr}, kEnd};
const Field kLight[] = {{"type", Kind::String, true, nullptr}, {"color", Kind::NumberArray, false, nullptr},
                        {"intensity", Kind::Number, false, nullptr}, {"range", Kind::Number, false, nullptr},
                        {"spot", Kind::Object, false, kSpot}, kEnd};
const Field kLights[] = {{"lights", Kind::ObjectArray, false, kLight}, kEnd};
const Field kRootExtensions[] = {{"KHR_lights_punctual", Kind::Object, false, kLights}, kEnd};
const Field kAsset[] = {{"version", Kind::String, true, nullptr}, {"minVersion", Kind::String, false, nullptr}, kEnd};
const Field kRoot[] = {{"asset", Kind::Object, true, kAsset}, {"scene", Kind::Index, false, nullptr},
                       {"scenes", Kind::ObjectArray, false, kScene}, {"nodes", Kind::ObjectArray, false, kNode},
                       {"meshes", Kind::ObjectArray, false, kMesh}, {"accessors", Kind::ObjectArray, false, kAccessor},
                       {"bufferViews", Kind::ObjectArray, false, kBufferView}, {"buffers", Kind::ObjectArray, false, kBuffer},
                       {"materials", Kind::ObjectArray, false, kMaterial}, {"textures", Kind::ObjectArray, false, kTexture},
                       {"images", Kind::ObjectArray, false, kImage}, {"samplers", Kind::ObjectArray, false, kSampler},
                       {"cameras", Kind::ObjectArray, false, kCamera}, {"skins", Kind::ObjectArray, false, nullptr},
                       {"animations", Kind::ObjectArray, false, nullptr},
                       {"extensionsUsed", Kind::StringArray, false, nullptr},
                       {"extensionsRequired", Kind::StringArray, false, nullptr},
                       {"extensions", Kind::Object, false, kRootExtensions}, kEnd};

// tinygltf keeps indices in int: a larger value would wrap to a valid-looking one.
bool isIndex(const json& v) {
    return v.is_number_unsigned() && v.get<uint64_t>() <= uint64_t(INT_MAX);
}

void checkObject(const json& object, const std::string& path, const Field* fields);

std::string member(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

void checkValue(const json& v, const std::string& path, const Field& field) {
    auto fail = [&](const char* what) { throw ImportFailure(path, std::string("expected ") + what); };
    switch (field.kind) {
    case Kind::String: if (!v.is_string()) fail("a string"); break;
    case Kind::Index: if (!isIndex(v)) fail("an integer index 0..2147483647"); break;
    case Kind::Count: if (!v.is_number_unsigned()) fail("a non-negative integer"); break;
    case Kind::Number: if (!v.is_number()) fail("a number"); break;
    case Kind::Bool: if (!v.is_boolean()) fail("a boolean"); break;
    case Kind::Object: checkObject(v, path, field.fields); break;
    case Kind::NumberArray:
        if (!v.is_array()) fail("an array of numbers");
        for (const json& e : v)
            if (!e.is_number()) fail("an array of numbers");
        break;
    case Kind::IndexArray:
        if (!v.is_array()) fail("an array of indices");
        for (size_t i = 0; i < v.size(); ++i)
            if (!isIndex(v[i])) throw ImportFailure(path + "[" + std::to_string(i) + "]", "expected an integer index 0..2147483647");
        break;
    case Kind::StringArray:
        if (!v.is_array()) fail("an array of strings");
        for (const json& e : v)
            if (!e.is_string()) fail("an array of strings");
        break;
    case Kind::ObjectArray:
        if (!v.is_array()) fail("an array of objects");
        for (size_t i = 0; i < v.size(); ++i) checkObject(v[i], path + "[" + std::to_string(i) + "]", field.fields);
        break;
    case Kind::IndexMap:
        if (!v.is_object()) fail("an object");
        for (const auto& item : v.items())
            if (!isIndex(item.value())) throw ImportFailure(path + "." + item.key(), "expected an integer index 0..2147483647");
        break;
    case Kind::End: break;
    }
}

void checkObject(const json& object, const std::string& path, const Field* fields) {
    if (!object.is_object()) throw ImportFailure(path, "expected an object");
    for (const Field* f = fields; f && f->key; ++f) {
        const auto found = object.find(f->key);
        if (found == object.end()) {
            if (f->required) throw ImportFailure(member(path, f->key), "required property missing");
            continue;
        }
        checkValue(*found, member(path, f->key), *f);
    }
    if (const auto name = object.find("name"); name != object.end() && !name->is_string())
        throw ImportFailure(path + ".name", "expected a string");
    // Every extension's value is an object (glTF 2.0 schema, extension.schema.json).
    if (const auto ext = object.find("extensions"); ext != object.end()) {
        if (!ext->is_object()) throw ImportFailure(path + ".extensions", "expected an object");
        for (const auto& item : ext->items())
            if (!item.value().is_object()) throw ImportFailure(path + ".extensions." + item.key(), "expected an object");
    }
}

// tinygltf recognises only these data: headers and reads anything else as a file name.
bool tinygltfDecodesDataUri(const std::string& uri) {
    static const char* const kHeaders[] = {"data:application/octet-stream;base64,", "data:image/jpeg;base64,",
                                           "data:image/png;base64,", "data:image/bmp;base64,", "data:image/gif;base64,",
                                           "data:text/plain;base64,", "data:application/gltf-buffer;base64,"};
    for (const char* h : kHeaders)
        if (uri.compare(0, std::char_traits<char>::length(h), h) == 0) return true;
    return false;
}

void checkSource(const json& object, const std::string& path, FileGate& files) {
    const auto uri = object.find("uri");
    if (uri == object.end()) return;
    const std::string& text = uri->get_ref<const std::string&>();
    if (isDataUri(text)) {
        if (!tinygltfDecodesDataUri(text)) throw ImportFailure(path + ".uri", "unsupported data: URI (only base64 buffers and images)");
        return;
    }
    files.approve(text, path + ".uri");
}

} // namespace

void checkSchema(const json& doc) {
    if (!doc.is_object()) throw ImportFailure("json", "the document is not an object");
    checkObject(doc, "", kRoot);
}

void checkTinygltfPreconditions(const json& doc) {
    // tinygltf rejects these itself, but with a message that names no object.
    const auto accessors = doc.find("accessors");
    const size_t accessorCount = accessors == doc.end() ? 0 : accessors->size();
    for (size_t i = 0; i < accessorCount; ++i) {
        const uint64_t type = (*accessors)[i].at("componentType").get<uint64_t>();
        if (type < 5120 || type > 5126 || type == 5124)
            throw ImportFailure("accessors[" + std::to_string(i) + "].componentType", std::to_string(type) + " is not a glTF component type");
    }
    const auto meshes = doc.find("meshes");
    for (size_t m = 0; meshes != doc.end() && m < meshes->size(); ++m) {
        const json& primitives = (*meshes)[m].at("primitives");
        for (size_t p = 0; p < primitives.size(); ++p) {
            const auto indices = primitives[p].find("indices");
            if (indices != primitives[p].end() && indices->get<uint64_t>() >= accessorCount)
                throw ImportFailure("meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "].indices",
                                    "index " + std::to_string(indices->get<uint64_t>()) + " >= accessor count " + std::to_string(accessorCount));
        }
    }
}

void checkRequiredExtensions(const json& doc, Warnings& warnings) {
    const auto required = doc.find("extensionsRequired");
    if (required == doc.end()) return;
    for (size_t i = 0; i < required->size(); ++i) {
        const std::string& name = (*required)[i].get_ref<const std::string&>();
        const std::string path = "extensionsRequired[" + std::to_string(i) + "]";
        switch (extensionSupport(name)) {
        case ExtensionSupport::Read: break;
        case ExtensionSupport::Ignored: warnings.once("ext:" + name, path, "extension " + name + " is ignored"); break;
        case ExtensionSupport::Refused: throw ImportFailure(path, "extension " + name + " is not supported" + refusalNote(name));
        }
    }
}

void checkSources(const json& doc, FileGate& files, const GlbChunks* glb) {
    if (const auto buffers = doc.find("buffers"); buffers != doc.end()) {
        for (size_t i = 0; i < buffers->size(); ++i) {
            const json& buffer = (*buffers)[i];
            const std::string path = "buffers[" + std::to_string(i) + "]";
            const uint64_t byteLength = buffer.at("byteLength").get<uint64_t>();
            if (byteLength == 0) throw ImportFailure(path + ".byteLength", "must be at least 1");
            if (buffer.contains("uri")) {
                checkSource(buffer, path, files);
                continue;
            }
            if (isMeshoptPlaceholder(doc, i, glb != nullptr)) continue; // no data of its own: decoded streams fill it
            // glTF 2.0 5.10: only the first buffer of a GLB may omit uri, and it then is the BIN chunk.
            if (!glb) throw ImportFailure(path + ".uri", "required property missing");
            if (i != 0) throw ImportFailure(path + ".uri", "only buffers[0] of a GLB may use the BIN chunk");
            if (!glb->bin) throw ImportFailure(path, "refers to the BIN chunk, which is absent");
            if (byteLength > glb->binSize)
                throw ImportFailure(path + ".byteLength", std::to_string(byteLength) + " > BIN chunk size " + std::to_string(glb->binSize));
        }
    }
    if (const auto images = doc.find("images"); images != doc.end()) {
        for (size_t i = 0; i < images->size(); ++i) {
            const json& image = (*images)[i];
            const std::string path = "images[" + std::to_string(i) + "]";
            if (image.contains("uri") == image.contains("bufferView"))
                throw ImportFailure(path, "needs exactly one of uri and bufferView");
            if (image.contains("bufferView") && !image.contains("mimeType"))
                throw ImportFailure(path + ".mimeType", "required with bufferView");
            checkSource(image, path, files);
        }
    }
}

} // namespace breach::gltf
