// Private to the glTF importer: KHR_materials_unlit, _ior, _specular and _clearcoat on a material, each value checked
// as its schema allows (an ImportFailure naming the value otherwise).
#pragma once

#include "breach/assets/detail/gltf_guard.h"
#include "breach/scene/material_extensions.h"

#include <tiny_gltf.h>

#include <functional>
#include <string>

namespace breach::gltf {

// An extension's textureInfo (a JSON object) as a Scene texture: -1 where it is dropped (another TEXCOORD set).
// path: the textureInfo's ("materials[2].extensions.KHR_materials_clearcoat.clearcoatTexture"); srgb: colour or data;
// scale: where the reference has one (a normal texture's), else null.
using ExtensionTexture = std::function<int(const tinygltf::Value& info, const std::string& path, bool srgb, float* scale)>;

// The material's extensions (path: "materials[i]"); defaults where it has none.
MaterialExtensions readMaterialExtensions(const tinygltf::Material& src, const std::string& path,
                                          const ExtensionTexture& texture);

// The checks of a textureInfo object every extension texture gets: an integer index below textureCount, an integer
// texCoord >= 0 (returned), a finite scale. Throws naming the member.
int checkExtensionTextureInfo(const tinygltf::Value& info, const std::string& path, size_t textureCount, float* scale);

} // namespace breach::gltf
