// Frame report JSON and text, with nearest-rank percentiles.
#include "breach/profile/frame_report.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <chrono>
#include <functional>
#include <thread>

namespace breach {

Stat summarize(std::vector<double> v) {
    Stat s;
    if (v.empty()) return s;
    std::sort(v.begin(), v.end());
    auto rank = [&](double p) {
        size_t k = size_t(std::ceil(p * double(v.size())));
        return v[std::min(v.size() - 1, k == 0 ? 0 : k - 1)];
    };
    s.median = v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    s.p95 = rank(0.95);
    s.p99 = rank(0.99);
    s.min = v.front();
    s.max = v.back();
    double sum = 0;
    for (double x : v) sum += x;
    s.mean = sum / double(v.size());
    return s;
}

namespace {
const char* kCpuFields[] = {"package", "upload", "cull", "submit", "shadows", "cpu_total"};
const char* kCounterFields[] = {"gl_calls", "draw_calls", "objects", "visible", "triangles", "occluded"};

// The cull's counters: known only where counted (FrameCounters::cullCounted), else null in the report.
bool isCullCounter(const std::string& f) { return f == "visible" || f == "triangles" || f == "occluded"; }
bool has(const FrameRecord& r, const std::string& f) { return !isCullCounter(f) || r.counters.cullCounted; }

double field(const FrameRecord& r, const std::string& f) {
    if (f == "package") return r.cpu.package;
    if (f == "upload") return r.cpu.upload;
    if (f == "cull") return r.cpu.cull;
    if (f == "submit") return r.cpu.submit;
    if (f == "shadows") return r.cpu.shadows;
    if (f == "cpu_total") return r.cpu.cpuTotal;
    if (f == "gl_calls") return double(r.counters.glCalls);
    if (f == "draw_calls") return double(r.counters.drawCalls);
    if (f == "objects") return double(r.counters.objects);
    if (f == "visible") return double(r.counters.visible);
    if (f == "triangles") return double(r.counters.triangles);
    if (f == "occluded") return double(r.counters.occluded);
    if (f.rfind("gpu.", 0) == 0) {
        auto it = r.gpuMs.find(f.substr(4));
        return it == r.gpuMs.end() ? 0.0 : it->second;
    }
    return 0.0;
}

std::set<std::string> gpuPasses(const std::vector<FrameRecord>& frames) {
    std::set<std::string> s;
    for (auto& f : frames)
        for (auto& [k, v] : f.gpuMs) s.insert(k);
    return s;
}

nlohmann::json statJson(const Stat& s) {
    return {{"median", s.median}, {"p95", s.p95}, {"p99", s.p99}, {"min", s.min}, {"max", s.max}, {"mean", s.mean}};
}
} // namespace

void FrameReport::keepLast(size_t n) {
    if (frames_.size() <= n) return;
    frames_.erase(frames_.begin(), frames_.end() - long(n));
    index_.clear();
    for (size_t i = 0; i < frames_.size(); ++i) index_[frames_[i].frame] = i;
}

void FrameReport::setGpu(uint64_t frame, const std::map<std::string, double>& passes) {
    auto it = index_.find(frame);
    if (it == index_.end()) return;
    // Adds: a pass timed twice in a frame (the occlusion draw: early and late set) may arrive in two collects.
    for (auto& [k, v] : passes) frames_[it->second].gpuMs[k] += v;
}

void FrameReport::setLate(uint64_t frame, const std::string& view, uint64_t visible, uint64_t triangles,
                          uint64_t occluded) {
    auto it = index_.find(frame);
    if (it == index_.end()) return;
    FrameRecord& r = frames_[it->second];
    ViewCounts& v = r.views[view];
    v.visible = visible;
    v.triangles = triangles;
    v.occluded = occluded;
    v.counted = true;
    if (view == r.mainView) {
        r.counters.visible = visible;
        r.counters.triangles = triangles;
        r.counters.occluded = occluded;
        r.counters.cullCounted = true;
    }
}

void FrameReport::setLateLights(uint64_t frame, const std::string& view, const LightGridCounts& lights) {
    auto it = index_.find(frame);
    if (it == index_.end()) return;
    ViewCounts& v = frames_[it->second].views[view];
    v.hasLightGrid = true;
    v.lights = lights;
}

void FrameReport::setLateShadowCasters(uint64_t frame, const std::string& view, uint64_t casters, uint64_t triangles) {
    auto it = index_.find(frame);
    if (it == index_.end()) return;
    ShadowCounts& s = frames_[it->second].views[view].shadows;
    s.hasCasters = true;
    s.casters = casters;
    s.casterTriangles = triangles;
}

std::vector<double> FrameReport::series(const std::string& f) const {
    std::vector<double> v;
    v.reserve(frames_.size());
    for (auto& r : frames_)
        if (has(r, f)) v.push_back(field(r, f));
    return v;
}

std::string FrameReport::toJson(const RunInfo& info) const {
    nlohmann::json j;
    j["run"] = {{"scene", info.scene},         {"renderer", info.renderer},     {"backend", info.backend},
                {"gl_version", info.glVersion}, {"gl_renderer", info.glRenderer}, {"cull", info.cull},
                {"path", info.path},           {"width", info.width},           {"height", info.height},
                {"animate", info.animate},     {"frames", frames_.size()},     {"lod_error_px", info.lodErrorPx}};
    auto passes = gpuPasses(frames_);
    nlohmann::json frames = nlohmann::json::array();
    for (size_t i = 0; i < frames_.size(); ++i) {
        const FrameRecord& r = frames_[i];
        nlohmann::json cpu, gpu = nlohmann::json::object();
        for (const char* f : kCpuFields) cpu[f] = field(r, f);
        for (auto& [k, v] : r.gpuMs) gpu[k] = v;
        nlohmann::json views = nlohmann::json::object();
        for (auto& [name, c] : r.views) {
            views[name] = {{"visible", nullptr}, {"triangles", nullptr}, {"occluded", nullptr}};
            if (c.counted) views[name] = {{"visible", c.visible}, {"triangles", c.triangles}, {"occluded", c.occluded}};
            if (c.hasLightGrid)
                views[name]["light_grid"] = {{"listed", c.lights.listed}, {"dropped", c.lights.dropped},
                                             {"tiles_over_limit", c.lights.tilesOverLimit},
                                             {"max_per_tile", c.lights.maxPerTile}};
            if (c.shadows.ran) {
                nlohmann::json sj = {{"views", c.shadows.views}, {"lights", c.shadows.lights},
                                     {"dropped_lights", c.shadows.dropped}, {"atlas_texels", c.shadows.atlasTexels}};
                if (c.shadows.hasCasters) {
                    sj["casters"] = c.shadows.casters;
                    sj["caster_triangles"] = c.shadows.casterTriangles;
                }
                views[name]["shadows"] = sj;
            }
        }
        nlohmann::json fr = {{"frame", r.frame}, {"passes", r.passes}, {"cpu_ms", cpu}, {"gpu_ms", gpu}, {"views", views}};
        for (const char* f : kCounterFields) fr[f] = has(r, f) ? nlohmann::json(uint64_t(field(r, f))) : nlohmann::json();
        frames.push_back(fr);
    }
    j["frames"] = frames;
    nlohmann::json summary, cpu, gpu = nlohmann::json::object(), counters;
    for (const char* f : kCpuFields) cpu[f] = statJson(summarize(series(f)));
    for (auto& p : passes) gpu[p] = statJson(summarize(series("gpu." + p)));
    for (const char* f : kCounterFields) counters[f] = statJson(summarize(series(f)));
    summary["cpu_ms"] = cpu;
    summary["gpu_ms"] = gpu;
    summary["counters"] = counters;
    j["summary"] = summary;
    if (hasStartup_)
        j["startup"] = {{"open_ms", startup_.open},         {"lights_ms", startup_.lights}, {"lods_ms", startup_.lods},
                        {"context_ms", startup_.context},   {"renderer_ms", startup_.renderer},
                        {"shaders_ms", startup_.shaders},   {"upload_ms", startup_.upload},
                        {"first_frame_ms", startup_.firstFrame}, {"total_ms", startup_.total},
                        {"pool_meshes_stored", startup_.poolMeshesStored},
                        {"pool_meshes_converted", startup_.poolMeshesConverted}};
    return j.dump(2) + "\n";
}

std::string FrameReport::toText(const RunInfo& info) const {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "frame report: %s, renderer %s, %ux%u, %zu frames, %s (%s)\n",
                  info.scene.c_str(), info.renderer.c_str(), info.width, info.height, frames_.size(),
                  info.glRenderer.c_str(), info.backend.c_str());
    out += line;
    std::snprintf(line, sizeof line, "  %-14s %10s %10s %10s %10s %10s\n", "ms", "median", "p95", "p99", "min", "max");
    out += line;
    auto row = [&](const std::string& name, const std::string& f) {
        Stat s = summarize(series(f));
        std::snprintf(line, sizeof line, "  %-14s %10.3f %10.3f %10.3f %10.3f %10.3f\n", name.c_str(), s.median, s.p95,
                      s.p99, s.min, s.max);
        out += line;
    };
    for (const char* f : kCpuFields) row(std::string("cpu ") + f, f);
    for (auto& p : gpuPasses(frames_)) row("gpu " + p, "gpu." + p);
    if (!frames_.empty()) {
        const FrameCounters& c = frames_.back().counters;
        auto culled = [&](uint64_t n) { return c.cullCounted ? std::to_string(n) : std::string("null"); };
        std::snprintf(line, sizeof line, "  last frame: gl_calls=%llu draw_calls=%llu objects=%llu visible=%s triangles=%s occluded=%s\n",
                      (unsigned long long)c.glCalls, (unsigned long long)c.drawCalls, (unsigned long long)c.objects,
                      culled(c.visible).c_str(), culled(c.triangles).c_str(), culled(c.occluded).c_str());
        out += line;
    }
    if (hasStartup_) {
        const StartupTimes& t = startup_;
        std::snprintf(line, sizeof line,
                      "  startup ms: open %.1f, lights %.1f, lods %.1f, context %.1f, renderer %.1f (shaders %.1f, upload %.1f), "
                      "first frame %.1f, total %.1f; pool meshes stored %llu, converted %llu\n",
                      t.open, t.lights, t.lods, t.context, t.renderer, t.shaders, t.upload, t.firstFrame, t.total,
                      (unsigned long long)t.poolMeshesStored, (unsigned long long)t.poolMeshesConverted);
        out += line;
    }
    return out;
}

bool writeFileAtomically(const std::string& path, const std::string& text, std::string& why) {
    // A name no other writer picks (portable: no process id API needed): clock ticks and this thread's id.
    std::string tmp = path + ".tmp-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) +
                      "-" + std::to_string(std::hash<std::thread::id>{}(std::this_thread::get_id()));
    {
        std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
        if (!o || !(o << text) || !(o.flush())) {
            std::remove(tmp.c_str());
            why = path + ": cannot write";
            return false;
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        why = path + ": cannot move the written file into place";
        return false;
    }
    return true;
}

} // namespace breach
