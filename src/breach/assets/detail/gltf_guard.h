// Private to the glTF importer: the guards that run before and around tinygltf (container, nesting, files, images).
// Each one turns hostile input into an ImportFailure naming the glTF object at fault, before tinygltf can misbehave.
#pragma once

#include "breach/assets/gltf_import.h"

#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace tinygltf {
class Model;
class TinyGLTF;
struct Image;
}

namespace breach::gltf {

// Thrown inside the importer only; importGltf* turn it into "<file>: <path>: <why>".
struct ImportFailure : std::runtime_error {
    std::string path;
    ImportFailure(std::string objectPath, const std::string& why) : std::runtime_error(why), path(std::move(objectPath)) {}
};

// Collects one-line warnings; `once` keys make a skipped feature appear a single time per file.
struct Warnings {
    std::string file;
    std::vector<std::string>* out = nullptr;
    std::set<std::string> said;
    void add(const std::string& path, const std::string& why) { out->push_back(file + ": " + path + ": " + why); }
    void once(const std::string& key, const std::string& path, const std::string& why) {
        if (said.insert(key).second) add(path, why);
    }
};

struct GlbChunks {
    size_t declaredLength = 0;     // GLB header length, <= the bytes we have
    const uint8_t* json = nullptr;
    size_t jsonSize = 0;
    const uint8_t* bin = nullptr;  // null when the BIN chunk is absent
    size_t binSize = 0;
};

// The GLB container around new JSON text and glb's BIN chunk (copied): what the importer hands tinygltf after it
// rewrote the JSON (draco indices detached, meshopt fallback buffers given a placeholder).
std::vector<uint8_t> rebuildGlb(std::string json, const GlbChunks& glb);

// tinygltf 2.7 checks the BIN chunk against the file length without its 8-byte header (an over-read).
GlbChunks checkGlbContainer(const uint8_t* data, size_t size);

// A byte scan for [ and { outside strings: nlohmann and tinygltf recurse per level and overflow the stack at ~20k.
void checkJsonDepth(const uint8_t* data, size_t size, uint32_t maxDepth);

// The only files tinygltf may read: regular files below the asset's folder, approved one by one before parsing.
class FileGate {
public:
    FileGate(std::string baseDir, uint64_t maxBytes) : baseDir_(std::move(baseDir)), maxBytes_(maxBytes) {}
    // Checks an external URI (not data:) and approves it, or throws naming objectPath.
    void approve(const std::string& uri, const std::string& objectPath);
    void install(tinygltf::TinyGLTF& loader);
    const std::string& baseDir() const { return baseDir_; }

private:
    static bool fileExists(const std::string& path, void* gate);
    static std::string expandPath(const std::string& path, void* gate);
    static bool readFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* gate);
    static bool writeFile(std::string* err, const std::string& path, const std::vector<unsigned char>&, void*);

    std::string baseDir_;
    uint64_t maxBytes_;
    std::map<std::string, std::string> approved_; // path as tinygltf spells it -> path on disk
};

// Decodes every image to RGBA8 after checking its byte range, its header dimensions and the memory budget.
class ImageGate {
public:
    ImageGate(const tinygltf::Model& model, const ImportLimits& limits) : model_(model), limits_(limits) {}
    void install(tinygltf::TinyGLTF& loader);
    // The first rejection, so that the caller reports it instead of tinygltf's text.
    bool failed() const { return !failurePath_.empty(); }
    ImportFailure failure() const { return ImportFailure(failurePath_, failureWhy_); }

private:
    static bool load(tinygltf::Image* image, int index, std::string* err, std::string* warn, int, int,
                     const unsigned char* bytes, int size, void* gate);
    bool reject(const std::string& path, const std::string& why, std::string* err);

    const tinygltf::Model& model_;
    ImportLimits limits_;
    uint64_t decodedTotal_ = 0;
    std::string failurePath_, failureWhy_;
};

// Percent-decoding as RFC 3986 (what glTF URIs are); throws on malformed escapes.
std::string percentDecode(const std::string& uri, const std::string& objectPath);
bool isDataUri(const std::string& uri);

} // namespace breach::gltf
