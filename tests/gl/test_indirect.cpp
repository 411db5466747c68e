// The GPU-driven renderer against the direct one and against itself: same image, every rung alike, culling
// invisible, deterministic, GL calls flat in the object count, commands consistent with the mesh table.
#include "gl_test.h"

#include "breach/assets/synthetic.h"
#include "breach/render/cull_reference.h"
#include "breach/render/indirect_renderer.h"
#include "breach/render/make_renderer.h"
#include "breach/render/target.h"
#include "breach/gl/loader.h"

#include <cmath>
#include <cstring>
#include <map>

#include <glm/gtc/matrix_transform.hpp>

#include <set>

using namespace breach;
using namespace breach::test;

namespace {
// Thresholds, RMSE on 0..255 (see tests/README.md): float32 vertices differ from the direct renderer only in
// float rounding order (a handful of edge pixels by 1 level); packed vertices add octahedral-normal and per-mesh UV
// quantisation (unorm16 over the mesh's UV rectangle within 1/64 texel, else float), whose worst case among the
// goldens is the milk truck's texture atlas sampled NEAREST_MIPMAP_LINEAR (measured 0.12 at 320x240).
constexpr double kFloat32Rmse = 0.1;
constexpr double kPackedRmse = 0.5;
// Per-pixel bounds (at most N pixels may differ by more than T levels), from llvmpipe at 320x240 over the ten
// scenes of testScenes(), identical on OSMesa and EGL. float32: at most 24 pixels differ and none by more than
// 1 (synthetic); T = 2, N = 0 keeps a level of margin and fails any missing object. Packed: most scenes differ
// by at most 1; the milk truck's atlas seams put 4 pixels over 4 levels and 3 over 8 (64 levels) since the CPU mip
// chains (scene/texture_mips.h: a sharper Kaiser filter than the driver's box, so neighbouring atlas charts differ
// more at a seam's NEAREST_MIPMAP_LINEAR sample; 2 and 1 with a box chain), tiled-uvs 4 over 4 and none over 8:
// T = 8, N = 4.
constexpr PixelBound kFloat32Bound{2, 0};
constexpr PixelBound kPackedBound{8, 4};
// Far from the origin vs at it (the anchor keeps float positions small): measured 0 pixels differ.
constexpr PixelBound kFarBound{2, 2};
// tiled-uvs repeats its textures over UVs of up to -20..+20 with texels near a pixel, and quantises some meshes at
// the rule's error bound: packed must stay at 60 dB PSNR or more (measured 63.6; 35.6 with the half UVs it
// replaced, which resolve 1/64 at |u| = 16).
constexpr double kTiledPackedMinPsnr = 60.0;

Scene synthetic(uint32_t objects, uint32_t meshes = 10, uint32_t seed = 3) {
    SyntheticParams p;
    p.objects = objects;
    p.meshes = meshes;
    p.seed = seed;
    return makeSyntheticScene(p);
}

RenderRequest indirect(DrawPath path = DrawPath::Auto) {
    RenderRequest r;
    r.renderer = "indirect";
    r.options.path = path;
    return r;
}

class IndirectScenes : public GlTest, public ::testing::WithParamInterface<TestScene> {};
class Indirect : public GlTest {};
} // namespace

