// Constants shared by GLSL and C++: binding points, uniform locations, flags, workgroup sizes, debug-view ids.
// Every number both sides use is defined here once; GLSL layout qualifiers name these constants (no literals).
#pragma once
#include "shared/shim.h"

BREACH_NAMESPACE_BEGIN

// Uniform / storage block bindings. They belong to the library: a pass rebinds what it uses and does not restore
// a caller's buffers at these points (render/pass_target.h lists the GL state passes do restore).
BREACH_CONST uint kFrameBinding = 0u;        // UBO FrameData: per frame (lighting), written once by the scene update
BREACH_CONST uint kViewBinding = 14u;        // UBO ViewData: per view (matrices, planes, anchor offset, debug view)
BREACH_CONST uint kBucketBinding = 15u;      // SSBO BucketRecord[]: the cull layout's pipeline buckets
BREACH_CONST uint kVertexBinding = 1u;       // SSBO uint[]: the mesh pool's packed vertices
BREACH_CONST uint kObjectBinding = 2u;       // SSBO ObjectTransform[]: per frame, the changed ones
BREACH_CONST uint kObjectInfoBinding = 27u;  // SSBO ObjectInfo[]: mesh, material, flags per object
BREACH_CONST uint kMeshBinding = 3u;         // SSBO MeshRecord[]
BREACH_CONST uint kMaterialBinding = 4u;     // SSBO MaterialRecord[]
BREACH_CONST uint kMaterialExtBinding = 33u; // SSBO MaterialExtRecord[]: the materials with extensions (MaterialRecord.flags.z)
BREACH_CONST uint kCullListBinding = 5u;     // SSBO uint[]: object index per cull slot (kNoObject = padding)
BREACH_CONST uint kSlotPrefixBinding = 6u;   // SSBO uint[]: rank of a visible slot within its workgroup
BREACH_CONST uint kGroupCountBinding = 7u;   // SSBO uint[]: visible slots per workgroup
BREACH_CONST uint kGroupOffsetBinding = 8u;  // SSBO uint[]: exclusive prefix of group counts within a bucket
BREACH_CONST uint kCommandBinding = 9u;      // SSBO DrawCommand[]
BREACH_CONST uint kDrawCountBinding = 10u;   // SSBO uint[]: draws per bucket (the indirect-parameters count)
BREACH_CONST uint kStatsBinding = 11u;       // SSBO CullStats
BREACH_CONST uint kUpdateBinding = 12u;      // SSBO ObjectUpdate[]: this frame's slice of the upload ring
BREACH_CONST uint kInstanceListBinding = 13u; // SSBO uint[]: object per instance ("instanced" comparison variant)
BREACH_CONST uint kDebugLineBinding = 18u;   // SSBO vec4[]: camera-relative line end points (render/debug_lines.h)
BREACH_CONST uint kTestOutputBinding = 16u;  // SSBO: output of test-only shaders (glsl/tests/)
BREACH_CONST uint kUvBinding = 17u;          // SSBO uint[]: the mesh pool's per-mesh UV streams (MeshRecord.uv)
// Forward+ (render/light_grid.h): the scene's point/spot lights and each view's per-tile light lists.
BREACH_CONST uint kLightBinding = 19u;       // SSBO LightRecord[]: point and spot lights, written by the scene update
BREACH_CONST uint kLightTileBinding = 20u;   // SSBO uvec2[]: per screen tile (offset into the index list, count)
BREACH_CONST uint kLightIndexBinding = 21u;  // SSBO uint[]: the tiles' light indices, ascending within a tile
BREACH_CONST uint kLightStatsBinding = 22u;  // SSBO LightGridStats: index-list use and what did not fit
BREACH_CONST uint kMeshLodBinding = 24u;     // SSBO MeshLodRecord[]: the meshes' LOD levels 1.. (MeshRecord.lod)
BREACH_CONST uint kHistoryBinding = 25u;     // SSBO uint[]: per object, 1 = visible in the view's last frame (occlusion)
BREACH_CONST uint kHistoryOutBinding = 26u;  // SSBO uint[]: the same, written by this frame's late occlusion phase
BREACH_CONST uint kShadowBinding = 23u;      // SSBO ShadowBlock: a view's shadow lookups (header, records, per light)
// light_cull.comp (render/light_grid.h): its uniform locations, and the texture unit the view's depth is read
// from (a library unit like the bindings above: the pass binds it and does not restore a caller's texture there).
BREACH_CONST int kLocLightCount = 0;         // uint: lights in LightRecord[] to test
BREACH_CONST int kLocLightNearToFar = 1;     // uint: 1 = a tile's near bound is the camera near plane (blending)
BREACH_CONST int kLocLightBudget = 2;        // uint: entries the index list holds (the global budget)
BREACH_CONST int kLocLightDepthOrigin = 3;   // ivec2: the view's lower-left pixel in the depth texture
BREACH_CONST int kLocLightViewFromClip = 4;  // mat4 (locations 4-7): inverse projection, clip -> view space
BREACH_CONST int kLocLightViewFromWorld = 8; // mat4 (locations 8-11): rotation, camera-relative world -> view space
BREACH_CONST int kLightDepthUnit = 24;       // texture unit of the view's depth, above every material unit
BREACH_CONST int kHizDepthUnit = 26;         // depth_pyramid.comp: the depth texture level 0 is made from
BREACH_CONST int kHizBelowImage = 0;         // depth_pyramid.comp: image unit of the level below (r32f, read)
BREACH_CONST int kHizLevelImage = 1;         // depth_pyramid.comp: image unit of the level written (r32f)
BREACH_CONST int kHizPyramidUnit = 27;       // hiz.glsl users: the pyramid (r32f, every level)

