// Sweep definition (issue "timing and benchmark"): the thesis's synthetic scenes, the indirect-only extension, the
// draw-path and vertex-format sub-sweeps, the Forward+ and shadow-map sweeps, and every real scene the tests use.
#include "sweep.h"

#include "breach/platform/files.h"
#include "breach/platform/task_pool.h"
#include "breach/render/capabilities.h"
#include "breach/render/make_renderer.h"

#include <algorithm>
#include <cstdio>

namespace bench {

using breach::DrawPath;
using breach::VertexFormatChoice;

const std::vector<std::string>& allVariants() {
    // render/capabilities.h's rendererTable() names in the bench's render order (direct first: the reference image;
    // the CPU-culled comparisons, then the GPU-culled renderers), which is not the table's.
    static const std::vector<std::string> v = {"direct", "instanced", "mdi-cpu", "indirect", "expand"};
    return v;
}

std::string CaseSpec::label() const {
    std::string s = sceneName;
    if (objects) s += " objects=" + std::to_string(objects) + " meshes=" + std::to_string(meshes);
    if (lights) s += " lights=" + std::to_string(lights);
    if (kind == CaseKind::Shadows) s += " shadows=on";
    if (lodLevels) s += " lods=" + std::to_string(lodLevels);
    if (kind == CaseKind::CullSweep) s += " cull-sweep";
    if (kind == CaseKind::IdleCamera) s += " camera=idle";
    if (kind == CaseKind::FetchSweep) s += " fetch-sweep";
    return s + (dynamic ? " dynamic" : " static");
}

namespace {

bool fileExists(const std::string& p) {
    return breach::platform::fileInfo(p).kind == breach::platform::FileKind::Regular;
}

class Builder {
public:
    explicit Builder(const SweepConfig& c) : c_(c) {}

    bool wanted(const std::string& variant) const {
        return c_.variants.empty() || std::find(c_.variants.begin(), c_.variants.end(), variant) != c_.variants.end();
    }

    // Shadow maps off: every synthetic sun casts shadows, and the sweeps measure what they measured before shadow
    // maps existed (bench/RESULTS.md); only the shadow sweep turns them on.
    VariantSpec variant(const std::string& name, const std::string& note = {}) const {
        VariantSpec v;
        v.renderer = name;
        v.note = note;
        v.options.shadows = false;
        return v;
    }

    // The four variants, with the per-object ones replaced by skip rows above kPerObjectLimit.
    std::vector<VariantSpec> standard(uint64_t objects) const {
        std::vector<VariantSpec> out;
        for (const std::string& name : allVariants()) {
            if (!wanted(name)) continue;
            VariantSpec v = variant(name);
            if (!breach::findRenderer(name)->gpuCull && objects > kPerObjectLimit)
                v.skip = "skipped: per-object variants stop at " + std::to_string(kPerObjectLimit) + " objects";
            out.push_back(v);
        }
        return out;
    }

    // Draw-path sub-sweep: the indirect renderer on each rung of the ladder.
    void addPaths(std::vector<VariantSpec>& vs) const {
        if (!wanted("indirect")) return;
        for (DrawPath p : {DrawPath::Mdic, DrawPath::Mdi, DrawPath::BaseInstance}) {
            VariantSpec v = variant("indirect", "path sweep");
            v.options.path = p;
            vs.push_back(v);
        }
    }

    CaseSpec synthetic(uint64_t objects, uint32_t meshes, bool dynamic, std::vector<VariantSpec> vs) const {
        CaseSpec c;
        c.scene = "synthetic:objects=" + std::to_string(objects) + ",meshes=" + std::to_string(meshes) + ",seed=1";
        c.sceneName = "synthetic";
        c.camera = "gltf"; // synthetic scenes carry a camera that frames the slab
        c.objects = objects;
        c.meshes = meshes;
        c.dynamic = dynamic;
        c.variants = std::move(vs);
        if (c_.maxObjects && objects > c_.maxObjects)
            for (VariantSpec& v : c.variants)
                if (v.skip.empty()) v.skip = "skipped: above --max-objects " + std::to_string(c_.maxObjects);
        return c;
    }

