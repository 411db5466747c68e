// What an image's first bytes say it is. glTF allows PNG and JPEG (and WebP through EXT_texture_webp); nothing
// else is handed to a decoder, whatever its mimeType or file name claims: stb_image would also parse PNM, BMP, GIF,
// PSD, PIC, TGA and HDR, and its PNM header reader overflows a signed int on a long run of digits.
#pragma once

#include <cstddef>
#include <cstring>

namespace breach {

enum class ImageFormat { Png, Jpeg, Webp, Other };

inline ImageFormat sniffImageFormat(const unsigned char* bytes, size_t size) {
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (size >= 8 && std::memcmp(bytes, png, 8) == 0) return ImageFormat::Png;
    if (size >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8 && bytes[2] == 0xFF) return ImageFormat::Jpeg;
    if (size >= 12 && std::memcmp(bytes, "RIFF", 4) == 0 && std::memcmp(bytes + 8, "WEBP", 4) == 0)
        return ImageFormat::Webp;
    return ImageFormat::Other;
}

} // namespace breach
