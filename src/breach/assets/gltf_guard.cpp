// Guards around tinygltf 2.7: GLB chunk bounds, JSON nesting, confined file access and budgeted image decoding.
// Each measured failure mode of tinygltf 2.7 (tests/corpus/README.md) is stopped here before the library sees the input.
#include "breach/assets/detail/gltf_guard.h"
#include "breach/assets/detail/gltf_webp.h"
#include "breach/image/format.h"
#include "breach/platform/files.h"

#include <tiny_gltf.h>
#include <stb_image.h> // Debian: -I/usr/include/stb (pkg-config stb); vcpkg: its include folder

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstring>

namespace breach::gltf {

namespace {

uint32_t readU32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

int hexValue(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// tinygltf decodes URIs as HTML forms do ('+' becomes a space); the gate must know the name it will ask for.
std::string tinygltfSpelling(const std::string& uri) {
    std::string plus = uri;
    for (char& c : plus)
        if (c == '+') c = ' ';
    return percentDecode(plus, "");
}

// stb_image 2.27 copies an IDAT chunk into its growing buffer before that buffer exists when the first IDAT is empty:
// memcpy(NULL, ..., 0), undefined behaviour the fuzzer found (tests/corpus/png_first_idat_empty.glb). Walks the chunks
// as stb does (length, type, data, CRC) up to the first IDAT.
bool pngFirstIdatIsEmpty(const unsigned char* bytes, size_t size) {
    static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (size < 8 || std::memcmp(bytes, kSignature, 8) != 0) return false;
    for (uint64_t at = 8; at + 8 <= size;) {
        const uint64_t length = uint64_t(bytes[at]) << 24 | uint64_t(bytes[at + 1]) << 16 | uint64_t(bytes[at + 2]) << 8 | bytes[at + 3];
        if (std::memcmp(bytes + at + 4, "IDAT", 4) == 0) return length == 0;
        at += 12 + length;
    }
    return false;
}

std::string joinPath(const std::string& dir, const std::string& name) {
    if (dir.empty()) return name;
    return dir.back() == '/' ? dir + name : dir + "/" + name;
}

} // namespace

GlbChunks checkGlbContainer(const uint8_t* data, size_t size) {
    if (size < 20) throw ImportFailure("glb", "file of " + std::to_string(size) + " bytes is shorter than a GLB header");
    if (std::memcmp(data, "glTF", 4) != 0) throw ImportFailure("glb", "magic is not 'glTF'");
    if (readU32(data + 4) != 2) throw ImportFailure("glb", "version " + std::to_string(readU32(data + 4)) + " is not 2");
    GlbChunks chunks;
    chunks.declaredLength = readU32(data + 8);
    if (chunks.declaredLength > size)
        throw ImportFailure("glb", "header length " + std::to_string(chunks.declaredLength) + " > file size " +
                                       std::to_string(size));
    const uint64_t length = chunks.declaredLength;
    const uint64_t jsonLength = readU32(data + 12);
    if (readU32(data + 16) != 0x4E4F534Au) throw ImportFailure("glb.chunks[0]", "first chunk is not JSON");
    if (jsonLength == 0 || 20 + jsonLength > length)
        throw ImportFailure("glb.chunks[0]", "JSON chunk of " + std::to_string(jsonLength) +
                                                 " bytes runs past the GLB length " + std::to_string(length));
    if (jsonLength % 4 != 0)
        throw ImportFailure("glb.chunks[0]", "JSON chunk length " + std::to_string(jsonLength) + " is not a multiple of 4");
    chunks.json = data + 20;
    chunks.jsonSize = size_t(jsonLength);
    const uint64_t binStart = 20 + jsonLength;
    if (binStart == length) return chunks;
    // The 8-byte chunk header is part of the bounds, which is exactly what tinygltf 2.7 forgets.
    if (binStart + 8 > length) throw ImportFailure("glb.chunks[1]", "chunk header runs past the GLB length");
    const uint64_t binLength = readU32(data + binStart);
    if (readU32(data + binStart + 4) != 0x004E4942u) throw ImportFailure("glb.chunks[1]", "second chunk is not BIN");
    if (binStart + 8 + binLength > length)
        throw ImportFailure("glb.chunks[1]", "BIN chunk of " + std::to_string(binLength) + " bytes runs past the GLB length " +
                                                 std::to_string(length));
    if (binLength < 4 || binLength % 4 != 0)
        throw ImportFailure("glb.chunks[1]", "BIN chunk length " + std::to_string(binLength) + " is not a positive multiple of 4");
    chunks.bin = data + binStart + 8;
    chunks.binSize = size_t(binLength);
    return chunks;
}

void checkJsonDepth(const uint8_t* data, size_t size, uint32_t maxDepth) {
    uint32_t depth = 0;
    bool inString = false, escaped = false;
    for (size_t i = 0; i < size; ++i) {
        const uint8_t c = data[i];
        if (inString) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > maxDepth)
                throw ImportFailure("json", "nested deeper than " + std::to_string(maxDepth) + " levels at byte " + std::to_string(i));
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
}

std::string percentDecode(const std::string& uri, const std::string& objectPath) {
    std::string out;
    out.reserve(uri.size());
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] != '%') {
            out += uri[i];
            continue;
        }
        const int hi = i + 2 < uri.size() ? hexValue(uri[i + 1]) : -1;
        const int lo = i + 2 < uri.size() ? hexValue(uri[i + 2]) : -1;
        if (hi < 0 || lo < 0) throw ImportFailure(objectPath, "malformed percent-encoding at character " + std::to_string(i));
        out += char(hi * 16 + lo);
        i += 2;
    }
    return out;
}