    // Forward+: the same scene with more and more point lights (direct, the reference, only where it is affordable:
    // it shades every light at every pixel).
    void lightSweep(std::vector<CaseSpec>& out, uint64_t objects, std::initializer_list<uint32_t> counts) const {
        for (uint32_t n : counts) {
            std::vector<VariantSpec> vs;
            if (wanted("direct") && n <= 256) vs.push_back(variant("direct"));
            if (wanted("indirect")) vs.push_back(variant("indirect", "lights=" + std::to_string(n)));
            if (vs.empty()) continue;
            CaseSpec c = synthetic(objects, 10, false, vs);
            c.scene += ",lights=" + std::to_string(n);
            c.lights = n;
            out.push_back(c);
        }
    }

    // Shadow maps: the object sweep's scenes (static, same camera) with the sun's shadow maps (up to 4 cascades),
    // direct and indirect; the shadow passes' CPU cost against the object count.
    void shadowSweep(std::vector<CaseSpec>& out, std::initializer_list<uint64_t> counts) const {
        for (uint64_t n : counts) {
            std::vector<VariantSpec> vs;
            for (const char* name : {"direct", "indirect"}) {
                if (!wanted(name)) continue;
                VariantSpec v = variant(name, "shadows=on");
                v.options.shadows = true;
                if (name != std::string("indirect") && n > kPerObjectLimit)
                    v.skip = "skipped: per-object variants stop at " + std::to_string(kPerObjectLimit) + " objects";
                vs.push_back(v);
            }
            if (vs.empty()) continue;
            CaseSpec c = synthetic(n, 10, false, vs);
            c.kind = CaseKind::Shadows;
            out.push_back(c);
        }
    }

    // LOD in the GPU cull: the scene with chains of 4 levels, indirect at 0 px (the reference: level 0) and the
    // thresholds the issue asks for; triangles drawn, GPU ms and PSNR against 0 px per row.
    std::vector<VariantSpec> lodVariants() const {
        std::vector<VariantSpec> vs;
        for (float px : {0.0f, 0.5f, 1.0f, 2.0f, 4.0f}) {
            char note[32];
            std::snprintf(note, sizeof note, "lod=%g px", double(px));
            VariantSpec v = variant("indirect", note);
            v.options.lodErrorPx = px;
            vs.push_back(v);
        }
        return vs;
    }
    // Synthetic cases and real scenes with 4-level LOD chains built at load, for the LOD and occlusion sweeps.
    void chainSweep(std::vector<CaseSpec>& out, std::initializer_list<uint64_t> counts,
                    const std::vector<VariantSpec>& variants, bool cullSweep) const {
        if (!wanted("indirect")) return;
        for (uint64_t n : counts) {
            CaseSpec c = synthetic(n, 10, false, variants);
            c.lodLevels = 4;
            c.kind = cullSweep ? CaseKind::CullSweep : CaseKind::Plain;
            out.push_back(c);
        }
    }
    void chainScene(std::vector<CaseSpec>& out, const std::string& dir, const std::string& rel, const std::string& camera,
                    const std::vector<VariantSpec>& variants, bool cullSweep) const {
        const std::string path = dir + "/" + rel;
        if (!wanted("indirect")) return;
        if (!fileExists(path)) {
            std::fprintf(stderr, "note: %s is absent; its %s case is left out\n", path.c_str(), cullSweep ? "occlusion" : "LOD");
            return;
        }
        CaseSpec c;
        c.scene = path;
        c.sceneName = rel.substr(rel.find_last_of('/') + 1);
        c.camera = camera;
        c.lodLevels = 4;
        c.kind = cullSweep ? CaseKind::CullSweep : CaseKind::Plain;
        c.variants = variants;
        out.push_back(c);
    }
    void lodSweep(std::vector<CaseSpec>& out, std::initializer_list<uint64_t> counts) const {
        chainSweep(out, counts, lodVariants(), false);
    }
    void lodScene(std::vector<CaseSpec>& out, const std::string& dir, const std::string& rel, const std::string& camera) const {
        chainScene(out, dir, rel, camera, lodVariants(), false);
    }

