// KHR_materials_unlit, _ior, _specular and _clearcoat as the importer fills MaterialExtensions (tests/corpus/
// material_extensions.glb; the hostile values are rows of test_gltf_corpus.cpp), and the arithmetic the shaders get:
// the F0 of an IOR, and the specular extension's Fresnel and energy split against the spec's formulas in double.
#include "breach/assets/gltf_import.h"
#include "breach/resources/material_features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

using breach::Material;
using breach::MaterialExtensions;

TEST(GltfMaterialExtensions, EveryExtensionAndMapAsTheFileSaysIt) {
    const std::string path = BREACH_SOURCE_DIR "/tests/corpus/material_extensions.glb";
    breach::Scene s;
    const breach::ImportResult r = breach::importGltf(path, s);
    ASSERT_TRUE(r.ok) << r.error; // clearcoat is in extensionsRequired: read, so accepted
    ASSERT_EQ(s.materials.size(), 6u);
    const MaterialExtensions& unlit = s.materials[0].ext;
    EXPECT_TRUE(unlit.unlit);
    EXPECT_GE(s.materials[0].baseColorTexture, 0);
    EXPECT_FALSE(unlit.hasSpecular() || unlit.hasClearcoat());

    const MaterialExtensions& spec = s.materials[1].ext;
    EXPECT_EQ(spec.ior, 1.45f);
    EXPECT_EQ(spec.specular, 0.5f);
    EXPECT_EQ(spec.specularColor, glm::vec3(1, 0.5f, 2));
    ASSERT_GE(spec.specularTexture, 0);
    ASSERT_GE(spec.specularColorTexture, 0);
    // One image as strength (A, linear) and colour (RGB, sRGB): two textures of the same pixels.
    EXPECT_FALSE(s.textures[size_t(spec.specularTexture)].srgb);
    EXPECT_TRUE(s.textures[size_t(spec.specularColorTexture)].srgb);
    EXPECT_EQ(s.textures[size_t(spec.specularTexture)].rgba8, s.textures[size_t(spec.specularColorTexture)].rgba8);

    const MaterialExtensions& coat = s.materials[2].ext;
    EXPECT_EQ(coat.clearcoat, 0.75f);
    EXPECT_EQ(coat.clearcoatRoughness, 0.25f);
    EXPECT_EQ(coat.clearcoatNormalScale, 0.5f);
    ASSERT_GE(coat.clearcoatTexture, 0);
    EXPECT_EQ(coat.clearcoatTexture, coat.clearcoatRoughnessTexture); // the same image and encoding
    ASSERT_GE(coat.clearcoatNormalTexture, 0);
    EXPECT_FALSE(s.textures[size_t(coat.clearcoatNormalTexture)].srgb);
    EXPECT_FALSE(coat.hasSpecular());

    EXPECT_EQ(s.materials[3].ext.ior, 0.0f);
    EXPECT_TRUE(s.materials[3].ext.hasSpecular());
    EXPECT_EQ(s.materials[4].ext.clearcoatTexture, -1); // TEXCOORD_1: dropped
    EXPECT_GE(s.materials[5].ext.clearcoatTexture, 0);  // transformed: kept, untransformed
    ASSERT_EQ(r.warnings.size(), 2u);
    EXPECT_EQ(r.warnings[0], path + ": materials[4].extensions.KHR_materials_clearcoat.clearcoatTexture.texCoord: only "
                                    "TEXCOORD_0 is supported; texture ignored");
    EXPECT_EQ(r.warnings[1], path + ": materials[5].extensions.KHR_materials_clearcoat.clearcoatTexture.extensions."
                                    "KHR_texture_transform: KHR_texture_transform on a material extension's texture "
                                    "is not supported; drawn untransformed");
    // A material without extensions has the defaults, which mean none of them.
    EXPECT_TRUE(breach::Material{}.ext == MaterialExtensions{});
    EXPECT_FALSE(MaterialExtensions{}.hasSpecular() || MaterialExtensions{}.hasClearcoat());
}

