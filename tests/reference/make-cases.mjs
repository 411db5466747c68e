#!/usr/bin/env node
// make-cases.mjs OUT_DIR: the comparison's generated files, rebuilt every run (deterministic, a few KB):
//   vertex_colors.gltf   COLOR_0 as float RGBA and as normalized unsigned-byte RGB (assimp-testmodels has no
//                        vertex-colour file)
//   alpha_modes.gltf     OPAQUE with alpha 0.3 (ignored), MASK at 0.4 and 0.6 against cutoff 0.5, BLEND at 0.5,
//                        over an opaque white backdrop
//   BoxTextured.quantized.glb, BoxTextured.meshopt.glb   gltfpack: KHR_mesh_quantization (+ KHR_texture_transform
//                        for the UV dequantization), then also EXT_meshopt_compression
//   BoxTextured.draco.glb  gltf-transform draco: KHR_draco_mesh_compression
// Prints nothing on success.
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const boxTextured = '/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf';

// A glTF document with one buffer (base64 data: URI) of the given typed arrays, one bufferView + accessor each.
// arrays: [{ data: TypedArray, type: 'VEC3', componentType, count, normalized?, stride?, indices?, min?, max? }]; the
// accessors are numbered in the order given.
function document(arrays) {
  const views = [], accessors = [], parts = [];
  let offset = 0;
  for (const a of arrays) {
    const bytes = Buffer.from(a.data.buffer, a.data.byteOffset, a.data.byteLength);
    const pad = (4 - (bytes.length % 4)) % 4;
    views.push({ buffer: 0, byteOffset: offset, byteLength: bytes.length, target: a.indices ? 34963 : 34962 });
    if (a.stride) views[views.length - 1].byteStride = a.stride;
    const acc = { bufferView: views.length - 1, componentType: a.componentType, count: a.count, type: a.type };
    if (a.normalized) acc.normalized = true;
    if (a.min) Object.assign(acc, { min: a.min, max: a.max });
    accessors.push(acc);
    parts.push(bytes, Buffer.alloc(pad));
    offset += bytes.length + pad;
  }
  const buffer = Buffer.concat(parts);
  return { asset: { version: '2.0', generator: 'breach tests/reference/make-cases.mjs' }, scene: 0,
           buffers: [{ byteLength: buffer.length, uri: 'data:application/octet-stream;base64,' + buffer.toString('base64') }],
           bufferViews: views, accessors };
}

// An axis-aligned quad in the z = 0 plane facing +Z: positions and indices as document() arrays.
function quadArrays(x0, y0, x1, y1) {
  return [
    { data: new Float32Array([x0, y0, 0, x1, y0, 0, x1, y1, 0, x0, y1, 0]), type: 'VEC3', componentType: 5126,
      count: 4, min: [x0, y0, 0], max: [x1, y1, 0] },
    { data: new Uint16Array([0, 1, 2, 0, 2, 3]), type: 'SCALAR', componentType: 5123, count: 6, indices: true },
  ];
}

function vertexColors() {
  const arrays = [
    ...quadArrays(-1, -0.5, 0, 0.5),
    { data: new Float32Array([1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 1, 1, 1, 1, 1, 1]), type: 'VEC4', componentType: 5126, count: 4 },
    ...quadArrays(0.05, -0.5, 1.05, 0.5),
    // Unsigned-byte RGB, each vertex padded to 4 bytes (glTF aligns vertex attributes to 4).
    { data: new Uint8Array([255, 255, 0, 0, 0, 255, 255, 0, 255, 0, 255, 0, 64, 64, 64, 0]), type: 'VEC3',
      componentType: 5121, normalized: true, stride: 4, count: 4 },
  ];
  const doc = document(arrays);
  doc.materials = [{ name: 'white', pbrMetallicRoughness: { baseColorFactor: [1, 1, 1, 1] } }];
  doc.meshes = [{ primitives: [{ attributes: { POSITION: 0, COLOR_0: 2 }, indices: 1, material: 0 },
                               { attributes: { POSITION: 3, COLOR_0: 5 }, indices: 4, material: 0 }] }];
  doc.nodes = [{ mesh: 0 }];
  doc.scenes = [{ nodes: [0] }];
  return doc;
}

function alphaModes() {
  const quads = [[-1.2, -0.8, 1.2, 0.8], [-1, -0.3, -0.55, 0.3], [-0.45, -0.3, 0, 0.3], [0.1, -0.3, 0.55, 0.3], [0.65, -0.3, 1.1, 0.3]];
  const doc = document(quads.flatMap((q) => quadArrays(...q)));
  const material = (name, color, mode) => ({ name, alphaMode: mode, pbrMetallicRoughness: { baseColorFactor: color } });
  doc.materials = [material('backdrop', [1, 1, 1, 1], 'OPAQUE'), material('opaque-alpha-ignored', [1, 0, 0, 0.3], 'OPAQUE'),
                   material('mask-discarded', [0, 1, 0, 0.4], 'MASK'), material('mask-kept', [0, 1, 0, 0.6], 'MASK'),
                   material('blend-half', [0, 0, 1, 0.5], 'BLEND')];
  doc.meshes = quads.map((_, i) => ({ primitives: [{ attributes: { POSITION: 2 * i }, indices: 2 * i + 1, material: i }] }));
  // The backdrop behind the others (z = -0.2), so blending and the discards show it.
  doc.nodes = quads.map((_, i) => (i === 0 ? { mesh: 0, translation: [0, 0, -0.2] } : { mesh: i }));
  doc.scenes = [{ nodes: doc.nodes.map((_, i) => i) }];
  return doc;
}

// The npm tools, quiet unless they fail.
function tool(name, args) {
  execFileSync(path.join(here, 'node_modules/.bin', name), args, { stdio: ['ignore', 'ignore', 'pipe'] });
}

function main(outDir) {
  fs.mkdirSync(outDir, { recursive: true });
  fs.writeFileSync(path.join(outDir, 'vertex_colors.gltf'), JSON.stringify(vertexColors(), null, 1));
  fs.writeFileSync(path.join(outDir, 'alpha_modes.gltf'), JSON.stringify(alphaModes(), null, 1));
  if (fs.existsSync(boxTextured)) {
    tool('gltfpack', ['-i', boxTextured, '-o', path.join(outDir, 'BoxTextured.quantized.glb')]);
    tool('gltfpack', ['-i', boxTextured, '-o', path.join(outDir, 'BoxTextured.meshopt.glb'), '-c']);
    tool('gltf-transform', ['draco', boxTextured, path.join(outDir, 'BoxTextured.draco.glb')]);
  }
}

if (process.argv.length !== 3) {
  console.error('usage: make-cases.mjs OUT_DIR');
  process.exit(2);
}
main(process.argv[2]);