// Uniform locations (explicit, so C++ sets them without glGetUniformLocation).
// cull.comp / cull_scan.comp / cull_write.comp
BREACH_CONST int kLocSlotCount = 0;          // uint: cull slots (all buckets, padded)
BREACH_CONST int kLocCullEnabled = 1;        // uint: 0 keeps every object (culling off), still compacts
BREACH_CONST int kLocDirectWrite = 2;        // uint: 1 on the MDI rung (each slot writes its own command)
BREACH_CONST int kLocBucketCount = 3;        // uint: entries of BucketRecord[] in use
// SlotRank entries: the visible slot's rank in its workgroup in the low bits, its LOD level from kRankLodShift up.
BREACH_CONST uint kRankLodShift = 27u;
BREACH_CONST uint kRankMask = (1u << 27u) - 1u;
BREACH_CONST int kLocLodErrorPx = 4;         // float: the largest projected LOD error in pixels (0: level 0 always)
BREACH_CONST int kLocCullPhase = 5;          // uint (occlusion variant): kCullPhaseEarly or kCullPhaseLate
BREACH_CONST int kLocBlendFirstSlot = 6;     // uint (occlusion variant): first slot of the blended bucket (or slot count)
BREACH_CONST int kLocHizLevels = 7;          // int (occlusion variant, late): the pyramid's levels, 0 = no pyramid
BREACH_CONST uint kCullPhaseEarly = 1u;
BREACH_CONST uint kCullPhaseLate = 2u;
// depth_pyramid.comp
BREACH_CONST int kLocHizMode = 0;            // uint: 0 level 0 from the depth texture, 1 a level from the one below
BREACH_CONST int kLocHizSourceSize = 1;      // ivec2: the view's size in the depth texture (mode 0)
BREACH_CONST int kLocHizSourceOrigin = 2;    // ivec2: the view's lower-left pixel in the depth texture (mode 0)
// debug_lines.vert / .frag
BREACH_CONST int kLocLineViewProj = 0;       // mat4: the view's viewProj (camera-relative world -> clip)
BREACH_CONST int kLocLineColor = 1;          // vec4: linear colour
// glsl/tests/*.comp
BREACH_CONST int kLocTestCount = 0;          // uint: items the test shader processes
BREACH_CONST int kLocTestMesh = 1;           // uint: mesh id (fetch_vertices.comp decodes one mesh per dispatch)
BREACH_CONST int kLocTestLevels = 2;         // int: pyramid levels (hiz_query.comp)
BREACH_CONST int kLocTestMatrix = 3;         // mat4 (locations 3-6): a view's viewProj (project_box.comp)
BREACH_CONST int kLocTestSize = 7;           // vec2: the viewport's size in pixels (project_box.comp)
BREACH_CONST uint kTestInputBinding = 28u;   // SSBO: input of test-only shaders (glsl/tests/)
// The expand renderer (render/index_expansion.h): the thesis's one index stream per frame.
BREACH_CONST uint kExpandOffsetBinding = 29u; // SSBO uint[]: per cull slot, its command's first index in the bucket's region
BREACH_CONST uint kExpandDrawBinding = 30u;   // SSBO DrawCommand[]: one per bucket, over its expanded indices
BREACH_CONST uint kPoolIndexBinding = 31u;    // SSBO uint[]: the mesh pool's index buffer, read by the expansion
BREACH_CONST uint kExpandIndexBinding = 32u;  // SSBO uint[]: the expanded indices, (slot << localBits) | vertex
// expand_scan.comp / expand_write.comp / indirect.vert (EXPANDED_INDICES)
BREACH_CONST int kLocExpandLocalBits = 2;    // uint: low bits of an expanded index that hold the mesh-local vertex
BREACH_CONST int kLocExpandRowGroups = 4;    // uint (expand_write.comp): workgroups per row of the 2D dispatch
BREACH_CONST int kLocExpandRegions = 8;      // uvec2[kMaxBuckets] (locations 8-15): each bucket's (first index, capacity)
// object_scatter.comp
BREACH_CONST int kLocUpdateCount = 0;        // uint: ObjectUpdate records in this frame's slice
// indirect.vert, "instanced" comparison variant
BREACH_CONST int kLocListOffset = 1;         // uint: first entry of the draw's instance list
// direct.vert / direct.frag: per-object uniforms of the conventional renderer
BREACH_CONST int kLocModel = 0;              // mat4: object -> camera-relative world
BREACH_CONST int kLocNormalMatrix = 1;       // mat3: inverse transpose of the world 3x3
BREACH_CONST int kLocBaseColor = 4;          // vec4
BREACH_CONST int kLocAlphaCutoff = 5;        // float
BREACH_CONST int kLocMaterialFlags = 6;      // uint: kMaterial* flags
BREACH_CONST int kLocObjectId = 7;           // uint: scene object index (debug view objectid)
BREACH_CONST int kLocMetalRough = 8;         // vec4: metallic, roughness, normal scale, unused
BREACH_CONST int kLocEmissive = 9;           // vec3: emissive factor * strength (linear)
BREACH_CONST int kLocUvTransform = 16;       // vec4[10] (locations 16-25): MaterialRecord.uvTransform (direct renderer)
BREACH_CONST int kLocUvSets = 11;            // uint: MaterialRecord.flags.y, the slots that sample TEXCOORD_1
BREACH_CONST int kLocOcclusionStrength = 12; // float: the occlusion texture's strength
// (Above 32: Mesa gives the samplers, which have no location, the first free ones and collided with 24.)
BREACH_CONST int kLocSpecular = 40;          // vec4: MaterialExtRecord.specular (direct renderer, kMaterialSpecular draws)
BREACH_CONST int kLocClearcoat = 41;         // vec4: MaterialExtRecord.clearcoat (kMaterialClearcoat draws)
BREACH_CONST int kLocMaterialExtFlags = 42;  // uint: kMaterialExt* flags
// direct.frag and indirect.frag with Forward+: the view's viewport origin in the framebuffer (tiles count from it)
BREACH_CONST int kLocViewportOrigin = 10;    // ivec2
// Vertex attributes and fragment outputs.
BREACH_CONST int kAttribPosition = 0;        // direct renderer, and the GPU-driven one's attribute fetch: vec3
BREACH_CONST int kAttribNormal = 1;          // idem: vec3
BREACH_CONST int kAttribUv = 2;              // idem: vec2
// GPU-driven renderer, attribute fetch (--vertex-fetch attributes): the object's record as instanced attributes,
// fetched at the command's baseInstance (the object index).
BREACH_CONST int kAttribObjectRow0 = 3;      // vec4: ObjectTransform.row0 (row1, row2 at the next two locations)
BREACH_CONST int kAttribObjectInfo = 6;      // uvec4: ObjectInfo (mesh, material, flags, the mesh's UV format)
BREACH_CONST int kAttribObject = 7;          // GPU-driven renderer, baseinstance rung: uint object id per instance
BREACH_CONST int kAttribUv1 = 8;             // direct renderer and attribute fetch: vec2 TEXCOORD_1
BREACH_CONST int kAttribColor = 9;           // direct renderer and attribute fetch: vec4 COLOR_0
BREACH_CONST int kFragColor = 0;             // colour output of every draw shader
// Texture units: the direct renderer's base colour texture, or the first of the GPU-driven renderer's arrays.
BREACH_CONST int kBaseColorUnit = 0;
// The direct renderer's other material textures (the GPU-driven renderer keeps every texture in its arrays).
BREACH_CONST int kMetalRoughUnit = 1;
BREACH_CONST int kNormalMapUnit = 2;
BREACH_CONST int kEmissiveUnit = 3;
BREACH_CONST int kOcclusionUnit = 4;
// The direct renderer's material-extension textures (MaterialExtRecord's on the GPU-driven one).
BREACH_CONST int kSpecularUnit = 5;
BREACH_CONST int kSpecularColorUnit = 6;
BREACH_CONST int kClearcoatUnit = 7;
BREACH_CONST int kClearcoatRoughnessUnit = 8;
BREACH_CONST int kClearcoatNormalUnit = 9;
BREACH_CONST int kShadowAtlasUnit = 25;      // the shadow atlas (depth compare sampler), above every material unit

