// glovectl record --bvh read by three.js's own BVHLoader in Node: the file
// parses, has the hand skeleton with the 15 joints, the frame time is the
// glove's rate, and every joint's rotation in every frame equals the recorded
// angle within 0.01 degrees. Run by scripts/ci.d/40-web.sh:
//   node web/test/bvh.test.mjs BUILD_DIR
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

const build = path.resolve(process.argv[2] ?? 'build/sim-release');
const glovectl = path.join(build, 'host_tools/glovectl/glovectl');
const JOINTS = ['thumb_cmc', 'thumb_mcp', 'thumb_ip', 'index_mcp', 'index_pip', 'index_dip',
  'middle_mcp', 'middle_pip', 'middle_dip', 'ring_mcp', 'ring_pip', 'ring_dip', 'little_mcp',
  'little_pip', 'little_dip'];
let failures = 0;
const check = (ok, what) => { console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`); if (!ok) failures++; };

// 200 frames of known angles: every joint its own sweep, negative ones too.
const frames = [];
for (let i = 0; i < 200; ++i)
  frames.push(JOINTS.map((_, j) => Math.round(100 * (-20 + 110 * Math.abs(Math.sin(0.03 * i + 0.4 * j)))) / 100));
const input = frames.map((a, i) => JSON.stringify({ seq: i, angles: a, ratios: [1] })).join('\n') + '\n';

const dir = mkdtempSync(path.join(os.tmpdir(), 'gb-bvh-'));
try {
  const csv = path.join(dir, 'r.csv'), bvh = path.join(dir, 'r.bvh');
  const r = spawnSync(glovectl, ['record', '--from', 'json', '-', '--out', csv, '--bvh', bvh, '--rate', '75'],
    { input, encoding: 'utf8' });
  check(r.status === 0, `glovectl record exits 0 (${r.stderr.trim()})`);
  const result = new BVHLoader().parse(readFileSync(bvh, 'utf8'));
  const names = result.skeleton.bones.map((b) => b.name);
  check(JOINTS.every((j) => names.includes(j)), 'the skeleton has the 15 joints');
  const clip = result.clip;
  let worst = 0, count = 0, timeOk = true;
  for (const j of JOINTS) {
    const track = clip.tracks.find((t) => t.name === `${j}.quaternion`);
    if (!track) { check(false, `track ${j}.quaternion`); continue; }
    if (track.times.length !== frames.length) timeOk = false;
    for (let f = 0; f < track.times.length; ++f) {
      if (Math.abs(track.times[f] - f / 75) > 1e-6) timeOk = false;
      const [x, y, z, w] = track.values.slice(4 * f, 4 * f + 4);
      const deg = (2 * Math.atan2(x, w) * 180) / Math.PI;  // a turn about X only
      const err = Math.max(Math.abs(deg - frames[f][JOINTS.indexOf(j)]), Math.abs(y) * 360, Math.abs(z) * 360);
      worst = Math.max(worst, err);
      count++;
    }
  }
  check(timeOk, `200 frames, 1/75 s apart`);
  console.log(`     ${count} rotations, worst difference from the recorded angle ${worst.toFixed(5)} degrees`);
  check(count === 15 * 200 && worst <= 0.01, 'BVHLoader rotations equal the recorded angles within 0.01 degrees');
} finally {
  rmSync(dir, { recursive: true, force: true });
}
console.log(failures ? `bvh test: ${failures} failed` : 'bvh test: all passed');
process.exit(failures ? 1 : 0);
