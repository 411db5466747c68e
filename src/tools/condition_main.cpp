// breach-condition: turns a scene (glTF, GLB, synthetic:...) into a .breach runtime package (docs/package.md), or
// prints what a package holds. Steps: import (the importer every renderer uses, mip chains included), geometry
// (meshoptimizer orders and identical-mesh merging: package/condition_geometry.h), encode, verify (the package read
// back through the loader users run), write (atomic); with --simplify-lods N, a lods step after geometry
// (meshopt_simplify chains with their errors, buildLods); then vertices (the mesh pool's words for --vertex-format,
// stored beside the floats). Links only GL-free modules (assets, package, platform, scene, vertex): it runs on machines
// without any GL (tests/CMakeLists.txt checks the binary with ldd and nm).
// Exit codes: 0 success, 2 bad input or arguments ("error: <what>: <why>").
#include "common/cli.h"

#include "breach/assets/lights_json.h"
#include "breach/assets/scene_source.h"
#include "breach/package/condition_geometry.h"
#include "breach/package/package.h"
#include "breach/platform/files.h"
#include "breach/scene/texture_mips.h"
#include "breach/vertex/vertex_format.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace breach;

namespace {

const char* kUsage =
    "usage: breach-condition <file.gltf|file.glb|synthetic:objects=N,meshes=M[,seed=S][,lights=L]> -o <out.breach>\n"
    "                        [--lights lights.json] [--no-optimize] [--no-dedup] [--textures mips|base|none]\n"
    "                        [--simplify-lods N] [--vertex-format packed|float32] [--quiet]\n"
    "       breach-condition --dump <file.breach>   (JSON on stdout, section table on stderr)\n"
    "  --no-optimize   keep every mesh's triangle and vertex order as imported (no meshoptimizer passes)\n"
    "  --no-dedup      keep meshes that are identical in every attribute as separate meshes\n"
    "  --textures      mips: whole mip chains, made here (default); base: level 0 only (the loader makes the chains,\n"
    "                  the same bytes, at every load); none: no textures (materials keep their factors)\n"
    "  --simplify-lods up to N coarser levels per mesh (0..16, default 0: none), level k at about 0.5^k of the\n"
    "                  triangles (meshopt_simplify, 1 % error bound), with their object-space errors\n"
    "  --vertex-format the mesh pool layout stored beside the floats (default float32, the renderers' default): the\n"
    "                  GPU-driven renderers upload it without conversion when they run in that format\n";

using cli::fail;

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A progress bar on stderr for a step over many items: redrawn in place (at most every 100 ms) where stderr is a
// terminal; elsewhere (CI logs) only the finished line, so a log gets one line per step.
class Progress {
public:
    Progress(const char* step, const char* unit, bool quiet)
        : step_(step), unit_(unit), quiet_(quiet), tty_(platform::stderrIsTerminal()), t0_(std::chrono::steady_clock::now()) {}
    void update(size_t done, size_t total) {
        if (quiet_ || !tty_) return;
        const auto now = std::chrono::steady_clock::now();
        if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
        last_ = now;
        const int width = 30, filled = total ? int(double(done) / double(total) * width) : width;
        std::fprintf(stderr, "\r  %-9s [%s%s] %zu/%zu %s", step_, std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(width - filled), ' ').c_str(), done, total, unit_);
        drawn_ = true;
    }
    // The finished line; returns the step's milliseconds.
    double finish(const std::string& summary) {
        const double ms = msSince(t0_);
        if (quiet_) return ms;
        if (drawn_) std::fputs("\r\033[K", stderr);
        std::fprintf(stderr, "  %-9s %s, %.1f ms\n", step_, summary.c_str(), ms);
        return ms;
    }

private:
    const char* step_;
    const char* unit_;
    bool quiet_, tty_, drawn_ = false;
    std::chrono::steady_clock::time_point t0_, last_{};
};

