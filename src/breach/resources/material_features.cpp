#include "breach/resources/material_features.h"

#include "shared/constants.h"

namespace breach {

MaterialMaps materialMaps(const Material& m, const Mesh& mesh) {
    return {m.samples(TextureSlot::BaseColor, mesh), m.samples(TextureSlot::MetalRough, mesh),
            m.samples(TextureSlot::Normal, mesh), m.samples(TextureSlot::Emissive, mesh),
            m.samples(TextureSlot::Occlusion, mesh)};
}

MaterialExtMaps materialExtMaps(const Material& m, bool meshHasUvs) {
    const MaterialExtensions& e = m.ext;
    const bool spec = e.hasSpecular() && !e.unlit && meshHasUvs, coat = e.hasClearcoat() && !e.unlit && meshHasUvs;
    return {spec && e.specularTexture >= 0, spec && e.specularColorTexture >= 0, coat && e.clearcoatTexture >= 0,
            coat && e.clearcoatRoughnessTexture >= 0, coat && e.clearcoatNormalTexture >= 0};
}

uint32_t materialExtFlags(const MaterialExtMaps& maps) {
    uint32_t flags = 0;
    if (maps.specular) flags |= gpu::kMaterialExtSpecularMap;
    if (maps.specularColor) flags |= gpu::kMaterialExtSpecularColorMap;
    if (maps.clearcoat) flags |= gpu::kMaterialExtClearcoatMap;
    if (maps.clearcoatRoughness) flags |= gpu::kMaterialExtClearcoatRoughnessMap;
    if (maps.clearcoatNormal) flags |= gpu::kMaterialExtClearcoatNormalMap;
    return flags;
}

bool needsExtRecord(const Material& m) {
    return !m.ext.unlit && (m.ext.hasSpecular() || m.ext.hasClearcoat());
}

glm::vec4 specularParams(const MaterialExtensions& e) {
    const double f0 = double(dielectricF0(e.ior));
    return glm::vec4(float(f0 * double(e.specularColor.r)), float(f0 * double(e.specularColor.g)),
                     float(f0 * double(e.specularColor.b)), e.specular);
}

glm::vec4 clearcoatParams(const MaterialExtensions& e) {
    return glm::vec4(e.clearcoat, e.clearcoatRoughness, e.clearcoatNormalScale, 0.0f);
}

std::vector<std::pair<std::string, std::string>> materialShaderDefines(const Scene& scene) {
    uint32_t any = 0;
    for (const Object& o : scene.objects) {
        const Material& m = scene.materials[o.material];
        any |= materialFlags(m, materialMaps(m, scene.meshes[o.mesh]));
    }
    auto has = [&](uint32_t flag) { return (any & flag) != 0 ? "1" : "0"; };
    return {{"MATERIAL_METAL_ROUGH_MAPS", has(gpu::kMaterialHasMetalRough)},
            {"MATERIAL_NORMAL_MAPS", has(gpu::kMaterialHasNormalMap)},
            {"MATERIAL_EMISSIVE_MAPS", has(gpu::kMaterialHasEmissiveMap)},
            {"MATERIAL_OCCLUSION_MAPS", has(gpu::kMaterialHasOcclusion)},
            {"MATERIAL_UV_TRANSFORMS", has(gpu::kMaterialUvTransform)},
            {"MATERIAL_UNLIT", has(gpu::kMaterialUnlit)},
            {"MATERIAL_SPECULAR", has(gpu::kMaterialSpecular)},
            {"MATERIAL_CLEARCOAT", has(gpu::kMaterialClearcoat)}};
}

} // namespace breach
