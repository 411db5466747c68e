// glTF 2.0 import: guards (gltf_guard), JSON checks (gltf_schema), tinygltf parse, validation (gltf_validate),
// then conversion into the plain-data Scene. Nothing reaches `out` unless the whole file is accepted.
#include "breach/assets/gltf_import.h"

#include "breach/assets/detail/gltf_draco.h"
#include "breach/assets/detail/gltf_draco_indices.h"
#include "breach/assets/detail/gltf_extensions.h"
#include "breach/assets/detail/gltf_guard.h"
#include "breach/assets/detail/gltf_material_extensions.h"
#include "breach/assets/detail/gltf_mesh.h"
#include "breach/assets/detail/gltf_meshopt.h"
#include "breach/assets/detail/gltf_schema.h"
#include "breach/assets/detail/gltf_texture_transform.h"
#include "breach/assets/detail/gltf_validate.h"
#include "breach/assets/detail/gltf_webp.h"
#include "breach/platform/files.h"

#include <tiny_gltf.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cerrno>
#include <cstring>
#include <map>
#include <tuple>

namespace breach {

namespace gltf {
namespace {

// Also escapes the other control bytes as \xNN: messages quote bytes of the file (stb_image names an unknown PNG chunk
// by its 4 raw type bytes, tests/corpus/png_chunk_type_control_bytes.glb), and a terminal must not interpret them.
std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        const unsigned char u = static_cast<unsigned char>(c);
        if (c == '\n' || c == '\r') {
            out += ';';
        } else if (u < 0x20 || u == 0x7f) {
            static const char kHex[] = "0123456789abcdef";
            out += "\\x";
            out += kHex[u >> 4];
            out += kHex[u & 15];
        } else {
            out += c;
        }
    }
    return out;
}

glm::dmat4 localTransform(const tinygltf::Node& node) {
    if (node.matrix.size() == 16) return glm::make_mat4(node.matrix.data()); // column-major, as glTF stores it
    glm::dmat4 m(1.0);
    if (node.translation.size() == 3) m = glm::translate(m, glm::make_vec3(node.translation.data()));
    if (node.rotation.size() == 4) {
        glm::dquat q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        const double length = glm::length(q);
        if (length > 0) m *= glm::mat4_cast(q / length);
    }
    if (node.scale.size() == 3) m = glm::scale(m, glm::make_vec3(node.scale.data()));
    return m;
}

bool finite(const glm::dmat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

glm::dvec3 unitOr(glm::dvec3 v, glm::dvec3 fallback) {
    const double length = glm::length(v);
    return length > 0 && std::isfinite(length) ? v / length : fallback;
}

class SceneBuilder {
public:
    SceneBuilder(tinygltf::Model& model, const ImportLimits& limits, Warnings& warnings, Scene& scene)
        : model_(model), limits_(limits), warnings_(warnings), scene_(scene) {}

    void build(int sceneIndex) {
        convertMaterials();
        for (size_t m = 0; m < model_.meshes.size(); ++m) { // every mesh, so that unused ones are validated too
            std::vector<Mesh> primitives;
            for (size_t p = 0; p < model_.meshes[m].primitives.size(); ++p) {
                auto mesh = convertPrimitive(model_, model_.meshes[m].primitives[p], at("meshes", m) + "." + at("primitives", p), warnings_);
                if (!mesh) continue;
                const int material = model_.meshes[m].primitives[p].material;
                mesh->material = material >= 0 ? material : int(defaultMaterial());
                keepUsedUvSets(*mesh, at("meshes", m) + "." + at("primitives", p));
                primitives.push_back(std::move(*mesh));
            }
            converted_.push_back(std::move(primitives));
        }
        sceneMeshes_.assign(model_.meshes.size(), -1);
        std::vector<int> roots;
        if (sceneIndex >= 0) {
            roots = model_.scenes[size_t(sceneIndex)].nodes;
        } else {
            std::vector<bool> child(model_.nodes.size(), false);
            for (const auto& node : model_.nodes)
                for (int c : node.children) child[size_t(c)] = true;
            for (size_t n = 0; n < model_.nodes.size(); ++n)
                if (!child[n]) roots.push_back(int(n));
        }
        // Iterative: validated acyclic, but a deep chain must not exhaust the stack.
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::dmat4(1.0));
        while (!stack.empty()) {
            auto [index, parentWorld] = stack.back();
            stack.pop_back();
            const tinygltf::Node& node = model_.nodes[size_t(index)];
            const glm::dmat4 world = parentWorld * localTransform(node);
            if (!finite(world)) throw ImportFailure(at("nodes", size_t(index)), "world transform is not finite");
            place(node, size_t(index), world);
            for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.emplace_back(*c, world);
        }
        warnUnsupported();
    }

private:
    uint32_t defaultMaterial() {
        if (defaultMaterial_ < 0) {
            defaultMaterial_ = int(scene_.materials.size());
            Material m;
            m.name = "default";
            scene_.materials.push_back(m);
        }
        return uint32_t(defaultMaterial_);
    }

    void convertMaterials() {
        for (size_t i = 0; i < model_.materials.size(); ++i) {
            const tinygltf::Material& src = model_.materials[i];
            const std::string path = at("materials", i);
            const auto& pbr = src.pbrMetallicRoughness;
            Material m;
            m.name = src.name.empty() ? path : src.name;
            const auto& f = pbr.baseColorFactor;
            m.baseColor = glm::vec4(float(f[0]), float(f[1]), float(f[2]), float(f[3]));
            m.baseColorTexture = textureSlot(pbr.baseColorTexture, path + ".pbrMetallicRoughness.baseColorTexture", true,
                                             m, TextureSlot::BaseColor);
            // Factors were checked finite and in 0..1 by validateMaterials; tinygltf fills the spec defaults (1, 1).
            m.metallic = float(pbr.metallicFactor);
            m.roughness = float(pbr.roughnessFactor);
            m.metallicRoughnessTexture = textureSlot(pbr.metallicRoughnessTexture,
                                                     path + ".pbrMetallicRoughness.metallicRoughnessTexture", false,
                                                     m, TextureSlot::MetalRough);
            m.normalTexture = textureSlot(src.normalTexture, path + ".normalTexture", false, m, TextureSlot::Normal);
            m.normalScale = float(src.normalTexture.scale);
            m.emissiveTexture = textureSlot(src.emissiveTexture, path + ".emissiveTexture", true, m, TextureSlot::Emissive);
            m.occlusionTexture = textureSlot(src.occlusionTexture, path + ".occlusionTexture", false, m, TextureSlot::Occlusion);
            m.occlusionStrength = float(src.occlusionTexture.strength); // 0..1 (validateMaterials)
            m.alphaMode = src.alphaMode == "MASK" ? AlphaMode::Mask : src.alphaMode == "BLEND" ? AlphaMode::Blend : AlphaMode::Opaque;
            m.alphaCutoff = float(src.alphaCutoff);
            m.doubleSided = src.doubleSided;
            m.emissive = glm::vec3(float(src.emissiveFactor[0]), float(src.emissiveFactor[1]), float(src.emissiveFactor[2]));
            if (const auto ext = src.extensions.find("KHR_materials_emissive_strength"); ext != src.extensions.end() &&
                                                                                        ext->second.Has("emissiveStrength")) {
                const tinygltf::Value& strength = ext->second.Get("emissiveStrength");
                const double s = strength.IsNumber() || strength.IsInt() ? strength.GetNumberAsDouble() : -1.0;
                if (!finiteAsFloat(s) || s < 0)
                    throw ImportFailure(path + ".extensions.KHR_materials_emissive_strength.emissiveStrength",
                                        "must be a finite number >= 0");
                m.emissiveStrength = float(s);
            }
            m.ext = readMaterialExtensions(src, path, [this](const tinygltf::Value& info, const std::string& p, bool srgb,
                                                             float* scale) { return extensionTexture(info, p, srgb, scale); });
            scene_.materials.push_back(m);
        }
    }

    // A material's texture reference (TextureInfo, NormalTextureInfo or OcclusionTextureInfo) and its
    // KHR_texture_transform, into the slot's transform and texture coordinate set: TEXCOORD_0 and TEXCOORD_1 are
    // supported (another set, named by the reference or by its transform, drops the texture with a warning, once per
    // kind of slot and file). srgb: colour (base colour, emissive) or data (metallic-roughness, normal, occlusion).
    template <class Info>
    int textureSlot(const Info& info, const std::string& path, bool srgb, Material& m, TextureSlot slot) {
        if (info.index < 0) return -1;
        int texCoord = info.texCoord;
        m.uvTransforms[size_t(slot)] = readTextureTransform(info.extensions, path, texCoord);
        if (texCoord != 0 && texCoord != 1) {
            const std::string kind = path.substr(path.find('.') + 1); // "normalTexture", "pbrMetallicRoughness...."
            warnings_.once("texcoord:" + kind, path + ".texCoord",
                           "only TEXCOORD_0 and TEXCOORD_1 are supported; texture ignored");
            return -1;
        }
        m.texCoords[size_t(slot)] = uint8_t(texCoord);
        return texture(size_t(info.index), srgb);
    }

    // TEXCOORD_1 is kept only where the primitive's material samples it (the pool stores nothing else); a material
    // that samples it on a primitive without it does not sample those slots there (the renderers' rule).
    void keepUsedUvSets(Mesh& mesh, const std::string& path) {
        const Material& material = scene_.materials[size_t(mesh.material)];
        if (!material.usesUvSet1()) mesh.uvs1.clear();
        else if (!mesh.hasUvs1())
            warnings_.once("notexcoord1", path + ".attributes",
                           "the material samples TEXCOORD_1, which the primitive lacks; those textures are not sampled");
    }

    // A material extension's textureInfo (gltf_material_extensions.cpp): the checks a TextureInfo gets from tinygltf
    // and validateMaterials, then textureSlot's rules. Transforms of these textures are not carried (warned).
    int extensionTexture(const tinygltf::Value& info, const std::string& path, bool srgb, float* scale) {
        int texCoord = checkExtensionTextureInfo(info, path, model_.textures.size(), scale);
        if (info.Has("extensions") && info.Get("extensions").IsObject()) {
            const tinygltf::ExtensionMap ext(info.Get("extensions").Get<tinygltf::Value::Object>().begin(),
                                             info.Get("extensions").Get<tinygltf::Value::Object>().end());
            if (!readTextureTransform(ext, path, texCoord).identity())
                warnings_.once("ext-transform", path + ".extensions.KHR_texture_transform",
                               "KHR_texture_transform on a material extension's texture is not supported; drawn untransformed");
        }
        if (texCoord != 0) {
            const std::string slot = path.substr(path.rfind('.') + 1); // "clearcoatTexture"
            warnings_.once("texcoord:" + slot, path + ".texCoord", "only TEXCOORD_0 is supported; texture ignored");
            return -1;
        }
        return texture(size_t(info.Get("index").GetNumberAsInt()), srgb);
    }

    // One Scene texture per (image, sampler, encoding): glTF textures that repeat a pair share it, and one image
    // used both as colour (sRGB) and as data (linear) becomes two textures with the same pixels, decoded once.
    int texture(size_t gltfTexture, bool srgb) {
        const tinygltf::Texture& src = model_.textures[gltfTexture];
        const int source = textureImage(src); // EXT_texture_webp's image where this build decodes WebP
        const std::tuple<int, int, bool> key(source, src.sampler, srgb);
        if (const auto found = textures_.find(key); found != textures_.end()) return found->second;
        int result = -1;
        if (source < 0) {
            warnings_.once("nosource", at("textures", gltfTexture), "texture without an image source is ignored");
        } else {
            tinygltf::Image& image = model_.images[size_t(source)];
            Texture t;
            t.name = image.name.empty() ? at("images", size_t(source)) : image.name;
            t.width = uint32_t(image.width);
            t.height = uint32_t(image.height);
            // The image gate decoded it to RGBA8 once, within the budget; copies for other (sampler, encoding)
            // pairs count against the same budget, or a few hundred small textures could share one large image.
            const uint64_t bytes = uint64_t(t.width) * t.height * 4;
            if (textureBytes_ + bytes > limits_.maxTotalImageBytes)
                throw ImportFailure(at("textures", gltfTexture), "scene textures take " + std::to_string(textureBytes_ + bytes) +
                                                                     " bytes, over the limit of " + std::to_string(limits_.maxTotalImageBytes));
            textureBytes_ += bytes;
            if (const auto first = imageTexture_.find(source); first != imageTexture_.end()) {
                t.rgba8 = scene_.textures[first->second].rgba8;
            } else {
                t.rgba8 = std::move(image.image);
                imageTexture_[source] = scene_.textures.size();
            }
            t.srgb = srgb;
            if (src.sampler >= 0) {
                const tinygltf::Sampler& s = model_.samplers[size_t(src.sampler)];
                t.wrapS = uint32_t(s.wrapS);
                t.wrapT = uint32_t(s.wrapT);
                if (s.minFilter > 0) t.minFilter = uint32_t(s.minFilter);
                if (s.magFilter > 0) t.magFilter = uint32_t(s.magFilter);
            }
            result = int(scene_.textures.size());
            scene_.textures.push_back(std::move(t));
        }
        textures_[key] = result;
        return result;
    }

    void place(const tinygltf::Node& node, size_t index, const glm::dmat4& world) {
        const std::string path = at("nodes", index);
        if (node.mesh >= 0) {
            // Meshes are shared between the nodes that instance them (one Scene mesh per glTF primitive).
            int& first = sceneMeshes_[size_t(node.mesh)];
            std::vector<Mesh>& primitives = converted_[size_t(node.mesh)];
            if (first < 0) {
                first = int(scene_.meshes.size());
                for (Mesh& m : primitives) scene_.meshes.push_back(std::move(m));
            }
            for (size_t p = 0; p < primitives.size(); ++p) {
                Object o;
                o.name = node.name.empty() ? path : node.name;
                o.mesh = uint32_t(first) + uint32_t(p);
                o.material = uint32_t(scene_.meshes[o.mesh].material);
                o.world = world;
                scene_.objects.push_back(o);
            }
        }
        if (node.skin >= 0) warnings_.once("skin", path + ".skin", "skins are ignored");
        const glm::dvec3 position(world[3]);
        const glm::dmat3 basis(world);
        const glm::dvec3 forward = unitOr(basis * glm::dvec3(0, 0, -1), glm::dvec3(0, 0, -1));
        if (node.camera >= 0) {
            const tinygltf::Camera& src = model_.cameras[size_t(node.camera)];
            if (src.type != "perspective") {
                warnings_.once("ortho", at("cameras", size_t(node.camera)), "orthographic cameras are skipped");
            } else {
                Camera c;
                c.name = src.name.empty() ? at("cameras", size_t(node.camera)) : src.name;
                c.position = position;
                c.forward = forward;
                // Up is the node's +Y made orthogonal to forward (a sheared or scaled node may skew it).
                const glm::dvec3 up = basis * glm::dvec3(0, 1, 0);
                c.up = unitOr(up - glm::dot(up, c.forward) * c.forward, std::fabs(c.forward.y) < 0.99 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0));
                c.yfov = float(src.perspective.yfov);
                c.aspect = float(src.perspective.aspectRatio);
                c.znear = float(src.perspective.znear);
                c.zfar = float(src.perspective.zfar);
                scene_.cameras.push_back(c);
            }
        }
        if (const auto ext = node.extensions.find("KHR_lights_punctual"); ext != node.extensions.end()) {
            const size_t li = size_t(ext->second.Get("light").GetNumberAsInt());
            const tinygltf::Light& src = model_.lights[li];
            Light l;
            l.name = src.name.empty() ? "lights[" + std::to_string(li) + "]" : src.name;
            l.type = src.type == "point" ? LightType::Point : src.type == "spot" ? LightType::Spot : LightType::Directional;
            if (src.color.size() == 3) l.color = glm::vec3(float(src.color[0]), float(src.color[1]), float(src.color[2]));
            l.intensity = float(src.intensity);
            l.range = float(src.range);
            l.position = position;
            l.direction = glm::vec3(forward);
            l.innerCone = float(src.spot.innerConeAngle);
            l.outerCone = float(src.spot.outerConeAngle);
            l.castShadows = l.type == LightType::Directional; // KHR_lights_punctual says nothing; docs/lights.md
            scene_.lights.push_back(l);
        }
    }