    // Occlusion (issue #12): frustum and occlusion culling, each with LOD off and at 1 px, on scenes with 4-level
    // chains: objects found hidden, triangles drawn, GPU ms per pass (hiz: the depth copy and the pyramid) and
    // PSNR against the first variant (frustum, LOD off).
    std::vector<VariantSpec> cullVariants() const {
        std::vector<VariantSpec> vs;
        for (breach::CullMode cull : {breach::CullMode::Frustum, breach::CullMode::Occlusion})
            for (float px : {0.0f, 1.0f}) {
                char note[64];
                std::snprintf(note, sizeof note, "cull=%s lod=%g px", breach::cullModeName(cull), double(px));
                VariantSpec v = variant("indirect", note);
                v.options.cull = cull;
                v.options.lodErrorPx = px;
                vs.push_back(v);
            }
        return vs;
    }
    void occlusionSweep(std::vector<CaseSpec>& out, std::initializer_list<uint64_t> counts) const {
        chainSweep(out, counts, cullVariants(), true);
    }
    void occlusionScene(std::vector<CaseSpec>& out, const std::string& dir, const std::string& rel,
                        const std::string& camera) const {
        chainScene(out, dir, rel, camera, cullVariants(), true);
    }

    // Static then dynamic of one synthetic scene (consecutive, so the scene is generated once).
    void staticAndDynamic(std::vector<CaseSpec>& out, uint64_t objects, uint32_t meshes, bool withPaths,
                          bool dynamicToo = true) const {
        std::vector<VariantSpec> vs = standard(objects);
        if (withPaths) addPaths(vs);
        out.push_back(synthetic(objects, meshes, false, vs));
        if (dynamicToo) out.push_back(synthetic(objects, meshes, true, standard(objects)));
    }

    // indirect with the GL call profile on.
    VariantSpec profiled(const std::string& note) const {
        VariantSpec v = variant("indirect", note);
        v.glProfile = true;
        return v;
    }

    // 1 upload thread, and a quarter, half and three quarters of the cores below the automatic cores - 1: whether
    // the frame's GL calls (cpu_total - upload) grow with the threads the upload keeps busy.
    void uploadThreadVariants(std::vector<VariantSpec>& vs) const {
        const unsigned cores = breach::platform::TaskPool::hardwareThreads();
        std::vector<unsigned> counts{1};
        for (unsigned t : {cores / 4, cores / 2, cores * 3 / 4})
            if (t > counts.back() && t + 1 < cores) counts.push_back(t);
        for (unsigned t : counts) {
            VariantSpec one = variant("indirect", "upload-threads=" + std::to_string(t));
            one.options.uploadThreads = t;
            vs.push_back(one);
        }
    }

    // World::animate (the benchmark's simulation, one thread, every object each frame) runs on the render thread
    // between frames; here on its own thread, so what the frame's GL calls cost after it is seen apart from what the
    // renderer costs.
    void simulationVariants(std::vector<VariantSpec>& vs) const {
        VariantSpec sim = variant("indirect", "simulation-thread");
        sim.simulation = Simulation::OwnThread;
        vs.push_back(sim);
        VariantSpec simProf = profiled("simulation-thread; gl-profile");
        simProf.simulation = Simulation::OwnThread;
        vs.push_back(simProf);
        // ... with the render thread spinning until the simulation is done (its core never idles: a frame after a
        // sleep pays for it on the VM hosts, the gap rows).
        VariantSpec simSpin = profiled("simulation-thread spin; gl-profile");
        simSpin.simulation = Simulation::OwnThreadSpinning;
        vs.push_back(simSpin);
        // The frame pool's workers spinning for the next upload instead of sleeping until it wakes them
        // (RenderOptions::workerLingerUs, off by default): 2 and 10 ms wake them ahead of each frame's upload (the
        // frames are regular), 30 ms outlasts the simulation between two uploads (simulation_ms_median) so they never
        // sleep; process_cpu_ms_per_frame says what the spinning costs.
        for (int64_t us : {int64_t(2000), int64_t(10000), int64_t(30000)}) {
            const std::string l = "linger=" + std::to_string(us / 1000) + "ms";
            VariantSpec lp = profiled(l + "; gl-profile");
            lp.options.workerLingerUs = us;
            vs.push_back(lp);
            VariantSpec ls = profiled("simulation-thread spin; " + l + "; gl-profile");
            ls.simulation = Simulation::OwnThreadSpinning;
            ls.options.workerLingerUs = us;
            vs.push_back(ls);
        }
    }

