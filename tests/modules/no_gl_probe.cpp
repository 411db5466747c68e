// breach-no-gl-probe: imports a glTF and packs its vertices with only breach_assets + breach_vertex on the link
// line (tests/CMakeLists.txt), the way the offline conditioning tool will. That it links at all shows those modules
// need no GL, OSMesa or EGL; modules.no_gl_probe_links checks the binary for them too.
// Usage: breach-no-gl-probe <scene.gltf>. Exit 0 ok, 1 failure, 77 when the scene file is absent (CTest skip).
#include "breach/assets/scene_source.h"
#include "breach/vertex/vertex_format.h"

#include <cstdint>
#include <cstdio>
#include <sys/stat.h>
#include <vector>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s <scene.gltf>\n", argv[0]);
        return 1;
    }
    struct stat st;
    if (stat(argv[1], &st) != 0) {
        std::printf("skip: %s is absent\n", argv[1]);
        return 77;
    }

    breach::Scene scene;
    breach::ImportResult r = breach::loadScene(argv[1], scene);
    if (!r.ok) {
        std::fprintf(stderr, "error: %s\n", r.error.c_str());
        return 1;
    }
    uint64_t vertices = 0, indices = 0;
    for (const breach::Mesh& m : scene.meshes) {
        vertices += m.positions.size();
        indices += m.indices.size();
    }
    std::printf("scene %s: %zu meshes, %zu objects, %zu materials, %zu textures, %llu vertices, %llu triangles\n",
                argv[1], scene.meshes.size(), scene.objects.size(), scene.materials.size(), scene.textures.size(),
                (unsigned long long)vertices, (unsigned long long)(indices / 3));
    if (scene.meshes.empty() || vertices == 0) {
        std::fprintf(stderr, "error: the scene has no vertices to pack\n");
        return 1;
    }

    for (breach::VertexFormat format : {breach::VertexFormat::Packed, breach::VertexFormat::Float32}) {
        const breach::VertexLayout layout = breach::VertexLayout::forScene(scene, format);
        const std::vector<float> texels = breach::meshTexelsPerUv(scene);
        std::vector<uint32_t> words, uvWords;
        uint32_t uvStreams[3] = {0, 0, 0}; // meshes per UV format: none, unorm16, float2
        for (size_t i = 0; i < scene.meshes.size(); ++i) {
            breach::appendVertices(scene.meshes[i], layout, words);
            const breach::UvEncoding uv = breach::chooseUvEncoding(scene.meshes[i], format, texels[i]);
            ++uvStreams[uint32_t(uv.format)];
            breach::appendUvs(scene.meshes[i], uv, uvWords);
        }
        std::printf("%s: %u words per vertex, %zu words; UV streams %u none, %u unorm16, %u float2, %zu words; "
                    "%zu bytes\n", breach::vertexFormatName(format), layout.strideWords, words.size(), uvStreams[0],
                    uvStreams[1], uvStreams[2], uvWords.size(), (words.size() + uvWords.size()) * sizeof(uint32_t));
        if (words.size() != vertices * layout.strideWords) {
            std::fprintf(stderr, "error: %s: expected %llu words\n", breach::vertexFormatName(format),
                         (unsigned long long)(vertices * layout.strideWords));
            return 1;
        }
    }
    return 0;
}
