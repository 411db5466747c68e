// Runs the repository's breach-headless (the asan build that scripts/test makes, unless BREACH_HEADLESS names
// another) with a timeout, and reports its exit code and the first line it wrote to stderr.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const repoRoot = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..', '..');
export const headlessPath = process.env.BREACH_HEADLESS || path.join(repoRoot, 'build/asan/src/headless/breach-headless');

export function checkHeadless() {
  if (!fs.existsSync(headlessPath)) throw new Error(`no ${headlessPath}: build it (scripts/test) or set BREACH_HEADLESS`);
}

// The sanitizer settings scripts/test runs the asan build with (a leak or UB report is an outcome worth seeing;
// Mesa's own exit-time allocations are suppressed), unless the caller's environment has its own.
const sanitizerEnv = {
  LSAN_OPTIONS: `suppressions=${path.join(repoRoot, 'tests/lsan.supp')}:print_suppressions=0`,
  ASAN_OPTIONS: 'detect_leaks=1:abort_on_error=0:quarantine_size_mb=32',
  UBSAN_OPTIONS: 'print_stacktrace=1:halt_on_error=1',
  LP_NUM_THREADS: '0', // llvmpipe draws on the calling thread: faster on 2 shared cores (scripts/test)
};

// Resolves to { code (exit status; null when killed), signal, timedOut, stderrFirst, stderr, seconds }.
export function runHeadless(args, timeoutSeconds = 60) {
  const env = { ...sanitizerEnv, ...process.env };
  return new Promise((resolve) => {
    const started = performance.now();
    const child = spawn(headlessPath, args, { env, stdio: ['ignore', 'ignore', 'pipe'] });
    let stderr = '';
    child.stderr.on('data', (d) => { if (stderr.length < 65536) stderr += d; });
    let timedOut = false;
    const timer = setTimeout(() => { timedOut = true; child.kill('SIGKILL'); }, timeoutSeconds * 1000);
    child.on('close', (code, signal) => {
      clearTimeout(timer);
      const first = stderr.split('\n').find((l) => l.trim() !== '') || '';
      resolve({ code, signal, timedOut, stderr, stderrFirst: first.trim(),
                seconds: (performance.now() - started) / 1000 });
    });
  });
}

// What a run said: its exit status ("0", "2", "timeout", "SIGSEGV"), its first stderr line, and where it failed
// after another first line, its first error (or sanitizer) line; the scene's path, which callers show already,
// taken out of both.
export function breachSays(r, scene) {
  const lines = r.stderr.split('\n').map((l) => l.trim().replaceAll(`${scene}: `, '')).filter(Boolean);
  const status = r.timedOut ? 'timeout' : r.code === null ? r.signal : String(r.code);
  const error = r.code !== 0 ? lines.find((l) => /^error:|AddressSanitizer|runtime error/.test(l)) : undefined;
  return { status, first: lines[0] || '', error: error && error !== lines[0] ? error : '' };
}
