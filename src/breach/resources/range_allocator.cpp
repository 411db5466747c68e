// Best-fit range allocation with coalescing; every misuse is checked in all build types (the checks are O(log n)
// and run at load time only), since a silent overlap here would corrupt another mesh's vertices on the GPU.
#include "breach/resources/range_allocator.h"

#include <cstdio>
#include <cstdlib>
#include <iterator>

namespace breach {

namespace {
void require(bool ok, const char* what, uint64_t a, uint64_t b) {
    if (ok) return;
    std::fprintf(stderr, "RangeAllocator: %s (%llu, %llu)\n", what, (unsigned long long)a, (unsigned long long)b);
    std::abort();
}
} // namespace

RangeAllocator::RangeAllocator(uint64_t capacity) : capacity_(capacity) {
    if (capacity) insertFree(0, capacity);
}

void RangeAllocator::insertFree(uint64_t offset, uint64_t count) {
    byOffset_.emplace(offset, count);
    bySize_.emplace(count, offset);
}

void RangeAllocator::eraseFree(std::map<uint64_t, uint64_t>::iterator it) {
    bySize_.erase({it->second, it->first});
    byOffset_.erase(it);
}

std::optional<uint64_t> RangeAllocator::allocate(uint64_t count) {
    require(count > 0, "allocate of zero elements", count, 0);
    auto fit = bySize_.lower_bound({count, 0});
    if (fit == bySize_.end()) return std::nullopt;
    const auto [size, offset] = *fit;
    eraseFree(byOffset_.find(offset));
    if (size > count) insertFree(offset + count, size - count);
    used_ += count;
    return offset;
}

void RangeAllocator::release(uint64_t offset, uint64_t count) {
    require(count > 0 && offset <= capacity_ && count <= capacity_ - offset, "release outside the capacity", offset,
            count);
    uint64_t begin = offset, end = offset + count;
    auto next = byOffset_.lower_bound(offset);
    require(next == byOffset_.end() || next->first >= end, "release of free space (double free?)", offset, count);
    if (next != byOffset_.begin()) {
        auto prev = std::prev(next);
        require(prev->first + prev->second <= begin, "release of free space (double free?)", offset, count);
        if (prev->first + prev->second == begin) {
            begin = prev->first;
            eraseFree(prev);
        }
    }
    if (next != byOffset_.end() && next->first == end) {
        end += next->second;
        eraseFree(next);
    }
    insertFree(begin, end - begin);
    used_ -= count;
}

void RangeAllocator::grow(uint64_t newCapacity) {
    require(newCapacity >= capacity_, "grow to a smaller capacity", newCapacity, capacity_);
    if (newCapacity == capacity_) return;
    uint64_t begin = capacity_;
    if (!byOffset_.empty()) {
        auto last = std::prev(byOffset_.end());
        if (last->first + last->second == capacity_) {
            begin = last->first;
            eraseFree(last);
        }
    }
    insertFree(begin, newCapacity - begin);
    capacity_ = newCapacity;
}

uint64_t RangeAllocator::largestFreeBlock() const { return bySize_.empty() ? 0 : bySize_.rbegin()->first; }

double RangeAllocator::fragmentation() const {
    const uint64_t total = freeTotal();
    return total == 0 ? 0.0 : 1.0 - double(largestFreeBlock()) / double(total);
}

} // namespace breach
