// Material table and texture residency.
#include "breach/resources/material_table.h"

#include "breach/resources/material_features.h"
#include "breach/resources/texture2d.h"
#include "shared/constants.h"

#include <functional>
#include <map>
#include <tuple>

namespace breach {

uint32_t materialFlags(const Material& m, const MaterialMaps& maps) {
    uint32_t flags = 0;
    if (maps.baseColor) flags |= gpu::kMaterialTextured;
    if (maps.metalRough) flags |= gpu::kMaterialHasMetalRough;
    if (maps.normal) flags |= gpu::kMaterialHasNormalMap;
    if (maps.emissive) flags |= gpu::kMaterialHasEmissiveMap;
    if (maps.occlusion) flags |= gpu::kMaterialHasOcclusion;
    if (m.alphaMode == AlphaMode::Mask) flags |= gpu::kMaterialAlphaMask;
    if (m.alphaMode == AlphaMode::Blend) flags |= gpu::kMaterialAlphaBlend;
    if (m.doubleSided) flags |= gpu::kMaterialDoubleSided;
    if (m.ext.unlit) flags |= gpu::kMaterialUnlit; // the extensions it excludes are not read with it
    else if (m.ext.hasSpecular()) flags |= gpu::kMaterialSpecular;
    if (!m.ext.unlit && m.ext.hasClearcoat()) flags |= gpu::kMaterialClearcoat;
    const bool sampled[kTextureSlotCount] = {maps.baseColor, maps.metalRough, maps.normal, maps.emissive, maps.occlusion};
    for (size_t k = 0; k < kTextureSlotCount; ++k)
        if (sampled[k] && !m.uvTransforms[k].identity()) flags |= gpu::kMaterialUvTransform;
    return flags;
}

void writeUvTransforms(const Material& m, glm::vec4 (&rows)[2 * kTextureSlotCount]) {
    for (size_t k = 0; k < kTextureSlotCount; ++k) {
        const std::array<glm::vec3, 2> r = m.uvTransforms[k].rows();
        rows[2 * k] = glm::vec4(r[0], 0.0f);
        rows[2 * k + 1] = glm::vec4(r[1], 0.0f);
    }
}

uint32_t uvSetBits(const Material& m) {
    uint32_t bits = 0;
    for (size_t k = 0; k < kTextureSlotCount; ++k)
        if (m.slotTexture(TextureSlot(k)) >= 0 && m.texCoords[k] == 1) bits |= 1u << k;
    return bits;
}

MaterialTable::~MaterialTable() {
    for (GLuint64 h : handles_) glMakeTextureHandleNonResidentARB(h);
}

bool MaterialTable::create(const Scene& scene, TexturePath path, bool bindlessAvailable, std::string& why) {
    bindless_ = path == TexturePath::Bindless || (path == TexturePath::Auto && bindlessAvailable);
    if (bindless_ && !bindlessAvailable) {
        why = "GL_ARB_bindless_texture is not available on this driver";
        return false;
    }
    // Which textures are sampled at all: by a slot of a material of an object whose mesh has the slot's UV set.
    std::vector<bool> used(scene.textures.size(), false);
    for (const Object& o : scene.objects) {
        const Material& m = scene.materials[o.material];
        for (size_t k = 0; k < kTextureSlotCount; ++k) {
            const int t = m.slotTexture(TextureSlot(k));
            if (m.samples(TextureSlot(k), scene.meshes[o.mesh]) && size_t(t) < used.size()) used[size_t(t)] = true;
        }
        if (!scene.meshes[o.mesh].hasUvs()) continue;
        for (int t : extensionTextures(m))
            if (t >= 0 && size_t(t) < used.size()) used[size_t(t)] = true;
    }
    struct Slot {
        uint32_t array = gpu::kNoTexture, layer = 0;
        GLuint64 handle = 0;
    };
    std::vector<Slot> slots(scene.textures.size());
    // Chains a texture lacks (a scene built in code) are made on the CPU with the plan loadScene would have used.
    const std::vector<MipChainPlan> plans = planMipChains(scene);
    if (bindless_) {
        for (size_t i = 0; i < scene.textures.size(); ++i) {
            if (!used[i]) continue;
            gl::Texture t = uploadTexture2D(scene.textures[i], plans[i]);
            GLuint64 h = glGetTextureHandleARB(t.get());
            glMakeTextureHandleResidentARB(h);
            handles_.push_back(h);
            slots[i] = {0, 0, h};
            singles_.push_back(std::move(t));
            ++textureCount_;
        }
    } else {
        // Group by everything a texture array shares: size, encoding and sampler state.
        using Key = std::tuple<uint32_t, uint32_t, bool, uint32_t, uint32_t, uint32_t, uint32_t>;
        std::map<Key, std::vector<size_t>> groups;
        for (size_t i = 0; i < scene.textures.size(); ++i) {
            if (!used[i]) continue;
            const Texture& t = scene.textures[i];
            groups[Key{t.width, t.height, t.srgb, t.wrapS, t.wrapT, t.minFilter, t.magFilter}].push_back(i);
        }
        if (groups.size() > gpu::kMaxTextureArrays) {
            why = "the scene needs " + std::to_string(groups.size()) + " texture arrays (sizes x sampler states), " +
                  "more than the " + std::to_string(gpu::kMaxTextureArrays) +
                  " this path binds; use --textures bindless where the driver has it";
            return false;
        }
        for (auto& [key, members] : groups) {
            const Texture& first = scene.textures[members.front()];
            gl::Texture arr = gl::createTexture(GL_TEXTURE_2D_ARRAY);
            // The group shares size and min filter, so it shares the level count.
            const uint32_t levels = storageLevels(first);
            glTextureStorage3D(arr.get(), GLsizei(levels), first.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8,
                               GLsizei(first.width), GLsizei(first.height), GLsizei(members.size()));
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            std::vector<uint8_t> scratch;
            for (size_t layer = 0; layer < members.size(); ++layer) {
                const Texture& t = scene.textures[members[layer]];
                glTextureSubImage3D(arr.get(), 0, 0, 0, GLint(layer), GLsizei(t.width), GLsizei(t.height), 1,
                                    GL_RGBA, GL_UNSIGNED_BYTE, t.rgba8.data());
                const uint8_t* chain = uploadChain(t, plans[members[layer]], scratch);
                for (uint32_t l = 1; l < levels && chain; ++l)
                    glTextureSubImage3D(arr.get(), GLint(l), 0, 0, GLint(layer), GLsizei(mipLevelSize(t.width, l)),
                                        GLsizei(mipLevelSize(t.height, l)), 1, GL_RGBA, GL_UNSIGNED_BYTE,
                                        chain + mipLevelOffset(t.width, t.height, l));
                slots[members[layer]] = {uint32_t(arrays_.size()), uint32_t(layer), 0};
            }
            applySamplerState(arr.get(), first);
            arrays_.push_back(std::move(arr));
            textureCount_ += uint32_t(members.size());
        }
    }
    records_.clear();
    extRecords_.clear();
    auto slotOf = [&](int t) { return t >= 0 && size_t(t) < slots.size() ? slots[size_t(t)] : Slot{}; };
    auto resident = [&](const Slot& sl) { return bindless_ ? sl.handle != 0 : sl.array != gpu::kNoTexture; };
    auto pack = [&](const Slot& sl) {
        return bindless_ ? glm::uvec2(uint32_t(sl.handle & 0xFFFFFFFFu), uint32_t(sl.handle >> 32))
                         : glm::uvec2(sl.array, sl.layer);
    };
    for (const Material& m : scene.materials) {
        gpu::MaterialRecord r{};
        r.baseColor = m.baseColor;
        const Slot base = slotOf(m.baseColorTexture), mr = slotOf(m.metallicRoughnessTexture),
                   normal = slotOf(m.normalTexture), emissive = slotOf(m.emissiveTexture),
                   occlusion = slotOf(m.occlusionTexture);
        r.textures0 = glm::uvec4(pack(base), pack(mr));
        r.textures1 = glm::uvec4(pack(normal), pack(emissive));
        r.textures2 = glm::uvec4(pack(occlusion), 0u, 0u);
        r.params = glm::vec4(m.alphaCutoff, m.metallic, m.roughness, m.normalScale);
        r.emissive = glm::vec4(m.emissive * m.emissiveStrength, m.occlusionStrength);
        // Texture flags are cleared in the shader per mesh without a slot's UV set.
        const uint32_t flags = materialFlags(
            m, {resident(base), resident(mr), resident(normal), resident(emissive), resident(occlusion)});
        r.flags = glm::uvec4(flags, uvSetBits(m), 0, 0);
        writeUvTransforms(m, r.uvTransform);
        if (needsExtRecord(m)) {
            r.flags.z = uint32_t(extRecords_.size());
            extRecords_.push_back(extRecord(m, [&](int t) { return pack(slotOf(t)); },
                                            [&](int t) { return resident(slotOf(t)); }));
        }
        records_.push_back(r);
    }
    table_ = gl::createBuffer();
    glNamedBufferStorage(table_.get(), GLsizeiptr(std::max<size_t>(1, records_.size()) * sizeof(gpu::MaterialRecord)),
                         records_.empty() ? nullptr : records_.data(), 0);
    extTable_ = gl::createBuffer();
    glNamedBufferStorage(extTable_.get(), GLsizeiptr(std::max<size_t>(1, extRecords_.size()) * sizeof(gpu::MaterialExtRecord)),
                         extRecords_.empty() ? nullptr : extRecords_.data(), 0);
    materialDefines_ = materialShaderDefines(scene);
    return true;
}

std::array<int, 5> MaterialTable::extensionTextures(const Material& m) {
    if (!needsExtRecord(m)) return {-1, -1, -1, -1, -1};
    const MaterialExtensions& e = m.ext;
    return {e.specularTexture, e.specularColorTexture, e.clearcoatTexture, e.clearcoatRoughnessTexture,
            e.clearcoatNormalTexture};
}

gpu::MaterialExtRecord MaterialTable::extRecord(const Material& m, const std::function<glm::uvec2(int)>& pack,
                                                const std::function<bool(int)>& resident) {
    const MaterialExtensions& e = m.ext;
    gpu::MaterialExtRecord x{};
    x.specular = specularParams(e);
    x.clearcoat = clearcoatParams(e);
    x.textures0 = glm::uvec4(pack(e.specularTexture), pack(e.specularColorTexture));
    x.textures1 = glm::uvec4(pack(e.clearcoatTexture), pack(e.clearcoatRoughnessTexture));
    x.textures2 = glm::uvec4(pack(e.clearcoatNormalTexture), 0u, 0u);
    // The maps a draw with UVs samples, where resident; the shader clears them for a mesh without UVs.
    MaterialExtMaps maps = materialExtMaps(m, true);
    maps.specular = maps.specular && resident(e.specularTexture);
    maps.specularColor = maps.specularColor && resident(e.specularColorTexture);
    maps.clearcoat = maps.clearcoat && resident(e.clearcoatTexture);
    maps.clearcoatRoughness = maps.clearcoatRoughness && resident(e.clearcoatRoughnessTexture);
    maps.clearcoatNormal = maps.clearcoatNormal && resident(e.clearcoatNormalTexture);
    x.flags = glm::uvec4(materialExtFlags(maps), 0u, 0u, 0u);
    return x;
}

void MaterialTable::bind() const {
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kMaterialBinding, table_.get());
    // Only where a material has extensions: a frame without them makes the GL calls it always made.
    if (!extRecords_.empty()) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kMaterialExtBinding, extTable_.get());
    for (size_t i = 0; i < arrays_.size(); ++i) glBindTextureUnit(GLuint(gpu::kBaseColorUnit) + GLuint(i), arrays_[i].get());
}

std::vector<std::pair<std::string, std::string>> MaterialTable::shaderDefines() const {
    // Only the kinds of map and extension a drawn material has are compiled in (materialShaderDefines).
    std::vector<std::pair<std::string, std::string>> defines = {{"TEXTURE_ARRAY_COUNT", std::to_string(arrays_.size())},
                                                                {"TEXTURE_BINDLESS", bindless_ ? "1" : "0"}};
    defines.insert(defines.end(), materialDefines_.begin(), materialDefines_.end());
    return defines;
}

} // namespace breach
