// Reads glTF accessors (strided, normalized, sparse) into breach meshes and checks what the renderer trusts:
// legal attribute formats, finite values, every index below the vertex count (indices feed indirect draws).
#include "breach/assets/detail/gltf_mesh.h"

#include "breach/assets/detail/gltf_quantization.h"
#include "breach/assets/detail/gltf_validate.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace breach::gltf {

namespace {

// Every storage glTF and KHR_mesh_quantization allow (gltf_quantization.cpp).
double readComponent(const uint8_t* p, int type, bool normalized) { return readStoredComponent(p, type, normalized); }

// Element i of an accessor (or of its sparse values), `components` doubles.
struct ElementReader {
    const uint8_t* base = nullptr; // null: all zeros
    size_t stride = 0, componentBytes = 0;
    int componentType = 0;
    bool normalized = false;
    void read(size_t i, size_t components, double* out) const {
        for (size_t c = 0; c < components; ++c)
            out[c] = base ? readComponent(base + i * stride + c * componentBytes, componentType, normalized) : 0.0;
    }
};

ElementReader readerFor(const tinygltf::Model& model, const tinygltf::Accessor& a, int viewIndex, size_t offset) {
    ElementReader r;
    r.componentType = a.componentType;
    r.componentBytes = componentSize(a.componentType);
    r.normalized = a.normalized;
    if (viewIndex < 0) return r;
    const tinygltf::BufferView& view = model.bufferViews[size_t(viewIndex)];
    r.base = model.buffers[size_t(view.buffer)].data.data() + view.byteOffset + offset;
    r.stride = view.byteStride ? view.byteStride : elementSize(a);
    return r;
}

// All elements as doubles, sparse substitution applied (ranges and indices checked by validateModel).
std::vector<double> readAccessor(const tinygltf::Model& model, int index, size_t components) {
    const tinygltf::Accessor& a = model.accessors[size_t(index)];
    std::vector<double> out(a.count * components);
    const ElementReader dense = readerFor(model, a, a.bufferView, a.byteOffset);
    for (size_t i = 0; i < a.count; ++i) dense.read(i, components, &out[i * components]);
    if (a.sparse.isSparse) {
        ElementReader values = readerFor(model, a, a.sparse.values.bufferView, size_t(a.sparse.values.byteOffset));
        values.stride = elementSize(a); // sparse values are tightly packed
        const auto& iv = model.bufferViews[size_t(a.sparse.indices.bufferView)];
        const uint8_t* ip = model.buffers[size_t(iv.buffer)].data.data() + iv.byteOffset + size_t(a.sparse.indices.byteOffset);
        const size_t isize = componentSize(a.sparse.indices.componentType);
        for (int s = 0; s < a.sparse.count; ++s) {
            uint64_t target = 0;
            std::memcpy(&target, ip + size_t(s) * isize, isize);
            values.read(size_t(s), components, &out[size_t(target) * components]);
        }
    }
    return out;
}

void requireFormat(const tinygltf::Accessor& a, int type, bool floatOk, bool normalizedUnsignedOk, bool integerOk,
                   const std::string& path, const char* what) {
    const bool isFloat = a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT;
    const bool isSmallUnsigned =
        a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;
    const bool isUnsigned = isSmallUnsigned || a.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    const bool ok = a.type == type && ((floatOk && isFloat) || (normalizedUnsignedOk && isSmallUnsigned && a.normalized) ||
                                       (integerOk && isUnsigned && !a.normalized));
    if (!ok)
        throw ImportFailure(path, std::string("must be ") + what + ", got " + (a.normalized ? "normalized " : "") +
                                      componentTypeName(a.componentType) + " with " + std::to_string(elementSize(a) /
                                      std::max<size_t>(1, componentSize(a.componentType))) + " components");
}

template <typename Vec>
std::vector<Vec> readVectors(const tinygltf::Model& model, int index, const std::string& path) {
    constexpr size_t n = sizeof(Vec) / sizeof(float);
    const std::vector<double> values = readAccessor(model, index, n);
    std::vector<Vec> out(values.size() / n);
    for (size_t i = 0; i < out.size(); ++i) {
        for (size_t c = 0; c < n; ++c) {
            const double v = values[i * n + c];
            if (!finiteAsFloat(v)) throw ImportFailure(path, "element " + std::to_string(i) + " is not finite");
            out[i][int(c)] = float(v);
        }
    }
    return out;
}

Topology topologyOf(int mode) {
    if (mode == TINYGLTF_MODE_POINTS) return Topology::Points;
    if (mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP || mode == TINYGLTF_MODE_LINE_STRIP)
        return Topology::Lines;
    return Topology::Triangles;
}

// Line strips and loops as segment lists (a loop closes back to its first vertex); a strip or loop of one vertex
// draws nothing.
std::vector<uint32_t> lineList(std::vector<uint32_t> order, int mode, const std::string& path) {
    if (mode == TINYGLTF_MODE_LINE) {
        if (order.size() % 2 != 0)
            throw ImportFailure(path, "line list of " + std::to_string(order.size()) + " vertices is not a multiple of 2");
        return order;
    }
    std::vector<uint32_t> list;
    if (order.size() < 2) return list;
    list.reserve(2 * order.size());
    for (size_t i = 1; i < order.size(); ++i) list.insert(list.end(), {order[i - 1], order[i]});
    if (mode == TINYGLTF_MODE_LINE_LOOP) list.insert(list.end(), {order.back(), order.front()});
    return list;
}

// COLOR_0 as linear RGBA (VEC3: alpha 1), normalized integers as the spec's c / (2^n - 1).
std::vector<glm::vec4> readColors(const tinygltf::Model& model, int index, const std::string& path) {
    if (model.accessors[size_t(index)].type == TINYGLTF_TYPE_VEC4) return readVectors<glm::vec4>(model, index, path);
    const std::vector<glm::vec3> rgb = readVectors<glm::vec3>(model, index, path);
    std::vector<glm::vec4> out(rgb.size());
    for (size_t i = 0; i < rgb.size(); ++i) out[i] = glm::vec4(rgb[i], 1.0f);
    return out;
}

std::vector<uint32_t> triangleList(std::vector<uint32_t> order, int mode, const std::string& path) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (order.size() % 3 != 0)
            throw ImportFailure(path, "triangle list of " + std::to_string(order.size()) + " vertices is not a multiple of 3");
        return order;
    }
    std::vector<uint32_t> list;
    for (size_t i = 2; i < order.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            // Every other strip triangle is flipped so that all keep the first one's winding (glTF 2.0 3.7.2.1).
            const bool odd = i % 2 == 1;
            list.insert(list.end(), {order[odd ? i - 1 : i - 2], order[odd ? i - 2 : i - 1], order[i]});
        } else {
            list.insert(list.end(), {order[0], order[i - 1], order[i]});
        }
    }
    return list;
}

