#!/usr/bin/env python3
"""CTest bench.quick: runs breach-bench --quick at a tiny size and checks what the README and bench/RESULTS.md
claim of every run, on its rows: the CSV carries exactly the documented columns; no row has an error; every
variant of the build measured a synthetic row; the GPU-driven renderer's GL calls per frame are the same at every
object count of the sweep (static synthetic scenes, default rung); and its frame is within the stated image error
of the direct renderer's on every row (PSNR, packed vertices: MIN_PSNR_PACKED; float32: MIN_PSNR_FLOAT32), and the LOD
sweep's 1 px row within MIN_PSNR_LOD_1PX of its 0 px row; the occlusion sweep's (cull-sweep) occlusion rows without LOD
within MIN_PSNR_OCCLUSION of frustum culling's frame, visible + occluded equal to the frustum row's visible, and
objects found hidden on the wall scene.
usage: check_quick.py BENCH OUTDIR"""
import csv, json, os, shutil, subprocess, sys

# The stated bounds (README, "Benchmark"): measured at 160x90 on llvmpipe and at 320x180 / 1920x1080 elsewhere
# (bench/RESULTS.md); the lowest packed row is the 100-mesh case.
MIN_PSNR_PACKED = 50.0
MIN_PSNR_FLOAT32 = 70.0
# The LOD sweep at 1 px against 0 px (LOD off): measured 32.4 dB at 160x90 on llvmpipe (a flipped silhouette pixel
# weighs 9x what it does in tests/gl/test_lod.cpp's 480x270 frames, whose bound is 35 dB).
MIN_PSNR_LOD_1PX = 30.0
# Occlusion culling changes no pixel but depth ties (tests/gl/test_occlusion.cpp: within the goldens' 2:2 bound on
# every golden scene; measured 0 pixels differ): 60 dB leaves room for a tie, never for a missing object.
MIN_PSNR_OCCLUSION = 60.0

COLUMNS = ("machine,date,commit,gl_vendor,gl_renderer,gl_version,backend,variant,path,vertex_fetch,scene,objects,meshes,lights,dynamic,"
           "cull,lod_px,width,height,frames,package_ms_median,package_ms_p95,upload_ms_median,upload_ms_p95,upload_threads,pool_lingers,pool_parts_spinning,pool_wakes_ahead,"
           "upload_limit_ms,cull_ms_median,"
           "cull_ms_p95,submit_ms_median,submit_ms_p95,cpu_shadows_ms_median,cpu_total_ms_median,cpu_total_ms_p95,"
           "cpu_total_ms_p99,frame_ms_median,simulation_ms_median,process_cpu_ms_per_frame,gpu_upload_ms_median,gpu_cull_ms_median,gpu_hiz_ms_median,gpu_depth_ms_median,"
           "gpu_lights_ms_median,gpu_shadows_ms_median,gpu_draw_ms_median,gpu_frame_ms_median,"
           "gpu_frame_ms_p95,gl_calls,draw_calls,visible,triangles,expand_index_bytes,occluded,shadow_views,shadow_casters,psnr,max_diff,note,"
           "error").split(",")

