// tinygltf 2.7 and draco primitives' indices accessors (detail/gltf_draco_indices.h says why this exists).
#include "breach/assets/detail/gltf_draco_indices.h"

#include <tiny_gltf.h>

#include <cstring>

namespace breach::gltf {

#if BREACH_HAVE_DRACO

namespace {


} // namespace

TinygltfInput detachDracoIndices(nlohmann::json& doc, const uint8_t* data, size_t size, const GlbChunks* glb) {
    TinygltfInput input;
    input.data = data;
    input.size = glb ? glb->declaredLength : size;
    const auto meshes = doc.find("meshes");
    for (size_t m = 0; meshes != doc.end() && m < meshes->size(); ++m) {
        nlohmann::json& primitives = (*meshes)[m].at("primitives");
        for (size_t p = 0; p < primitives.size(); ++p) {
            nlohmann::json& prim = primitives[p];
            const auto ext = prim.find("extensions");
            if (ext == prim.end() || !ext->contains("KHR_draco_mesh_compression") || !prim.contains("indices")) continue;
            input.detached.push_back({m, p, prim.at("indices").get<int>()}); // an index <= INT_MAX (checkSchema)
            prim.erase("indices");
        }
    }
    if (input.detached.empty()) return input;
    // nlohmann writes doubles with enough digits to read back the same value, so tinygltf sees the same numbers.
    std::string text = doc.dump();
    input.storage = glb ? rebuildGlb(std::move(text), *glb) : std::vector<uint8_t>(text.begin(), text.end());
    input.data = input.storage.data();
    input.size = input.storage.size();
    return input;
}

#else

// Without draco the primitives are read from their fallback accessors, and a file without them fails as before.
TinygltfInput detachDracoIndices(nlohmann::json&, const uint8_t* data, size_t size, const GlbChunks* glb) {
    TinygltfInput input;
    input.data = data;
    input.size = glb ? glb->declaredLength : size;
    return input;
}

#endif

void restoreDracoIndices(tinygltf::Model& model, const std::vector<DetachedIndices>& detached) {
    for (const DetachedIndices& d : detached)
        if (d.mesh < model.meshes.size() && d.primitive < model.meshes[d.mesh].primitives.size())
            model.meshes[d.mesh].primitives[d.primitive].indices = d.accessor;
}

} // namespace breach::gltf
