// Hi-Z depth pyramid (render/depth_pyramid.h, glsl/depth_pyramid.comp) against a CPU reference: every level of the
// pyramid of random reversed-Z depths (exact 0 and 1 among them) at power-of-two, odd, thin and 1x1 sizes equals the
// reference min-reduction bit for bit; and hizFarthest (glsl/hiz.glsl) over random rectangles reads at most 2x2
// texels, returns the minimum of the reference texels it reads, and never more than the true minimum over the
// rectangle's pixels (conservative: it never claims an occluder nearer than the rectangle's farthest pixel).
#include "gl_test.h"

#include "breach/gl/handles.h"
#include "breach/gl/shader.h"
#include "breach/render/depth_pyramid.h"
#include "shared/constants.h"

#include <algorithm>
#include <random>

using namespace breach;
using namespace breach::test;

namespace {

using Level = std::vector<float>; // rows of width, row 0 first (texture coordinates, as texelFetch sees them)

struct Reference {
    uint32_t width = 0, height = 0;
    std::vector<Level> levels;
    uint32_t w(uint32_t l) const { return std::max(width >> l, 1u); }
    uint32_t h(uint32_t l) const { return std::max(height >> l, 1u); }
    float at(uint32_t l, uint32_t x, uint32_t y) const { return levels[l][size_t(y) * w(l) + x]; }
};

Reference reference(const std::vector<float>& depth, uint32_t width, uint32_t height) {
    Reference r;
    r.width = nextPowerOfTwo(width);
    r.height = nextPowerOfTwo(height);
    Level l0(size_t(r.width) * r.height, 0.0f);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) l0[size_t(y) * r.width + x] = depth[size_t(y) * width + x];
    r.levels.push_back(l0);
    for (uint32_t l = 1; std::max(r.width, r.height) >> (l - 1) > 1; ++l) {
        Level next(size_t(r.w(l)) * r.h(l));
        for (uint32_t y = 0; y < r.h(l); ++y)
            for (uint32_t x = 0; x < r.w(l); ++x) {
                const uint32_t x0 = std::min(2 * x, r.w(l - 1) - 1), x1 = std::min(2 * x + 1, r.w(l - 1) - 1);
                const uint32_t y0 = std::min(2 * y, r.h(l - 1) - 1), y1 = std::min(2 * y + 1, r.h(l - 1) - 1);
                next[size_t(y) * r.w(l) + x] = std::min(std::min(r.at(l - 1, x0, y0), r.at(l - 1, x1, y0)),
                                                        std::min(r.at(l - 1, x0, y1), r.at(l - 1, x1, y1)));
            }
        r.levels.push_back(next);
    }
    return r;
}

gl::Texture depthTexture(const std::vector<float>& depth, uint32_t w, uint32_t h) {
    gl::Texture t = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(t.get(), 1, GL_DEPTH_COMPONENT32F, GLsizei(w), GLsizei(h));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTextureSubImage2D(t.get(), 0, 0, 0, GLsizei(w), GLsizei(h), GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
    return t;
}

class DepthPyramidTest : public GlTest {};

} // namespace

