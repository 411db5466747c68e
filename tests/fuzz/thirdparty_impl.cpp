// Fuzz build only: the code of tinygltf 2.7 (with its nlohmann::json parser and base64 decoder) and stb_image /
// stb_image_write, compiled from the headers the Debian packages ship, so that libFuzzer instruments and the
// sanitizers check them. tests/fuzz/CMakeLists.txt links this instead of libtinygltf.so and libstb.so.
//
// The configuration must match what the Debian libraries were built with and what the importer's translation units
// see (src/breach/assets/*.cpp include <tiny_gltf.h> with no TINYGLTF_* macro): the default image loader and writer
// (the TinyGLTF class points at tinygltf::LoadImageData / WriteImageData in its default member initialisers, the
// importer replaces the loader with its own gate), the default fs callbacks (also replaced), nlohmann::json. So no
// TINYGLTF_NO_STB_IMAGE, TINYGLTF_NO_STB_IMAGE_WRITE, TINYGLTF_NO_FS or TINYGLTF_USE_RAPIDJSON here. Debian's
// tiny_gltf.h includes <nlohmann/json.hpp> itself (TINYGLTF_NO_INCLUDE_JSON stays undefined) but <stb_image.h> and
// <stb_image_write.h> without the stb/ directory, so they are included here, first, with their implementations,
// and tinygltf is told not to include them again.

#define STB_IMAGE_IMPLEMENTATION
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#define TINYGLTF_NO_INCLUDE_STB_IMAGE
#define TINYGLTF_NO_INCLUDE_STB_IMAGE_WRITE
#define TINYGLTF_IMPLEMENTATION
#include <tiny_gltf.h>

