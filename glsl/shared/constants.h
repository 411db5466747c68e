// Constants shared by GLSL and C++: binding points, flags, workgroup sizes.
#pragma once
#include "shared/shim.h"

BREACH_NAMESPACE_BEGIN

// Uniform / storage block bindings.
BREACH_CONST uint kFrameBinding = 0u;        // UBO FrameData
BREACH_CONST uint kVertexBinding = 1u;       // SSBO uint[]: the mesh pool's packed vertices
BREACH_CONST uint kObjectBinding = 2u;       // SSBO ObjectRecord[]
BREACH_CONST uint kMeshBinding = 3u;         // SSBO MeshRecord[]
BREACH_CONST uint kMaterialBinding = 4u;     // SSBO MaterialRecord[]
BREACH_CONST uint kCullListBinding = 5u;     // SSBO uint[]: object index per cull slot (kNoObject = padding)
BREACH_CONST uint kSlotPrefixBinding = 6u;   // SSBO uint[]: rank of a visible slot within its workgroup
BREACH_CONST uint kGroupCountBinding = 7u;   // SSBO uint[]: visible slots per workgroup
BREACH_CONST uint kGroupOffsetBinding = 8u;  // SSBO uint[]: exclusive prefix of group counts within a bucket
BREACH_CONST uint kCommandBinding = 9u;      // SSBO DrawCommand[] (as uint[], 5 words each)
BREACH_CONST uint kDrawCountBinding = 10u;   // SSBO uint[]: draws per bucket (the indirect-parameters count)
BREACH_CONST uint kStatsBinding = 11u;       // SSBO CullStats
BREACH_CONST uint kUpdateBinding = 12u;      // SSBO ObjectUpdate[]: this frame's slice of the upload ring
BREACH_CONST uint kInstanceListBinding = 13u; // SSBO uint[]: object per instance ("instanced" comparison variant)

// Compute workgroup sizes. Each pipeline bucket's cull slots are padded to a multiple of kCullGroupSize so a
// workgroup never straddles two buckets (the deterministic prefix-sum compaction relies on it).
BREACH_CONST uint kCullGroupSize = 256u;
BREACH_CONST uint kScatterGroupSize = 64u;
BREACH_CONST uint kMaxBuckets = 8u;
BREACH_CONST uint kMaxTextureArrays = 16u;

BREACH_CONST uint kNoObject = 0xFFFFFFFFu;
BREACH_CONST uint kNoTexture = 0xFFFFFFFFu;

// Object flags (ObjectRecord.ids.z).
BREACH_CONST uint kObjectSkip = 1u;          // non-finite transform: never drawn (warned at upload)

// Material flags (MaterialData.flags, and the direct renderer's u_materialFlags).
BREACH_CONST uint kMaterialTextured = 1u;    // base colour texture bound and the mesh has UVs
BREACH_CONST uint kMaterialAlphaMask = 2u;
BREACH_CONST uint kMaterialAlphaBlend = 4u;
BREACH_CONST uint kMaterialDoubleSided = 8u;

// Debug views (FrameData.params.x), as render/renderer.h DebugView.
BREACH_CONST uint kDebugNone = 0u;
BREACH_CONST uint kDebugNormals = 1u;
BREACH_CONST uint kDebugBaseColor = 2u;
BREACH_CONST uint kDebugDepth = 3u;
BREACH_CONST uint kDebugObjectId = 4u;
BREACH_CONST uint kDebugUv = 5u;

BREACH_NAMESPACE_END
