// Sampler state per texture (glTF samplers: wrapS/wrapT repeat, clamp-to-edge, mirrored repeat; min/mag filters) in
// every texture path: the direct renderer's one texture object per texture, the GPU-driven renderer's texture arrays
// (textures are grouped into arrays by size, encoding and sampler state, material_table.cpp) and, where the driver
// has it, bindless handles. Six quads of one 8x8 checker texture, each with its own sampler, UVs from -1.5 to 2.5:
// every path draws the direct renderer's frame, and the samplers really differ (each quad against the others).
#include "gl_test.h"

#include <cstdio>

using namespace breach;
using namespace breach::test;

namespace samplers { // named, tests included: the GL tests are unity-built

constexpr uint32_t kRepeat = 10497, kClamp = 33071, kMirror = 33648, kNearest = 9728, kLinear = 9729;

Texture checker(uint32_t wrapS, uint32_t wrapT, uint32_t filter) {
    Texture t;
    t.name = "checker";
    t.width = t.height = 8;
    std::vector<uint8_t> px(8 * 8 * 4);
    for (uint32_t y = 0; y < 8; ++y)
        for (uint32_t x = 0; x < 8; ++x) {
            uint8_t* p = &px[(y * 8 + x) * 4];
            p[0] = uint8_t(x * 32); // a gradient one way: mirrored and repeated UVs differ
            p[1] = uint8_t(y * 32);
            p[2] = (x + y) % 2 ? 255 : 0;
            p[3] = 255;
        }
    t.rgba8 = std::move(px);
    t.wrapS = wrapS;
    t.wrapT = wrapT;
    t.minFilter = filter;
    t.magFilter = filter;
    return t;
}

// Six quads in two rows, each its own material and texture (same texels, its own sampler).
Scene quads() {
    const uint32_t samplers[6][3] = {{kRepeat, kRepeat, kNearest}, {kClamp, kClamp, kNearest}, {kMirror, kMirror, kNearest},
                                     {kRepeat, kClamp, kLinear},   {kMirror, kRepeat, kLinear}, {kClamp, kMirror, kLinear}};
    Scene s;
    for (int k = 0; k < 6; ++k) {
        s.textures.push_back(checker(samplers[k][0], samplers[k][1], samplers[k][2]));
        Material m;
        m.baseColorTexture = k;
        s.materials.push_back(m);
        Mesh q;
        q.name = "quad";
        const float x0 = -1.5f + float(k % 3), y0 = k < 3 ? 0.05f : -0.95f;
        q.positions = {{x0, y0, 0}, {x0 + 0.9f, y0, 0}, {x0 + 0.9f, y0 + 0.9f, 0}, {x0, y0 + 0.9f, 0}};
        q.normals.assign(4, glm::vec3(0, 0, 1));
        q.uvs = {{-1.5f, -1.5f}, {2.5f, -1.5f}, {2.5f, 2.5f}, {-1.5f, 2.5f}};
        q.indices = {0, 1, 2, 0, 2, 3};
        q.material = k;
        computeBounds(q);
        s.meshes.push_back(q);
        Object o;
        o.name = "quad";
        o.mesh = uint32_t(k);
        o.material = uint32_t(k);
        s.objects.push_back(o);
    }
    return s;
}

RenderRequest request(const char* renderer, TextureChoice textures) {
    RenderRequest r;
    r.renderer = renderer;
    r.options.textures = textures;
    r.debug = DebugView::BaseColor; // the texels as sampled, no light
    r.camera = "eye=0,0,3.2,target=0,0,0,yfov=40";
    return r;
}

class Samplers : public GlTest {};

TEST_F(Samplers, EveryTexturePathSamplesWithEachTexturesSampler) {
    const Scene s = quads();
    const RenderResult direct = render(s, request("direct", TextureChoice::Auto));
    ASSERT_GT(contentPixels(direct.image), 320u * 240u / 4);
    // The six quads differ from each other: compare each quad's screen cell with the first's, shifted into it.
    const Image& img = direct.image;
    const auto cellDiffers = [&](int k) {
        const uint32_t cw = img.width / 3, ch = img.height / 2;
        uint64_t differ = 0;
        for (uint32_t y = ch / 4; y < ch * 3 / 4; ++y)
            for (uint32_t x = cw / 4; x < cw * 3 / 4; ++x) {
                const uint8_t* a = &img.rgba[((y + (k < 3 ? 0 : ch)) * img.width + x + uint32_t(k % 3) * cw) * 4];
                const uint8_t* b = &img.rgba[(y * img.width + x) * 4];
                differ += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
            }
        return differ;
    };
    for (int k = 1; k < 6; ++k) EXPECT_GT(cellDiffers(k), 100u) << "quad " << k << " samples like quad 0";
    for (const char* renderer : {"indirect", "mdi-cpu"}) {
        const RenderResult arrays = render(s, request(renderer, TextureChoice::Arrays));
        expectWithin(diffImages(direct.image, arrays.image), PixelBound{1, 0}, std::string(renderer) + " (arrays) vs direct");
    }
    if (!gl::queryContextInfo().has("GL_ARB_bindless_texture")) {
        std::printf("bindless: GL_ARB_bindless_texture is not on this driver; arrays only\n");
        return;
    }
    const RenderRequest bindless = request("indirect", TextureChoice::Bindless);
    expectWithin(diffImages(direct.image, render(s, bindless).image), PixelBound{1, 0}, "bindless vs direct");
}

} // namespace samplers