    // A dynamic frame at 64 000 objects follows ~ms of simulation on the render thread, a static one follows the
    // last frame at once: the same rows with the render thread asleep 10 ms before each frame, static and dynamic,
    // so an idle gap alone (GPU and CPU power states, the caches of whatever else runs) is seen apart from the
    // dynamic frame's own work; then the gap spinning (the core stays busy, no sleep state, and touches no memory,
    // so a slow frame after it is not the core's power state nor its caches); then the spinning gap followed by a
    // dynamic upload's memory traffic on its threads (no upload: does the pack's traffic, not the GL work of an
    // upload, make the calls after it slow?); then the same records written into a mapped buffer made as the
    // upload ring is, then that buffer also copied on the GPU, then the copy alone, then writes, copy, barrier and
    // fence: which part of an upload slows the calls after it.
    void gapVariants(std::vector<VariantSpec>& vs) const {
        const std::pair<BeforeFrame, const char*> gaps[] = {
            {BeforeFrame::Sleep, "gap=10ms; gl-profile"},
            {BeforeFrame::Spin, "gap=10ms spin; gl-profile"},
            {BeforeFrame::SpinTraffic, "gap=10ms spin + upload traffic; gl-profile"},
            {BeforeFrame::SpinRingWrites, "gap=10ms spin + ring writes; gl-profile"},
            {BeforeFrame::SpinRingWritesCopy, "gap=10ms spin + ring writes + copy; gl-profile"},
            {BeforeFrame::SpinRingCopy, "gap=10ms spin + ring copy; gl-profile"},
            {BeforeFrame::SpinRingWritesCopyFence, "gap=10ms spin + ring writes + copy + fence; gl-profile"},
        };
        for (const auto& [before, note] : gaps) {
            VariantSpec gap = profiled(note);
            gap.beforeFrame = before;
            gap.gapMs = 10;
            vs.push_back(gap);
        }
    }

    // The CPU cost without the GPU's (issue #13): static and dynamic with a camera that sees nothing, so frames are
    // not throttled by a busy GPU; dynamic rows from 64 000 objects also on fewer upload threads (the thread sweep's
    // other end; the automatic count is in the row's upload_threads).
    void idleSweep(std::vector<CaseSpec>& out, std::initializer_list<uint64_t> counts) const {
        for (uint64_t n : counts)
            for (bool dynamic : {false, true}) {
                std::vector<VariantSpec> vs = standard(n);
                if (dynamic && n >= 64000 && wanted("indirect")) {
                    uploadThreadVariants(vs);
                    simulationVariants(vs);
                }
                if (n == 64000 && wanted("indirect")) gapVariants(vs);
                if (wanted("indirect")) {
                    vs.push_back(profiled("gl-profile"));
                    // Nothing visible is where the rungs differ most on the GPU: mdi's commands are still read
                    // (instanceCount 0, 4.5-10.3 ms at 10^6 on the H100), mdic's count draw reads none.
                    if (!dynamic) {
                        VariantSpec mdic = variant("indirect", "path=mdic");
                        mdic.options.path = DrawPath::Mdic;
                        vs.push_back(mdic);
                    }
                }
                for (VariantSpec& v : vs)
                    if (v.skip.empty()) v.note = v.note.empty() ? "camera=idle" : "camera=idle; " + v.note;
                CaseSpec c = synthetic(n, 10, dynamic, vs);
                c.camera = "eye=0,100000,0,target=0,200000,0"; // far above the slab, looking up
                c.kind = CaseKind::IdleCamera;
                out.push_back(c);
            }
    }

