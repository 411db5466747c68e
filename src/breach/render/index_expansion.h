// The thesis's draw method, as the benchmark's `expand` renderer: after the GPU cull, compute passes expand every
// visible object's indices into one index stream per pipeline bucket (each index (slot << localBits) | mesh-local
// vertex, so the vertex shader finds the object from the index alone), drawn with one glDrawElementsIndirect per
// bucket. The GPU writes 4 bytes per drawn index every frame; multi-draw-indirect writes 20 bytes per drawn object.
#pragma once

#include "breach/gl/handles.h"
#include "breach/render/gpu_cull.h"
#include "breach/resources/gpu_scene.h"
#include "shared/constants.h"

#include <array>
#include <string>

namespace breach {

// One view's expanded indices and per-bucket draws, sized for a scene.
class ExpandedIndices {
public:
    GLuint indexBuffer() const { return indices_.get(); }
    GLuint drawBuffer() const { return draws_.get(); }

private:
    friend class IndexExpander;
    gl::Buffer indices_, offsets_, draws_;
    uint32_t slotCount_ = 0;
};

class IndexExpander {
public:
    // Builds the passes and plans the layout for scene: each bucket's region holds every index its objects can
    // draw (their level 0), within what one storage buffer binding may hold (GL_MAX_SHADER_STORAGE_BLOCK_SIZE);
    // warning (one) when the regions had to be cut to it: a frame's indices past a region are then not drawn.
    // false + why when the scene's cull slots and largest mesh do not fit 32-bit indices together.
    bool create(const GpuScene& scene, std::string& why);
    // Expands cull's compacted commands into out (scene bucket table, draw counts and commands as the cull left
    // them), for the scene create() planned. Binds what it reads; leaves the program binding as it found it.
    void dispatch(const GpuScene& scene, const CullOutputs& cull, ExpandedIndices& out) const;
    uint32_t localBits() const { return localBits_; }
    uint64_t capacity() const { return capacity_; } // indices, all regions

private:
    gl::Program scan_, write_;
    uint32_t localBits_ = 0, rowGroups_ = 1; // rowGroups_: workgroups per row of the write pass's 2D dispatch
    uint64_t capacity_ = 0;
    std::array<glm::uvec2, gpu::kMaxBuckets> regions_{}; // per bucket (first index, capacity)
};

} // namespace breach
