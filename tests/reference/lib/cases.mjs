// Reads cases.txt: one comparison file a line, "FILE MODES [size=WxH] [bound=T] [allow=N] WHAT", # comments;
// ${ASSIMP} and ${GENERATED} expanded. Options left out take the command line's values.
import fs from 'node:fs';
import { parseSize } from './camera.mjs';

export const assimpModels = '/usr/share/assimp/models/glTF2';

// The key=value words after MODES, up to the first word that is not one.
function takeOptions(words) {
  const options = {};
  while (words.length && /^(size|bound|allow)=/.test(words[0])) {
    const [k, v] = words.shift().split('=');
    options[k] = k === 'size' ? parseSize(v) : Number(v);
    if (k !== 'size' && !(options[k] >= 0)) throw new Error(`${k}= needs a number >= 0`);
  }
  return options;
}

export function readCases(file, generatedDir) {
  const cases = [];
  for (const [n, raw] of fs.readFileSync(file, 'utf8').split('\n').entries()) {
    const line = raw.replace(/#.*/, '').trim();
    if (!line) continue;
    const words = line.split(/\s+/);
    if (words.length < 2) throw new Error(`${file}:${n + 1}: expected FILE MODES [options] WHAT`);
    const [file0, modes] = words.splice(0, 2);
    let options;
    try {
      options = takeOptions(words);
    } catch (e) {
      throw new Error(`${file}:${n + 1}: ${e.message}`);
    }
    const scene = file0.replaceAll('${ASSIMP}', assimpModels).replaceAll('${GENERATED}', generatedDir);
    cases.push({ scene, label: file0.replace(/^\$\{\w+\}\//, ''), modes: modes.split(','), ...options, what: words.join(' ') });
  }
  return cases;
}
