// One variant through the library's frame loop (render/frame_loop.h, as breach-headless runs it), with warmup,
// pacing and statistics.
#include "run_variant.h"

#include "before_frame.h"

#include "breach/gl/debug.h"
#include "breach/platform/task_pool.h"
#include "breach/profile/cpu_timer.h"
#include "breach/profile/frame_report.h"
#include "breach/profile/gpu_timer.h"
#include "breach/render/frame_loop.h"
#include "breach/render/make_renderer.h"
#include "breach/render/shadow_pass.h"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <exception>

namespace bench {

using namespace breach;

namespace {

// Values of field over the measured frames only (warmup excluded).
std::vector<double> measured(const FrameReport& r, const std::string& field, uint32_t warmup) {
    std::vector<double> all = r.series(field);
    return std::vector<double>(all.begin() + std::min<size_t>(warmup, all.size()), all.end());
}

// GPU pass times over the measured frames where the pass has a result (empty when the driver gave none).
// Per frame after warmup, the sum of the GPU scopes passes (frames with none of them are left out).
std::vector<double> gpuSeries(const FrameReport& r, const std::vector<const char*>& passes, uint32_t warmup) {
    std::vector<double> v;
    const auto& frames = r.frames();
    for (size_t i = warmup; i < frames.size(); ++i) {
        double sum = 0;
        bool any = false;
        for (const char* pass : passes) {
            auto it = frames[i].gpuMs.find(pass);
            if (it == frames[i].gpuMs.end()) continue;
            sum += it->second;
            any = true;
        }
        if (any) v.push_back(sum);
    }
    return v;
}

std::string glErrorsSince(uint64_t before) {
    std::string out;
    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
        char b[32];
        std::snprintf(b, sizeof b, "glGetError 0x%04x", e);
        out += (out.empty() ? "" : ", ") + std::string(b);
    }
    if (gl::debugErrorCount() > before) out += (out.empty() ? "" : "; ") + ("GL: " + gl::lastDebugError());
    return out;
}

// The frame pool's counters at the first measured frame (zeros without a pool).
struct PoolCounters {
    uint64_t lingers = 0, spinning = 0, ahead = 0;
};

// What the measured frames leave for the row's statistics.
struct Frames {
    FrameReport report;
    std::vector<double> wall, simulationMs; // the frame's wall time; World::animate's before it (dynamic)
    uint64_t overflow = 0;
};

// World::animate before frame f of a dynamic case, on the thread VariantSpec::simulation says; its time to
// frames.simulationMs from the first measured frame on.
void simulate(World& world, uint32_t f, const CaseSpec& c, const VariantSpec& v, FrameCounts counts, Frames& frames) {
    if (!c.dynamic) return;
    CpuTimer simulation;
    if (v.simulation == Simulation::RenderThread) {
        world.animate(double(f) / 60.0);
    } else {
        // The simulation on a thread of its own, kept off the render thread's core (as an engine's job system runs
        // it): the render thread's caches keep the driver's code and state between frames instead of the
        // simulation's data. Unplaced, the new thread may run on the waiting render thread's core (one of four
        // unplaced runs on the H100 hosts was slower than the render thread's).
        breach::platform::runOnAnotherCore([&world, f] { world.animate(double(f) / 60.0); },
                                           v.simulation == Simulation::OwnThreadSpinning);
    }
    if (f >= counts.warmup) frames.simulationMs.push_back(simulation.ms());
}

// Warmup + measured frames through the frame loop, with what precedes each; the measured frames' process CPU time,
// GL call profile and frame pool counters go to res, the last frame to res.image.
void renderFrames(Renderer& renderer, World& world, const View& view, const CaseSpec& c, const VariantSpec& v,
                  FrameCounts counts, RenderTarget& target, GpuTimer* timer, VariantResult& res, Frames& frames) {
    Row& row = res.row;
    ViewGpu mainView("main");
    mainView.setView(view);
    const std::vector<ViewGpu*> views{&mainView};
    const uint32_t total = counts.warmup + counts.frames;
    BeforeFrameWork before(v, world.objectCount());
    PoolCounters pool0;
    std::clock_t cpu0 = 0; // the process's CPU time at the first measured frame
    FrameLoop loop(renderer, timer, kFramesInFlight);
    for (uint32_t f = 0; f < total; ++f) {
        // Same t at the same frame index for every variant, so their last frames show the same world.
        if (f == counts.warmup) cpu0 = std::clock();
        before.run(v.glProfile && f >= counts.warmup);
        simulate(world, f, c, v, counts, frames);
        if (f == counts.warmup && renderer.framePool())
            pool0 = {renderer.framePool()->lingers(), renderer.framePool()->partsTakenSpinning(),
                     renderer.framePool()->wakesAhead()};
        if (v.glProfile && f == counts.warmup) {
            gl::resetCallProfile();
            gl::setCallProfiling(true);
        }
        CpuTimer frameWall; // World::animate (the benchmark's simulation) is not part of the frame
        frames.report.add(loop.render(world, f, {{&mainView, target.passTarget()}}));
        frames.overflow += loop.collect(frames.report, views, false);
        frames.wall.push_back(frameWall.ms());
    }
    // Every thread's CPU time over the measured frames (glibc's clock(): the process's), simulation, gaps,
    // driver threads and the frame pool's spinning included: what a row costs the machine, not the frame.
    if (counts.frames)
        row["process_cpu_ms_per_frame"] =
            formatMs(1000.0 * double(std::clock() - cpu0) / CLOCKS_PER_SEC / double(counts.frames));
    if (v.glProfile) {
        gl::setCallProfiling(false);
        res.calls = gl::callProfile();
    }
    res.image = target.readColor();
    if (const breach::platform::TaskPool* pool = renderer.framePool()) {
        // How often the workers' linger caught a loop in the measured frames (parts taken spinning, no wake).
        row["pool_lingers"] = std::to_string(pool->lingers() - pool0.lingers);
        row["pool_parts_spinning"] = std::to_string(pool->partsTakenSpinning() - pool0.spinning);
        row["pool_wakes_ahead"] = std::to_string(pool->wakesAhead() - pool0.ahead);
    }
    frames.overflow += loop.collect(frames.report, views, true);
}

// The statistics columns of the measured frames: CPU stage times, GPU pass times, counts, the last frame's shadows.
void statisticsColumns(const Frames& frames, FrameCounts counts, Row& row) {
    const FrameReport& report = frames.report;
    auto ms = [&](const std::string& field, const std::string& prefix, bool p99) {
        Stat s = summarize(measured(report, field, counts.warmup));
        row[prefix + "_ms_median"] = formatMs(s.median);
        row[prefix + "_ms_p95"] = formatMs(s.p95);
        if (p99) row[prefix + "_ms_p99"] = formatMs(s.p99);
    };
    ms("package", "package", false);
    ms("upload", "upload", false);
    ms("cull", "cull", false);
    ms("submit", "submit", false);
    ms("cpu_total", "cpu_total", true);
    // The shadow passes (planning, each shadow view's cull and depth submit; not in cull or submit): 0 without them.
    row["cpu_shadows_ms_median"] = formatMs(summarize(measured(report, "shadows", counts.warmup)).median);
    // The benchmark's simulation before each dynamic frame, outside the frame's times: with the frame, the time
    // between two frames' loops (what decides whether the frame pool's workers linger).
    if (!frames.simulationMs.empty()) row["simulation_ms_median"] = formatMs(summarize(frames.simulationMs).median);
    row["frame_ms_median"] =
        formatMs(summarize(std::vector<double>(frames.wall.begin() + counts.warmup, frames.wall.end())).median);
    // Timer scopes of the one view, "main" (render/pass.h); a column sums a stage's passes: cull with its late phase,
    // depth with the late set's, draw with the late set's and the blended bucket's.
    const std::pair<const char*, std::vector<const char*>> passes[] = {
        {"upload", {"upload"}},          {"cull", {"cull.main", "cull-late.main"}},
        {"hiz", {"hiz.main"}},           {"depth", {"depth.main", "depth-late.main"}},
        {"lights", {"lights.main"}},     {"shadows", {"shadows.main"}},
        {"draw", {"draw.main", "draw-late.main", "blend.main"}}, {"frame", {"frame"}}};
    for (const auto& [column, names] : passes) {
        std::vector<double> g = gpuSeries(report, names, counts.warmup);
        if (g.empty()) continue;
        Stat s = summarize(g);
        row[std::string("gpu_") + column + "_ms_median"] = formatMs(s.median);
        if (std::string(column) == "frame") row["gpu_frame_ms_p95"] = formatMs(s.p95);
    }
    for (const char* f : {"gl_calls", "draw_calls", "visible", "triangles", "occluded"})
        row[f] = formatCount(summarize(measured(report, f, counts.warmup)).median);
    row["frames"] = std::to_string(counts.frames);
    // Shadow counts of the last frame's main view (its casters arrive late from the GPU cull: in by the last collect).
    if (!report.frames().empty()) {
        const FrameRecord& last = report.frames().back();
        auto it = last.views.find(last.mainView);
        const ShadowCounts none;
        const ShadowCounts& sh = it == last.views.end() ? none : it->second.shadows;
        row["shadow_views"] = std::to_string(sh.ran ? sh.views : 0);
        if (sh.hasCasters) row["shadow_casters"] = std::to_string(sh.casters);
    }
}

void run(const Scene& scene, const View& view, const CaseSpec& c, const VariantSpec& v, FrameCounts counts,
         RenderTarget& target, VariantResult& res) {
    Row& row = res.row;
    std::string why = validate(v.renderer, v.options); // what the programs refuse (render/capabilities.h)
    if (why.empty()) why = validateScene(v.renderer, v.options, sceneCastsShadows(scene));
    if (!why.empty()) {
        row["error"] = "refused: " + why;
        return;
    }
    auto renderer = makeRenderer(v.renderer, why);
    if (!renderer) {
        row["error"] = "not available in this build: " + why;
        return;
    }
    World world(scene); // fresh per variant: every renderer starts from "all changed", same state at frame f
    uint64_t errors0 = gl::debugErrorCount();
    if (!renderer->init(world, v.options, why)) {
        row["error"] = "init failed: " + why;
        std::string gl = glErrorsSince(errors0);
        if (!gl.empty()) row["error"] += " (" + gl + ")";
        return;
    }
    row["path"] = renderer->pathName();
    row["vertex_fetch"] = renderer->vertexFetchName();
    GpuTimer gpu;
    if (v.gpuTimer) gpu.create();
    GpuTimer* timer = v.gpuTimer && gpu.enabled() ? &gpu : nullptr;

    Frames frames;
    renderFrames(*renderer, world, view, c, v, counts, target, timer, res, frames);
    statisticsColumns(frames, counts, row);

    std::string gl = glErrorsSince(errors0);
    if (!gl.empty()) row["error"] = gl;
    if (frames.overflow) {
        std::string n = std::to_string(frames.overflow) + " draw commands overflowed their bucket";
        row["error"] += (row["error"].empty() ? "" : "; ") + n;
    }
    res.ok = row["error"].empty();
}

} // namespace

VariantResult runVariant(const Scene& scene, const View& view, const CaseSpec& c, const VariantSpec& v,
                         FrameCounts counts, RenderTarget& target) {
    VariantResult res;
    res.row["variant"] = v.renderer;
    res.row["note"] = v.note;
    if (v.options.path != DrawPath::Auto) res.row["path"] = drawPathName(v.options.path);
    CpuTimer t;
    try {
        run(scene, view, c, v, counts, target, res);
    } catch (const std::exception& e) { // e.g. bad_alloc at a million objects: a row, not a crash
        res.row["error"] = std::string("exception: ") + e.what();
        res.ok = false;
    }
    res.seconds = t.ms() / 1000.0;
    return res;
}

} // namespace bench
