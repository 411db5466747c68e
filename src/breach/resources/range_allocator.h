// Sub-allocator of element ranges in [0, capacity): the mesh pool's vertex and index buffers are carved with it.
// Bookkeeping only (no GL): free blocks by offset for coalescing, and by size for best-fit.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <utility>

namespace breach {

class RangeAllocator {
public:
    explicit RangeAllocator(uint64_t capacity = 0);

    // Best-fit, lowest offset among equal sizes (deterministic). Best-fit rather than first-fit because meshes
    // are added and removed a few at a time: filling the tightest hole keeps the large holes (and the tail,
    // which grow() extends) whole for the next big mesh, so the GL buffer is reallocated less often.
    // count == 0 is a caller bug. nullopt when no free block is large enough.
    std::optional<uint64_t> allocate(uint64_t count);
    // Returns [offset, offset + count) and merges it with free neighbours. Releasing a range that is (partly)
    // free already or lies outside the capacity is a caller bug and aborts; releasing part of an allocation
    // is allowed.
    void release(uint64_t offset, uint64_t count);
    // Extends the capacity (newCapacity >= capacity); the new space joins a free block at the end, if any.
    void grow(uint64_t newCapacity);

    uint64_t used() const { return used_; }
    uint64_t capacity() const { return capacity_; }
    uint64_t freeTotal() const { return capacity_ - used_; }
    uint32_t freeBlockCount() const { return uint32_t(byOffset_.size()); }
    uint64_t largestFreeBlock() const;
    // 1 - largest free block / total free: 0 when all free space is one block (or there is none).
    double fragmentation() const;

private:
    void insertFree(uint64_t offset, uint64_t count);
    void eraseFree(std::map<uint64_t, uint64_t>::iterator it);

    uint64_t capacity_ = 0;
    uint64_t used_ = 0;
    std::map<uint64_t, uint64_t> byOffset_;          // free block offset -> size
    std::set<std::pair<uint64_t, uint64_t>> bySize_; // (size, offset) of the same blocks
};

} // namespace breach