TEST_P(IndirectScenes, MatchesDirectOnEveryRungAndLayout) {
    const TestScene& c = GetParam();
    std::string s = c.locate(c.path);
    if (s.empty()) GTEST_SKIP() << c.path << " is not on this machine";
    Scene scene = loadOrFail(s, testSceneLights(c));
    RenderRequest d;
    d.camera = c.camera;
    RenderResult direct = render(scene, d);

    RenderRequest r = indirect(DrawPath::Mdi);
    r.camera = c.camera;
    r.options.vertexFormat = VertexFormatChoice::Float32;
    RenderResult f32 = render(scene, r);
    ImageDiff df = diffImages(direct.image, f32.image);
    EXPECT_LE(df.rmse, kFloat32Rmse) << "float32 vs direct: psnr " << df.psnr;
    expectWithin(df, kFloat32Bound, "float32 vs direct");
    EXPECT_EQ(f32.counters.visible >= direct.counters.visible, true) << "GPU culling must be conservative";

    r.options.vertexFormat = VertexFormatChoice::Packed;
    RenderResult packed = render(scene, r);
    ImageDiff dp = diffImages(direct.image, packed.image);
    EXPECT_LE(dp.rmse, kPackedRmse) << "packed vs direct: psnr " << dp.psnr << " max_diff " << dp.maxDiff;
    expectWithin(dp, kPackedBound, "packed vs direct");
    std::printf("%s: indirect vs direct: float32 rmse %.4f psnr %.1f (max %d), packed rmse %.4f psnr %.1f (max %d)\n",
                c.name, df.rmse, df.psnr, df.maxDiff, dp.rmse, dp.psnr, dp.maxDiff);
    std::printf("%s: pixels over 0/1/2/4/8/16: float32 %llu/%llu/%llu/%llu/%llu/%llu packed %llu/%llu/%llu/%llu/%llu/%llu\n",
                c.name, (unsigned long long)df.pixelsOver(0), (unsigned long long)df.pixelsOver(1),
                (unsigned long long)df.pixelsOver(2), (unsigned long long)df.pixelsOver(4),
                (unsigned long long)df.pixelsOver(8), (unsigned long long)df.pixelsOver(16),
                (unsigned long long)dp.pixelsOver(0), (unsigned long long)dp.pixelsOver(1),
                (unsigned long long)dp.pixelsOver(2), (unsigned long long)dp.pixelsOver(4),
                (unsigned long long)dp.pixelsOver(8), (unsigned long long)dp.pixelsOver(16));
    const std::string name = c.name;
    if (name == "tiled-uvs") {
        EXPECT_GE(dp.psnr, kTiledPackedMinPsnr) << "packed vs direct on repeating UVs: rmse " << dp.rmse;
    }
    if (name == "mixed-uvs") {
        // Meshes with and without UVs share a textured material: both renderers draw the UV-less ones untextured,
        // so even packed vertices agree within the float32 thresholds (a textured one would be off by far more).
        EXPECT_LE(dp.rmse, kFloat32Rmse) << "packed vs direct: psnr " << dp.psnr;
        expectWithin(dp, kFloat32Bound, "packed vs direct, mixed UVs");
    }

    // Every rung draws the same pixels (same commands, same shaders but for where the object id comes from).
    for (DrawPath p : {DrawPath::Mdic, DrawPath::BaseInstance}) {
        r.options.path = p;
        RenderResult other = render(scene, r);
        EXPECT_EQ(other.image.rgba, packed.image.rgba) << "rung " << int(p);
    }
    // The CPU-command comparison variants share pool, buffers and shaders: same pixels but for draw order.
    for (const char* variant : {"mdi-cpu", "instanced"}) {
        RenderRequest v = r;
        v.renderer = variant;
        v.options.path = DrawPath::Auto;
        RenderResult other = render(scene, v);
        ImageDiff dv = diffImages(packed.image, other.image);
        EXPECT_LE(dv.rmse, kFloat32Rmse) << variant;
        expectWithin(dv, kFloat32Bound, std::string(variant) + " vs indirect");
        EXPECT_EQ(other.counters.visible, direct.counters.visible) << variant << " culls with the CPU reference";
    }
    // Culling changes no pixel.
    r.options.path = DrawPath::Mdic;
    r.options.cull = CullMode::None;
    RenderResult all = render(scene, r);
    EXPECT_EQ(all.image.rgba, packed.image.rgba);
    EXPECT_EQ(all.counters.visible, scene.objects.size());
}

INSTANTIATE_TEST_SUITE_P(Scenes, IndirectScenes, ::testing::ValuesIn(testScenes()),
                         [](const ::testing::TestParamInfo<TestScene>& i) { return testSceneParamName(i.param); });

TEST_F(Indirect, RunOneEqualsRunTwoBitExactIncludingCommands) {
    Scene s = synthetic(1500);
    RenderRequest r = indirect(DrawPath::Mdic);
    r.camera = "eye=0,10,40,target=30,0,-20,yfov=60";
    std::vector<gpu::DrawCommand> first, second;
    r.inspect = [&](Renderer& rr, ViewGpu& v) { first = static_cast<IndirectRenderer&>(rr).dumpCommands(v).commands; };
    RenderResult a = render(s, r);
    r.inspect = [&](Renderer& rr, ViewGpu& v) { second = static_cast<IndirectRenderer&>(rr).dumpCommands(v).commands; };
    RenderResult b = render(s, r);
    EXPECT_EQ(a.image.rgba, b.image.rgba);
    ASSERT_EQ(first.size(), second.size());
    EXPECT_EQ(0, std::memcmp(first.data(), second.data(), first.size() * sizeof(gpu::DrawCommand)));
}

