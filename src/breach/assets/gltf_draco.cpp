// KHR_draco_mesh_compression: each primitive's stream decoded by libdraco, checked against the primitive's accessors
// (the extension requires them to describe the decoded data) and handed on as ordinary accessors. detail/gltf_draco.h
// lists the checks and says why tinygltf's own draco path is not used.
#include "breach/assets/detail/gltf_draco.h"

#include "breach/assets/detail/gltf_validate.h"

#include <tiny_gltf.h>

#if BREACH_HAVE_DRACO
#include <draco/compression/decode.h>
#include <draco/compression/point_cloud/point_cloud_decoder.h>
#include <draco/core/varint_decoding.h>
#include <draco/metadata/metadata_decoder.h>
#endif

#include <cstring>

namespace breach::gltf {

#if BREACH_HAVE_DRACO
namespace {

// The glTF component types draco can decode into; draco's other types (64-bit, bool, INT32) have no glTF accessor.
struct TypePair {
    draco::DataType draco;
    int gltf;
    const char* name;
};
const TypePair kTypes[] = {{draco::DT_INT8, TINYGLTF_COMPONENT_TYPE_BYTE, "BYTE"},
                           {draco::DT_UINT8, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, "UNSIGNED_BYTE"},
                           {draco::DT_INT16, TINYGLTF_COMPONENT_TYPE_SHORT, "SHORT"},
                           {draco::DT_UINT16, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, "UNSIGNED_SHORT"},
                           {draco::DT_UINT32, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, "UNSIGNED_INT"},
                           {draco::DT_FLOAT32, TINYGLTF_COMPONENT_TYPE_FLOAT, "FLOAT"}};

int gltfType(draco::DataType type) {
    for (const TypePair& t : kTypes)
        if (t.draco == type) return t.gltf;
    return -1;
}

std::string gltfTypeName(int type) {
    for (const TypePair& t : kTypes)
        if (t.gltf == type) return t.name;
    return "componentType " + std::to_string(type);
}

std::string dracoTypeName(draco::DataType type) {
    const int gltf = gltfType(type);
    return gltf >= 0 ? gltfTypeName(gltf) : "draco data type " + std::to_string(int(type));
}

// The extension object; checkSchema made bufferView an index and attributes a map of indices.
struct DracoRequest {
    int bufferView = -1;
    std::vector<std::pair<std::string, uint32_t>> attributes; // glTF attribute name -> draco unique id
};

DracoRequest readDracoRequest(const tinygltf::Model& model, const tinygltf::Primitive& prim, const tinygltf::Value& ext,
                         const std::string& path) {
    DracoRequest request;
    request.bufferView = ext.Get("bufferView").GetNumberAsInt();
    if (request.bufferView < 0 || size_t(request.bufferView) >= model.bufferViews.size())
        throw ImportFailure(path + ".bufferView", "index " + std::to_string(request.bufferView) + " >= bufferView count " +
                                                      std::to_string(model.bufferViews.size()));
    const tinygltf::Value& attributes = ext.Get("attributes");
    for (const std::string& name : attributes.Keys()) {
        if (prim.attributes.count(name) == 0)
            throw ImportFailure(path + ".attributes." + name, "is not an attribute of the primitive");
        request.attributes.emplace_back(name, uint32_t(attributes.Get(name).GetNumberAsInt()));
    }
    return request;
}

// Bytes of decoded data the accessors describe: what the copies below allocate, known before draco runs.
uint64_t dracoDescribedBytes(const tinygltf::Model& model, const tinygltf::Primitive& prim, const DracoRequest& request) {
    uint64_t total = 0;
    for (const auto& [name, id] : request.attributes) {
        const tinygltf::Accessor& a = model.accessors[size_t(prim.attributes.at(name))];
        total += uint64_t(a.count) * elementSize(a); // count <= 2^32 (validateAccessors), element <= 64 bytes
    }
    if (prim.indices >= 0) total += uint64_t(model.accessors[size_t(prim.indices)].count) * 4;
    return total;
}

std::unique_ptr<draco::Mesh> decodeDracoStream(const tinygltf::Model& model, int viewIndex, uint64_t maxFaces,
                                               const std::string& path) {
    const tinygltf::BufferView& view = model.bufferViews[size_t(viewIndex)]; // inside its buffer (validateBufferViews)
    const uint8_t* bytes = model.buffers[size_t(view.buffer)].data.data() + view.byteOffset;
    const uint64_t declared = dracoDeclaredFaces(bytes, view.byteLength);
    if (declared > maxFaces)
        throw ImportFailure(path, "the draco stream declares " + std::to_string(declared) + " triangles, more than the " +
                                      std::to_string(maxFaces) + " its accessors describe");
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes), view.byteLength);
    const auto type = draco::Decoder::GetEncodedGeometryType(&buffer);
    if (!type.ok()) throw ImportFailure(path, "draco: " + type.status().error_msg_string());
    if (type.value() != draco::TRIANGULAR_MESH)
        throw ImportFailure(path, "the draco stream is not a triangle mesh (geometry type " + std::to_string(int(type.value())) + ")");
    draco::Decoder decoder;
    auto mesh = decoder.DecodeMeshFromBuffer(&buffer);
    if (!mesh.ok()) throw ImportFailure(path, "draco: " + mesh.status().error_msg_string());
    return std::move(mesh).value();
}

