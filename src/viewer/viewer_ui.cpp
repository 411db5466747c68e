// The viewer's ImGui panel.
#include "viewer_ui.h"

#include "breach/render/capabilities.h"
#include "breach/render/make_renderer.h"
#include "viewer_args.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace breach::viewer {

namespace {

constexpr size_t kGraphFrames = 240;

// The last kGraphFrames values of a report field, for a scrolling graph.
// GPU fields: the newest frames whose timer queries have not come back yet are left out (not drawn as 0 ms).
std::vector<float> lastValues(const FrameReport& report, const std::string& field) {
    std::vector<double> all = report.series(field);
    if (field.rfind("gpu.", 0) == 0) {
        const std::string pass = field.substr(4);
        size_t n = all.size();
        const auto& frames = report.frames();
        while (n > 0 && frames[n - 1].gpuMs.count(pass) == 0) --n;
        all.resize(n);
    }
    size_t first = all.size() > kGraphFrames ? all.size() - kGraphFrames : 0;
    return std::vector<float>(all.begin() + long(first), all.end());
}

void graph(const char* label, const std::vector<float>& v) {
    if (v.empty()) return;
    float mx = *std::max_element(v.begin(), v.end());
    char overlay[64];
    std::snprintf(overlay, sizeof overlay, "%.3f ms (max %.3f)", v.back(), mx);
    ImGui::PlotLines(label, v.data(), int(v.size()), 0, overlay, 0.0f, std::max(mx * 1.1f, 1e-3f), ImVec2(0, 40));
}

template <class T>
bool combo(const char* label, T& value, const std::vector<std::pair<const char*, T>>& items) {
    bool changed = false;
    const char* current = "?";
    for (auto& [n, v] : items)
        if (v == value) current = n;
    if (ImGui::BeginCombo(label, current)) {
        for (auto& [n, v] : items) {
            bool selected = v == value;
            if (ImGui::Selectable(n, selected) && !selected) {
                value = v;
                changed = true;
            }
        }
        ImGui::EndCombo();
    }
    return changed;
}

} // namespace

void addLog(UiState& ui, const std::string& line) {
    // Each line of a multi-line entry (a shader compiler's log) gets the prefix.
    for (size_t at = 0; ui.echoLog && at <= line.size();) {
        size_t nl = std::min(line.find('\n', at), line.size());
        std::fprintf(stderr, "breach-viewer: %.*s\n", int(nl - at), line.c_str() + at);
        at = nl + 1;
    }
    ui.log.push_back(line);
    if (ui.log.size() > 200) ui.log.erase(ui.log.begin());
}

