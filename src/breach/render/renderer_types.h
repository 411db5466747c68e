// Options and enums shared by renderers, views and the command line.
#pragma once

#include "shared/constants.h"

#include <cstdint>
#include <string>

namespace breach {

enum class CullMode { None, Frustum, Occlusion };
enum class DrawPath { Auto, Mdic, Mdi, BaseInstance };

// Debug views share the one shading path (glsl/shading.glsl): a scene is inspected with the shader that draws it.
// A view's setting (render/view_gpu.h); the values are the shaders' (shared/constants.h).
enum class DebugView : uint32_t {
    None = gpu::kDebugNone,
    Normals = gpu::kDebugNormals,
    BaseColor = gpu::kDebugBaseColor,
    Depth = gpu::kDebugDepth,
    ObjectId = gpu::kDebugObjectId,
    Uv = gpu::kDebugUv,
    LightTiles = gpu::kDebugLightTiles, // Forward+ lights per tile (indirect); lights reaching each pixel (direct)
    ShadowAtlas = gpu::kDebugShadowAtlas // the view's shadow atlas as grey levels (black where nothing was drawn)
};
bool parseDebugView(const std::string& name, DebugView& out);

enum class VertexFormatChoice { Packed, Float32 };
enum class TextureChoice { Auto, Arrays, Bindless };
// How the GPU-driven renderers' vertex shader reads the mesh pool and the object records: pulled from storage
// buffers by gl_VertexID and the object index, or fetched as vertex attributes of one VAO (the pool's vertices, a
// per-vertex UV array, the object records as instanced attributes at baseInstance). Same values, same image.
enum class VertexFetch { Auto, Pull, Attributes };

// What a renderer is created with (per scene); per-view settings live in ViewGpu.
struct RenderOptions {
    CullMode cull = CullMode::Frustum;
    DrawPath path = DrawPath::Auto;
    // GPU-driven renderer's mesh pool layout. float32 by default: on the H100 both formats draw at the same speed
    // even at 78 M triangles (bench/RESULTS.md), and float32 is exact where packed shows atlas seams (the milk
    // truck); packed saves a third of the vertex memory for scenes whose meshes need it.
    VertexFormatChoice vertexFormat = VertexFormatChoice::Float32;
    TextureChoice textures = TextureChoice::Auto;
    // Shadow maps for the lights that cast them (Light::castShadows); false: no shadow pass whatever the scene says.
    bool shadows = true;
    uint32_t shadowAtlasSize = 0; // texels (a power of two); 0: 4096, or 2048 on a software rasteriser
    // GPU-culled paths: each visible object draws the coarsest level of its mesh's LOD chain (Mesh::lods) whose
    // object-space error, projected at the object's nearest point, is at most this many pixels of the view (shadow
    // views: of their map). 0 = level 0 always. Meshes without a chain draw level 0 whatever this says; the direct,
    // mdi-cpu and instanced renderers draw level 0.
    float lodErrorPx = 1.0f;
    // Threads that write the object transforms when (nearly) every object moved; 0: automatic (one on a machine
    // of 2 cores or fewer, else up to cores - 1, one per 4 096 objects: platform::uploadThreads). The renderer's
    // frame pool has this many threads; the casters' bounds are split over it too.
    unsigned uploadThreads = 0;
    // How long the frame pool's workers may spin for the next frame's loops instead of sleeping until the frame
    // wakes them (platform::TaskPool's linger: after each loop while loops come that often, or from half of it
    // before a regular frame's loop is due). 0 (default): they sleep, and each loop wakes them. On the H100 hosts
    // 2 ms made the 64 000-object dynamic frame 11-21% faster in six of seven runs (14% slower in one) for about
    // 1 ms of spinning per worker and frame, 10 ms 16-68% faster in all seven for 5-8x the process's CPU time
    // (bench/RESULTS.md): the application's cores, so its choice.
    int64_t workerLingerUs = 0;
    // Auto: attributes on a software rasteriser (llvmpipe draws them in 21-28% less time), pulling elsewhere (the
    // H100 draws pulled vertices 5-10% faster; bench/RESULTS.md). Attributes need the float32 pool and an object index
    // per command (not the instanced comparison variant, whose instances come from a list).
    VertexFetch vertexFetch = VertexFetch::Auto;
};

// The frame pool's linger in nanoseconds (RenderOptions::workerLingerUs; none where it is not positive).
int64_t lingerNs(const RenderOptions& options);

} // namespace breach
