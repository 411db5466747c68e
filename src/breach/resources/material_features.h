// What a material asks of the shaders beyond its metallic-roughness maps: the glTF material extensions' flags and
// records, and the one decision of which MATERIAL_* code both renderers compile in (the kinds a drawn material uses).
#pragma once

#include "breach/resources/material_table.h"

#include <string>
#include <utility>
#include <vector>

namespace breach {

// The maps of a material a draw of a mesh samples (the texture is set and the mesh has the UV set the slot names), as
// the direct renderer decides per draw; the material table adds residency.
MaterialMaps materialMaps(const Material& m, const Mesh& mesh);

// Which of a material's extension maps a draw samples (shared/constants.h kMaterialExt*).
struct MaterialExtMaps {
    bool specular = false, specularColor = false, clearcoat = false, clearcoatRoughness = false, clearcoatNormal = false;
};
MaterialExtMaps materialExtMaps(const Material& m, bool meshHasUvs);
uint32_t materialExtFlags(const MaterialExtMaps& maps);
// A material has a MaterialExtRecord: the specular or clearcoat path reads one.
bool needsExtRecord(const Material& m);
// The record's factors (MaterialExtRecord.specular / .clearcoat; the direct renderer's kLocSpecular / kLocClearcoat):
// rgb dielectricF0(ior) * specularColor in double rounded once (1.5 and white give exactly 0.04f), w the strength.
glm::vec4 specularParams(const MaterialExtensions& e);
glm::vec4 clearcoatParams(const MaterialExtensions& e);

// The MATERIAL_* defines of both renderers' colour and depth programs: each kind of map where a drawn object's mesh
// has UVs and its material has the map, each extension where a drawn object's material has it.
std::vector<std::pair<std::string, std::string>> materialShaderDefines(const Scene& scene);

} // namespace breach
