// Private to the glTF importer: EXT_texture_webp. WebP images are decoded by Debian's libwebp when it is compiled in
// (cmake/optional_decoders.cmake); the image gate (gltf_guard.cpp) reads their header and checks the same limits as
// for PNG and JPEG before decoding. Without libwebp a WebP image is refused with one line naming it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
struct Texture;
}

namespace breach::gltf {

// The header's dimensions, read without decoding; false with a reason for a broken header, an animation, or a
// build without libwebp.
bool webpInfo(const unsigned char* bytes, size_t size, int& width, int& height, std::string& why);

// Decodes to RGBA8 (not premultiplied) into `rgba`, which the caller sized to width x height x 4 within its budget;
// false with libwebp's reason, or when the decoded size differs from the header's.
bool webpDecode(const unsigned char* bytes, size_t size, int width, int height, std::vector<unsigned char>& rgba,
                std::string& why);

// The image a texture samples: EXT_texture_webp's source where this build decodes WebP (the extension's fallback
// rule: a texture with both uses WebP where supported), else its own source (-1: none).
int textureImage(const tinygltf::Texture& texture);

// Every textures[i].extensions.EXT_texture_webp.source is an image index in range (checkSchema made it an index).
void validateWebpTextures(const tinygltf::Model& model);

} // namespace breach::gltf
