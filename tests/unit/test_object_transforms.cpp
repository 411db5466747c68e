// The transform upload's CPU half: packTransforms (SSE2) against the scalar reference and against the plain
// definition (rows of the 3x4, translation - anchor in double, one rounding to float) taken from the original double
// matrices, non-finite and huge values, unaligned output; the World's 64-byte storage (makeAffine's rounding);
// TaskPool's split and its workers' linger; platform::uploadThreads' rule; platform::runOnAnotherCore.
#include "breach/platform/task_pool.h"
#include "breach/resources/object_buffer.h"
#include "breach/scene/object_transforms.h"
#include "breach/scene/world.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <mutex>
#include <random>
#include <thread>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sched.h>
#endif

using namespace breach;

namespace {

// Affine double matrices, every entry of the 3x4 random (the last row (0, 0, 0, 1)).
std::vector<glm::dmat4> randomMatrices(size_t n, uint32_t seed, double translationScale) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> lin(-3.0, 3.0), t(-translationScale, translationScale);
    std::vector<glm::dmat4> m(n, glm::dmat4(1.0));
    for (auto& x : m) {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) x[c][r] = lin(rng);
        for (int r = 0; r < 3; ++r) x[3][r] = t(rng);
    }
    return m;
}

std::vector<AffineTransform> affines(const std::vector<glm::dmat4>& m) {
    std::vector<AffineTransform> a;
    for (const glm::dmat4& x : m) a.push_back(makeAffine(x));
    return a;
}

// What a record is by definition, from the double matrix, written without any of the kernels' or makeAffine's code.
std::vector<float> definition(const glm::dmat4& m, const glm::dvec3& anchor) {
    return {float(m[0][0]), float(m[1][0]), float(m[2][0]), float(m[3][0] - anchor.x),
            float(m[0][1]), float(m[1][1]), float(m[2][1]), float(m[3][1] - anchor.y),
            float(m[0][2]), float(m[1][2]), float(m[2][2]), float(m[3][2] - anchor.z)};
}

bool sameBits(const float* a, const float* b, size_t n) { return std::memcmp(a, b, n * sizeof(float)) == 0; }

} // namespace

TEST(ObjectTransforms, EqualTheDefinitionBitForBitAtHugeCoordinates) {
    // Translations up to 10^9 units from the origin, anchors near them: the double subtraction before the one
    // rounding is what keeps an object's position exact to float relative to the camera. The linear part, rounded
    // when the World stores it, gives the same bits as rounding the double matrix's entries at upload time.
    for (double scale : {10.0, 1e5, 1e9}) {
        const size_t n = 1001;
        const auto d = randomMatrices(n, 7, scale);
        const auto m = affines(d);
        const glm::dvec3 anchor(scale * 0.37, -scale * 0.71, scale * 0.05);
        std::vector<float> simd(n * kTransformFloats + 4), scalar(n * kTransformFloats);
        std::vector<uint8_t> fs(n), fr(n);
        float* aligned = simd.data(); // vector storage is 16-byte aligned on every ABI this builds for
        EXPECT_EQ(packTransforms(m.data(), n, anchor, aligned, fs.data()), 0u);
        EXPECT_EQ(packTransformsScalar(m.data(), n, anchor, scalar.data(), fr.data()), 0u);
        EXPECT_TRUE(sameBits(aligned, scalar.data(), n * kTransformFloats)) << "scale " << scale;
        for (size_t i = 0; i < n; ++i) {
            ASSERT_TRUE(sameBits(aligned + i * kTransformFloats, definition(d[i], anchor).data(), kTransformFloats))
                << "object " << i << " scale " << scale;
            ASSERT_EQ(fs[i], 1);
        }
        // Unaligned output, and aligned output with plain stores, take the other store paths: same bits.
        std::vector<float> shifted(n * kTransformFloats + 1);
        EXPECT_EQ(packTransforms(m.data(), n, anchor, shifted.data() + 1, fs.data()), 0u);
        EXPECT_TRUE(sameBits(shifted.data() + 1, scalar.data(), n * kTransformFloats));
        std::vector<float> plain(n * kTransformFloats);
        EXPECT_EQ(packTransforms(m.data(), n, anchor, plain.data(), fs.data(), TransformStores::Cached), 0u);
        EXPECT_TRUE(sameBits(plain.data(), scalar.data(), n * kTransformFloats));
    }
}

