// RGBA8 images, PNG I/O and comparison (the metrics breach-compare and the golden tests report).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace breach {

struct Image {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba; // rows top to bottom
};

// Writes atomically (temporary file + rename), so a failed write leaves nothing half-written.
bool writePng(const std::string& path, const Image& img, std::string& why);
bool readPng(const std::string& path, Image& img, std::string& why);

struct ImageDiff {
    double rmse = 0.0;       // over RGB channels, 0..255 scale
    double psnr = 0.0;       // dB; infinity for identical images
    int maxDiff = 0;         // largest per-channel difference
    uint64_t differingPixels = 0;
    // histogram[d]: pixels whose largest channel difference is d.
    std::array<uint64_t, 256> histogram{};
    // Pixels whose largest channel difference exceeds threshold.
    uint64_t pixelsOver(int threshold) const;
};

// A per-pixel bound: at most maxPixels pixels may differ by more than threshold (largest channel difference,
// 0..255). Unlike RMSE it does not average a small wrong object away: a missing 3-pixel object breaks
// {threshold, 2}.
struct PixelBound {
    int threshold = 0;
    uint64_t maxPixels = 0;
    bool holds(const ImageDiff& d) const { return d.pixelsOver(threshold) <= maxPixels; }
};
// "T:N" (e.g. "2:0"); false on anything else.
bool parsePixelBound(const std::string& s, PixelBound& out);

// Compares RGB (alpha is ignored: frames are opaque). Sizes must match (false + why otherwise).
// diff, when non-null, receives a visualisation: grey of a, red where channels differ, brighter = larger.
bool compareImages(const Image& a, const Image& b, ImageDiff& out, Image* diff, std::string& why);

} // namespace breach
