// The render modes: every material of the loaded scene replaced by the unlit material of the mode.
//   basecolor: baseColorFactor x baseColorTexture (sRGB-decoded by the sampler, KHR_texture_transform and texCoord
//              as GLTFLoader set them) x COLOR_0; OPAQUE ignores alpha, MASK discards below alphaCutoff, BLEND
//              blends (in linear light: output.mjs draws into a float target). What breach's `--debug basecolor`
//              should show (glsl/shading.glsl: kDebugBaseColor).
//   uv:        fract(TEXCOORD_0) in R, G and 0 in B, as breach's `--debug uv` writes it (shading.glsl: kDebugUv
//              returns vec4(fract(uv), 0, 1), encoded to sRGB by the framebuffer like any colour). A mesh without
//              TEXCOORD_0 shows (0, 0) as breach's does (vertex_fetch.glsl: uv = 0). MASK still discards (breach
//              tests alpha before shading); BLEND is drawn opaque, since breach's debug views write alpha 1.
//              The raw TEXCOORD_0: KHR_texture_transform does not move it.
import * as THREE from 'three';

export const modes = ['basecolor', 'uv'];

// The unlit material of a glTF material: what MeshStandardMaterial (or an unlit MeshBasicMaterial) holds of the
// base colour, without lighting. Points and lines keep GLTFLoader's PointsMaterial (1 px, as glTF says) and
// LineBasicMaterial, which are unlit already.
function unlitMaterial(object, m) {
  if (object.isPoints || object.isLine) return m;
  return new THREE.MeshBasicMaterial({
    name: m.name, color: m.color, map: m.map, vertexColors: m.vertexColors, side: m.side, alphaTest: m.alphaTest,
    transparent: m.transparent, opacity: m.opacity, depthWrite: m.depthWrite, depthTest: m.depthTest,
  });
}

// The same material, drawing fract(TEXCOORD_0) instead of its colour once its alpha test has run. `uv` is the
// TEXCOORD_0 attribute in every three.js vertex shader (WebGLProgram declares it whether or not the mesh has it;
// a missing attribute reads as 0).
function uvMaterial(object, m) {
  const u = unlitMaterial(object, m).clone();
  u.transparent = false;
  u.depthWrite = true;
  u.onBeforeCompile = (shader) => {
    shader.vertexShader = shader.vertexShader.replace('void main() {',
      'varying vec2 vRefUv;\nvoid main() {\n\tvRefUv = uv;');
    shader.fragmentShader = shader.fragmentShader
      .replace('void main() {', 'varying vec2 vRefUv;\nvoid main() {')
      .replace('#include <opaque_fragment>', '#include <opaque_fragment>\n\tgl_FragColor = vec4(fract(vRefUv), 0.0, 1.0);');
  };
  u.customProgramCacheKey = () => 'breach-reference-uv';
  return u;
}

// Replaces every material of the scene for the mode.
export function applyMode(scene, mode) {
  if (!modes.includes(mode)) throw new Error(`mode must be one of ${modes.join(', ')}`);
  const make = mode === 'uv' ? uvMaterial : unlitMaterial;
  const made = new Map(); // one replacement per (material, kind of object): shared materials stay shared
  scene.traverse((o) => {
    if (!o.material) return;
    const one = (m) => {
      const key = `${m.uuid}:${o.isPoints ? 'p' : o.isLine ? 'l' : 'm'}`;
      if (!made.has(key)) made.set(key, make(o, m));
      return made.get(key);
    };
    o.material = Array.isArray(o.material) ? o.material.map(one) : one(o.material);
  });
}
