// GPU frustum culling (glsl/cull_common.glsl) measured against an exact box-in-frustum oracle (cull_exact.h):
// over random object/frustum pairs and generated hard cases, near the origin and 10^7 units from it, the GPU
// never culls a box that meets the frustum (zero false negatives), and the boxes it keeps although they are
// outside (false positives) stay below a measured bound. The CPU double sphere-then-box reference
// (render/cull_reference.h) is measured the same way, and the GPU is still checked against it (zero false
// negatives). The oracle itself is checked first, on cases with known answers and against a second, independent
// exact method (separating axes).
#include "cull_exact.h"
#include "gl_test.h"

#include "breach/render/cull_reference.h"
#include "breach/render/frame_loop.h"
#include "breach/render/indirect_renderer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <random>

using namespace breach;
using namespace breach::test;

namespace {

using Rng = std::mt19937_64;

Mesh boxMesh(glm::vec3 lo, glm::vec3 hi, const char* name) {
    Mesh m;
    m.name = name;
    for (int i = 0; i < 8; ++i)
        m.positions.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    const uint32_t f[] = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                          2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    m.indices.assign(std::begin(f), std::end(f));
    generateNormals(m);
    computeBounds(m);
    return m;
}

// Mesh 0 is the unit box [-1, 1]^3 (a world matrix's columns are then its half edges), mesh 1 a box whose
// bounding sphere is far from its AABB.
constexpr uint32_t kUnitBox = 0;
Scene sceneWithBoxMeshes() {
    Scene s;
    s.meshes.push_back(boxMesh({-1, -1, -1}, {1, 1, 1}, "unit box"));
    s.meshes.push_back(boxMesh({3, -0.2f, 0.5f}, {9, 0.3f, 0.7f}, "off-centre sliver"));
    s.materials.push_back(Material{});
    return s;
}

double uni(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
glm::dvec3 uni3(Rng& rng, double lo, double hi) { return {uni(rng, lo, hi), uni(rng, lo, hi), uni(rng, lo, hi)}; }
double pow10(Rng& rng, double lo, double hi) { return std::pow(10.0, uni(rng, lo, hi)); }

glm::dmat3 diag(const glm::dvec3& d) { return glm::dmat3(d.x, 0, 0, 0, d.y, 0, 0, 0, d.z); }

glm::dmat3 randomRotation(Rng& rng) {
    std::normal_distribution<double> g;
    glm::dvec4 q(g(rng), g(rng), g(rng), g(rng));
    q /= glm::length(q) + 1e-300;
    double w = q.x, x = q.y, y = q.z, z = q.w;
    return glm::transpose(glm::dmat3(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                                     2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                                     2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)));
}

// Half-edge vectors (columns) of a box of about `size`: uniform, non-uniform, mirrored, sheared, 1000:1, flat or
// a point.
glm::dmat3 randomShape(Rng& rng, double size) {
    double k = uni(rng, 0, 1);
    glm::dmat3 r = randomRotation(rng);
    glm::dvec3 s(size);
    if (k < 0.35) return r * size;
    if (k < 0.55) s *= uni3(rng, 0.05, 1.0);                                  // non-uniform
    else if (k < 0.65) s.x = -s.x;                                            // mirrored
    else if (k < 0.80) return r * diag(s * uni3(rng, 0.1, 1.0)) * randomRotation(rng); // sheared
    else if (k < 0.92) s[int(uni(rng, 0, 2.999))] *= 1e-3;                    // 1000:1
    else if (k < 0.97) s[int(uni(rng, 0, 2.999))] = 0.0;                      // flat
    else s = glm::dvec3(0.0);                                                 // a point
    return r * diag(s);
}

glm::dmat4 affine(const glm::dmat3& lin, const glm::dvec3& t) {
    glm::dmat4 w(lin);
    w[3] = glm::dvec4(t, 1.0);
    return w;
}

// A view's frustum in camera space (looking down -z): |x| <= tx (-z), |y| <= ty (-z), zn <= -z (<= zf if zf > 0).
struct CameraFrame {
    glm::dmat3 toWorld;
    double tx, ty, zn, zf;
};
CameraFrame cameraFrame(const View& v) {
    CameraFrame f;
    f.toWorld = glm::transpose(glm::dmat3(v.rotation));
    f.ty = std::tan(double(v.yfov) * 0.5);
    f.tx = f.ty * double(v.width) / double(v.height);
    f.zn = double(v.znear);
    f.zf = v.zfar > v.znear ? double(v.zfar) : 0.0;
    return f;
}
// Outward unit normals of the frustum faces in camera space: 0 left, 1 right, 2 bottom, 3 top, 4 near, 5 far.
glm::dvec3 outward(const CameraFrame& f, int face) {
    switch (face) {
    case 0: return glm::normalize(glm::dvec3(-1, 0, f.tx));
    case 1: return glm::normalize(glm::dvec3(1, 0, f.tx));
    case 2: return glm::normalize(glm::dvec3(0, -1, f.ty));
    case 3: return glm::normalize(glm::dvec3(0, 1, f.ty));
    case 4: return {0, 0, 1};
    default: return {0, 0, -1};
    }
}
// A depth (-z) in the frustum, spread logarithmically from the near plane to the far plane (or 10^3 znear).
double randomDepth(Rng& rng, const CameraFrame& f) {
    double top = f.zf > 0 ? f.zf : f.zn * 1e3;
    return f.zn * std::pow(top / f.zn, uni(rng, 0, 1));
}
// A point on a face of the frustum.
glm::dvec3 facePoint(Rng& rng, const CameraFrame& f, int face) {
    double z = face == 4 ? f.zn : face == 5 ? f.zf : randomDepth(rng, f);
    double x = uni(rng, -1, 1) * f.tx * z, y = uni(rng, -1, 1) * f.ty * z;
    if (face == 0 || face == 1) x = (face == 0 ? -1 : 1) * f.tx * z;
    if (face == 2 || face == 3) y = (face == 2 ? -1 : 1) * f.ty * z;
    return {x, y, -z};
}
int randomFace(Rng& rng, const CameraFrame& f) { return int(uni(rng, 0, f.zf > 0 ? 5.999 : 4.999)); }

double circumradius(const glm::dmat3& m) {
    return std::sqrt(glm::dot(m[0], m[0]) + glm::dot(m[1], m[1]) + glm::dot(m[2], m[2]));
}

// The hard cases, each placed against one view's frustum (the unit box with a camera-space shape and centre).
enum Kind { kNearPlane, kFarPlane, kEnclosesEye, kTiny, kHuge, kSlab, kEdge, kCorner, kKinds };
const char* const kKindNames[kKinds] = {"crossing the near plane", "crossing the far plane (or far away)",
                                        "enclosing the camera", "tiny (1e-6) at a face",
                                        "huge (1e6)", "1000:1 slab at a face",
                                        "grazing a frustum edge", "grazing a frustum corner"};

glm::dmat4 hardCase(Rng& rng, const View& v, Kind kind) {
    const CameraFrame f = cameraFrame(v);
    glm::dmat3 shape;
    glm::dvec3 p;
    switch (kind) {
    case kNearPlane: {
        double size = f.zn * pow10(rng, -2, 0.5);
        double z = f.zn + size * uni(rng, -2, 2);
        shape = randomShape(rng, size);
        p = {uni(rng, -1.3, 1.3) * f.tx * std::max(z, f.zn), uni(rng, -1.3, 1.3) * f.ty * std::max(z, f.zn), -z};
        break;
    }
    case kFarPlane: {
        double z = f.zf > 0 ? f.zf : pow10(rng, 3, 6);
        double size = z * pow10(rng, -4, -1);
        if (f.zf > 0) z += size * uni(rng, -2, 2);
        shape = randomShape(rng, size);
        p = {uni(rng, -1.3, 1.3) * f.tx * z, uni(rng, -1.3, 1.3) * f.ty * z, -z};
        break;
    }
    case kEnclosesEye: { // the eye is the point u0 of the box, whatever its shape: some reach past the near plane
        shape = randomShape(rng, f.zn * pow10(rng, -1.5, 3));
        p = -(shape * uni3(rng, -0.95, 0.95));
        break;
    }
    case kTiny: {
        int face = randomFace(rng, f);
        double size = 1e-6 * pow10(rng, -0.5, 0.5);
        shape = randomShape(rng, size);
        p = facePoint(rng, f, face) + outward(f, face) * (size * uni(rng, -3, 3));
        break;
    }
    case kHuge: {
        double size = 1e6 * pow10(rng, -0.3, 0.3);
        shape = randomShape(rng, size);
        if (uni(rng, 0, 1) < 0.5) { // one face near a frustum plane
            int face = randomFace(rng, f);
            p = facePoint(rng, f, face) + outward(f, face) * (circumradius(shape) * uni(rng, -1, 1.5));
        } else {
            glm::dvec3 d = uni3(rng, -1, 1);
            p = glm::normalize(d + glm::dvec3(1e-9)) * (size * pow10(rng, -0.3, 0.6));
        }
        break;
    }
    case kSlab: {
        int face = randomFace(rng, f);
        glm::dvec3 n = outward(f, face), q = facePoint(rng, f, face);
        double size = std::max(f.zn, -q.z) * pow10(rng, -2, 0);
        if (uni(rng, 0, 1) < 0.5) { // parallel to the face, its flat side a fraction of its thickness from it
            glm::dvec3 t1 =
                glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
            glm::dvec3 t2 = glm::cross(n, t1);
            double a = uni(rng, 0, 6.283);
            glm::dvec3 e1 = std::cos(a) * t1 + std::sin(a) * t2, e2 = glm::cross(n, e1);
            shape = glm::dmat3(e1 * size * uni(rng, 0.2, 1), e2 * size * uni(rng, 0.2, 1), n * (size * 1e-3));
            p = q + n * (size * 1e-3 * uni(rng, -3, 3));
        } else {
            glm::dvec3 s(size);
            s[int(uni(rng, 0, 2.999))] *= 1e-3;
            shape = randomRotation(rng) * diag(s);
            p = q + n * (size * uni(rng, -1.5, 1.5));
        }
        break;
    }
    case kEdge:
    case kCorner: {
        // Edges: the four lateral ones (side x side) and, with two faces each, the near and far rectangles'.
        int faces[3];
        int nf = kind == kEdge ? 2 : 3;
        int sx = uni(rng, 0, 1) < 0.5 ? 0 : 1, sy = uni(rng, 0, 1) < 0.5 ? 2 : 3;
        int cap = (f.zf > 0 && uni(rng, 0, 1) < 0.5) ? 5 : 4;
        double z;
        if (kind == kCorner) {
            faces[0] = sx, faces[1] = sy, faces[2] = cap;
            z = cap == 4 ? f.zn : f.zf;
        } else {
            int which = int(uni(rng, 0, 2.999)); // 0 lateral, 1 cap x-edge, 2 cap y-edge
            faces[0] = which == 2 ? sy : sx;
            faces[1] = which == 0 ? sy : cap;
            z = which == 0 ? randomDepth(rng, f) : cap == 4 ? f.zn : f.zf;
        }
        glm::dvec3 q(uni(rng, -1, 1) * f.tx * z, uni(rng, -1, 1) * f.ty * z, -z), w(0.0);
        for (int i = 0; i < nf; ++i) {
            if (faces[i] <= 1) q.x = (faces[i] == 0 ? -1 : 1) * f.tx * z;
            if (faces[i] == 2 || faces[i] == 3) q.y = (faces[i] == 2 ? -1 : 1) * f.ty * z;
            w += outward(f, faces[i]);
        }
        shape = randomShape(rng, z * pow10(rng, -3, -0.5));
        p = q + glm::normalize(w) * (circumradius(shape) * uni(rng, 0.05, 1.3));
        break;
    }
    default: break;
    }
    return affine(f.toWorld * shape, v.eye + f.toWorld * p);
}

// Objects scattered around origin, with every kind of transform the renderer must not misjudge.
glm::dmat4 randomObject(Rng& rng, const glm::dvec3& origin) {
    glm::dmat3 shape = randomShape(rng, pow10(rng, -3, 2));
    return affine(shape, origin + uni3(rng, -300, 300));
}

// Random cameras near origin: fov 20..120 degrees, aspect 0.25..4, znear 1e-3..1, any roll; half of them with a
// finite far plane 3..500 units beyond the near one (inside the object cloud).
View randomView(Rng& rng, const glm::dvec3& origin) {
    glm::dvec3 eye = origin + uni3(rng, -60, 60);
    glm::dvec3 dir = uni3(rng, -1, 1), up = uni3(rng, -1, 1);
    float fov = float((20 + 100 * uni(rng, 0, 1)) * M_PI / 180);
    uint32_t w = 16 + uint32_t(uni(rng, 0, 48)), h = 16 + uint32_t(uni(rng, 0, 48));
    float znear = float(pow10(rng, -3, 0));
    float zfar = uni(rng, 0, 1) < 0.5 ? znear + float(pow10(rng, 0.5, 2.7)) : 0.0f;
    return makeView(eye, eye + dir, up, fov, w, h, znear, zfar);
}

double distanceToFrustum(const View& v, const glm::dvec3& rel) { // worst plane violation, > 0 outside
    double worst = -1e300;
    for (int i = 0; i < v.planeCount; ++i)
        worst = std::max(worst, -(glm::dot(v.planes[size_t(i)].n, rel) + v.planes[size_t(i)].d));
    return worst;
}

// Half diagonal (Frobenius norm of M) of the box world * mesh.bounds.
double boxScale(const Mesh& mesh, const glm::dmat4& world) {
    glm::dmat3 l(world);
    glm::dvec3 h = 0.5 * glm::dvec3(mesh.bounds.extent());
    return circumradius(glm::dmat3(l[0] * h.x, l[1] * h.y, l[2] * h.z));
}

// A false negative is a box the GPU culls that meets the frustum shrunk by this much: 100 times the oracle's
// relative tolerance (1e-12) on its terms (distance from the eye, box size, near distance; the far plane's own
// term only matters for boxes as far away), so boxes that merely touch a face (points and flat boxes placed on it,
// within rounding) are not counted.
double fnTolerance(const View& v, const Mesh& mesh, const glm::dmat4& world) {
    glm::dvec3 c = glm::dvec3(world * glm::dvec4(glm::dvec3(mesh.bounds.center()), 1.0)) - v.eye;
    return 1e-10 * (glm::length(c) + boxScale(mesh, world) + double(v.znear));
}

// How deep in the frustum a box the GPU culled is (the largest shrink of the frustum it still meets), and whether
// its transform is sheared (columns not orthogonal): for failure messages.
std::string describeMiss(const View& v, const Mesh& mesh, const glm::dmat4& world) {
    double lo = 0, hi = 1;
    while (hi < 1e12 && boxIntersectsFrustum(v, mesh, world, -hi)) hi *= 2;
    for (int it = 0; it < 60; ++it) {
        double m = 0.5 * (lo + hi);
        (boxIntersectsFrustum(v, mesh, world, -m) ? lo : hi) = m;
    }
    glm::dmat3 l(world);
    double shear = 0;
    for (int j = 0; j < 3; ++j) {
        double a = glm::length(l[j]), b = glm::length(l[(j + 1) % 3]);
        if (a > 0 && b > 0) shear = std::max(shear, std::abs(glm::dot(l[j], l[(j + 1) % 3])) / (a * b));
    }
    glm::dvec3 c = glm::dvec3(world * glm::dvec4(glm::dvec3(mesh.bounds.center()), 1.0)) - v.eye;
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "%.3g units inside, box %.3g units from the eye, half diagonal %.3g, column cosine %.3g",
                  lo, glm::length(c), boxScale(mesh, world), shear);
    return buf;
}

