// Runs the Khronos glTF-Validator (the pinned npm package beside this file) on each file given.
//   node validate.mjs FILE.glb|FILE.gltf ...
// Prints one line a file: "FILE: E errors, W warnings, I infos, H hints", then every error and
// warning (with --verbose, infos and hints too). Exit status: 0 when no file has an error or a
// warning, 1 when one has, 2 when a file cannot be read or is not glTF at all.
import { readFile } from 'node:fs/promises';
import path from 'node:path';
import validator from 'gltf-validator';

const args = process.argv.slice(2);
const verbose = args.includes('--verbose');
const files = args.filter((a) => a !== '--verbose');
if (files.length === 0) {
  console.error('usage: node validate.mjs [--verbose] FILE.glb|FILE.gltf ...');
  process.exit(2);
}

const kSeverity = ['error', 'warning', 'info', 'hint'];
let status = 0;
for (const file of files) {
  let report;
  try {
    const bytes = await readFile(file);
    report = await validator.validateBytes(new Uint8Array(bytes), {
      uri: path.basename(file),
      maxIssues: 0, // no limit
      externalResourceFunction: (uri) =>
        readFile(path.resolve(path.dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
    });
  } catch (error) {
    console.log(`${file}: cannot validate: ${error}`);
    status = Math.max(status, 2);
    continue;
  }
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints`);
  for (const m of i.messages) {
    if (m.severity <= 1 || verbose)
      console.log(`  ${kSeverity[m.severity]} ${m.code} at ${m.pointer ?? m.offset ?? '?'}: ${m.message}`);
  }
  if (i.numErrors > 0 || i.numWarnings > 0) status = Math.max(status, 1);
}
process.exit(status);
