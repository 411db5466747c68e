// Image metrics: RMSE and PSNR over RGB, largest channel difference, count of differing pixels.
#include "breach/image/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace breach {

uint64_t ImageDiff::pixelsOver(int threshold) const {
    uint64_t n = 0;
    for (int d = std::max(0, threshold + 1); d < 256; ++d) n += histogram[size_t(d)];
    return n;
}

bool parsePixelBound(const std::string& s, PixelBound& out) {
    size_t colon = s.find(':');
    if (colon == std::string::npos || colon == 0 || colon + 1 >= s.size()) return false;
    std::string t = s.substr(0, colon), n = s.substr(colon + 1);
    if (t.find_first_not_of("0123456789") != std::string::npos || n.find_first_not_of("0123456789") != std::string::npos ||
        t.size() > 3 || n.size() > 12)
        return false;
    int threshold = std::atoi(t.c_str());
    if (threshold > 255) return false;
    out.threshold = threshold;
    out.maxPixels = std::strtoull(n.c_str(), nullptr, 10);
    return true;
}

bool compareImages(const Image& a, const Image& b, ImageDiff& out, Image* diff, std::string& why) {
    if (a.width != b.width || a.height != b.height) {
        why = "size differs: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
              std::to_string(b.width) + "x" + std::to_string(b.height);
        return false;
    }
    size_t pixels = size_t(a.width) * a.height;
    if (diff) {
        diff->width = a.width;
        diff->height = a.height;
        diff->rgba.assign(pixels * 4, 255);
    }
    out.histogram.fill(0);
    double sum = 0.0;
    int maxDiff = 0;
    uint64_t differing = 0;
    for (size_t i = 0; i < pixels; ++i) {
        int pd = 0;
        for (int c = 0; c < 3; ++c) {
            int d = std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c]));
            sum += double(d) * d;
            pd = std::max(pd, d);
        }
        maxDiff = std::max(maxDiff, pd);
        if (pd) ++differing;
        ++out.histogram[size_t(pd)];
        if (diff) {
            uint8_t grey = uint8_t((a.rgba[i * 4] + a.rgba[i * 4 + 1] + a.rgba[i * 4 + 2]) / 12);
            uint8_t* o = &diff->rgba[i * 4];
            if (pd) {
                o[0] = uint8_t(std::min(255, 128 + pd * 4));
                o[1] = o[2] = grey;
            } else {
                o[0] = o[1] = o[2] = grey;
            }
        }
    }
    out.rmse = pixels ? std::sqrt(sum / double(pixels * 3)) : 0.0;
    out.psnr = out.rmse > 0.0 ? 20.0 * std::log10(255.0 / out.rmse) : std::numeric_limits<double>::infinity();
    out.maxDiff = maxDiff;
    out.differingPixels = differing;
    return true;
}

} // namespace breach
