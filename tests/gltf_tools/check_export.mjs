// slerpviz export's glTF in the tools a pipeline uses (label tools): every file passes the
// Khronos glTF-Validator with no errors; three.js's AnimationMixer plays it and its rotation at
// every captured frame equals slerpviz's SLERP of the same keys (LINEAR), and equals the curve
// slerpviz reads back from the same file (import of export, LINEAR and CUBICSPLINE), to float
// precision. Exit 0 pass, 1 fail, 77 skipped (no node_modules: tests/gltf_tools/install.sh; in CI
// that is a failure).
// Run: node check_export.mjs SLERPVIZ MOTION.bvh SCRATCH_DIR NODE_MODULES
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

import { resolve } from 'node:path';
const [exe, motion, dir, modules] = process.argv.slice(2).map((a) => resolve(a));
if (!existsSync(join(modules, 'three')) || !existsSync(join(modules, 'gltf-validator'))) {
  console.log(`${process.env.CI ? 'FAIL' : 'skipped'}: no three or gltf-validator in ${modules} (run tests/gltf_tools/install.sh)`);
  process.exit(process.env.CI ? 1 : 77); // CI: a missing tool is a failure
}
// three's FileLoader (which fetches the data-URI buffer) reports progress with the browser's
// ProgressEvent, which node lacks.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) { super(type); Object.assign(this, init); }
};
const validator = createRequire(import.meta.url)(join(modules, 'gltf-validator'));
const THREE = await import(pathToFileURL(join(modules, 'three/build/three.module.js')));
const { GLTFLoader } = await import(pathToFileURL(join(modules, 'three/examples/jsm/loaders/GLTFLoader.js')));
mkdirSync(dir, { recursive: true });

const run = (args) => execFileSync(exe, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
let failures = 0;
const fail = (what) => { console.log('FAIL ' + what); failures++; };

// The frames slerpviz writes for one joint: its captured column (c) and the slerp column (s).
function sampled(file, joint, extra) {
  const rows = run(['sample', '--motion', file, '--joint', joint, '--method', 'slerp', '--out', '-', ...extra])
    .trim().split('\n').slice(1).map((l) => l.split(',').map(Number));
  return rows.map((r) => ({ t: r[1], c: [r[2], r[3], r[4], r[5]], s: [r[6], r[7], r[8], r[9]] }));
}
// The rotation angle between w,x,y,z and three's x,y,z,w, in radians (sign-blind).
function angle(wxyz, q) {
  const d = Math.abs(wxyz[0] * q.w + wxyz[1] * q.x + wxyz[2] * q.y + wxyz[3] * q.z) /
            Math.hypot(...wxyz) / Math.hypot(q.x, q.y, q.z, q.w);
  return 2 * Math.acos(Math.min(1, d));
}
function load(bytes) {
  const buf = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  return new Promise((ok, bad) => new GLTFLoader().parse(buf, '', ok, bad));
}

const report = JSON.parse(run(['report', '--motion', motion, '--every', '4', '--json']));
const joints = report.joints.map((j) => j.name);
const frameTime = report.frame_time;
for (const [name, method, args] of [['slerp.gltf', 'slerp', ['--tolerance', '0.5']],
                                     ['slerp.glb', 'slerp', ['--every', '4']],
                                     ['squad.gltf', 'squad', ['--every', '4']]]) {
  const out = join(dir, name);
  run(['export', '--motion', motion, '--method', method, '--out', out, ...args]);
  const bytes = readFileSync(out);
  const v = await validator.validateBytes(new Uint8Array(bytes), { uri: name });
  console.log(`${name}: glTF-Validator ${v.validatorVersion}: ${v.issues.numErrors} errors, ` +
              `${v.issues.numWarnings} warnings, ${v.issues.numInfos} infos`);
  if (v.issues.numErrors !== 0) fail(`${name}: ${JSON.stringify(v.issues.messages.slice(0, 3))}`);

  const gltf = await load(bytes);
  const mixer = new THREE.AnimationMixer(gltf.scene);
  // Played once and held at its end: looping (the default) would show frame 0 at the last frame.
  const action = mixer.clipAction(gltf.animations[0]);
  action.setLoop(THREE.LoopOnce);
  action.clampWhenFinished = true;
  action.play();
  let vsSlerp = 0, vsReadBack = 0, frames = 0;
  const tracks = [];
  for (const joint of joints) {
    const node = gltf.scene.getObjectByName(THREE.PropertyBinding.sanitizeNodeName(joint));
    if (!node) { fail(`${name}: three has no node ${joint}`); continue; }
    const original = sampled(motion, joint, args); // slerpviz's SLERP of the kept keys
    const back = sampled(out, joint, ['--rate', String(1 / frameTime), '--every', '1']); // the file, as slerpviz reads it
    if (back.length !== original.length) fail(`${name}: ${back.length} frames read back, ${original.length} captured`);
    tracks.push({ node, original, back });
  }
  // Time runs forward once (a finished LoopOnce action stays at its end).
  for (let f = 0; f < tracks[0].original.length; ++f) {
    mixer.setTime(tracks[0].original[f].t);
    for (const { node, original, back } of tracks) {
      if (method === 'slerp') vsSlerp = Math.max(vsSlerp, angle(original[f].s, node.quaternion));
      vsReadBack = Math.max(vsReadBack, angle(back[f].c, node.quaternion));
      ++frames;
    }
  }
  console.log(`${name}: three.js ${THREE.REVISION} at ${frames} joint-frames: ` +
              (method === 'slerp' ? `${vsSlerp.toExponential(2)} rad from slerpviz's SLERP, ` : '') +
              `${vsReadBack.toExponential(2)} rad from slerpviz's reading of the file`);
  // Float precision: keys and times are float32 (2^-24 relative); three interpolates in float32.
  if (vsSlerp > 1e-5) fail(`${name}: three.js is ${vsSlerp} rad from slerpviz's SLERP`);
  if (vsReadBack > 1e-5) fail(`${name}: three.js is ${vsReadBack} rad from slerpviz's reading`);
}
process.exit(failures ? 1 : 0);