int dump(const std::string& path) {
    std::vector<uint8_t> bytes;
    std::string why;
    const PackageLimits limits;
    if (!platform::readWholeFile(path, limits.maxFileBytes, bytes, why)) return fail(2, path, "file: " + why);
    PackageContents contents;
    if (!inspectPackage(bytes.data(), bytes.size(), path, contents, why, limits)) {
        std::fprintf(stderr, "error: %s\n", why.c_str());
        return 2;
    }
    std::fprintf(stderr, "%s: breach package version %u, %llu bytes, %zu sections\n", path.c_str(), contents.version,
                 (unsigned long long)contents.fileSize, contents.sections.size());
    std::fprintf(stderr, "  %-8s %12s %12s %10s %5s\n", "section", "offset", "bytes", "crc32", "flags");
    for (const package::Section& s : contents.sections)
        std::fprintf(stderr, "  %-8s %12llu %12llu 0x%08x %5u\n", package::fourccName(s.kind).c_str(),
                     (unsigned long long)s.offset, (unsigned long long)s.size, s.crc, s.flags);
    const std::string text = nlohmann::json::parse(contents.json).dump(2);
    std::fwrite(text.data(), 1, text.size(), stdout);
    std::fputc('\n', stdout);
    return 0;
}

// --textures none: the scene without textures; materials keep their factors.
void dropTextures(Scene& scene) {
    scene.textures.clear();
    for (Material& m : scene.materials) {
        m.baseColorTexture = m.emissiveTexture = m.metallicRoughnessTexture = m.normalTexture = m.occlusionTexture = -1;
        m.ext.specularTexture = m.ext.specularColorTexture = m.ext.clearcoatTexture = -1;
        m.ext.clearcoatRoughnessTexture = m.ext.clearcoatNormalTexture = -1;
    }
}

std::string fixed(double v, int digits) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*f", digits, v);
    return b;
}

// The command line.
struct Args {
    std::string input, output, lights, dumpPath, textures = "mips";
    VertexFormat vertexFormat = VertexFormat::Float32; // the renderers' default
    bool quiet = false;
    GeometryOptions geometry;
    LodOptions lodOptions;
};

constexpr int kGoOn = -1; // parseArgs: the arguments are read, the run goes on

// kGoOn, or the exit code (0 after --help; 2 after the error line).
int parseArgs(int argc, char** argv, Args& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](std::string& v) {
            if (i + 1 >= argc) return false;
            v = argv[++i];
            return true;
        };
        std::string v;
        if (a == "-h" || a == "--help") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "-o" || a == "--out") {
            if (!value(o.output)) return fail(2, a, "expected a file name");
        } else if (a == "--dump") {
            if (!value(o.dumpPath)) return fail(2, a, "expected a .breach file");
        } else if (a == "--lights") {
            if (!value(o.lights)) return fail(2, a, "expected a lights file");
        } else if (a == "--textures") {
            if (!value(o.textures) || (o.textures != "mips" && o.textures != "base" && o.textures != "none"))
                return fail(2, a, "expected mips, base or none");
        } else if (a == "--simplify-lods") {
            if (!value(v) || !cli::parseUint(v, 0, geometry::kMaxLodLevels, o.lodOptions.levels))
                return fail(2, a, "expected a level count 0.." + std::to_string(geometry::kMaxLodLevels));
        } else if (a == "--vertex-format") {
            if (!value(v) || !parseVertexFormat(v, o.vertexFormat)) return fail(2, a, "expected packed or float32");
        } else if (a == "--no-optimize") {
            o.geometry.optimize = false;
        } else if (a == "--no-dedup") {
            o.geometry.dedup = false;
        } else if (a == "--quiet") {
            o.quiet = true;
        } else if (!a.empty() && a[0] == '-') {
            return fail(2, "arguments", "unknown argument '" + a + "'");
        } else if (o.input.empty()) {
            o.input = a;
        } else {
            return fail(2, "arguments", "more than one input ('" + o.input + "' and '" + a + "')");
        }
    }
    return kGoOn;
}

// Each step's milliseconds, for the summary's last line.
struct StepTimes {
    double import = 0, geometry = 0, lods = 0, vertices = 0, encode = 0, verify = 0, write = 0;
};

