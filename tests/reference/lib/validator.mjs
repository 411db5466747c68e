// The Khronos glTF validator (npm gltf-validator) on one file at a time, in a worker thread that is replaced when
// the validator crashes or runs past the timeout (lib/validator-worker.mjs).
import { Worker } from 'node:worker_threads';

const workerUrl = new URL('./validator-worker.mjs', import.meta.url);

export const severities = ['error', 'warning', 'info', 'hint'];

// Returns { validate(file) -> Promise<result>, close() }. result: { errors, warnings, infos, hints, messages } or
// { failed: why } (the validator rejected the file, crashed or timed out).
export function openValidator(timeoutSeconds = 60) {
  let worker = null;
  const start = () => {
    worker = new Worker(workerUrl);
    worker.unref();
  };
  const validate = (file) => new Promise((resolve) => {
    if (!worker) start();
    const w = worker;
    // Named handlers, taken off one by one: Worker keeps listeners of its own (removeAllListeners would drop them).
    const onMessage = (m) => done(m);
    const onError = (e) => replace(`validator crashed: ${e && e.message ? e.message : e}`);
    const onExit = (code) => replace(`validator thread exited (${code})`);
    const done = (result) => {
      clearTimeout(timer);
      w.off('message', onMessage).off('error', onError).off('exit', onExit);
      resolve({ file, ...result });
    };
    const replace = (failed) => {
      done({ failed });
      w.terminate();
      worker = null;
    };
    const timer = setTimeout(() => replace(`timed out after ${timeoutSeconds} s`), timeoutSeconds * 1000);
    w.on('message', onMessage).on('error', onError).on('exit', onExit);
    w.postMessage(file);
  });
  return { validate, close: () => worker && worker.terminate() };
}

// "error CODE (pointer): message" for a report message.
export function formatMessage(m) {
  return `${severities[m.severity] || m.severity} ${m.code}${m.pointer ? ` (${m.pointer})` : ''}: ${m.message}`;
}
