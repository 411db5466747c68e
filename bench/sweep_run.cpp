#include "sweep_run.h"

#include "membw.h"

#include "breach/package/condition_geometry.h"
#include "breach/assets/scene_source.h"
#include "breach/gl/loader.h"
#include "breach/platform/files.h"
#include "breach/platform/task_pool.h"
#include "breach/render/make_renderer.h"
#include "breach/resources/object_buffer.h"
#include "breach/scene/object_transforms.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace bench {

using namespace breach;

bool Output::write(std::string& why) const {
    return writeFileAtomically(dir + "/bench.csv", csvText(rows), why) &&
           writeFileAtomically(dir + "/bench.json", jsonText(header, rows), why) &&
           writeFileAtomically(dir + "/glcalls.csv", calls, why);
}

SweepRun::SweepRun(const BenchOptions& o, const Row& common, size_t totalRuns, const CpuTimer& elapsed,
                   RenderTarget& target, Output& out)
    : o_(o), common_(common), totalRuns_(totalRuns), elapsed_(elapsed), target_(target), out_(out) {}

bool SweepRun::budgetLeft(double estimate) const {
    return o_.timeBudgetS <= 0 || elapsed_.ms() / 1000.0 + estimate <= o_.timeBudgetS;
}

std::string SweepRun::budgetNote() const {
    return "skipped: time budget of " + formatCount(o_.timeBudgetS) + " s";
}

void SweepRun::emit(Row row) {
    std::fputs(tableLine(row).c_str(), stdout);
    std::fflush(stdout);
    out_.rows.push_back(std::move(row));
    std::string w;
    if (!out_.write(w)) std::fprintf(stderr, "error: %s\n", w.c_str());
}

void SweepRun::uploadLimit(uint64_t objects, unsigned requested, Row& row) {
    const unsigned t = platform::uploadThreads(objects, platform::TaskPool::hardwareThreads(), requested);
    if (!memcpyGBps_.count(t)) memcpyGBps_[t] = mappedMemcpyGBps(size_t(1000000) * kTransformBytes, t);
    row["upload_threads"] = std::to_string(t);
    if (memcpyGBps_[t] > 0.0)
        row["upload_limit_ms"] = formatMs(double(objects) * double(kTransformBytes) / (memcpyGBps_[t] * 1e6));
}

// The case's scene, unless the one loaded last is it (with the same LOD chains): a failure becomes the case's skip.
void SweepRun::loadCaseScene(const CaseSpec& c, CaseRun& k) {
    const std::string spec = c.scene + (c.lodLevels ? "#lods=" + std::to_string(c.lodLevels) : "");
    if (loadedSpec_ == spec) return;
    scene_ = std::make_unique<Scene>();
    loadedSpec_ = spec;
    ImportResult r = loadScene(c.scene, *scene_);
    for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s: %s\n", c.scene.c_str(), w.c_str());
    if (!r.ok) k.skip = "scene failed to load: " + r.error;
    else if (scene_->objects.empty()) k.skip = "scene has no drawable objects";
    if (k.skip.empty() && c.lodLevels) {
        LodOptions lods; // as breach-condition --simplify-lods N would store them (without its mesh ordering)
        lods.levels = c.lodLevels;
        buildLods(*scene_, lods);
    }
    if (!k.skip.empty()) loadedSpec_.clear();
}

// The case's columns, its scene and view, and the frame counts its size gets.
void SweepRun::prepare(const CaseSpec& c, CaseRun& k) {
    k.base = common_;
    k.base["scene"] = c.sceneName;
    k.base["dynamic"] = c.dynamic ? "1" : "0";
    if (c.objects) {
        k.base["objects"] = std::to_string(c.objects);
        k.base["meshes"] = std::to_string(c.meshes);
        k.base["lights"] = std::to_string(c.lights);
    }
    bool anyToRun = false;
    for (const VariantSpec& v : c.variants) anyToRun |= v.skip.empty();
    if (anyToRun && !budgetLeft(0)) k.skip = budgetNote();
    if (anyToRun && k.skip.empty()) loadCaseScene(c, k);
    std::string why;
    if (anyToRun && k.skip.empty()) {
        k.base["objects"] = std::to_string(scene_->objects.size());
        k.base["meshes"] = std::to_string(scene_->meshes.size());
        size_t punctual = 0;
        for (const Light& l : scene_->lights) punctual += l.type != LightType::Directional;
        k.base["lights"] = std::to_string(punctual);
        if (o_.maxObjects && scene_->objects.size() > o_.maxObjects)
            k.skip = "skipped: above --max-objects " + std::to_string(o_.maxObjects);
        else if (!makeViewFromArgument(c.camera, *scene_, o_.width, o_.height, k.view, why))
            k.skip = "camera '" + c.camera + "': " + why;
    }
    k.objects = anyToRun && k.skip.empty() ? scene_->objects.size() : c.objects;
    k.counts = {uint32_t(o_.frames), uint32_t(o_.warmup)};
    if (k.objects > kPerObjectLimit) k.counts = {uint32_t(o_.bigFrames), uint32_t(std::min<int64_t>(o_.warmup, 3))};
}

