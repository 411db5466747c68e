// Plain-data scene: what every importer produces and every renderer consumes. No GL here.
// World placement is kept in double so that scenes far from the origin can be made camera-relative before upload.
#pragma once

#include "breach/scene/bytes.h"
#include "breach/scene/material_extensions.h"
#include "breach/scene/uv_transform.h"
#include "breach/scene/vertex_encoding.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace breach {

struct Aabb {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool valid() const { return min.x <= max.x && min.y <= max.y && min.z <= max.z; }
    glm::vec3 center() const { return (min + max) * 0.5f; }
    glm::vec3 extent() const { return max - min; }
};

struct Sphere {
    glm::vec3 center{0.0f};
    float radius = 0.0f;
};

// One coarser level of a mesh (breach-condition --simplify-lods, package/condition_geometry.h buildLods): a triangle
// list over the mesh's own vertices, and how far it may stray from level 0.
struct MeshLod {
    std::vector<uint32_t> indices; // triangle list, every index < the mesh's positions.size()
    // Object-space distance: meshopt_simplify's relative error x meshopt_simplifyScale (the mesh's extent), measured
    // against level 0. Finite, >= 0. A selector projects it to pixels to pick a level (issue #12).
    float error = 0.0f;
};

// What a mesh's indices list: triangles (3 each), line segments (2 each) or points (1 each). glTF's strips, fans
// and loops become lists at import. Lines and points are drawn 1 pixel wide (glTF's only width), never cast
// shadows, never take part in depth pre-passes or LOD, and are shaded unlit when they have no normals (glTF 2.0:
// "points and lines without normals ... rendered without lighting").
enum class Topology : uint8_t { Triangles = 0, Lines = 1, Points = 2 };
const char* topologyName(Topology t); // "triangles", "lines", "points"
// Indices per primitive of a topology: 3, 2, 1.
inline uint32_t indicesPerPrimitive(Topology t) { return t == Topology::Triangles ? 3u : t == Topology::Lines ? 2u : 1u; }

// One index list with one material (a glTF primitive). Attributes the source lacks stay empty:
// the renderer stores and shades only what a mesh has.
struct Mesh {
    std::string name;                 // "meshes[i].primitives[j]" style or a generator name
    std::vector<glm::vec3> positions; // object space
    std::vector<glm::vec3> normals;   // empty or positions.size(); unit length
    std::vector<glm::vec2> uvs;       // empty or positions.size(); TEXCOORD_0
    std::vector<glm::vec2> uvs1;      // empty or positions.size(); TEXCOORD_1 (kept only where a material samples it)
    std::vector<glm::vec4> colors;    // empty or positions.size(); COLOR_0, linear RGBA (VEC3 sources: alpha 1)
    std::vector<uint32_t> indices;    // a list of `topology`'s primitives, every index < positions.size()
    Topology topology = Topology::Triangles;
    Aabb bounds;                      // object space, of positions
    Sphere sphere;                    // object space, encloses every position
    int material = -1;                // default material of the primitive (index into Scene::materials), -1 = none
    // Coarser levels after `indices` (level 0), each over the same vertices: at most 16 (PackageLimits), index counts
    // strictly decreasing (level 0's included) and > 0, errors non-decreasing. Empty = no chain. The indirect
    // renderer's GPU cull picks a level per object (RenderOptions::lodErrorPx); whatever reorders or drops vertices
    // must drop or remap these.
    std::vector<MeshLod> lods;
    // The vertices already in a mesh-pool format (a package's, scene/vertex_encoding.h); empty = none, the pool
    // encodes the floats. Whatever changes positions, normals or UVs (or the textures that choose the UV format)
    // must reset it.
    std::optional<PoolVertices> poolVertices;

    uint32_t triangleCount() const { return topology == Topology::Triangles ? uint32_t(indices.size() / 3) : 0u; }
    uint32_t primitiveCount() const { return uint32_t(indices.size() / indicesPerPrimitive(topology)); }
    bool isTriangles() const { return topology == Topology::Triangles; }
    // Shaded without lights: points and lines that have no normals.
    bool unlit() const { return !isTriangles() && normals.empty(); }
    bool hasNormals() const { return !normals.empty(); }
    bool hasUvs() const { return !uvs.empty(); }
    bool hasUvs1() const { return !uvs1.empty(); }
    bool hasColors() const { return !colors.empty(); }
    // Whether the mesh has texture coordinate set 0 (TEXCOORD_0) or 1 (TEXCOORD_1).
    bool hasUvSet(int set) const { return set == 1 ? hasUvs1() : set == 0 && hasUvs(); }
};

enum class AlphaMode : uint8_t { Opaque, Mask, Blend };

// RGBA8 image, rows top to bottom as decoded from the file. Colour textures are sRGB-encoded.
struct Texture {
    std::string name;
    uint32_t width = 0, height = 0;
    Bytes rgba8;                      // width * height * 4: level 0 (borrowed from the file mapping in a package's Scene)
    // Levels 1.. of the mip chain, concatenated, each max(1, w >> l) x max(1, h >> l) x 4 bytes (offsets:
    // mipLevelOffset in scene/texture_mips.h); empty = no chain (the upload makes one where the sampler needs it).
    Bytes mips;
    bool srgb = true;
    // Sampler state (GL enums as glTF uses them).
    uint32_t wrapS = 10497, wrapT = 10497;            // GL_REPEAT
    uint32_t minFilter = 9987, magFilter = 9729;      // LINEAR_MIPMAP_LINEAR, LINEAR
};

