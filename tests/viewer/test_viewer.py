#!/usr/bin/env python3
"""CTest viewer.xvfb: breach-viewer as a user runs it, in a real window under Xvfb (started here) with Mesa.
- scripted runs (--screenshot --frames 5 --hide-ui) on three scenes equal breach-headless at the same size and
  camera, under the goldens' per-pixel bound (breach-compare --pixel-bound 2:2 --max-rmse 1.0);
- with the panel on, the window shot differs from the scene shot inside the panel and nowhere else;
- a hostile file opened through the drop path (--drop) leaves the viewer running, says the one-line error, and the
  previous scene stays on screen.
usage: test_viewer.py VIEWER HEADLESS COMPARE SOURCE_DIR OUT_DIR   (exit 77 = skipped: no Xvfb)"""
import glob, os, shutil, struct, subprocess, sys, time, zlib

viewer, headless, compare, source, out = sys.argv[1:6]
SKIP = 77


def read_png(path):
    """RGBA8 or RGB8 PNG -> (width, height, rows of bytes as RGBA)."""
    data = open(path, "rb").read()
    pos, idat = 8, b""
    while pos < len(data):
        n, = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + n]
        pos += 12 + n
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
        elif kind == b"IDAT":
            idat += body
    bpp = {6: 4, 2: 3}[colour]
    raw, stride, rows, prev, i = zlib.decompress(idat), w * bpp, [], bytearray(w * bpp), 0
    for _ in range(h):
        f, line = raw[i], bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b, c = prev[x], (prev[x - bpp] if x >= bpp else 0)
            if f == 1: line[x] = (line[x] + a) & 255
            elif f == 2: line[x] = (line[x] + b) & 255
            elif f == 3: line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(line))
        prev = line
    return w, h, bpp, rows