// Objects the GPU cull pass keeps for view v: one frame of scene update (the anchor follows v's eye, as the
// frame loop does) and a cull, no draw.
std::vector<uint8_t> gpuKept(IndirectRenderer& r, World& world, ViewGpu& gv, AnchorTracker& anchor, uint64_t frame,
                             const View& v) {
    FrameStats stats;
    FrameContext ctx;
    ctx.frame = frame;
    ctx.anchor = anchor.follow(v.eye);
    r.updateScene(world, ctx, stats);
    world.clearChanges();
    gv.setView(v);
    r.cull(world, gv, stats);
    std::vector<uint8_t> kept(world.scene().objects.size(), 0);
    for (const gpu::DrawCommand& cmd : r.dumpCommands(gv).commands)
        if (cmd.instanceCount && cmd.baseInstance < kept.size()) kept[cmd.baseInstance] = 1;
    r.collectLateCounters(gv, true);
    return kept;
}

struct Tally {
    uint64_t pairs = 0, inside = 0; // inside: the oracle's verdict
    uint64_t gpuFN = 0, gpuFP = 0, refFN = 0, refFP = 0, gpuVsRefFN = 0, gpuVsRefFP = 0;
    uint64_t outside() const { return pairs - inside; }
    double gpuFPRate() const { return double(gpuFP) / double(std::max<uint64_t>(1, outside())); }
    double refFPRate() const { return double(refFP) / double(std::max<uint64_t>(1, outside())); }
    void add(bool exact, bool deep, bool ref, bool gpu) {
        ++pairs;
        inside += exact;
        gpuFN += deep && !gpu;
        gpuFP += !exact && gpu;
        refFN += deep && !ref;
        refFP += !exact && ref;
        gpuVsRefFN += ref && !gpu;
        gpuVsRefFP += !ref && gpu;
    }
};

