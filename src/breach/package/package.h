// The .breach runtime package (docs/package.md): a whole breach::Scene in one versioned binary file, so that loading
// is validation, a few large reads and memcpy, never per-vertex parsing. GL-free: breach-condition writes packages on
// machines without GL; loadScene (assets/scene_source.h) reads them for the renderers.
//
// Layout (little-endian): a 24-byte header ("BREACHPK", version, section count, file size), a section table of 32-byte
// entries (fourcc, flags, offset, size, CRC-32, reserved), then the sections, 16-byte aligned, in increasing offset.
// The "JSON" section describes meshes, materials, textures, lights and cameras; the array sections hold the bytes
// (POS3, NRM3, UV_2, IDX2, IDX4, TEXL with whole mip chains), the object table (OBJS, NAME): binary because a
// scene of 10^5 objects is mostly objects, which as JSON text took a second to parse; and optionally each mesh's
// vertices in the GPU mesh pool's layout (VTXW, UVSW: Mesh::poolVertices), which the renderer uploads unconverted. Later format slices add
// section kinds, not a new format.
//
// Untrusted input never reaches an assert: every failure is one line, "<file>: <section or json path>: <why>", and
// the Scene is left empty.
#pragma once

#include "breach/scene/scene.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace breach {

namespace package {
constexpr char kMagic[8] = {'B', 'R', 'E', 'A', 'C', 'H', 'P', 'K'};
constexpr uint32_t kVersion = 2;
constexpr size_t kHeaderBytes = 24;
constexpr size_t kSectionEntryBytes = 32;
constexpr uint64_t kAlignment = 16;
constexpr uint32_t kFlagRequired = 1; // an unknown section kind with this flag makes the package unreadable

// Section kinds: the four ASCII bytes as they appear in the file, read as a little-endian u32.
constexpr uint32_t fourcc(const char (&s)[5]) {
    return uint32_t(uint8_t(s[0])) | uint32_t(uint8_t(s[1])) << 8 | uint32_t(uint8_t(s[2])) << 16 |
           uint32_t(uint8_t(s[3])) << 24;
}
constexpr uint32_t kJson = fourcc("JSON");
constexpr uint32_t kPositions = fourcc("POS3"); // float32 x, y, z per vertex
constexpr uint32_t kNormals = fourcc("NRM3");   // float32 x, y, z per vertex
constexpr uint32_t kUvs = fourcc("UV_2");       // float32 u, v per vertex
constexpr uint32_t kUvs1 = fourcc("UV12");      // float32 u, v per vertex: TEXCOORD_1
constexpr uint32_t kColors = fourcc("COL4");    // float32 r, g, b, a per vertex: COLOR_0
constexpr uint32_t kIndices16 = fourcc("IDX2"); // u16 per index (meshes of at most 65536 vertices)
constexpr uint32_t kIndices = fourcc("IDX4");   // u32 per index, relative to the mesh's first vertex
constexpr uint32_t kTexels = fourcc("TEXL");    // texel bytes (rgba8, rows top to bottom, level 0 then its mips)
constexpr uint32_t kObjects = fourcc("OBJS");   // ObjectRecord per object
constexpr uint32_t kNames = fourcc("NAME");     // the objects' names, UTF-8, concatenated in object order
constexpr uint32_t kPoolVertices = fourcc("VTXW"); // mesh-pool vertex words (u32), per mesh in its "pool" format
constexpr uint32_t kPoolUvs = fourcc("UVSW");      // mesh-pool UV stream words (u32), per mesh in its "pool" UV format

// One object in OBJS (little-endian, 144 bytes): indices, the byte length of its name in NAME, then the world matrix
// as 16 doubles, column-major (as glTF).
struct ObjectRecord {
    uint32_t mesh, material, nameBytes, reserved; // reserved: 0
    double world[16];
};
static_assert(sizeof(ObjectRecord) == 144, "OBJS records are 144 bytes");
constexpr uint64_t kMaxIndex16Vertices = 65536; // a mesh of at most this many vertices stores u16 indices

// "JSON" -> "JSON"; bytes outside printable ASCII as \xNN.
std::string fourccName(uint32_t kind);

// CRC-32 (IEEE 802.3, reflected, polynomial 0xEDB88320, initial and final xor 0xFFFFFFFF: zlib's crc32).
uint32_t crc32(const uint8_t* data, size_t size, uint32_t crc = 0);

struct Section {
    uint32_t kind = 0, flags = 0;
    uint64_t offset = 0, size = 0;
    uint32_t crc = 0;
};
} // namespace package

