// SPDX-License-Identifier: Apache-2.0
// Runs the Khronos glTF-Validator (npm package gltf-validator, found through NODE_PATH) on
// one .glb file: prints every message, exits 0 when there is no error, 1 otherwise, 2 when the
// validator cannot be loaded or the file read.
// Usage: NODE_PATH=DIR/node_modules node validate_gltf.js FILE.glb
'use strict';
const fs = require('fs');

let validator;
try {
  validator = require('gltf-validator');
} catch (e) {
  console.error('cannot load gltf-validator: ' + e.message);
  process.exit(2);
}
const file = process.argv[2];
let bytes;
try {
  bytes = new Uint8Array(fs.readFileSync(file));
} catch (e) {
  console.error('cannot read ' + file + ': ' + e.message);
  process.exit(2);
}
validator.validateBytes(bytes, {uri: file, maxIssues: 0})
    .then((report) => {
      const issues = report.issues;
      for (const m of issues.messages) {
        const severity = ['error', 'warning', 'info', 'hint'][m.severity] || m.severity;
        console.log(severity + ': ' + m.code + ' ' + (m.pointer || '') + ': ' + m.message);
      }
      console.log(file + ': ' + issues.numErrors + ' errors, ' + issues.numWarnings +
                  ' warnings, ' + issues.numInfos + ' infos, ' + issues.numHints + ' hints');
      process.exit(issues.numErrors === 0 ? 0 : 1);
    })
    .catch((e) => {
      console.error('validator failed on ' + file + ': ' + e);
      process.exit(1);
    });