TEST_F(Indirect, CommandsAgreeWithMeshTableAndVisibleCount) {
    Scene s = synthetic(3000, 12);
    for (DrawPath path : {DrawPath::Mdic, DrawPath::Mdi}) {
        SCOPED_TRACE(int(path));
        RenderRequest r = indirect(path);
        r.camera = "eye=0,10,40,target=30,0,-20,yfov=60";
        View view;
        std::string why;
        ASSERT_TRUE(makeViewFromArgument(r.camera, s, r.width, r.height, view, why));
        IndirectRenderer::CommandDump dump;
        uint32_t meshCount = 0;
        std::vector<gpu::MeshRecord> table;
        r.inspect = [&](Renderer& rr, ViewGpu& v) {
            auto& ir = static_cast<IndirectRenderer&>(rr);
            dump = ir.dumpCommands(v);
            meshCount = ir.scene().pool().tableSize();
            for (uint32_t m = 0; m < meshCount; ++m) table.push_back(ir.scene().pool().record(m));
        };
        RenderResult res = render(s, r);
        const auto stats = res.counters;
        uint64_t drawn = 0;
        std::set<uint32_t> objects;
        for (const gpu::DrawCommand& c : dump.commands) {
            if (c.instanceCount == 0) continue;
            ++drawn;
            ASSERT_EQ(c.instanceCount, 1u);
            ASSERT_LT(c.baseInstance, s.objects.size());
            EXPECT_TRUE(objects.insert(c.baseInstance).second) << "object drawn twice";
            // The command is exactly its mesh's range.
            bool found = false;
            for (const gpu::MeshRecord& m : table)
                if (m.range.x == c.firstIndex && m.range.y == c.count && m.range.z == c.baseVertex) found = true;
            EXPECT_TRUE(found) << "command does not match any mesh record";
            EXPECT_EQ(c.count, s.meshes[s.objects[c.baseInstance].mesh].indices.size());
        }
        uint64_t sumDraws = 0;
        for (uint32_t n : dump.bucketDraws) sumDraws += n;
        EXPECT_EQ(drawn, sumDraws);
        EXPECT_EQ(drawn, stats.visible);
        EXPECT_LT(drawn, s.objects.size()); // the camera sees part of the slab
        // Conservative: every object the double reference sees is drawn.
        for (uint32_t i = 0; i < s.objects.size(); ++i) {
            if (objectInFrustum(view, s.meshes[s.objects[i].mesh], s.objects[i].world)) {
                EXPECT_TRUE(objects.count(i)) << "visible object " << i << " was culled";
            }
        }
    }
}

TEST_F(Indirect, GlCallsDoNotGrowWithObjectCount) {
    // Looking away from the slab keeps llvmpipe's raster work small; the CPU-side sequence is the same.
    std::map<DrawPath, uint64_t> calls1k;
    for (uint32_t n : {1000u, 64000u}) {
        Scene s = synthetic(n);
        for (DrawPath path : {DrawPath::Mdi, DrawPath::Mdic}) {
            RenderRequest r = indirect(path);
            r.frames = 3;
            r.width = r.height = 64;
            r.camera = "eye=0,500,0,target=0,1000,1";
            RenderResult res = render(s, r);
            if (n == 1000) {
                calls1k[path] = res.counters.glCalls;
            } else {
                EXPECT_EQ(res.counters.glCalls, calls1k[path]) << "path " << int(path);
            }
            std::printf("objects %u path %d: gl_calls %llu draw_calls %llu\n", n, int(path),
                        (unsigned long long)res.counters.glCalls, (unsigned long long)res.counters.drawCalls);
        }
    }
}