struct Sweep {
    Tally all, scattered, hard, kinds[kKinds];
    double gpuSeconds = 0, cpuSeconds = 0;
};

// `views` random cameras around origin over one scene of `scattered` objects (around origin, every kind of
// transform) and `hard` slots that, before each view's cull, are moved (World::setTransform, as an editor or a
// physics step would) to hard cases placed against that view, the kinds in turn. Every object is culled from
// every view on the GPU (scene update, cull, command read-back; no draw) and judged by the exact oracle and the
// double reference.
Sweep runSweep(uint64_t seed, const glm::dvec3& origin, int views, uint32_t scattered, uint32_t hard) {
    Rng rng(seed);
    Scene scene = sceneWithBoxMeshes();
    for (uint32_t i = 0; i < scattered; ++i) scene.objects.push_back(Object{"", i % 2, 0, randomObject(rng, origin)});
    for (uint32_t k = 0; k < hard; ++k) scene.objects.push_back(Object{"", kUnitBox, 0, glm::dmat4(1.0)});
    Sweep sw;
    World world(scene);
    IndirectRenderer r;
    RenderOptions o;
    o.path = DrawPath::Mdic;
    std::string why;
    bool ok = r.init(world, o, why);
    EXPECT_TRUE(ok) << why;
    if (!ok) return sw;
    ViewGpu gv("cull");
    AnchorTracker anchor;
    int reported = 0;
    for (int vi = 0; vi < views; ++vi) {
        const View v = randomView(rng, origin);
        auto t0 = std::chrono::steady_clock::now();
        for (uint32_t k = 0; k < hard; ++k) world.setTransform(scattered + k, hardCase(rng, v, Kind(k % kKinds)));
        auto t1 = std::chrono::steady_clock::now();
        std::vector<uint8_t> kept = gpuKept(r, world, gv, anchor, uint64_t(vi), v);
        auto t2 = std::chrono::steady_clock::now();
        for (uint32_t i = 0; i < world.objectCount(); ++i) {
            const glm::dmat4 w = world.transform(i);
            const Mesh& mesh = scene.meshes[scene.objects[i].mesh];
            // A box that only touches the frustum (within the oracle's own tolerance: a point on a face, say)
            // counts as inside for false positives and is not a false negative when culled.
            bool exact = boxIntersectsFrustum(v, mesh, w);
            bool deep = exact && boxIntersectsFrustum(v, mesh, w, -fnTolerance(v, mesh, w));
            bool ref = objectInFrustum(v, mesh, w);
            bool gpu = kept[i] != 0;
            sw.all.add(exact, deep, ref, gpu);
            const bool isHard = i >= scattered;
            (isHard ? sw.hard : sw.scattered).add(exact, deep, ref, gpu);
            if (isHard) sw.kinds[(i - scattered) % kKinds].add(exact, deep, ref, gpu);
            if (deep && !gpu && reported++ < 8)
                ADD_FAILURE() << "view " << vi << " object " << i << " ("
                              << (isHard ? kKindNames[(i - scattered) % kKinds] : "scattered")
                              << ") meets the frustum but the GPU culled it; the double reference "
                              << (ref ? "keeps" : "culls") << " it; " << describeMiss(v, mesh, w) << ", eye "
                              << glm::length(v.eye - anchor.anchor()) << " from the anchor";
        }
        sw.cpuSeconds += std::chrono::duration<double>(t1 - t0).count() +
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - t2).count();
        sw.gpuSeconds += std::chrono::duration<double>(t2 - t1).count();
    }
    return sw;
}

