// Linear light to an sRGB-encoded 8-bit canvas, as breach's frame is made: the scene is drawn into a float target
// (so BLEND blends linear values, as GL_FRAMEBUFFER_SRGB does), cleared to breach's background, and one full-screen
// pass encodes each pixel to sRGB (IEC 61966-2-1) into the canvas, alpha 1. No tone mapping, no dithering.
import * as THREE from 'three';

// breach's background, linear (src/breach/render/pass_target.h, kBackgroundColor): (48, 53, 62) once encoded.
export const backgroundLinear = [0.030, 0.036, 0.048];

const encodeVertex = /* glsl */`
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }`;

// texelFetch: one target pixel per canvas pixel, no filtering. The encode is the exact piecewise curve; the
// canvas write rounds to the nearest byte, as a GL sRGB framebuffer does.
const encodeFragment = /* glsl */`
precision highp float;
uniform sampler2D linearImage;
out vec4 color;
vec3 srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, c * 12.92, vec3(lessThanEqual(c, vec3(0.0031308))));
}
void main() { color = vec4(srgb(texelFetch(linearImage, ivec2(gl_FragCoord.xy), 0).rgb), 1.0); }`;

// A float target where float blending exists (EXT_float_blend; SwiftShader has it), else half float.
function linearTarget(renderer, width, height) {
  const floatBlend = renderer.extensions.has('EXT_float_blend');
  return new THREE.WebGLRenderTarget(width, height, {
    type: floatBlend ? THREE.FloatType : THREE.HalfFloatType, format: THREE.RGBAFormat,
    minFilter: THREE.NearestFilter, magFilter: THREE.NearestFilter, depthBuffer: true, generateMipmaps: false,
  });
}

// The full-screen triangle that encodes the target into the canvas.
function encodePass(texture) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute([-1, -1, 0, 3, -1, 0, -1, 3, 0], 3));
  const material = new THREE.RawShaderMaterial({
    glslVersion: THREE.GLSL3, vertexShader: encodeVertex, fragmentShader: encodeFragment,
    uniforms: { linearImage: { value: texture } }, depthTest: false, depthWrite: false,
  });
  const mesh = new THREE.Mesh(geometry, material);
  mesh.frustumCulled = false;
  const scene = new THREE.Scene();
  scene.add(mesh);
  return { scene, dispose: () => { geometry.dispose(); material.dispose(); } };
}

// Draws scene through camera into the canvas of renderer (already sized width x height).
export function drawEncoded(renderer, scene, camera, width, height) {
  const target = linearTarget(renderer, width, height);
  const pass = encodePass(target.texture);
  const background = new THREE.Color().setRGB(...backgroundLinear, THREE.LinearSRGBColorSpace);
  try {
    renderer.setRenderTarget(target);
    renderer.setClearColor(background, 1);
    renderer.clear(true, true, true);
    renderer.render(scene, camera);
    renderer.setRenderTarget(null);
    renderer.render(pass.scene, camera);
  } finally {
    pass.dispose();
    target.dispose();
  }
}
