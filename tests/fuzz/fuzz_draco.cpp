// libFuzzer target: a KHR_draco_mesh_compression stream through the importer's primitive decode
// (src/breach/assets/gltf_draco.cpp). The input is the stream itself. libdraco decodes it once here first, so that
// the primitive's accessors can describe what it holds (count, componentType, type): then the importer's copies and
// checks run past the decode, not only its refusals. libdraco is Debian's shared library: not instrumented, so
// coverage guidance stops at its entry; ASan still sees its heap through the allocator, and any crash is a crash.
#include "breach/assets/detail/gltf_draco.h"

#include <tiny_gltf.h>

#include <draco/compression/decode.h>

#include <string>

namespace {

const char* attributeName(const draco::PointAttribute& a, int ordinal) {
    switch (a.attribute_type()) {
    case draco::GeometryAttribute::POSITION: return "POSITION";
    case draco::GeometryAttribute::NORMAL: return "NORMAL";
    case draco::GeometryAttribute::COLOR: return ordinal ? "COLOR_1" : "COLOR_0";
    case draco::GeometryAttribute::TEX_COORD: return ordinal ? "TEXCOORD_1" : "TEXCOORD_0";
    default: return ordinal ? "_GENERIC_1" : "_GENERIC_0";
    }
}

int componentType(draco::DataType t) {
    switch (t) {
    case draco::DT_INT8: return TINYGLTF_COMPONENT_TYPE_BYTE;
    case draco::DT_UINT8: return TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    case draco::DT_INT16: return TINYGLTF_COMPONENT_TYPE_SHORT;
    case draco::DT_UINT16: return TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    case draco::DT_UINT32: return TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    default: return TINYGLTF_COMPONENT_TYPE_FLOAT; // draco's other types: the importer's type check must refuse them
    }
}

tinygltf::Accessor accessor(int type, int componentType, size_t count) {
    tinygltf::Accessor a;
    a.type = type;
    a.componentType = componentType;
    a.count = count;
    return a;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    tinygltf::Model model;
    model.buffers.emplace_back();
    model.buffers[0].data.assign(data, data + size);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteLength = size;
    model.bufferViews.push_back(view);
    tinygltf::Primitive prim;
    tinygltf::Value::Object mapped;
    size_t faces = 1;

    draco::DecoderBuffer buffer;
    buffer.Init(reinterpret_cast<const char*>(data), size);
    draco::Decoder decoder;
    // The describing decode is held to a million triangles as the importer holds draco to its accessors (without
    // that, draco itself allocates what the stream's header asks: gltf_draco.h).
    auto mesh = breach::gltf::dracoDeclaredFaces(data, size) <= (1u << 20) ? decoder.DecodeMeshFromBuffer(&buffer)
                                                                           : draco::Status(draco::Status::DRACO_ERROR, "");
    if (mesh.ok()) {
        const draco::Mesh& m = *mesh.value();
        faces = m.num_faces();
        int colours = 0, uvs = 0, generic = 0;
        for (int i = 0; i < m.num_attributes(); ++i) {
            const draco::PointAttribute& a = *m.attribute(i);
            int& ordinal = a.attribute_type() == draco::GeometryAttribute::COLOR       ? colours
                           : a.attribute_type() == draco::GeometryAttribute::TEX_COORD ? uvs
                                                                                       : generic;
            const std::string name = attributeName(a, ordinal > 1 ? 1 : ordinal);
            ++ordinal;
            if (prim.attributes.count(name) || a.num_components() < 1 || a.num_components() > 4) continue;
            prim.attributes[name] = int(model.accessors.size());
            model.accessors.push_back(accessor(a.num_components() == 1 ? TINYGLTF_TYPE_SCALAR : TINYGLTF_TYPE_VEC2 + a.num_components() - 2,
                                               componentType(a.data_type()), m.num_points()));
            mapped[name] = tinygltf::Value(int(a.unique_id()));
        }
    }
    if (prim.attributes.empty()) { // what a file would say, whatever the stream holds
        prim.attributes["POSITION"] = 0;
        model.accessors.push_back(accessor(TINYGLTF_TYPE_VEC3, TINYGLTF_COMPONENT_TYPE_FLOAT, 3));
        mapped["POSITION"] = tinygltf::Value(0);
    }
    prim.indices = int(model.accessors.size());
    model.accessors.push_back(accessor(TINYGLTF_TYPE_SCALAR, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, faces * 3));
    tinygltf::Value::Object ext;
    ext["bufferView"] = tinygltf::Value(0);
    ext["attributes"] = tinygltf::Value(mapped);
    prim.extensions["KHR_draco_mesh_compression"] = tinygltf::Value(ext);
    model.meshes.emplace_back();
    model.meshes[0].primitives.push_back(prim);

    breach::ImportLimits limits;
    limits.maxDecodedGeometryBytes = 64u << 20; // keep each run fast; the limit logic is the same
    try {
        breach::gltf::decodeDracoPrimitives(model, limits);
    } catch (const breach::gltf::ImportFailure&) {
    }
    return 0;
}