// The scene with the lights file added and the --textures choice applied; 0, or 2 after the error line.
int importScene(const Args& a, Scene& scene, StepTimes& ms) {
    Progress importStep("import", "", a.quiet);
    ImportResult r = loadScene(a.input, scene);
    if (!r.ok) {
        std::fprintf(stderr, "error: %s\n", r.error.c_str());
        return 2;
    }
    if (!a.lights.empty()) {
        ImportResult l = addLightsFile(a.lights, scene);
        if (!l.ok) {
            std::fprintf(stderr, "error: %s\n", l.error.c_str());
            return 2;
        }
    }
    for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (a.textures == "none") dropTextures(scene);
    if (a.textures == "base")
        for (Texture& t : scene.textures) t.mips.clear();
    // A package as input: its pool words are made again below, for this run's format and geometry.
    for (Mesh& m : scene.meshes) m.poolVertices.reset();
    ms.import = importStep.finish(std::to_string(scene.meshes.size()) + " meshes, " + std::to_string(scene.textures.size()) +
                                  " textures, " + std::to_string(scene.objects.size()) + " objects");
    return 0;
}

GeometryStats conditionMeshes(const Args& a, Scene& scene, StepTimes& ms) {
    Progress geometryStep("geometry", "meshes", a.quiet);
    const GeometryStats g = conditionGeometry(scene, a.geometry, [&](size_t done, size_t total) { geometryStep.update(done, total); });
    ms.geometry = geometryStep.finish(
        std::to_string(g.meshesIn) + " -> " + std::to_string(g.meshesOut) + " meshes" +
        (a.geometry.optimize ? ", ACMR " + fixed(g.before.acmr(), 3) + " -> " + fixed(g.after.acmr(), 3) : std::string(", not optimized")));
    return g;
}

// With --simplify-lods N: the LOD chains (else no step, empty stats).
LodStats simplifyMeshes(const Args& a, Scene& scene, StepTimes& ms) {
    LodStats lods;
    if (a.lodOptions.levels == 0) return lods;
    Progress lodStep("lods", "meshes", a.quiet);
    lods = buildLods(scene, a.lodOptions, [&](size_t done, size_t total) { lodStep.update(done, total); });
    uint64_t lodTriangles = 0;
    for (size_t k = 1; k < lods.levels.size(); ++k) lodTriangles += lods.levels[k].triangles;
    ms.lods = lodStep.finish(std::to_string(lods.meshesWithLods) + " of " + std::to_string(scene.meshes.size()) +
                             " meshes with levels, " + std::to_string(lods.levels.size() - 1) + " levels, " +
                             std::to_string(lodTriangles) + " LOD triangles");
    return lods;
}

// The mesh pool's words, after every step that changes vertices or textures (the UV stream depends on them).
void encodeVertices(const Args& a, Scene& scene, StepTimes& ms) {
    Progress verticesStep("vertices", "", a.quiet);
    encodePoolVertices(scene, a.vertexFormat);
    uint64_t poolWordBytes = 0;
    for (const Mesh& m : scene.meshes) poolWordBytes += m.poolVertices->vertexWords.size() + m.poolVertices->uvWords.size();
    ms.vertices = verticesStep.finish(std::string(vertexFormatName(a.vertexFormat)) + ", " +
                                      std::to_string(poolWordBytes) + " bytes of pool words");
}

// Reads back what is about to be written, through the loader every user runs: a package this tool writes loads,
// and loads as the Scene it was made from, with the pool words the renderer would make from the read-back floats.
// 0, or 2 after the error line (a bug of this tool or the loader).
int verifyPackage(const Args& a, const Scene& scene, const std::vector<uint8_t>& bytes, StepTimes& ms) {
    Progress verifyStep("verify", "", a.quiet);
    Scene back;
    std::string why;
    if (!loadPackageFromMemory(bytes.data(), bytes.size(), a.output, back, why)) {
        std::fprintf(stderr, "error: %s (the written package does not read back; this is a bug)\n", why.c_str());
        return 2;
    }
    std::vector<uint8_t> again;
    back.source = scene.source;
    if (!encodePackage(back, again, why) || again != bytes) {
        std::fprintf(stderr, "error: %s: the package read back encodes differently (this is a bug)\n", a.output.c_str());
        return 2;
    }
    const VertexLayout layout = VertexLayout::forScene(back, a.vertexFormat);
    const std::vector<float> texelsPerUv = meshTexelsPerUv(back);
    for (size_t i = 0; i < back.meshes.size(); ++i) {
        const PoolVertices& p = *back.meshes[i].poolVertices;
        const PoolVertices q = encodePoolVertices(back.meshes[i], layout, texelsPerUv[i]);
        if (p.vertexWords != q.vertexWords || p.uvWords != q.uvWords || p.uv.format != q.uv.format ||
            p.uv.offset != q.uv.offset || p.uv.step != q.uv.step) {
            std::fprintf(stderr, "error: %s: meshes[%zu].pool: the stored words differ from a fresh encode (this is a bug)\n",
                         a.output.c_str(), i);
            return 2;
        }
    }
    ms.verify = verifyStep.finish("reads back as the same scene, pool words as a fresh encode");
    return 0;
}