// Compute workgroup sizes. Each pipeline bucket's cull slots are padded to a multiple of kCullGroupSize so a
// workgroup never straddles two buckets (the deterministic prefix-sum compaction relies on it).
BREACH_CONST uint kCullGroupSize = 256u;
// Forward+ tiles: kLightTileSize x kLightTileSize pixels, one workgroup of that many invocations each.
BREACH_CONST uint kLightTileSize = 16u;
// The most lights one tile's list holds; past it the tile's extra lights are dropped and counted
// (LightGridStats.droppedLights), never silently.
BREACH_CONST uint kMaxLightsPerTile = 256u;
BREACH_CONST uint kScatterGroupSize = 64u;
BREACH_CONST uint kMaxBuckets = 8u;
BREACH_CONST uint kMaxTextureArrays = 16u;
// Shadow views (depth passes into the atlas) per main view and frame: ShadowSettings::maxViews is at most this.
BREACH_CONST uint kMaxShadowViews = 64u;
BREACH_CONST uint kShadowPerspective = 0u;   // ShadowRecord.params.x
BREACH_CONST uint kShadowOrthographic = 1u;

BREACH_CONST uint kNoObject = 0xFFFFFFFFu;
BREACH_CONST uint kNoTexture = 0xFFFFFFFFu;

