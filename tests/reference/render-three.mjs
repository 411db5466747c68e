#!/usr/bin/env node
// render-three.mjs: one glTF/GLB file drawn by three.js in headless Chromium, the reference image for breach's
// debug views.
//   node render-three.mjs --scene FILE --out OUT.png [--mode basecolor|uv] [--size WxH]
//        [--camera auto|eye=x,y,z,target=x,y,z[,yfov=DEG]] [--znear N] [--zfar N]
// The camera is breach-headless's (same syntax, up +Y, right-handed; near as breach takes it unless given, far
// past the scene's bounds); `auto` frames the scene as breach's `--camera auto` does. Prints the camera drawn with,
// in breach's syntax, so `breach-headless --camera` can be given the same one. Exit: 0 written, 1 render failed,
// 2 bad arguments.
import fs from 'node:fs';
import { parseArgs } from 'node:util';
import { openSession } from './lib/chromium.mjs';
import { parseCamera, parseSize, formatCamera } from './lib/camera.mjs';

function parseOptions(argv) {
  const { values } = parseArgs({ args: argv, options: {
    scene: { type: 'string' }, out: { type: 'string' }, mode: { type: 'string', default: 'basecolor' },
    size: { type: 'string', default: '320x240' }, camera: { type: 'string', default: 'auto' },
    znear: { type: 'string' }, zfar: { type: 'string' },
  } });
  if (!values.scene || !values.out) throw new Error('--scene and --out are needed');
  if (!['basecolor', 'uv'].includes(values.mode)) throw new Error('--mode: basecolor or uv (page/modes.mjs)');
  if (!fs.existsSync(values.scene)) throw new Error(`--scene: no file ${values.scene}`);
  const [width, height] = parseSize(values.size);
  const camera = parseCamera(values.camera);
  for (const k of ['znear', 'zfar']) {
    if (values[k] === undefined) continue;
    if (camera === 'auto') throw new Error(`--${k} needs an explicit --camera`);
    camera[k] = Number(values[k]);
    if (!(camera[k] > 0)) throw new Error(`--${k} must be a positive number`);
  }
  return { scene: values.scene, out: values.out, mode: values.mode, width, height, camera };
}

async function main() {
  let job;
  try {
    job = parseOptions(process.argv.slice(2));
  } catch (e) {
    console.error(`render-three: ${e.message}`);
    return 2;
  }
  const started = performance.now();
  const session = await openSession();
  try {
    const opened = performance.now();
    const r = await session.render(job);
    fs.writeFileSync(job.out, r.png);
    for (const w of r.warnings) console.error(`render-three: warning: ${w}`);
    const s = (t) => ((t / 1000).toFixed(2));
    console.log(`wrote ${job.out} camera ${formatCamera(r.camera)} znear=${r.camera.znear} zfar=${r.camera.zfar}`);
    console.error(`render-three: chromium ${s(opened - started)} s, render ${s(performance.now() - opened)} s (${session.gl})`);
    return 0;
  } catch (e) {
    console.error(`render-three: ${e.message}`);
    return 1;
  } finally {
    await session.close();
  }
}

process.exitCode = await main();
