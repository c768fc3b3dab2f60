#!/usr/bin/env node
// Runs the Khronos glTF validator on each file given and prints one line per
// file: "FILE: N errors, N warnings, N infos", then every error and warning.
// Exit 0 when no file has errors, 1 when one has, 2 when the validator is
// missing (the tests skip then). The package is looked up in the project's
// .deps/node_modules (scripts/bootstrap installs it there), then on NODE_PATH.
'use strict';
const fs = require('fs');
const path = require('path');

let validator;
for (const candidate of [path.join(__dirname, '..', '..', '.deps', 'node_modules', 'gltf-validator'),
                         'gltf-validator']) {
  try {
    validator = require(candidate);
    break;
  } catch (e) {
    // try the next place
  }
}
if (!validator) {
  console.error('validate_gltf: the gltf-validator package is not installed (run scripts/bootstrap)');
  process.exit(2);
}

async function validate(file) {
  const bytes = new Uint8Array(fs.readFileSync(file));
  const report = await validator.validateBytes(bytes, {maxIssues: 1000, uri: path.basename(file)});
  const i = report.issues;
  console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos`);
  for (const m of i.messages) {
    if (m.severity <= 1) {  // 0 error, 1 warning
      console.log(`  ${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
    }
  }
  return i.numErrors;
}

(async () => {
  const files = process.argv.slice(2);
  if (files.length === 0) {
    console.error('usage: validate_gltf.js FILE.glb...');
    process.exit(2);
  }
  let errors = 0;
  for (const f of files) errors += await validate(f);
  process.exit(errors > 0 ? 1 : 0);
})().catch((e) => {
  console.error(`validate_gltf: ${e.message || e}`);
  process.exit(1);
});
