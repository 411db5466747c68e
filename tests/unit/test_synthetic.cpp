// Synthetic scene generator: parsing, determinism, shapes within the thesis's triangle range, closed meshes.
#include "breach/assets/synthetic.h"

#include <gtest/gtest.h>

#include <map>

using namespace breach;

TEST(Synthetic, ParsesSpec) {
    SyntheticParams p;
    std::string why;
    ASSERT_TRUE(parseSyntheticSpec("objects=100,meshes=10,seed=7,lights=3", p, why)) << why;
    EXPECT_EQ(p.objects, 100u);
    EXPECT_EQ(p.meshes, 10u);
    EXPECT_EQ(p.seed, 7u);
    EXPECT_EQ(p.lights, 3u);
}

TEST(Synthetic, RejectsBadSpecs) {
    SyntheticParams p;
    std::string why;
    EXPECT_FALSE(parseSyntheticSpec("objects=10", p, why));
    EXPECT_EQ(why, "objects=N and meshes=M are required");
    EXPECT_FALSE(parseSyntheticSpec("objects=-1,meshes=2", p, why));
    EXPECT_EQ(why, "objects: '-1' is not a whole number up to 100000000");
    EXPECT_FALSE(parseSyntheticSpec("objects=10,meshes=2,colour=3", p, why));
    EXPECT_EQ(why, "unknown key 'colour' (objects, meshes, seed, lights)");
    EXPECT_FALSE(parseSyntheticSpec("objects=0,meshes=2", p, why));
    EXPECT_FALSE(parseSyntheticSpec("objects=10,meshes", p, why));
    EXPECT_FALSE(parseSyntheticSpec("objects=99999999999999999999,meshes=1", p, why));
}

TEST(Synthetic, DeterministicForSeed) {
    SyntheticParams p;
    p.objects = 300;
    p.meshes = 12;
    p.seed = 5;
    Scene a = makeSyntheticScene(p), b = makeSyntheticScene(p);
    ASSERT_EQ(a.objects.size(), 300u);
    ASSERT_EQ(a.meshes.size(), 12u);
    for (size_t i = 0; i < a.meshes.size(); ++i) {
        EXPECT_EQ(a.meshes[i].positions, b.meshes[i].positions);
        EXPECT_EQ(a.meshes[i].indices, b.meshes[i].indices);
    }
    for (size_t i = 0; i < a.objects.size(); ++i) {
        EXPECT_EQ(a.objects[i].world, b.objects[i].world);
        EXPECT_EQ(a.objects[i].mesh, b.objects[i].mesh);
    }
    p.seed = 6;
    Scene c = makeSyntheticScene(p);
    EXPECT_NE(a.objects[0].world, c.objects[0].world);
}

TEST(Synthetic, MeshesAreValidClosedAndInRange) {
    SyntheticParams p;
    p.objects = 50;
    p.meshes = 40;
    Scene s = makeSyntheticScene(p);
    for (const Mesh& m : s.meshes) {
        SCOPED_TRACE(m.name);
        EXPECT_GE(m.triangleCount(), 100u);
        EXPECT_LE(m.triangleCount(), 4000u);
        ASSERT_EQ(m.normals.size(), m.positions.size());
        for (uint32_t i : m.indices) ASSERT_LT(i, m.positions.size());
        for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-3f);
        // Every position lies inside the bounding sphere.
        for (const glm::vec3& q : m.positions)
            ASSERT_LE(glm::length(q - m.sphere.center), m.sphere.radius * (1.0f + 1e-5f) + 1e-6f);
        // Outward winding: the signed volume of a closed, outward-wound mesh is positive.
        double vol = 0;
        for (size_t t = 0; t < m.indices.size(); t += 3) {
            glm::dvec3 a(m.positions[m.indices[t]]), b(m.positions[m.indices[t + 1]]), c(m.positions[m.indices[t + 2]]);
            vol += glm::dot(a, glm::cross(b, c)) / 6.0;
        }
        EXPECT_GT(vol, 0.0);
    }
}

TEST(Synthetic, MaterialsAndObjectsReferenceValidEntries) {
    SyntheticParams p;
    p.objects = 1000;
    p.meshes = 10;
    p.lights = 4;
    Scene s = makeSyntheticScene(p);
    std::map<uint32_t, int> used;
    for (const Object& o : s.objects) {
        ASSERT_LT(o.mesh, s.meshes.size());
        ASSERT_LT(o.material, s.materials.size());
        used[o.mesh]++;
    }
    EXPECT_EQ(used.size(), 10u); // every mesh is instanced
    EXPECT_EQ(s.lights.size(), 5u);
}