// glTF 2.0 metallic-roughness material; defaults are the spec's (a material that says nothing is fully metallic
// and fully rough). Texture fields index Scene::textures, -1 = none; each slot samples the set texCoords names.
struct Material {
    std::string name;
    glm::vec4 baseColor{1.0f};        // linear RGBA factor
    int baseColorTexture = -1;        // sRGB texture (Texture::srgb true), multiplies baseColor
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    bool doubleSided = false;
    glm::vec3 emissive{0.0f};         // linear emissiveFactor (0..1 each); emitted = emissive * emissiveStrength * texture
    float emissiveStrength = 1.0f;    // KHR_materials_emissive_strength, >= 0
    int emissiveTexture = -1;         // sRGB texture, multiplies emissive
    float metallic = 1.0f;            // metallicFactor, 0..1
    float roughness = 1.0f;           // roughnessFactor (perceptual), 0..1
    int metallicRoughnessTexture = -1; // linear texture (srgb false): B = metallic, G = roughness, multiplying the factors
    int normalTexture = -1;           // linear tangent-space normal map (srgb false), RGB = XYZ * 0.5 + 0.5
    float normalScale = 1.0f;         // normalTexture.scale: scales the map's X and Y
    int occlusionTexture = -1;        // linear texture (srgb false): R = ambient occlusion
    float occlusionStrength = 1.0f;   // occlusionTexture.strength, 0..1: ambient *= 1 + strength * (R - 1)
    // Per texture slot (TextureSlot order), KHR_texture_transform's map of its texture coordinates; identity without.
    std::array<UvTransform, kTextureSlotCount> uvTransforms{};
    // Per texture slot, the texture coordinate set it samples (textureInfo.texCoord or the transform's): 0 or 1.
    std::array<uint8_t, kTextureSlotCount> texCoords{};
    // KHR_materials_unlit, _ior, _specular, _clearcoat (their defaults: none of them).
    MaterialExtensions ext;
    // A slot that samples a texture through a transform other than the identity.
    bool hasUvTransform() const;
    // The texture of a slot (-1 = none).
    int slotTexture(TextureSlot slot) const;
    // Whether a slot samples its texture on this mesh: it has one and the mesh has the slot's coordinate set.
    bool samples(TextureSlot slot, const Mesh& mesh) const {
        return slotTexture(slot) >= 0 && mesh.hasUvSet(texCoords[size_t(slot)]);
    }
    // Whether some slot with a texture samples coordinate set 1.
    bool usesUvSet1() const;
};

// One mesh instance placed in the world.
struct Object {
    std::string name;                 // "nodes[i]" path or generator name
    uint32_t mesh = 0;                // index into Scene::meshes
    uint32_t material = 0;            // index into Scene::materials (always valid: importers add a default material)
    glm::dmat4 world{1.0};            // object -> world, affine, finite
};

enum class LightType : uint8_t { Directional, Point, Spot };

struct Light {
    std::string name;
    LightType type = LightType::Directional;
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 0.0f;               // 0 = infinite
    glm::dvec3 position{0.0};         // world
    glm::vec3 direction{0.0f, 0.0f, -1.0f}; // world, unit, where the light points
    float innerCone = 0.0f, outerCone = 0.7853982f; // radians, spot lights
    // Whether the light gets a shadow map. Every importer sets it: glTF and synthetic directional lights true, point
    // and spot lights false; a lights file says per light (docs/lights.md). false here: a light made in code that
    // forgets it costs no shadow pass.
    bool castShadows = false;
};

struct Camera {
    std::string name;
    glm::dvec3 position{0.0};         // world eye
    glm::dvec3 forward{0.0, 0.0, -1.0}; // unit
    glm::dvec3 up{0.0, 1.0, 0.0};     // unit, orthogonal to forward
    float yfov = 0.7853982f;          // radians
    float aspect = 0.0f;              // 0 = from the viewport
    float znear = 0.1f;
    float zfar = 0.0f;                // 0 = infinite
};

struct Scene {
    std::string source;               // file path or synthetic spec
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Object> objects;
    std::vector<Light> lights;
    std::vector<Camera> cameras;

    uint64_t triangleCount() const;   // over all objects
    // World-space bounds of every object (transformed mesh AABBs), in double.
    void worldBounds(glm::dvec3& min, glm::dvec3& max) const;
};

// Recomputes Mesh::bounds and Mesh::sphere from positions (sphere: Ritter-style, then grown to enclose all).
void computeBounds(Mesh& mesh);
// Generates smooth per-vertex normals (area-weighted); degenerate triangles contribute nothing, isolated vertices get +Z.
void generateNormals(Mesh& mesh);
// Flat normals, as glTF asks for triangles without normals: every triangle gets its own three vertices (positions,
// UVs and colours copied) with its face normal (+Z for a degenerate one). Drops LOD levels and pool words (they index the old
// vertices). Triangle meshes only.
void generateFlatNormals(Mesh& mesh);

} // namespace breach
