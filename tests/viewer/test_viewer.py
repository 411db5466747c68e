#!/usr/bin/env python3
"""CTest viewer.xvfb: breach-viewer as a user runs it, in a real window under Xvfb (started here) with Mesa.
- scripted runs (--screenshot --frames 5 --hide-ui) on six scenes (two with shadow maps, one with --cull occlusion) equal breach-headless at
  the same size and camera (and shadow-box conditioned to a .breach package, opened by the viewer, equals the
  glTF in breach-headless bit for bit), bit for bit (breach-compare --pixel-bound 0:0: measured 0 differing pixels on
  each of the six, and on 2CylinderEngine, the third where the truck is absent; Release build, llvmpipe);
- with the panel on, the window shot differs from the scene shot inside the panel and nowhere else;
- a hostile file opened through the drop path (--drop) leaves the viewer running, says the one-line error, and the
  previous scene stays on screen;
- the log says whether GL debug output is on and why (the build's default, --gl-debug on|off), each log line is on
  stderr as "breach-viewer: <line>" and --quiet stops that; a GL error exits 3 with --gl-debug on, 0 with off;
- early close of --screenshot --frames N (run with Popen, stderr read on a thread): the window closed (WM_DELETE_WINDOW
  through libX11) after its first frame exits 0 with the screenshot of the last shown frame, equal to a scripted
  run's, and its window shot with the panel;
- shader hot reload (BREACH_GLSL_DIR on a copy of glsl/): a fragment shader that does not compile is reported in the
  log while the viewer runs on with the previous renderer (SIGINT then exits 0 and the screenshot equals a scripted
  run's); a fixed one forcing magenta is reloaded and the screenshot after SIGTERM (exit 0) is magenta.
usage: test_viewer.py VIEWER HEADLESS COMPARE SOURCE_DIR OUT_DIR   (exit 77 = skipped: no Xvfb)"""
import ctypes, ctypes.util, glob, os, queue, shutil, signal, struct, subprocess, sys, threading, time, zlib

viewer, headless, compare, source, out, condition = sys.argv[1:7]
SKIP = 77


def shared_scene(relative):
    """A file of the shared scenes (../shared/scenes, or BREACH_SCENES_DIR: scripts/test's lone pass), present or
    not; the "[shared-scene]" line is how that pass finds the tests that read them (tests/common/shared_scenes.h)."""
    print(f"[shared-scene] {relative}", flush=True)
    root = os.environ.get("BREACH_SCENES_DIR") or os.path.join(source, "..", "shared", "scenes")
    return os.path.join(root, relative)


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


