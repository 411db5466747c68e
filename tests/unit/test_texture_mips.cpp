// CPU mip chains (scene/texture_mips.h): GL's level sizes, sRGB-correct averages, constant and unit-length
// invariants, alpha-test coverage per level, wrap modes at the borders, the usage each material slot gives, and
// bytes that do not change between runs or machines.
#include "breach/scene/texture_mips.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace breach;

namespace {

constexpr uint32_t kClampToEdge = 33071, kMirroredRepeat = 33648, kRepeat = 10497;

Texture makeTexture(uint32_t w, uint32_t h, bool srgb = true) {
    Texture t;
    t.width = w;
    t.height = h;
    t.srgb = srgb;
    t.rgba8.assign(size_t(w) * h * 4, 0);
    return t;
}

const uint8_t* texel(const Texture& t, const std::vector<uint8_t>& chain, uint32_t level, uint32_t x, uint32_t y) {
    const uint32_t w = mipLevelSize(t.width, level);
    const uint8_t* base = level == 0 ? t.rgba8.data() : chain.data() + mipLevelOffset(t.width, t.height, level);
    return base + (size_t(y) * w + x) * 4;
}

// Every texel of level l of chain, as (x, y, pointer to RGBA).
template <typename F>
void forEachTexel(const Texture& t, const std::vector<uint8_t>& chain, uint32_t level, F f) {
    for (uint32_t y = 0; y < mipLevelSize(t.height, level); ++y)
        for (uint32_t x = 0; x < mipLevelSize(t.width, level); ++x) f(x, y, texel(t, chain, level, x, y));
}

Texture checker(uint32_t size, bool srgb) {
    Texture t = makeTexture(size, size, srgb);
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            uint8_t* p = &t.rgba8.owned()[(size_t(y) * size + x) * 4];
            const uint8_t v = (x + y) % 2 ? 255 : 0;
            p[0] = p[1] = p[2] = v;
            p[3] = 255;
        }
    return t;
}

double srgbEncodeRef(double v) { return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }
double srgbDecodeRef(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

uint64_t fnv1a(const std::vector<uint8_t>& bytes) {
    uint64_t h = 1469598103934665603ull;
    for (uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
    return h;
}

TEST(TextureMips, LevelSizesAreGls) {
    EXPECT_EQ(mipLevelCount(1, 1), 1u);
    EXPECT_EQ(mipLevelCount(2, 1), 2u);
    EXPECT_EQ(mipLevelCount(1024, 1024), 11u);
    EXPECT_EQ(mipLevelCount(1023, 1), 10u); // floor(log2(1023)) + 1
    EXPECT_EQ(mipLevelCount(640, 480), 10u);
    EXPECT_EQ(mipLevelCount(5, 3), 3u);     // 5x3, 2x1, 1x1
    EXPECT_EQ(mipLevelCount(1, 37), 6u);    // 1x37, 1x18, 1x9, 1x4, 1x2, 1x1
    const uint32_t heights[] = {37, 18, 9, 4, 2, 1};
    for (uint32_t l = 0; l < 6; ++l) EXPECT_EQ(mipLevelSize(37, l), heights[l]) << l;
    EXPECT_EQ(mipLevelSize(5, 1), 2u);
    EXPECT_EQ(mipLevelSize(5, 2), 1u);
    EXPECT_EQ(mipLevelSize(5, 7), 1u);
    EXPECT_EQ(mipLevelOffset(5, 3, 1), 0u);
    EXPECT_EQ(mipLevelOffset(5, 3, 2), 2u * 1 * 4);
    EXPECT_EQ(mipChainBytes(5, 3), (2u * 1 + 1 * 1) * 4);
    EXPECT_EQ(mipChainBytes(1, 37), (18u + 9 + 4 + 2 + 1) * 4);
    EXPECT_EQ(mipChainBytes(1, 1), 0u);
    EXPECT_EQ(mipChainBytes(1024, 1024), (1024ull * 1024 * 4 - 4) / 3); // 4 * (4^10 - 1) / 3 texels' bytes
    for (auto [w, h] : {std::pair<uint32_t, uint32_t>{5, 3}, {1, 37}, {37, 1}, {33, 20}, {2, 2}}) {
        Texture t = makeTexture(w, h);
        EXPECT_EQ(buildMipChain(t, planFromEncoding(t)).size(), mipChainBytes(w, h)) << w << "x" << h;
    }
    EXPECT_TRUE(buildMipChain(makeTexture(1, 1), {}).empty());
}

// A one-texel black/white checker is pure Nyquist: the filter removes it entirely, leaving the average. In linear
// light that is 0.5, sRGB 188 (what the eye sees from afar); averaging the stored bytes would give 128, too dark.
TEST(TextureMips, SrgbCheckerAveragesInLinearLight) {
    const Texture t = checker(64, true);
    const std::vector<uint8_t> chain = buildMipChain(t, {TextureUsage::Color, kNoAlphaTest});
    ASSERT_EQ(chain.size(), mipChainBytes(64, 64));
    for (uint32_t l = 1; l < mipLevelCount(64, 64); ++l)
        forEachTexel(t, chain, l, [&](uint32_t x, uint32_t y, const uint8_t* p) {
            for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], 188) << "level " << l << " (" << x << ", " << y << ")";
            EXPECT_EQ(p[3], 255);
        });
}