// The mesh's normals as glTF wants them: triangles without any get flat ones (glTF 2.0 3.7.2.1: "client
// implementations MUST calculate flat normals"); points and lines without any stay without (drawn unlit);
// zero-length ones are regenerated smooth (triangles) or dropped (points, lines).
void acceptNormals(Mesh& mesh, const tinygltf::Primitive& prim, const tinygltf::Model& model, const std::string& path,
                   Warnings& warnings) {
    const auto normal = prim.attributes.find("NORMAL");
    const bool quantizedNormals =
        normal != prim.attributes.end() && model.accessors[size_t(normal->second)].componentType != TINYGLTF_COMPONENT_TYPE_FLOAT;
    if (!mesh.hasNormals()) {
        if (!mesh.isTriangles()) return;
        warnings.once("normals", path + ".attributes", "NORMAL missing; flat normals generated");
        generateFlatNormals(mesh);
    } else {
        size_t zero = 0, nonUnit = 0;
        for (glm::vec3& n : mesh.normals) {
            const float length = glm::length(n);
            if (!(length > 1e-6f)) ++zero;
            else if (std::fabs(length - 1.0f) > 1e-3f) ++nonUnit, n /= length;
        }
        if (zero > 0 && !mesh.isTriangles()) {
            warnings.add(path + ".attributes.NORMAL", std::to_string(zero) + " zero-length normals; drawn unlit");
            mesh.normals.clear();
        } else if (zero > 0) {
            warnings.add(path + ".attributes.NORMAL", std::to_string(zero) + " zero-length normals; normals regenerated");
            generateNormals(mesh);
        } else if (nonUnit > 0 && !quantizedNormals) { // quantized normals are never unit length (KHR_mesh_quantization)
            warnings.add(path + ".attributes.NORMAL", std::to_string(nonUnit) + " normals not unit length; normalized");
        }
    }
}

} // namespace

