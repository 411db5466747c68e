// The thesis's "default renderer": what a conventional GL application does. A VAO per mesh, per-object
// uniforms, textures bound per draw, one glDrawElements per visible object; its cull pass is the CPU
// double-precision reference (render/cull_reference.h), writing each view's visible lists.
// It is the reference image and the baseline of every speed-up, so it is correct and not slow on purpose:
// state changes are skipped when they repeat, and normal matrices are recomputed only for objects that moved.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/overlay_pass.h"
#include "breach/render/pass.h"
#include "breach/render/renderer.h"
#include "breach/render/shadow_rig.h"
#include "breach/resources/light_table.h"
#include "breach/resources/uniform_buffer.h"
#include "shared/frame.h"

#include <array>
#include <optional>
#include <vector>

namespace breach {

class DirectRenderer final : public Renderer {
public:
    const char* name() const override { return "direct"; }
    bool init(const World& world, const RenderOptions& options, std::string& why) override;
    void updateScene(const World& world, const FrameContext& frame, FrameStats& stats) override;
    void cull(const World& world, ViewGpu& view, FrameStats& stats) override;
    void draw(const World& world, ViewGpu& view, const PassTarget& target, BucketMask buckets,
              FrameStats& stats) override;
    const platform::TaskPool* framePool() const override { return framePool_.get(); }

private:
    struct PerView; // visible lists of a view
    struct GpuMesh {
        gl::VertexArray vao;
        gl::Buffer vertices, indices;
        GLsizei indexCount = 0;
        GLsizei triangles = 0; // 0 for lines and points
        GLenum mode = GL_TRIANGLES;
        bool unlit = false;    // points or lines without normals
    };
    // What a run of draws has bound already (a repeated binding is skipped).
    struct BoundTextures {
        // per TextureSlot, then the extensions' maps (specular, colour, coat, roughness, normal)
        GLuint textures[kTextureSlotCount + 5] = {};
        GLuint vao = 0;
    };
    // ones: a vec4 of 1 that a mesh without COLOR_0 reads at stride 0 (0: no mesh of the scene has colours).
    static GpuMesh uploadMesh(const Mesh& m, GLuint ones);
    // A view's passes this frame (render/pass.h): shadows (a light casts), draw (the solid buckets), blend (visible
    // blended objects), overlay (the shadow-atlas view, debug lines).
    std::vector<Pass> viewPasses(const PerView& pv, const ViewGpu& view, BucketMask mask) const;
    // The colour target's state, opened by the first colour pass and shared with the next.
    struct ColorRun {
        std::optional<gl::StateScope> state;
        BoundTextures bound;
    };
    gl::StateScope& openColor(ColorRun& run, PerView& pv, ViewGpu& view, const PassTarget& target);
    void closeColor(ColorRun& run);
    // Draw (the solid buckets of mask) or Blended: one draw per visible object, into target.
    void colorPass(Pass pass, ColorRun& run, PerView& pv, ViewGpu& view, const World& world,
                   const PassTarget& target, BucketMask mask, FrameStats& stats);
    void overlayPass(PerView& pv, ViewGpu& view, const PassTarget& target, FrameStats& stats);
    // One object's uniforms, textures and draw; 0 for a mesh without indices.
    uint64_t drawObject(gl::StateScope& state, const World& world, const View& v, Bucket bucket, uint32_t i,
                        BoundTextures& bound) const;
    // Shadows: plan for the view, then per shadow view a CPU cull and one depth draw per caster into its tile.
    void shadowPasses(PerView& pv, ViewGpu& view, const World& world, FrameStats& stats);
    void shadowCasters(const World& world, const View& v, std::vector<uint32_t>& visible) const;
    void drawCaster(gl::StateScope& state, const World& world, const View& v, uint32_t i, BoundTextures& bound) const;
    void bindTexture(BoundTextures& bound, int slot, int unit, int texture) const;
    // The material's KHR_texture_transform rows into u_uvTransform (only for a draw whose flags say it has one).
    static void setUvTransforms(const Material& m);
    // The material's extension factors and maps (only for a draw whose flags say it has specular or clearcoat).
    void setExtensions(const Material& m, uint32_t flags, bool hasUvs, BoundTextures& bound) const;
    static void bindVao(gl::StateScope& state, BoundTextures& bound, const GpuMesh& gm);
    RenderOptions options_;
    gl::Program program_;
    gl::Program depthProgram_; // shadow depth passes
    std::unique_ptr<platform::TaskPool> framePool_; // the casters' bounds' (platform::uploadThreads at init)
    ShadowRig shadows_;                              // declared after the pool its caster bounds borrow
    OverlayPass overlay_;
    UniformBuffer<gpu::FrameData> frameUniforms_;
    LightTable lights_; // relative to the frame's anchor
    std::vector<GpuMesh> meshes_;
    gl::Buffer ones_; // COLOR_0 of meshes without it, where some mesh has it
    bool uv1_ = false; // some mesh has TEXCOORD_1: the programs read u_uvSets
    std::vector<gl::Texture> textures_;
    std::array<std::vector<uint32_t>, kBucketCount> buckets_;
    std::vector<glm::mat3> normalMatrices_;
    bool warnedUndrawable_ = false;
};

} // namespace breach
