// Structural validation of a parsed glTF model: what tinygltf 2.7 accepts silently and the renderer would trust.
// Arithmetic on sizes uses checked operations, so hostile counts (2^62) and offsets cannot wrap around.
#include "breach/assets/detail/gltf_validate.h"

#include <tiny_gltf.h>

#include <cfloat>
#include <cmath>
#include <cstring>

namespace breach::gltf {

namespace {

void checkRef(int index, size_t count, const std::string& path, const char* what) {
    if (index < 0 || size_t(index) >= count)
        throw ImportFailure(path, "index " + std::to_string(index) + " >= " + what + " count " + std::to_string(count));
}

void checkOptionalRef(int index, size_t count, const std::string& path, const char* what) {
    if (index != -1) checkRef(index, count, path, what);
}

void checkFinite(const std::vector<double>& values, const std::string& path) {
    for (size_t i = 0; i < values.size(); ++i)
        if (!finiteAsFloat(values[i])) throw ImportFailure(path, "value " + std::to_string(i) + " is not finite as a float");
}

void checkArity(const std::vector<double>& values, std::initializer_list<size_t> allowed, const std::string& path) {
    for (size_t n : allowed)
        if (values.size() == n) return checkFinite(values, path);
    throw ImportFailure(path, "has " + std::to_string(values.size()) + " numbers, expected " + std::to_string(*(allowed.end() - 1)));
}

// offset + (count - 1) * stride + size, or UINT64_MAX when that overflows.
uint64_t extent(uint64_t offset, uint64_t count, uint64_t stride, uint64_t size) {
    uint64_t span = 0, end = 0;
    if (count == 0) return offset;
    if (__builtin_mul_overflow(count - 1, stride, &span) || __builtin_add_overflow(offset, span, &end) ||
        __builtin_add_overflow(end, size, &end))
        return UINT64_MAX;
    return end;
}

void validateBufferViews(const tinygltf::Model& model) {
    for (size_t i = 0; i < model.bufferViews.size(); ++i) {
        const tinygltf::BufferView& view = model.bufferViews[i];
        const std::string path = at("bufferViews", i);
        checkRef(view.buffer, model.buffers.size(), path + ".buffer", "buffer");
        const uint64_t size = model.buffers[size_t(view.buffer)].data.size();
        if (view.byteLength == 0) throw ImportFailure(path + ".byteLength", "must be at least 1");
        if (extent(view.byteOffset, 1, 0, view.byteLength) > size)
            throw ImportFailure(path, "byteOffset " + std::to_string(view.byteOffset) + " + byteLength " +
                                          std::to_string(view.byteLength) + " > buffers[" + std::to_string(view.buffer) +
                                          "] size " + std::to_string(size));
        if (view.byteStride != 0 && (view.byteStride < 4 || view.byteStride > 252))
            throw ImportFailure(path + ".byteStride", std::to_string(view.byteStride) + " is outside 4..252");
    }
}

void validateSparse(const tinygltf::Model& model, const tinygltf::Accessor& accessor, const std::string& path) {
    const auto& sparse = accessor.sparse;
    if (sparse.count < 1 || size_t(sparse.count) > accessor.count)
        throw ImportFailure(path + ".sparse.count", std::to_string(sparse.count) + " is outside 1..accessor count " +
                                                        std::to_string(accessor.count));
    if (sparse.indices.byteOffset < 0 || sparse.values.byteOffset < 0)
        throw ImportFailure(path + ".sparse", "negative byteOffset");
    checkRef(sparse.indices.bufferView, model.bufferViews.size(), path + ".sparse.indices.bufferView", "bufferView");
    checkRef(sparse.values.bufferView, model.bufferViews.size(), path + ".sparse.values.bufferView", "bufferView");
    const int type = sparse.indices.componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        throw ImportFailure(path + ".sparse.indices.componentType", std::to_string(type) + " is not an unsigned integer type");
    const auto& indexView = model.bufferViews[size_t(sparse.indices.bufferView)];
    const size_t indexSize = componentSize(type);
    if (extent(uint64_t(sparse.indices.byteOffset), uint64_t(sparse.count), indexSize, indexSize) > indexView.byteLength)
        throw ImportFailure(path + ".sparse.indices", "runs past bufferViews[" + std::to_string(sparse.indices.bufferView) + "]");
    const size_t valueSize = elementSize(accessor);
    if (extent(uint64_t(sparse.values.byteOffset), uint64_t(sparse.count), valueSize, valueSize) >
        model.bufferViews[size_t(sparse.values.bufferView)].byteLength)
        throw ImportFailure(path + ".sparse.values", "runs past bufferViews[" + std::to_string(sparse.values.bufferView) + "]");
    // Indices must be strictly increasing and inside the accessor (glTF 2.0 3.6.2.3).
    const uint8_t* bytes = model.buffers[size_t(indexView.buffer)].data.data() + indexView.byteOffset + sparse.indices.byteOffset;
    uint64_t previous = 0;
    for (int i = 0; i < sparse.count; ++i) {
        uint64_t index = 0;
        std::memcpy(&index, bytes + size_t(i) * indexSize, indexSize); // little-endian host
        if (index >= accessor.count || (i > 0 && index <= previous))
            throw ImportFailure(path + ".sparse.indices", "index " + std::to_string(index) + " at " + std::to_string(i) +
                                                              " is not increasing or >= count " + std::to_string(accessor.count));
        previous = index;
    }
}

void validateAccessors(const tinygltf::Model& model) {
    for (size_t i = 0; i < model.accessors.size(); ++i) {
        const tinygltf::Accessor& accessor = model.accessors[i];
        const std::string path = at("accessors", i);
        if (componentSize(accessor.componentType) == 0)
            throw ImportFailure(path + ".componentType", std::to_string(accessor.componentType) + " is not a glTF component type");
        const size_t element = elementSize(accessor);
        if (element == 0) throw ImportFailure(path + ".type", "not a glTF accessor type");
        if (accessor.count == 0) throw ImportFailure(path + ".count", "must be at least 1");
        if (accessor.count > (uint64_t(1) << 32))
            throw ImportFailure(path + ".count", std::to_string(accessor.count) + " is too large");
        if (accessor.bufferView == -1) {
            // No storage: all zeros (plus sparse values); still bounded so that it cannot exhaust memory.
            if (accessor.count > (uint64_t(1) << 26)) throw ImportFailure(path + ".count", std::to_string(accessor.count) + " is too large");
        } else {
            checkRef(accessor.bufferView, model.bufferViews.size(), path + ".bufferView", "bufferView");
            const tinygltf::BufferView& view = model.bufferViews[size_t(accessor.bufferView)];
            const size_t stride = view.byteStride ? view.byteStride : element;
            if (stride < element)
                throw ImportFailure(path, "bufferViews[" + std::to_string(accessor.bufferView) + "].byteStride " +
                                              std::to_string(stride) + " < element size " + std::to_string(element));
            const uint64_t end = extent(accessor.byteOffset, accessor.count, stride, element);
            if (end > view.byteLength)
                throw ImportFailure(path, "byteOffset + (count - 1) * stride + element size = " +
                                              (end == UINT64_MAX ? std::string("overflow") : std::to_string(end)) + " > bufferViews[" +
                                              std::to_string(accessor.bufferView) + "].byteLength " + std::to_string(view.byteLength));
        }
        if (accessor.sparse.isSparse) validateSparse(model, accessor, path);
    }
}

void validateMeshes(const tinygltf::Model& model) {
    for (size_t m = 0; m < model.meshes.size(); ++m) {
        for (size_t p = 0; p < model.meshes[m].primitives.size(); ++p) {
            const tinygltf::Primitive& prim = model.meshes[m].primitives[p];
            const std::string path = at("meshes", m) + "." + at("primitives", p);
            for (const auto& [name, index] : prim.attributes)
                checkRef(index, model.accessors.size(), path + ".attributes." + name, "accessor");
            checkOptionalRef(prim.indices, model.accessors.size(), path + ".indices", "accessor");
            checkOptionalRef(prim.material, model.materials.size(), path + ".material", "material");
            if (prim.mode < TINYGLTF_MODE_POINTS || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN)
                throw ImportFailure(path + ".mode", std::to_string(prim.mode) + " is not a glTF primitive mode");
            for (size_t t = 0; t < prim.targets.size(); ++t)
                for (const auto& [name, index] : prim.targets[t])
                    checkRef(index, model.accessors.size(), path + "." + at("targets", t) + "." + name, "accessor");
        }
    }
}

std::vector<int> validateNodes(const tinygltf::Model& model) {
    const size_t count = model.nodes.size();
    std::vector<int> parent(count, -1);
    for (size_t i = 0; i < count; ++i) {
        const tinygltf::Node& node = model.nodes[i];
        const std::string path = at("nodes", i);
        checkOptionalRef(node.mesh, model.meshes.size(), path + ".mesh", "mesh");
        checkOptionalRef(node.camera, model.cameras.size(), path + ".camera", "camera");
        checkOptionalRef(node.skin, model.skins.size(), path + ".skin", "skin");
        if (const auto ext = node.extensions.find("KHR_lights_punctual"); ext != node.extensions.end())
            checkRef(ext->second.Get("light").GetNumberAsInt(), model.lights.size(),
                     path + ".extensions.KHR_lights_punctual.light", "light");
        checkArity(node.matrix, {0, 16}, path + ".matrix");
        checkArity(node.translation, {0, 3}, path + ".translation");
        checkArity(node.rotation, {0, 4}, path + ".rotation");
        checkArity(node.scale, {0, 3}, path + ".scale");
        for (size_t c = 0; c < node.children.size(); ++c) {
            const int child = node.children[c];
            checkRef(child, count, path + ".children[" + std::to_string(c) + "]", "node");
            if (size_t(child) == i) throw ImportFailure(path + ".children", "nodes[" + std::to_string(i) + "] is its own child");
            if (parent[size_t(child)] != -1)
                throw ImportFailure(at("nodes", size_t(child)), "has two parents, nodes[" + std::to_string(parent[size_t(child)]) +
                                                                     "] and nodes[" + std::to_string(i) + "]");
            parent[size_t(child)] = int(i);
        }
    }
    // With one parent each, a node is in or below a cycle exactly when walking up never reaches a root.
    std::vector<uint8_t> state(count, 0); // 0 unknown, 1 reaches a root, 2 on the current walk
    for (size_t i = 0; i < count; ++i) {
        std::vector<size_t> walk;
        size_t n = i;
        while (state[n] == 0) {
            state[n] = 2;
            walk.push_back(n);
            if (parent[n] == -1) break;
            n = size_t(parent[n]);
        }
        if (state[n] == 2 && parent[n] != -1)
            throw ImportFailure(at("nodes", n), "node graph has a cycle (nodes[" + std::to_string(n) + "] is its own ancestor)");
        for (size_t w : walk) state[w] = 1;
    }
    return parent;
}

int validateScenes(const tinygltf::Model& model, const std::vector<int>& parent, Warnings& warnings) {
    for (size_t s = 0; s < model.scenes.size(); ++s) {
        std::vector<bool> seen(model.nodes.size(), false);
        for (size_t k = 0; k < model.scenes[s].nodes.size(); ++k) {
            const int n = model.scenes[s].nodes[k];
            const std::string path = at("scenes", s) + ".nodes[" + std::to_string(k) + "]";
            checkRef(n, model.nodes.size(), path, "node");
            if (seen[size_t(n)]) throw ImportFailure(path, "nodes[" + std::to_string(n) + "] is listed twice");
            seen[size_t(n)] = true;
            if (parent[size_t(n)] != -1)
                throw ImportFailure(path, "nodes[" + std::to_string(n) + "] is not a root node (its parent is nodes[" +
                                              std::to_string(parent[size_t(n)]) + "])");
        }
    }
    if (model.scenes.empty()) {
        if (model.defaultScene != -1) checkRef(model.defaultScene, 0, "scene", "scene");
        if (!model.nodes.empty()) warnings.add("scenes", "no scenes: every root node is instantiated");
        return -1;
    }
    if (model.defaultScene == -1) return 0; // glTF 2.0 3.3: without `scene` the application may choose
    checkRef(model.defaultScene, model.scenes.size(), "scene", "scene");
    return model.defaultScene;
}

void validateTextureRef(const tinygltf::Model& model, int index, const std::string& path) {
    checkOptionalRef(index, model.textures.size(), path + ".index", "texture");
}

void validateMaterials(const tinygltf::Model& model) {
    for (size_t i = 0; i < model.materials.size(); ++i) {
        const tinygltf::Material& m = model.materials[i];
        const std::string path = at("materials", i);
        checkArity(m.pbrMetallicRoughness.baseColorFactor, {4}, path + ".pbrMetallicRoughness.baseColorFactor");
        checkArity(m.emissiveFactor, {3}, path + ".emissiveFactor");
        checkFinite({m.alphaCutoff, m.pbrMetallicRoughness.metallicFactor, m.pbrMetallicRoughness.roughnessFactor}, path);
        if (m.alphaCutoff < 0) throw ImportFailure(path + ".alphaCutoff", "is negative");
        // glTF 2.0 material.pbrMetallicRoughness.schema.json: both factors are in 0..1.
        if (m.pbrMetallicRoughness.metallicFactor < 0 || m.pbrMetallicRoughness.metallicFactor > 1)
            throw ImportFailure(path + ".pbrMetallicRoughness.metallicFactor", "must be in 0..1");
        if (m.pbrMetallicRoughness.roughnessFactor < 0 || m.pbrMetallicRoughness.roughnessFactor > 1)
            throw ImportFailure(path + ".pbrMetallicRoughness.roughnessFactor", "must be in 0..1");
        checkFinite({m.normalTexture.scale}, path + ".normalTexture.scale");
        // glTF 2.0 material.occlusionTextureInfo.schema.json: strength in 0..1 (default 1).
        if (!(m.occlusionTexture.strength >= 0 && m.occlusionTexture.strength <= 1))
            throw ImportFailure(path + ".occlusionTexture.strength", "must be in 0..1");
        if (m.alphaMode != "OPAQUE" && m.alphaMode != "MASK" && m.alphaMode != "BLEND")
            throw ImportFailure(path + ".alphaMode", "'" + m.alphaMode + "' is not OPAQUE, MASK or BLEND");
        validateTextureRef(model, m.pbrMetallicRoughness.baseColorTexture.index, path + ".pbrMetallicRoughness.baseColorTexture");
        validateTextureRef(model, m.pbrMetallicRoughness.metallicRoughnessTexture.index,
                           path + ".pbrMetallicRoughness.metallicRoughnessTexture");
        validateTextureRef(model, m.normalTexture.index, path + ".normalTexture");
        validateTextureRef(model, m.occlusionTexture.index, path + ".occlusionTexture");
        validateTextureRef(model, m.emissiveTexture.index, path + ".emissiveTexture");
    }
    for (size_t i = 0; i < model.textures.size(); ++i) {
        checkOptionalRef(model.textures[i].source, model.images.size(), at("textures", i) + ".source", "image");
        checkOptionalRef(model.textures[i].sampler, model.samplers.size(), at("textures", i) + ".sampler", "sampler");
    }
    for (size_t i = 0; i < model.images.size(); ++i)
        if (model.images[i].image.empty()) throw ImportFailure(at("images", i), "was not loaded");
}

void validateCamerasAndLights(const tinygltf::Model& model) {
    for (size_t i = 0; i < model.cameras.size(); ++i) {
        const tinygltf::Camera& c = model.cameras[i];
        const std::string path = at("cameras", i);
        if (c.type == "orthographic") continue; // skipped with a warning at conversion
        if (c.type != "perspective") throw ImportFailure(path + ".type", "'" + c.type + "' is not perspective or orthographic");
        const auto& p = c.perspective;
        checkFinite({p.yfov, p.znear, p.zfar, p.aspectRatio}, path + ".perspective");
        if (!(p.yfov > 0 && p.yfov < M_PI)) throw ImportFailure(path + ".perspective.yfov", "must be in (0, pi)");
        if (!(p.znear > 0)) throw ImportFailure(path + ".perspective.znear", "must be > 0");
        if (p.zfar != 0 && !(p.zfar > p.znear)) throw ImportFailure(path + ".perspective.zfar", "must be > znear");
        if (p.aspectRatio < 0) throw ImportFailure(path + ".perspective.aspectRatio", "is negative");
    }
    for (size_t i = 0; i < model.lights.size(); ++i) {
        const tinygltf::Light& l = model.lights[i];
        const std::string path = "extensions.KHR_lights_punctual." + at("lights", i);
        if (l.type != "directional" && l.type != "point" && l.type != "spot")
            throw ImportFailure(path + ".type", "'" + l.type + "' is not directional, point or spot");
        checkArity(l.color, {0, 3}, path + ".color");
        checkFinite({l.intensity, l.range, l.spot.innerConeAngle, l.spot.outerConeAngle}, path);
        if (l.intensity < 0) throw ImportFailure(path + ".intensity", "is negative");
        if (l.range < 0) throw ImportFailure(path + ".range", "is negative");
        if (l.type == "spot" && !(l.spot.innerConeAngle >= 0 && l.spot.innerConeAngle < l.spot.outerConeAngle &&
                                  l.spot.outerConeAngle <= M_PI / 2))
            throw ImportFailure(path + ".spot", "needs 0 <= innerConeAngle < outerConeAngle <= pi/2");
    }
}

} // namespace

std::string at(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

bool finiteAsFloat(double v) { return std::isfinite(v) && std::fabs(v) <= double(FLT_MAX); }

size_t componentSize(int componentType) {
    switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0; // INT and DOUBLE are not glTF 2.0 accessor types
    }
}

size_t elementSize(const tinygltf::Accessor& accessor) {
    size_t components = 0;
    switch (accessor.type) {
    case TINYGLTF_TYPE_SCALAR: components = 1; break;
    case TINYGLTF_TYPE_VEC2: components = 2; break;
    case TINYGLTF_TYPE_VEC3: components = 3; break;
    case TINYGLTF_TYPE_VEC4: components = 4; break;
    case TINYGLTF_TYPE_MAT2: components = 4; break; // column padding of MAT2/MAT3 with 1-byte components is not modelled
    case TINYGLTF_TYPE_MAT3: components = 9; break;
    case TINYGLTF_TYPE_MAT4: components = 16; break;
    default: return 0;
    }
    return components * componentSize(accessor.componentType);
}

int validateModel(const tinygltf::Model& model, Warnings& warnings) {
    validateBufferViews(model);
    validateAccessors(model);
    validateMeshes(model);
    const std::vector<int> parent = validateNodes(model);
    validateMaterials(model);
    validateCamerasAndLights(model);
    return validateScenes(model, parent, warnings);
}

} // namespace breach::gltf