TEST(TextureMips, LinearCheckerAveragesToHalf) {
    const Texture t = checker(64, false);
    const std::vector<uint8_t> chain = buildMipChain(t, {TextureUsage::Linear, kNoAlphaTest});
    for (uint32_t l = 1; l < mipLevelCount(64, 64); ++l)
        forEachTexel(t, chain, l, [&](uint32_t, uint32_t, const uint8_t* p) {
            for (int c = 0; c < 3; ++c) EXPECT_EQ(p[c], 128) << "level " << l; // 127.5 rounds up
        });
}

// Every byte value, every usage, every wrap, odd and non-square sizes: a constant stays exactly that constant.
// For Color this is also the sRGB tables' round trip (decode then encode gives the byte back).
TEST(TextureMips, ConstantStaysConstantOnEveryLevel) {
    for (uint32_t wrap : {kRepeat, kClampToEdge, kMirroredRepeat})
        for (TextureUsage usage : {TextureUsage::Color, TextureUsage::Linear})
            for (int v = 0; v < 256; v += (usage == TextureUsage::Color ? 1 : 5)) {
                Texture t = makeTexture(37, 6, usage == TextureUsage::Color);
                t.wrapS = t.wrapT = wrap;
                for (size_t i = 0; i < t.rgba8.size(); i += 4) {
                    t.rgba8.owned()[i] = uint8_t(v);
                    t.rgba8.owned()[i + 1] = uint8_t(255 - v);
                    t.rgba8.owned()[i + 2] = uint8_t(v / 2);
                    t.rgba8.owned()[i + 3] = uint8_t(255 - v / 3);
                }
                const std::vector<uint8_t> chain = buildMipChain(t, {usage, kNoAlphaTest});
                for (size_t i = 0; i < chain.size(); i += 4) {
                    ASSERT_EQ(chain[i], v) << "byte " << i << " wrap " << wrap;
                    ASSERT_EQ(chain[i + 1], 255 - v);
                    ASSERT_EQ(chain[i + 2], v / 2);
                    ASSERT_EQ(chain[i + 3], 255 - v / 3);
                }
            }
    // A constant unit normal (flat, +Z: 128, 128, 255 decodes to (0.004, 0.004, 1)) stays put too.
    Texture n = makeTexture(20, 9, false);
    for (size_t i = 0; i < n.rgba8.size(); i += 4) {
        n.rgba8.owned()[i] = n.rgba8.owned()[i + 1] = 128;
        n.rgba8.owned()[i + 2] = n.rgba8.owned()[i + 3] = 255;
    }
    const std::vector<uint8_t> chain = buildMipChain(n, {TextureUsage::Normal, kNoAlphaTest});
    for (size_t i = 0; i < chain.size(); i += 4)
        ASSERT_TRUE(chain[i] == 128 && chain[i + 1] == 128 && chain[i + 2] == 255 && chain[i + 3] == 255) << i;
}

