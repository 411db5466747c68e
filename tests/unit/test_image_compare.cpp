// Image comparison: the per-pixel bound catches what RMSE averages away.
#include "breach/image/image.h"

#include <gtest/gtest.h>

using namespace breach;

namespace {
Image flat(uint32_t w, uint32_t h, uint8_t v) { return Image{w, h, std::vector<uint8_t>(size_t(w) * h * 4, v)}; }
} // namespace

TEST(ImageCompare, AMissingThreePixelObjectPassesRmseButNotThePixelBound) {
    Image golden = flat(320, 240, 40), actual = golden;
    // A 3-pixel object of contrast 100 is missing from the actual frame.
    for (size_t p : {1000u, 1001u, 1320u})
        for (int c = 0; c < 3; ++c) golden.rgba[p * 4 + size_t(c)] = 140;
    ImageDiff d;
    std::string why;
    ASSERT_TRUE(compareImages(golden, actual, d, nullptr, why)) << why;
    EXPECT_LT(d.rmse, 1.0) << "RMSE alone (the old golden bound) lets it through";
    EXPECT_EQ(d.differingPixels, 3u);
    EXPECT_EQ(d.pixelsOver(2), 3u);
    EXPECT_EQ(d.histogram[100], 3u);
    EXPECT_FALSE((PixelBound{2, 2}.holds(d)));
    EXPECT_TRUE((PixelBound{100, 0}.holds(d)));
    EXPECT_TRUE((PixelBound{2, 3}.holds(d)));
}

TEST(ImageCompare, ParsesPixelBounds) {
    PixelBound b;
    EXPECT_TRUE(parsePixelBound("2:0", b));
    EXPECT_EQ(b.threshold, 2);
    EXPECT_EQ(b.maxPixels, 0u);
    EXPECT_TRUE(parsePixelBound("255:1000000", b));
    for (const char* bad : {"", "2", ":0", "2:", "256:0", "-1:0", "a:1", "1:b", "1:2:3"}) EXPECT_FALSE(parsePixelBound(bad, b)) << bad;
}
