// The transform upload's CPU half: packTransforms (SSE2) against the scalar reference and against the plain
// definition (rows of the 3x4, translation - anchor in double, one rounding to float), non-finite and huge values,
// unaligned output; the World's 3x4 storage; TaskPool's split; uploadThreads' rule.
#include "breach/platform/task_pool.h"
#include "breach/resources/object_buffer.h"
#include "breach/scene/object_transforms.h"
#include "breach/scene/world.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace breach;

namespace {

std::vector<glm::dmat4x3> randomTransforms(size_t n, uint32_t seed, double translationScale) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> lin(-3.0, 3.0), t(-translationScale, translationScale);
    std::vector<glm::dmat4x3> m(n);
    for (auto& x : m) {
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) x[c][r] = lin(rng);
        for (int r = 0; r < 3; ++r) x[3][r] = t(rng);
    }
    return m;
}

// What a record is by definition, written without any of the kernels' code.
std::vector<float> definition(const glm::dmat4x3& m, const glm::dvec3& anchor) {
    return {float(m[0][0]), float(m[1][0]), float(m[2][0]), float(m[3][0] - anchor.x),
            float(m[0][1]), float(m[1][1]), float(m[2][1]), float(m[3][1] - anchor.y),
            float(m[0][2]), float(m[1][2]), float(m[2][2]), float(m[3][2] - anchor.z)};
}

bool sameBits(const float* a, const float* b, size_t n) { return std::memcmp(a, b, n * sizeof(float)) == 0; }

} // namespace

TEST(ObjectTransforms, EqualTheDefinitionBitForBitAtHugeCoordinates) {
    // Translations up to 10^9 units from the origin, anchors near them: the double subtraction before the one
    // rounding is what keeps an object's position exact to float relative to the camera.
    for (double scale : {10.0, 1e5, 1e9}) {
        const size_t n = 1001;
        auto m = randomTransforms(n, 7, scale);
        const glm::dvec3 anchor(scale * 0.37, -scale * 0.71, scale * 0.05);
        std::vector<float> simd(n * kTransformFloats + 4), scalar(n * kTransformFloats);
        std::vector<uint8_t> fs(n), fr(n);
        float* aligned = simd.data(); // vector storage is 16-byte aligned on every ABI this builds for
        EXPECT_EQ(packTransforms(m.data(), n, anchor, aligned, fs.data()), 0u);
        EXPECT_EQ(packTransformsScalar(m.data(), n, anchor, scalar.data(), fr.data()), 0u);
        EXPECT_TRUE(sameBits(aligned, scalar.data(), n * kTransformFloats)) << "scale " << scale;
        for (size_t i = 0; i < n; ++i) {
            ASSERT_TRUE(sameBits(aligned + i * kTransformFloats, definition(m[i], anchor).data(), kTransformFloats))
                << "object " << i << " scale " << scale;
            ASSERT_EQ(fs[i], 1);
        }
        // Unaligned output takes the other store path: same bits.
        std::vector<float> shifted(n * kTransformFloats + 1);
        EXPECT_EQ(packTransforms(m.data(), n, anchor, shifted.data() + 1, fs.data()), 0u);
        EXPECT_TRUE(sameBits(shifted.data() + 1, scalar.data(), n * kTransformFloats));
    }
}

