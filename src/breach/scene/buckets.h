// Which pipeline state an object is drawn with: both renderers bucket objects alike, so they draw alike.
#pragma once

#include "breach/scene/scene.h"

#include <array>
#include <cstdint>
#include <vector>

namespace breach {

// Opaque before alpha-tested before lines and points before blended; blended last, back to front, without depth
// writes. Lines and points (whatever their material's alpha mode: a MASK material still discards, a BLEND one is
// drawn unblended) have a bucket each because they are drawn with another primitive mode.
enum class Bucket : uint8_t { Opaque = 0, OpaqueDoubleSided, Mask, MaskDoubleSided, Lines, Points, Blend, Count };
constexpr size_t kBucketCount = size_t(Bucket::Count);
// The triangle buckets that write depth: what a depth pre-pass and a shadow map hold (blended objects do not;
// lines and points neither: a 1-pixel line casts no useful shadow and hides nothing worth a pre-pass).
constexpr Bucket kSolidBuckets[] = {Bucket::Opaque, Bucket::OpaqueDoubleSided, Bucket::Mask, Bucket::MaskDoubleSided};
// What the colour pass draws before the blended bucket: the solid buckets, then lines and points.
constexpr Bucket kOpaqueBuckets[] = {Bucket::Opaque, Bucket::OpaqueDoubleSided, Bucket::Mask, Bucket::MaskDoubleSided,
                                     Bucket::Lines, Bucket::Points};

// The bucket of a mesh drawn with a material.
Bucket bucketOf(const Mesh& mesh, const Material& m);
// The bucket of a triangle mesh drawn with m.
Bucket triangleBucketOf(const Material& m);
inline bool isDoubleSided(Bucket b) { return b == Bucket::OpaqueDoubleSided || b == Bucket::MaskDoubleSided; }
inline Topology bucketTopology(Bucket b) {
    return b == Bucket::Lines ? Topology::Lines : b == Bucket::Points ? Topology::Points : Topology::Triangles;
}

// Objects per bucket in object-index order.
std::array<std::vector<uint32_t>, kBucketCount> bucketObjects(const Scene& scene);

// A set of buckets, for passes that draw only some (a shadow or depth pass draws no blended objects).
class BucketMask {
public:
    constexpr BucketMask() = default;
    static constexpr BucketMask all() { return BucketMask((1u << kBucketCount) - 1u); }
    static constexpr BucketMask of(Bucket b) { return BucketMask(1u << unsigned(b)); }
    constexpr BucketMask operator|(BucketMask o) const { return BucketMask(bits_ | o.bits_); }
    constexpr bool has(Bucket b) const { return (bits_ >> unsigned(b)) & 1u; }

private:
    constexpr explicit BucketMask(uint32_t bits) : bits_(bits) {}
    uint32_t bits_ = 0;
};

} // namespace breach
