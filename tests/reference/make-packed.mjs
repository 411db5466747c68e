// What gltfpack's outputs cost and how they draw: each shared scene (../shared/scenes/*/, BREACH_SCENES_DIR in its
// place) and assimp's BoxTextured and 2CylinderEngine, packed by gltfpack in four ways (default: KHR_mesh_quantization;
// -c and -cc: EXT_meshopt_compression too; -noq: no quantization), into out/packed/ (git-ignored). For each file:
// its size, breach-headless's load time (the report's startup.open_ms, import and decode in process, and the whole
// process), and the image error against the original through one camera (the original's --camera auto framing,
// written out), both renderers: the normals view against the per-pixel bound tests/gl/test_gltfpack.cpp derives
// (0.015 linear through the sRGB curve, an edge within the 3x3 neighbourhood, 2 d E + 1 unexplained pixels allowed
// where d is how far a vertex may move in pixels and E the edge pixels), and the lit frame's largest difference.
// usage: node tests/reference/make-packed.mjs [--size WxH] [--runs N] [--only NAME,...] [--table FILE.md]
// Needs breach-headless (lib/breach.mjs: build/asan unless BREACH_HEADLESS names another) and ./install's packages.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';
import { checkHeadless, headlessPath, repoRoot, runHeadless } from './lib/breach.mjs';

const here = path.dirname(new URL(import.meta.url).pathname);
const gltfpack = path.join(here, 'node_modules/gltfpack/cli.js');
const variants = [['default', []], ['c', ['-c']], ['cc', ['-cc']], ['noq', ['-noq']]];

function options(argv) {
  const o = { size: [320, 240], runs: 3, only: null, table: null };
  for (let i = 0; i < argv.length; i += 2) {
    const [k, v] = [argv[i], argv[i + 1]];
    if (k === '--size') o.size = v.split('x').map(Number);
    else if (k === '--runs') o.runs = Number(v);
    else if (k === '--only') o.only = v.split(',');
    else if (k === '--table') o.table = v;
    else throw new Error(`make-packed: unknown option ${k}`);
  }
  return o;
}

// The scenes: every glTF of the shared folders, and the two assimp models, when present.
function sources() {
  const shared = process.env.BREACH_SCENES_DIR || path.join(repoRoot, '../shared/scenes');
  const list = [];
  if (fs.existsSync(shared)) {
    for (const dir of fs.readdirSync(shared).sort()) {
      const folder = path.join(shared, dir);
      if (!fs.statSync(folder).isDirectory()) continue;
      const file = fs.readdirSync(folder).find((f) => /\.(gltf|glb)$/.test(f));
      if (file) list.push({ name: dir, file: path.join(folder, file) });
    }
  }
  const assimp = '/usr/share/assimp/models/glTF2';
  for (const [name, rel] of [['BoxTextured', 'BoxTextured-glTF/BoxTextured.gltf'],
                             ['2CylinderEngine', '2CylinderEngine-glTF-Binary/2CylinderEngine.glb']])
    if (fs.existsSync(path.join(assimp, rel))) list.push({ name, file: path.join(assimp, rel) });
  return list;
}

// The JSON of a .gltf or .glb (its first chunk).
function readJson(file) {
  const bytes = fs.readFileSync(file);
  if (bytes.toString('latin1', 0, 4) !== 'glTF') return JSON.parse(bytes.toString('utf8'));
  return JSON.parse(bytes.toString('utf8', 20, 20 + bytes.readUInt32LE(12)));
}

// Bytes of the file and every external buffer and image it names (what a user ships).
function shippedBytes(file) {
  let total = fs.statSync(file).size;
  const doc = readJson(file);
  for (const o of [...(doc.buffers || []), ...(doc.images || [])])
    if (o.uri && !o.uri.startsWith('data:')) total += fs.statSync(path.join(path.dirname(file), decodeURIComponent(o.uri))).size;
  return total;
}

const multiply = (a, b) => {
  const r = new Array(16).fill(0);
  for (let c = 0; c < 4; ++c) for (let k = 0; k < 4; ++k) for (let i = 0; i < 4; ++i) r[c * 4 + i] += a[k * 4 + i] * b[c * 4 + k];
  return r;
};

