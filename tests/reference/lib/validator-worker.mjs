// One worker thread of lib/validator.mjs: validates the files it is sent with the Khronos glTF validator. A worker,
// because the validator can die outside its promise (a 20 000-deep JSON overflows its stack asynchronously) and
// can loop; the parent then ends this thread and starts another.
import { parentPort } from 'node:worker_threads';
import fs from 'node:fs';
import path from 'node:path';
import validator from 'gltf-validator';

const maxResourceBytes = 256 << 20;

// External resources: relative URIs to files beside the asset only (no scheme, nothing above its folder), regular
// files only (a FIFO would block, a directory or a 2^63-byte claim must fail). A refusal is reported by the
// validator as the resource's IO_ERROR, worded without this machine's paths.
function resourceReader(assetFile) {
  const folder = path.dirname(path.resolve(assetFile));
  return async (uri) => {
    if (/^[a-z][a-z0-9+.-]*:/i.test(uri)) throw new Error(`refused: ${uri} is not a relative URI`);
    const file = path.resolve(folder, decodeURIComponent(uri));
    if (!file.startsWith(folder + path.sep)) throw new Error(`refused: ${uri} is not inside the asset's folder`);
    let stat = null;
    try { stat = fs.statSync(file); } catch { throw new Error(`not found: ${uri}`); }
    if (!stat.isFile()) throw new Error(`refused: ${uri} is not a regular file`);
    if (stat.size > maxResourceBytes) throw new Error(`refused: ${uri} is larger than ${maxResourceBytes} bytes`);
    return new Uint8Array(fs.readFileSync(file));
  };
}

async function validate(file) {
  const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
    uri: path.basename(file), maxIssues: 0, writeTimestamp: false, externalResourceFunction: resourceReader(file),
  });
  const i = report.issues;
  // Most severe first (a stable sort keeps the validator's order within a severity): the first few messages a
  // caller prints are then the errors.
  const messages = i.messages.map((m) => ({ severity: m.severity, code: m.code, pointer: m.pointer, message: m.message }))
    .sort((a, b) => a.severity - b.severity);
  return { errors: i.numErrors, warnings: i.numWarnings, infos: i.numInfos, hints: i.numHints, messages };
}

parentPort.on('message', async (file) => {
  try {
    parentPort.postMessage({ file, ...(await validate(file)) });
  } catch (e) {
    // A rejected promise: the validator could not tell the format, or the file could not be read.
    parentPort.postMessage({ file, failed: String(e && e.message ? e.message : e) });
  }
});
