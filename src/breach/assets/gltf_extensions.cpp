#include "breach/assets/detail/gltf_extensions.h"
#include "breach/assets/detail/meshopt_decode.h"

namespace breach::gltf {

ExtensionSupport extensionSupport(const std::string& name) {
    static const char* const kRead[] = {"KHR_lights_punctual",      "KHR_materials_emissive_strength",
                                        "KHR_texture_transform",    "KHR_mesh_quantization",
                                        "KHR_materials_unlit",      "KHR_materials_ior",
                                        "KHR_materials_specular",   "KHR_materials_clearcoat"};
    for (const char* n : kRead)
        if (name == n) return ExtensionSupport::Read;
    // Optional decoders (cmake/optional_decoders.cmake): read where compiled in, else refused when required.
    if (name == "KHR_draco_mesh_compression") return BREACH_HAVE_DRACO ? ExtensionSupport::Read : ExtensionSupport::Refused;
    if (name == "EXT_texture_webp") return BREACH_HAVE_WEBP ? ExtensionSupport::Read : ExtensionSupport::Refused;
    if (name == "EXT_meshopt_compression") return haveMeshoptDecoder() ? ExtensionSupport::Read : ExtensionSupport::Refused;
    // ExtensionSupport::Ignored has no member today: KHR_materials_unlit was one until it was read.
    return ExtensionSupport::Refused;
}

std::string refusalNote(const std::string& name) {
    // gltfpack -ce khr writes vertex codec version 1 (header 0xa1) and KHR allows the COLOR filter: meshoptimizer 0.18
    // decodes neither (measured on gltfpack 1.3's output), so the KHR variant is refused rather than half read.
    if (name == "KHR_meshopt_compression")
        return " (meshoptimizer 0.18 decodes vertex codec version 0 only; this extension's streams may use version 1; "
               "EXT_meshopt_compression is read)";
    return "";
}

} // namespace breach::gltf