def close_window(display, title):
    """What a window manager's close button does: a WM_DELETE_WINDOW message to the top-level window named title
    (through libX11 with ctypes; Xvfb has no window manager). False if libX11 or the window is not found."""
    name = ctypes.util.find_library("X11")
    if not name:
        return False
    x = ctypes.CDLL(name)
    x.XOpenDisplay.restype = ctypes.c_void_p
    x.XOpenDisplay.argtypes = [ctypes.c_char_p]
    x.XDefaultRootWindow.restype = ctypes.c_ulong
    x.XDefaultRootWindow.argtypes = [ctypes.c_void_p]
    x.XInternAtom.restype = ctypes.c_ulong
    x.XInternAtom.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int]
    x.XQueryTree.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.POINTER(ctypes.c_ulong),
                             ctypes.POINTER(ctypes.c_ulong), ctypes.POINTER(ctypes.POINTER(ctypes.c_ulong)),
                             ctypes.POINTER(ctypes.c_uint)]
    x.XFetchName.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.POINTER(ctypes.c_char_p)]
    x.XFree.argtypes = [ctypes.c_void_p]
    x.XSendEvent.argtypes = [ctypes.c_void_p, ctypes.c_ulong, ctypes.c_int, ctypes.c_long, ctypes.c_void_p]
    x.XFlush.argtypes = [ctypes.c_void_p]
    x.XCloseDisplay.argtypes = [ctypes.c_void_p]

    class ClientMessage(ctypes.Structure):  # XClientMessageEvent, padded to the size of an XEvent
        _fields_ = [("type", ctypes.c_int), ("serial", ctypes.c_ulong), ("send_event", ctypes.c_int),
                    ("display", ctypes.c_void_p), ("window", ctypes.c_ulong), ("message_type", ctypes.c_ulong),
                    ("format", ctypes.c_int), ("l", ctypes.c_long * 5), ("pad", ctypes.c_long * 12)]

    dpy = x.XOpenDisplay(display.encode())
    if not dpy:
        return False
    try:
        root, parent, children, n = ctypes.c_ulong(), ctypes.c_ulong(), ctypes.POINTER(ctypes.c_ulong)(), ctypes.c_uint()
        if not x.XQueryTree(dpy, x.XDefaultRootWindow(dpy), ctypes.byref(root), ctypes.byref(parent),
                            ctypes.byref(children), ctypes.byref(n)):
            return False
        windows = [children[i] for i in range(n.value)]
        if children:
            x.XFree(children)
        for w in windows:
            wname = ctypes.c_char_p()
            found = x.XFetchName(dpy, w, ctypes.byref(wname)) and wname.value == title.encode()
            if wname:
                x.XFree(wname)
            if found:
                ev = ClientMessage(type=33, window=w, format=32,  # 33: ClientMessage
                                   message_type=x.XInternAtom(dpy, b"WM_PROTOCOLS", 0))
                ev.l[0] = x.XInternAtom(dpy, b"WM_DELETE_WINDOW", 0)
                x.XSendEvent(dpy, w, 0, 0, ctypes.byref(ev))
                x.XFlush(dpy)
                return True
        return False
    finally:
        x.XCloseDisplay(dpy)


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
    lights = os.path.join(source, "assets", "lights")
    scenes = [("synthetic", "synthetic:objects=300,meshes=6,seed=2", "gltf", []),
              ("box", assimp + "BoxTextured-glTF/BoxTextured.gltf", "eye=1.6,1.3,2.2,target=0,0,0", []),
              ("engine", assimp + "2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "auto", []),
              # Shadow maps (a sun and a spot) and, where the shared scenes are, Sponza with its 20 lights and
              # 28 shadow views: the viewer draws them as breach-headless does.
              ("shadow-box", os.path.join(source, "assets", "scenes", "shadow-box.gltf"), "gltf",
               ["--lights", os.path.join(lights, "shadow-box.json")]),
              ("sponza-20-lights", shared_scene("dabrovic-sponza/sponza.gltf"),
               "eye=-12,3,0,target=10,5,0,yfov=60", ["--lights", os.path.join(lights, "dabrovic-sponza.json")]),
              # Occlusion culling (the panel's "culling" switch, --cull here): the wall hides the field behind it.
              ("occlusion-wall", os.path.join(source, "assets", "scenes", "occlusion-wall.gltf"), "gltf",
               ["--cull", "occlusion"])]
    truck = shared_scene("cesium-milk-truck/CesiumMilkTruck.gltf")
    if os.path.exists(truck):
        scenes[2] = ("truck", truck, "eye=4,2.2,6,target=0,1,0", [])
    # A .breach package (docs/package.md) opens like the glTF it was conditioned from: the viewer's frame of the
    # package must equal breach-headless's frame of the glTF.
    package = f"{out}/shadow-box.breach"
    rc, o, e = run([condition, os.path.join(source, "assets", "scenes", "shadow-box.gltf"), "--lights",
                    os.path.join(lights, "shadow-box.json"), "-o", package], env)
    if rc != 0:
        failures.append(f"breach-condition exited {rc}: {e.strip()}")
    for name, scene, camera, extra in scenes:
        if not scene.startswith("synthetic:") and not os.path.exists(scene):
            print(f"viewer.xvfb: {name}: {scene} is absent, scene skipped")
            continue
        shot, ref = f"{out}/{name}.viewer.png", f"{out}/{name}.headless.png"
        rc, o, e = run([viewer, scene, "--camera", camera, "--size", "320x240", "--screenshot", shot, "--frames", "5",
                        "--hide-ui", "--vsync", "off"] + extra, env)
        if rc != 0:
            failures.append(f"{name}: breach-viewer exited {rc}: {e.strip()}")
            continue
        rc, o, e = run([headless, "--scene", scene, "--camera", camera, "--size", "320x240", "--renderer", "indirect",
                        "--frames", "5", "--out", ref, "--quiet"] + extra, env)
        if rc != 0:
            failures.append(f"{name}: breach-headless exited {rc}: {e.strip()}")
            continue
        # Bit for bit: the same renderer, shaders and pool on the same Mesa; a window's default framebuffer against
        # an offscreen target changes nothing the frame's pixels depend on.
        rc, o, e = run([compare, shot, ref, "--pixel-bound", "0:0", "--diff",
                        f"{out}/{name}.diff.png"], env)
        print(f"viewer.xvfb: {name}: viewer vs headless: {o.strip()}")
        if rc != 0:
            failures.append(f"{name}: the viewer's frame differs from breach-headless: {o.strip()} {e.strip()}")

    if os.path.exists(package):
        shot = f"{out}/shadow-box-package.viewer.png"
        rc, o, e = run([viewer, package, "--camera", "gltf", "--size", "320x240", "--screenshot", shot, "--frames", "5",
                        "--hide-ui", "--vsync", "off"], env)
        if rc != 0:
            failures.append(f"package: breach-viewer exited {rc}: {e.strip()}")
        else:
            rc, o, e = run([compare, shot, f"{out}/shadow-box.headless.png", "--pixel-bound", "0:0"], env)
            print(f"viewer.xvfb: shadow-box.breach in the viewer vs the glTF in breach-headless: {o.strip()}")
            if rc != 0:
                failures.append(f"package: the viewer's frame of the package differs from the glTF's: {o.strip()}")
    # With the panel: the window shot (.ui.png) differs from the scene shot inside the panel, nowhere else.
    shot = f"{out}/panel.png"
    rc, o, e = run([viewer, "synthetic:objects=300,meshes=6,seed=2", "--size", "640x480", "--screenshot", shot,
                    "--frames", "5", "--vsync", "off"], env)
    debug_lines = [l for l in e.splitlines() if l.startswith("breach-viewer: GL debug output: ")]
    print(f"viewer.xvfb: panel: {debug_lines}")
    if debug_lines not in (["breach-viewer: GL debug output: on (debug build)"],
                           ["breach-viewer: GL debug output: on (sanitizer build)"],
                           ["breach-viewer: GL debug output: off (release build; --gl-debug on turns it on)"]):
        failures.append(f"panel: expected one line saying the build's GL debug default, got {debug_lines}")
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
    rc1, _, e1 = run(base + ["--screenshot", before, "--quiet"], env)
    rc2, _, e2 = run(base + ["--screenshot", after, "--drop", hostile], env)
    errors = [l for l in e2.splitlines() if l.startswith("error: ")]
    print(f"viewer.xvfb: drop: exit {rc2}, stderr error lines {errors}")
    if any(l.startswith("breach-viewer: ") for l in e1.splitlines()):
        failures.append(f"--quiet: log lines on stderr: {e1.strip()}")
    if f"breach-viewer: error: {hostile}: meshes[0].primitives[0].indices: index 7 >= vertex count 3" not in e2:
        failures.append(f"drop: the error is not in the log's lines on stderr: {e2.strip()}")
    if rc1 != 0 or rc2 != 0:
        failures.append(f"drop: exit codes {rc1}, {rc2}: {e2.strip()}")
    elif errors != [f"error: {hostile}: meshes[0].primitives[0].indices: index 7 >= vertex count 3"]:
        failures.append(f"drop: expected one error line naming the file and the object, got {errors}")
    elif read_png(before)[3] != read_png(after)[3]:
        failures.append("drop: the frame changed although the dropped file was refused")
    # Shader hot reload, on a copy of glsl/ (BREACH_GLSL_DIR; the viewer looks at the files' mtimes every 0.5 s).
    # The default renderer is indirect, so indirect.frag is the shader edited.
    scene = "synthetic:objects=2000,meshes=6,seed=2"
    small = ["--size", "160x120", "--hide-ui", "--vsync", "off"]
    baseline = f"{out}/reload-baseline.png"
    rc, o, e = run([viewer, scene] + small + ["--frames", "2", "--screenshot", baseline, "--gl-debug", "off"], env)
    if rc != 0:
        failures.append(f"reload baseline: exit {rc}: {e.strip()}")
    if "breach-viewer: GL debug output: off (--gl-debug off)" not in e.splitlines():
        failures.append(f"--gl-debug off: not said in the log: {e.strip()}")

    def magenta(img):
        w, h, bpp, rows = img
        return sum(1 for y in range(h) for x in range(w)
                   if rows[y][x * bpp] >= 253 and rows[y][x * bpp + 1] <= 2 and rows[y][x * bpp + 2] >= 253)

    class Viewer:
        """breach-viewer run with Popen, its stderr read on a thread into a queue."""
        def __init__(self, args, env):
            self.p = subprocess.Popen(args, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            self.lines, self.q = [], queue.Queue()
            threading.Thread(target=self._read, daemon=True).start()

        def _read(self):
            for line in self.p.stderr:
                self.q.put(line.rstrip("\n"))
            self.q.put(None)

        def wait_for(self, text, timeout):
            """The first new line starting with text, or None after timeout seconds or at the end of stderr."""
            end = time.monotonic() + timeout
            while True:
                try:
                    line = self.q.get(timeout=max(0.0, end - time.monotonic()))
                except queue.Empty:
                    return None
                if line is None:
                    self.q.put(None)
                    return None
                self.lines.append(line)
                if line.startswith(text):
                    return line

        def stop(self, how, timeout=60):
            """SIGINT, SIGTERM or "close" (the window's close button), then the exit code (None if it did not exit
            in time: killed)."""
            if how == "close":
                if not close_window(display, "breach"):
                    return "no window to close"
            else:
                self.p.send_signal(how)
            try:
                rc = self.p.wait(timeout=timeout)
            except subprocess.TimeoutExpired:
                self.p.kill()
                self.p.wait()
                rc = None
            self.wait_for("\0", 10)  # the rest of stderr
            return rc

        def kill(self):
            if self.p.poll() is None:
                self.p.kill()
                self.p.wait()

    glsl = f"{out}/reload-glsl"
    frag = f"{glsl}/indirect.frag"
    original = open(os.path.join(source, "glsl", "indirect.frag")).read()

    def write_shader(text):
        # Written beside the copy and renamed into it (the viewer never reads half a file), with an mtime 2 s after
        # the one before, so the change shows whatever the file system's mtime resolution.
        before = os.stat(frag).st_mtime_ns
        tmp = f"{out}/reload-indirect.frag.tmp"
        open(tmp, "w").write(text)
        os.replace(tmp, frag)
        os.utime(frag, ns=(before + 2_000_000_000, before + 2_000_000_000))

    broken = original + "\nthis is not GLSL\n"
    end = original.rstrip().rfind("}")
    forced = original[:end] + "    o_color = vec4(1.0, 0.0, 1.0, 1.0); // hot reload test: magenta\n" + original[end:]
    reload_env = dict(env, BREACH_GLSL_DIR=glsl)

    def reload_steps(name, v, how):
        """One run's steps up to its exit; what went wrong, or None."""
        if not v.wait_for("breach-viewer: first frame shown", 120):
            return "no first frame"
        if "breach-viewer: GL debug output: on (--gl-debug on)" not in v.lines:
            return "--gl-debug on: not said in the log"
        if name != "closed":
            t = time.monotonic()
            write_shader(broken)
            err = v.wait_for("breach-viewer: error: indirect (the previous renderer stays): indirect.frag: compile", 60)
            print(f"viewer.xvfb: reload {name}: compile error in the log after {time.monotonic() - t:.1f} s: {err}")
            if not err:
                return "no compile error in the log"
            if v.p.poll() is not None:
                return f"the viewer exited ({v.p.returncode}) after the compile error"
        if name == "kept":
            time.sleep(2.0)  # frames drawn by the previous renderer after the failed reload (counted below)
        if name == "magenta":
            t = time.monotonic()
            write_shader(forced)
            ok = v.wait_for("breach-viewer: shaders reloaded", 60)
            print(f"viewer.xvfb: reload {name}: reloaded after {time.monotonic() - t:.1f} s: {ok}")
            if not ok:
                return "no reload line"
        rc = v.stop(how)
        if rc is None or isinstance(rc, str):
            return f"did not exit after {how}: {rc or 'killed'}"
        return None

    # A GL error at draw time (two active samplers of different types on one unit: GL_INVALID_OPERATION on the
    # draw): exit code 3 with GL debug output on; with --gl-debug off nothing sees it (exit 0).
    shutil.rmtree(glsl, ignore_errors=True)
    shutil.copytree(os.path.join(source, "glsl"), glsl)
    main_at = original.index("void main()")
    mixed = (original[:main_at] + "layout(binding = 15) uniform sampler2D u_testA;\n"
             "layout(binding = 15) uniform sampler3D u_testB;\n" + original[main_at:end] +
             "    if (texture(u_testA, vec2(0.5)).r + texture(u_testB, vec3(0.5)).r > 100.0) o_color = vec4(0.0);\n" +
             original[end:])
    write_shader(mixed)
    codes = {}
    for mode in ("on", "off"):
        rc, o, e = run([viewer, scene] + small + ["--frames", "2", "--screenshot", f"{out}/gl-error-{mode}.png",
                                                  "--gl-debug", mode], reload_env)
        codes[mode] = (rc, [l for l in e.splitlines() if l.startswith("error: GL: ")][-1:])
    print(f"viewer.xvfb: a GL error: exit code and last error line with --gl-debug on {codes['on']}, off {codes['off']}")
    if codes["on"][0] != 3 or codes["off"][0] != 0:
        failures.append(f"GL error: expected exit codes 3 (--gl-debug on) and 0 (off), got {codes}")

    results = {}
    # "closed": the window closed after its first frame (the shaders unchanged); "kept": a shader that does not
    # compile, then SIGINT; "magenta": then the forced one, then SIGTERM.
    for name, how in (("closed", "close"), ("kept", signal.SIGINT), ("magenta", signal.SIGTERM)):
        shutil.rmtree(glsl, ignore_errors=True)
        shutil.copytree(os.path.join(source, "glsl"), glsl)
        shot = f"{out}/reload-{name}.png"
        if os.path.exists(shot):
            os.remove(shot)
        # The closed run shows the panel: its window shot (.ui.png) is drawn again from the last frame's panel.
        shown_args = small if name != "closed" else [a for a in small if a != "--hide-ui"]
        v = Viewer([viewer, scene] + shown_args + ["--frames", "1000000", "--screenshot", shot, "--gl-debug", "on"],
                   reload_env)
        try:
            problem = reload_steps(name, v, how)
        finally:
            v.kill()
        if problem:
            failures.append(f"reload {name}: {problem}: {v.lines}")
            continue
        closing = [l for l in v.lines if l.startswith("breach-viewer: closed after ")]
        reloads = [int(l.split()[-1]) for l in v.lines if l.startswith("breach-viewer: shaders changed under ")]
        shown = int(closing[0].split()[3]) if closing else 0
        rc = v.p.returncode
        print(f"viewer.xvfb: reload {name}: exit {rc} after {how if how == 'close' else how.name}; shader reloads "
              f"at frames {reloads}, {shown} frames shown")
        if rc != 0:
            failures.append(f"reload {name}: exit {rc} (expected 0): {v.lines}")
        elif not closing or not os.path.exists(shot):
            failures.append(f"reload {name}: no screenshot from the last shown frame: {v.lines}")
        else:
            results[name] = read_png(shot)
        if name == "closed" and name in results:
            w, h, bpp, a = results[name]
            _, _, bpp2, b = read_png(shot[:-4] + ".ui.png")
            differ = sum(1 for y in range(10, 60) for x in range(10, 150)
                         if a[y][x * bpp:x * bpp + 3] != b[y][x * bpp2:x * bpp2 + 3])
            print(f"viewer.xvfb: reload closed: {differ} of {50 * 140} pixels of the panel's corner differ in .ui.png")
            if differ < 50 * 140 // 2:
                failures.append(f"reload closed: the window shot has no panel ({differ} pixels differ)")
        if name == "kept" and (not reloads or shown < reloads[0] + 2):
            failures.append(f"reload kept: no frames shown after the failed reload ({reloads}, {shown} shown)")

    if os.path.exists(baseline) and results:
        base_img = read_png(baseline)
        w, h = base_img[0], base_img[1]
        print(f"viewer.xvfb: reload: magenta pixels of {w * h}: scripted run {magenta(base_img)}, " +
              ", ".join(f"{k} {magenta(img)}" for k, img in results.items()))
        # Measured: 0 magenta pixels in the normal frame, 8629 of 19200 (45%) with the forced shader.
        if magenta(base_img) > w * h // 100:
            failures.append(f"reload: the normal frame has {magenta(base_img)} magenta pixels (expected ~0)")
        for k in ("closed", "kept"):  # the last shown frame equals the scripted run's frame (the shaders unchanged)
            if k in results and results[k][3] != base_img[3]:
                failures.append(f"reload {k}: the screenshot differs from the scripted run's frame")
        if "magenta" in results and magenta(results["magenta"]) < w * h * 30 // 100:
            failures.append(f"reload magenta: only {magenta(results['magenta'])} of {w * h} pixels are magenta")
finally:
    xvfb.terminate()
    xvfb.wait(timeout=10)

if failures:
    sys.exit("\n".join(failures))
print("viewer.xvfb: all checks passed")