TEST(ObjectTransforms, NonFiniteRecordsAreZeroedAndCounted) {
    auto d = randomMatrices(12, 3, 100.0);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    d[1][0][0] = nan;               // linear part
    d[3][3][2] = inf;               // translation
    d[5][3][0] = 1e39;              // finite double beyond float range: Inf after conversion
    d[7][1][2] = -inf;              // linear part, last of a column (its load also takes the next column's x)
    d[9][3][1] = -3.0e38;           // within float range, but minus an anchor of +1e38 it is not
    d[10][2][2] = -1e39;            // linear part beyond float range: -Inf when the World stores it
    d[11][3][0] = double(FLT_MAX) + 0x1p103; // halfway between FLT_MAX and 2^128: Inf (round to even)
    d[0][3][0] = double(FLT_MAX) + 0x1p102;  // below halfway: FLT_MAX, finite (scalar and SSE2 round alike)
    auto m = affines(d);
    const glm::dvec3 anchor(0.0, 1e38, 0.0);
    std::vector<float> simd(12 * kTransformFloats, 1.0f), scalar(12 * kTransformFloats, 1.0f);
    std::vector<uint8_t> fs(12), fr(12);
    EXPECT_EQ(packTransforms(m.data(), 12, anchor, simd.data(), fs.data()), 7u);
    EXPECT_EQ(packTransformsScalar(m.data(), 12, anchor, scalar.data(), fr.data()), 7u);
    EXPECT_EQ(fs, fr);
    EXPECT_TRUE(sameBits(simd.data(), scalar.data(), simd.size()));
    for (size_t i = 0; i < 12; ++i) {
        const bool bad = i == 1 || i == 3 || i == 5 || i == 7 || i == 9 || i == 10 || i == 11;
        EXPECT_EQ(fs[i], bad ? 0 : 1) << "object " << i;
        if (bad) {
            for (size_t k = 0; k < kTransformFloats; ++k) EXPECT_EQ(simd[i * kTransformFloats + k], 0.0f);
        }
    }
    EXPECT_EQ(simd[3], FLT_MAX);
    // The pad the last linear load reads is discarded: a NaN there changes nothing.
    m[4].unused = float(nan);
    gpu::ObjectTransform one;
    EXPECT_FALSE(makeObjectTransform(m[5], anchor, one));
    EXPECT_TRUE(makeObjectTransform(m[4], anchor, one));
    EXPECT_TRUE(sameBits(&one.row0.x, definition(d[4], anchor).data(), kTransformFloats));
    uint8_t f = 0;
    float record[kTransformFloats];
    EXPECT_EQ(packTransforms(&m[4], 1, anchor, record, &f), 0u);
    EXPECT_TRUE(sameBits(record, &one.row0.x, kTransformFloats));
}

TEST(ObjectTransforms, MakeAffineRoundsOnceAndMakesOutOfRangeInfinite) {
    glm::dmat4 d(1.0);
    d[0][0] = 0.1;                                     // not a float: rounded to the nearest one
    d[1][0] = double(FLT_MAX) + 0x1p102;               // above FLT_MAX, below halfway to 2^128: FLT_MAX
    d[2][0] = double(FLT_MAX) + 0x1p103;               // exactly halfway: to even, which is 2^128, Inf
    d[0][1] = -1e300;
    d[1][1] = 1e-50;                                   // below float's smallest subnormal: zero
    d[3] = glm::dvec4(1e300, -1e-300, 123456789.123456789, 1.0);
    const AffineTransform a = makeAffine(d);
    EXPECT_EQ(a.linear[0][0], 0.1f);
    EXPECT_EQ(a.linear[1][0], FLT_MAX);
    EXPECT_EQ(a.linear[2][0], std::numeric_limits<float>::infinity());
    EXPECT_EQ(a.linear[0][1], -std::numeric_limits<float>::infinity());
    EXPECT_EQ(a.linear[1][1], 0.0f);
    EXPECT_EQ(a.translation, glm::dvec3(d[3])); // kept in double, exactly
    const glm::dmat4 back = toMat4(a);
    EXPECT_EQ(back[0][0], double(0.1f));
    EXPECT_EQ(back[3], d[3]);
    EXPECT_EQ(back[0][3], 0.0);
    EXPECT_EQ(back[3][3], 1.0);
}

