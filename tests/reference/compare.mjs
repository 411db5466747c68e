#!/usr/bin/env node
// compare.mjs: each file of a case list drawn by three.js (render-three.mjs's page) and by breach-headless with
// the same camera, size and debug view, compared per pixel.
//   node compare.mjs [--cases cases.txt] [--generated DIR] [--out DIR] [--size WxH] [--renderers direct[,indirect]]
//                    [--bound T] [--allow N] [--table FILE.md] [--strict] [--scene FILE --modes basecolor,uv]
// (a case's own size=, bound=, allow= in cases.txt win over --size, --bound, --allow)
// The camera is `auto`'s framing of three's scene bounds (page/framing.mjs, breach's makeAutoView), passed to
// breach as eye=...,target=...,yfov=45 so both draw through one camera whatever each one loads.
// Writes OUT/<name>.<mode>.three.png, .<renderer>.png and .<renderer>.diff.png, prints the table (also to --table).
// A row is `same` when at most `allow` (default 0) pixels are over the bound without a match in the other image's
// 3x3 neighbourhood (lib/image-diff.mjs: edges one pixel off are the rasterisers' business). Exit: 0 when the
// table was made, however many rows differ (--strict: 1 when any row is not `same`); 1 when it could not be made
// (no Chromium, no breach-headless, a bad case list).
import fs from 'node:fs';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { openSession } from './lib/chromium.mjs';
import { parseSize, formatCamera } from './lib/camera.mjs';
import { runHeadless, checkHeadless, breachSays } from './lib/breach.mjs';
import { compareFiles } from './lib/image-diff.mjs';
import { readCases } from './lib/cases.mjs';

const here = path.dirname(new URL(import.meta.url).pathname);

function parseOptions() {
  const { values } = parseArgs({ options: {
    cases: { type: 'string', default: path.join(here, 'cases.txt') },
    generated: { type: 'string', default: path.join(here, 'out/cases') },
    out: { type: 'string', default: path.join(here, 'out') },
    size: { type: 'string', default: '160x120' },
    renderers: { type: 'string', default: 'direct' },
    bound: { type: 'string', default: '2' },
    allow: { type: 'string', default: '0' },
    table: { type: 'string' },
    scene: { type: 'string', multiple: true },
    modes: { type: 'string', default: 'basecolor,uv' },
    strict: { type: 'boolean', default: false },
  } });
  const [width, height] = parseSize(values.size);
  const cases = values.scene
    ? values.scene.map((s) => ({ scene: s, label: path.basename(s), modes: values.modes.split(','), what: '' }))
    : readCases(values.cases, values.generated);
  return { ...values, size: [width, height], cases, renderers: values.renderers.split(','), bound: Number(values.bound),
           allow: Number(values.allow) };
}

// A file name for a case's outputs: its label with the folders flattened.
function stem(label) {
  return label.replace(/\.(gltf|glb)$/i, '').replace(/[^A-Za-z0-9_.-]+/g, '_');
}

// breach-headless on the case with the camera three drew with.
async function breachFrame(c, mode, renderer, camera, out) {
  fs.rmSync(out, { force: true });
  const r = await runHeadless(['--scene', c.scene, '--renderer', renderer, '--debug', mode, '--camera', formatCamera(camera),
                               '--size', c.size.join('x'), '--frames', '1', '--quiet', '--out', out]);
  return { ...r, wrote: r.code === 0 && fs.existsSync(out) };
}

// breach's outcome in one cell: its exit status and the line that matters (its error where it failed).
function breachCell(r, scene) {
  const said = breachSays(r, scene);
  const line = said.error || said.first;
  return line ? `${said.status}: ${line}` : said.status;
}

function verdict(d, allow) {
  if (d.unmatched === 0) return 'same';
  return d.unmatched <= allow ? `same (${allow} allowed)` : 'differs';
}