def start_xvfb():
    xvfb = shutil.which("Xvfb")
    if not xvfb:
        print("viewer.xvfb: skipped: Xvfb is not installed (scripts/setup installs xvfb)")
        sys.exit(SKIP)
    for display in range(91, 120):
        if os.path.exists(f"/tmp/.X11-unix/X{display}") or os.path.exists(f"/tmp/.X{display}-lock"):
            continue
        p = subprocess.Popen([xvfb, f":{display}", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            if os.path.exists(f"/tmp/.X11-unix/X{display}"):
                return p, f":{display}"
            if p.poll() is not None:
                break
            time.sleep(0.05)
        p.kill()
    sys.exit("viewer.xvfb: no Xvfb display could be started")


def run(args, env, timeout=300):
    r = subprocess.run(args, env=env, capture_output=True, text=True, timeout=timeout)
    return r.returncode, r.stdout, r.stderr


failures = []
os.makedirs(out, exist_ok=True)
xvfb, display = start_xvfb()
env = dict(os.environ, DISPLAY=display)
# Mesa's GLX path dlopen()s its DRI driver and dlclose()s it when the display closes, before LeakSanitizer runs: its
# two small allocations (112 bytes) are then reported in an "unknown module" that no suppression can name. Loading
# the driver up front keeps it mapped, so tests/lsan.supp's Mesa-only "leak:swrast_dri.so" applies (ASan wants to
# come first in the library list, hence verify_asan_link_order=0; both are ignored by builds without ASan).
dri = sorted(glob.glob("/usr/lib/*/dri/swrast_dri.so"))
if dri:
    env["LD_PRELOAD"] = dri[0]
    env["ASAN_OPTIONS"] = (env.get("ASAN_OPTIONS", "") + ":verify_asan_link_order=0").lstrip(":")
try:
    assimp = "/usr/share/assimp/models/glTF2/"
    scenes = [("synthetic", "synthetic:objects=300,meshes=6,seed=2", "gltf"),
              ("box", assimp + "BoxTextured-glTF/BoxTextured.gltf", "eye=1.6,1.3,2.2,target=0,0,0"),
              ("engine", assimp + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto")]
    truck = os.path.join(source, "..", "shared", "scenes", "cesium-milk-truck", "CesiumMilkTruck.gltf")
    if os.path.exists(truck):
        scenes[2] = ("truck", truck, "eye=4,2.2,6,target=0,1,0")
    for name, scene, camera in scenes:
        if not scene.startswith("synthetic:") and not os.path.exists(scene):
            print(f"viewer.xvfb: {name}: {scene} is absent, scene skipped")
            continue
        shot, ref = f"{out}/{name}.viewer.png", f"{out}/{name}.headless.png"
        rc, o, e = run([viewer, scene, "--camera", camera, "--size", "320x240", "--screenshot", shot, "--frames", "5",
                        "--hide-ui", "--vsync", "off"], env)
        if rc != 0:
            failures.append(f"{name}: breach-viewer exited {rc}: {e.strip()}")
            continue
        rc, o, e = run([headless, "--scene", scene, "--camera", camera, "--size", "320x240", "--renderer", "indirect",
                        "--frames", "5", "--out", ref, "--quiet"], env)
        if rc != 0:
            failures.append(f"{name}: breach-headless exited {rc}: {e.strip()}")
            continue
        rc, o, e = run([compare, shot, ref, "--pixel-bound", "2:2", "--max-rmse", "1.0", "--diff",
                        f"{out}/{name}.diff.png"], env)
        print(f"viewer.xvfb: {name}: viewer vs headless: {o.strip()}")
        if rc != 0:
            failures.append(f"{name}: the viewer's frame differs from breach-headless: {o.strip()} {e.strip()}")

    # With the panel: the window shot (.ui.png) differs from the scene shot inside the panel, nowhere else.
    shot = f"{out}/panel.png"
    rc, o, e = run([viewer, "synthetic:objects=300,meshes=6,seed=2", "--size", "640x480", "--screenshot", shot,
                    "--frames", "5", "--vsync", "off"], env)
    if rc != 0:
        failures.append(f"panel: breach-viewer exited {rc}: {e.strip()}")
    else:
        w, h, bpp, a = read_png(shot)
        _, _, bpp2, b = read_png(f"{out}/panel.ui.png")
        inside = outside = inside_total = 0
        for y in range(h):
            for x in range(w):
                same = a[y][x * bpp:x * bpp + 3] == b[y][x * bpp2:x * bpp2 + 3]
                if 10 <= x < 380 and 10 <= y < 100:  # the panel's top rows (it opens at 8,8, 380 wide)
                    inside_total += 1
                    inside += not same
                elif x >= 400:  # right of the panel (it may reach the bottom of the window)
                    outside += not same
        print(f"viewer.xvfb: panel: {inside} of {inside_total} pixels differ in the panel's corner, {outside} "
              f"right of it")
        if inside < inside_total // 2:
            failures.append(f"panel: only {inside} of {inside_total} pixels of the panel region differ: no panel drawn?")
        if outside:
            failures.append(f"panel: {outside} pixels outside the panel differ from the scene shot")

    # Freeze culling: cull from the first camera, then look from far behind it. The frozen frustum is drawn (its
    # yellow edges, sRGB (255, 239, 89) for linear (1, 0.85, 0.1)), and only what the first view kept is drawn.
    # The first camera stands in the slab and looks along +x (it keeps a wedge); the second looks down from above.
    scene, cam = "synthetic:objects=2000,meshes=6,seed=2", "eye=0,3,0,target=100,3,0,yfov=40"
    back = "eye=0,250,1,target=0,0,0"
    runs = {}
    for name, extra in (("frozen", ["--freeze"]), ("live", [])):
        shot = f"{out}/freeze-{name}.png"
        rc, o, e = run([viewer, scene, "--camera", cam, "--then-camera", back, "--size", "320x240", "--frames", "4",
                        "--hide-ui", "--vsync", "off", "--screenshot", shot] + extra, env)
        if rc != 0:
            failures.append(f"freeze {name}: exit {rc}: {e.strip()}")
        else:
            runs[name] = read_png(shot)
    if len(runs) == 2:
        def yellow(img):
            w, h, bpp, rows = img
            return sum(1 for y in range(h) for x in range(w)
                       if abs(rows[y][x * bpp] - 255) <= 10 and abs(rows[y][x * bpp + 1] - 239) <= 16
                       and abs(rows[y][x * bpp + 2] - 89) <= 24)
        def background(img):
            w, h, bpp, rows = img
            bg = rows[0][0:3]
            return sum(1 for y in range(h) for x in range(w) if rows[y][x * bpp:x * bpp + 3] == bg)
        yf, yl = yellow(runs["frozen"]), yellow(runs["live"])
        bf, bl = background(runs["frozen"]), background(runs["live"])
        print(f"viewer.xvfb: freeze: frustum-yellow pixels frozen {yf} / live {yl}; background pixels frozen {bf} / "
              f"live {bl}")
        if yf < 100 or yl > yf // 10:
            failures.append(f"freeze: the frozen frustum is not drawn (yellow pixels frozen {yf}, live {yl})")
        if bf <= bl:
            failures.append(f"freeze: the frozen cull should draw fewer objects than culling from the camera "
                            f"(background pixels frozen {bf}, live {bl})")

    # A hostile file through the drop path: the viewer keeps running, says why, and keeps the previous scene.
    hostile = os.path.join(source, "tests", "corpus", "index_past_vertex_count.gltf")
    before, after = f"{out}/drop-before.png", f"{out}/drop-after.png"
    base = [viewer, "synthetic:objects=300,meshes=6,seed=2", "--size", "320x240", "--frames", "5", "--hide-ui",
            "--vsync", "off"]
    rc1, _, e1 = run(base + ["--screenshot", before], env)
    rc2, _, e2 = run(base + ["--screenshot", after, "--drop", hostile], env)
    errors = [l for l in e2.splitlines() if l.startswith("error: ")]
    print(f"viewer.xvfb: drop: exit {rc2}, stderr error lines {errors}")
    if rc1 != 0 or rc2 != 0:
        failures.append(f"drop: exit codes {rc1}, {rc2}: {e2.strip()}")
    elif errors != [f"error: {hostile}: meshes[0].primitives[0].indices: index 7 >= vertex count 3"]:
        failures.append(f"drop: expected one error line naming the file and the object, got {errors}")
    elif read_png(before)[3] != read_png(after)[3]:
        failures.append("drop: the frame changed although the dropped file was refused")
finally:
    xvfb.terminate()
    xvfb.wait(timeout=10)

if failures:
    sys.exit("\n".join(failures))
print("viewer.xvfb: all checks passed")
