// Khronos glTF-Validator on every GLB named on the command line: prints each file's counts and messages, exits 1
// when any file has an error or a warning. The validator (npm package gltf-validator) has no CLI of its own; its
// module directory comes from NODE_PATH (gltf_validator.sh installs it into the build tree).
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

async function main(files) {
  let bad = 0;
  for (const file of files) {
    const report = await validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {
      uri: path.basename(file),
      maxIssues: 100,
      // An external resource would be a bug here: a GLB holds its one buffer.
      externalResourceFunction: (uri) => Promise.reject(new Error('external resource ' + uri)),
    });
    const i = report.issues;
    console.log(`${file}: ${i.numErrors} errors, ${i.numWarnings} warnings, ${i.numInfos} infos, ${i.numHints} hints` +
                ` (validator ${report.validatorVersion})`);
    for (const m of i.messages) console.log(`  [${['error', 'warning', 'info', 'hint'][m.severity]}] ${m.code} ${m.pointer || ''}: ${m.message}`);
    if (i.numErrors > 0 || i.numWarnings > 0) bad++;
  }
  process.exit(bad ? 1 : 0);
}

main(process.argv.slice(2)).catch((e) => {
  console.error('validate_gltf.js: ' + e.message);
  process.exit(2);
});
