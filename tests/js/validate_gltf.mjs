// Validates glTF / GLB files with the Khronos glTF validator (npm gltf-validator) and fails on any
// error, warning, info or hint: usage `node validate_gltf.mjs FILE...`. Exit 0 when every file is
// clean, 1 when one is not (its messages printed), 77 when the validator is not installed (setup.sh).
import { readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.log('SKIP: npm gltf-validator is not installed in tests/js (run setup.sh)');
  process.exit(77);
}

let failed = false;
for (const file of process.argv.slice(2)) {
  const path = resolve(file);
  const bytes = new Uint8Array(readFileSync(path));
  const report = await validator.validateBytes(bytes, {
    uri: path,
    maxIssues: 0,
    externalResourceFunction: (uri) =>
      Promise.resolve(new Uint8Array(readFileSync(join(dirname(path), decodeURIComponent(uri))))),
  });
  const i = report.issues;
  const counts = `${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`;
  if (i.numErrors + i.numWarnings + i.numInfos + i.numHints > 0) {
    failed = true;
    console.log(`${file}: ${counts}`);
    for (const m of i.messages) console.log(`  ${m.code} (severity ${m.severity}) at ${m.pointer ?? ''}: ${m.message}`);
  } else {
    console.log(`${file}: clean (${counts}; ${report.info?.drawCallCount ?? '?'} draw calls)`);
  }
}
process.exit(failed ? 1 : 0);
