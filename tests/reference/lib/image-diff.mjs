// Per-pixel comparison of two PNG frames of one size (RGB; alpha ignored, both are opaque).
// Two renderers rasterise edges differently (vertex snapping, tie rules), so besides the strict count it counts
// the pixels over the bound that the other image's 3x3 neighbourhood does not explain, either way (matchedNearby):
// a silhouette one pixel off is explained, a missing line or a wrong texture is not.
import fs from 'node:fs';
import { PNG } from 'pngjs';

function readPng(file) {
  return PNG.sync.read(fs.readFileSync(file));
}

// Largest channel difference between pixel i of a and pixel j of b. wrap: R and G are fract(u), fract(v) (the uv
// view), so 0 and 255 are neighbours: a UV of exactly 1.0 is 0 or 0.999 depending on the last bit of the
// interpolation.
function channelDiff(a, i, b, j, wrap) {
  const p = i * 4, q = j * 4;
  const d = (c) => {
    const x = Math.abs(a[p + c] - b[q + c]);
    return wrap && c < 2 ? Math.min(x, 255 - x) : x;
  };
  return Math.max(d(0), d(1), d(2));
}

// Whether pixel (x, y) of a lies, channel by channel, within bound of the range of b's 3x3 neighbourhood around
// (x, y): a value interpolated at a centre moved by a fraction of a pixel (SwiftShader snaps vertices to 1/16
// pixel, llvmpipe to 1/256) lies between its neighbours' values, an edge one pixel off matches its neighbour. A pixel
// that no neighbour comes near (a missing line or point, a wrong texel) does not.
function matchedNearby(a, b, w, h, x, y, bound, wrap) {
  const p = (y * w + x) * 4;
  for (let c = 0; c < 3; ++c) {
    if (wrap && c < 2 && (a[p + c] <= bound || a[p + c] >= 255 - bound)) continue; // at the wrap: any neighbour
    let lo = 255, hi = 0;
    for (let v = Math.max(0, y - 1); v <= Math.min(h - 1, y + 1); ++v) {
      for (let u = Math.max(0, x - 1); u <= Math.min(w - 1, x + 1); ++u) {
        const q = b[(v * w + u) * 4 + c];
        lo = Math.min(lo, q);
        hi = Math.max(hi, q);
      }
    }
    if (a[p + c] < lo - bound || a[p + c] > hi + bound) return false;
  }
  return true;
}

// The diff image: the reference in dim grey; over the bound but matched nearby in orange, unmatched in red (both
// brighter the larger the difference); within the bound but not equal in dark blue.
function paint(out, i, ref, d, bound, unmatched) {
  const grey = Math.round((ref[i * 4] + ref[i * 4 + 1] + ref[i * 4 + 2]) / 12);
  const level = Math.min(255, 128 + d * 4);
  const rgb = d === 0 ? [grey, grey, grey] : d <= bound ? [grey, grey, 96] : unmatched ? [level, 0, 0] : [level, level >> 1, 0];
  out.set([...rgb, 255], i * 4);
}

// reference, candidate: PNG paths. Returns { maxDiff, differing, over, unmatched, pixels } and writes diffFile.
// wrapUv: the frames are the uv view (channelDiff).
export function compareFiles(referenceFile, candidateFile, bound, diffFile, wrapUv = false) {
  const a = readPng(referenceFile), b = readPng(candidateFile);
  if (a.width !== b.width || a.height !== b.height)
    throw new Error(`size differs: ${a.width}x${a.height} vs ${b.width}x${b.height}`);
  const { width: w, height: h } = a;
  const diff = new PNG({ width: w, height: h });
  const r = { maxDiff: 0, differing: 0, over: 0, unmatched: 0, pixels: w * h };
  for (let y = 0; y < h; ++y) {
    for (let x = 0; x < w; ++x) {
      const i = y * w + x;
      const d = channelDiff(a.data, i, b.data, i, wrapUv);
      r.maxDiff = Math.max(r.maxDiff, d);
      if (d > 0) ++r.differing;
      let unmatched = false;
      if (d > bound) {
        ++r.over;
        unmatched = !matchedNearby(a.data, b.data, w, h, x, y, bound, wrapUv) ||
                    !matchedNearby(b.data, a.data, w, h, x, y, bound, wrapUv);
        if (unmatched) ++r.unmatched;
      }
      paint(diff.data, i, a.data, d, bound, unmatched);
    }
  }
  if (diffFile) fs.writeFileSync(diffFile, PNG.sync.write(diff));
  return r;
}
