// Debian's draco-compressed 2CylinderEngine against its uncompressed GLB, drawn through one camera by both
// renderers. draco quantizes positions, so vertices move: by at most half a quantization step per component, the
// step being range / (2^bits - 1) with the bits and range each stream carries (read here from the streams
// themselves). Projected at the nearest distance of the scene from the eye, that is a displacement of d pixels; a
// pixel can then only show what the other image shows within d of it: inside the range of its values over a window
// of ceil(d) pixels (at least 1). The base-colour view (flat material colours) makes that a test of
// geometry alone; the lit frame's numbers are printed (normals are quantized as well).
#include "gl_test.h"

#include <nlohmann/json.hpp>

#if BREACH_HAVE_DRACO
#include <draco/attributes/attribute_quantization_transform.h>
#include <draco/compression/decode.h>
#endif

#include <cmath>
#include <fstream>
#include <map>

using namespace breach;
using namespace breach::test;

namespace {

class CompressedRender : public GlTest {};

#if BREACH_HAVE_DRACO

// Largest position error of each primitive ("meshes[m].primitives[p]", the importer's mesh names), in object space.
std::map<std::string, double> dracoPositionErrors(const std::string& gltfPath) {
    std::map<std::string, double> errors;
    std::ifstream in(gltfPath);
    const nlohmann::json doc = nlohmann::json::parse(in);
    const std::string dir = gltfPath.substr(0, gltfPath.find_last_of('/') + 1);
    std::ifstream bin(dir + doc["buffers"][0]["uri"].get<std::string>(), std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(bin)), std::istreambuf_iterator<char>());
    for (size_t m = 0; m < doc["meshes"].size(); ++m) {
        for (size_t p = 0; p < doc["meshes"][m]["primitives"].size(); ++p) {
            const nlohmann::json& ext = doc["meshes"][m]["primitives"][p]["extensions"]["KHR_draco_mesh_compression"];
            const nlohmann::json& view = doc["bufferViews"][ext["bufferView"].get<size_t>()];
            draco::DecoderBuffer buffer;
            buffer.Init(bytes.data() + view.value("byteOffset", size_t(0)), view["byteLength"].get<size_t>());
            draco::Decoder decoder;
            decoder.SetSkipAttributeTransform(draco::GeometryAttribute::POSITION); // keep the quantized form
            auto mesh = decoder.DecodeMeshFromBuffer(&buffer);
            EXPECT_TRUE(mesh.ok()) << mesh.status().error_msg_string();
            if (!mesh.ok()) continue;
            const draco::PointAttribute* att = mesh.value()->GetAttributeByUniqueId(ext["attributes"]["POSITION"].get<uint32_t>());
            draco::AttributeQuantizationTransform q;
            EXPECT_TRUE(att && q.InitFromAttribute(*att)) << "meshes[" << m << "] POSITION is not quantized";
            if (!att || !q.is_initialized()) continue;
            const double step = double(q.range()) / double((1u << q.quantization_bits()) - 1);
            errors["meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]"] = 0.5 * step * std::sqrt(3.0);
        }
    }
    return errors;
}

// The scene's largest world-space vertex displacement: each object's mesh error times its transform's largest
// column length (how much the node can stretch a vector).
double worldError(const Scene& scene, const std::map<std::string, double>& errors) {
    double largest = 0;
    for (const Object& o : scene.objects) {
        double stretch = 0;
        for (int c = 0; c < 3; ++c) stretch = std::max(stretch, glm::length(glm::dvec3(o.world[c])));
        const auto e = errors.find(scene.meshes[o.mesh].name);
        EXPECT_NE(e, errors.end()) << scene.meshes[o.mesh].name << " has no draco stream";
        if (e != errors.end()) largest = std::max(largest, e->second * stretch);
    }
    return largest;
}

