// The reference page's entry: window.breachReference.render(job) loads a glTF file, replaces its materials for the
// mode, frames it (or takes the given camera) and returns the frame as a PNG in base64.
import * as THREE from 'three';
import { makeLoader, loadScene } from './load.mjs';
import { applyMode } from './modes.mjs';
import { drawEncoded } from './output.mjs';
import { autoCamera, breachNear } from './framing.mjs';

const canvas = document.getElementById('view');
// No antialiasing, no alpha in the canvas (no premultiplication on readback), and the drawing buffer kept so
// toDataURL reads the frame just drawn.
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, alpha: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.toneMapping = THREE.NoToneMapping;
const loader = makeLoader(renderer);

// The world bounds breach frames (Scene::worldBounds: every drawn object's mesh AABB, transformed): three's
// Box3.setFromObject transforms each geometry's box the same way.
function worldBounds(scene) {
  const box = new THREE.Box3().setFromObject(scene);
  return box.isEmpty() ? { min: [0, 0, 0], max: [0, 0, 0] } : { min: box.min.toArray(), max: box.max.toArray() };
}

// A far plane past everything in view: breach's is at infinity, which three's projection cannot take.
function farPlane(bounds, eye) {
  let far = 0;
  for (let i = 0; i < 8; ++i) {
    const p = [0, 1, 2].map((a) => ((i >> a) & 1 ? bounds.max[a] : bounds.min[a]));
    far = Math.max(far, Math.hypot(p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]));
  }
  return Math.max(2 * far, 1);
}

// breach's view (src/breach/render/view.cpp, makeView): glm::lookAt with up +Y (or +Z when looking along Y),
// right-handed, yfov vertical, aspect from the viewport.
function makeCamera(c, width, height) {
  const camera = new THREE.PerspectiveCamera(c.yfov, width / height, c.znear, c.zfar);
  const fwd = new THREE.Vector3(...c.target).sub(new THREE.Vector3(...c.eye)).normalize();
  camera.up.set(0, 1, 0);
  if (new THREE.Vector3().crossVectors(fwd, camera.up).length() < 1e-9) camera.up.set(0, 0, 1);
  camera.position.set(...c.eye);
  camera.lookAt(...c.target);
  camera.updateMatrixWorld(true);
  return camera;
}

// The camera of a job: the given one with its near/far filled in as breach takes them, or `auto`'s framing.
function resolveCamera(job, bounds) {
  const c = job.camera === 'auto' || !job.camera ? autoCamera(bounds.min, bounds.max, job.width, job.height)
                                                  : { ...job.camera };
  c.znear = c.znear || breachNear(c.eye, c.target);
  c.zfar = c.zfar || farPlane(bounds, c.eye);
  return c;
}

// Frees what a render uploaded: a session renders many files in one page.
function dispose(scene) {
  scene.traverse((o) => {
    if (o.geometry) o.geometry.dispose();
    for (const m of [].concat(o.material || [])) {
      if (m.map) m.map.dispose();
      m.dispose();
    }
  });
  renderer.renderLists.dispose();
}

async function render(job) {
  const warnings = [];
  try {
    const scene = await loadScene(loader, job.scene);
    applyMode(scene, job.mode);
    const camera = resolveCamera(job, worldBounds(scene));
    renderer.setSize(job.width, job.height, false);
    drawEncoded(renderer, scene, makeCamera(camera, job.width, job.height), job.width, job.height);
    const png = canvas.toDataURL('image/png').replace(/^data:image\/png;base64,/, '');
    dispose(scene);
    return { png, camera, warnings };
  } catch (e) {
    return { error: String(e && e.message ? e.message : e), warnings };
  }
}

function glRenderer() {
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
}

window.breachReference = { render, glRenderer };
