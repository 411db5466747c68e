// EXT_texture_webp: WebP header and decoding through libwebp, and the texture's choice of image (detail/gltf_webp.h).
#include "breach/assets/detail/gltf_webp.h"

#include "breach/assets/detail/gltf_guard.h"
#include "breach/assets/detail/gltf_validate.h"

#include <tiny_gltf.h>

#if BREACH_HAVE_WEBP
#include <webp/decode.h>
#endif


namespace breach::gltf {

namespace {

const char* const kWebpExtension = "EXT_texture_webp";

// The extension's source, or -1 when the texture has no EXT_texture_webp.
int webpSource(const tinygltf::Texture& texture) {
    const auto ext = texture.extensions.find(kWebpExtension);
    if (ext == texture.extensions.end() || !ext->second.Has("source")) return -1;
    return ext->second.Get("source").GetNumberAsInt();
}

#if BREACH_HAVE_WEBP
std::string webpStatusText(VP8StatusCode status) {
    switch (status) {
    case VP8_STATUS_OUT_OF_MEMORY: return "out of memory";
    case VP8_STATUS_INVALID_PARAM: return "invalid parameter";
    case VP8_STATUS_BITSTREAM_ERROR: return "bitstream error";
    case VP8_STATUS_UNSUPPORTED_FEATURE: return "unsupported feature";
    case VP8_STATUS_SUSPENDED: return "suspended";
    case VP8_STATUS_USER_ABORT: return "aborted";
    case VP8_STATUS_NOT_ENOUGH_DATA: return "not enough data";
    default: return "status " + std::to_string(int(status));
    }
}
#endif

} // namespace

#if BREACH_HAVE_WEBP

bool webpInfo(const unsigned char* bytes, size_t size, int& width, int& height, std::string& why) {
    WebPBitstreamFeatures features;
    // WebPGetFeatures is WebPGetInfo with the reason kept: the RIFF/VP8/VP8L/VP8X headers only, no pixel decoded.
    const VP8StatusCode status = WebPGetFeatures(bytes, size, &features);
    if (status != VP8_STATUS_OK) {
        why = "not a decodable WebP image (" + webpStatusText(status) + ")";
        return false;
    }
    if (features.has_animation) {
        why = "animated WebP is not supported";
        return false;
    }
    width = features.width;
    height = features.height;
    return true;
}

bool webpDecode(const unsigned char* bytes, size_t size, int width, int height, std::vector<unsigned char>& rgba,
                std::string& why) {
    WebPDecoderConfig config;
    if (!WebPInitDecoderConfig(&config)) {
        why = "libwebp version mismatch";
        return false;
    }
    // Decoded straight into the budgeted buffer: libwebp allocates no output of its own.
    config.output.colorspace = MODE_RGBA;
    config.output.is_external_memory = 1;
    config.output.width = width;
    config.output.height = height;
    config.output.u.RGBA.rgba = rgba.data();
    config.output.u.RGBA.stride = width * 4;
    config.output.u.RGBA.size = rgba.size();
    const VP8StatusCode status = WebPDecode(bytes, size, &config);
    const bool sameSize = config.output.width == width && config.output.height == height;
    WebPFreeDecBuffer(&config.output); // frees nothing external; releases what libwebp kept besides
    if (status != VP8_STATUS_OK) {
        why = "WebP decoding failed (" + webpStatusText(status) + ")";
        return false;
    }
    if (!sameSize) {
        why = "decoded size differs from the header";
        return false;
    }
    return true;
}

int textureImage(const tinygltf::Texture& texture) {
    const int webp = webpSource(texture);
    return webp >= 0 ? webp : texture.source;
}

#else

bool webpInfo(const unsigned char*, size_t, int&, int&, std::string& why) {
    why = "WebP image, and this build has no WebP decoder (EXT_texture_webp needs libwebp)";
    return false;
}

bool webpDecode(const unsigned char*, size_t, int, int, std::vector<unsigned char>&, std::string& why) {
    why = "this build has no WebP decoder";
    return false;
}

int textureImage(const tinygltf::Texture& texture) { return texture.source; }

#endif

void validateWebpTextures(const tinygltf::Model& model) {
    for (size_t i = 0; i < model.textures.size(); ++i) {
        const auto ext = model.textures[i].extensions.find(kWebpExtension);
        if (ext == model.textures[i].extensions.end()) continue;
        const std::string path = at("textures", i) + ".extensions." + kWebpExtension + ".source";
        if (!ext->second.Has("source")) throw ImportFailure(path, "required property missing");
        const int source = webpSource(model.textures[i]);
        if (source < 0 || size_t(source) >= model.images.size())
            throw ImportFailure(path, "index " + std::to_string(source) + " >= image count " + std::to_string(model.images.size()));
    }
}

} // namespace breach::gltf