TEST(World, KeepsTheAffinePartAndANonFiniteLastRowMakesTheObjectUndrawable) {
    Scene s;
    s.meshes.resize(1);
    s.objects.resize(3);
    s.objects[1].world = glm::translate(glm::dmat4(1.0), glm::dvec3(1e9 + 0.125, -2.5, 3.0)) *
                         glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0.0, 1.0, 0.0));
    World w(s);
    // Given back: the translation exactly (1e9 + 0.125 is not a float), each linear entry as its nearest float.
    const glm::dmat4 got = w.transform(1);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 4; ++r)
            EXPECT_EQ(got[c][r], r < 3 ? double(float(s.objects[1].world[c][r])) : 0.0) << c << ' ' << r;
    EXPECT_EQ(got[3], s.objects[1].world[3]);
    EXPECT_EQ(sizeof(*w.affine()), 64u); // what the dynamic upload reads an object
    EXPECT_TRUE(w.drawable(0));

    glm::dmat4 bad = s.objects[1].world;
    bad[2][3] = std::numeric_limits<double>::quiet_NaN(); // the row the World does not keep
    w.setTransform(0, bad);
    EXPECT_FALSE(w.drawable(0));
    EXPECT_EQ(w.undrawableCount(), 1u);
    uint8_t finite = 1;
    float record[kTransformFloats];
    EXPECT_EQ(packTransforms(w.affine(), 1, glm::dvec3(0.0), record, &finite), 1u); // the upload skips it too
    EXPECT_EQ(finite, 0);

    w.setTransform(0, glm::dmat4(1.0)); // drawable again
    EXPECT_TRUE(w.drawable(0));
    EXPECT_EQ(w.undrawableCount(), 0u);
    glm::dmat4 far(1.0);
    far[3][0] = 1e39; // finite, but beyond float range
    w.setTransform(2, far);
    EXPECT_FALSE(w.drawable(2));
    glm::dmat4 huge(1.0);
    huge[1][1] = 1e39; // a linear entry beyond float range: Inf once stored
    w.setTransform(0, huge);
    EXPECT_FALSE(w.drawable(0));
    EXPECT_EQ(w.undrawableCount(), 2u);
    EXPECT_EQ(packTransforms(w.affine(), 1, glm::dvec3(0.0), record, &finite), 1u);
}

TEST(TaskPool, PartsAreTheEqualSplitEachRunOnce) {
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        platform::TaskPool pool(threads);
        EXPECT_EQ(pool.threads(), threads);
        for (size_t n : {size_t(1), size_t(7), size_t(1000), size_t(100003)}) {
            for (size_t minPer : {size_t(1), size_t(64), size_t(1 << 20)}) {
                std::vector<std::atomic<int>> hits(n);
                std::mutex mutex;
                std::vector<std::pair<size_t, size_t>> ranges;
                const unsigned parts = pool.parallelFor(n, minPer, [&](size_t b, size_t e) {
                    ASSERT_LT(b, e);
                    for (size_t i = b; i < e; ++i) ++hits[i];
                    std::lock_guard<std::mutex> lock(mutex);
                    ranges.emplace_back(b, e);
                });
                for (size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
                const size_t expect = std::min<size_t>(threads, (n + minPer - 1) / minPer);
                EXPECT_EQ(parts, expect) << "threads " << threads << " n " << n << " min " << minPer;
                // Whichever thread ran it, part k is [k n / parts, (k+1) n / parts).
                std::sort(ranges.begin(), ranges.end());
                ASSERT_EQ(ranges.size(), expect);
                for (size_t k = 0; k < expect; ++k)
                    EXPECT_EQ(ranges[k], std::make_pair(n * k / expect, n * (k + 1) / expect)) << "part " << k;
            }
        }
        EXPECT_EQ(pool.parallelFor(0, 1, [](size_t, size_t) { FAIL() << "no call for an empty range"; }), 0u);
    }
}