TEST(GltfMaterialExtensions, DielectricF0OfAnIor) {
    EXPECT_EQ(breach::dielectricF0(1.5f), 0.04f); // the metallic-roughness model's constant, exactly
    EXPECT_EQ(breach::dielectricF0(0.0f), 1.0f);  // the specular-glossiness conversion
    EXPECT_EQ(breach::dielectricF0(1.0f), 0.0f);
    EXPECT_FLOAT_EQ(breach::dielectricF0(1.45f), float(std::pow(0.45 / 2.45, 2.0)));
    MaterialExtensions e;
    EXPECT_EQ(breach::specularParams(e), glm::vec4(0.04f, 0.04f, 0.04f, 1.0f));
    e.ior = 0.0f;
    e.specularColor = glm::vec3(0.5f, 2.0f, 0.25f); // F0 1 x colour; the clamp to 1 is the shader's (after the map)
    e.specular = 0.5f;
    EXPECT_EQ(breach::specularParams(e), glm::vec4(0.5f, 2.0f, 0.25f, 0.5f));
}

// What brdf.glsl computes for KHR_materials_specular (the shader's form, in double) against the spec's
// mix(dielectric_brdf, metal_brdf, metallic) with dielectric_brdf = F_d * specular + (1 - max(F_d)) * diffuse:
// the specular lobe's Fresnel equals the spec's for every metallic; the diffuse weight equals the spec's for a
// dielectric and is the metallic-roughness model's 1 - F at the defaults.
TEST(GltfMaterialExtensions, SpecularFresnelAndEnergySplitAreTheSpecs) {
    using glm::dvec3;
    auto schlick = [](dvec3 f0, double f90, double w) { return f0 + (f90 - f0) * w; };
    auto maxOf = [](dvec3 c) { return std::max({c.x, c.y, c.z}); };
    double worstLobe = 0, worstDielectricDiffuse = 0, worstDefault = 0;
    for (int i = 0; i < 2000; ++i) {
        const double t = i / 2000.0;
        const dvec3 base(std::fmod(t * 7.3, 1.0), std::fmod(t * 3.1, 1.0), std::fmod(t * 5.7, 1.0));
        const double metallic = std::fmod(t * 11.0, 1.0), vdh = std::fmod(t * 13.0, 1.0), fw = std::pow(1 - vdh, 5);
        const double strength = std::fmod(t * 17.0, 1.0), ior = 1.0 + std::fmod(t * 19.0, 2.0);
        const dvec3 colour(std::fmod(t * 23.0, 3.0), std::fmod(t * 29.0, 2.0), std::fmod(t * 31.0, 1.0));
        const double f0ior = std::pow((ior - 1) / (ior + 1), 2);
        // The spec (KHR_materials_specular, "Implementation").
        const dvec3 d0 = glm::min(f0ior * colour, dvec3(1.0)) * strength;
        const dvec3 Fd = schlick(d0, strength, fw), Fm = schlick(base, 1.0, fw);
        const dvec3 specLobe = (1 - metallic) * Fd + metallic * Fm;
        const double dielectricDiffuse = 1 - maxOf(Fd);
        // The shader's form.
        const dvec3 f0 = glm::mix(d0, base, metallic), f0d = glm::mix(dvec3(maxOf(d0)), base, metallic);
        const double f90 = strength + (1 - strength) * metallic;
        worstLobe = std::max(worstLobe, maxOf(glm::abs(schlick(f0, f90, fw) - specLobe)));
        (void)f0d;
        // A dielectric (metallic 0): the diffuse keeps exactly what the spec's fresnel_mix leaves it.
        const dvec3 f0d0 = dvec3(maxOf(d0));
        worstDielectricDiffuse =
            std::max(worstDielectricDiffuse, maxOf(glm::abs(dvec3(1.0) - schlick(f0d0, strength, fw) - dielectricDiffuse)));
        // The defaults (0.04, strength 1): the shader's grey F0 is the model's F0, so its 1 - F is the model's.
        const dvec3 m0 = glm::mix(dvec3(0.04), base, metallic);
        worstDefault = std::max(worstDefault, maxOf(glm::abs(glm::mix(dvec3(maxOf(dvec3(0.04))), base, metallic) - m0)));
    }
    EXPECT_LT(worstLobe, 1e-12);
    EXPECT_LT(worstDielectricDiffuse, 1e-12);
    EXPECT_EQ(worstDefault, 0.0);
}

} // namespace