    // Vertex fetch (issue #13): the indirect renderer pulling its vertices and objects from storage buffers against
    // fetching them as vertex attributes, same scene and camera; PSNR against direct where it runs (else the first).
    void fetchSweep(std::vector<CaseSpec>& out, std::initializer_list<uint64_t> counts) const {
        if (!wanted("indirect")) return;
        for (uint64_t n : counts) {
            std::vector<VariantSpec> vs;
            if (wanted("direct") && n <= kPerObjectLimit) vs.push_back(variant("direct"));
            for (breach::VertexFetch f : {breach::VertexFetch::Pull, breach::VertexFetch::Attributes}) {
                VariantSpec v = variant("indirect", std::string("fetch=") + breach::vertexFetchName(f));
                v.options.vertexFetch = f;
                vs.push_back(v);
            }
            CaseSpec c = synthetic(n, 10, false, vs);
            c.kind = CaseKind::FetchSweep;
            out.push_back(c);
        }
    }

    // A path-sweep-only scene: direct (reference, where allowed) and the three rungs.
    void pathsOnly(std::vector<CaseSpec>& out, uint64_t objects) const {
        std::vector<VariantSpec> vs;
        if (wanted("direct") && objects <= kPerObjectLimit) vs.push_back(variant("direct"));
        addPaths(vs);
        if (!vs.empty()) out.push_back(synthetic(objects, 10, false, vs));
    }

    void realScene(std::vector<CaseSpec>& out, const std::string& dir, const std::string& rel,
                   const std::string& camera) const {
        std::string path = dir + "/" + rel;
        if (!fileExists(path)) {
            std::fprintf(stderr, "breach-bench: skipping %s (not found)\n", path.c_str());
            return;
        }
        CaseSpec c;
        c.scene = path;
        c.sceneName = rel.substr(rel.find_last_of('/') + 1);
        c.camera = camera;
        for (const std::string& name : allVariants()) {
            if (!wanted(name)) continue;
            if (name != "indirect") {
                c.variants.push_back(variant(name));
                continue;
            }
            // Vertex-format sub-case: image error per vertex layout, each against direct.
            VariantSpec packed = variant("indirect", "vertex=packed");
            packed.options.vertexFormat = VertexFormatChoice::Packed;
            VariantSpec f32 = variant("indirect", "vertex=float32");
            f32.options.vertexFormat = VertexFormatChoice::Float32;
            f32.options.vertexFetch = breach::VertexFetch::Pull;
            VariantSpec attributes = variant("indirect", "vertex=float32 fetch=attributes");
            attributes.options.vertexFetch = breach::VertexFetch::Attributes;
            c.variants.push_back(packed);
            c.variants.push_back(f32);
            c.variants.push_back(attributes);
        }
        if (!c.variants.empty()) out.push_back(c);
    }

    void realScenes(std::vector<CaseSpec>& out, bool quick) const {
        const std::string& a = c_.assimpDir;
        const std::string& s = c_.scenesDir;
        if (quick) {
            realScene(out, a, "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto");
            return;
        }
        realScene(out, a, "BoxTextured-glTF/BoxTextured.gltf", "eye=1.6,1.3,2.2,target=0,0,0");
        realScene(out, a, "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto");
        realScene(out, s, "cesium-milk-truck/CesiumMilkTruck.gltf", "eye=4,2.2,6,target=0,1,0");
        realScene(out, s, "dabrovic-sponza/sponza.gltf", "eye=-12,3,0,target=10,5,0,yfov=60");
        realScene(out, s, "reciprocating-saw/ReciprocatingSaw.gltf", "auto");
        realScene(out, s, "fog-culling/fog_culling.gltf", "eye=-20,12,120,target=20,0,0,yfov=60");
        realScene(out, s, "dungeon/level-dungeon.gltf", "auto");
    }

