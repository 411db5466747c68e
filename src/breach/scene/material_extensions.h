// The glTF material extensions a Material carries beyond metallic-roughness: KHR_materials_unlit, KHR_materials_ior,
// KHR_materials_specular and KHR_materials_clearcoat, with the extensions' defaults, so a material that has none of
// them compares equal to one that never heard of them (and costs the renderers and the package nothing).
#pragma once

#include <glm/glm.hpp>

namespace breach {

struct MaterialExtensions {
    // KHR_materials_unlit: base colour (factor x texture x vertex colour) only, no lighting.
    bool unlit = false;
    // KHR_materials_ior: >= 1, or 0 (an F0 of 1: the specular-glossiness conversion).
    float ior = 1.5f;
    // KHR_materials_specular: the dielectric lobe's strength (x specularTexture's A) and its F0 colour (linear,
    // may exceed 1; x specularColorTexture's RGB, sRGB). Textures index Scene::textures, -1 = none.
    float specular = 1.0f;
    glm::vec3 specularColor{1.0f};
    int specularTexture = -1;
    int specularColorTexture = -1;
    // KHR_materials_clearcoat: the coat's weight (x clearcoatTexture's R) and perceptual roughness (x
    // clearcoatRoughnessTexture's G), its own normal map (linear; none = the geometric normal).
    float clearcoat = 0.0f;
    float clearcoatRoughness = 0.0f;
    int clearcoatTexture = -1;
    int clearcoatRoughnessTexture = -1;
    int clearcoatNormalTexture = -1;
    float clearcoatNormalScale = 1.0f;

    // Something other than the dielectric F0 of 0.04 with full strength: what the shaders' specular path is for.
    bool hasSpecular() const {
        return ior != 1.5f || specular != 1.0f || specularColor != glm::vec3(1.0f) || specularTexture >= 0 ||
               specularColorTexture >= 0;
    }
    // A coat of weight 0 is no coat (its textures multiply 0).
    bool hasClearcoat() const { return clearcoat > 0.0f; }
    bool operator==(const MaterialExtensions& o) const;
};

// ((ior - 1) / (ior + 1))^2 in double, rounded once: 1.5 gives exactly the float 0.04f of the metallic-roughness
// model, 0 gives 1. What the shaders multiply by the specular colour (then clamp to 1, times the strength).
float dielectricF0(float ior);

} // namespace breach
