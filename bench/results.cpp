// CSV / JSON / table formatting of result rows.
#include "results.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>

namespace bench {

const std::vector<std::string>& columns() {
    static const std::vector<std::string> c = {
        "machine", "date", "commit", "gl_vendor", "gl_renderer", "gl_version", "backend", "variant", "path", "vertex_fetch", "scene",
        "objects", "meshes", "lights", "dynamic", "cull", "lod_px", "width", "height", "frames", "package_ms_median", "package_ms_p95",
        "upload_ms_median", "upload_ms_p95", "upload_threads", "pool_lingers", "pool_parts_spinning", "pool_wakes_ahead", "upload_limit_ms", "cull_ms_median", "cull_ms_p95", "submit_ms_median", "submit_ms_p95",
        "cpu_shadows_ms_median", "cpu_total_ms_median", "cpu_total_ms_p95", "cpu_total_ms_p99", "frame_ms_median", "simulation_ms_median", "process_cpu_ms_per_frame",
        "gpu_upload_ms_median", "gpu_cull_ms_median", "gpu_hiz_ms_median", "gpu_depth_ms_median", "gpu_lights_ms_median",
        "gpu_shadows_ms_median", "gpu_draw_ms_median", "gpu_frame_ms_median", "gpu_frame_ms_p95", "gl_calls",
        "draw_calls", "visible", "triangles", "expand_index_bytes", "occluded", "shadow_views", "shadow_casters", "psnr", "max_diff", "note", "error"};
    return c;
}

namespace {

// Columns written as JSON numbers (the rest are strings).
bool numericColumn(const std::string& c) {
    static const std::set<std::string> text = {"machine",  "date",  "commit", "gl_vendor", "gl_renderer",
                                               "gl_version", "backend", "variant", "path", "vertex_fetch", "scene", "cull",
                                               "note", "error"};
    return text.count(c) == 0;
}

std::string csvField(const std::string& v) {
    if (v.find_first_of(",\"\n\r") == std::string::npos) return v;
    std::string q = "\"";
    for (char ch : v) {
        if (ch == '"') q += '"';
        q += ch;
    }
    return q + "\"";
}

std::string get(const Row& r, const std::string& c) {
    auto it = r.find(c);
    return it == r.end() ? std::string() : it->second;
}

nlohmann::ordered_json jsonValue(const std::string& column, const std::string& v) {
    if (v.empty()) return nullptr;
    if (!numericColumn(column)) return v;
    char* end = nullptr;
    double d = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0' || !std::isfinite(d)) return v; // "inf" stays a string (JSON has none)
    if (d == std::floor(d) && std::fabs(d) < 9e15 && v.find('.') == std::string::npos) return int64_t(d);
    return d;
}

} // namespace

std::string formatMs(double ms) {
    char b[64];
    std::snprintf(b, sizeof b, "%.4f", ms);
    return b;
}

std::string formatCount(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.0f", v);
    return b;
}

std::string formatPsnr(double db) {
    if (!std::isfinite(db)) return "inf";
    char b[64];
    std::snprintf(b, sizeof b, "%.2f", db);
    return b;
}

std::string csvText(const std::vector<Row>& rows) {
    std::string out;
    const auto& cols = columns();
    for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + cols[i];
    out += "\n";
    for (const Row& r : rows) {
        for (size_t i = 0; i < cols.size(); ++i) out += (i ? "," : "") + csvField(get(r, cols[i]));
        out += "\n";
    }
    return out;
}

std::string jsonText(const Row& header, const std::vector<Row>& rows) {
    nlohmann::ordered_json j;
    nlohmann::ordered_json run = nlohmann::ordered_json::object();
    for (auto& [k, v] : header) run[k] = jsonValue(k, v);
    j["run"] = run;
    nlohmann::ordered_json arr = nlohmann::ordered_json::array();
    for (const Row& r : rows) {
        nlohmann::ordered_json o = nlohmann::ordered_json::object();
        for (const std::string& c : columns()) o[c] = jsonValue(c, get(r, c));
        arr.push_back(o);
    }
    j["rows"] = arr;
    return j.dump(1) + "\n";
}

namespace {
const char* kTableFormat = "%-9s %-12s %-22.22s %8s %6s %-4s %10s %10s %10s %10s %10s %8s %7s %7s  %s\n";

// cpu_shadows_ms_median where the row ran shadow passes (the shadow sweep), else blank (0 ms: shadow maps off).
std::string shadowsCell(const Row& r) {
    const std::string v = get(r, "shadow_views");
    return v.empty() || v == "0" ? std::string() : get(r, "cpu_shadows_ms_median");
}
}

std::string tableHeader() {
    char b[512];
    std::snprintf(b, sizeof b, kTableFormat, "variant", "path", "scene", "objects", "meshes", "dyn", "cpu_ms", "submit",
                  "shadows", "frame_ms", "gpu_ms", "gl_calls", "draws", "psnr", "note / error");
    return b;
}

std::string tableLine(const Row& r) {
    std::string tail = get(r, "note");
    std::string err = get(r, "error");
    if (!err.empty()) tail += (tail.empty() ? "" : "; ") + std::string("ERROR: ") + err;
    char b[1024];
    std::snprintf(b, sizeof b, kTableFormat, get(r, "variant").c_str(), get(r, "path").c_str(), get(r, "scene").c_str(),
                  get(r, "objects").c_str(), get(r, "meshes").c_str(), get(r, "dynamic") == "1" ? "dyn" : "",
                  get(r, "cpu_total_ms_median").c_str(), get(r, "submit_ms_median").c_str(), shadowsCell(r).c_str(),
                  get(r, "frame_ms_median").c_str(), get(r, "gpu_frame_ms_median").c_str(), get(r, "gl_calls").c_str(),
                  get(r, "draw_calls").c_str(), get(r, "psnr").c_str(), tail.c_str());
    return b;
}

} // namespace bench
