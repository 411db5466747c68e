// A static file server on 127.0.0.1 for the reference page: Chromium loads three.js, the decoders and the scene
// over http (module scripts, wasm and workers do not load from file:// pages). Nothing leaves the machine.
//   /ref/...  this folder (the page, node_modules/three)
//   /fs/...   the file system, read-only, so a scene's relative URIs (buffers, images) resolve beside it
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(path.dirname(fileURLToPath(import.meta.url)));

const types = {
  '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.json': 'application/json',
  '.wasm': 'application/wasm', '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg',
  '.webp': 'image/webp', '.ktx2': 'image/ktx2', '.gltf': 'model/gltf+json', '.glb': 'model/gltf-binary',
};

// The file a request path names, or null when it names none of the two roots.
function fileFor(urlPath) {
  const p = decodeURIComponent(urlPath);
  if (p.startsWith('/ref/')) return path.join(here, path.normalize(p.slice(4)));
  if (p.startsWith('/fs/')) return path.normalize(p.slice(3));
  return null;
}

// Only regular files are served: a FIFO or a directory named by a URI must fail the load, not hang it.
function serve(req, res) {
  const file = fileFor(new URL(req.url, 'http://localhost').pathname);
  let stat = null;
  try { stat = file && fs.statSync(file); } catch { stat = null; }
  if (!stat || !stat.isFile()) {
    res.writeHead(404).end();
    return;
  }
  res.writeHead(200, { 'Content-Type': types[path.extname(file).toLowerCase()] || 'application/octet-stream',
                       'Content-Length': stat.size, 'Cache-Control': 'no-store' });
  fs.createReadStream(file).pipe(res);
}

// Starts the server on a free port; resolves to { origin, close() }.
export function startServer() {
  const server = http.createServer(serve);
  return new Promise((resolve, reject) => {
    server.on('error', reject);
    server.listen(0, '127.0.0.1', () => {
      const { port } = server.address();
      resolve({ origin: `http://127.0.0.1:${port}`, close: () => new Promise((r) => server.close(r)) });
    });
  });
}

// The URL under which the page loads a file of this machine.
export function fsUrl(origin, file) {
  const abs = path.resolve(file);
  return origin + '/fs' + abs.split(path.sep).map(encodeURIComponent).join('/');
}
