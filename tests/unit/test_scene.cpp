// Scene-level derived data: bounds (conservative), normals (area weighted, degenerate-safe), counts.
#include "breach/scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <random>

namespace {

TEST(Scene, BoundsEncloseEveryPosition) {
    breach::Mesh mesh;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> d(-1000.0f, 1000.0f);
    for (int i = 0; i < 5000; ++i) mesh.positions.emplace_back(d(rng), d(rng) * 0.01f, d(rng) + 1e6f);
    breach::computeBounds(mesh);
    for (const glm::vec3& p : mesh.positions) {
        EXPECT_LE(glm::length(glm::dvec3(p) - glm::dvec3(mesh.sphere.center)), double(mesh.sphere.radius));
        EXPECT_TRUE(glm::all(glm::lessThanEqual(mesh.bounds.min, p)) && glm::all(glm::lessThanEqual(p, mesh.bounds.max)));
    }
    EXPECT_LT(mesh.sphere.radius, 1000.0f * 1.5f); // Ritter is within ~5-20% of optimal, not the AABB's corner sphere
}

TEST(Scene, BoundsOfEmptyAndSinglePointMeshes) {
    breach::Mesh mesh;
    breach::computeBounds(mesh);
    EXPECT_EQ(mesh.sphere.radius, 0.0f);
    mesh.positions = {glm::vec3(1, 2, 3)};
    breach::computeBounds(mesh);
    EXPECT_EQ(mesh.sphere.center, glm::vec3(1, 2, 3));
    EXPECT_EQ(mesh.bounds.min, mesh.bounds.max);
}

TEST(Scene, NormalsAreAreaWeightedAndSafe) {
    breach::Mesh mesh;
    // Vertex 0 is shared by a big triangle facing +Z and a small one facing +X; vertex 5 is isolated;
    // the last triangle is degenerate (collinear) and must contribute nothing.
    mesh.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 1, 0}, {0, 0, 1}, {5, 5, 5}, {0, 2, 0}, {0, 3, 0}};
    mesh.indices = {0, 1, 2, 0, 3, 4, 3, 6, 7};
    breach::generateNormals(mesh);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    const glm::vec3 expected = glm::normalize(glm::vec3(1, 0, 100)); // cross products: 100 * +Z and 1 * +X
    EXPECT_NEAR(glm::distance(mesh.normals[0], expected), 0.0f, 1e-5f);
    EXPECT_EQ(mesh.normals[1], glm::vec3(0, 0, 1));
    EXPECT_EQ(mesh.normals[5], glm::vec3(0, 0, 1)); // isolated
    EXPECT_EQ(mesh.normals[7], glm::vec3(0, 0, 1)); // only in a degenerate triangle
    EXPECT_EQ(mesh.normals[4], glm::vec3(1, 0, 0));
}

TEST(Scene, FlatNormalsGiveEachTriangleItsFaceNormal) {
    breach::Mesh mesh;
    // A roof of two triangles sharing an edge (facing +Z+Y and +Z-Y), UVs per vertex, and a degenerate triangle.
    mesh.positions = {{0, 0, 1}, {1, 0, 1}, {1, 1, 0}, {0, -1, 0}, {2, 0, 1}};
    mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 0}};
    mesh.indices = {0, 1, 2, 0, 3, 1, 0, 1, 4};
    breach::generateFlatNormals(mesh);
    ASSERT_EQ(mesh.positions.size(), 9u);
    ASSERT_EQ(mesh.normals.size(), 9u);
    ASSERT_EQ(mesh.uvs.size(), 9u);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 6, 7, 8}));
    const glm::vec3 up = glm::normalize(glm::vec3(0, 1, 1)), down = glm::normalize(glm::vec3(0, -1, 1));
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(glm::distance(mesh.normals[k], up), 0.0f, 1e-6f) << k;
        EXPECT_NEAR(glm::distance(mesh.normals[3 + k], down), 0.0f, 1e-6f) << k;
        EXPECT_EQ(mesh.normals[6 + k], glm::vec3(0, 0, 1)) << "degenerate: +Z";
    }
    EXPECT_EQ(mesh.positions[4], glm::vec3(0, -1, 0));
    EXPECT_EQ(mesh.uvs[4], glm::vec2(0, 1));
}

TEST(Scene, WorldBoundsAndTriangleCount) {
    breach::Scene scene;
    breach::Mesh mesh;
    mesh.positions = {{-1, -1, -1}, {1, 1, 1}, {1, -1, 1}};
    mesh.indices = {0, 1, 2};
    breach::computeBounds(mesh);
    scene.meshes.push_back(mesh);
    breach::Object a, b;
    a.world = glm::translate(glm::dmat4(1.0), glm::dvec3(1e7, 0, 0));
    b.world = glm::scale(glm::dmat4(1.0), glm::dvec3(2.0));
    scene.objects = {a, b};
    glm::dvec3 min, max;
    scene.worldBounds(min, max);
    EXPECT_EQ(min, glm::dvec3(-2, -2, -2));
    EXPECT_EQ(max, glm::dvec3(1e7 + 1, 2, 2));
    EXPECT_EQ(scene.triangleCount(), 2u);
    breach::Scene empty;
    empty.worldBounds(min, max);
    EXPECT_EQ(min, glm::dvec3(0.0));
}

} // namespace