void print(const char* where, const Sweep& s) {
    auto line = [&](const char* what, const Tally& t) {
        std::printf("cull exact %s, %s: %llu pairs, %llu inside; GPU FN %llu, FP %llu (%.4f%% of outside); "
                    "double sphere-then-box FN %llu, FP %llu (%.4f%%); GPU vs double FN %llu, GPU keeps %llu the "
                    "double culls\n",
                    where, what, (unsigned long long)t.pairs, (unsigned long long)t.inside,
                    (unsigned long long)t.gpuFN, (unsigned long long)t.gpuFP, 100 * t.gpuFPRate(),
                    (unsigned long long)t.refFN, (unsigned long long)t.refFP, 100 * t.refFPRate(),
                    (unsigned long long)t.gpuVsRefFN, (unsigned long long)t.gpuVsRefFP);
    };
    line("all", s.all);
    line("scattered", s.scattered);
    line("hard cases", s.hard);
    for (int k = 0; k < kKinds; ++k) line(kKindNames[k], s.kinds[k]);
    std::printf("cull exact %s: GPU update+cull+readback %.2f s, CPU hard cases+oracle+reference %.2f s\n", where,
                s.gpuSeconds, s.cpuSeconds);
}

void expectNoFalseNegatives(const Sweep& s) {
    EXPECT_GE(s.all.pairs, 2000000u);
    EXPECT_EQ(s.all.gpuFN, 0u) << "the GPU culled boxes that meet the frustum";
    EXPECT_EQ(s.all.refFN, 0u) << "the double reference culled boxes that meet the frustum";
    EXPECT_EQ(s.all.gpuVsRefFN, 0u) << "the GPU culled boxes the double reference keeps";
    for (int k = 0; k < kKinds; ++k) EXPECT_GT(s.kinds[k].pairs, 0u) << kKindNames[k];
}