// UV stream formats (MeshRecord.uv.x), chosen per mesh (src/breach/vertex/vertex_format.h).
BREACH_CONST uint kUvNone = 0u;              // the mesh has no UVs: no words stored, drawn untextured
BREACH_CONST uint kUvUnorm16 = 1u;           // one word per vertex: u, v as unorm16 codes over the mesh's UV rectangle
BREACH_CONST uint kUvFloat2 = 2u;            // two words per vertex: u, v as float bits
// COLOR_0 stream formats (MeshRecord.streams.x), chosen per mesh (src/breach/vertex/color_stream.h).
BREACH_CONST uint kColorNone = 0u;           // no COLOR_0: no words, the colour is 1
BREACH_CONST uint kColorUnorm8 = 1u;         // one word per vertex: RGBA unorm8 (unpackUnorm4x8)
BREACH_CONST uint kColorUnorm16 = 2u;        // two words per vertex: RG, BA unorm16 (unpackUnorm2x16)
BREACH_CONST uint kColorFloat4 = 3u;         // four words per vertex: RGBA float bits

// Mesh topologies (MeshRecord.range.w; scene.h Topology): triangles are counted as triangles, lines and points not.
BREACH_CONST uint kTopologyTriangles = 0u;
BREACH_CONST uint kTopologyLines = 1u;
BREACH_CONST uint kTopologyPoints = 2u;

