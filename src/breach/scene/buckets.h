// Which pipeline state an object is drawn with: both renderers bucket objects alike, so they draw alike.
#pragma once

#include "breach/scene/scene.h"

#include <array>
#include <cstdint>
#include <vector>

namespace breach {

// Opaque before alpha-tested before blended; blended last, back to front, without depth writes.
enum class Bucket : uint8_t { Opaque = 0, OpaqueDoubleSided, Mask, MaskDoubleSided, Blend, Count };
constexpr size_t kBucketCount = size_t(Bucket::Count);
// The buckets that write depth: what a depth pre-pass and a shadow map hold (blended objects do not).
constexpr Bucket kSolidBuckets[] = {Bucket::Opaque, Bucket::OpaqueDoubleSided, Bucket::Mask, Bucket::MaskDoubleSided};

Bucket bucketOf(const Material& m);
inline bool isDoubleSided(Bucket b) { return b == Bucket::OpaqueDoubleSided || b == Bucket::MaskDoubleSided; }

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