    void warnUnsupported() {
        if (!model_.animations.empty()) warnings_.once("anim", "animations", "animations are ignored");
        for (size_t i = 0; i < model_.extensionsUsed.size(); ++i) {
            const std::string& e = model_.extensionsUsed[i];
            if (extensionSupport(e) != ExtensionSupport::Read)
                warnings_.once("ext:" + e, at("extensionsUsed", i), "extension " + e + " is ignored");
        }
    }

    tinygltf::Model& model_; // not const: decoded pixels are moved out, not copied
    const ImportLimits& limits_;
    Warnings& warnings_;
    Scene& scene_;
    int defaultMaterial_ = -1;
    std::vector<std::vector<Mesh>> converted_;
    std::vector<int> sceneMeshes_;
    std::map<std::tuple<int, int, bool>, int> textures_; // (image, sampler, srgb) -> Scene texture, -1 = none
    std::map<int, size_t> imageTexture_; // image -> first Scene texture holding its pixels
    uint64_t textureBytes_ = 0;          // RGBA8 bytes of every Scene texture so far
};

void importDocument(const uint8_t* data, size_t size, const std::string& baseDir, bool binary, const ImportLimits& limits,
                    Warnings& warnings, Scene& scene) {
    if (size > limits.maxFileBytes || size > 0xFFFFFFFFull)
        throw ImportFailure("file", std::to_string(size) + " bytes, over the limit of " + std::to_string(limits.maxFileBytes));
    GlbChunks glb;
    const uint8_t* json = data;
    size_t jsonSize = size;
    if (binary) {
        glb = checkGlbContainer(data, size);
        json = glb.json;
        jsonSize = glb.jsonSize;
    }
    checkJsonDepth(json, jsonSize, limits.maxJsonDepth);
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(json, json + jsonSize);
    } catch (const nlohmann::json::parse_error& e) {
        const std::string what = e.what();
        const size_t bracket = what.find("] ");
        throw ImportFailure("json", bracket == std::string::npos ? what : what.substr(bracket + 2));
    }
    checkSchema(doc);
    checkTinygltfPreconditions(doc);
    checkRequiredExtensions(doc, warnings);
    const MeshoptPlan meshopt = planMeshopt(doc, binary, limits);
    FileGate files(baseDir, limits.maxFileBytes);
    checkSources(doc, files, binary ? &glb : nullptr);

    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    files.install(loader);
    ImageGate images(model, limits);
    images.install(loader);
    std::string err, warn;
    // Draco primitives' indices are parsed apart (gltf_draco_indices.h); before the meshopt patch, which copies doc.
    const TinygltfInput dracoInput = detachDracoIndices(doc, data, size, binary ? &glb : nullptr);
    // A file whose EXT_meshopt_compression buffers have no data is loaded as a patched copy (gltf_meshopt.h).
    const std::vector<uint8_t> patched = documentForTinygltf(doc, meshopt, binary ? &glb : nullptr);
    const uint8_t* bytes = patched.empty() ? dracoInput.data : patched.data();
    const size_t length = !patched.empty() ? patched.size() : dracoInput.size;
    const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes, unsigned(length), baseDir)
                           : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes), unsigned(length), baseDir);
    if (images.failed()) throw images.failure();
    // tinygltf 2.7 reports some type errors in err yet returns true: any message is a failure.
    if (!ok || !err.empty()) throw ImportFailure("document", "tinygltf: " + oneLine(err.empty() ? "load failed" : err));
    if (!warn.empty()) warnings.add("document", "tinygltf: " + oneLine(warn));
    restoreDracoIndices(model, dracoInput.detached);
    decodeMeshoptViews(meshopt, model); // before validation: accessors are checked against the decoded bytes
    const int sceneIndex = validateModel(model, warnings);
    validateWebpTextures(model);
    decodeDracoPrimitives(model, limits); // after validation: its references and ranges are checked
    SceneBuilder(model, limits, warnings, scene).build(sceneIndex);
}

} // namespace
} // namespace gltf

