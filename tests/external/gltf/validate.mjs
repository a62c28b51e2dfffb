// Validates glTF 2.0 files with the Khronos glTF validator (npm gltf-validator).
// Usage: node validate.mjs FILE.gltf|FILE.glb...
// Prints one line per file (errors, warnings, infos, hints); prints every error in full;
// exits 1 if any file has an error or cannot be read, 0 otherwise.
import fs from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node validate.mjs FILE.gltf|FILE.glb...');
  process.exit(2);
}

let failed = 0;
for (const file of files) {
  try {
    const bytes = new Uint8Array(await fs.readFile(file));
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 0,
      externalResourceFunction: async (uri) =>
        new Uint8Array(await fs.readFile(path.join(path.dirname(file), decodeURIComponent(uri)))),
    });
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
    for (const m of i.messages) {
      if (m.severity === 0) console.log(`  error ${m.code} at ${m.pointer ?? m.offset}: ${m.message}`);
      else if (m.severity === 1) console.log(`  warning ${m.code} at ${m.pointer ?? m.offset}: ${m.message}`);
    }
    if (i.numErrors > 0) ++failed;
  } catch (error) {
    console.log(`${file}: cannot be validated: ${error.message ?? error}`);
    ++failed;
  }
}
if (failed > 0) {
  console.log(`${failed} of ${files.length} files have errors`);
  process.exit(1);
}
console.log(`all ${files.length} files valid`);
