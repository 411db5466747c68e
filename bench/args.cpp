// Argument parsing; every bad value is one line "error: <what>: <why>" and exit code 2 (the CLI contract in README.md).
#include "args.h"

#include "sweep.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace bench {

const char* kUsage =
    "usage: breach-bench [--quick | --full] [--backend auto|osmesa|egl|wgl] [--size WxH] [--frames N] [--warmup N]\n"
    "         [--big-frames N] [--out DIR] [--machine NAME] [--variants direct,instanced,mdi-cpu,indirect]\n"
    "         [--max-objects N] [--time-budget-s S] [--scenes-dir DIR] [--assimp-dir DIR]\n"
    "         [--assets-dir DIR]\n"
    "         [--filter TEXT] [--profile-overhead] [--gl-debug] [--images]\n"
    "  --quick            small sweep for CI (about a minute on llvmpipe); default is the full sweep\n"
    "  --size/--frames    default 1920x1080, 60 frames + 10 warmup on a hardware GPU; 320x180, 5 + 1 on llvmpipe\n"
    "  --big-frames N     measured frames for cases above 64000 objects (default min(frames, 20))\n"
    "  --time-budget-s S  skip the remaining cases (rows with a note) once S seconds have passed\n"
    "  --filter TEXT      only the cases whose progress label contains TEXT, e.g. 'objects=64000 meshes=10 static'\n"
    "  --gl-debug         debug GL context with synchronous KHR_debug output (slower; default: asynchronous)\n"
    "  --images           write each variant's last frame to DIR/images/\n"
    "writes DIR/bench.csv and DIR/bench.json; exit 0 ok, 1 a GL error happened, 2 bad arguments, 3 no GL context\n";

namespace {

int fail(const std::string& what, const std::string& why) {
    std::fprintf(stderr, "error: %s: %s\n", what.c_str(), why.c_str());
    return 2;
}

bool parseInt(const std::string& s, int64_t lo, int64_t hi, int64_t& out) {
    if (s.empty() || s.size() > 12 || s.find_first_not_of("0123456789") != std::string::npos) return false;
    long long v = std::strtoll(s.c_str(), nullptr, 10);
    if (v < lo || v > hi) return false;
    out = v;
    return true;
}

} // namespace

int parseArgs(int argc, char** argv, BenchOptions& o) {
    for (int i = 0; i < argc; ++i) o.commandLine += (i ? " " : "") + std::string(argv[i]);
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i], v;
        int64_t n = 0;
        auto value = [&](std::string& out) {
            if (i + 1 >= argc) return false;
            out = argv[++i];
            return true;
        };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            std::exit(0);
        } else if (a == "--quick") {
            o.quick = true;
        } else if (a == "--full") {
            o.quick = false;
        } else if (a == "--profile-overhead") {
            o.profileOverhead = true;
        } else if (a == "--gl-debug") {
            o.glDebug = true;
        } else if (a == "--images") {
            o.images = true;
        } else if (a.rfind("--", 0) != 0) {
            return fail("arguments", "unexpected argument '" + a + "'");
        } else if (!value(v)) {
            return fail(a, "needs a value");
        } else if (a == "--backend") {
            if (!breach::context::parseBackend(v, o.backend))
                return fail(a, "expected auto, osmesa, egl or wgl, got '" + v + "'");
        } else if (a == "--size") {
            size_t x = v.find('x');
            int64_t w = 0, h = 0;
            if (x == std::string::npos || !parseInt(v.substr(0, x), 1, 16384, w) ||
                !parseInt(v.substr(x + 1), 1, 16384, h))
                return fail(a, "expected WxH with each side 1..16384, got '" + v + "'");
            o.width = uint32_t(w);
            o.height = uint32_t(h);
        } else if (a == "--frames" || a == "--big-frames") {
            if (!parseInt(v, 1, 100000, n)) return fail(a, "expected a whole number 1..100000, got '" + v + "'");
            (a == "--frames" ? o.frames : o.bigFrames) = n;
        } else if (a == "--warmup") {
            if (!parseInt(v, 0, 100000, n)) return fail(a, "expected a whole number 0..100000, got '" + v + "'");
            o.warmup = n;
        } else if (a == "--max-objects") {
            if (!parseInt(v, 1, 1000000000, n)) return fail(a, "expected a whole number >= 1, got '" + v + "'");
            o.maxObjects = uint64_t(n);
        } else if (a == "--time-budget-s") {
            char* end = nullptr;
            double s = std::strtod(v.c_str(), &end);
            if (end == v.c_str() || *end != '\0' || !(s > 0) || s > 1e7)
                return fail(a, "expected seconds > 0, got '" + v + "'");
            o.timeBudgetS = s;
        } else if (a == "--out") {
            o.out = v;
        } else if (a == "--filter") {
            o.filter = v;
        } else if (a == "--machine") {
            o.machine = v;
        } else if (a == "--scenes-dir") {
            o.scenesDir = v;
        } else if (a == "--assimp-dir") {
            o.assimpDir = v;
        } else if (a == "--assets-dir") {
            o.assetsDir = v;
        } else if (a == "--variants") {
            o.variants.clear();
            size_t start = 0;
            while (start <= v.size()) {
                size_t comma = v.find(',', start);
                std::string name = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
                const auto& all = allVariants();
                if (std::find(all.begin(), all.end(), name) == all.end())
                    return fail(a, "unknown variant '" + name + "' (direct, instanced, mdi-cpu, indirect, expand)");
                o.variants.push_back(name);
                if (comma == std::string::npos) break;
                start = comma + 1;
            }
        } else {
            return fail("arguments", "unknown argument '" + a + "'");
        }
    }
    if (o.out.empty()) return fail("--out", "must not be empty");
    return 0;
}

} // namespace bench
