// Scene-wide queries and per-mesh derived data (bounds, normals). Bounds must be conservative: culling trusts them.
#include "breach/scene/scene.h"

#include <cmath>
#include <limits>

namespace breach {

const char* topologyName(Topology t) {
    switch (t) {
    case Topology::Lines: return "lines";
    case Topology::Points: return "points";
    default: return "triangles";
    }
}

uint64_t Scene::triangleCount() const {
    uint64_t total = 0;
    for (const Object& o : objects)
        if (o.mesh < meshes.size()) total += meshes[o.mesh].triangleCount();
    return total;
}

bool Material::hasUvTransform() const {
    for (size_t k = 0; k < kTextureSlotCount; ++k)
        if (slotTexture(TextureSlot(k)) >= 0 && !uvTransforms[k].identity()) return true;
    return false;
}

int Material::slotTexture(TextureSlot slot) const {
    switch (slot) {
    case TextureSlot::BaseColor: return baseColorTexture;
    case TextureSlot::MetalRough: return metallicRoughnessTexture;
    case TextureSlot::Normal: return normalTexture;
    case TextureSlot::Emissive: return emissiveTexture;
    case TextureSlot::Occlusion: return occlusionTexture;
    }
    return -1;
}

bool Material::usesUvSet1() const {
    for (size_t k = 0; k < kTextureSlotCount; ++k)
        if (slotTexture(TextureSlot(k)) >= 0 && texCoords[k] == 1) return true;
    return false;
}

void Scene::worldBounds(glm::dvec3& min, glm::dvec3& max) const {
    min = glm::dvec3(std::numeric_limits<double>::infinity());
    max = -min;
    for (const Object& o : objects) {
        if (o.mesh >= meshes.size() || meshes[o.mesh].positions.empty()) continue;
        const Aabb& b = meshes[o.mesh].bounds;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 local(corner & 1 ? b.max.x : b.min.x, corner & 2 ? b.max.y : b.min.y, corner & 4 ? b.max.z : b.min.z);
            const glm::dvec3 p(o.world * glm::dvec4(local, 1.0));
            min = glm::min(min, p);
            max = glm::max(max, p);
        }
    }
    if (min.x > max.x) min = max = glm::dvec3(0.0); // nothing placed
}

void computeBounds(Mesh& mesh) {
    const auto& p = mesh.positions;
    if (p.empty()) {
        mesh.bounds = Aabb{};
        mesh.sphere = Sphere{};
        return;
    }
    Aabb box{p[0], p[0]};
    for (const glm::vec3& v : p) {
        box.min = glm::min(box.min, v);
        box.max = glm::max(box.max, v);
    }
    mesh.bounds = box;

    // Ritter (1990): a start from two far-apart points, then grow for each point outside. Done in double.
    auto farthest = [&](const glm::dvec3& from) {
        size_t best = 0;
        double bestDistance = -1.0;
        for (size_t i = 0; i < p.size(); ++i) {
            const double d = glm::dot(glm::dvec3(p[i]) - from, glm::dvec3(p[i]) - from);
            if (d > bestDistance) bestDistance = d, best = i;
        }
        return glm::dvec3(p[best]);
    };
    const glm::dvec3 a = farthest(glm::dvec3(p[0]));
    const glm::dvec3 b = farthest(a);
    glm::dvec3 center = (a + b) * 0.5;
    double radius = glm::length(b - a) * 0.5;
    for (const glm::vec3& v : p) {
        const double d = glm::length(glm::dvec3(v) - center);
        if (d > radius) {
            const double grown = (radius + d) * 0.5;
            center += (glm::dvec3(v) - center) * ((grown - radius) / d);
            radius = grown;
        }
    }
    // Final exact pass against the float centre, rounded up, so that every float position is inside.
    const glm::vec3 c(center);
    double maxDistance = 0.0;
    for (const glm::vec3& v : p) maxDistance = std::max(maxDistance, glm::length(glm::dvec3(v) - glm::dvec3(c)));
    float r = float(maxDistance);
    if (double(r) < maxDistance) r = std::nextafter(r, std::numeric_limits<float>::infinity());
    mesh.sphere = Sphere{c, r};
}

void generateNormals(Mesh& mesh) {
    std::vector<glm::dvec3> sum(mesh.positions.size(), glm::dvec3(0.0));
    const size_t count = mesh.positions.size();
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
        if (i0 >= count || i1 >= count || i2 >= count) continue;
        const glm::dvec3 p0(mesh.positions[i0]), p1(mesh.positions[i1]), p2(mesh.positions[i2]);
        // The unnormalized cross product is twice the area along the normal: area weighting for free.
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
        if (!(glm::dot(n, n) > 0.0) || !std::isfinite(n.x + n.y + n.z)) continue; // degenerate
        sum[i0] += n;
        sum[i1] += n;
        sum[i2] += n;
    }
    mesh.normals.resize(count);
    for (size_t i = 0; i < count; ++i) {
        const double length = glm::length(sum[i]);
        mesh.normals[i] = length > 0.0 && std::isfinite(length) ? glm::vec3(sum[i] / length) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

void generateFlatNormals(Mesh& mesh) {
    const size_t count = mesh.positions.size();
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs, uvs1;
    std::vector<glm::vec4> colors;
    positions.reserve(mesh.indices.size());
    normals.reserve(mesh.indices.size());
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t c[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
        if (c[0] >= count || c[1] >= count || c[2] >= count) continue;
        const glm::dvec3 p0(mesh.positions[c[0]]), p1(mesh.positions[c[1]]), p2(mesh.positions[c[2]]);
        const glm::dvec3 n = glm::cross(p1 - p0, p2 - p0);
        const double length = glm::length(n);
        const glm::vec3 face = length > 0.0 && std::isfinite(length) ? glm::vec3(n / length) : glm::vec3(0.0f, 0.0f, 1.0f);
        for (uint32_t k : c) {
            positions.push_back(mesh.positions[k]);
            normals.push_back(face);
            if (!mesh.uvs.empty()) uvs.push_back(mesh.uvs[k]);
            if (!mesh.uvs1.empty()) uvs1.push_back(mesh.uvs1[k]);
            if (!mesh.colors.empty()) colors.push_back(mesh.colors[k]);
        }
    }
    mesh.positions = std::move(positions);
    mesh.normals = std::move(normals);
    mesh.uvs = std::move(uvs);
    mesh.uvs1 = std::move(uvs1);
    mesh.colors = std::move(colors);
    mesh.indices.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = uint32_t(i);
    mesh.lods.clear();
    mesh.poolVertices.reset();
}

} // namespace breach
