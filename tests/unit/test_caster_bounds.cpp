// CasterBounds (render/shadow_pass.h): the world bounds of the drawable objects, from each mesh box's centre and
// half extent through the World's transform, against the plain definition (the 8 corners of every box through the
// object's 4x4, min and max) on random scenes with rotations, mirrors, shears, huge translations, meshes without
// positions and undrawable objects; update() grows by the changed objects only; 1 and 4 threads give the same bits.
#include "breach/render/shadow_pass.h"

#include <glm/gtc/matrix_transform.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace breach;

namespace {

// The definition, written without CasterBounds' code.
void cornerBounds(const World& w, glm::dvec3& lo, glm::dvec3& hi) {
    lo = glm::dvec3(std::numeric_limits<double>::infinity());
    hi = -lo;
    const Scene& s = w.scene();
    for (size_t i = 0; i < w.objectCount(); ++i) {
        const Mesh& mesh = s.meshes[s.objects[i].mesh];
        if (!w.drawable(i) || mesh.positions.empty()) continue;
        const glm::dmat4 m = w.transform(i);
        for (int c = 0; c < 8; ++c) {
            const glm::dvec3 p(m * glm::dvec4(c & 1 ? mesh.bounds.max.x : mesh.bounds.min.x,
                                              c & 2 ? mesh.bounds.max.y : mesh.bounds.min.y,
                                              c & 4 ? mesh.bounds.max.z : mesh.bounds.min.z, 1.0));
            lo = glm::min(lo, p);
            hi = glm::max(hi, p);
        }
    }
}

Scene randomScene(uint32_t seed, size_t objects, double translation) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Scene s;
    s.meshes.resize(5);
    for (size_t m = 0; m < s.meshes.size(); ++m) {
        Mesh& mesh = s.meshes[m];
        if (m == 3) continue; // no positions: nothing to bound
        mesh.positions.assign(3, glm::vec3(0.0f));
        const glm::vec3 a(u(rng) * 5, u(rng) * 5, u(rng) * 5), b(u(rng) * 5, u(rng) * 5, u(rng) * 5);
        mesh.bounds.min = glm::min(a, b);
        mesh.bounds.max = glm::max(a, b);
    }
    s.objects.resize(objects);
    for (size_t i = 0; i < objects; ++i) {
        Object& o = s.objects[i];
        o.mesh = uint32_t(i % s.meshes.size());
        glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(u(rng), u(rng), u(rng)) * translation) *
                       glm::rotate(glm::dmat4(1.0), u(rng) * 3.2, glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)) + 1e-3)) *
                       glm::scale(glm::dmat4(1.0), glm::dvec3(u(rng) * 3, u(rng) * 3, u(rng) * 3)); // mirrors too
        m[1][0] += u(rng); // shear
        o.world = m;
    }
    return s;
}

void expectClose(const glm::dvec3& got, const glm::dvec3& want, double scale, const char* what) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-12 * scale) << what << " axis " << k;
}

} // namespace

TEST(CasterBounds, EqualTheCornersOfEveryBoxAtHugeCoordinates) {
    for (double translation : {10.0, 1e4, 1e9}) {
        const Scene s = randomScene(11, 2000, translation);
        World w(s);
        w.setTransform(7, glm::dmat4(std::numeric_limits<double>::quiet_NaN())); // undrawable: not bounded
        CasterBounds b;
        b.reset(w);
        glm::dvec3 lo, hi;
        cornerBounds(w, lo, hi);
        const double scale = translation + 100.0;
        expectClose(b.min(), lo, scale, "min");
        expectClose(b.max(), hi, scale, "max");
        EXPECT_EQ(b.origin(), b.min()); // the first bounds' minimum, kept
    }
}

TEST(CasterBounds, UpdateGrowsByTheChangedObjectsOnly) {
    const Scene s = randomScene(5, 300, 100.0);
    World w(s);
    CasterBounds b;
    b.reset(w);
    const glm::dvec3 origin = b.origin(), lo0 = b.min(), hi0 = b.max();
    w.clearChanges();
    glm::dmat4 far = s.objects[1].world;
    far[3] = glm::dvec4(5000.0, -7000.0, 9000.0, 1.0);
    w.setTransform(1, far);
    b.update(w);
    glm::dvec3 lo, hi;
    cornerBounds(w, lo, hi); // object 1 moved out: the definition's bounds now reach it
    EXPECT_NEAR(b.max().x, hi.x, 1e-9);
    EXPECT_NEAR(b.min().y, lo.y, 1e-9);
    EXPECT_NEAR(b.max().z, hi.z, 1e-9);
    // They never shrink: the old extent is still inside; the origin stays.
    EXPECT_LE(b.min().x, lo0.x);
    EXPECT_GE(b.max().y, hi0.y);
    EXPECT_EQ(b.origin(), origin);
}

TEST(CasterBounds, AnyNumberOfThreadsGivesTheSameBits) {
    // 20 000 objects: a pool of 4 threads gives 4 parts (5 slices of kUploadMinPerThread), no pool 1.
    const Scene s = randomScene(3, 20000, 1e6);
    World w(s);
    w.setTransform(19999, glm::dmat4(std::numeric_limits<double>::infinity())); // the last part's end undrawable
    platform::TaskPool pool(4);
    CasterBounds one, four(&pool);
    one.reset(w);
    four.reset(w);
    EXPECT_EQ(four.min(), one.min());
    EXPECT_EQ(four.max(), one.max());
    EXPECT_EQ(four.origin(), one.origin());
    glm::dvec3 lo, hi;
    cornerBounds(w, lo, hi);
    expectClose(four.min(), lo, 1e6 + 100.0, "min");
    expectClose(four.max(), hi, 1e6 + 100.0, "max");
}
