// Procedural thesis scenes: M meshes of varied shape and tessellation, N objects in a jittered volume.
#include "breach/assets/synthetic.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace breach {
namespace {

// splitmix64: tiny, portable, and the same sequence everywhere (std:: distributions are not).
struct Rng {
    uint64_t s;
    explicit Rng(uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
    uint64_t next() {
        uint64_t z = (s += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        return z ^ (z >> 31);
    }
    double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); } // [0,1)
    double range(double a, double b) { return a + (b - a) * uniform(); }
    uint32_t below(uint32_t n) { return uint32_t(uniform() * n); }
};

void addQuadGrid(Mesh& m, uint32_t cols, uint32_t rows) {
    // Indices for a (cols+1) x (rows+1) vertex grid already appended at base; counter-clockwise from outside.
    uint32_t stride = cols + 1;
    uint32_t base = uint32_t(m.positions.size()) - stride * (rows + 1);
    for (uint32_t r = 0; r < rows; ++r)
        for (uint32_t c = 0; c < cols; ++c) {
            uint32_t a = base + r * stride + c, b = a + 1, d = a + stride, e = d + 1;
            m.indices.insert(m.indices.end(), {a, d, b, b, d, e});
        }
}

// Surface of revolution / parametric surface sampled on a grid: f(u,v) -> position, normal.
template <class F>
void parametric(Mesh& m, uint32_t cols, uint32_t rows, F f) {
    for (uint32_t r = 0; r <= rows; ++r)
        for (uint32_t c = 0; c <= cols; ++c) {
            glm::vec3 p, n;
            f(float(c) / float(cols), float(r) / float(rows), p, n);
            m.positions.push_back(p);
            m.normals.push_back(n);
        }
    addQuadGrid(m, cols, rows);
}

void makeSphere(Mesh& m, uint32_t seg, uint32_t rings, float squash) {
    parametric(m, seg, rings, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        float th = u * glm::two_pi<float>(), ph = v * glm::pi<float>();
        glm::vec3 s(std::sin(ph) * std::cos(th), std::cos(ph), -std::sin(ph) * std::sin(th));
        p = glm::vec3(s.x, s.y * squash, s.z);
        n = glm::normalize(glm::vec3(s.x * squash, s.y, s.z * squash));
    });
}

void makeTorus(Mesh& m, uint32_t seg, uint32_t rings, float minor) {
    float major = 1.0f - minor;
    parametric(m, seg, rings, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        float th = u * glm::two_pi<float>(), ph = v * glm::two_pi<float>();
        glm::vec3 dir(std::cos(th), 0.0f, -std::sin(th));
        // -sin(ph): v grows downwards on the outside, as on the sphere, so the winding is counter-clockwise outside.
        n = glm::normalize(glm::vec3(dir.x * std::cos(ph), -std::sin(ph), dir.z * std::cos(ph)));
        p = dir * major + n * minor;
    });
}

void makeBox(Mesh& m, uint32_t div) {
    // Six subdivided faces (tessellation makes boxes cost as many triangles as the curved shapes).
    const glm::vec3 axes[6][3] = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
                                  {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
                                  {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}}};
    for (auto& f : axes)
        parametric(m, div, div, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
            n = f[0];
            // u along f[2], v along f[1]: f[1] x f[2] = normal, so faces wind counter-clockwise outside.
            p = (f[0] + f[2] * (u * 2 - 1) + f[1] * (v * 2 - 1)) * 0.7f;
        });
}

void makeCylinder(Mesh& m, uint32_t seg, uint32_t rows, float topRadius) {
    // Side only plus two fans; topRadius < 1 makes a truncated cone.
    float slope = 1.0f - topRadius; // radius change over height 2
    parametric(m, seg, rows, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        float th = u * glm::two_pi<float>();
        float rad = 1.0f - slope * (1.0f - v);
        glm::vec3 dir(std::cos(th), 0.0f, -std::sin(th));
        p = dir * rad * 0.8f + glm::vec3(0, 1.0f - 2.0f * v, 0) * 0.9f;
        n = glm::normalize(dir * 2.0f * 0.9f + glm::vec3(0, slope * 0.8f, 0));
    });
    for (int cap = 0; cap < 2; ++cap) {
        float y = cap ? -0.9f : 0.9f, rad = (cap ? 1.0f : topRadius) * 0.8f;
        glm::vec3 n(0, cap ? -1.0f : 1.0f, 0);
        uint32_t centre = uint32_t(m.positions.size());
        m.positions.push_back({0, y, 0});
        m.normals.push_back(n);
        for (uint32_t i = 0; i <= seg; ++i) {
            float th = float(i) / float(seg) * glm::two_pi<float>();
            m.positions.push_back({std::cos(th) * rad, y, -std::sin(th) * rad});
            m.normals.push_back(n);
        }
        for (uint32_t i = 0; i < seg; ++i) {
            uint32_t a = centre + 1 + i, b = a + 1;
            if (cap) m.indices.insert(m.indices.end(), {centre, b, a});
            else m.indices.insert(m.indices.end(), {centre, a, b});
        }
    }
}