TEST(TaskPool, SlowPartsAndLateWorkersStillRunEveryPartOnce) {
    // Parts that take a while let every worker claim its own; loops of nothing right after them end before most
    // workers wake, so the caller runs their parts and the workers wake into loops that are over or newer.
    platform::TaskPool pool(6);
    std::atomic<uint64_t> sum{0};
    uint64_t expect = 0;
    for (int loop = 0; loop < 300; ++loop) {
        const bool slow = loop % 10 == 0;
        const size_t n = size_t(loop % 6 + 1);
        pool.parallelFor(n, 1, [&](size_t b, size_t e) {
            if (slow) std::this_thread::sleep_for(std::chrono::microseconds(200));
            sum += e - b;
        });
        expect += n;
        ASSERT_EQ(sum.load(), expect) << "loop " << loop;
    }
}

TEST(TaskPool, ManyLoopsInARowOnTheSamePool) {
    // Workers that wake late, or see a generation twice, would double-count or hang here.
    platform::TaskPool pool(4);
    std::atomic<uint64_t> sum{0};
    for (int loop = 0; loop < 2000; ++loop)
        pool.parallelFor(size_t(loop % 9 + 1), 1, [&](size_t b, size_t e) { sum += e - b; });
    uint64_t expect = 0;
    for (int loop = 0; loop < 2000; ++loop) expect += uint64_t(loop % 9 + 1);
    EXPECT_EQ(sum.load(), expect);
}

