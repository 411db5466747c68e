// breach-load-bench: loadScene (assets/scene_source.h), the library call every program opens scenes with, timed
// in-process: N runs per scene source, one JSON line per source on stdout. bench/load-bench runs it on each test
// scene's glTF and on its .breach package; after each load it also times encodePoolVertices in both formats (what a
// mesh pool spends encoding floats, which a package's stored pool words save). It needs no GL (it links what
// breach-condition links).
// Exit codes: 0 success, 2 bad arguments or a scene that does not load ("error: <what>: <why>").
#include "common/cli.h"

#include "breach/assets/scene_source.h"
#include "breach/profile/cpu_timer.h"
#include "breach/vertex/vertex_format.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

using namespace breach;

namespace {

const char* kUsage = "usage: breach-load-bench [--runs N] SCENE...\n"
                     "  SCENE: file.gltf | file.glb | file.breach | synthetic:objects=N,meshes=M[,...]\n";

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

} // namespace

int main(int argc, char** argv) {
    uint32_t runs = 5;
    std::vector<std::string> specs;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (a == "--runs") {
            if (i + 1 >= argc) return cli::fail(2, a, "needs a value");
            std::string v = argv[++i];
            if (!cli::parseUint(v, 1, 10000, runs))
                return cli::fail(2, a, "expected a whole number 1..10000, got '" + v + "'");
        } else if (a.rfind("--", 0) == 0) {
            return cli::fail(2, "arguments", "unknown argument '" + a + "'");
        } else {
            specs.push_back(a);
        }
    }
    if (specs.empty()) return cli::fail(2, "arguments", "at least one scene is required");

    for (const std::string& spec : specs) {
        std::vector<double> ms, encodePacked, encodeFloat32;
        nlohmann::json counts;
        size_t carried = 0;
        for (uint32_t r = 0; r < runs; ++r) {
            // A fresh Scene each run, destroyed after the clock stops: freeing the last run is not this run's load.
            Scene scene;
            CpuTimer timer;
            ImportResult result = loadScene(spec, scene);
            ms.push_back(timer.ms());
            if (!result.ok) {
                std::fprintf(stderr, "error: %s\n", result.error.c_str());
                return 2;
            }
            // What a mesh pool spends encoding this scene's floats (the renderer's upload without stored pool words):
            // the work a package's stored words save, per format.
            if (r == 0)
                for (const Mesh& m : scene.meshes) carried += m.poolVertices.has_value();
            CpuTimer encode;
            encodePoolVertices(scene, VertexFormat::Packed);
            encodePacked.push_back(encode.ms());
            encode.reset();
            encodePoolVertices(scene, VertexFormat::Float32);
            encodeFloat32.push_back(encode.ms());
            if (r > 0) continue;
            uint64_t vertices = 0, texelBytes = 0;
            for (const Mesh& m : scene.meshes) vertices += m.positions.size();
            for (const Texture& t : scene.textures) texelBytes += t.rgba8.size();
            // What was loaded, so a package that lost something shows here as well as in the image.
            counts = {{"objects", scene.objects.size()},   {"meshes", scene.meshes.size()},
                      {"materials", scene.materials.size()}, {"textures", scene.textures.size()},
                      {"lights", scene.lights.size()},     {"vertices", vertices},
                      {"triangles", scene.triangleCount()}, {"texel_bytes", texelBytes}};
        }
        nlohmann::json line = {{"scene", spec},           {"runs", runs},
                               {"runs_ms", ms},            {"median_ms", median(ms)},
                               {"min_ms", *std::min_element(ms.begin(), ms.end())},
                               {"first_ms", ms.front()}, {"loaded", counts},
                               {"pool_encode_ms", {{"packed", median(encodePacked)}, {"float32", median(encodeFloat32)}}},
                               {"meshes_with_pool_words", carried}};
        std::printf("%s\n", line.dump().c_str());
        std::fflush(stdout);
    }
    return 0;
}