// The summary's counts: meshes, vertices, triangles, textures, materials, objects, lights, cameras.
void printContents(const Scene& scene, const GeometryStats& g) {
    uint64_t vertices = 0, triangles = 0, texels = 0, mipTexels = 0;
    for (const Mesh& m : scene.meshes) {
        vertices += m.positions.size();
        triangles += m.triangleCount();
    }
    for (const Texture& t : scene.textures) {
        texels += t.rgba8.size();
        mipTexels += t.mips.size();
    }
    std::printf("  %-12s %12zu (%zu imported, %zu identical merged)\n", "meshes", scene.meshes.size(), g.meshesIn,
                g.duplicateMeshes);
    std::printf("  %-12s %12llu\n  %-12s %12llu\n  %-12s %12llu\n", "vertices", (unsigned long long)vertices,
                "triangles", (unsigned long long)triangles, "drawn tris", (unsigned long long)scene.triangleCount());
    std::printf("  %-12s %12zu (%llu texel bytes, %llu of them mip levels)\n", "textures", scene.textures.size(),
                (unsigned long long)(texels + mipTexels), (unsigned long long)mipTexels);
    std::printf("  %-12s %12zu\n  %-12s %12zu\n  %-12s %12zu\n  %-12s %12zu\n", "materials", scene.materials.size(),
                "objects", scene.objects.size(), "lights", scene.lights.size(), "cameras", scene.cameras.size());
}

// The geometry step's measures (optimized runs) and the meshes with 2-byte indices.
void printGeometry(const Args& a, const Scene& scene, const GeometryStats& g) {
    if (a.geometry.optimize) {
        std::printf("  %-12s %12s %12s   (vertex cache of %u; fetch at %zu bytes per vertex)\n", "geometry", "before",
                    "after", geometry::kVertexCacheSize, geometry::kPoolVertexBytes);
        std::printf("  %-12s %12.3f %12.3f\n  %-12s %12.3f %12.3f\n  %-12s %12.3f %12.3f\n", "ACMR", g.before.acmr(),
                    g.after.acmr(), "ATVR", g.before.atvr(), g.after.atvr(), "overfetch", g.before.overfetch(),
                    g.after.overfetch());
        if (g.before.pixelsCovered)
            std::printf("  %-12s %12.3f %12.3f   (%zu meshes not measured)\n", "overdraw", g.before.overdraw(),
                        g.after.overdraw(), g.overdrawUnmeasuredMeshes);
        std::printf("  %-12s %12zu kept their triangle order (alpha-blended)\n", "", g.blendedMeshes);
    }
    std::printf("  %-12s %12zu of %zu meshes (2-byte indices)\n", "u16 indices", g.u16Meshes, scene.meshes.size());
}

// What the renderer's mesh pool will hold for this scene in each vertex format (vertex/vertex_format.h).
void printPoolBytes(const Args& a, const Scene& scene) {
    for (VertexFormat f : {VertexFormat::Packed, VertexFormat::Float32}) {
        const PoolBytes b = poolBytes(scene, f);
        std::printf("  %-12s %12.2f bytes per vertex on the GPU, %s (vertex stream %llu, UV streams %llu, indices %llu)%s\n",
                    "mesh pool", b.perVertex(), vertexFormatName(f), (unsigned long long)b.vertexBytes,
                    (unsigned long long)b.uvBytes, (unsigned long long)b.indexBytes,
                    f == a.vertexFormat ? ", stored" : "");
    }
}

