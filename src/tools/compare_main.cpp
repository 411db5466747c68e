// breach-compare A.png B.png [--diff D.png] [--max-rmse X] [--min-psnr Y] [--pixel-bound T:N]: image metrics for
// goldens and benchmarks; --pixel-bound fails when more than N pixels differ by more than T (largest channel).
// Exit: 0 within thresholds, 1 over a threshold, 2 on bad input or arguments.
#include "breach/image/image.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {
int usage(const std::string& why) {
    std::fprintf(stderr, "error: arguments: %s\nusage: breach-compare A.png B.png [--diff D.png] [--max-rmse X] [--min-psnr Y] [--pixel-bound T:N]\n",
                 why.c_str());
    return 2;
}
bool parseNumber(const char* s, double& out) {
    char* end = nullptr;
    out = std::strtod(s, &end);
    return end && end != s && *end == '\0' && std::isfinite(out);
}
} // namespace

int main(int argc, char** argv) {
    std::string a, b, diffPath;
    double maxRmse = -1.0, minPsnr = -1.0;
    bool hasBound = false;
    breach::PixelBound bound;
    for (int i = 1; i < argc; ++i) {
        std::string arg = argv[i];
        auto value = [&](const char* name) -> const char* {
            if (i + 1 >= argc) return nullptr;
            (void)name;
            return argv[++i];
        };
        if (arg == "--diff") {
            const char* v = value("--diff");
            if (!v) return usage("--diff needs a file");
            diffPath = v;
        } else if (arg == "--max-rmse" || arg == "--min-psnr") {
            const char* v = value(arg.c_str());
            double x = 0;
            if (!v || !parseNumber(v, x) || x < 0) return usage(arg + " needs a non-negative number");
            (arg == "--max-rmse" ? maxRmse : minPsnr) = x;
        } else if (arg == "--pixel-bound") {
            const char* v = value("--pixel-bound");
            if (!v || !breach::parsePixelBound(v, bound))
                return usage("--pixel-bound needs T:N (at most N pixels may differ by more than T, T in 0..255)");
            hasBound = true;
        } else if (!arg.empty() && arg[0] == '-') {
            return usage("unknown option " + arg);
        } else if (a.empty()) {
            a = arg;
        } else if (b.empty()) {
            b = arg;
        } else {
            return usage("more than two images");
        }
    }
    if (b.empty()) return usage("two images are needed");
    breach::Image ia, ib, id;
    std::string why;
    if (!breach::readPng(a, ia, why) || !breach::readPng(b, ib, why)) {
        std::fprintf(stderr, "error: %s\n", why.c_str());
        return 2;
    }
    breach::ImageDiff d;
    if (!breach::compareImages(ia, ib, d, diffPath.empty() ? nullptr : &id, why)) {
        std::fprintf(stderr, "error: %s: %s\n", b.c_str(), why.c_str());
        return 2;
    }
    if (!diffPath.empty() && !breach::writePng(diffPath, id, why)) {
        std::fprintf(stderr, "error: %s\n", why.c_str());
        return 2;
    }
    std::printf("rmse=%.6f psnr=%s max_diff=%d differing_pixels=%llu", d.rmse,
                std::isinf(d.psnr) ? "inf" : std::to_string(d.psnr).c_str(), d.maxDiff,
                static_cast<unsigned long long>(d.differingPixels));
    if (hasBound)
        std::printf(" pixels_over_%d=%llu", bound.threshold, static_cast<unsigned long long>(d.pixelsOver(bound.threshold)));
    std::printf("\n");
    bool over = (maxRmse >= 0 && d.rmse > maxRmse) || (minPsnr >= 0 && d.psnr < minPsnr) || (hasBound && !bound.holds(d));
    return over ? 1 : 0;
}
