// What every renderer offers: upload a scene once, then draw frames of a World from a View into the bound target.
#pragma once

#include "breach/render/view.h"
#include "breach/scene/world.h"

#include <cstdint>
#include <string>
#include <vector>

namespace breach {

enum class CullMode { None, Frustum, Occlusion };
enum class DrawPath { Auto, Mdic, Mdi, BaseInstance };

// Debug views share the one shading path (glsl/shading.glsl): a scene is inspected with the shader that draws it.
enum class DebugView : int { None = 0, Normals = 1, BaseColor = 2, Depth = 3, ObjectId = 4, Uv = 5 };
bool parseDebugView(const std::string& name, DebugView& out);

enum class VertexFormatChoice { Packed, Float32 };
enum class TextureChoice { Auto, Arrays, Bindless };

struct RenderOptions {
    CullMode cull = CullMode::Frustum;
    DrawPath path = DrawPath::Auto;
    DebugView debug = DebugView::None;
    VertexFormatChoice vertexFormat = VertexFormatChoice::Packed; // GPU-driven renderer's mesh pool layout
    TextureChoice textures = TextureChoice::Auto;
};

// Counters of one frame, as the frame report carries them.
struct FrameCounters {
    uint64_t glCalls = 0;     // GL entry points called while rendering the frame (loader-counted)
    uint64_t drawCalls = 0;   // glDraw* / glMultiDraw* calls issued
    uint64_t objects = 0;     // objects in the scene
    uint64_t visible = 0;     // objects that passed culling
    uint64_t triangles = 0;   // triangles submitted (of visible objects)
};

// CPU milliseconds per stage (frame report names).
struct StageTimes {
    double package = 0, upload = 0, cull = 0, submit = 0, cpuTotal = 0;
};

class GpuTimer;

class Renderer {
public:
    virtual ~Renderer() = default;
    // Optional: GPU pass scopes ("upload", "cull", "draw") go to this timer; nullptr (default) times nothing.
    void setGpuTimer(GpuTimer* timer) { gpuTimer_ = timer; }
    virtual const char* name() const = 0;
    // Uploads everything the scene needs (meshes, materials, textures); false + why on failure.
    virtual bool init(const World& world, const RenderOptions& options, std::string& why) = 0;
    // Draws one frame into the bound framebuffer (cleared by the renderer).
    virtual void render(const World& world, const View& view, FrameCounters& counters, StageTimes& times) = 0;

    // Counters the GPU produces (visible, triangles), for frames rendered earlier: frame index (0-based count of
    // render() calls) -> counters with only those fields meaningful. wait = block until all are in.
    struct LateCounters {
        uint64_t frame;
        uint64_t visible, triangles, overflow;
    };
    virtual std::vector<LateCounters> collectLateCounters(bool wait) {
        (void)wait;
        return {};
    }
    // The draw path in use after init (resolved from Auto), for reports.
    virtual std::string pathName() const { return "direct"; }

protected:
    GpuTimer* gpuTimer_ = nullptr;
};

} // namespace breach