// A bumpy sphere: the most vertices for its bounds, and not convex.
void makeBlob(Mesh& m, uint32_t seg, uint32_t rings, float freq, float amp) {
    parametric(m, seg, rings, [&](float u, float v, glm::vec3& p, glm::vec3& n) {
        float th = u * glm::two_pi<float>(), ph = v * glm::pi<float>();
        glm::vec3 s(std::sin(ph) * std::cos(th), std::cos(ph), -std::sin(ph) * std::sin(th));
        float r = 1.0f - amp + amp * std::sin(freq * th) * std::sin(freq * ph);
        p = s * r;
        n = s; // regenerated below from the actual surface
    });
}

Mesh makeMesh(uint32_t index, Rng& rng) {
    Mesh m;
    // Target between ~200 and ~3000 triangles, like the thesis's varied meshes.
    uint32_t target = 200 + rng.below(2800);
    uint32_t shape = index % 5;
    auto grid = [&](double aspect) {
        uint32_t rows = std::max<uint32_t>(3, uint32_t(std::sqrt(target / (2.0 * aspect))));
        uint32_t cols = std::max<uint32_t>(3, uint32_t(rows * aspect));
        return std::pair<uint32_t, uint32_t>(cols, rows);
    };
    switch (shape) {
    case 0: { auto [c, r] = grid(2.0); makeSphere(m, c, r, float(rng.range(0.6, 1.0))); m.name = "sphere"; break; }
    case 1: { auto [c, r] = grid(2.0); makeTorus(m, c, r, float(rng.range(0.15, 0.4))); m.name = "torus"; break; }
    case 2: { uint32_t d = std::max<uint32_t>(1, uint32_t(std::sqrt(target / 12.0))); makeBox(m, d); m.name = "box"; break; }
    case 3: { auto [c, r] = grid(4.0); makeCylinder(m, c, r, float(rng.range(0.2, 1.0))); m.name = "cylinder"; break; }
    default: {
        auto [c, r] = grid(2.0);
        makeBlob(m, c, r, float(2 + rng.below(5)), float(rng.range(0.08, 0.2)));
        m.name = "blob";
        break;
    }
    }
    if (shape == 4) {
        m.normals.clear();
        generateNormals(m);
    }
    m.name = "synthetic.meshes[" + std::to_string(index) + "]." + m.name;
    computeBounds(m);
    return m;
}

glm::vec3 hsv(float h, float s, float v) {
    glm::vec3 k = glm::clamp(glm::abs(glm::mod(glm::vec3(h * 6.0f) + glm::vec3(0, 4, 2), 6.0f) - 3.0f) - 1.0f,
                             0.0f, 1.0f);
    return v * glm::mix(glm::vec3(1.0f), k, s);
}

} // namespace

bool parseSyntheticSpec(const std::string& spec, SyntheticParams& out, std::string& why) {
    SyntheticParams p;
    bool haveObjects = false, haveMeshes = false;
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ',')) {
        size_t eq = item.find('=');
        if (eq == std::string::npos) {
            why = "'" + item + "' is not key=value";
            return false;
        }
        std::string key = item.substr(0, eq), val = item.substr(eq + 1);
        char* end = nullptr;
        errno = 0;
        unsigned long long v = std::strtoull(val.c_str(), &end, 10);
        if (val.empty() || *end != '\0' || val[0] == '-' || errno == ERANGE || v > 100000000ull) {
            why = key + ": '" + val + "' is not a whole number up to 100000000";
            return false;
        }
        if (key == "objects") { p.objects = uint32_t(v); haveObjects = true; }
        else if (key == "meshes") { p.meshes = uint32_t(v); haveMeshes = true; }
        else if (key == "seed") p.seed = uint32_t(v);
        else if (key == "lights") p.lights = uint32_t(v);
        else {
            why = "unknown key '" + key + "' (objects, meshes, seed, lights)";
            return false;
        }
    }
    if (!haveObjects || !haveMeshes) {
        why = "objects=N and meshes=M are required";
        return false;
    }
    if (p.objects == 0 || p.meshes == 0) {
        why = "objects and meshes must be at least 1";
        return false;
    }
    if (p.objects > 10000000 || p.meshes > 100000 || p.lights > 65536) {
        why = "at most 10000000 objects, 100000 meshes, 65536 lights";
        return false;
    }
    out = p;
    return true;
}