// One attribute's decoded values, one element per point, tightly packed in the accessor's layout. draco has already
// dequantized them; they are copied by address, so the attribute's point map and storage are checked first.
std::vector<uint8_t> dracoAttributeBytes(const draco::Mesh& mesh, const std::string& name, uint32_t id,
                                    const tinygltf::Accessor& accessor, int accessorIndex, const std::string& path) {
    const std::string what = "attribute " + name + ": ";
    const std::string accessorName = at("accessors", size_t(accessorIndex));
    const draco::PointAttribute* att = mesh.GetAttributeByUniqueId(id);
    if (att == nullptr) throw ImportFailure(path, what + "unique id " + std::to_string(id) + " is not in the draco stream");
    const uint64_t points = mesh.num_points();
    if (accessor.count != points)
        throw ImportFailure(path, what + "the draco stream has " + std::to_string(points) + " points, " + accessorName +
                                      ".count is " + std::to_string(accessor.count));
    const size_t elementBytes = elementSize(accessor);
    const size_t components = elementBytes / componentSize(accessor.componentType);
    if (gltfType(att->data_type()) != accessor.componentType || size_t(att->num_components()) != components)
        throw ImportFailure(path, what + "decodes to " + std::to_string(att->num_components()) + " x " +
                                      dracoTypeName(att->data_type()) + ", " + accessorName + " is " + std::to_string(components) +
                                      " x " + gltfTypeName(accessor.componentType));
    if (att->buffer() == nullptr || att->byte_offset() < 0 || uint64_t(att->byte_stride()) < elementBytes ||
        (!att->is_mapping_identity() && att->indices_map_size() < points))
        throw ImportFailure(path, what + "draco's decoded storage does not cover " + std::to_string(points) + " points");
    const uint64_t storage = att->buffer()->data_size();
    std::vector<uint8_t> out(size_t(points) * elementBytes);
    for (uint64_t i = 0; i < points; ++i) {
        const uint32_t value = att->mapped_index(draco::PointIndex(uint32_t(i))).value();
        const uint64_t offset = uint64_t(att->byte_offset()) + uint64_t(att->byte_stride()) * value;
        if (value >= att->size() || offset + elementBytes > storage)
            throw ImportFailure(path, what + "point " + std::to_string(i) + " maps to value " + std::to_string(value) +
                                          " of " + std::to_string(att->size()));
        std::memcpy(&out[size_t(i) * elementBytes], att->buffer()->data() + offset, elementBytes);
    }
    return out;
}

// The triangles as indices in the indices accessor's component type; every index checked below the point count
// (they become indirect draws, which no robust driver guards) and within the type (no silent truncation).
std::vector<uint8_t> dracoIndexBytes(const draco::Mesh& mesh, const tinygltf::Accessor& accessor, const std::string& accessorName,
                                const std::string& path) {
    const uint64_t faces = mesh.num_faces(), points = mesh.num_points();
    if (faces == 0) throw ImportFailure(path, "the draco stream has no triangles"); // a non-indexed primitive's case
    if (accessor.count != faces * 3)
        throw ImportFailure(path, "the draco stream has " + std::to_string(faces) + " triangles (" + std::to_string(faces * 3) +
                                      " indices), " + accessorName + ".count is " + std::to_string(accessor.count));
    const size_t width = componentSize(accessor.componentType);
    const uint64_t largest = width == 1 ? 0xffu : width == 2 ? 0xffffu : 0xffffffffu;
    std::vector<uint8_t> out(size_t(accessor.count) * width);
    for (uint32_t f = 0; f < faces; ++f) {
        const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
        for (size_t c = 0; c < 3; ++c) {
            const uint32_t index = face[c].value();
            if (index >= points)
                throw ImportFailure(path, "index " + std::to_string(index) + " >= vertex count " + std::to_string(points) +
                                              " (triangle " + std::to_string(f) + ")");
            if (index > largest)
                throw ImportFailure(path, "index " + std::to_string(index) + " does not fit " + accessorName + "'s " +
                                              gltfTypeName(accessor.componentType));
            std::memcpy(&out[(size_t(f) * 3 + c) * width], &index, width); // little-endian host, as gltf_validate assumes
        }
    }
    return out;
}

// A copy of `like` (type, componentType, count, normalized, min/max, sparse) over a new buffer holding `bytes`.
int appendDracoAccessor(tinygltf::Model& model, tinygltf::Accessor like, std::vector<uint8_t> bytes) {
    tinygltf::BufferView view;
    view.buffer = int(model.buffers.size());
    view.byteOffset = 0;
    view.byteLength = bytes.size();
    view.byteStride = 0;
    model.buffers.emplace_back();
    model.buffers.back().data = std::move(bytes);
    model.bufferViews.push_back(view);
    like.bufferView = int(model.bufferViews.size() - 1);
    like.byteOffset = 0;
    model.accessors.push_back(std::move(like));
    return int(model.accessors.size() - 1);
}