// Object flags (ObjectInfo.flags).
BREACH_CONST uint kObjectSkip = 1u;          // non-finite transform: never drawn (warned at upload)
BREACH_CONST uint kObjectUnlit = 2u;         // its mesh is points or lines without normals: shaded unlit

// Material flags (MaterialData.flags, and the direct renderer's u_materialFlags).
BREACH_CONST uint kMaterialTextured = 1u;    // base colour texture bound and the mesh has UVs
BREACH_CONST uint kMaterialAlphaMask = 2u;
BREACH_CONST uint kMaterialAlphaBlend = 4u;
BREACH_CONST uint kMaterialDoubleSided = 8u;
BREACH_CONST uint kMaterialHasMetalRough = 16u; // metallic-roughness texture resident and the mesh has UVs
BREACH_CONST uint kMaterialHasNormalMap = 32u;
BREACH_CONST uint kMaterialHasEmissiveMap = 64u;
BREACH_CONST uint kMaterialUvTransform = 128u;  // a sampled slot has a KHR_texture_transform (MaterialRecord.uvTransform)
BREACH_CONST uint kMaterialHasOcclusion = 256u; // occlusion texture resident (R scales the ambient by its strength)
// glTF material extensions (scene/material_extensions.h); each compiles its shader code in only where a drawn
// material has it (MATERIAL_UNLIT, MATERIAL_SPECULAR, MATERIAL_CLEARCOAT). Unlit is also set per draw for
// kObjectUnlit objects (points and lines without normals), whatever the material.
BREACH_CONST uint kMaterialUnlit = 512u;        // KHR_materials_unlit: base colour only (shading.glsl breachUnlit)
BREACH_CONST uint kMaterialSpecular = 1024u;    // KHR_materials_ior / _specular: MaterialExtRecord.specular
BREACH_CONST uint kMaterialClearcoat = 2048u;   // KHR_materials_clearcoat: MaterialExtRecord.clearcoat
// The extensions' texture maps (MaterialExtRecord.flags.x, the direct renderer's u_materialExtFlags): resident and
// the mesh has UVs.
BREACH_CONST uint kMaterialExtSpecularMap = 1u;        // specularTexture (A)
BREACH_CONST uint kMaterialExtSpecularColorMap = 2u;   // specularColorTexture (RGB, sRGB)
BREACH_CONST uint kMaterialExtClearcoatMap = 4u;       // clearcoatTexture (R)
BREACH_CONST uint kMaterialExtClearcoatRoughnessMap = 8u; // clearcoatRoughnessTexture (G)
BREACH_CONST uint kMaterialExtClearcoatNormalMap = 16u;   // clearcoatNormalTexture

// Debug views (ViewData.params.x); render/renderer.h DebugView takes its values from these.
BREACH_CONST uint kDebugNone = 0u;
BREACH_CONST uint kDebugNormals = 1u;
BREACH_CONST uint kDebugBaseColor = 2u;
BREACH_CONST uint kDebugDepth = 3u;
BREACH_CONST uint kDebugObjectId = 4u;
BREACH_CONST uint kDebugUv = 5u;
BREACH_CONST uint kDebugLightTiles = 6u;     // heat map of the lights in each Forward+ tile
BREACH_CONST uint kDebugShadowAtlas = 7u;    // the view shows the shadow atlas (depth as grey), not the scene

// Light types (LightRecord.params.x).
BREACH_CONST uint kLightPoint = 0u;
BREACH_CONST uint kLightSpot = 1u;
BREACH_CONST uint kNoShadow = 0xFFFFFFFFu;   // ShadowBlock entry of a light without a shadow map this frame

BREACH_NAMESPACE_END
