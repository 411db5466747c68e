// The benchmark's cases: which scenes, which renderer variants on each, in which order (most important first, so a
// time budget cuts the least important cases).
#pragma once

#include "breach/render/renderer.h"

#include <cstdint>
#include <string>
#include <vector>

namespace bench {

// Where World::animate (the benchmark's simulation of a dynamic case) runs before each frame.
enum class Simulation {
    RenderThread,        // on the render thread
    OwnThread,           // on another thread, joined before the frame (the render thread sleeps until it is done)
    OwnThreadSpinning,   // ... the render thread spinning until it is done
};

// What the render thread does before each frame, outside the timing, for VariantSpec::gapMs.
enum class BeforeFrame {
    Nothing,
    Sleep,               // it sleeps
    Spin,                // it spins on the clock instead (its core stays busy)
    SpinTraffic,         // Spin, then memcpy of the dynamic upload's bytes (64 B read + 48 written an object) on the
                         // upload's threads
    SpinRingWrites,      // Spin, then those 48-byte records written into a mapped buffer made as StreamRing makes it
    SpinRingWritesCopy,  // ... and that buffer's glCopyNamedBufferSubData into a device buffer
    SpinRingCopy,        // Spin, then the copy alone
    SpinRingWritesCopyFence, // writes and copy, then the upload's barrier and fence (glMemoryBarrier, glFenceSync)
};

struct VariantSpec {
    std::string renderer;             // makeRenderer name: direct, instanced, mdi-cpu, indirect, expand
    breach::RenderOptions options;
    bool gpuTimer = true;             // false: no GpuTimer in the frame loop, no GPU scopes (profiling=off)
    std::string note;                 // goes to the row's note column
    std::string skip;                 // non-empty: not run, a row with this note instead
    bool glProfile = false;           // time every GL call of the measured frames (glcalls.csv; adds ~2 clock reads a call)
    Simulation simulation = Simulation::RenderThread; // dynamic cases only
    BeforeFrame beforeFrame = BeforeFrame::Nothing;
    uint32_t gapMs = 0;               // how long beforeFrame sleeps or spins (0: not at all)
};

// Which sub-sweep a case belongs to, when it is one that its label names.
enum class CaseKind {
    Plain,
    Shadows,    // the shadow sweep: its variants render the sun's shadow maps (label shadows=on)
    CullSweep,  // the occlusion sweep: frustum/occlusion x LOD off/1 px (label cull-sweep)
    IdleCamera, // camera=idle: looking away from everything (GPU idle; the CPU cost alone)
    FetchSweep, // pulling against attribute fetch (label fetch-sweep)
};

struct CaseSpec {
    std::string scene;                // loadScene argument
    std::string sceneName;            // CSV scene column
    std::string camera;               // makeViewFromArgument argument
    uint64_t objects = 0;             // synthetic: the object count (0 for files: known after loading)
    uint32_t meshes = 0;
    uint32_t lights = 0;              // synthetic: point lights (Forward+ sweep)
    CaseKind kind = CaseKind::Plain;
    bool dynamic = false;             // World::animate every frame
    uint32_t lodLevels = 0;           // the LOD sweep: chains built at load (buildLods, this many levels; label lods=N)
    std::vector<VariantSpec> variants;
    std::string label() const;        // "synthetic objects=16000 meshes=10 static", "... shadows=on static"
};

struct SweepConfig {
    bool quick = false;
    bool profileOverhead = false;
    std::vector<std::string> variants; // empty: all four
    uint64_t maxObjects = 0;           // 0: no limit
    std::string scenesDir, assimpDir;  // where the real scenes are
    std::string assetsDir;             // the project's own scenes (assets/scenes: the occlusion wall)
};

// The variant names in render order; direct first (its last frame is the reference image).
const std::vector<std::string>& allVariants();

// Missing real scenes are left out with a line on stderr.
std::vector<CaseSpec> buildSweep(const SweepConfig& config);

// Per-object variants (direct, instanced, mdi-cpu) are not run above this many objects.
constexpr uint64_t kPerObjectLimit = 64000;

} // namespace bench