struct Known {
    const char* what;
    glm::dmat4 world; // relative to the eye
    bool meets;
    bool conservativeKeep = false; // outside, but the per-plane tests keep it
};

// Camera at the eye looking down -Z, 90 degrees, square, znear 0.1 (far 100 if finite): inside is
// |x| <= -z, |y| <= -z, 0.1 <= -z (<= 100).
View knownView(const glm::dvec3& eye, bool finite) {
    return makeView(eye, eye + glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), float(M_PI / 2), 64, 64, 0.1f,
                    finite ? 100.0f : 0.0f);
}

std::vector<Known> knownCases(bool finite) {
    std::vector<Known> k;
    auto box = [](glm::dvec3 c, glm::dvec3 e0, glm::dvec3 e1, glm::dvec3 e2) {
        return affine(glm::dmat3(e0, e1, e2), c);
    };
    // Just inside / just outside each face: a box with a face parallel to it, 1e-6 units (1e-5 relative at the
    // near plane) on either side.
    const glm::dvec3 faceCentre[6] = {{-10, 0, -10}, {10, 0, -10}, {0, -10, -10},
                                      {0, 10, -10},  {0, 0, -0.1},  {0, 0, -100}};
    const glm::dvec3 out[6] = {glm::normalize(glm::dvec3(-1, 0, 1)), glm::normalize(glm::dvec3(1, 0, 1)),
                               glm::normalize(glm::dvec3(0, -1, 1)), glm::normalize(glm::dvec3(0, 1, 1)),
                               {0, 0, 1}, {0, 0, -1}};
    static const char* const names[6][2] = {
        {"just inside the left plane", "just outside the left plane"},
        {"just inside the right plane", "just outside the right plane"},
        {"just inside the bottom plane", "just outside the bottom plane"},
        {"just inside the top plane", "just outside the top plane"},
        {"just inside the near plane", "just outside the near plane"},
        {"just inside the far plane", "just outside the far plane"}};
    for (int f = 0; f < (finite ? 6 : 5); ++f) {
        glm::dvec3 n = out[f];
        glm::dvec3 t1 = glm::normalize(glm::cross(n, f == 2 || f == 3 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
        glm::dvec3 t2 = glm::cross(n, t1);
        double h = f == 4 ? 0.01 : 1.0;
        for (int side = 0; side < 2; ++side) {
            double gap = side ? 1e-6 : -1e-6; // of the box's inner face, outward
            k.push_back({names[f][side], box(faceCentre[f] + n * (h + gap), n * h, t1 * h, t2 * h), side == 0});
        }
    }
    // The classic conservative case: near the top-left lateral edge at depth 10, a thin square turned 45 degrees
    // about z (half diagonal r, centre 1 + 1 units outside both planes) straddles both planes but misses the
    // frustum when r < ~2.
    auto diamond = [&](double r) {
        return box({-11, 11, -10}, {r / 2, r / 2, 0}, {-r / 2, r / 2, 0}, {0, 0, 0.01});
    };
    k.push_back({"diamond near the top-left edge, misses it", diamond(1.5), false, true});
    k.push_back({"diamond near the top-left edge, reaches in", diamond(2.5), true});
    // The same at the near plane's top-right corner (right, top and near planes): a cube with a face turned to
    // w, the sum of the three outward normals. The frustum lies behind the plane through the corner normal to w,
    // so the cube misses it once its face is past the corner (centre more than h along w), while it still
    // reaches across each plane on its own (h (1 + tan(angle to w)) > 1.1 h for every one of them).
    {
        glm::dvec3 corner(0.1, 0.1, -0.1);
        glm::dvec3 w = glm::normalize(out[1] + out[3] + out[4]);
        glm::dvec3 e1 = glm::normalize(glm::cross(w, glm::dvec3(0, 0, 1))), e2 = glm::cross(w, e1);
        double h = 0.01;
        glm::dmat3 cube(e1 * h, e2 * h, w * h);
        k.push_back({"cube facing the near top-right corner, just past it", affine(cube, corner + w * (1.1 * h)), false,
                     true});
        k.push_back({"cube facing the near top-right corner, over it", affine(cube, corner + w * (0.5 * h)), true});
    }
    // Points and flat boxes on, beside and behind the frustum.
    k.push_back({"point on the top-left edge", affine(glm::dmat3(0.0), {-10, 10, -10}), true});
    k.push_back({"point 1e-6 off the top-left edge", affine(glm::dmat3(0.0), {-10 - 1e-6, 10 + 1e-6, -10}), false});
    k.push_back({"point in view", affine(glm::dmat3(0.0), {0, 0, -3}), true});
    k.push_back({"point behind", affine(glm::dmat3(0.0), {0, 0, 3}), false});
    k.push_back({"point at the eye", affine(glm::dmat3(0.0), {0, 0, 0}), false});
    k.push_back({"flat square facing the camera", box({0, 0, -5}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}), true});
    k.push_back({"flat square edge-on beside the view", box({-12.5, 0, -10}, {1, 0, 0}, {0, 0, 1}, {0, 0, 0}), false});
    k.push_back({"segment crossing the view", box({0, 2, -5}, {100, 0, 0}, {0, 0, 0}, {0, 0, 0}), true});
    k.push_back({"segment passing the corner", box({-10.2, 10.2, -10}, {1, 1, 0}, {0, 0, 0}, {0, 0, 0}), false, true});
    // Around the camera, behind it, far along the axis.
    k.push_back({"small box around the eye, short of the near plane", affine(glm::dmat3(0.05), {0, 0, 0}), false});
    k.push_back({"box around the eye, past the near plane", affine(glm::dmat3(0.2), {0, 0, 0}), true});
    k.push_back({"enormous box around the camera", affine(glm::dmat3(1e6), {3, -2, 1}), true});
    k.push_back({"wholly behind the camera", affine(glm::dmat3(1.0), {0, 0, 5}), false});
    k.push_back({"behind, inside the side planes' mirror image", affine(glm::dmat3(1.0), {0, 0, 50}), false});
    k.push_back({"far along the view axis", affine(glm::dmat3(10.0), {0, 0, -1e6}), !finite});
    k.push_back({"just beyond 100, along the axis", affine(glm::dmat3(1.0), {0, 0, -101.5}), !finite});
    // Transforms.
    k.push_back({"mirrored, in view", affine(diag(glm::dvec3(-1, 1, 1)), {1, 0, -5}), true});
    // x - z over the box is -3 + u0 + 3.5 u2 (meets) and -3 + u0 + 1.5 u2 (outside the left plane).
    k.push_back({"sheared, leaning into the view", box({-13, 0, -10}, {1, 0, 0}, {0, 0.1, 0}, {2.5, 0, -1}), true});
    k.push_back({"sheared, along the left plane outside", box({-13, 0, -10}, {1, 0, 0}, {0, 0.1, 0}, {2.5, 0, 1}),
                 false, true});
    k.push_back({"flattened 1000:1, edge-on", affine(diag(glm::dvec3(1000, 0.001, 1)), {0, 0, -8}), true});
    k.push_back({"tiny, in view", affine(glm::dmat3(1e-6), {0.1, 0.1, -3}), true});
    k.push_back({"tiny, 1e-5 beyond the right plane", affine(glm::dmat3(1e-6), {3 + 1.2e-5, 0, -3}), false});
    return k;
}


// Known answers for the oracle, near the origin and (eye exactly representable, so the cases' offsets from it stay
// exact where they are exact numbers) 10^7 units from it.
void checkKnownAnswers(const glm::dvec3& eye) {
    Mesh unit = boxMesh({-1, -1, -1}, {1, 1, 1}, "unit box");
    for (bool finite : {false, true}) {
        View v = knownView(eye, finite);
        ASSERT_EQ(v.planeCount, finite ? 6 : 5);
        for (const Known& k : knownCases(finite)) {
            SCOPED_TRACE(std::string(k.what) + (finite ? ", far plane at 100" : ", infinite far plane"));
            glm::dmat4 w = k.world;
            w[3] += glm::dvec4(eye, 0.0);
            glm::dvec3 at;
            EXPECT_EQ(boxIntersectsFrustum(v, unit, w, 0.0, &at), k.meets);
            double sep = boxFrustumSeparation(v, unit, w);
            if (k.meets) {
                EXPECT_LE(sep, 1e-9) << "separating axes";
                EXPECT_LE(distanceToFrustum(v, at), 1e-11 * (1 + glm::length(at) + circumradius(glm::dmat3(w))))
                    << "witness outside";
            } else {
                EXPECT_GT(sep, 0.0) << "separating axes";
            }
            if (k.conservativeKeep || k.meets) {
                EXPECT_TRUE(objectInFrustum(v, unit, w)) << "the sphere-then-box test keeps it";
            }
        }
    }
}

// The oracle against the separating-axis test, on the sweeps' kinds of pairs: where the frustum shrunk by eps
// meets the box, no axis may separate them; where the frustum grown by eps misses it, an axis must. Pairs within
// eps of touching are left out (counted; eps is the sweeps' false-negative tolerance). Witnesses lie in the
// shrunk frustum.
void checkAgainstSeparatingAxes(const glm::dvec3& origin, uint64_t seed) {
    Rng rng(seed);
    Scene s = sceneWithBoxMeshes();
    uint64_t pairs = 0, inside = 0, boundary = 0, failures = 0;
    for (int vi = 0; vi < 2000; ++vi) {
        View v = randomView(rng, origin);
        for (int k = 0; k < 100; ++k) {
            uint32_t mesh = k < 20 ? uint32_t(k % 2) : kUnitBox;
            glm::dmat4 w = k < 20 ? randomObject(rng, origin) : hardCase(rng, v, Kind(k % kKinds));
            const Mesh& m = s.meshes[mesh];
            double eps = fnTolerance(v, m, w);
            glm::dvec3 at;
            bool shrunk = boxIntersectsFrustum(v, m, w, -eps, &at), grown = boxIntersectsFrustum(v, m, w, eps);
            double sep = boxFrustumSeparation(v, m, w);
            ++pairs;
            inside += shrunk;
            boundary += grown && !shrunk;
            bool bad = false;
            if (shrunk) {
                bad |= sep > 0.0;
                bad |= distanceToFrustum(v, at) > -0.5 * eps;
            }
            if (!grown) bad |= !(sep > 0.0);
            if (bad && failures++ < 8)
                ADD_FAILURE() << "view " << vi << " object " << k << ": oracle shrunk " << shrunk << " grown " << grown
                              << ", separation " << sep << ", eps " << eps;
        }
    }
    EXPECT_EQ(failures, 0u);
    EXPECT_LT(double(boundary), 1e-2 * double(pairs));
    std::printf("cull oracle vs separating axes %g from the origin: %llu pairs, %llu inside, %llu within eps of "
                "touching, %llu disagreements\n",
                glm::length(origin), (unsigned long long)pairs, (unsigned long long)inside,
                (unsigned long long)boundary, (unsigned long long)failures);
}

class CullAccuracy : public GlTest {};
} // namespace