void decodeDracoPrimitive(tinygltf::Model& model, tinygltf::Primitive& prim, const tinygltf::Value& ext, const std::string& path,
                     const ImportLimits& limits, uint64_t& decodedTotal) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES)
        throw ImportFailure(path, "primitive mode " + std::to_string(prim.mode) + " is not TRIANGLES (4), which draco decodes");
    const DracoRequest request = readDracoRequest(model, prim, ext, path);
    const uint64_t bytes = dracoDescribedBytes(model, prim, request);
    if (decodedTotal + bytes > limits.maxDecodedGeometryBytes)
        throw ImportFailure(path, "decoded geometry would take " + std::to_string(decodedTotal + bytes) +
                                      " bytes, over the limit of " + std::to_string(limits.maxDecodedGeometryBytes));
    decodedTotal += bytes;
    // What draco may allocate for its triangles is held to what the accessors declare (and the budget allowed): the
    // indices accessor's count, or for a non-indexed primitive what is left of the budget at 12 bytes a triangle.
    const uint64_t maxFaces = prim.indices >= 0 ? model.accessors[size_t(prim.indices)].count / 3
                                                : (limits.maxDecodedGeometryBytes - decodedTotal) / 12;
    const std::unique_ptr<draco::Mesh> mesh = decodeDracoStream(model, request.bufferView, maxFaces, path);
    // Everything is decoded and checked before the primitive changes, so a failure leaves no half-pointed primitive.
    std::vector<std::pair<std::string, std::vector<uint8_t>>> decoded;
    for (const auto& [name, id] : request.attributes) {
        const int index = prim.attributes.at(name);
        decoded.emplace_back(name, dracoAttributeBytes(*mesh, name, id, model.accessors[size_t(index)], index, path));
    }
    tinygltf::Accessor indices;
    if (prim.indices >= 0) {
        indices = model.accessors[size_t(prim.indices)];
    } else { // a non-indexed primitive: draco's triangles still are indices, kept as UNSIGNED_INT
        indices.type = TINYGLTF_TYPE_SCALAR;
        indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        indices.count = size_t(mesh->num_faces()) * 3;
    }
    const std::string indicesName = prim.indices >= 0 ? at("accessors", size_t(prim.indices)) : "the indices";
    std::vector<uint8_t> indexData = dracoIndexBytes(*mesh, indices, indicesName, path);
    for (auto& [name, data] : decoded)
        prim.attributes[name] = appendDracoAccessor(model, model.accessors[size_t(prim.attributes.at(name))], std::move(data));
    prim.indices = appendDracoAccessor(model, std::move(indices), std::move(indexData));
}

} // namespace

// Read as draco 1.5.5 reads it: its own header and metadata decoders, then the connectivity's first fields.
uint64_t dracoDeclaredFaces(const uint8_t* bytes, size_t size) {
    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(bytes), size);
    draco::DracoHeader header;
    if (!draco::PointCloudDecoder::DecodeHeader(&buffer, &header).ok() || header.encoder_method != draco::MESH_EDGEBREAKER_ENCODING)
        return 0;
    const uint16_t version = DRACO_BITSTREAM_VERSION(header.version_major, header.version_minor);
    buffer.set_bitstream_version(version);
    if (version >= DRACO_BITSTREAM_VERSION(1, 3) && (header.flags & METADATA_FLAG_MASK)) {
        draco::MetadataDecoder metadata; // bounded by the bytes left, like everything it reads
        draco::GeometryMetadata geometry;
        if (!metadata.DecodeGeometryMetadata(&buffer, &geometry)) return 0;
    }
    uint8_t traversal = 0;
    uint32_t newVertices = 0, vertices = 0, faces = 0;
    auto read = [&](uint32_t& v) { // fixed 32-bit fields before bitstream 2.0, varints after
        return version < DRACO_BITSTREAM_VERSION(2, 0) ? buffer.Decode(&v) : draco::DecodeVarint(&v, &buffer);
    };
    if (!buffer.Decode(&traversal) || (version < DRACO_BITSTREAM_VERSION(2, 2) && !read(newVertices)) || !read(vertices) ||
        !read(faces))
        return 0;
    return faces;
}

void decodeDracoPrimitives(tinygltf::Model& model, const ImportLimits& limits) {
    uint64_t decodedTotal = 0;
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            tinygltf::Primitive& prim = model.meshes[m].primitives[p];
            const auto ext = prim.extensions.find("KHR_draco_mesh_compression");
            if (ext == prim.extensions.end()) continue;
            const std::string path = at("meshes", m) + "." + at("primitives", p) + ".extensions.KHR_draco_mesh_compression";
            decodeDracoPrimitive(model, prim, ext->second, path, limits, decodedTotal);
        }
    }
}

#else

void decodeDracoPrimitives(tinygltf::Model&, const ImportLimits&) {}
uint64_t dracoDeclaredFaces(const uint8_t*, size_t) { return 0; }

#endif

} // namespace breach::gltf