bool isDataUri(const std::string& uri) { return uri.compare(0, 5, "data:") == 0; }

void FileGate::approve(const std::string& uri, const std::string& objectPath) {
    if (uri.empty()) throw ImportFailure(objectPath, "empty URI");
    // RFC 3986 scheme: ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) ":" before any '/'.
    const size_t colon = uri.find(':');
    if (colon != std::string::npos && uri.find('/') > colon && std::isalpha(uint8_t(uri[0])))
        throw ImportFailure(objectPath, "URI scheme '" + uri.substr(0, colon) + "' is not allowed (only relative paths and data:)");
    const std::string name = percentDecode(uri, objectPath);
    if (name.find('\0') != std::string::npos) throw ImportFailure(objectPath, "URI contains a NUL character");
    if (name[0] == '/' || name[0] == '\\') throw ImportFailure(objectPath, "absolute path '" + name + "' is not allowed");
    std::string segment;
    for (size_t i = 0; i <= name.size(); ++i) {
        if (i < name.size() && name[i] != '/' && name[i] != '\\') {
            segment += name[i];
            continue;
        }
        if (segment == "..") throw ImportFailure(objectPath, "path '" + name + "' has a '..' component");
        segment.clear();
    }
    if (baseDir_.empty()) throw ImportFailure(objectPath, "external file '" + name + "' is not allowed for in-memory input");
    const std::string onDisk = joinPath(baseDir_, name);
    const platform::FileInfo info = platform::fileInfo(onDisk);
    if (info.kind == platform::FileKind::Missing) throw ImportFailure(objectPath, "cannot open '" + name + "': " + info.error);
    if (info.kind != platform::FileKind::Regular) throw ImportFailure(objectPath, "'" + name + "' is not a regular file");
    if (info.size > maxBytes_)
        throw ImportFailure(objectPath, "'" + name + "' has " + std::to_string(info.size) + " bytes, over the limit of " +
                                            std::to_string(maxBytes_));
    // A symlink may point anywhere: the resolved file must still lie below the asset's folder.
    if (!platform::isBelow(platform::canonicalPath(onDisk), platform::canonicalPath(baseDir_)))
        throw ImportFailure(objectPath, "'" + name + "' resolves outside the asset's folder");
    approved_[joinPath(baseDir_, tinygltfSpelling(uri))] = onDisk;
}

