// RangeAllocator: best-fit placement, coalescing, growth, fragmentation, and a randomized run against a bitmap.
#include "breach/resources/range_allocator.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

using breach::RangeAllocator;

namespace {

TEST(RangeAllocator, AllocatesFromTheStartUntilFull) {
    RangeAllocator a(100);
    EXPECT_EQ(a.allocate(30), 0u);
    EXPECT_EQ(a.allocate(30), 30u);
    EXPECT_EQ(a.allocate(40), 60u);
    EXPECT_EQ(a.used(), 100u);
    EXPECT_EQ(a.freeBlockCount(), 0u);
    EXPECT_FALSE(a.allocate(1).has_value());
    EXPECT_EQ(a.fragmentation(), 0.0); // no free space at all
}

TEST(RangeAllocator, ReleaseCoalescesBothNeighbours) {
    RangeAllocator a(100);
    uint64_t x = *a.allocate(10), y = *a.allocate(10), z = *a.allocate(10);
    (void)*a.allocate(70);
    a.release(x, 10);
    a.release(z, 10);
    EXPECT_EQ(a.freeBlockCount(), 2u);
    EXPECT_EQ(a.largestFreeBlock(), 10u);
    EXPECT_DOUBLE_EQ(a.fragmentation(), 0.5);
    a.release(y, 10); // joins x and z into one block of 30
    EXPECT_EQ(a.freeBlockCount(), 1u);
    EXPECT_EQ(a.largestFreeBlock(), 30u);
    EXPECT_EQ(a.fragmentation(), 0.0);
    EXPECT_EQ(a.allocate(30), 0u);
}

TEST(RangeAllocator, BestFitPicksTheTightestHole) {
    RangeAllocator a(100);
    uint64_t h20 = *a.allocate(20);
    (void)*a.allocate(5);
    uint64_t h8 = *a.allocate(8);
    (void)*a.allocate(5);
    a.release(h20, 20);
    a.release(h8, 8);
    // Holes: 20 at 0, 8 at 25, 62 at the tail. A 7 goes into the 8, a 15 into the 20, the tail stays whole.
    EXPECT_EQ(a.allocate(7), h8);
    EXPECT_EQ(a.allocate(15), h20);
    EXPECT_EQ(a.largestFreeBlock(), 62u);
}

TEST(RangeAllocator, GrowExtendsTheFreeTail) {
    RangeAllocator a(10);
    (void)*a.allocate(6);
    EXPECT_FALSE(a.allocate(8).has_value());
    a.grow(20); // the free 4 at the end become 14
    EXPECT_EQ(a.freeBlockCount(), 1u);
    EXPECT_EQ(a.largestFreeBlock(), 14u);
    EXPECT_EQ(a.allocate(14), 6u);
    a.grow(25); // tail is allocated now: a separate block
    EXPECT_EQ(a.freeBlockCount(), 1u);
    EXPECT_EQ(a.allocate(5), 20u);
    EXPECT_EQ(a.capacity(), 25u);
}

TEST(RangeAllocator, GrowFromEmpty) {
    RangeAllocator a;
    EXPECT_FALSE(a.allocate(1).has_value());
    a.grow(8);
    EXPECT_EQ(a.allocate(8), 0u);
}

TEST(RangeAllocator, FragmentationIsLargestOverTotalFree) {
    RangeAllocator a(40);
    std::vector<uint64_t> blocks;
    for (int i = 0; i < 4; ++i) blocks.push_back(*a.allocate(10));
    a.release(blocks[0], 10);
    a.release(blocks[2], 10);
    EXPECT_DOUBLE_EQ(a.fragmentation(), 0.5);
    a.release(blocks[3], 10); // 10 at 0, 20 at 20
    EXPECT_DOUBLE_EQ(a.fragmentation(), 1.0 - 20.0 / 30.0);
}

TEST(RangeAllocator, PartialReleaseOfAnAllocationIsAllowed) {
    RangeAllocator a(10);
    (void)*a.allocate(10);
    a.release(4, 3);
    EXPECT_EQ(a.used(), 7u);
    EXPECT_EQ(a.allocate(3), 4u);
}

TEST(RangeAllocatorDeathTest, CallerBugsAbort) {
    RangeAllocator a(10);
    uint64_t x = *a.allocate(4);
    a.release(x, 4);
    EXPECT_DEATH(a.release(x, 4), "double free");
    EXPECT_DEATH(a.release(8, 4), "outside the capacity");
    EXPECT_DEATH((void)a.allocate(0), "zero elements");
    EXPECT_DEATH(a.grow(5), "smaller capacity");
}

// Random allocate / release / grow against a bitmap: no overlap with live ranges, every allocated element
// was free, and used / free blocks / largest block agree with the bitmap exactly after every operation.
TEST(RangeAllocator, RandomizedAgainstBitmap) {
    std::mt19937_64 rng(12345);
    RangeAllocator a(256);
    std::vector<bool> bitmap(256, false);
    struct Live { uint64_t offset, count; };
    std::vector<Live> live;
    uint64_t failures = 0, grows = 0;
    for (int op = 0; op < 10000; ++op) {
        const uint64_t r = rng() % 100;
        if (r < 55) {
            const uint64_t count = 1 + rng() % (rng() % 4 == 0 ? 64 : 8);
            auto off = a.allocate(count);
            if (!off) {
                // A failure must be real: no free run of that length exists.
                uint64_t run = 0, best = 0;
                for (bool b : bitmap) {
                    run = b ? 0 : run + 1;
                    best = std::max(best, run);
                }
                EXPECT_LT(best, count);
                ++failures;
                continue;
            }
            ASSERT_LE(*off + count, a.capacity());
            for (uint64_t i = *off; i < *off + count; ++i) {
                ASSERT_FALSE(bitmap[i]) << "overlap at " << i << " op " << op;
                bitmap[i] = true;
            }
            live.push_back({*off, count});
        } else if (r < 97) {
            if (live.empty()) continue;
            const size_t k = size_t(rng() % live.size());
            for (uint64_t i = live[k].offset; i < live[k].offset + live[k].count; ++i) bitmap[i] = false;
            a.release(live[k].offset, live[k].count);
            live[k] = live.back();
            live.pop_back();
        } else if (a.capacity() < 4096) {
            const uint64_t cap = a.capacity() + 1 + rng() % 128;
            a.grow(cap);
            bitmap.resize(cap, false);
            ++grows;
        }
        uint64_t used = 0, blocks = 0, largest = 0, run = 0;
        for (size_t i = 0; i < bitmap.size(); ++i) {
            used += bitmap[i];
            if (!bitmap[i]) {
                if (run == 0) ++blocks;
                ++run;
                largest = std::max(largest, run);
            } else {
                run = 0;
            }
        }
        ASSERT_EQ(a.used(), used) << "op " << op;
        ASSERT_EQ(a.freeBlockCount(), blocks) << "op " << op; // coalescing is complete
        ASSERT_EQ(a.largestFreeBlock(), largest) << "op " << op;
    }
    EXPECT_GT(failures, 0u); // the run did exercise full pools
    EXPECT_GT(grows, 0u);
}

} // namespace
