// node validate_gltf.mjs FILE.glb: the Khronos glTF validator's report on one file, as one JSON
// line ({"errors", "warnings", "infos", "hints", "messages": the first 20 errors and warnings}); exit 0
// when it found no error, 1 when it did, 2 when it could not run.
import { readFile } from 'node:fs/promises';
import validator from 'gltf-validator';

const file = process.argv[2];
if (!file) {
  console.error('usage: node validate_gltf.mjs FILE.glb');
  process.exit(2);
}
try {
  const report = await validator.validateBytes(new Uint8Array(await readFile(file)), {
    uri: file,
    maxIssues: 0,  // no limit: every error is counted
    externalResourceFunction: () => Promise.reject(new Error('animation.glb has no external resources')),
  });
  const issues = report.issues;
  console.log(JSON.stringify({
    errors: issues.numErrors, warnings: issues.numWarnings, infos: issues.numInfos, hints: issues.numHints,
    messages: issues.messages.filter((m) => m.severity <= 1).slice(0, 20)
      .map((m) => `${m.code} ${m.pointer ?? ''}: ${m.message}`),
  }));
  process.exit(issues.numErrors === 0 ? 0 : 1);
} catch (e) {
  console.error(`validate_gltf: ${e.message ?? e}`);
  process.exit(2);
}
