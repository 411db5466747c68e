// Materials as one SSBO, textures as GL texture arrays grouped by size and sampler state (always available), or
// as ARB_bindless_texture handles where the driver has them. Both paths sample the same texels with the same
// explicit gradients, so they draw the same image.
#pragma once

#include "breach/gl/handles.h"
#include "breach/scene/scene.h"
#include "shared/gpu_records.h"

#include <array>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace breach {

// Which of a material's texture maps a draw samples (present, resident, and the mesh has the slot's UV set).
struct MaterialMaps {
    bool baseColor = false, metalRough = false, normal = false, emissive = false, occlusion = false;
};
// The shaders' material flags (shared/constants.h kMaterial*): the maps sampled, alpha mode, double-sidedness.
// One function for the GPU-driven renderers' material table and the direct renderer's per-draw uniform.
uint32_t materialFlags(const Material& m, const MaterialMaps& maps);
// The material's UV transforms as the shaders read them: slot k's two rows at 2k, 2k + 1 (MaterialRecord, and the
// direct renderer's u_uvTransform).
void writeUvTransforms(const Material& m, glm::vec4 (&rows)[2 * kTextureSlotCount]);
// Bit k: texture slot k has a texture and samples TEXCOORD_1 (MaterialRecord.flags.y, the direct u_uvSets).
uint32_t uvSetBits(const Material& m);

enum class TexturePath { Auto, Arrays, Bindless };

class MaterialTable {
public:
    // A texture is used only where a drawn mesh has the UV set its slot names, so textures no drawn mesh can
    // sample are not uploaded ("model only what a scene needs").
    bool create(const Scene& scene, TexturePath path, bool bindlessAvailable, std::string& why);
    void bind() const;
    ~MaterialTable();

    bool bindless() const { return bindless_; }
    uint32_t arrayCount() const { return uint32_t(arrays_.size()); }
    // Texture array i of the arrays path (records() say which array and layer a material's textures are in).
    GLuint arrayTexture(uint32_t i) const { return arrays_[i].get(); }
    uint32_t textureCount() const { return textureCount_; }
    // TEXTURE_ARRAY_COUNT, TEXTURE_BINDLESS for the fragment shader.
    std::vector<std::pair<std::string, std::string>> shaderDefines() const;
    const std::vector<gpu::MaterialRecord>& records() const { return records_; }
    // The materials with extensions (MaterialRecord.flags.z indexes it); empty when none has any.
    const std::vector<gpu::MaterialExtRecord>& extRecords() const { return extRecords_; }

private:
    static std::array<int, 5> extensionTextures(const Material& m);
    static gpu::MaterialExtRecord extRecord(const Material& m, const std::function<glm::uvec2(int)>& pack,
                                            const std::function<bool(int)>& resident);
    gl::Buffer table_;
    gl::Buffer extTable_;
    std::vector<gpu::MaterialExtRecord> extRecords_;
    std::vector<std::pair<std::string, std::string>> materialDefines_;
    std::vector<gl::Texture> arrays_;    // arrays path
    std::vector<gl::Texture> singles_;   // bindless path
    std::vector<GLuint64> handles_;
    std::vector<gpu::MaterialRecord> records_;
    bool bindless_ = false;
    uint32_t textureCount_ = 0;
};

} // namespace breach