    // Same direct and indirect case with the GPU timer off and on: the cost of profiling itself.
    void profileOverhead(std::vector<CaseSpec>& out, uint64_t objects) const {
        std::vector<VariantSpec> vs;
        for (const char* name : {"direct", "indirect"}) {
            if (!wanted(name)) continue;
            for (bool on : {false, true}) {
                VariantSpec v = variant(name, on ? "profiling=on" : "profiling=off");
                v.gpuTimer = on;
                vs.push_back(v);
            }
        }
        if (!vs.empty()) out.push_back(synthetic(objects, 10, false, vs));
    }

private:
    const SweepConfig& c_;
};

} // namespace

std::vector<CaseSpec> buildSweep(const SweepConfig& config) {
    Builder b(config);
    std::vector<CaseSpec> out;
    if (config.quick) {
        b.staticAndDynamic(out, 100, 10, false, false);
        b.staticAndDynamic(out, 1000, 10, true, true);
        b.staticAndDynamic(out, 4000, 10, false, false);
        b.staticAndDynamic(out, 4000, 100, false, false);
        // (the path sweep runs at 1000 only: at 10000 objects llvmpipe needs seconds per frame)
        b.realScenes(out, true);
        b.lightSweep(out, 1000, {20});
        b.shadowSweep(out, {1000});
        b.lodSweep(out, {1000});
        b.occlusionScene(out, config.assetsDir, "occlusion-wall.gltf", "gltf");
        b.idleSweep(out, {1000});
        b.fetchSweep(out, {1000});
        if (config.profileOverhead) b.profileOverhead(out, 1000);
        return out;
    }
    // 1. The thesis's object sweep (meshes = 10), with the draw-path sub-sweep at 1000, 10000 and 64000.
    for (uint64_t n : {100u, 1000u, 4000u, 16000u, 64000u}) {
        if (n == 16000) b.pathsOnly(out, 10000);
        b.staticAndDynamic(out, n, 10, n == 1000 || n == 64000);
    }
    // 1b. Forward+: light culling and shading against the light count.
    b.lightSweep(out, 16000, {20, 256, 4096});
    // 1c. Shadow maps: the sun's cascades against the object count.
    b.shadowSweep(out, {1000, 4000, 16000, 64000});
    // 1d. LOD thresholds (issue #12) on the synthetic sweep and two real scenes with dense meshes.
    b.lodSweep(out, {1000, 16000, 64000});
    b.lodScene(out, config.scenesDir, "reciprocating-saw/ReciprocatingSaw.gltf", "auto");
    b.lodScene(out, config.assimpDir, "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto");
    // 1e. Occlusion, with and without LOD: the wall scene, the synthetic sweep up to 10^6 objects, real scenes.
    b.occlusionScene(out, config.assetsDir, "occlusion-wall.gltf", "gltf");
    b.occlusionSweep(out, {16000, 64000, 1000000});
    b.occlusionScene(out, config.assimpDir, "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto");
    b.occlusionScene(out, config.scenesDir, "dabrovic-sponza/sponza.gltf", "eye=-12,3,0,target=10,5,0,yfov=60");
    b.occlusionScene(out, config.scenesDir, "dungeon/level-dungeon.gltf", "auto");
    // 1f. The CPU alone: a camera that sees nothing, static and dynamic, up to 10^6 objects.
    b.idleSweep(out, {1000, 16000, 64000, 250000, 1000000});
    // 1g. Vertex fetch: pulling against attributes.
    b.fetchSweep(out, {1000, 16000, 64000, 250000});
    // 2. Indirect-only extension (what the GPU-driven path is for).
    for (uint64_t n : {250000u, 1000000u}) b.staticAndDynamic(out, n, 10, true);
    // 3. Real scenes, with the vertex-format sub-case.
    b.realScenes(out, false);
    // 4. The thesis's mesh sweep at 32000 objects.
    for (uint32_t m : {10u, 100u, 1000u, 10000u}) b.staticAndDynamic(out, 32000, m, false);
    if (config.profileOverhead) b.profileOverhead(out, 16000);
    return out;
}

} // namespace bench
