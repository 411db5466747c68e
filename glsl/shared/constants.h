// Constants shared by GLSL and C++: binding points, flags, workgroup sizes.
#pragma once
#include "shared/shim.h"

BREACH_NAMESPACE_BEGIN

// Uniform / storage block bindings.
BREACH_CONST uint kFrameBinding = 0u;        // UBO FrameData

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