void FileGate::install(tinygltf::TinyGLTF& loader) {
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = &FileGate::fileExists;
    callbacks.ExpandFilePath = &FileGate::expandPath;
    callbacks.ReadWholeFile = &FileGate::readFile;
    callbacks.WriteWholeFile = &FileGate::writeFile;
    callbacks.user_data = this;
    loader.SetFsCallbacks(callbacks);
}

bool FileGate::fileExists(const std::string& path, void* gate) {
    return static_cast<FileGate*>(gate)->approved_.count(path) != 0;
}

std::string FileGate::expandPath(const std::string& path, void*) { return path; } // no ~ or $VAR expansion

bool FileGate::readFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* gate) {
    const FileGate& self = *static_cast<FileGate*>(gate);
    const auto found = self.approved_.find(path);
    if (found == self.approved_.end()) {
        *err = "not approved";
        return false;
    }
    // The file may have been swapped for a FIFO or grown since approval: readRegularFile checks the opened file.
    const platform::ReadResult read = platform::readRegularFile(found->second, self.maxBytes_, *out);
    if (read.status == platform::ReadStatus::Ok) return true;
    out->clear();
    *err = read.status == platform::ReadStatus::CannotOpen ? read.error : "changed or unreadable since it was checked";
    return false;
}

bool FileGate::writeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "writing is disabled";
    return false;
}

void ImageGate::install(tinygltf::TinyGLTF& loader) { loader.SetImageLoader(&ImageGate::load, this); }

bool ImageGate::reject(const std::string& path, const std::string& why, std::string* err) {
    if (failurePath_.empty()) {
        failurePath_ = path;
        failureWhy_ = why;
    }
    if (err) *err += path + ": " + why + "\n";
    return false;
}

