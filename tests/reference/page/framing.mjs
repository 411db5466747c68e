// breach's `--camera auto` (src/breach/render/view.cpp, makeAutoView), reproduced: the closest eye on +Z through
// the centre of the world bounds that keeps all eight corners inside the frustum with a 5% margin, looking at the
// centre, yfov 45 degrees. Plain numbers only: node and the page both import this file.

export const defaultYfovDeg = 45;

// min, max: [x, y, z] world bounds. Returns { eye, target, yfov (degrees) }.
export function autoCamera(min, max, width, height, yfovDeg = defaultYfovDeg) {
  const finite = [...min, ...max].every((v) => Math.abs(v) < 1e300);
  if (!finite || !(min[0] <= max[0])) min = max = [0, 0, 0]; // nothing to frame, as breach does
  const c = [0, 1, 2].map((i) => 0.5 * (min[i] + max[i]));
  const h = [0, 1, 2].map((i) => 0.5 * (max[i] - min[i]));
  const aspect = Math.max(1, width) / Math.max(1, height);
  const ty = Math.tan((yfovDeg * Math.PI) / 180 * 0.5), tx = ty * aspect;
  let dist = 0;
  for (let i = 0; i < 8; ++i) {
    const k = [(i & 1) ? h[0] : -h[0], (i & 2) ? h[1] : -h[1], (i & 4) ? h[2] : -h[2]];
    dist = Math.max(dist, k[2] + Math.max(Math.abs(k[0]) / tx, Math.abs(k[1]) / ty) * 1.05);
  }
  dist = Math.max(dist, h[2] + 1e-3);
  if (dist < 1e-3) dist = 1;
  return { eye: [c[0], c[1], c[2] + dist], target: c, yfov: yfovDeg };
}

// The near plane breach takes for an explicit --camera eye=...,target=... (view.cpp, makeView with znear 0): a
// thousandth of the eye-target distance, at least 1e-3. Its far plane is at infinity; a finite one is needed here.
export function breachNear(eye, target) {
  const d = Math.hypot(target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]);
  return Math.max(1e-3, d * 1e-3);
}