// The LOD levels ("drawn": every mesh at this level or its last one, what drawing level k everywhere costs).
void printLods(const LodOptions& lodOptions, const LodStats& lods) {
    std::printf("  %-12s %8s %12s %12s %8s %12s %10s %12s %8s   (ratio %.2f, error bound %g of the extent)\n",
                "lods", "meshes", "triangles", "drawn", "of lvl 0", "max error", "relative", "distance",
                "normal°", double(lodOptions.ratio), double(lodOptions.maxError));
    const double base = double(lods.levels[0].drawnTriangles);
    for (size_t k = 0; k < lods.levels.size(); ++k) {
        const LodLevelStats& l = lods.levels[k];
        std::printf("  %-12s %8zu %12llu %12llu %8.3f %12.6g %10.6f %12.6g %8.2f\n",
                    ("level " + std::to_string(k)).c_str(), l.meshes, (unsigned long long)l.triangles,
                    (unsigned long long)l.drawnTriangles, base > 0 ? double(l.drawnTriangles) / base : 0.0,
                    double(l.maxError), double(l.maxRelativeError), double(l.maxDistance),
                    double(l.maxNormalRadians) * 57.29577951308232);
    }
    std::printf("  %-12s %12zu chains shorter than %u levels; %zu meshes without indices\n", "", lods.shortChains,
                lodOptions.levels, lods.skippedMeshes);
}

// The summary on stdout (not with --quiet): 0, or 2 when the package's section table does not read.
int printSummary(const Args& a, const Scene& scene, const GeometryStats& g, const LodStats& lods,
                 const std::vector<uint8_t>& bytes, const StepTimes& ms) {
    std::vector<package::Section> sections;
    std::string why;
    if (!readSectionTable(bytes.data(), bytes.size(), a.output, sections, why)) return fail(2, a.output, why);
    std::printf("breach-condition: %s -> %s (%llu bytes)\n", a.input.c_str(), a.output.c_str(), (unsigned long long)bytes.size());
    printContents(scene, g);
    printGeometry(a, scene, g);
    printPoolBytes(a, scene);
    if (a.lodOptions.levels > 0) printLods(a.lodOptions, lods);
    std::printf("  %-8s %12s %12s\n", "section", "offset", "bytes");
    for (const package::Section& s : sections)
        std::printf("  %-8s %12llu %12llu\n", package::fourccName(s.kind).c_str(), (unsigned long long)s.offset,
                    (unsigned long long)s.size);
    std::printf("  ms: import %.1f, geometry %.1f, lods %.1f (measuring %.1f), vertices %.1f, encode %.1f, verify %.1f, "
                "write %.1f\n", ms.import, ms.geometry, ms.lods, lods.measureMs, ms.vertices, ms.encode, ms.verify, ms.write);
    return 0;
}

// The steps, input scene to written package, and the summary: the exit code.
int condition(const Args& a) {
    StepTimes ms;
    Scene scene;
    if (int rc = importScene(a, scene, ms)) return rc;
    const GeometryStats g = conditionMeshes(a, scene, ms);
    const LodStats lods = simplifyMeshes(a, scene, ms);
    encodeVertices(a, scene, ms);

    Progress encodeStep("encode", "", a.quiet);
    std::vector<uint8_t> bytes;
    std::string why;
    if (!encodePackage(scene, bytes, why)) return fail(2, a.output, why);
    ms.encode = encodeStep.finish(std::to_string(bytes.size()) + " bytes");

    if (int rc = verifyPackage(a, scene, bytes, ms)) return rc;

    Progress writeStep("write", "", a.quiet);
    if (!platform::writeFileAtomically(a.output, bytes.data(), bytes.size(), why)) return fail(2, a.output, why);
    ms.write = writeStep.finish(a.output);

    return a.quiet ? 0 : printSummary(a, scene, g, lods, bytes, ms);
}

} // namespace

int main(int argc, char** argv) {
    Args a;
    if (int rc = parseArgs(argc, argv, a); rc != kGoOn) return rc;
    if (!a.dumpPath.empty()) {
        if (!a.input.empty() || !a.output.empty() || !a.lights.empty())
            return fail(2, "arguments", "--dump takes a package and nothing else");
        return dump(a.dumpPath);
    }
    if (a.input.empty()) return fail(2, "arguments", "an input scene is required\n" + std::string(kUsage));
    if (a.output.empty()) return fail(2, "arguments", "-o out.breach is required");
    return condition(a);
}
