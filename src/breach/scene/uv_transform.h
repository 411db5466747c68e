// KHR_texture_transform: the affine map a texture slot applies to its texture coordinates before sampling,
// uv' = T(offset) * R(rotation) * S(scale) * uv in the extension's convention (rotation in radians, turning UV
// space counter-clockwise, i.e. the image clockwise). Applied after the vertex format's UV decoding, so a packed
// mesh's UV rectangle is unaffected.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstdint>

namespace breach {

// A material's texture slots, in the order of its UV transforms (and of MaterialRecord::uvTransform).
enum class TextureSlot : uint8_t { BaseColor, MetalRough, Normal, Emissive, Occlusion };
constexpr size_t kTextureSlotCount = 5;

struct UvTransform {
    glm::vec2 offset{0.0f};
    glm::vec2 scale{1.0f};
    float rotation = 0.0f;

    bool identity() const { return offset == glm::vec2(0.0f) && scale == glm::vec2(1.0f) && rotation == 0.0f; }
    bool operator==(const UvTransform& o) const {
        return offset == o.offset && scale == o.scale && rotation == o.rotation;
    }
    // The map's two rows: uv'.x = dot(r[0].xy, uv) + r[0].z, uv'.y = dot(r[1].xy, uv) + r[1].z (computed in double,
    // rounded once).
    std::array<glm::vec3, 2> rows() const;
};

} // namespace breach