TEST_F(Indirect, FarFromOriginRendersTheSameImage) {
    Scene s = synthetic(200);
    RenderRequest r = indirect();
    r.camera = "eye=2,3,40,target=0,0,0";
    RenderResult near = render(s, r);
    const glm::dvec3 offset(1.0e7, -3.0e6, 2.5e7);
    for (Object& o : s.objects) o.world = glm::translate(glm::dmat4(1.0), offset) * o.world;
    r.camera = "eye=" + std::to_string(2 + offset.x) + "," + std::to_string(3 + offset.y) + "," +
               std::to_string(40 + offset.z) + ",target=" + std::to_string(offset.x) + "," + std::to_string(offset.y) +
               "," + std::to_string(offset.z);
    RenderResult far = render(s, r);
    // Both frames show the scene (two blank frames would compare equal), and they agree pixel by pixel.
    const uint64_t pixels = uint64_t(near.image.width) * near.image.height;
    EXPECT_GT(contentPixels(near.image), pixels / 20); // measured 10%
    EXPECT_GT(contentPixels(far.image), pixels / 20);
    ImageDiff d = diffImages(near.image, far.image);
    EXPECT_LT(d.rmse, 0.5) << "psnr " << d.psnr << " max_diff " << d.maxDiff;
    expectWithin(d, kFarBound, "far vs near");
    std::printf("far vs near: %llu pixels differ, max %d; content %llu / %llu pixels\n",
                (unsigned long long)d.differingPixels, d.maxDiff, (unsigned long long)contentPixels(far.image),
                (unsigned long long)pixels);
}

TEST_F(Indirect, NonFiniteTransformsAreNeverDrawn) {
    Scene s = synthetic(300);
    RenderRequest r = indirect(DrawPath::Mdic);
    r.options.cull = CullMode::None;
    r.camera = "eye=0,30,120,target=0,0,0"; // auto would frame the NaN bounds
    RenderResult clean = render(s, r);
    s.objects[5].world[3][0] = std::nan("");
    s.objects[9].world[1][1] = INFINITY;
    RenderResult dirty = render(s, r);
    EXPECT_EQ(dirty.counters.visible, s.objects.size() - 2);
    EXPECT_EQ(clean.counters.visible, s.objects.size());
}

TEST_F(Indirect, PartialUpdatesMatchTheDirectRenderer) {
    // Frame 0 uploads everything; later frames move a few objects through the scatter path.
    Scene s = synthetic(400);
    auto run = [&](const std::string& renderer) {
        RenderRequest r;
        r.renderer = renderer;
        r.frames = 3;
        r.camera = "gltf";
        // Move a few objects between frames.
        r.beforeFrame = [&](World& world, uint32_t f) {
            if (f > 0)
                for (uint32_t i : {3u, 50u, 51u, 399u})
                    world.setTransform(i, glm::translate(glm::dmat4(1.0), glm::dvec3(0, 2.0 * f, 0)) * s.objects[i].world);
        };
        return render(s, r).image;
    };
    Image d = run("direct"), i = run("indirect");
    ImageDiff diff = diffImages(d, i);
    EXPECT_LE(diff.rmse, kPackedRmse);
    // And the moved objects really moved: compare with the unmoved scene.
    Image still = render(s, [] { RenderRequest r; r.renderer = "indirect"; r.camera = "gltf"; return r; }()).image;
    EXPECT_NE(still.rgba, i.rgba);
}

TEST_F(Indirect, AnimatedMatchesDirect) {
    Scene s = synthetic(500);
    RenderRequest d;
    d.animate = true;
    d.frames = 4;
    d.camera = "gltf";
    RenderRequest r = d;
    r.renderer = "indirect";
    ImageDiff diff = diffImages(render(s, d).image, render(s, r).image);
    EXPECT_LE(diff.rmse, kPackedRmse) << "psnr " << diff.psnr;
}

TEST_F(Indirect, EveryPipelineBucketMatchesDirect) {
    // Opaque, double-sided, alpha-masked and blended objects in one scene: buckets, face culling, back-to-front.
    Scene s = synthetic(1200);
    assignEveryPipelineBucket(s);
    RenderRequest d;
    d.camera = "gltf";
    RenderResult direct = render(s, d);
    for (const char* variant : {"indirect", "mdi-cpu", "instanced"}) {
        RenderRequest r = d;
        r.renderer = variant;
        r.options.vertexFormat = VertexFormatChoice::Float32;
        RenderResult res = render(s, r);
        ImageDiff diff = diffImages(direct.image, res.image);
        EXPECT_LE(diff.rmse, kFloat32Rmse) << variant << " psnr " << diff.psnr << " max " << diff.maxDiff;
    }
}