// The encode is the exact rounding of the sRGB curve: a 2x1 texture's 1x1 level is the linear mean of its two
// texels (the two halves of the kernel weigh 0.5 each), which double-precision pow rounds to the same byte.
TEST(TextureMips, SrgbEncodeMatchesTheCurve) {
    int ties = 0;
    for (int a = 0; a < 256; a += 3)
        for (int b = 0; b < 256; b += 7) {
            Texture t = makeTexture(2, 1, true);
            t.rgba8 = {uint8_t(a), uint8_t(b), 0, 255, uint8_t(b), uint8_t(a), 255, 255};
            const std::vector<uint8_t> chain = buildMipChain(t, {TextureUsage::Color, kNoAlphaTest});
            ASSERT_EQ(chain.size(), 4u);
            const double mean = (srgbDecodeRef(a / 255.0) + srgbDecodeRef(b / 255.0)) / 2.0;
            const double exact = srgbEncodeRef(mean) * 255.0;
            if (std::abs(exact - std::floor(exact) - 0.5) < 1e-4) {
                ++ties; // float vs double decides a tie either way
                continue;
            }
            EXPECT_EQ(int(chain[0]), int(std::lround(exact))) << a << ", " << b;
            EXPECT_EQ(int(chain[1]), int(std::lround(exact))) << a << ", " << b;
            const double blue = srgbEncodeRef(0.5) * 255.0; // 0 and 255 mixed: 187.5 + 0.02
            EXPECT_EQ(int(chain[2]), int(std::lround(blue)));
        }
    EXPECT_LT(ties, 10);
}

// Random unit normals (a rough surface): decoded, every level's texels are unit length within 8-bit rounding,
// where a plain average (Linear) shortens them.
TEST(TextureMips, NormalMapsStayUnitLength) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    for (auto [w, h] : {std::pair<uint32_t, uint32_t>{64, 64}, {45, 17}}) {
        Texture t = makeTexture(w, h, false);
        for (size_t i = 0; i < t.rgba8.size(); i += 4) {
            const glm::vec3 n = glm::normalize(glm::vec3(d(rng), d(rng), 0.3f + std::abs(d(rng))));
            for (int c = 0; c < 3; ++c) t.rgba8.owned()[i + c] = uint8_t(std::lround((n[c] * 0.5f + 0.5f) * 255.0f));
            t.rgba8.owned()[i + 3] = 255;
        }
        auto worst = [&](TextureUsage usage) {
            const std::vector<uint8_t> chain = buildMipChain(t, {usage, kNoAlphaTest});
            double far = 0.0;
            for (uint32_t l = 1; l < mipLevelCount(w, h); ++l)
                forEachTexel(t, chain, l, [&](uint32_t, uint32_t, const uint8_t* p) {
                    const glm::vec3 n = glm::vec3(p[0], p[1], p[2]) / 255.0f * 2.0f - 1.0f;
                    far = std::max(far, std::abs(double(glm::length(n)) - 1.0));
                });
            return far;
        };
        EXPECT_LT(worst(TextureUsage::Normal), 0.008) << w << "x" << h; // sqrt(3) * 1/255 = 0.0068 at worst
        EXPECT_GT(worst(TextureUsage::Linear), 0.2) << "the rough map shortens normals when only averaged";
    }
}

