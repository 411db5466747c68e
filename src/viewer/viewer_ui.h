// The viewer's Dear ImGui panel: the live switches (renderer, draw path, culling and freeze, LOD error, vertex
// format, texture path, debug view, synthetic scene), the stats (CPU ms per stage and GPU ms per pass as scrolling
// graphs from the frame report, counters, fps) and the message log. It only reads and writes UiState; the
// application acts on what changed.
#pragma once

#include "breach/assets/synthetic.h"
#include "breach/profile/frame_report.h"
#include "breach/render/renderer.h"

#include <deque>
#include <string>
#include <vector>

namespace breach::viewer {

struct UiState {
    // Settings (what the panel edits).
    std::string renderer = "indirect";
    RenderOptions options;
    DebugView debug = DebugView::None;
    bool freezeCulling = false;
    bool animate = false;
    bool vsync = true;
    bool isSynthetic = false;
    SyntheticParams synthetic;
    // What the panel asks for this frame.
    bool rebuildRenderer = false; // renderer, path, vertex format, texture path, culling or LOD error changed
    bool rebuildScene = false;    // synthetic parameters changed
    bool writeReport = false;
    bool frameScene = false;
    // What the panel shows.
    std::string sceneName, gpuName, status;
    std::vector<std::string> log; // newest last; warnings, errors, GL debug messages
    bool echoLog = true;          // addLog also prints each line to stderr as "breach-viewer: <line>" (--quiet: not)
    size_t objects = 0, meshes = 0;
    std::string pathName;
    std::vector<std::string> cameraNames; // the scene's glTF cameras
    int selectCamera = -1;                // set by the panel: look through that camera
};

// Draws the panel (between ImGui::NewFrame and ImGui::Render). report: the frames so far (the last ones are
// graphed); fps: frames per second over the last second.
void drawPanel(UiState& ui, const FrameReport& report, double fps);

// Adds a line to the log, keeping the last 200, and prints it to stderr as "breach-viewer: <line>" (each line of
// a multi-line entry) unless ui.echoLog is off, so scripted runs and tests see what the panel shows.
void addLog(UiState& ui, const std::string& line);

} // namespace breach::viewer