// The rows of one case: per mode, three's frame, then per renderer breach's frame and the comparison.
async function compareCase(o, session, c) {
  const rows = [];
  const base = path.join(o.out, stem(c.label));
  const [width, height] = c.size;
  for (const mode of c.modes) {
    const row0 = { file: c.label, what: c.what, mode, size: c.size.join('x'), bound: c.bound };
    const threeOut = `${base}.${mode}.three.png`;
    let three;
    try {
      const t0 = performance.now();
      three = await session.render({ scene: c.scene, mode, width, height, camera: 'auto' });
      o.timing.three.push((performance.now() - t0) / 1000);
      fs.writeFileSync(threeOut, three.png);
    } catch (e) {
      rows.push({ ...row0, renderer: '-', breach: '-', verdict: `three.js failed: ${e.message.split('\n')[0]}` });
      continue;
    }
    for (const renderer of o.renderers) {
      const out = `${base}.${mode}.${renderer}.png`;
      const b = await breachFrame(c, mode, renderer, three.camera, out);
      o.timing.breach.push(b.seconds);
      const row = { ...row0, renderer, breach: breachCell(b, c.scene), seconds: b.seconds };
      if (!b.wrote) {
        rows.push({ ...row, verdict: 'breach wrote no frame' });
        continue;
      }
      const d = compareFiles(threeOut, out, c.bound, `${base}.${mode}.${renderer}.diff.png`, mode === 'uv');
      rows.push({ ...row, ...d, verdict: verdict(d, c.allow) });
    }
  }
  return rows;
}

function table(rows, gl, threeVersion) {
  const head = `Reference: three.js ${threeVersion} on ${gl}, against breach-headless --debug MODE --camera ` +
               `(auto's framing) at the row's size. bound: the largest channel difference a pixel may have; over: pixels ` +
               `over it; unmatched: of those, the ones the other frame's 3x3 neighbourhood does not explain.\n\n`;
  const lines = ['| file | what | mode | renderer | size | breach exit | max diff | bound | over | unmatched | verdict |',
                 '|---|---|---|---|---|---|---|---|---|---|---|'];
  for (const r of rows) {
    const cell = (v) => (v === undefined ? '-' : String(v).replaceAll('|', '\\|'));
    const cells = [r.file, r.what, r.mode, r.renderer, r.size, r.breach, r.maxDiff, r.bound, r.over, r.unmatched, r.verdict];
    lines.push(`| ${cells.map(cell).join(' | ')} |`);
  }
  const same = rows.filter((r) => r.verdict === 'same').length;
  return head + lines.join('\n') + `\n\n${same} of ${rows.length} rows the same.\n`;
}

// "chromium 2.3 s; three.js 30 renders 0.31 s each (max 0.9); breach 30 runs 0.55 s each (max 0.8)".
function timing(t) {
  const each = (name, what, v) => (v.length ? `${name} ${v.length} ${what} ${(v.reduce((a, b) => a + b, 0) / v.length).toFixed(2)} s ` +
                                               `each (max ${Math.max(...v).toFixed(2)})` : `${name} none`);
  return `chromium start ${t.chromium.toFixed(2)} s; ${each('three.js', 'renders', t.three)}; ${each('breach-headless', 'runs', t.breach)}`;
}

async function main() {
  const o = parseOptions();
  for (const c of o.cases) Object.assign(c, { size: c.size || o.size, bound: c.bound ?? o.bound, allow: c.allow ?? o.allow });
  checkHeadless();
  fs.mkdirSync(o.out, { recursive: true });
  o.timing = { three: [], breach: [] };
  const started = performance.now();
  const session = await openSession();
  o.timing.chromium = (performance.now() - started) / 1000;
  const rows = [];
  try {
    for (const c of o.cases) {
      if (!fs.existsSync(c.scene)) {
        rows.push({ file: c.label, what: c.what, mode: c.modes.join(','), verdict: 'file missing' });
        continue;
      }
      rows.push(...(await compareCase(o, session, c)));
    }
  } finally {
    await session.close();
  }
  const threeVersion = JSON.parse(fs.readFileSync(path.join(here, 'node_modules/three/package.json'), 'utf8')).version;
  const text = table(rows, session.gl, threeVersion);
  process.stdout.write(text);
  if (o.table) fs.writeFileSync(o.table, `# three.js vs breach-headless\n\nWritten by tests/reference/compare.mjs.\n\n${text}`);
  console.error(`compare: ${rows.length} rows in ${((performance.now() - started) / 1000).toFixed(1)} s: ${timing(o.timing)}`);
  if (o.strict && rows.some((r) => !r.verdict.startsWith('same'))) process.exitCode = 1;
}

try {
  await main();
} catch (e) {
  console.error(`compare: ${e.message}`);
  process.exitCode = 1;
}