std::optional<Mesh> convertPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim, const std::string& path,
                                     Warnings& warnings) {
    const auto position = prim.attributes.find("POSITION");
    if (position == prim.attributes.end()) {
        warnings.once("noposition", path + ".attributes", "primitives without POSITION are skipped");
        return std::nullopt;
    }
    if (!prim.targets.empty()) warnings.once("targets", path + ".targets", "morph targets are ignored");

    Mesh mesh;
    mesh.name = path;
    const std::string positionPath = path + ".attributes.POSITION";
    const tinygltf::Accessor& positions = model.accessors[size_t(position->second)];
    const bool quantized = usesMeshQuantization(model);
    requireAttributeFormat("POSITION", positions, quantized, positionPath);
    mesh.positions = readVectors<glm::vec3>(model, position->second, positionPath);
    const size_t vertexCount = mesh.positions.size();

    for (const auto& [name, index] : prim.attributes) {
        const std::string attributePath = path + ".attributes." + name;
        const tinygltf::Accessor& a = model.accessors[size_t(index)];
        if (name == "POSITION") continue;
        requireAttributeFormat(name, a, quantized, attributePath); // also the ones skipped below: a bad type is a bad file
        if (name != "NORMAL" && name != "TEXCOORD_0" && name != "TEXCOORD_1" && name != "COLOR_0") {
            warnings.once("attr:" + name, attributePath, "attribute " + name + " is ignored");
            continue;
        }
        if (a.count != vertexCount)
            throw ImportFailure(attributePath, "count " + std::to_string(a.count) + " != POSITION count " + std::to_string(vertexCount));
        if (name == "NORMAL") {
            mesh.normals = readVectors<glm::vec3>(model, index, attributePath);
        } else if (name == "TEXCOORD_0") {
            mesh.uvs = readVectors<glm::vec2>(model, index, attributePath);
        } else if (name == "TEXCOORD_1") {
            mesh.uvs1 = readVectors<glm::vec2>(model, index, attributePath); // dropped if no material samples it
        } else {
            mesh.colors = readColors(model, index, attributePath);
            // White everywhere multiplies by 1: not kept (exporters write it for meshes without colours).
            if (std::all_of(mesh.colors.begin(), mesh.colors.end(), [](const glm::vec4& c) { return c == glm::vec4(1.0f); }))
                mesh.colors.clear();
        }
    }

    std::vector<uint32_t> order;
    if (prim.indices >= 0) {
        const std::string indicesPath = path + ".indices";
        const tinygltf::Accessor& a = model.accessors[size_t(prim.indices)];
        requireFormat(a, TINYGLTF_TYPE_SCALAR, false, false, true, indicesPath, "SCALAR UNSIGNED_BYTE/SHORT/INT");
        const std::vector<double> values = readAccessor(model, prim.indices, 1);
        order.resize(values.size());
        for (size_t i = 0; i < values.size(); ++i) {
            if (values[i] >= double(vertexCount))
                throw ImportFailure(indicesPath, "index " + std::to_string(uint64_t(values[i])) + " >= vertex count " +
                                                     std::to_string(vertexCount));
            order[i] = uint32_t(values[i]);
        }
    } else {
        order.resize(vertexCount);
        for (size_t i = 0; i < vertexCount; ++i) order[i] = uint32_t(i);
    }
    mesh.topology = topologyOf(prim.mode);
    if (mesh.topology == Topology::Triangles) mesh.indices = triangleList(std::move(order), prim.mode, path);
    else if (mesh.topology == Topology::Lines) mesh.indices = lineList(std::move(order), prim.mode, path);
    else mesh.indices = std::move(order);
    acceptNormals(mesh, prim, model, path, warnings);
    computeBounds(mesh);
    return mesh;
}

} // namespace breach::gltf
