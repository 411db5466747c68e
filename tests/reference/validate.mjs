#!/usr/bin/env node
// validate.mjs [--messages N] [--json] FILE...: the Khronos glTF validator on each file; per file its error and
// warning counts and its first N (default 3) messages, most severe first. Exit: 0 whatever the files hold (a file
// the validator rejects or crashes on is reported as such); 1 on an internal failure (no file given, a path that
// is not a regular file).
import fs from 'node:fs';
import { parseArgs } from 'node:util';
import { openValidator, formatMessage } from './lib/validator.mjs';

function report(r, count) {
  if (r.failed) return `${r.file}: validator failed: ${r.failed}`;
  const lines = [`${r.file}: ${r.errors} errors, ${r.warnings} warnings, ${r.infos} infos, ${r.hints} hints`];
  for (const m of r.messages.slice(0, count)) lines.push(`  ${formatMessage(m)}`);
  return lines.join('\n');
}

async function main() {
  const { values, positionals } = parseArgs({ allowPositionals: true, options: {
    messages: { type: 'string', default: '3' }, json: { type: 'boolean', default: false } } });
  if (!positionals.length) throw new Error('usage: validate.mjs [--messages N] [--json] FILE...');
  for (const f of positionals) {
    if (!fs.statSync(f).isFile()) throw new Error(`${f}: not a regular file`);
  }
  const validator = openValidator();
  const results = [];
  try {
    for (const f of positionals) {
      const r = await validator.validate(f);
      results.push(r);
      if (!values.json) console.log(report(r, Number(values.messages)));
    }
  } finally {
    validator.close();
  }
  if (values.json) console.log(JSON.stringify(results, null, 1));
}

try {
  await main();
} catch (e) {
  console.error(`validate: ${e.message}`);
  process.exitCode = 1;
}