TEST(ObjectTransforms, NonFiniteRecordsAreZeroedAndCounted) {
    auto m = randomTransforms(12, 3, 100.0);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    m[1][0][0] = nan;               // linear part
    m[3][3][2] = inf;               // translation
    m[5][3][0] = 1e39;              // finite double beyond float range: Inf after conversion
    m[7][1][2] = -inf;              // linear part, last of a column (the kernel loads z on its own)
    m[9][3][1] = -3.0e38;           // within float range, but minus an anchor of +1e38 it is not
    const glm::dvec3 anchor(0.0, 1e38, 0.0);
    std::vector<float> simd(12 * kTransformFloats, 1.0f), scalar(12 * kTransformFloats, 1.0f);
    std::vector<uint8_t> fs(12), fr(12);
    EXPECT_EQ(packTransforms(m.data(), 12, anchor, simd.data(), fs.data()), 5u);
    EXPECT_EQ(packTransformsScalar(m.data(), 12, anchor, scalar.data(), fr.data()), 5u);
    EXPECT_EQ(fs, fr);
    EXPECT_TRUE(sameBits(simd.data(), scalar.data(), simd.size()));
    for (size_t i = 0; i < 12; ++i) {
        const bool bad = i == 1 || i == 3 || i == 5 || i == 7 || i == 9;
        EXPECT_EQ(fs[i], bad ? 0 : 1) << "object " << i;
        if (bad) {
            for (size_t k = 0; k < kTransformFloats; ++k) EXPECT_EQ(simd[i * kTransformFloats + k], 0.0f);
        }
    }
    gpu::ObjectTransform one;
    EXPECT_FALSE(makeObjectTransform(m[5], anchor, one));
    EXPECT_TRUE(makeObjectTransform(m[4], anchor, one));
    EXPECT_TRUE(sameBits(&one.row0.x, definition(m[4], anchor).data(), kTransformFloats));
}

TEST(World, KeepsTheAffinePartAndANonFiniteLastRowMakesTheObjectUndrawable) {
    Scene s;
    s.meshes.resize(1);
    s.objects.resize(3);
    s.objects[1].world = glm::translate(glm::dmat4(1.0), glm::dvec3(1e9, -2.5, 3.0)) *
                         glm::rotate(glm::dmat4(1.0), 0.3, glm::dvec3(0.0, 1.0, 0.0));
    World w(s);
    EXPECT_EQ(w.transform(1), s.objects[1].world); // the 3x4 and the implied (0, 0, 0, 1) give it back exactly
    EXPECT_EQ(w.affine()[1], glm::dmat4x3(s.objects[1].world));
    EXPECT_EQ(sizeof(*w.affine()), 96u);            // what the dynamic upload reads an object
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
}

TEST(TaskPool, PartsCoverTheRangeOnceInOrder) {
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        platform::TaskPool pool(threads);
        EXPECT_EQ(pool.threads(), threads);
        for (size_t n : {size_t(1), size_t(7), size_t(1000), size_t(100003)}) {
            for (size_t minPer : {size_t(1), size_t(64), size_t(1 << 20)}) {
                std::vector<std::atomic<int>> hits(n);
                std::atomic<unsigned> calls{0};
                pool.parallelFor(n, minPer, [&](size_t b, size_t e) {
                    ASSERT_LT(b, e);
                    ++calls;
                    for (size_t i = b; i < e; ++i) ++hits[i];
                });
                for (size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << i;
                const size_t expect = std::min<size_t>(threads, (n + minPer - 1) / minPer);
                EXPECT_EQ(calls.load(), expect) << "threads " << threads << " n " << n << " min " << minPer;
            }
        }
        pool.parallelFor(0, 1, [](size_t, size_t) { FAIL() << "no call for an empty range"; });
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

TEST(UploadThreads, OneOnTwoCoresElseOnePerSliceOfWork) {
    EXPECT_EQ(uploadThreads(1000000, 2, 0), 1u);
    EXPECT_EQ(uploadThreads(1000000, 1, 0), 1u);
    EXPECT_EQ(uploadThreads(1000000, 16, 0), 15u);
    EXPECT_EQ(uploadThreads(64000, 16, 0), 15u);            // 64 000 / 4 096 = 15: all but one core
    EXPECT_EQ(uploadThreads(16000, 16, 0), 3u);             // 16 000 / 4 096
    EXPECT_EQ(uploadThreads(kUploadMinPerThread - 1, 16, 0), 1u);
    EXPECT_EQ(uploadThreads(1000000, 2, 8), 8u);            // requested: the bench's thread sweep
    EXPECT_EQ(uploadThreads(1000, 2, 8), 1u);               // never more than the work has slices
}