function localMatrix(n) {
  if (n.matrix) return n.matrix;
  const [x, y, z, w] = n.rotation || [0, 0, 0, 1];
  const [sx, sy, sz] = n.scale || [1, 1, 1];
  const t = n.translation || [0, 0, 0];
  return [(1 - 2 * (y * y + z * z)) * sx, 2 * (x * y + z * w) * sx, 2 * (x * z - y * w) * sx, 0,
          2 * (x * y - z * w) * sy, (1 - 2 * (x * x + z * z)) * sy, 2 * (y * z + x * w) * sy, 0,
          2 * (x * z + y * w) * sz, 2 * (y * z - x * w) * sz, (1 - 2 * (x * x + y * y)) * sz, 0, t[0], t[1], t[2], 1];
}

// Calls meshNode(node, world) for every node of the default scene (every root without scenes).
function walk(doc, meshNode) {
  const visit = (index, parent) => {
    const node = doc.nodes[index];
    const world = multiply(parent, localMatrix(node));
    meshNode(node, world);
    for (const child of node.children || []) visit(child, world);
  };
  const roots = doc.scenes ? doc.scenes[doc.scene || 0].nodes : doc.nodes.map((_, i) => i);
  for (const r of roots) visit(r, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
}

// gltfpack's position grid step in world units (integer positions scaled by their node, as test_gltfpack.cpp reads
// it): the largest column of a mesh node's world matrix; 0 when positions are floats (-noq: nothing moves).
function gridStep(doc) {
  let step = 0;
  walk(doc, (node, world) => {
    if (node.mesh === undefined) return;
    for (const p of doc.meshes[node.mesh].primitives) {
      const a = doc.accessors[p.attributes.POSITION];
      if (a.componentType === 5126) continue;
      if (a.normalized) throw new Error('normalized positions: not the storage the bound is derived for');
      for (let c = 0; c < 3; ++c) step = Math.max(step, Math.hypot(world[c * 4], world[c * 4 + 1], world[c * 4 + 2]));
    }
  });
  return step;
}

// World bounds of the original from its POSITION min/max (float in the originals), through the default scene.
function worldBounds(doc) {
  const mn = [Infinity, Infinity, Infinity], mx = [-Infinity, -Infinity, -Infinity];
  walk(doc, (node, world) => {
    for (const p of node.mesh === undefined ? [] : doc.meshes[node.mesh].primitives) {
      const a = doc.accessors[p.attributes.POSITION];
      for (let i = 0; i < 8; ++i) {
        const c = [0, 1, 2].map((k) => ((i >> k) & 1 ? a.max[k] : a.min[k]));
        for (let r = 0; r < 3; ++r) {
          const v = world[r] * c[0] + world[4 + r] * c[1] + world[8 + r] * c[2] + world[12 + r];
          mn[r] = Math.min(mn[r], v);
          mx[r] = Math.max(mx[r], v);
        }
      }
    }
  });
  return { mn, mx };
}

// breach's --camera auto (render/view.cpp makeAutoView) of those bounds, written out.
function cameraFor(doc, [w, h], fov = 45) {
  const { mn, mx } = worldBounds(doc);
  const c = mn.map((v, k) => (v + mx[k]) / 2), e = mn.map((v, k) => (mx[k] - v) / 2);
  const ty = Math.tan((fov * Math.PI) / 360), tx = (ty * w) / h;
  let dist = 0;
  for (let i = 0; i < 8; ++i) {
    const k = [0, 1, 2].map((j) => ((i >> j) & 1 ? e[j] : -e[j]));
    dist = Math.max(dist, k[2] + Math.max(Math.abs(k[0]) / tx, Math.abs(k[1]) / ty) * 1.05);
  }
  // Pixels per world unit at the nearest depth of the bounds: what a vertex moved by the grid step is seen as.
  const pixelsPerUnit = h / 2 / ty / (dist - e[2]);
  return { camera: `eye=${c[0]},${c[1]},${c[2] + dist},target=${c[0]},${c[1]},${c[2]},yfov=${fov}`, pixelsPerUnit };
}

const srgb = (x) => { x = Math.min(1, Math.max(0, x)); return x <= 0.0031308 ? 12.92 * x : 1.055 * x ** (1 / 2.4) - 0.055; };
const linear = (s) => (s <= 0.04045 ? s / 12.92 : ((s + 0.055) / 1.055) ** 2.4);
const levelBound = (v, delta) => {
  const lo = linear(Math.max(0, v - 0.5) / 255), hi = linear(Math.min(255, v + 0.5) / 255);
  return Math.ceil(255 * Math.max(srgb(hi + delta) - srgb(hi), srgb(lo) - srgb(lo - delta))) + 1;
};

// tests/gl/test_gltfpack.cpp's judgement, in JavaScript: in place within the bound, or through an edge.
function judge(fileA, fileB, delta) {
  const a = PNG.sync.read(fs.readFileSync(fileA)), b = PNG.sync.read(fs.readFileSync(fileB));
  const { width: w, height: h } = a;
  const near = (p, q, x, y) => [0, 1, 2].every((c) => {
    const v = p.data[(y * w + x) * 4 + c];
    let lo = 255, hi = 0;
    for (let j = Math.max(0, y - 1); j <= Math.min(h - 1, y + 1); ++j)
      for (let i = Math.max(0, x - 1); i <= Math.min(w - 1, x + 1); ++i) {
        lo = Math.min(lo, q.data[(j * w + i) * 4 + c]);
        hi = Math.max(hi, q.data[(j * w + i) * 4 + c]);
      }
    const bound = levelBound(v, delta);
    return v >= lo - bound && v <= hi + bound;
  });
  const isEdge = (x, y) => {
    for (let j = Math.max(0, y - 1); j <= Math.min(h - 1, y + 1); ++j)
      for (let i = Math.max(0, x - 1); i <= Math.min(w - 1, x + 1); ++i)
        for (let c = 0; c < 3; ++c) {
          const v = a.data[(y * w + x) * 4 + c];
          if (Math.abs(a.data[(j * w + i) * 4 + c] - v) > levelBound(v, delta)) return true;
        }
    return false;
  };
  const r = { maxDiff: 0, differing: 0, edge: 0, over: 0, edges: 0 };
  for (let y = 0; y < h; ++y) for (let x = 0; x < w; ++x) {
    const p = (y * w + x) * 4;
    let d = 0, inPlace = true;
    for (let c = 0; c < 3; ++c) {
      const e = Math.abs(a.data[p + c] - b.data[p + c]);
      d = Math.max(d, e);
      inPlace &&= delta === null ? e === 0 : e <= levelBound(a.data[p + c], delta);
    }
    r.maxDiff = Math.max(r.maxDiff, d);
    r.differing += d > 0;
    if (delta !== null) r.edges += isEdge(x, y);
    if (inPlace || delta === null) continue;
    ++r.edge;
    r.over += !(near(a, b, x, y) && near(b, a, x, y));
  }
  return r;
}

async function headless(args) {
  const r = await runHeadless(args, 600);
  if (r.code !== 0) throw new Error(`breach-headless ${args.join(' ')}: ${r.stderrFirst}`);
  return r;
}

// Median of `runs` loads: the report's open_ms (in process) and the whole process's seconds.
async function loadTimes(file, runs, dir) {
  const open = [], whole = [];
  const report = path.join(dir, 'load.json');
  for (let i = 0; i < runs; ++i) {
    const r = await headless(['--scene', file, '--camera', 'auto', '--size', '64x48', '--quiet', '--report', report]);
    open.push(JSON.parse(fs.readFileSync(report)).startup.open_ms);
    whole.push(r.seconds * 1000);
  }
  const median = (v) => v.sort((x, y) => x - y)[Math.floor(v.length / 2)];
  return { open: median(open), whole: median(whole) };
}

async function frames(file, camera, size, stem) {
  const out = {};
  for (const renderer of ['direct', 'indirect'])
    for (const mode of ['normals', 'none']) {
      const png = `${stem}.${renderer}.${mode}.png`;
      await headless(['--scene', file, '--renderer', renderer, '--camera', camera, '--size', size.join('x'), '--debug', mode,
                      '--quiet', '--out', png]);
      out[`${renderer}.${mode}`] = png;
    }
  return out;
}

async function main() {
  const o = options(process.argv.slice(2));
  checkHeadless();
  if (!fs.existsSync(gltfpack)) throw new Error(`no ${gltfpack}: run tests/reference/install`);
  const outDir = path.join(here, 'out/packed');
  const rows = [];
  for (const src of sources().filter((s) => !o.only || o.only.includes(s.name))) {
    const dir = path.join(outDir, src.name);
    fs.mkdirSync(dir, { recursive: true });
    const { camera, pixelsPerUnit } = cameraFor(readJson(src.file), o.size);
    const base = await frames(src.file, camera, o.size, path.join(dir, 'original'));
    const baseLoad = await loadTimes(src.file, o.runs, dir);
    rows.push({ scene: src.name, variant: 'original', bytes: shippedBytes(src.file), ...baseLoad });
    for (const [variant, flags] of variants) {
      const file = path.join(dir, `${variant}.glb`);
      execFileSync('node', [gltfpack, '-i', src.file, '-o', file, ...flags], { stdio: 'ignore' });
      const row = { scene: src.name, variant, bytes: fs.statSync(file).size };
      try {
        row.moved = (Math.sqrt(3) / 2) * gridStep(readJson(file)) * pixelsPerUnit;
        const f = await frames(file, camera, o.size, path.join(dir, variant));
        Object.assign(row, await loadTimes(file, o.runs, dir));
        for (const r of ['direct', 'indirect']) {
          row[`${r}.normals`] = judge(base[`${r}.normals`], f[`${r}.normals`], 0.015);
          row[`${r}.normals`].allowed = Math.floor(2 * row.moved * row[`${r}.normals`].edges) + 1;
          row[`${r}.lit`] = judge(base[`${r}.none`], f[`${r}.none`], null);
        }
      } catch (e) {
        row.error = e.message.split('\n')[0];
      }
      rows.push(row);
      console.error(`make-packed: ${src.name} ${variant} done`);
    }
  }
  const table = render(rows, o);
  console.log(table);
  if (o.table) fs.writeFileSync(o.table, table + '\n');
}

function render(rows, o) {
  const lines = [`gltfpack ${execFileSync('node', [gltfpack, '-v']).toString().trim().split('\n')[0]}, ` +
                 `breach-headless ${path.relative(repoRoot, headlessPath)}, ${o.size.join('x')}, median of ${o.runs} loads`, '',
                 '| scene | variant | bytes | vs original | open ms | process ms | vertices move (px) | normals: differing / beyond the bound in place / unexplained (allowed) — direct; indirect | lit: max diff, differing — direct; indirect |',
                 '|---|---|---:|---:|---:|---:|---:|---|---|'];
  const originals = Object.fromEntries(rows.filter((r) => r.variant === 'original').map((r) => [r.scene, r]));
  for (const r of rows) {
    const ratio = (r.bytes / originals[r.scene].bytes).toFixed(3);
    const n = (k) => (r[k] ? `${r[k].differing} / ${r[k].edge} / ${r[k].over} (${r[k].allowed})` : '');
    const l = (k) => (r[k] ? `${r[k].maxDiff}, ${r[k].differing}` : '');
    const err = r.error ? ` error: ${r.error}` : '';
    lines.push(`| ${r.scene} | ${r.variant} | ${r.bytes} | ${ratio} | ${r.open?.toFixed(1) ?? ''} | ${r.whole?.toFixed(0) ?? ''} | ` +
               `${r.moved === undefined ? '' : r.moved.toFixed(4)} | ` +
               `${r.variant === 'original' ? '' : `${n('direct.normals')}; ${n('indirect.normals')}`} | ` +
               `${r.variant === 'original' ? '' : `${l('direct.lit')}; ${l('indirect.lit')}`}${err} |`);
  }
  return lines.join('\n');
}

main().catch((e) => { console.error(`make-packed: ${e.message}`); process.exit(1); });
