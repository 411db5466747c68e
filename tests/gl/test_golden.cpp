// Golden images of real and synthetic scenes through the direct (reference) renderer.
// Threshold: RMSE <= 1.0 on the 0..255 scale. llvmpipe is deterministic for one Mesa build (run 1 == run 2 is
// tested bit-exact elsewhere); the margin absorbs rasteriser/LLVM code-generation changes between Mesa point
// releases, while any real regression (a missing object, a wrong colour, a shifted camera) costs far more.
#include "gl_test.h"

using namespace breach;
using namespace breach::test;

namespace {
constexpr double kGoldenRmse = 1.0;

struct GoldenCase {
    const char* name;
    std::string (*locate)(const std::string&);
    const char* path;   // scene file relative to its collection, or a synthetic spec (locate = nullptr)
    const char* camera;
};

std::string synthetic(const std::string& spec) { return spec; }

const GoldenCase kCases[] = {
    {"synthetic-2000x10", synthetic, "synthetic:objects=2000,meshes=10,seed=1", "gltf"},
    {"box-textured", assimpModel, "BoxTextured-glTF/BoxTextured.gltf", "eye=1.6,1.3,2.2,target=0,0,0"},
    {"2cylinder-engine", assimpModel, "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto"},
    {"cesium-milk-truck", sharedScene, "cesium-milk-truck/CesiumMilkTruck.gltf", "eye=4,2.2,6,target=0,1,0"},
    {"sponza-atrium", sharedScene, "dabrovic-sponza/sponza.gltf", "eye=-12,3,0,target=10,5,0,yfov=60"},
    {"fog-culling", sharedScene, "fog-culling/fog_culling.gltf", "eye=-20,12,120,target=20,0,0,yfov=60"},
    {"reciprocating-saw", sharedScene, "reciprocating-saw/ReciprocatingSaw.gltf", "auto"},
};

void PrintTo(const GoldenCase& c, std::ostream* os) { *os << c.name; }

class Golden : public GlTest, public ::testing::WithParamInterface<GoldenCase> {};
} // namespace

TEST_P(Golden, DirectMatchesGolden) {
    const GoldenCase& c = GetParam();
    std::string spec = c.locate(c.path);
    if (spec.empty()) GTEST_SKIP() << c.path << " is not on this machine (../shared/scenes or assimp-testmodels)";
    Scene scene = loadOrFail(spec);
    ASSERT_FALSE(scene.objects.empty());
    RenderRequest req;
    req.camera = c.camera;
    RenderResult r = render(scene, req);
    ASSERT_GT(r.counters.drawCalls, 0u);
    expectMatchesGolden(c.name, r.image, kGoldenRmse);
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<GoldenCase>& i) {
                             std::string n = i.param.name;
                             for (char& ch : n)
                                 if (!std::isalnum((unsigned char)ch)) ch = '_';
                             return n;
                         });
