// GPU records (std430 SSBO elements) shared by C++ and GLSL. Every member is a 16-byte vector or a packed
// group of four scalars, so std430 and C++ agree without hidden padding; static_asserts below pin it.
#pragma once
#include "shared/shim.h"

BREACH_NAMESPACE_BEGIN

// One mesh in the pool: its index range, vertex base, object-space bounds, where and how its UVs are stored, and its
// LOD chain (levels 1.. in MeshLodRecord[]; level 0 is range.xy).
struct MeshRecord {
    uvec4 range;      // x firstIndex, y indexCount, z baseVertex (as uint; pools never exceed 2^31 vertices),
                      // w topology (kTopology*: what the indices list)
    vec4 sphere;      // xyz centre, w radius
    vec4 aabbMin;     // xyz, w unused
    vec4 aabbMax;     // xyz, w unused
    uvec4 uv;         // x UV format (kUvNone, kUvUnorm16, kUvFloat2), y first word of the mesh's UV stream, zw unused
    vec4 uvDecode;    // kUvUnorm16: xy offset, zw step; uv = offset + float(code) * step per axis (else zero)
    uvec4 lod;        // x first MeshLodRecord of levels 1.., y their count (0: level 0 only), zw unused
    // The mesh's other streams in the UV SSBO: x COLOR_0 format (kColor*), y its first word, z TEXCOORD_1 format
    // (kUv*), w its first word; uv1Decode as uvDecode, for TEXCOORD_1.
    uvec4 streams;
    vec4 uv1Decode;
};

// One coarser level of a mesh (kMeshLodBinding): a triangle list over the mesh's vertices, in the pool's index buffer,
// and its object-space error (how far its surface may be from level 0's; non-decreasing along the chain).
struct MeshLodRecord {
    uint firstIndex;
    uint indexCount;
    float error;
    uint pad;         // 0, read by no shader: fills the record to 16 bytes (four scalars, as every record here)
};

// One object's transform, the per-frame part of an object (ObjectInfo is the rest): the rows of its 3x4 affine
// matrix, the 3x3 linear part in xyz and the translation relative to the frame's anchor in w. The anchor is a point
// the CPU keeps near the camera (world translations stay double on the CPU and are made relative before upload; the
// anchor moves, and every record is rewritten, only when the camera strays kRebaseDistance from it). The shader
// subtracts the small float (eye - anchor), so positions 10^7 units from the origin keep their precision. A
// float hi/lo pair per object was tried first: compilers reassociate it (llvmpipe did, even under `precise`).
// 48 bytes: what a moving object costs per frame (it was 80 with the ids inside; scene/object_transforms.h writes it).
struct ObjectTransform {
    vec4 row0;        // xyz: first row of the 3x3 linear part, w: translation.x - anchor.x
    vec4 row1;
    vec4 row2;
};

// What an object is, apart from where: written at creation; only the flags change, when the transform's
// finiteness does (kObjectInfoBinding).
struct ObjectInfo {
    uint mesh;
    uint material;
    uint flags;       // kObject* flags
    uint uvFormat;    // the mesh's UV formats, for the attribute fetch, which reads no mesh record: bits 0-7
                      // TEXCOORD_0's (MeshRecord.uv.x), bits 8-15 TEXCOORD_1's (MeshRecord.streams.z)
};

// Textures as a uvec2 each: (array slot, layer) on the arrays path, the bindless handle (lo, hi) on the bindless one;
// the kMaterialHas* flags say which a material has (a flag is set only where the texture is resident).
struct MaterialRecord {
    vec4 baseColor;   // linear RGBA factor
    uvec4 textures0;  // xy: base colour, zw: metallic-roughness (B metallic, G roughness)
    uvec4 textures1;  // xy: normal map, zw: emissive
    vec4 params;      // x alpha cutoff, y metallic factor, z roughness factor, w normal scale
    vec4 emissive;    // rgb: emissive factor * strength (linear), w occlusion strength
    // x kMaterial* flags, y bit k: texture slot k samples TEXCOORD_1 (else TEXCOORD_0), z its MaterialExtRecord
    // (with kMaterialSpecular or kMaterialClearcoat), w unused
    uvec4 flags;
    // KHR_texture_transform per texture slot k (base colour, metallic-roughness, normal, emissive, occlusion): rows
    // 2k and 2k+1 of its 2x3 map, uv' = (dot(row.xy, uv) + row.z) per row; read only with kMaterialUvTransform.
    vec4 uvTransform[10];
    uvec4 textures2;  // xy: occlusion (R), zw unused
};

// The glTF material extensions of a material that has any (kMaterialExtBinding; materials without them have no
// record): read only under the MaterialRecord's kMaterialSpecular / kMaterialClearcoat flags.
struct MaterialExtRecord {
    vec4 specular;    // rgb: dielectricF0(ior) * specularColorFactor (clamped to 1 after the texture), w: specularFactor
    vec4 clearcoat;   // x clearcoatFactor, y clearcoatRoughnessFactor, z clearcoat normal scale, w unused
    uvec4 textures0;  // xy: specularTexture (A), zw: specularColorTexture (RGB, sRGB)
    uvec4 textures1;  // xy: clearcoatTexture (R), zw: clearcoatRoughnessTexture (G)
    uvec4 textures2;  // xy: clearcoatNormalTexture, zw unused
    uvec4 flags;      // x kMaterialExt* flags (the maps resident), yzw unused
};