namespace {

// The scene's name and size, the GPU, the status line.
void panelHeader(const UiState& ui) {
    ImGui::TextWrapped("%s", ui.sceneName.c_str());
    ImGui::Text("%zu objects, %zu meshes | %s", ui.objects, ui.meshes, ui.gpuName.c_str());
    if (!ui.status.empty()) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%s", ui.status.c_str());
}

// The renderer; options the new one does not take go back to their defaults (they would be refused): what each
// takes is render/capabilities.h's table.
void rendererCombo(UiState& ui) {
    std::vector<std::pair<const char*, std::string>> offered;
    for (const RendererCaps& c : rendererTable())
        if (viewer::viewerOffers(c.name)) offered.push_back({c.name, c.name});
    std::string r = ui.renderer;
    if (!combo<std::string>("renderer", r, offered)) return;
    ui.renderer = r;
    const RendererCaps& caps = *findRenderer(r);
    if (!caps.pathOption || !(caps.paths & optionBit(ui.options.path))) ui.options.path = DrawPath::Auto;
    if (!caps.poolOptions) {
        ui.options.vertexFormat = RenderOptions{}.vertexFormat;
        ui.options.textures = TextureChoice::Auto;
    }
    ui.rebuildRenderer = true;
}

// Draw path, vertex format and texture path: the GPU-driven renderers' (the rungs the renderer has).
void gpuDrivenCombos(UiState& ui) {
    const RendererCaps& caps = *findRenderer(ui.renderer);
    std::vector<std::pair<const char*, DrawPath>> paths = {{"auto", DrawPath::Auto}};
    for (DrawPath p : {DrawPath::Mdic, DrawPath::Mdi, DrawPath::BaseInstance})
        if (caps.pathOption && (caps.paths & optionBit(p))) paths.push_back({drawPathName(p), p});
    ImGui::BeginDisabled(paths.size() == 1);
    ui.rebuildRenderer |= combo<DrawPath>("draw path", ui.options.path, paths);
    ImGui::EndDisabled();
    ImGui::BeginDisabled(!caps.poolOptions);
    ui.rebuildRenderer |= combo<VertexFormatChoice>(
        "vertex format", ui.options.vertexFormat,
        {{"packed", VertexFormatChoice::Packed}, {"float32", VertexFormatChoice::Float32}});
    ui.rebuildRenderer |= combo<TextureChoice>("textures", ui.options.textures,
                                               {{"auto", TextureChoice::Auto}, {"arrays", TextureChoice::Arrays},
                                                {"bindless", TextureChoice::Bindless}});
    ImGui::EndDisabled();
}

// Culling and LOD error: the cull modes and the LOD selection the renderer has (render/capabilities.h; occlusion is
// a pass of the GPU cull). A mode it lacks goes back to frustum.
void cullingCombos(UiState& ui) {
    const RendererCaps& caps = *findRenderer(ui.renderer);
    std::vector<std::pair<const char*, CullMode>> culls;
    for (CullMode c : {CullMode::None, CullMode::Frustum, CullMode::Occlusion})
        if (caps.culls & optionBit(c)) culls.push_back({cullModeName(c), c});
    ui.rebuildRenderer |= combo<CullMode>("culling", ui.options.cull, culls);
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("occlusion: two-phase Hi-Z culling (what was visible last frame is drawn first; the rest "
                          "is tested against the depth it made)");
    if (!(caps.culls & optionBit(ui.options.cull))) {
        ui.options.cull = CullMode::Frustum;
        ui.rebuildRenderer = true;
    }
    ImGui::BeginDisabled(!caps.lod);
    ui.rebuildRenderer |= combo<float>("LOD error", ui.options.lodErrorPx,
                                       {{"off (level 0)", 0.0f}, {"0.5 px", 0.5f}, {"1 px", 1.0f}, {"2 px", 2.0f},
                                        {"4 px", 4.0f}});
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("the GPU cull draws each object's coarsest LOD level whose projected error stays within "
                          "this (meshes with chains: breach-condition --simplify-lods)");
    ImGui::EndDisabled();
}

// Freeze culling, debug view, shadows, the path in use, animate, vsync, framing and the scene's cameras.
void viewSwitches(UiState& ui) {
    ImGui::Checkbox("freeze culling", &ui.freezeCulling);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("keep the last cull while the camera moves: what was culled shows");
    combo<DebugView>("debug view", ui.debug,
                     {{"none", DebugView::None}, {"normals", DebugView::Normals}, {"basecolor", DebugView::BaseColor},
                      {"depth", DebugView::Depth}, {"objectid", DebugView::ObjectId}, {"uv", DebugView::Uv},
                      {"light tiles", DebugView::LightTiles}, {"shadow atlas", DebugView::ShadowAtlas}});
    if (ImGui::Checkbox("shadows", &ui.options.shadows)) ui.rebuildRenderer = true;
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("shadow maps for the lights that cast them (off: no shadow pass)");
    ImGui::Text("path in use: %s", ui.pathName.c_str());
    ImGui::Checkbox("animate", &ui.animate);
    ImGui::SameLine();
    ImGui::Checkbox("vsync", &ui.vsync);
    if (ImGui::Button("frame scene (F)")) ui.frameScene = true;
    for (size_t i = 0; i < ui.cameraNames.size(); ++i) {
        ImGui::SameLine();
        if (ImGui::Button((ui.cameraNames[i] + "##cam" + std::to_string(i)).c_str())) ui.selectCamera = int(i);
    }
}

void rendererSection(UiState& ui) {
    if (!ImGui::CollapsingHeader("Renderer", ImGuiTreeNodeFlags_DefaultOpen)) return;
    rendererCombo(ui);
    gpuDrivenCombos(ui);
    cullingCombos(ui);
    viewSwitches(ui);
}

void syntheticSection(UiState& ui) {
    if (!ui.isSynthetic || !ImGui::CollapsingHeader("Synthetic scene")) return;
    int objects = int(ui.synthetic.objects), meshes = int(ui.synthetic.meshes), seed = int(ui.synthetic.seed);
    bool changed = ImGui::InputInt("objects", &objects, 1000, 10000);
    changed |= ImGui::InputInt("meshes", &meshes, 1, 10);
    changed |= ImGui::InputInt("seed", &seed);
    if (changed) {
        ui.synthetic.objects = uint32_t(std::clamp(objects, 1, 10000000));
        ui.synthetic.meshes = uint32_t(std::clamp(meshes, 1, 100000));
        ui.synthetic.seed = uint32_t(std::max(seed, 0));
    }
    if (ImGui::Button("rebuild scene")) ui.rebuildScene = true;
}

// The last frame's counters; visible/triangles of the GPU-driven renderer arrive a few frames late: the newest known.
void counterLines(const UiState& ui, const FrameReport& report) {
    if (report.frames().empty()) return;
    const FrameCounters& c = report.frames().back().counters;
    ImGui::Text("gl calls %llu  draw calls %llu", (unsigned long long)c.glCalls, (unsigned long long)c.drawCalls);
    uint64_t visible = 0, triangles = 0, occluded = 0;
    for (auto it = report.frames().rbegin(); it != report.frames().rend(); ++it)
        if (it->counters.cullCounted) { // a frame that counted 0 visible is known too
            visible = it->counters.visible;
            triangles = it->counters.triangles;
            occluded = it->counters.occluded;
            break;
        }
    ImGui::Text("visible %llu / %llu objects, %llu triangles", (unsigned long long)visible,
                (unsigned long long)c.objects, (unsigned long long)triangles);
    if (ui.options.cull == CullMode::Occlusion)
        ImGui::Text("occluded %llu (in the frustum, hidden, not drawn)", (unsigned long long)occluded);
}

// The shadow pass's line and graphs, in frames where it ran.
void shadowGraphs(const FrameReport& report) {
    if (report.frames().empty() || !(report.frames().back().cpu.shadows > 0.0)) return;
    auto v = report.frames().back().views.find("main");
    if (v != report.frames().back().views.end() && v->second.shadows.ran)
        ImGui::Text("shadow maps: %llu light(s), %llu view(s), %llu dropped", (unsigned long long)v->second.shadows.lights,
                    (unsigned long long)v->second.shadows.views, (unsigned long long)v->second.shadows.dropped);
    graph("cpu shadows", lastValues(report, "shadows"));
    graph("gpu shadows.main", lastValues(report, "gpu.shadows.main"));
}

void gpuGraph(const FrameReport& report, const char* pass) {
    graph((std::string("gpu ") + pass).c_str(), lastValues(report, std::string("gpu.") + pass));
}

void statsSection(UiState& ui, const FrameReport& report, double fps) {
    if (!ImGui::CollapsingHeader("Stats", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::Text("%.1f fps", fps);
    counterLines(ui, report);
    graph("cpu total", lastValues(report, "cpu_total"));
    graph("cpu upload", lastValues(report, "upload"));
    graph("cpu cull", lastValues(report, "cull"));
    graph("cpu submit", lastValues(report, "submit"));
    shadowGraphs(report);
    // The GPU time of each pass the last frame ran (render/pass.h: the list follows the scene and options; a
    // report entry may add words to its scope name: "shadows.main (2 views)").
    gpuGraph(report, "frame");
    if (!report.frames().empty())
        for (const std::string& pass : report.frames().back().passes)
            gpuGraph(report, pass.substr(0, pass.find(' ')).c_str());
    if (ImGui::Button("write frame report")) ui.writeReport = true;
}

void logSection(const UiState& ui) {
    if (!ImGui::CollapsingHeader("Log")) return;
    ImGui::BeginChild("log", ImVec2(0, 120), true);
    for (const std::string& l : ui.log) ImGui::TextWrapped("%s", l.c_str());
    ImGui::EndChild();
}

void keysSection() {
    if (!ImGui::CollapsingHeader("Keys and mouse", ImGuiTreeNodeFlags_DefaultOpen)) return;
    ImGui::TextWrapped("orbit: left drag | pan: middle or shift + left drag | zoom: wheel | fly: right drag to "
                       "look, W/S A/D E/Q to move, wheel with right held for speed | F frame the scene | "
                       "P screenshot | H hide this panel | drop a glTF/GLB on the window to open it");
}

} // namespace

void drawPanel(UiState& ui, const FrameReport& report, double fps) {
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(380, std::max(200.0f, ImGui::GetIO().DisplaySize.y - 16.0f)), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.85f);
    ImGui::Begin("breach");
    panelHeader(ui);
    rendererSection(ui);
    syntheticSection(ui);
    statsSection(ui, report, fps);
    logSection(ui);
    keysSection();
    ImGui::End();
}

} // namespace breach::viewer