TEST_F(Indirect, UnavailableRungIsAClearError) {
    // Bindless is absent on llvmpipe; asking for it fails at init with a reason, not a GL error.
    gl::ContextInfo info = gl::queryContextInfo();
    if (info.has("GL_ARB_bindless_texture")) GTEST_SKIP() << "this driver has bindless textures";
    Scene s = synthetic(10);
    World world(s);
    RenderOptions o;
    o.textures = TextureChoice::Bindless;
    IndirectRenderer r;
    std::string why;
    EXPECT_FALSE(r.init(world, o, why));
    EXPECT_EQ(why, "GL_ARB_bindless_texture is not available on this driver");
}

TEST(IndirectAuto, RungAndFetchFollowTheDriver) {
    // auto's choices from what the driver reports (bench/RESULTS.md has the measurements behind them).
    auto driver = [](const char* renderer, int major, int minor, std::set<std::string> ext) {
        gl::ContextInfo i;
        i.renderer = renderer;
        i.major = major;
        i.minor = minor;
        i.extensions = std::move(ext);
        return i;
    };
    const gl::ContextInfo nvidia = driver("NVIDIA H100 80GB HBM3/PCIe/SSE2", 4, 6, {});
    const gl::ContextInfo llvmpipe = driver("llvmpipe (LLVM 15.0.6, 256 bits)", 4, 5,
                                            {"GL_ARB_shader_draw_parameters", "GL_ARB_indirect_parameters"});
    EXPECT_EQ(IndirectRenderer::defaultPath(nvidia), DrawPath::Mdic); // GL 4.6 has the count draw
    EXPECT_EQ(IndirectRenderer::defaultPath(llvmpipe), DrawPath::Mdi); // the count draw stalls a software rasteriser
    EXPECT_EQ(IndirectRenderer::defaultPath(driver("a GPU", 4, 5, {"GL_ARB_shader_draw_parameters",
                                                                   "GL_ARB_indirect_parameters"})),
              DrawPath::Mdic);
    EXPECT_EQ(IndirectRenderer::defaultPath(driver("a GPU", 4, 5, {"GL_ARB_shader_draw_parameters"})), DrawPath::Mdi);
    EXPECT_EQ(IndirectRenderer::defaultPath(driver("a GPU", 4, 5, {"GL_ARB_indirect_parameters"})),
              DrawPath::BaseInstance); // no gl_DrawID / gl_BaseInstance in the shader
    // The CPU-command variants know their count on the CPU: mdi wherever the GPU cull would take mdic.
    for (SourceKind cpu : {SourceKind::CpuMdi, SourceKind::CpuInstanced}) {
        EXPECT_EQ(IndirectRenderer::defaultPath(nvidia, cpu), DrawPath::Mdi);
        EXPECT_EQ(IndirectRenderer::defaultPath(llvmpipe, cpu), DrawPath::Mdi);
        EXPECT_EQ(IndirectRenderer::defaultPath(driver("a GPU", 4, 5, {"GL_ARB_indirect_parameters"}), cpu),
                  DrawPath::BaseInstance);
    }
    EXPECT_EQ(IndirectRenderer::defaultFetch(nvidia), VertexFetch::Pull);
    EXPECT_EQ(IndirectRenderer::defaultFetch(llvmpipe), VertexFetch::Attributes);
}

TEST_F(Indirect, AutoRungOfTheCpuCommandVariantsIsNeverTheCountDraw) {
    // mdi-cpu and instanced write their commands on the CPU: whatever auto is for the GPU cull, theirs is not mdic.
    Scene s = synthetic(10);
    World world(s);
    for (const char* variant : {"indirect", "mdi-cpu", "instanced"}) {
        std::string why;
        auto r = makeRenderer(variant, why);
        ASSERT_TRUE(r) << why;
        ASSERT_TRUE(r->init(world, RenderOptions{}, why)) << variant << ": " << why;
        const std::string expect =
            std::string(variant) == "indirect"
                ? (IndirectRenderer::defaultPath(gl::queryContextInfo()) == DrawPath::Mdic ? "mdic" : "mdi")
                : "mdi";
        EXPECT_EQ(r->pathName(), expect) << variant;
    }
}