// A random cut-out mask (30% of texels opaque, the rest clear, like foliage): plain filtering smears it to alpha
// ~0.3 everywhere, under the 0.5 cutoff, so distant levels vanish. Coverage preservation keeps each level's passing
// fraction within half a texel of level 0's (the closest a count can get) plus 1%.
TEST(TextureMips, AlphaTestCoverageIsKeptPerLevel) {
    for (auto [w, h] : {std::pair<uint32_t, uint32_t>{128, 128}, {100, 37}}) {
        Texture t = makeTexture(w, h);
        std::mt19937 rng(11);
        for (size_t i = 0; i < t.rgba8.size(); i += 4) {
            t.rgba8.owned()[i] = uint8_t(rng());
            t.rgba8.owned()[i + 3] = rng() % 100 < 30 ? 255 : 0;
        }
        auto coverage = [&](const std::vector<uint8_t>& chain, uint32_t l) {
            size_t pass = 0, n = 0;
            forEachTexel(t, chain, l, [&](uint32_t, uint32_t, const uint8_t* p) { pass += p[3] >= 128, ++n; });
            return double(pass) / double(n);
        };
        const std::vector<uint8_t> kept = buildMipChain(t, {TextureUsage::Color, 0.5f});
        const std::vector<uint8_t> plain = buildMipChain(t, {TextureUsage::Color, kNoAlphaTest});
        const double c0 = coverage(t.rgba8.toVector(), 0);
        EXPECT_NEAR(c0, 0.3, 0.02);
        double plainWorst = 0.0;
        for (uint32_t l = 1; l < mipLevelCount(w, h); ++l) {
            const double texels = double(mipLevelSize(w, l)) * mipLevelSize(h, l);
            EXPECT_NEAR(coverage(kept, l), c0, 0.5 / texels + 0.01) << w << "x" << h << " level " << l;
            plainWorst = std::max(plainWorst, std::abs(coverage(plain, l) - c0));
        }
        EXPECT_GT(plainWorst, 0.25) << "without preservation the mask should thin out";
        // Only alpha is touched: colour is the plain chain's.
        for (size_t i = 0; i < kept.size(); i += 4) ASSERT_EQ(kept[i], plain[i]);
    }
}

// One white column at the right edge of a black texture: REPEAT carries it across to the left edge of level 1,
// CLAMP_TO_EDGE and MIRRORED_REPEAT do not (their left neighbours are black) and instead see more white beyond the
// right edge (the edge texel repeated; mirrored: the white column, then the black ones before it, so the kernel's
// negative lobes land on black and the edge is brightest). The same along T.
TEST(TextureMips, WrapModesDecideTheBorders) {
    auto firstAndLast = [](uint32_t wrap, bool alongT) {
        Texture t = makeTexture(alongT ? 1 : 16, alongT ? 16 : 1, false);
        (alongT ? t.wrapT : t.wrapS) = wrap;
        t.rgba8.owned()[15 * 4] = 255;
        const std::vector<uint8_t> chain = buildMipChain(t, {TextureUsage::Linear, kNoAlphaTest});
        return std::pair<int, int>(chain[0], chain[7 * 4]); // level 1: texels 0 and 7 of 8
    };
    for (bool alongT : {false, true}) {
        SCOPED_TRACE(alongT ? "T" : "S");
        const auto repeat = firstAndLast(kRepeat, alongT), clamp = firstAndLast(kClampToEdge, alongT),
                   mirror = firstAndLast(kMirroredRepeat, alongT);
        EXPECT_GT(repeat.first, 0);
        EXPECT_EQ(clamp.first, 0);
        EXPECT_EQ(mirror.first, 0);
        EXPECT_GT(clamp.second, repeat.second);
        EXPECT_GT(mirror.second, clamp.second);
    }
}

// The same input gives the same bytes in every run, and on every machine: the hash is pinned (a change of filter
// changes it; a change of compiler, flags or CPU must not). The 512x384 texture is there because contraction to FMA
// (what -ffp-contract=off on texture_mips.cpp prevents) changes some of its bytes, where the small one's survive.
TEST(TextureMips, Deterministic) {
    std::mt19937 rng(5);
    auto noise = [&](uint32_t w, uint32_t h) {
        Texture t = makeTexture(w, h);
        for (uint8_t& b : t.rgba8.owned()) b = uint8_t(rng());
        return t;
    };
    Texture odd = noise(67, 45), even = noise(512, 384);
    odd.wrapT = kClampToEdge;
    std::vector<uint8_t> all;
    for (const Texture* t : {&odd, &even})
        for (TextureUsage usage : {TextureUsage::Color, TextureUsage::Linear, TextureUsage::Normal}) {
            const MipChainPlan plan{usage, usage == TextureUsage::Color ? 0.4f : kNoAlphaTest};
            const std::vector<uint8_t> c = buildMipChain(*t, plan);
            EXPECT_EQ(c, buildMipChain(*t, plan));
            all.insert(all.end(), c.begin(), c.end());
        }
    EXPECT_EQ(fnv1a(all), 0xa357e4ce3f3297a7ull) << std::hex << "fnv1a of the six chains: 0x" << fnv1a(all);
}

