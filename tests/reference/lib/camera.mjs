// Cameras in breach's --camera syntax (src/breach/render/view.cpp, makeViewFromArgument):
// "auto", or "eye=x,y,z,target=x,y,z[,yfov=DEG]" (yfov 45 when left out).

// Parses an argument into 'auto' or { eye, target, yfov }; throws with the reason.
export function parseCamera(arg) {
  if (arg === 'auto') return 'auto';
  const m = /^eye=([^,]+),([^,]+),([^,]+),target=([^,]+),([^,]+),([^,]+)(?:,yfov=([^,]+))?$/.exec(arg);
  const nums = m ? m.slice(1).map((s) => (s === undefined ? undefined : Number(s))) : [];
  if (!m || nums.slice(0, 6).some((v) => !Number.isFinite(v)) || (nums[6] !== undefined && !Number.isFinite(nums[6])))
    throw new Error('--camera: expected auto or eye=x,y,z,target=x,y,z[,yfov=DEG]');
  return { eye: nums.slice(0, 3), target: nums.slice(3, 6), yfov: nums[6] ?? 45 };
}

// The argument breach-headless takes for a camera. JavaScript's shortest round-trip number text: breach's strtod
// reads back the same double.
export function formatCamera(c) {
  return `eye=${c.eye.join(',')},target=${c.target.join(',')},yfov=${c.yfov}`;
}

// "WxH" -> [w, h].
export function parseSize(arg) {
  const m = /^(\d+)x(\d+)$/.exec(arg || '');
  const size = m ? [Number(m[1]), Number(m[2])] : [];
  if (!m || size.some((v) => v < 1 || v > 8192)) throw new Error('--size: expected WxH, each 1..8192');
  return size;
}