// Exactly GL's DrawElementsIndirectCommand (20 bytes, tightly packed: the indirect stride is 20).
struct DrawCommand {
    uint count;
    uint instanceCount;
    uint firstIndex;
    uint baseVertex;  // GLint in the GL struct; never negative here
    uint baseInstance; // the object index: the vertex shader reads it as gl_BaseInstanceARB
};

// One pipeline bucket of the cull layout (resources/gpu_scene.h): its slots are a whole number of workgroups, so
// no workgroup straddles two buckets. The scan and write passes read this table (kBucketBinding).
struct BucketRecord {
    uint firstGroup;  // first workgroup of the bucket = firstSlot / kCullGroupSize
    uint groupCount;  // workgroups (padded slots / kCullGroupSize)
    uint capacity;    // real objects: the most commands the bucket can hold (the draw's maxdrawcount)
    uint firstSlot;   // first cull slot, also the bucket's first command
};

// Counters the cull pass accumulates; read back a frame or two late.
struct CullStats {
    uint visible;
    uint triangles;   // of visible objects; exact below 2^32 (the 10^6-object benchmark stays below it)
    uint overflow;    // commands that did not fit their bucket (never by construction; reported, not dropped silently)
    uint occluded;    // frustum-visible objects the occlusion cull found hidden and did not draw (0 without it)
};

// One point or spot light (kLightBinding). Positions are relative to the frame's anchor, as object translations
// are. Attenuation as KHR_lights_punctual: intensity / d^2 windowed to zero at the range; a light without a range
// gets one where its intensity has fallen below the cutoff (resources/light_table.h), so every light is a sphere the
// tile culling can test and nothing outside it changes a pixel.
struct LightRecord {
    vec4 positionRange;  // xyz: position - anchor; w: range (> 0)
    vec4 colorSpotScale; // rgb: colour * intensity (candela); w: spot cone scale 1 / (cos inner - cos outer), 0 = point
    vec4 directionSpotOffset; // xyz: unit direction the spot points; w: -cos(outer) * scale, 1 = point
    uvec4 params;        // x: kLightPoint / kLightSpot, y: Scene::lights index (its shadow: ShadowBlock), zw unused
};

// One shadow view's lookup (render/shadow_pass.h), kShadowBinding. The shader maps a surface point p (relative to the
// frame's anchor) to the atlas as the depth pass drew it: atlasMatrix * (p - eyeFromAnchor.xyz, 1), divided by w,
// gives atlas texture coordinates and the reversed-Z depth (shadowAtlasMatrix in render/shadow_cameras.h).
struct ShadowRecord {
    mat4 atlasMatrix;
    vec4 eyeFromAnchor; // xyz: the shadow view's eye - anchor; w: world size of one texel, at distance 1 along the
                        // view axis (perspective: times the distance) or everywhere (orthographic)
    vec4 sphere;        // cascades: xyz the slice sphere's centre - anchor, w the radius it serves; else 0
    vec4 rect;          // the tile in atlas texture coordinates: x0, y0, x1, y1
    uvec4 params;       // x: kShadowPerspective / kShadowOrthographic, yzw unused
};

// What the light culling of one view used and what did not fit (read back late, like CullStats).
struct LightGridStats {
    uint indexCount;     // light indices written (all tiles)
    uint droppedLights;  // (tile, light) pairs that touched but were not listed: the index budget or the tile limit
    uint tilesOverLimit; // tiles that touched more than kMaxLightsPerTile lights
    uint maxTileLights;  // the most lights one tile touched (before any limit)
};

// A changed object on its way from the upload ring into the object buffer (object_scatter.comp).
struct ObjectUpdate {
    uvec4 target;     // x object index, y its flags (ObjectInfo.flags), zw unused
    ObjectTransform transform;
};

BREACH_NAMESPACE_END

#ifndef BREACH_GLSL
static_assert(sizeof(breach::gpu::MeshRecord) == 144, "MeshRecord std430 size");
static_assert(sizeof(breach::gpu::MeshLodRecord) == 16, "MeshLodRecord std430 size");
static_assert(sizeof(breach::gpu::ObjectTransform) == 48, "ObjectTransform std430 size");
static_assert(sizeof(breach::gpu::ObjectInfo) == 16, "ObjectInfo std430 size");
static_assert(sizeof(breach::gpu::MaterialRecord) == 272, "MaterialRecord std430 size");
static_assert(sizeof(breach::gpu::MaterialExtRecord) == 96, "MaterialExtRecord std430 size");
static_assert(sizeof(breach::gpu::ShadowRecord) == 128, "ShadowRecord std430 size");
static_assert(sizeof(breach::gpu::DrawCommand) == 20, "DrawCommand must match GL's 20-byte layout");
static_assert(sizeof(breach::gpu::BucketRecord) == 16, "BucketRecord std430 size");
static_assert(sizeof(breach::gpu::CullStats) == 16, "CullStats std430 size");
static_assert(sizeof(breach::gpu::ObjectUpdate) == 64, "ObjectUpdate std430 size");
static_assert(sizeof(breach::gpu::LightRecord) == 64, "LightRecord std430 size");
static_assert(sizeof(breach::gpu::LightGridStats) == 16, "LightGridStats std430 size");
#endif