void SweepRun::runCase(const CaseSpec& c) {
    CaseRun k;
    prepare(c, k);
    for (const VariantSpec& v : c.variants) runOne(c, v, k);
}

void SweepRun::runOne(const CaseSpec& c, const VariantSpec& v, CaseRun& k) {
    ++run_;
    Row row = k.base;
    row["variant"] = v.renderer;
    if (v.options.path != DrawPath::Auto) row["path"] = drawPathName(v.options.path);
    row["cull"] = cullModeName(v.options.cull);
    if (c.lodLevels) {
        char px[32];
        std::snprintf(px, sizeof px, "%g", double(v.options.lodErrorPx));
        row["lod_px"] = px;
    }
    std::string skip = !v.skip.empty() ? v.skip : k.skip;
    if (skip.empty() && !budgetLeft(lastSeconds_)) skip = budgetNote();
    std::fprintf(stderr, "[%zu/%zu] %s %s%s%s ... ", run_, totalRuns_, c.label().c_str(), v.renderer.c_str(),
                 v.options.path != DrawPath::Auto ? (std::string("/") + drawPathName(v.options.path)).c_str() : "",
                 v.note.empty() ? "" : (" (" + v.note + ")").c_str());
    if (!skip.empty()) {
        std::fprintf(stderr, "%s\n", skip.c_str());
        row["note"] = v.note.empty() ? skip : v.note + "; " + skip;
        emit(row);
        return;
    }
    VariantResult res = runVariant(*scene_, k.view, c, v, k.counts, target_);
    lastSeconds_ = res.seconds;
    for (auto& [key, val] : res.row) row[key] = val;
    addMeasurements(c, v, k, res, row);
    std::fprintf(stderr, "%.1f s%s\n", res.seconds, res.ok ? "" : " (failed)");
    if (!res.ok) ++failed_;
    if (o_.images && res.ok && !res.image.rgba.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(o_.out + "/images", ec);
        std::string name = o_.out + "/images/" + std::to_string(run_) + "-" + v.renderer + ".png";
        std::string why;
        if (!writePng(name, res.image, why)) std::fprintf(stderr, "warning: %s\n", why.c_str());
    }
    compare(v, res, k, row);
    emit(row);
}

// The columns the bench derives from a variant's result: the upload's limit, the expand renderer's index bytes, the
// GL call profile (to glcalls.csv).
void SweepRun::addMeasurements(const CaseSpec& c, const VariantSpec& v, const CaseRun& k, VariantResult& res,
                               Row& row) {
    // Fully dynamic rows of the renderers with GPU object records: the threads their upload ran on and the time
    // memcpy takes to write the same 48-byte records on as many threads (the bandwidth limit).
    if (c.dynamic && v.renderer != "direct" && res.ok) uploadLimit(k.objects, v.options.uploadThreads, row);
    // The expand renderer writes every drawn index each frame: 3 per triangle, 4 bytes each.
    if (v.renderer == "expand" && res.ok && !row["triangles"].empty())
        row["expand_index_bytes"] = formatCount(std::stod(row["triangles"]) * 12.0);
    if (!res.calls.empty()) recordCalls(c, v, k.counts, res, row);
}

void SweepRun::recordCalls(const CaseSpec& c, const VariantSpec& v, FrameCounts counts, const VariantResult& res,
                           Row& row) {
    double us = 0;
    for (const gl::CallTime& t : res.calls) {
        char line[512];
        std::snprintf(line, sizeof line, "%zu,%s,%s,%s,%s,%s,%s,%.3f,%.4f\n", out_.rows.size() + 1, v.renderer.c_str(),
                      c.sceneName.c_str(), row["objects"].c_str(), row["dynamic"].c_str(), row["note"].c_str(),
                      t.name.c_str(), double(t.calls) / counts.frames, t.ns / 1000.0 / counts.frames);
        out_.calls += line;
        us += t.ns / 1000.0 / counts.frames;
    }
    std::fprintf(stderr, "gl-profile: %zu entry points, %.2f us of GL calls per frame; top: %s %.2f us\n",
                 res.calls.size(), us, res.calls[0].name.c_str(), res.calls[0].ns / 1000.0 / counts.frames);
}

// The first variant that renders is the case's reference (direct, first in every case that has it); every later
// one gets its PSNR and largest difference against it.
void SweepRun::compare(const VariantSpec& v, VariantResult& res, CaseRun& k, Row& row) {
    if (!res.ok) return;
    if (k.referenceName.empty()) {
        k.reference = std::move(res.image);
        k.referenceName = v.renderer + (v.renderer == "direct" ? "" : "/" + row["path"]);
        if (v.renderer != "direct") row["note"] += std::string(row["note"].empty() ? "" : "; ") + "reference";
        return;
    }
    ImageDiff d;
    std::string why;
    if (compareImages(k.reference, res.image, d, nullptr, why)) {
        row["psnr"] = formatPsnr(d.psnr);
        row["max_diff"] = std::to_string(d.maxDiff);
        if (k.referenceName != "direct")
            row["note"] += std::string(row["note"].empty() ? "" : "; ") + "psnr vs " + k.referenceName;
    }
}

} // namespace bench