def main():
    bench, out = sys.argv[1], sys.argv[2]
    shutil.rmtree(out, ignore_errors=True)
    r = subprocess.run([bench, "--quick", "--frames", "2", "--warmup", "1", "--size", "160x90", "--out", out],
                       capture_output=True, text=True)
    failures = []
    if r.returncode != 0:
        sys.exit(f"breach-bench exited {r.returncode}\n{r.stdout}\n{r.stderr}")
    with open(os.path.join(out, "bench.csv"), newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = [dict(zip(header, line)) for line in reader]
    json.load(open(os.path.join(out, "bench.json")))  # must parse
    if header != COLUMNS:
        failures.append(f"bench.csv columns differ:\n  got      {header}\n  expected {COLUMNS}")
    for row in rows:
        if row["error"]:
            failures.append(f"error row: {row['variant']} {row['scene']} {row['objects']}: {row['error']}")
    for v in ("direct", "indirect", "mdi-cpu", "instanced", "expand"):
        if not any(row["variant"] == v and row["scene"] == "synthetic" and not row["error"] for row in rows):
            failures.append(f"no measured synthetic row for variant {v}")
    # The GPU-idle rows see nothing; every fully dynamic row of a renderer with GPU object records says how many
    # threads wrote them and what memcpy of the same bytes takes (the limit).
    idle = [row for row in rows if "camera=idle" in row["note"] and not row["error"]]
    if len(idle) < 4:
        failures.append(f"only {len(idle)} camera=idle rows")
    # The gl-profile rows: every GL call of a measured frame is in glcalls.csv (the frame's own calls, which gl_calls
    # counts, and the loop's late readbacks between frames), each with a time.
    with open(os.path.join(out, "glcalls.csv"), newline="") as f:
        calls_rows = list(csv.DictReader(f))
    for i, row in enumerate(rows, start=1):
        if "gl-profile" not in row["note"] or row["error"]:
            continue
        mine = [c for c in calls_rows if int(c["row"]) == i]
        total = sum(float(c["calls_per_frame"]) for c in mine)
        if not mine or total < float(row["gl_calls"]) or any(float(c["us_per_frame"]) <= 0 for c in mine):
            failures.append(f"gl-profile row {i} ({row['objects']} objects): {len(mine)} entry points, {total} calls "
                            f"per frame against gl_calls {row['gl_calls']}")
    for row in idle:
        if row["visible"] != "0":
            failures.append(f"camera=idle row sees {row['visible']} objects: {row['variant']} {row['objects']}")
    for row in rows:
        if row["dynamic"] == "1" and row["variant"] != "direct" and not row["error"] and row["upload_ms_median"]:
            if not (int(row["upload_threads"] or 0) >= 1 and float(row["upload_limit_ms"] or 0) > 0):
                failures.append(f"dynamic row without upload threads or limit: {row['variant']} {row['objects']}")
        if row["variant"] == "indirect" and not row["error"]:
            lingers, spinning = row["pool_lingers"], row["pool_parts_spinning"]
            # Each linger takes at most one part; one begun in the warm-up may take a part of a measured frame.
            workers = int(row["upload_threads"] or 1) - 1 if row["dynamic"] == "1" else 256
            if lingers == "" or spinning == "" or int(spinning) > int(lingers) + workers:
                failures.append(f"indirect row without its pool's counters, or more parts taken spinning than "
                                f"lingers: {row['objects']} {row['note']} ({spinning} / {lingers})")
    # GL calls flat in the object count: static synthetic scenes, one mesh count, the default rung.
    calls = {}
    for row in rows:
        if (row["variant"] == "indirect" and row["scene"] == "synthetic" and row["dynamic"] == "0"
                and row["note"] == "" and not row["error"]):
            calls.setdefault(row["meshes"], {})[int(row["objects"])] = row["gl_calls"]
    objects_seen = {n for by_objects in calls.values() for n in by_objects}
    values = {v for by_objects in calls.values() for v in by_objects.values()}
    if len(objects_seen) < 2:
        failures.append(f"fewer than two object counts to compare: {calls}")
    if len(values) != 1:
        failures.append(f"indirect GL calls per frame change with the object or mesh count: {calls}")
    # Image error against the direct renderer on every row that has one.
    checked = 0
    for row in rows:
        if row["variant"] == "direct" or row["error"] or row["psnr"] == "":
            continue
        psnr = float("inf") if row["psnr"] == "inf" else float(row["psnr"])
        if row["cull"] == "occlusion" and row["lod_px"] == "0":  # the occlusion sweep: against frustum culling
            bound = MIN_PSNR_OCCLUSION
        elif row["lod_px"] != "":  # the LOD sweep: against 0 px, bounded at 1 px (tests/gl/test_lod.cpp's bound)
            if row["lod_px"] != "1":
                continue
            bound = MIN_PSNR_LOD_1PX
        else:
            bound = MIN_PSNR_FLOAT32 if "float32" in row["note"] else MIN_PSNR_PACKED
        checked += 1
        if psnr < bound:
            failures.append(f"{row['variant']} {row['path']} {row['scene']} objects={row['objects']} "
                            f"meshes={row['meshes']} {row['note']}: PSNR {psnr} dB < {bound} dB")
    # The occlusion sweep: the two phases partition what the frustum keeps; the wall hides its field.
    occlusion_rows = 0
    for row in rows:
        if row["cull"] != "occlusion" or row["error"] or row["visible"] == "":
            continue
        frustum = [r for r in rows if r["scene"] == row["scene"] and r["objects"] == row["objects"]
                   and r["cull"] == "frustum" and r["lod_px"] == row["lod_px"] and "cull=" in r["note"]]
        occlusion_rows += 1
        if not frustum or int(row["visible"]) + int(row["occluded"]) != int(frustum[0]["visible"]):
            failures.append(f"occlusion {row['scene']} lod={row['lod_px']}: visible {row['visible']} + occluded "
                            f"{row['occluded']} is not the frustum row's visible {frustum[0]['visible'] if frustum else '?'}")
        if row["scene"] == "occlusion-wall.gltf" and not int(row["occluded"]) > 0:
            failures.append(f"occlusion on the wall scene found nothing hidden: {row}")
    if occlusion_rows < 2:
        failures.append(f"only {occlusion_rows} occlusion rows measured (the wall scene, LOD off and on)")
    print(f"bench.quick: {len(rows)} rows; indirect GL calls per frame {calls}; {checked} rows within the PSNR "
          f"bounds (packed >= {MIN_PSNR_PACKED} dB, float32 >= {MIN_PSNR_FLOAT32} dB, LOD at 1 px >= {MIN_PSNR_LOD_1PX} dB, occlusion >= {MIN_PSNR_OCCLUSION} dB); {occlusion_rows} occlusion rows")
    if failures:
        sys.exit("\n".join(failures) + f"\n--- stdout\n{r.stdout}")

main()
