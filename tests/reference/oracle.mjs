#!/usr/bin/env node
// oracle.mjs [--out results/validator-oracle.md] [--timeout 60] [FILE...]: the Khronos glTF validator as an oracle
// for breach's importer. For each file (default: every .gltf/.glb of tests/corpus/ and of assimp-testmodels'
// glTF2 folder), the validator's verdict beside what breach-headless does with it
// (`--size 64x64 --frames 1 --quiet`, one run at a time, each with a timeout), and a table of the two.
// The classes: both accept, both refuse, breach refuses a validator-clean file, breach renders a file with
// validator errors (not always wrong: breach repairs some, e.g. generated normals), validator failed.
// Exit: 0 when the table was written; 1 when it could not be (no breach-headless, a file list that cannot be read).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { parseArgs } from 'node:util';
import { openValidator, formatMessage } from './lib/validator.mjs';
import { runHeadless, checkHeadless, breachSays, repoRoot } from './lib/breach.mjs';
import { assimpModels } from './lib/cases.mjs';

const here = path.dirname(new URL(import.meta.url).pathname);

// Every .gltf and .glb below dir, sorted.
function sceneFiles(dir) {
  if (!fs.existsSync(dir)) return [];
  return fs.readdirSync(dir, { recursive: true }).filter((f) => /\.(gltf|glb)$/i.test(f)).sort()
    .map((f) => path.join(dir, f)).filter((f) => fs.statSync(f).isFile());
}

// The file as the table shows it: relative to the repository, or to assimp-testmodels' glTF2 folder.
function label(file) {
  if (file.startsWith(assimpModels + '/')) return 'assimp: ' + file.slice(assimpModels.length + 1);
  return path.relative(repoRoot, file);
}

function classify(v, b) {
  if (v.failed) return 'validator failed';
  const accepted = b.code === 0;
  if (v.errors === 0) return accepted ? 'both accept' : 'breach refuses a clean file';
  return accepted ? 'breach renders an invalid file' : 'both refuse';
}

// tests/corpus's files are built on one triangle whose POSITION accessor has no min/max, an error to the
// validator; the summary counts the files with no other error apart, since for them that error says nothing of
// the defect the file was made for.
const baseTriangleError = 'MESH_PRIMITIVE_POSITION_ACCESSOR_WITHOUT_BOUNDS';

// The validator's verdict for the table: counts, its distinct error codes, and its first error (else warning)
// that is not the base triangle's.
function validatorSays(v) {
  if (v.failed) return { counts: 'failed', codes: '', first: v.failed, onlyBase: false };
  const codes = [...new Set(v.messages.filter((m) => m.severity === 0).map((m) => m.code))];
  const notBase = v.messages.filter((m) => m.code !== baseTriangleError);
  const first = notBase.find((m) => m.severity === 0) || notBase.find((m) => m.severity === 1);
  return { counts: `${v.errors} / ${v.warnings}`, codes: codes.join(', '), first: first ? formatMessage(first) : '',
           onlyBase: codes.length === 1 && codes[0] === baseTriangleError };
}

// The files whose only validator error is the base triangle's: clean by every other rule of the validator.
function baseOnlySummary(rows) {
  const base = rows.filter((r) => r.validator.onlyBase);
  const refused = base.filter((r) => r.breach.status !== '0');
  return [`${base.length} files have no validator error but ${baseTriangleError} (tests/corpus's base triangle): ` +
          `the validator sees nothing else wrong in them. breach refuses ${refused.length} of them` +
          (refused.length ? ` (${refused.map((r) => path.basename(r.file)).join(', ')})` : '') +
          ` and renders ${base.length - refused.length}.`];
}

function markdown(rows, seconds) {
  const count = (c) => rows.filter((r) => r.cls === c).length;
  const classes = ['both accept', 'both refuse', 'breach refuses a clean file', 'breach renders an invalid file', 'validator failed'];
  const cell = (s) => String(s).replaceAll('|', '\\|').replaceAll('\n', ' ');
  const out = [
    '# glTF validator as an oracle for breach-headless', '',
    'Written by `tests/reference/oracle.mjs` (`tests/reference/run --oracle`). Validator: Khronos glTF-Validator ' +
    `(npm gltf-validator ${JSON.parse(fs.readFileSync(path.join(here, 'node_modules/gltf-validator/package.json'), 'utf8')).version}); ` +
    'breach: `build/asan/src/headless/breach-headless --scene FILE --size 64x64 --frames 1 --quiet --out TMP.png`, ' +
    `60 s timeout, one at a time. ${rows.length} files in ${seconds.toFixed(0)} s.`, '',
    '"clean": no validator errors (warnings, infos and hints allowed). "validator: first" is its first error, else ' +
    `its first warning, leaving out ${baseTriangleError}. "breach: first stderr line" is the first line it wrote; ` +
    'where it then failed with another line, that error follows after "…".', '',
    '| class | files |', '|---|---|', ...classes.map((c) => `| ${c} | ${count(c)} |`), '',
    ...baseOnlySummary(rows), '',
    '| file | validator errors / warnings | validator error codes | validator: first | breach exit | breach: first stderr line | class |',
    '|---|---|---|---|---|---|---|',
  ];
  for (const r of rows) {
    const said = r.breach.first + (r.breach.error ? ` … ${r.breach.error}` : '');
    const cells = [r.file, r.validator.counts, r.validator.codes, r.validator.first, r.breach.status, said, r.cls];
    out.push(`| ${cells.map(cell).join(' | ')} |`);
  }
  return out.join('\n') + '\n';
}

async function main() {
  const { values, positionals } = parseArgs({ allowPositionals: true, options: {
    out: { type: 'string', default: path.join(here, 'results/validator-oracle.md') },
    timeout: { type: 'string', default: '60' } } });
  checkHeadless();
  const files = positionals.length ? positionals : [...sceneFiles(path.join(repoRoot, 'tests/corpus')), ...sceneFiles(assimpModels)];
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'breach-oracle-'));
  const validator = openValidator(Number(values.timeout));
  const started = performance.now();
  const rows = [];
  try {
    for (const file of files) {
      const v = await validator.validate(file);
      const b = await runHeadless(['--scene', file, '--size', '64x64', '--frames', '1', '--quiet',
                                   '--out', path.join(tmp, 'x.png')], Number(values.timeout));
      rows.push({ file: label(file), validator: validatorSays(v), breach: breachSays(b, file), cls: classify(v, b) });
      fs.rmSync(path.join(tmp, 'x.png'), { force: true });
    }
  } finally {
    validator.close();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
  fs.mkdirSync(path.dirname(values.out), { recursive: true });
  fs.writeFileSync(values.out, markdown(rows, (performance.now() - started) / 1000));
  const counts = {};
  for (const r of rows) counts[r.cls] = (counts[r.cls] || 0) + 1;
  console.log(`oracle: ${rows.length} files: ${Object.entries(counts).map(([k, n]) => `${n} ${k}`).join(', ')}; wrote ${values.out}`);
}

try {
  await main();
} catch (e) {
  console.error(`oracle: ${e.message}`);
  process.exitCode = 1;
}