TEST(TaskPool, WorkersLingerOnlyWhileLoopsComeOftenOrRegularly) {
    if (platform::TaskPool::hardwareThreads() < 2) GTEST_SKIP() << "one CPU: a pool of 2 threads never lingers";
    // Loops of 2 parts on a pool of 2 threads. The caller runs part 0 first and, here, stays in it until part 1 is
    // done, so part 1 always runs on the worker, and the pool's counters say how the worker got it: woken, or
    // spinning since its last part or since it woke ahead of a regular loop. Deterministic on a loaded machine too.
    const auto loops = [](platform::TaskPool& pool, int count, std::chrono::milliseconds gap) {
        for (int loop = 0; loop < count; ++loop) {
            if (gap.count()) std::this_thread::sleep_for(gap);
            std::atomic<bool> secondDone{false};
            bool waited = true;
            pool.parallelFor(2, 1, [&](size_t b, size_t) {
                if (b == 1) {
                    secondDone = true;
                    return;
                }
                const auto t0 = std::chrono::steady_clock::now();
                while (!secondDone && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5))
                    std::this_thread::yield();
                waited = secondDone;
            });
            ASSERT_TRUE(waited) << "loop " << loop << ": the worker did not run part 1 within 5 s";
        }
    };
    { // never: every part 1 the worker ran, it was woken for
        platform::TaskPool pool(2, 0);
        loops(pool, 50, std::chrono::milliseconds(0));
        EXPECT_EQ(pool.lingers(), 0u);
        EXPECT_EQ(pool.partsTakenSpinning(), 0u);
    }
    { // back to back with a 1 s linger: from the 5th loop on (4 intervals known) the worker spins after its part,
      // so it is spinning when each of loops 6..50 comes
        platform::TaskPool pool(2, 1000000000);
        loops(pool, 50, std::chrono::milliseconds(0));
        EXPECT_EQ(pool.partsTakenSpinning(), 45u);
        EXPECT_GE(pool.lingers(), 45u);
    }
    { // loops 2 and 30 ms apart in turn, a 1 ms linger: neither frequent nor regular, so it never spins
        platform::TaskPool pool(2, 1000000);
        for (int k = 0; k < 6; ++k) {
            loops(pool, 1, std::chrono::milliseconds(2));
            loops(pool, 1, std::chrono::milliseconds(30));
        }
        EXPECT_EQ(pool.lingers(), 0u);
        EXPECT_EQ(pool.wakesAhead(), 0u);
        EXPECT_EQ(pool.partsTakenSpinning(), 0u);
    }
    { // loops regularly 30 ms apart, a 10 ms linger: from the 5th loop on the worker sleeps until 5 ms before the
      // next is due, then spins for it (10 ms and the intervals' spread), so it is spinning when each of loops
      // 6..12 comes unless its own wake-up was over 5 ms late. A loaded machine (seen: Wine on 2 busy cores) can
      // make all 7 late: up to 3 runs of 12 loops, one with a wake-up ahead and a part taken spinning
      // suffices; a pool that never wakes ahead fails all 3.
        uint64_t ahead = 0, spinning = 0;
        for (int attempt = 0; attempt < 3 && (ahead == 0 || spinning == 0); ++attempt) {
            platform::TaskPool pool(2, 10000000);
            loops(pool, 12, std::chrono::milliseconds(30));
            ahead = pool.wakesAhead();
            spinning = pool.partsTakenSpinning();
            EXPECT_LE(ahead, 7u);
            EXPECT_LE(spinning, ahead);
        }
        EXPECT_GE(ahead, 1u);
        EXPECT_GE(spinning, 1u);
    }
    { // destroyed while its worker lingers for 10 s: returns at once
        const auto t0 = std::chrono::steady_clock::now();
        {
            platform::TaskPool pool(2, 10000000000);
            loops(pool, 10, std::chrono::milliseconds(0));
        }
        EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
    }
}

TEST(UploadThreads, OneOnTwoCoresElseOnePerSliceOfWork) {
    EXPECT_EQ(platform::uploadThreads(1000000, 2, 0), 1u);
    EXPECT_EQ(platform::uploadThreads(1000000, 1, 0), 1u);
    EXPECT_EQ(platform::uploadThreads(1000000, 16, 0), 15u);
    EXPECT_EQ(platform::uploadThreads(64000, 16, 0), 15u);            // 64 000 / 4 096 = 15: all but one core
    EXPECT_EQ(platform::uploadThreads(16000, 16, 0), 3u);             // 16 000 / 4 096
    EXPECT_EQ(platform::uploadThreads(platform::kUploadMinPerThread - 1, 16, 0), 1u);
    EXPECT_EQ(platform::uploadThreads(1000000, 2, 8), 8u);            // requested: the bench's thread sweep
    EXPECT_EQ(platform::uploadThreads(1000, 2, 8), 1u);               // never more than the work has slices
}

TEST(RunOnAnotherCore, RunsTheWorkOnceOffTheCallersCpu) {
    for (bool spin : {false, true}) {
        int runs = 0;
        [[maybe_unused]] int ranOn = -2; // read on Linux only (sched_getcpu)
        const int avoided = platform::runOnAnotherCore(
            [&] {
                std::this_thread::sleep_for(std::chrono::milliseconds(2)); // the caller waits, asleep or spinning
                ++runs;
#if defined(__linux__)
                ranOn = sched_getcpu();
#endif
            },
            spin);
        EXPECT_EQ(runs, 1) << "spin " << spin;
#if defined(__linux__)
        if (platform::TaskPool::hardwareThreads() > 1 && avoided < 0)
            GTEST_SKIP() << "the process may run on one CPU only: the thread was not placed";
        if (avoided >= 0) {
            EXPECT_NE(ranOn, avoided) << "ran on the CPU it was to stay off (spin " << spin << ")";
        }
#else
        EXPECT_EQ(avoided, -1);
#endif
    }
}
