// breach-condition: turns a scene (glTF, GLB, synthetic:...) into a .breach runtime package (docs/package.md), or
// prints what a package holds. Links only GL-free modules (assets, package, platform, scene): it runs on machines
// without any GL (tests/CMakeLists.txt checks the binary with ldd and nm).
// Exit codes: 0 success, 2 bad input or arguments ("error: <what>: <why>").
#include "common/cli.h"

#include "breach/assets/lights_json.h"
#include "breach/assets/scene_source.h"
#include "breach/package/package.h"
#include "breach/platform/files.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

using namespace breach;

namespace {

const char* kUsage =
    "usage: breach-condition <file.gltf|file.glb|synthetic:objects=N,meshes=M[,seed=S][,lights=L]> -o <out.breach>\n"
    "                        [--lights lights.json] [--quiet]\n"
    "       breach-condition --dump <file.breach>   (JSON section on stdout, section table on stderr)\n";

using cli::fail;

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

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

} // namespace

int main(int argc, char** argv) {
    std::string input, output, lights, dumpPath;
    bool quiet = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&](std::string& v) {
            if (i + 1 >= argc) return false;
            v = argv[++i];
            return true;
        };
        if (a == "-h" || a == "--help") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "-o" || a == "--out") {
            if (!value(output)) return fail(2, a, "expected a file name");
        } else if (a == "--dump") {
            if (!value(dumpPath)) return fail(2, a, "expected a .breach file");
        } else if (a == "--lights") {
            if (!value(lights)) return fail(2, a, "expected a lights file");
        } else if (a == "--quiet") {
            quiet = true;
        } else if (!a.empty() && a[0] == '-') {
            return fail(2, "arguments", "unknown argument '" + a + "'");
        } else if (input.empty()) {
            input = a;
        } else {
            return fail(2, "arguments", "more than one input ('" + input + "' and '" + a + "')");
        }
    }
    if (!dumpPath.empty()) {
        if (!input.empty() || !output.empty() || !lights.empty())
            return fail(2, "arguments", "--dump takes a package and nothing else");
        return dump(dumpPath);
    }
    if (input.empty()) return fail(2, "arguments", "an input scene is required\n" + std::string(kUsage));
    if (output.empty()) return fail(2, "arguments", "-o out.breach is required");

    const auto tImport = std::chrono::steady_clock::now();
    Scene scene;
    ImportResult r = loadScene(input, scene);
    if (!r.ok) {
        std::fprintf(stderr, "error: %s\n", r.error.c_str());
        return 2;
    }
    if (!lights.empty()) {
        ImportResult l = addLightsFile(lights, scene);
        if (!l.ok) {
            std::fprintf(stderr, "error: %s\n", l.error.c_str());
            return 2;
        }
    }
    for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    const double importMs = msSince(tImport);

    const auto tEncode = std::chrono::steady_clock::now();
    std::vector<uint8_t> bytes;
    std::string why;
    if (!encodePackage(scene, bytes, why)) return fail(2, output, why);
    const double encodeMs = msSince(tEncode);

    // Read back what is about to be written, through the loader every user runs: a package this tool writes loads.
    const auto tVerify = std::chrono::steady_clock::now();
    PackageContents contents;
    if (!inspectPackage(bytes.data(), bytes.size(), output, contents, why)) {
        std::fprintf(stderr, "error: %s (the written package does not read back; this is a bug)\n", why.c_str());
        return 2;
    }
    const double verifyMs = msSince(tVerify);

    const auto tWrite = std::chrono::steady_clock::now();
    if (!platform::writeFileAtomically(output, bytes.data(), bytes.size(), why)) return fail(2, output, why);
    const double writeMs = msSince(tWrite);

    if (!quiet) {
        uint64_t vertices = 0, triangles = 0, texels = 0;
        for (const Mesh& m : scene.meshes) {
            vertices += m.positions.size();
            triangles += m.triangleCount();
        }
        for (const Texture& t : scene.textures) texels += t.rgba8.size();
        std::printf("breach-condition: %s -> %s (%llu bytes)\n", input.c_str(), output.c_str(), (unsigned long long)bytes.size());
        std::printf("  %-12s %12zu\n  %-12s %12llu\n  %-12s %12llu\n  %-12s %12llu\n  %-12s %12zu (%llu texel bytes)\n",
                    "meshes", scene.meshes.size(), "vertices", (unsigned long long)vertices, "triangles",
                    (unsigned long long)triangles, "drawn tris", (unsigned long long)scene.triangleCount(), "textures",
                    scene.textures.size(), (unsigned long long)texels);
        std::printf("  %-12s %12zu\n  %-12s %12zu\n  %-12s %12zu\n  %-12s %12zu\n", "materials", scene.materials.size(),
                    "objects", scene.objects.size(), "lights", scene.lights.size(), "cameras", scene.cameras.size());
        std::printf("  %-8s %12s %12s\n", "section", "offset", "bytes");
        for (const package::Section& s : contents.sections)
            std::printf("  %-8s %12llu %12llu\n", package::fourccName(s.kind).c_str(), (unsigned long long)s.offset,
                        (unsigned long long)s.size);
        std::printf("  ms: import %.1f, encode %.1f, verify %.1f, write %.1f\n", importMs, encodeMs, verifyMs, writeMs);
    }
    return 0;
}