TEST_F(DepthPyramidTest, EveryLevelIsTheMinimumOfWhatItCoversAtAnySize) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> uni(0.0f, 1.0f);
    DepthPyramid pyramid;
    std::string why;
    ASSERT_TRUE(pyramid.create(why)) << why;
    gl::Program query = gl::buildProgram({{GL_COMPUTE_SHADER, "tests/hiz_query.comp"}}, {}, why);
    ASSERT_TRUE(query) << why;
    const std::pair<uint32_t, uint32_t> sizes[] = {{1, 1}, {2, 2}, {3, 5}, {37, 23}, {320, 180}, {1000, 3}, {257, 129}, {64, 64}};
    for (const auto& [w, h] : sizes) {
        SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
        std::vector<float> depth(size_t(w) * h);
        for (float& d : depth) {
            const uint32_t k = uint32_t(rng() % 16);
            d = k == 0 ? 0.0f : k == 1 ? 1.0f : uni(rng); // the far plane, the near plane, anything between
        }
        const gl::Texture src = depthTexture(depth, w, h);
        pyramid.build(src.get(), w, h);
        const Reference ref = reference(depth, w, h);
        ASSERT_EQ(pyramid.width(), ref.width);
        ASSERT_EQ(pyramid.height(), ref.height);
        ASSERT_EQ(pyramid.levels(), ref.levels.size());
        for (uint32_t l = 0; l < pyramid.levels(); ++l) {
            Level got(size_t(ref.w(l)) * ref.h(l));
            glGetTextureImage(pyramid.texture(), GLint(l), GL_RED, GL_FLOAT, GLsizei(got.size() * 4), got.data());
            EXPECT_TRUE(got == ref.levels[l]) << "level " << l;
        }

        // hizFarthest on random rectangles of the pyramid's level 0 (the padding included).
        const uint32_t count = 2000;
        std::vector<glm::ivec4> rects(count);
        for (glm::ivec4& r : rects) {
            const uint32_t x0 = uint32_t(rng() % ref.width), y0 = uint32_t(rng() % ref.height);
            const uint32_t x1 = std::min<uint32_t>(ref.width - 1, x0 + uint32_t(rng() % 3 == 0 ? rng() % ref.width : rng() % 9));
            const uint32_t y1 = std::min<uint32_t>(ref.height - 1, y0 + uint32_t(rng() % 3 == 0 ? rng() % ref.height : rng() % 9));
            r = glm::ivec4(int(x0), int(y0), int(x1), int(y1));
        }
        gl::Buffer in = gl::createBuffer(), out = gl::createBuffer();
        glNamedBufferStorage(in.get(), GLsizeiptr(count * sizeof(glm::ivec4)), rects.data(), 0);
        glNamedBufferStorage(out.get(), GLsizeiptr(count * 4), nullptr, GL_DYNAMIC_STORAGE_BIT);
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestInputBinding, in.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTestOutputBinding, out.get());
        glBindTextureUnit(GLuint(gpu::kHizPyramidUnit), pyramid.texture());
        glUseProgram(query.get());
        glUniform1ui(gpu::kLocTestCount, count);
        glUniform1i(gpu::kLocTestLevels, GLint(pyramid.levels()));
        glDispatchCompute((count + 63) / 64, 1, 1);
        glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
        glUseProgram(0);
        glBindTextureUnit(GLuint(gpu::kHizPyramidUnit), 0);
        std::vector<float> farthest(count);
        glGetNamedBufferSubData(out.get(), 0, GLsizeiptr(count * 4), farthest.data());
        size_t equalToTrueMin = 0;
        for (uint32_t i = 0; i < count; ++i) {
            const glm::ivec4 r = rects[i];
            float trueMin = 1.0f;
            for (int y = r.y; y <= r.w; ++y)
                for (int x = r.x; x <= r.z; ++x) trueMin = std::min(trueMin, ref.at(0, uint32_t(x), uint32_t(y)));
            const int extent = std::max(r.z - r.x, r.w - r.y);
            int level = 0;
            while ((1 << level) <= extent) ++level;
            level = std::min(level, int(ref.levels.size()) - 1);
            const uint32_t ax = uint32_t(r.x) >> level, ay = uint32_t(r.y) >> level, bx = uint32_t(r.z) >> level,
                           by = uint32_t(r.w) >> level;
            ASSERT_LE(bx - ax, 1u);
            ASSERT_LE(by - ay, 1u);
            const float expected = std::min(std::min(ref.at(uint32_t(level), ax, ay), ref.at(uint32_t(level), bx, ay)),
                                            std::min(ref.at(uint32_t(level), ax, by), ref.at(uint32_t(level), bx, by)));
            EXPECT_EQ(farthest[i], expected) << "rect " << i;
            EXPECT_LE(farthest[i], trueMin) << "rect " << i << " claims an occluder nearer than a pixel it covers";
            equalToTrueMin += farthest[i] == trueMin;
        }
        std::printf("hiz %ux%u: %u levels, %.1f KiB; %zu of %u rectangles read exactly their minimum\n", w, h,
                    pyramid.levels(), double(pyramid.bytes()) / 1024.0, equalToTrueMin, count);
    }
}