TEST(CullAccuracyOracle, KnownAnswers) { checkKnownAnswers(glm::dvec3(0.0)); }
TEST(CullAccuracyOracle, KnownAnswersTenMillionUnitsAway) { checkKnownAnswers(glm::dvec3(1.0e7, -4.0e6, 9.0e6)); }
TEST(CullAccuracyOracle, AgreesWithSeparatingAxes) { checkAgainstSeparatingAxes(glm::dvec3(0.0), 99); }
TEST(CullAccuracyOracle, AgreesWithSeparatingAxesTenMillionUnitsAway) {
    checkAgainstSeparatingAxes(glm::dvec3(1.0e7, -4.0e6, 9.0e6), 100);
}

// 200 views x (6000 scattered + 4000 hard) = 2 * 10^6 pairs, 10^5 of each hard kind. Per view the GPU work
// (scene update, cull, read-back) costs ~3 ms fixed plus ~0.1 us per object on llvmpipe, the CPU judging ~0.5 us
// per pair: more, smaller views buy frustum variety cheaply (measured: 25 views x 40000 objects and 200 x 10000
// cost about the same).
constexpr int kViews = 200;
constexpr uint32_t kScattered = 6000, kHard = 4000;

// False-positive bounds (GPU keeps, oracle says outside, over all the oracle says outside): for scattered objects
// twice the measured rate, rounded up; for hard cases, most of which straddle a plane so that the conservative
// tests keep over half of those outside, the measured rate plus ~10 points. A cull that stopped culling keeps
// every object (100%). The measured rates are deterministic (fixed seeds, llvmpipe); both with the shader as it
// is and with the sphere-radius and anchor-margin fixes these tests call for (see tests/README.md).
void expectFalsePositivesBelow(const Sweep& s, double scatteredBound, double hardBound) {
    EXPECT_LT(s.scattered.gpuFPRate(), scatteredBound) << "GPU false positives, scattered objects";
    EXPECT_LT(s.hard.gpuFPRate(), hardBound) << "GPU false positives, hard cases";
}

