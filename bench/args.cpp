// Argument parsing; every bad value is one line "error: <what>: <why>" and exit code 2 (the CLI contract in README.md).
#include "args.h"

#include "sweep.h"

#include "common/cli.h"
#include "common/render_options_cli.h"

#include "breach/render/renderer_types.h"

#include <algorithm>
#include <cstdlib>

namespace bench {

namespace {

// The usage text; the variant names are allVariants() (render/capabilities.h's renderers, in the bench's order).
std::string usage() {
    return "usage: breach-bench [--quick | --full] [--backend auto|osmesa|egl|wgl] [--size WxH] [--frames N] [--warmup N]\n"
           "         [--big-frames N] [--out DIR] [--machine NAME] [--variants " +
           breach::joinNames(allVariants(), ",", ",") + "]\n"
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
}

int fail(const std::string& what, const std::string& why) {
    return breach::cli::fail(2, what, why);
}

// A whole number lo..hi in at most 12 digits (leading zeros count).
bool parseInt(const std::string& s, int64_t lo, int64_t hi, int64_t& out) {
    uint64_t v = 0;
    if (!breach::cli::parseUint64(s, uint64_t(lo), uint64_t(hi), v, 12)) return false;
    out = int64_t(v);
    return true;
}

// --variants: a comma-separated list of allVariants() names.
int parseVariants(const std::string& a, const std::string& v, std::vector<std::string>& out) {
    out.clear();
    size_t start = 0;
    while (start <= v.size()) {
        size_t comma = v.find(',', start);
        std::string name = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const auto& all = allVariants();
        if (std::find(all.begin(), all.end(), name) == all.end())
            return fail(a, "unknown variant '" + name + "' (" + breach::joinNames(all, ", ", ", ") + ")");
        out.push_back(name);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return 0;
}

// The options without a value; false when a is not one of them.
bool parseFlag(const std::string& a, BenchOptions& o) {
    bool* flag = a == "--profile-overhead" ? &o.profileOverhead
                 : a == "--gl-debug"       ? &o.glDebug
                 : a == "--images"         ? &o.images
                                           : nullptr;
    if (flag) *flag = true;
    else if (a == "--quick" || a == "--full") o.quick = a == "--quick";
    else return false;
    return true;
}

// The options with a number or a name to check: 0, the exit code (2) after the error line, or -1 when a is not one
// of them.
int parseChecked(const std::string& a, const std::string& v, BenchOptions& o) {
    int64_t n = 0;
    if (a == "--backend") {
        return breach::cli::parseBackendOption(a, v, o.backend);
    } else if (a == "--size") {
        uint64_t w = 0, h = 0;
        if (!breach::cli::parseSize64(v, 1, 16384, 12, w, h))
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
    } else if (a == "--variants") {
        return parseVariants(a, v, o.variants);
    } else {
        return -1;
    }
    return 0;
}

// The options that take any text; false when a is not one of them.
bool parseText(const std::string& a, const std::string& v, BenchOptions& o) {
    std::string* text = a == "--out"          ? &o.out
                        : a == "--filter"     ? &o.filter
                        : a == "--machine"    ? &o.machine
                        : a == "--scenes-dir" ? &o.scenesDir
                        : a == "--assimp-dir" ? &o.assimpDir
                        : a == "--assets-dir" ? &o.assetsDir
                                              : nullptr;
    if (text) *text = v;
    return text != nullptr;
}

} // namespace

int parseArgs(int argc, char** argv, BenchOptions& o) {
    for (int i = 0; i < argc; ++i) o.commandLine += (i ? " " : "") + std::string(argv[i]);
    auto flag = [&](const std::string& a) { return parseFlag(a, o); };
    auto positional = [](const std::string& a) { return fail("arguments", "unexpected argument '" + a + "'"); };
    auto option = [&](const std::string& a, const std::string& v) {
        if (parseText(a, v, o)) return 0;
        const int rc = parseChecked(a, v, o);
        return rc >= 0 ? rc : fail("arguments", "unknown argument '" + a + "'");
    };
    if (int rc = breach::cli::readArgs(argc, argv, usage(), flag, positional, option)) return rc;
    if (o.out.empty()) return fail("--out", "must not be empty");
    return 0;
}

} // namespace bench
