// Image metrics: RMSE and PSNR over RGB, largest channel difference, count of differing pixels.
#include "breach/image/image.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace breach {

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