struct PackageLimits {
    uint64_t maxFileBytes = 4ull << 30;           // the whole package
    uint32_t maxSections = 64;
    uint64_t maxJsonBytes = 256ull << 20;
    uint32_t maxJsonDepth = 64;                   // nesting of the JSON section
    uint64_t maxJsonValues = 1ull << 26;          // values of any kind in the JSON section (bounds the DOM's memory)
    uint64_t maxMeshes = 1ull << 20, maxMaterials = 1ull << 20, maxTextures = 1ull << 16;
    uint64_t maxObjects = 1ull << 24, maxLights = 1ull << 16, maxCameras = 1ull << 16;
    uint64_t maxVerticesPerMesh = 0xFFFFFFFFull;  // u32 indices
    uint64_t maxIndicesPerMesh = 0xFFFFFFFFull;
    uint64_t maxLodsPerMesh = 16;                 // levels after level 0 (breach-condition --simplify-lods 0..16)
    uint32_t maxTextureDimension = 16384;         // as ImportLimits
    uint64_t maxTextureBytes = 256ull << 20;      // per texture
    uint64_t maxTotalTextureBytes = 1024ull << 20; // over all textures (shared texel ranges count once per texture)
};

// Scene -> package bytes. Deterministic: the same Scene gives the same bytes on every machine. false + why (one line,
// "package: <path>: <why>") when the Scene breaks its own invariants (scene/scene.h) so that no reader would accept it.
// Scene::source is stored as the JSON's "source" (where the scene came from); it is not read back into the Scene.
bool encodePackage(const Scene& scene, std::vector<uint8_t>& out, std::string& why);

// encodePackage, then the bytes written atomically to path (a temporary file beside it, renamed into place): a reader
// sees the old file or the new one, never a part. why: "<path>: <why>".
bool writePackage(const Scene& scene, const std::string& path, std::string& why);

// Reads path (a regular file; a FIFO or device is refused without blocking) and validates everything before it fills
// out: header, section table, every range and checksum, the JSON, every cross reference. out is cleared first and left
// empty on failure; on success out.source is path. why: "<path>: <section or json path>: <why>".
bool loadPackage(const std::string& path, Scene& out, std::string& why, const PackageLimits& limits = {});

// Same, from bytes in memory (for fuzzing and tests); displayName starts the messages.
bool loadPackageFromMemory(const uint8_t* data, size_t size, const std::string& displayName, Scene& out,
                           std::string& why, const PackageLimits& limits = {});

// Same, from a mapped (or read) file: loadPackage with the time spent in each step.
struct PackageLoadTimes {
    double mapMs = 0, checkMs = 0 /*header, table, checksums*/, jsonMs = 0, copyMs = 0 /*into the Scene*/;
};
bool loadPackage(const std::string& path, Scene& out, std::string& why, PackageLoadTimes& times,
                 const PackageLimits& limits = {});

// The section table alone (header and table checked, every checksum verified), without reading the JSON or the
// arrays: for a tool that has loaded the package already and wants its layout. false + why as loadPackage.
bool readSectionTable(const uint8_t* data, size_t size, const std::string& displayName,
                      std::vector<package::Section>& out, std::string& why, const PackageLimits& limits = {});

// What --dump shows, for a package that loadPackageFromMemory accepts: the section table and the JSON section with
// the object table written out as its "objects" array (name, mesh, material, world), compact. false + why as
// loadPackage.
struct PackageContents {
    uint32_t version = 0;
    uint64_t fileSize = 0;
    std::vector<package::Section> sections; // in file order
    std::string json;                       // the JSON section, with "objects"
};
bool inspectPackage(const uint8_t* data, size_t size, const std::string& displayName, PackageContents& out,
                    std::string& why, const PackageLimits& limits = {});

} // namespace breach
