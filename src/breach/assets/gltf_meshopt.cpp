// EXT_meshopt_compression (KhronosGroup/glTF extensions/2.0/Vendor/EXT_meshopt_compression): the extension's JSON
// rules, its fallback buffers, and the decode of every compressed bufferView into the bytes its accessors read.
// Sizes come from the JSON and are checked, overflow-safe, before any allocation; the streams themselves are
// decoded by meshopt_decode.cpp, which never reads or writes outside the ranges checked here.
#include "breach/assets/detail/gltf_meshopt.h"

#include "breach/assets/detail/gltf_validate.h"

#include <tiny_gltf.h>

#include <climits>
#include <cstring>

namespace breach::gltf {

namespace {

using nlohmann::json;

constexpr const char* kMeshopt = "EXT_meshopt_compression";

const json* meshoptObject(const json& object) {
    const auto ext = object.find("extensions");
    if (ext == object.end()) return nullptr; // checkSchema: extensions, when present, is an object of objects
    const auto found = ext->find(kMeshopt);
    return found == ext->end() ? nullptr : &*found;
}

const json& meshoptArray(const json& doc, const char* name) {
    static const json kEmpty = json::array();
    const auto found = doc.find(name);
    return found == doc.end() ? kEmpty : *found;
}

bool meshoptListed(const json& doc, const char* array, const char* name) {
    for (const json& e : meshoptArray(doc, array))
        if (e == name) return true;
    return false;
}

// The extension's own properties, with checkSchema's messages for the same kinds of mistake.
uint64_t meshoptCount(const json& object, const char* key, const std::string& path, bool required, uint64_t absent = 0) {
    const auto found = object.find(key);
    if (found == object.end()) {
        if (required) throw ImportFailure(path + "." + key, "required property missing");
        return absent;
    }
    if (!found->is_number_unsigned()) throw ImportFailure(path + "." + key, "expected a non-negative integer");
    return found->get<uint64_t>();
}

std::string meshoptString(const json& object, const char* key, const std::string& path, const char* absent) {
    const auto found = object.find(key);
    if (found == object.end()) {
        if (!absent) throw ImportFailure(path + "." + key, "required property missing");
        return absent;
    }
    if (!found->is_string()) throw ImportFailure(path + "." + key, "expected a string");
    return found->get<std::string>();
}

MeshoptMode parseMeshoptMode(const std::string& name, const std::string& path) {
    if (name == "ATTRIBUTES") return MeshoptMode::Attributes;
    if (name == "TRIANGLES") return MeshoptMode::Triangles;
    if (name == "INDICES") return MeshoptMode::Indices;
    throw ImportFailure(path, "'" + name + "' is not ATTRIBUTES, TRIANGLES or INDICES");
}

MeshoptFilter parseMeshoptFilter(const std::string& name, const std::string& path) {
    if (name == "NONE") return MeshoptFilter::None;
    if (name == "OCTAHEDRAL") return MeshoptFilter::Octahedral;
    if (name == "QUATERNION") return MeshoptFilter::Quaternion;
    if (name == "EXPONENTIAL") return MeshoptFilter::Exponential;
    throw ImportFailure(path, "'" + name + "' is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
}

// The spec's `fallback: true` marker (optional: a placeholder needs only the extension to be required).
bool flaggedFallback(const json& buffer, const std::string& path) {
    const json* ext = meshoptObject(buffer);
    if (!ext) return false;
    const auto flag = ext->find("fallback");
    if (flag == ext->end()) return false;
    if (!flag->is_boolean()) throw ImportFailure(path + ".extensions." + kMeshopt + ".fallback", "expected a boolean");
    return flag->get<bool>();
}

// One bufferView's extension object, every rule of the spec's "JSON schema updates" section.
MeshoptView readMeshoptView(const json& doc, size_t index, bool binary) {
    const json& view = meshoptArray(doc, "bufferViews")[index];
    const json& buffers = meshoptArray(doc, "buffers");
    const std::string path = at("bufferViews", index) + ".extensions." + kMeshopt;
    const json& ext = *meshoptObject(view);
    MeshoptView v;
    v.view = index;
    const uint64_t source = meshoptCount(ext, "buffer", path, true);
    v.sourceOffset = meshoptCount(ext, "byteOffset", path, false);
    v.sourceLength = meshoptCount(ext, "byteLength", path, true);
    v.layout.stride = meshoptCount(ext, "byteStride", path, true);
    v.layout.count = meshoptCount(ext, "count", path, true);
    v.layout.mode = parseMeshoptMode(meshoptString(ext, "mode", path, nullptr), path + ".mode");
    v.layout.filter = parseMeshoptFilter(meshoptString(ext, "filter", path, "NONE"), path + ".filter");
    if (std::string broken = checkMeshoptLayout(v.layout); !broken.empty()) throw ImportFailure(path, broken);
    if (source >= buffers.size())
        throw ImportFailure(path + ".buffer", "index " + std::to_string(source) + " >= buffer count " + std::to_string(buffers.size()));
    const std::string sourceName = at("buffers", size_t(source));
    if (flaggedFallback(buffers[source], sourceName) || isMeshoptPlaceholder(doc, size_t(source), binary))
        throw ImportFailure(path + ".buffer", sourceName + " is a fallback buffer, which holds no compressed data");
    const uint64_t sourceSize = buffers[source].at("byteLength").get<uint64_t>();
    uint64_t end = 0;
    if (__builtin_add_overflow(v.sourceOffset, v.sourceLength, &end) || end > sourceSize)
        throw ImportFailure(path, "byteOffset " + std::to_string(v.sourceOffset) + " + byteLength " + std::to_string(v.sourceLength) +
                                      " > " + sourceName + ".byteLength " + std::to_string(sourceSize));
    // The decoded bytes are exactly the parent bufferView; its own byteStride, when given, must agree.
    const std::string parent = at("bufferViews", index);
    const uint64_t parentLength = view.at("byteLength").get<uint64_t>();
    uint64_t decoded = 0;
    const std::string product = "count " + std::to_string(v.layout.count) + " x byteStride " + std::to_string(v.layout.stride);
    if (__builtin_mul_overflow(v.layout.count, v.layout.stride, &decoded)) throw ImportFailure(path, product + " overflows");
    if (decoded != parentLength)
        throw ImportFailure(path, product + " = " + std::to_string(decoded) + " != " + parent + ".byteLength " + std::to_string(parentLength));
    if (const auto stride = view.find("byteStride"); stride != view.end() && stride->get<uint64_t>() != v.layout.stride)
        throw ImportFailure(path + ".byteStride", std::to_string(v.layout.stride) + " != " + parent + ".byteStride " +
                                                      std::to_string(stride->get<uint64_t>()));
    v.source = size_t(source);
    return v;
}

// Fallback buffers: markers well-formed, data omitted only where the spec allows it, placeholders within the budget.
void planMeshoptBuffers(const json& doc, bool binary, bool required, const ImportLimits& limits, MeshoptPlan& plan) {
    const json& buffers = meshoptArray(doc, "buffers");
    uint64_t total = 0;
    for (size_t b = 0; b < buffers.size(); ++b) {
        const std::string path = at("buffers", b);
        const bool noData = !buffers[b].contains("uri") && !(binary && b == 0);
        if (flaggedFallback(buffers[b], path) && noData && !required)
            throw ImportFailure(path, std::string("a fallback buffer without uri needs ") + kMeshopt + " in extensionsRequired");
        if (!isMeshoptPlaceholder(doc, b, binary)) continue;
        const uint64_t length = buffers[b].at("byteLength").get<uint64_t>();
        if (__builtin_add_overflow(total, length, &total) || total > limits.maxMeshoptBytes)
            throw ImportFailure(path + ".byteLength", "buffers decoded from " + std::string(kMeshopt) + " take " +
                                                          (total < length ? std::string("over 2^64") : std::to_string(total)) +
                                                          " bytes, over the limit of " + std::to_string(limits.maxMeshoptBytes));
        plan.placeholders.emplace_back(b, length);
    }
}

// What may not read a fallback buffer: a bufferView without the extension, an image (decoded before the streams).
void checkFallbackUsers(const json& doc, bool binary) {
    const json& views = meshoptArray(doc, "bufferViews");
    const json& buffers = meshoptArray(doc, "buffers");
    for (size_t i = 0; i < views.size(); ++i) {
        if (meshoptObject(views[i])) continue;
        const uint64_t b = views[i].at("buffer").get<uint64_t>();
        if (b >= buffers.size()) continue; // validateBufferViews names it
        const std::string name = at("buffers", size_t(b));
        if (flaggedFallback(buffers[b], name) || isMeshoptPlaceholder(doc, size_t(b), binary))
            throw ImportFailure(at("bufferViews", i) + ".buffer", name + " is a fallback buffer, which only bufferViews with " +
                                                                      kMeshopt + " may use");
    }
    const json& images = meshoptArray(doc, "images");
    for (size_t i = 0; i < images.size(); ++i) {
        const auto view = images[i].find("bufferView");
        if (view == images[i].end() || view->get<uint64_t>() >= views.size()) continue;
        const json& parent = views[view->get<uint64_t>()];
        const uint64_t b = parent.at("buffer").get<uint64_t>();
        if (meshoptObject(parent) && b < buffers.size() && isMeshoptPlaceholder(doc, size_t(b), binary))
            throw ImportFailure(at("images", i) + ".bufferView", at("bufferViews", view->get<uint64_t>()) +
                                                                     " is compressed, and images are read before streams are decoded");
    }
}

void requireMeshoptRange(uint64_t offset, uint64_t length, size_t size, const std::string& path, const std::string& what) {
    uint64_t end = 0;
    if (__builtin_add_overflow(offset, length, &end) || end > size)
        throw ImportFailure(path, "byteOffset " + std::to_string(offset) + " + byteLength " + std::to_string(length) + " > " + what +
                                      " size " + std::to_string(size));
}

} // namespace

bool isMeshoptPlaceholder(const json& doc, size_t index, bool binary) {
    const json& buffers = meshoptArray(doc, "buffers");
    return haveMeshoptDecoder() && index < buffers.size() && !buffers[index].contains("uri") && !(binary && index == 0) &&
           meshoptListed(doc, "extensionsRequired", kMeshopt);
}

MeshoptPlan planMeshopt(const json& doc, bool binary, const ImportLimits& limits) {
    MeshoptPlan plan;
    const bool required = meshoptListed(doc, "extensionsRequired", kMeshopt);
    const json& views = meshoptArray(doc, "bufferViews");
    bool compressed = false;
    for (const json& view : views) compressed = compressed || meshoptObject(view);
    if (!haveMeshoptDecoder()) {
        if (required) throw ImportFailure("extensionsRequired", std::string(kMeshopt) + " needs meshoptimizer, which this build has not");
        return plan; // the uncompressed data is there: read it as a loader without the extension would
    }
    planMeshoptBuffers(doc, binary, required, limits, plan);
    checkFallbackUsers(doc, binary);
    if (!compressed) return plan;
    for (size_t i = 0; i < views.size(); ++i)
        if (meshoptObject(views[i])) plan.views.push_back(readMeshoptView(doc, i, binary));
    return plan;
}

std::vector<uint8_t> documentForTinygltf(const json& doc, const MeshoptPlan& plan, const GlbChunks* glb) {
    if (plan.placeholders.empty()) return {};
    json patched = doc;
    for (const auto& placeholder : plan.placeholders) {
        json& buffer = patched["buffers"][placeholder.first];
        buffer["uri"] = "data:application/octet-stream;base64,AA=="; // one zero byte; decodeMeshoptViews sizes it
        buffer["byteLength"] = 1;
    }
    std::string text = patched.dump();
    if (!glb) return std::vector<uint8_t>(text.begin(), text.end());
    return rebuildGlb(std::move(text), *glb);
}

void decodeMeshoptViews(const MeshoptPlan& plan, tinygltf::Model& model) {
    for (const auto& [b, length] : plan.placeholders) model.buffers[b].data.assign(size_t(length), 0); // within budget
    for (const MeshoptView& v : plan.views) {
        const std::string path = at("bufferViews", v.view) + ".extensions." + kMeshopt;
        const tinygltf::BufferView& view = model.bufferViews[v.view];
        if (view.buffer < 0 || size_t(view.buffer) >= model.buffers.size())
            throw ImportFailure(at("bufferViews", v.view) + ".buffer",
                                "index " + std::to_string(view.buffer) + " >= buffer count " + std::to_string(model.buffers.size()));
        std::vector<unsigned char>& target = model.buffers[size_t(view.buffer)].data;
        const std::vector<unsigned char>& source = model.buffers[v.source].data;
        requireMeshoptRange(v.sourceOffset, v.sourceLength, source.size(), path, at("buffers", v.source));
        requireMeshoptRange(view.byteOffset, view.byteLength, target.size(), at("bufferViews", v.view), at("buffers", size_t(view.buffer)));
        // Decoding a stream over itself would read bytes it has already replaced.
        if (size_t(view.buffer) == v.source && view.byteOffset < v.sourceOffset + v.sourceLength &&
            v.sourceOffset < view.byteOffset + view.byteLength)
            throw ImportFailure(path, "the compressed stream overlaps the bytes it decodes to");
        const std::string why =
            decodeMeshoptStream(source.data() + v.sourceOffset, size_t(v.sourceLength), v.layout, target.data() + view.byteOffset);
        if (!why.empty()) throw ImportFailure(path, why);
    }
}

} // namespace breach::gltf
