// Private to the glTF importer: a texture reference's KHR_texture_transform (offset, rotation, scale, texCoord).
#pragma once

#include "breach/assets/detail/gltf_guard.h"
#include "breach/scene/uv_transform.h"

#include <tiny_gltf.h>

namespace breach::gltf {

// The transform in ext (a textureInfo's extensions; identity where it has none). texCoord: the set the texture
// reads, which the extension's texCoord overrides. path: the textureInfo's ("materials[0].normalTexture").
// Throws on a value that is not what the extension allows (non-finite, wrong arity, negative texCoord).
UvTransform readTextureTransform(const tinygltf::ExtensionMap& ext, const std::string& path, int& texCoord);

} // namespace breach::gltf