// Usage from the slots that reference a texture, alpha test from masked materials, and who gets a chain.
TEST(TextureMips, PlansFollowTheMaterials) {
    Scene s;
    for (int i = 0; i < 7; ++i) s.textures.push_back(makeTexture(8, 8, i < 3));
    Material colour; // 0: base colour (masked, factor 0.5), 1: emissive, 3: normal only, 4: normal + metal-rough
    colour.baseColorTexture = 0;
    colour.emissiveTexture = 1;
    colour.normalTexture = 3;
    colour.metallicRoughnessTexture = 4;
    colour.alphaMode = AlphaMode::Mask;
    colour.alphaCutoff = 0.25f;
    colour.baseColor.a = 0.5f;
    Material other;
    other.normalTexture = 4;
    other.baseColorTexture = 2; // 2: masked here and blended below: no coverage scaling
    other.alphaMode = AlphaMode::Mask;
    Material blended;
    blended.baseColorTexture = 2;
    blended.alphaMode = AlphaMode::Blend;
    Material opaque;
    opaque.baseColorTexture = 5; // a linear texture as base colour: filtered as stored
    s.materials = {colour, other, blended, opaque};
    const std::vector<MipChainPlan> p = planMipChains(s);
    ASSERT_EQ(p.size(), 7u);
    EXPECT_EQ(p[0].usage, TextureUsage::Color);
    EXPECT_FLOAT_EQ(p[0].alphaCutoff, 0.5f); // 0.25 / 0.5
    EXPECT_EQ(p[1].usage, TextureUsage::Color);
    EXPECT_EQ(p[1].alphaCutoff, kNoAlphaTest);
    EXPECT_EQ(p[2].alphaCutoff, kNoAlphaTest);
    EXPECT_EQ(p[3].usage, TextureUsage::Normal);
    EXPECT_EQ(p[4].usage, TextureUsage::Linear); // shared with metallic-roughness: not renormalised
    EXPECT_EQ(p[5].usage, TextureUsage::Linear);
    EXPECT_EQ(p[6].usage, TextureUsage::Linear); // referenced by nothing: by its encoding

    s.textures[5].minFilter = 9729; // LINEAR: level 0 only
    s.textures[6].minFilter = 9728; // NEAREST
    s.textures[1].mips.assign(mipChainBytes(8, 8), 7); // carries a chain (a package's): kept as it is
    generateMipChains(s);
    for (size_t i : {0u, 2u, 3u, 4u}) EXPECT_EQ(s.textures[i].mips.size(), mipChainBytes(8, 8)) << i;
    EXPECT_EQ(s.textures[1].mips, std::vector<uint8_t>(mipChainBytes(8, 8), 7));
    EXPECT_TRUE(s.textures[5].mips.empty());
    EXPECT_TRUE(s.textures[6].mips.empty());
    EXPECT_FALSE(usesMipmaps(s.textures[5]));
    EXPECT_TRUE(usesMipmaps(s.textures[0]));
    EXPECT_FALSE(usesMipmaps(makeTexture(1, 1)));
    const Scene before = s;
    generateMipChains(s); // again: nothing to do
    for (size_t i = 0; i < s.textures.size(); ++i) EXPECT_EQ(s.textures[i].mips, before.textures[i].mips) << i;
    EXPECT_EQ(s.textures[0].mips, buildMipChain(s.textures[0], p[0]));
}

} // namespace
