// breach-upload-bench: the fully dynamic frame's CPU work in isolation. For each object count, into a persistently
// mapped coherent GL buffer (what the upload ring is), it times in one process:
//   memcpy    48 bytes an object copied from host memory: the bandwidth limit of writing the records
//   pack      packTransforms (scene/object_transforms.h): the World's 64-byte AffineTransforms in (double
//             translation, float linear part), 48-byte records out with streaming stores
//   pack-c    the same with plain stores (TransformStores::Cached)
// each on 1 thread and, split the same way, on the library's TaskPool and on oneTBB (tbb::parallel_for over a
// task_arena of that many threads, static partitioner), for every thread count asked. A row's fraction is the
// memcpy time of the same bytes on the same threads over its time. Runs are --gap-ms apart (default 4: the rest of a
// frame), so worker threads are asleep at the start of each as they are in a frame loop: back to back, a pool
// whose workers still spin would show no wake-up cost. Then, on the most threads asked: memcpy of records of 24-48
// bytes (what a smaller record would save); the same 24 cheap GL state calls timed right after each part of a
// dynamic frame's upload (nothing, the pack, the ring's GPU copy, both, a host memcpy of the same bytes) and after
// queuing GPU work that is still running when they come; the ring's pack and GPU copy for each memory placement the
// storage flags can ask for (and two of them written with plain stores); CasterBounds::reset (shadow casters' bounds) over a synthetic scene of each count; the
// fork-join of an empty loop on the pool and oneTBB (the floor of any split loop). Prints the tables; writes
// upload.csv, record_size.csv, gl_after.csv, placement.csv, caster_bounds.csv, forkjoin.csv and upload.json into --out.
// Exit codes: 0 success, 2 bad arguments or no GL context.
// This file: the command line, the inputs and the order of the tables; each table is a file of its own in this folder
// (upload_bench.h lists them).
#include "upload_bench.h"

#include "common/cli.h"

#include "breach/context/context.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

using namespace breach;
using namespace upload;

namespace {

const char* kUsage =
    "usage: breach-upload-bench [--objects N,N,...] [--threads T,T,...] [--reps R] [--gap-ms G] "
    "[--backend auto|osmesa|egl|wgl] --out DIR\n";

bool parseList(const std::string& s, uint64_t lo, uint64_t hi, std::vector<uint64_t>& out) {
    std::stringstream ss(s);
    std::string item;
    out.clear();
    while (std::getline(ss, item, ',')) {
        uint32_t v = 0;
        if (!cli::parseUint(item, uint32_t(lo), uint32_t(hi), v)) return false;
        out.push_back(v);
    }
    return !out.empty();
}

// The command line into s, backend and outDir: -1 to go on, else the exit code (0 after --help).
int parseArgs(int argc, char** argv, Setup& s, context::Backend& backend, std::string& outDir) {
    s.objects = {64000, 250000, 1000000};
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        }
        if (i + 1 >= argc) return cli::fail(2, a, "needs a value");
        std::string v = argv[++i];
        if (a == "--objects") {
            if (!parseList(v, 1, 4000000, s.objects)) return cli::fail(2, a, "expected counts 1..4000000, got '" + v + "'");
        } else if (a == "--threads") {
            if (!parseList(v, 1, 256, s.threadCounts)) return cli::fail(2, a, "expected counts 1..256, got '" + v + "'");
        } else if (a == "--reps") {
            if (!cli::parseUint(v, 1, 10000, s.reps)) return cli::fail(2, a, "expected 1..10000, got '" + v + "'");
        } else if (a == "--gap-ms") {
            if (!cli::parseUint(v, 0, 1000, s.gapMs)) return cli::fail(2, a, "expected 0..1000, got '" + v + "'");
        } else if (a == "--backend") {
            if (!context::parseBackend(v, backend)) return cli::fail(2, a, "expected auto, osmesa, egl or wgl, got '" + v + "'");
        } else if (a == "--out") {
            outDir = v;
        } else {
            return cli::fail(2, "arguments", "unknown argument '" + a + "'");
        }
    }
    if (outDir.empty()) return cli::fail(2, "arguments", "--out DIR is required");
    return -1;
}

// Without --threads: 1, 2, 4, ... below the cores, and cores - 1.
void defaultThreadCounts(Setup& s) {
    if (!s.threadCounts.empty()) return;
    for (unsigned t = 1; t < s.cores; t *= 2) s.threadCounts.push_back(t);
    s.threadCounts.push_back(std::max(1u, s.cores - 1));
    std::sort(s.threadCounts.begin(), s.threadCounts.end());
    s.threadCounts.erase(std::unique(s.threadCounts.begin(), s.threadCounts.end()), s.threadCounts.end());
}

// The source transforms and records, and the mapped destination buffer (false when it cannot be mapped).
bool makeInputs(Setup& s) {
    s.most = *std::max_element(s.objects.begin(), s.objects.end());
    s.world.resize(s.most);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1e4, 1e4);
    for (auto& a : s.world) { // every entry of the 3x4 set: no identity to start from
        glm::dmat4 m(1.0);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 3; ++r) m[c][r] = u(rng);
        a = makeAffine(m);
    }
    s.host.assign(s.most * kTransformFloats, 1.0f);
    s.finite.resize(s.most);
    glCreateBuffers(1, &s.buffer);
    const GLbitfield flags = GL_MAP_WRITE_BIT | GL_MAP_PERSISTENT_BIT | GL_MAP_COHERENT_BIT;
    s.bytes = GLsizeiptr(s.most * kTransformBytes);
    glNamedBufferStorage(s.buffer, s.bytes, nullptr, flags);
    s.mapped = static_cast<float*>(glMapNamedBufferRange(s.buffer, 0, s.bytes, flags));
    return s.mapped != nullptr;
}

} // namespace

int main(int argc, char** argv) {
    Setup s;
    context::Backend backend = context::Backend::Auto;
    std::string outDir;
    if (int rc = parseArgs(argc, argv, s, backend, outDir); rc >= 0) return rc;
    s.cores = platform::TaskPool::hardwareThreads();
    defaultThreadCounts(s);

    std::string why;
    auto ctx = context::createHeadlessContext(backend, false, why);
    if (!ctx) return cli::fail(2, "context", why);
    if (!makeInputs(s)) return cli::fail(2, "context", "glMapNamedBufferRange failed");

    Results r;
    r.work = workTable(s);
    r.sizes = recordSizeTable(s);
    if (int rc = forkJoinTable(s, r.forks)) return rc;
    r.after = glAfterTable(s);
    if (int rc = placementTable(s, r.placements)) return rc;
    r.bounds = casterBoundsTable(s);
    glUnmapNamedBuffer(s.buffer);
    glDeleteBuffers(1, &s.buffer);

    writeResults(outDir, s, ctx->description(), r);
    std::printf("cores %u, %s, runs %u ms apart; GB/s = 48-byte records written per second; memcpy/x = memcpy of the same bytes on the "
                "same threads (pool) over this row's time\n",
                s.cores, ctx->description().c_str(), s.gapMs);
    return 0;
}