bool ImageGate::load(tinygltf::Image* image, int index, std::string* err, std::string*, int, int,
                     const unsigned char* bytes, int size, void* gate) {
    ImageGate& self = *static_cast<ImageGate*>(gate);
    const std::string path = "images[" + std::to_string(index) + "]";
    if (image->bufferView >= 0) {
        // tinygltf hands over &buffer[byteOffset] and byteLength without checking them against the buffer.
        const auto& views = self.model_.bufferViews;
        if (size_t(image->bufferView) >= views.size())
            return self.reject(path + ".bufferView", "index " + std::to_string(image->bufferView) + " >= bufferView count " +
                                                         std::to_string(views.size()), err);
        const tinygltf::BufferView& view = views[size_t(image->bufferView)];
        const std::string viewName = "bufferViews[" + std::to_string(image->bufferView) + "]";
        if (view.buffer < 0 || size_t(view.buffer) >= self.model_.buffers.size())
            return self.reject(path + ".bufferView", viewName + ".buffer " + std::to_string(view.buffer) + " is out of range", err);
        const uint64_t bufferSize = self.model_.buffers[size_t(view.buffer)].data.size();
        if (view.byteOffset > bufferSize || view.byteLength > bufferSize - view.byteOffset)
            return self.reject(path + ".bufferView", viewName + " byteOffset " + std::to_string(view.byteOffset) + " + byteLength " +
                                                         std::to_string(view.byteLength) + " > buffers[" + std::to_string(view.buffer) +
                                                         "] size " + std::to_string(bufferSize), err);
        if (view.byteLength > uint64_t(INT_MAX)) return self.reject(path + ".bufferView", viewName + " is over 2 GiB", err);
    }
    if (bytes == nullptr || size <= 0) return self.reject(path, "no image data", err);
    int width = 0, height = 0, channels = 0;
    // WebP (EXT_texture_webp) goes through the same limits as PNG and JPEG; libwebp reads its header.
    const ImageFormat format = sniffImageFormat(bytes, size_t(size));
    if (format == ImageFormat::Other) return self.reject(path, "not a PNG, JPEG or WebP image", err);
    const bool webp = format == ImageFormat::Webp;
    std::string why;
    if (webp && !webpInfo(bytes, size_t(size), width, height, why)) return self.reject(path, why, err);
    if (!webp && !stbi_info_from_memory(bytes, size, &width, &height, &channels))
        return self.reject(path, std::string("not a decodable image (") + stbi_failure_reason() + ")", err);
    const uint32_t maxDim = self.limits_.maxTextureDimension;
    if (width <= 0 || height <= 0 || uint32_t(width) > maxDim || uint32_t(height) > maxDim)
        return self.reject(path, std::to_string(width) + "x" + std::to_string(height) + " exceeds the texture size limit " +
                                     std::to_string(maxDim), err);
    // The decoder's peak is the image at its native depth (16-bit PNGs decode at 2 bytes a channel) before RGBA8.
    const uint64_t bytesPerChannel = !webp && stbi_is_16_bit_from_memory(bytes, size) ? 2 : 1;
    const uint64_t decoded = uint64_t(width) * uint64_t(height) * 4 * bytesPerChannel;
    if (decoded > self.limits_.maxDecodedImageBytes)
        return self.reject(path, std::to_string(width) + "x" + std::to_string(height) + " decodes to " + std::to_string(decoded) +
                                     " bytes, over the limit of " + std::to_string(self.limits_.maxDecodedImageBytes), err);
    if (self.decodedTotal_ + decoded > self.limits_.maxTotalImageBytes)
        return self.reject(path, "decoded images exceed the total budget of " + std::to_string(self.limits_.maxTotalImageBytes) +
                                     " bytes", err);
    if (pngFirstIdatIsEmpty(bytes, size_t(size))) return self.reject(path, "PNG's first IDAT chunk is empty", err);
    self.decodedTotal_ += decoded;
    if (webp) {
        image->image.resize(size_t(decoded));
        if (!webpDecode(bytes, size_t(size), width, height, image->image, why)) {
            image->image.clear();
            return self.reject(path, why, err);
        }
        image->width = width;
        image->height = height;
        image->component = 4;
        image->bits = 8;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        return true;
    }
    int w = 0, h = 0, c = 0;
    unsigned char* pixels = stbi_load_from_memory(bytes, size, &w, &h, &c, 4);
    if (!pixels) return self.reject(path, std::string("decoding failed (") + stbi_failure_reason() + ")", err);
    if (w != width || h != height) {
        stbi_image_free(pixels);
        return self.reject(path, "decoded size differs from the header", err);
    }
    image->width = w;
    image->height = h;
    image->component = 4;
    image->bits = 8;
    image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
    image->image.assign(pixels, pixels + size_t(w) * size_t(h) * 4);
    stbi_image_free(pixels);
    return true;
}

static void putU32(std::vector<uint8_t>& out, uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(uint8_t(v >> (8 * i)));
}

// The GLB container around new JSON text and the original BIN chunk (copied: tinygltf copies it again anyway).
std::vector<uint8_t> rebuildGlb(std::string json, const GlbChunks& glb) {
    json.append((4 - json.size() % 4) % 4, ' '); // chunk lengths are multiples of 4; JSON pads with spaces
    std::vector<uint8_t> out;
    out.reserve(28 + json.size() + glb.binSize);
    const uint64_t total = 12 + 8 + json.size() + (glb.bin ? 8 + glb.binSize : 0);
    if (total > 0xFFFFFFFFull) throw ImportFailure("glb", "GLB with its rewritten JSON is over 4 GiB");
    out.insert(out.end(), {'g', 'l', 'T', 'F'});
    putU32(out, 2);
    putU32(out, uint32_t(total));
    putU32(out, uint32_t(json.size()));
    putU32(out, 0x4E4F534Au); // JSON
    out.insert(out.end(), json.begin(), json.end());
    if (glb.bin) {
        putU32(out, uint32_t(glb.binSize));
        putU32(out, 0x004E4942u); // BIN
        out.insert(out.end(), glb.bin, glb.bin + glb.binSize);
    }
    return out;
}

} // namespace breach::gltf
