// RGBA8 images, PNG I/O and comparison (the metrics breach-compare and the golden tests report).
#pragma once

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
};

// Compares RGB (alpha is ignored: frames are opaque). Sizes must match (false + why otherwise).
// diff, when non-null, receives a visualisation: grey of a, red where channels differ, brighter = larger.
bool compareImages(const Image& a, const Image& b, ImageDiff& out, Image* diff, std::string& why);

} // namespace breach
