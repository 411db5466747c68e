// A camera made ready for rendering: eye in double, rotation-only view and reversed-Z projection in float,
// and the frustum in camera-relative world space (the space every renderer draws in, so far-away scenes keep
// their precision: world translations are made relative to the eye in double before they become float).
#pragma once

#include "breach/scene/scene.h"

#include <array>
#include <string>

namespace breach {

struct Plane {
    glm::dvec3 n{0.0};  // inside: dot(n, p) + d >= 0; |n| = 1
    double d = 0.0;
};

struct View {
    glm::dvec3 eye{0.0};
    glm::dmat4 rotation{1.0};     // world -> view, rotation only (translation by -eye is applied per object)
    glm::dmat4 projection{1.0};   // reversed-Z, depth 1 at znear, 0 at zfar or infinity (glClipControl ZERO_TO_ONE)
    glm::mat4 viewProj{1.0f};     // float(projection * rotation), for camera-relative positions
    std::array<Plane, 6> planes;  // camera-relative world space; unused planes have n = 0
    int planeCount = 0;
    uint32_t width = 1, height = 1;
    float yfov = 0.7853982f, znear = 0.1f, zfar = 0.0f;
};

// Reversed-Z perspective; zfar <= 0 gives an infinite far plane.
glm::dmat4 reversedZPerspective(double yfov, double aspect, double znear, double zfar);

View makeView(const glm::dvec3& eye, const glm::dvec3& target, const glm::dvec3& up, float yfov, uint32_t width,
              uint32_t height, float znear = 0.0f, float zfar = 0.0f);
View makeView(const Camera& cam, uint32_t width, uint32_t height);

// The same camera (eye, orientation, yfov, near and far) seen through a viewport of another size.
View resizeView(const View& view, uint32_t width, uint32_t height);

// "auto": frames the scene's world bounds from +Z, looking at their centre, with yfov (radians).
View makeAutoView(const Scene& scene, uint32_t width, uint32_t height, float yfov);

// Parses the --camera argument: "auto", "gltf", or "eye=x,y,z,target=x,y,z[,yfov=DEG]". false + why on error.
bool makeViewFromArgument(const std::string& arg, const Scene& scene, uint32_t width, uint32_t height, View& out,
                          std::string& why);

// Conservative sphere-in-frustum test in camera-relative space (double). This is the CPU reference the GPU
// cull shader is checked against.
bool sphereInFrustum(const View& view, const glm::dvec3& centerRel, double radius);

// World-space bounding sphere of a mesh instance: centre transformed, radius scaled by the largest axis scale.
void worldSphere(const Mesh& mesh, const glm::dmat4& world, glm::dvec3& center, double& radius);

} // namespace breach
