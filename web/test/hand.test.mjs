// The page's hand against the BVH export (issue 27, must-hold 4). Known poses
// go to the page (glovectl view --from json, both hands at once, each its own
// poses) and through glovectl record --bvh; three.js's BVHLoader reads the BVH.
// From the page, window.__handState gives what its bones say (angles measured
// from the bones' world matrices, joint positions), never the numbers sent.
// Checked, every pose, both hands:
//   - angles: each of the 15 flexions the bones show equals the BVH
//     skeleton's, measured the same way (the turn from the parent bone to the
//     bone about the parent's X axis), within ANGLE_TOL degrees;
//   - pose: in the hand's own frame (across the knuckles little -> index,
//     along wrist -> middle knuckle, and their normal) each finger's curl (its
//     last segment's direction along the fingers and across the palm) is the
//     BVH's within DIR_TOL degrees (the mesh's palm arches and its bones have
//     other lengths; a finger bent the wrong way or a mirrored hand is tens of
//     degrees off); the left hand is the BVH's right hand mirrored;
//   - the thumb is where a thumb is: beside the index, nearer the wrist than
//     the finger knuckles, in the page's hand as in the BVH.
// The same comparison against a BVH of wrong poses (index and middle swapped,
// one joint's sign flipped) must fail: the check can tell them apart.
//   node web/test/hand.test.mjs BUILD_DIR [OUT_DIR]   (scripts/ci.d/40-web.sh)
import { spawnSync } from 'node:child_process';
import { mkdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import * as THREE from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';
import { JOINTS, launch, start, stop, until, waitListening, checker, poseLine } from './support.mjs';

const ANGLE_TOL = 0.1;  // degrees: float32 bones, angles sent with 2 decimals
const DIR_TOL = 12;     // degrees: the mesh's palm arches, its metacarpals tilt (measured: 8.3)
const build = path.resolve(process.argv[2] ?? 'build/sim-release');
const out = path.resolve(process.argv[3] ?? path.join(build, 'web-test'));
mkdirSync(out, { recursive: true });
const glovectl = path.join(build, 'host_tools/glovectl/glovectl');
const port = Number(process.env.WEB_TEST_PORT ?? 18075) + 1;
const { check, failures } = checker();

// Poses: every joint a different angle in each pose (a swap shows), negative
// ones (hyperextension) too, up to a fist.
const POSES = [JOINTS.map(() => 0)];
for (let p = 1; p < 8; ++p) POSES.push(JOINTS.map((_, j) => ((j * 37 + p * 53) % 101) - 10));
POSES.push([40, 50, 60, 85, 100, 70, 85, 100, 70, 85, 100, 70, 85, 100, 70]);
const LEFT_SHIFT = 3;  // the left hand shows pose (p + 3) % n: each hand its own frames

// The BVH of a list of poses, read by three.js's BVHLoader: per frame, the
// skeleton posed and measured.
function bvhOf(poses, name) {
  const file = path.join(out, `${name}.bvh`);
  const input = poses.map((a, i) => JSON.stringify({ seq: i, angles: a, ratios: [1] })).join('\n') + '\n';
  const r = spawnSync(glovectl, ['record', '--from', 'json', '-', '--out', path.join(out, `${name}.csv`),
    '--bvh', file], { input, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`glovectl record: ${r.stderr}`);
  const { skeleton, clip } = new BVHLoader().parse(readFileSync(file, 'utf8'));
  const bone = (n) => skeleton.bones.find((b) => b.name === n);
  const root = skeleton.bones[0];
  return poses.map((_, f) => {
    for (const t of clip.tracks) {
      const [n, prop] = t.name.split('.');
      const b = bone(n);
      if (prop === 'quaternion') b.quaternion.fromArray(t.values, 4 * f);
      else b.position.fromArray(t.values, 3 * f);
    }
    root.updateMatrixWorld(true);
    const at = (b) => new THREE.Vector3().setFromMatrixPosition(b.matrixWorld);
    // Chains as the page gives them: the knuckle joint, the next two, the end site.
    const chains = [0, 1, 2, 3, 4].map((c) => {
      const js = JOINTS.slice(3 * c, 3 * c + 3).map(bone);
      return [...js, js[2].children[0]].map(at);
    });
    const xOf = (b) => new THREE.Vector3().setFromMatrixColumn(b.matrixWorld, 0).normalize();
    const up = new THREE.Vector3(0, 1, 0).applyQuaternion(root.quaternion);
    const joints = JOINTS.map((j, i) => {
      const c = Math.floor(i / 3), k = i % 3;
      const parentDir = k === 0 ? up : chains[c][k].clone().sub(chains[c][k - 1]);
      const axis = xOf(k === 0 ? root : bone(JOINTS[i - 1]));
      // Flexion is a positive turn about X here (the fingers curl to +Z).
      return signedTurn(axis, parentDir, chains[c][k + 1].clone().sub(chains[c][k]));
    });
    return { joints, points: { wrist: at(root), chains, fingerStart: 0 } };
  });
}

function signedTurn(axis, u, w) {
  const a = u.clone().projectOnPlane(axis).normalize(), b = w.clone().projectOnPlane(axis).normalize();
  return Math.atan2(axis.dot(a.clone().cross(b)), a.dot(b)) * 180 / Math.PI;
}

// The hand's frame and, in it, each finger's last segment and the thumb's
// knuckle. chains: per finger the joint positions from the knuckle the glove
// measures (a page chain starts at the metacarpal: fingerStart 1).
function handFrame(p, fingerStart) {
  const V = (a) => (a instanceof THREE.Vector3 ? a.clone() : new THREE.Vector3().fromArray(a));
  // The thumb's first joint (its CMC: the page's metacarpal, the BVH's thumb_cmc)
  // stays where it is whatever the pose.
  const knuckle = (c) => V(p.chains[c][c === 0 ? 0 : fingerStart]);
  const ex = knuckle(1).sub(knuckle(4)).normalize();                      // little -> index
  const ey = knuckle(2).sub(V(p.wrist)).projectOnPlane(ex).normalize();   // wrist -> middle
  const ez = ex.clone().cross(ey);
  const inFrame = (d) => new THREE.Vector3(d.dot(ex), d.dot(ey), d.dot(ez));
  // A finger's curl: its last segment's direction in the plane along the
  // fingers and across the palm (ey, ez), from straight (0) towards the palm
  // side (ez) of a right hand. Sideways (splay, and the fingers' convergence as
  // they curl, which the glove does not measure) is left out.
  const curl = (c) => {
    const ch = p.chains[c];
    const d = inFrame(V(ch[ch.length - 1]).sub(V(ch[ch.length - 2])));
    return Math.atan2(d.z, d.y) * 180 / Math.PI;
  };
  return { curls: [1, 2, 3, 4].map(curl), thumb: inFrame(knuckle(0).sub(knuckle(2))) };
}

// Page state against a BVH frame: worst angle difference, worst segment
// direction difference, whether the thumb is beside the index below the knuckles.
function compare(state, bvhFrame, side) {
  const worstAngle = Math.max(...state.joints.map((a, j) => Math.abs(a - bvhFrame.joints[j])));
  const page = handFrame(state.points, 1), bvh = handFrame(bvhFrame.points, 0);
  // A left hand is a right one mirrored: its palm is on the other side of ez.
  const sign = side === 'left' ? -1 : 1;
  const wrap = (a) => Math.abs(((a + 540) % 360) - 180);
  const worstDir = Math.max(...page.curls.map((c, i) => wrap(c - sign * bvh.curls[i])));
  const thumbOk = (t) => t.x > 0 && t.y < 0;
  if (process.env.HAND_DEBUG) console.log(side, page.curls.map((c, i) => `${c.toFixed(1)}/${(sign * bvh.curls[i]).toFixed(1)}`).join(' '), page.thumb.toArray().map((x) => x.toFixed(3)), bvh.thumb.toArray().map((x) => x.toFixed(2)));
  return { worstAngle, worstDir, thumb: thumbOk(page.thumb) && thumbOk(bvh.thumb) };
}

const truth = bvhOf(POSES, 'poses');
const swapped = bvhOf(POSES.map((a) => [...a.slice(0, 3), ...a.slice(6, 9), ...a.slice(3, 6), ...a.slice(9)]), 'swapped');
const flipped = bvhOf(POSES.map((a) => a.map((x, j) => (j === 7 ? -x : x))), 'flipped');

const browser = await launch();
const view = start(glovectl, ['view', '--from', 'json', '-', '--listen', `127.0.0.1:${port}`]);
try {
  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  check(await waitListening(view), 'glovectl view serves the page');
  await page.goto(`http://127.0.0.1:${port}/`, { waitUntil: 'domcontentloaded', timeout: 90000 });
  check(await until(page, () => window.glovebridge && window.glovebridge.metas > 0, 60000), 'the page connects');
  let worst = { angle: 0, dir: 0 }, thumbs = true, wrongCaught = 0, wrongTried = 0, shown = 0;
  for (let p = 0; p < POSES.length; ++p) {
    const seq = 1000 + p, lp = (p + LEFT_SHIFT) % POSES.length;
    view.stdin.write(poseLine(seq, POSES[p], 'right') + poseLine(seq, POSES[lp], 'left'));
    const ok = await until(page, (s) => {
      const h = window.__handState;
      return ['left', 'right'].every((n) => h[n] && h[n].seq === s && h[n].joints);
    }, 30000, seq);
    if (!ok) { check(false, `pose ${p} reaches both hands`); continue; }
    ++shown;
    const st = await page.evaluate(() => window.__handState);
    check(st.right.side === 'right' && st.left.side === 'left', `pose ${p}: each hand its own model`);
    for (const [name, f] of [['right', p], ['left', lp]]) {
      const c = compare(st[name], truth[f], name);
      worst = { angle: Math.max(worst.angle, c.worstAngle), dir: Math.max(worst.dir, c.worstDir) };
      thumbs &&= c.thumb;
      // Wherever the wrong poses differ from the true one (not for the open
      // hand, whose zeros a swap or a sign leaves alone), the check must fail.
      for (const wrong of [swapped[f], flipped[f]]) {
        if (Math.max(...wrong.joints.map((a, j) => Math.abs(a - truth[f].joints[j]))) < 1) continue;
        const w = compare(st[name], wrong, name);
        ++wrongTried;
        if (w.worstAngle > ANGLE_TOL || w.worstDir > DIR_TOL || !w.thumb) ++wrongCaught;
      }
      // The other side's hand (the BVH taken mirrored), where the pose is not
      // flat (a flat hand is its own mirror image in the hand's frame).
      const other = name === 'right' ? 'left' : 'right';
      if (!POSES[f].every((a) => a === 0)) {
        ++wrongTried;
        if (compare(st[name], truth[f], other).worstDir > DIR_TOL) ++wrongCaught;
      }
    }
    if (p === POSES.length - 1) await page.screenshot({ path: path.join(out, 'hands-fist.png') });
  }
  console.log(`     ${shown} poses x 2 hands: worst angle difference ${worst.angle.toFixed(4)} degrees,` +
    ` worst last-segment direction ${worst.dir.toFixed(1)} degrees`);
  check(shown === POSES.length && worst.angle <= ANGLE_TOL,
    `the bones' 15 angles equal the BVH export's within ${ANGLE_TOL} degrees, both hands`);
  check(shown === POSES.length && worst.dir <= DIR_TOL,
    `each finger points where the BVH's does within ${DIR_TOL} degrees (the same pose), the left mirrored`);
  check(thumbs, 'the thumb is beside the index, below the knuckles, in both');
  console.log(`     wrong poses told apart: ${wrongCaught} of ${wrongTried}`);
  check(wrongTried >= 40 && wrongCaught === wrongTried,
    'the same check fails against swapped fingers, a flipped sign, the other hand');
  check(errors.length === 0, `no page error (${errors.join(' | ')})`);
} finally {
  view.stdin.end();
  await stop(view);
  await browser.close();
}
console.log(failures() ? `hand test: ${failures()} failed` : 'hand test: all passed');
process.exit(failures() ? 1 : 0);