TEST_F(CullAccuracy, TwoMillionPairsNearTheOrigin) {
    Sweep s = runSweep(20261214, glm::dvec3(0.0), kViews, kScattered, kHard);
    print("near the origin", s);
    expectNoFalseNegatives(s);
    // Measured: scattered 0.826% (0.836% with the fixes), hard cases 55.5% (64.4% with the fixes).
    expectFalsePositivesBelow(s, 0.02, 0.75);
}

TEST_F(CullAccuracy, TwoMillionPairsTenMillionUnitsAway) {
    Sweep s = runSweep(7, glm::dvec3(1.0e7, -4.0e6, 9.0e6), kViews, kScattered, kHard);
    print("at 1e7", s);
    expectNoFalseNegatives(s);
    // Measured: scattered 0.866% (0.881% with the fixes), hard cases 54.4% (63.1% with the fixes).
    expectFalsePositivesBelow(s, 0.02, 0.75);
}

TEST_F(CullAccuracy, HandMadeHardCases) {
    // Camera at the origin looking down -Z with znear 0.1, 90 degrees.
    View v = makeView(glm::dvec3(0.0), glm::dvec3(0, 0, -1), glm::dvec3(0, 1, 0), float(M_PI / 2), 64, 64, 0.1f, 0.0f);
    Scene s = sceneWithBoxMeshes();
    struct Case {
        const char* what;
        glm::dmat4 world;
        bool visible;                  // expected from geometry; the exact oracle must agree
        bool conservativeKeep = false; // outside, but the sphere and box-plane tests keep it
    };
    auto at = [](double x, double y, double z, double sc) {
        return glm::scale(glm::translate(glm::dmat4(1.0), glm::dvec3(x, y, z)), glm::dvec3(sc));
    };
    const Case cases[] = {
        {"straddles the near plane", at(0, 0, -0.05, 0.1), true},
        {"centre behind the eye, reaches in front", at(0, 0, 0.5, 1.0), true},
        {"wholly behind the camera", at(0, 0, 5, 1.0), false},
        {"just outside the left plane", at(-12.5, 0, -10, 1.0), false},
        {"touching the left plane", at(-10.9, 0, -10, 1.0), true},
        {"enormous, around the camera", at(0, 0, 0, 1.0e6), true},
        {"tiny, in view", at(0.1, 0.1, -3, 1.0e-6), true},
        {"tiny, behind", at(0.1, 0.1, 3, 1.0e-6), false},
        {"zero scale in view", at(0, 0, -3, 0.0), true},
        {"zero scale behind", at(0, 0, 3, 0.0), false},
        {"mirrored in view", affine(diag(glm::dvec3(-1, 1, 1)), {1, 0, -5}), true},
        {"flattened 1000:1, edge-on", affine(diag(glm::dvec3(1000, 0.001, 1)), {0, 0, -8}), true},
        {"far along the view axis", at(0, 0, -1.0e6, 10.0), true},
        // Three nearly parallel columns: the box is a long thin sliver whose end reaches past the right plane,
        // while a sphere scaled by the longest column (1.005 here, against a largest singular value of ~1.7) is
        // wholly outside it.
        {"sheared nearly to a segment, reaching in past the right plane",
         affine(glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(1, 0.1, 0), glm::dvec3(1, 0, 0.1)), {5.5, 0, -3}), true},
        // Outside the top-left edge, inside the extension of each plane (see knownCases' diamonds).
        {"diamond off the top-left edge",
         affine(glm::dmat3(glm::dvec3(0.75, 0.75, 0), glm::dvec3(-0.75, 0.75, 0), glm::dvec3(0, 0, 0.01)),
                {-11, 11, -10}),
         false, true},
    };
    for (const Case& k : cases) s.objects.push_back(Object{"", kUnitBox, 0, k.world});
    World world(s);
    IndirectRenderer r;
    std::string why;
    ASSERT_TRUE(r.init(world, RenderOptions{CullMode::Frustum, DrawPath::Mdic}, why)) << why;
    ViewGpu gv("cull");
    AnchorTracker anchor;
    std::vector<uint8_t> kept = gpuKept(r, world, gv, anchor, 0, v);
    for (size_t i = 0; i < std::size(cases); ++i) {
        SCOPED_TRACE(cases[i].what);
        bool exact = boxIntersectsFrustum(v, s.meshes[kUnitBox], s.objects[i].world);
        bool ref = objectInFrustum(v, s.meshes[kUnitBox], s.objects[i].world);
        EXPECT_EQ(exact, cases[i].visible) << "exact oracle";
        if (exact) {
            EXPECT_TRUE(ref) << "the double reference culled a visible object";
            EXPECT_TRUE(kept[i]) << "GPU culled a visible object";
        } else if (cases[i].conservativeKeep) {
            EXPECT_TRUE(ref) << "the sphere-then-box reference is expected to keep this one";
        } else {
            EXPECT_FALSE(kept[i]) << "GPU kept an object well outside";
        }
    }
}