Scene makeSyntheticScene(const SyntheticParams& params) {
    Scene s;
    s.source = "synthetic:objects=" + std::to_string(params.objects) + ",meshes=" + std::to_string(params.meshes) +
               ",seed=" + std::to_string(params.seed) + ",lights=" + std::to_string(params.lights);
    Rng rng(params.seed);
    s.meshes.reserve(params.meshes);
    for (uint32_t i = 0; i < params.meshes; ++i) s.meshes.push_back(makeMesh(i, rng));

    const uint32_t kMaterials = 24;
    for (uint32_t i = 0; i < kMaterials; ++i) {
        Material mat;
        mat.name = "synthetic.materials[" + std::to_string(i) + "]";
        glm::vec3 c = hsv(float(i) / kMaterials, 0.7f, 0.9f);
        mat.baseColor = glm::vec4(glm::pow(c, glm::vec3(2.2f)), 1.0f); // sRGB-ish -> linear
        // Dielectrics (the glTF default would make them fully metallic), roughness 0.35..0.9 over the materials.
        mat.metallic = 0.0f;
        mat.roughness = 0.35f + 0.55f * float(i) / float(kMaterials - 1);
        s.materials.push_back(mat);
    }

    // Jittered lattice in a wide slab a few layers deep, 3 units apart (objects up to ~2 units across never
    // touch): seen from above at an angle it recedes into the distance, so frustum culling has work to do.
    uint32_t layers = std::max<uint32_t>(1, uint32_t(std::cbrt(double(params.objects)) / 4.0 + 0.5));
    uint32_t side = std::max<uint32_t>(1, uint32_t(std::ceil(std::sqrt(double(params.objects) / layers))));
    uint32_t sideY = std::max<uint32_t>(1, (params.objects + side * side - 1) / (side * side));
    const double spacing = 3.0;
    glm::dvec3 origin = -0.5 * spacing * glm::dvec3(side - 1, sideY - 1, side - 1);
    s.objects.reserve(params.objects);
    for (uint32_t i = 0; i < params.objects; ++i) {
        uint32_t x = i % side, z = (i / side) % side, y = i / (side * side);
        glm::dvec3 pos = origin + spacing * glm::dvec3(x, y, z) +
                         glm::dvec3(rng.range(-0.4, 0.4), rng.range(-0.4, 0.4), rng.range(-0.4, 0.4));
        glm::dvec3 axis = glm::normalize(glm::dvec3(rng.range(-1, 1), rng.range(-1, 1), rng.range(-1, 1)) +
                                         glm::dvec3(0, 1e-3, 0));
        double angle = rng.range(0.0, glm::two_pi<double>());
        double scale = rng.range(0.5, 1.0);
        Object o;
        o.mesh = rng.below(params.meshes);
        o.material = rng.below(kMaterials);
        o.name = "synthetic.objects[" + std::to_string(i) + "]";
        o.world = glm::scale(glm::rotate(glm::translate(glm::dmat4(1.0), pos), angle, axis), glm::dvec3(scale));
        s.objects.push_back(o);
    }

    // A suggested view (--camera gltf): from the front, above, looking across the slab.
    double width = spacing * side;
    Camera cam;
    cam.name = "synthetic.camera";
    cam.position = glm::dvec3(0.28 * width, 0.20 * width + spacing * sideY, 0.62 * width);
    glm::dvec3 target(-0.04 * width, 0.0, 0.02 * width);
    cam.forward = glm::normalize(target - cam.position);
    cam.up = glm::normalize(glm::cross(glm::cross(cam.forward, glm::dvec3(0, 1, 0)), cam.forward));
    cam.yfov = float(50.0 * 3.14159265358979 / 180.0);
    cam.znear = 0.05f;
    s.cameras.push_back(cam);

    Light sun;
    sun.name = "synthetic.sun";
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.4f, -0.8f, -0.45f));
    // lux: a white Lambert surface facing it reflects radiance 2.5; with point lights the scene is at dusk (a fifth
    // of that: the ambient follows the sun), so that what the lights add shows.
    sun.intensity = 2.5f * 3.14159265f * (params.lights ? 0.2f : 1.0f);
    sun.castShadows = true;
    s.lights.push_back(sun);
    double extent = width * 0.5;
    for (uint32_t i = 0; i < params.lights; ++i) {
        Light l;
        l.name = "synthetic.lights[" + std::to_string(i) + "]";
        l.type = LightType::Point;
        l.color = hsv(float(rng.uniform()), 0.6f, 1.0f);
        l.intensity = 20.0f;
        l.range = float(spacing * 4.0);
        l.castShadows = false;
        l.position = glm::dvec3(rng.range(-extent, extent), rng.range(-extent, extent) * sideY / side,
                                rng.range(-extent, extent));
        s.lights.push_back(l);
    }
    return s;
}

} // namespace breach