ImportResult importGltfFromMemory(const uint8_t* data, size_t size, const std::string& displayName, const std::string& baseDir,
                                  bool binary, Scene& out, const ImportLimits& limits) {
    out = Scene{};
    ImportResult result;
    gltf::Warnings warnings;
    warnings.file = displayName;
    warnings.out = &result.warnings;
    std::string path, why;
    try {
        Scene scene;
        gltf::importDocument(data, size, baseDir, binary, limits, warnings, scene);
        scene.source = displayName;
        out = std::move(scene);
        result.ok = true;
        return result;
    } catch (const gltf::ImportFailure& e) {
        path = e.path;
        why = e.what();
    } catch (const std::bad_alloc&) {
        path = "document";
        why = "out of memory";
    } catch (const std::exception& e) {
        path = "document";
        why = std::string("loader failed: ") + e.what();
    }
    result.error = gltf::oneLine(displayName + ": " + path + ": " + why);
    return result;
}

ImportResult importGltf(const std::string& path, Scene& out, const ImportLimits& limits) {
    out = Scene{};
    auto fail = [&](const std::string& why) {
        ImportResult r;
        r.error = path + ": file: " + why;
        return r;
    };
    std::vector<uint8_t> bytes;
    std::string why;
    if (!platform::readWholeFile(path, limits.maxFileBytes, bytes, why)) return fail(why);
    const size_t slash = path.find_last_of('/');
    const std::string baseDir = slash == std::string::npos ? "." : path.substr(0, slash == 0 ? 1 : slash);
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    return importGltfFromMemory(bytes.data(), bytes.size(), path, baseDir, binary, out, limits);
}

} // namespace breach