// Pixels of a outside the range of b's values around them: geometry moved by at most `radius` pixels shows at p
// what the other image shows at a point within radius of p, and between pixel centres that is a blend of the
// pixels around it, so inside each channel's min..max over the (2 radius + 1)^2 window (plus tolerance).
uint64_t unexplained(const Image& a, const Image& b, int radius, int tolerance) {
    uint64_t count = 0;
    const int w = int(a.width), h = int(a.height);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const uint8_t* pa = &a.rgba[(size_t(y) * w + x) * 4];
            int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
            for (int v = std::max(0, y - radius); v <= std::min(h - 1, y + radius); ++v)
                for (int u = std::max(0, x - radius); u <= std::min(w - 1, x + radius); ++u)
                    for (int c = 0; c < 3; ++c) {
                        lo[c] = std::min<int>(lo[c], b.rgba[(size_t(v) * w + u) * 4 + c]);
                        hi[c] = std::max<int>(hi[c], b.rgba[(size_t(v) * w + u) * 4 + c]);
                    }
            bool inside = true;
            for (int c = 0; c < 3; ++c) inside = inside && pa[c] >= lo[c] - tolerance && pa[c] <= hi[c] + tolerance;
            count += !inside;
        }
    return count;
}

TEST_F(CompressedRender, DracoCylinderEngineWithinItsQuantization) {
    const std::string draco = assimpModel("draco/2CylinderEngine.gltf");
    const std::string plain = assimpModel("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    if (draco.empty() || plain.empty()) GTEST_SKIP() << "assimp-testmodels' 2CylinderEngine is not installed";
    const Scene a = loadOrFail(plain), b = loadOrFail(draco);
    // One camera for both, framing the uncompressed scene (an auto camera would follow the quantized bounds).
    glm::dvec3 lo, hi;
    a.worldBounds(lo, hi);
    const glm::dvec3 centre = (lo + hi) * 0.5;
    const double radius = glm::length(hi - lo) * 0.5, yfov = 45.0;
    const glm::dvec3 eye = centre + glm::dvec3(0.3, 0.4, 1.0) * (1.6 * radius / glm::length(glm::dvec3(0.3, 0.4, 1.0)));
    const double nearest = glm::length(glm::max(glm::max(lo - eye, eye - hi), glm::dvec3(0)));
    ASSERT_GT(nearest, 0.0);
    RenderRequest req;
    req.camera = "eye=" + std::to_string(eye.x) + "," + std::to_string(eye.y) + "," + std::to_string(eye.z) + ",target=" +
                 std::to_string(centre.x) + "," + std::to_string(centre.y) + "," + std::to_string(centre.z) + ",yfov=45";
    const double world = worldError(b, dracoPositionErrors(draco));
    const double pixels = world * req.height / (2 * std::tan(yfov * M_PI / 360) * nearest);
    const int neighbourhood = std::max(1, int(std::ceil(pixels)));
    std::printf("2CylinderEngine: vertices move <= %.4g world units, %.3f px at the nearest depth: neighbourhood %d px\n",
                world, pixels, neighbourhood);
    for (const char* renderer : {"direct", "indirect"}) {
        req.renderer = renderer;
        req.debug = DebugView::BaseColor;
        const Image ra = render(a, req).image, rb = render(b, req).image;
        EXPECT_GT(contentPixels(ra), 10000u);
        const uint64_t ab = unexplained(ra, rb, neighbourhood, 1), ba = unexplained(rb, ra, neighbourhood, 1);
        const ImageDiff d = diffImages(ra, rb);
        std::printf("%s basecolor: max diff %d, %llu pixels differ; unexplained by the %d px neighbourhood: %llu, %llu\n",
                    renderer, d.maxDiff, (unsigned long long)d.differingPixels, neighbourhood, (unsigned long long)ab,
                    (unsigned long long)ba);
        EXPECT_EQ(ab, 0u) << renderer;
        EXPECT_EQ(ba, 0u) << renderer;
        req.debug = DebugView::None;
        const ImageDiff lit = diffImages(render(a, req).image, render(b, req).image);
        std::printf("%s lit: max diff %d, %llu pixels differ, rmse %.3f\n", renderer, lit.maxDiff,
                    (unsigned long long)lit.differingPixels, lit.rmse);
    }
}

#else

TEST_F(CompressedRender, DracoCylinderEngineWithinItsQuantization) {
    GTEST_SKIP() << "this build has no draco decoder (cmake/optional_decoders.cmake)";
}

#endif

} // namespace
