// The booted image's web view, from the host (tests/image/run.sh runs it while
// the guest waits): Debian's chromium through puppeteer-core (web/test/support.mjs)
// opens the bridge's page through the port qemu forwards from 127.0.0.1.
//   node tests/image/web.test.mjs URL TOKEN POSES_OUT [SHOTS_DIR]
// Checks: without the token the page is refused (401: the guest sees the host
// as 10.0.2.2, beyond its loopback); with it the page loads with no script
// error, connects, draws the hand from the frames (its bones set from the
// newest frame) and the frames move (sequence numbers rise, angles change);
// two screenshots of the hand, a second apart, differ (not blank, not frozen).
// The frames the page drew go to POSES_OUT as "SEQ A0 ... A14" (centidegrees,
// tests/vm/guest/poses.awk's form), which the guest compares with the bridge's
// own poses. Prints "web host: PASS|FAIL ..." last; exit status 1 on a failure.
import { writeFileSync } from 'node:fs';
import path from 'node:path';
import { checker, compareShots, launch, sleep, until } from '../../web/test/support.mjs';

const [url, token, posesOut, shots] = process.argv.slice(2);
if (!url || !token || !posesOut) {
  console.error('usage: web.test.mjs URL TOKEN POSES_OUT [SHOTS_DIR]');
  process.exit(2);
}
const { check, failures } = checker();
const errors = [];
const browser = await launch();
const cdeg = (v) => (v < 0 ? Math.trunc(v * 100 - 0.5) : Math.trunc(v * 100 + 0.5));
const samples = [];
try {
  const page = await browser.newPage();
  page.on('pageerror', (e) => errors.push(String(e)));
  // Generous bounds: the guest is emulated (TCG) and the machine is shared.
  const refused = await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  check(refused.status() === 401, `without the token the page is refused (${refused.status()})`);
  const opened = await page.goto(`${url}?token=${token}`, { waitUntil: 'load', timeout: 60000 });
  check(opened.status() === 200, `with the token the page loads (${opened.status()})`);
  const live = await until(page, () => {
    const s = window.glovebridge;
    const h = window.__handState && window.__handState.right;
    return s && s.metas > 0 && s.frames > 20 && h && h.joints && h.seq > 0;
  }, 90000);
  check(live, 'the page connects, receives frames and sets the hand\'s bones from them');
  const hand = await page.$('#hand canvas');
  const shot = async () => {
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    return hand.screenshot({ encoding: 'base64' });
  };
  // Twenty frames the page drew, about 150 ms apart (the simulated hand's
  // cycle is 3 s, so the angles change between them).
  const first = live ? await shot() : null;
  const firstPose = live ? await page.evaluate(() => window.glovebridge.last.a.slice()) : null;
  for (let i = 0; live && i < 20; ++i) {
    const f = await page.evaluate(() => {
      const l = window.glovebridge.last;
      return { seq: l.seq, a: l.a.slice(), drawn: window.__handState.right.seq };
    });
    if (!samples.length || samples[samples.length - 1].seq !== f.seq) samples.push(f);
    await sleep(150);
  }
  // The second picture once the pose is far from the first one's (the cycle
  // comes back to the same pose every 3 s).
  const apart = live && await until(page, (ref) => window.glovebridge.last.a.some((v, j) => Math.abs(v - ref[j]) > 30),
    20000, firstPose);
  // A picture is taken a while after its pose was read (two animation frames
  // and the capture, seconds under load), and the cycle brings the hand back
  // every 3 s, so one second picture may show a pose near the first's again:
  // take it again (bounded) until it differs. A blank or frozen hand never does.
  let second = null;
  let d = null;
  for (let tries = 0; apart && tries < 10; ++tries) {
    second = await shot();
    d = await compareShots(page, first, second);
    if (d.changed > 0.01 && d.mean > 1) break;
    await sleep(250);
  }
  const seqs = samples.map((s) => s.seq);
  check(samples.length >= 10 && seqs.every((s, k) => k === 0 || s > seqs[k - 1]),
    `the frames move on (${samples.length} distinct, seq ${seqs[0]} to ${seqs[seqs.length - 1]})`);
  const spread = samples.length ? Math.max(...samples[0].a.map((_, j) => {
    const v = samples.map((s) => s.a[j]);
    return Math.max(...v) - Math.min(...v);
  })) : 0;
  check(spread > 5, `the angles change with the bridge's poses (the widest joint moved ${spread.toFixed(1)} degrees)`);
  // The frame the hand's bones were last set from: it moves on with the stream
  // (how far it trails the newest frame depends on the host's load: SwiftShader).
  const drawn = samples.map((s) => s.drawn);
  check(new Set(drawn).size >= 3 && drawn.every((d, k) => d > 0 && d <= samples[k].seq && (k === 0 || d >= drawn[k - 1])),
    `the hand is drawn from the frames as they come (${new Set(drawn).size} frames drawn, trailing the newest by at most ${Math.max(...samples.map((s) => s.seq - s.drawn))})`);
  if (first && second) {
    if (shots) {
      writeFileSync(path.join(shots, 'image-web-1.png'), Buffer.from(first, 'base64'));
      writeFileSync(path.join(shots, 'image-web-2.png'), Buffer.from(second, 'base64'));
    }
    check(d.changed > 0.01 && d.mean > 1,
      `the hand's picture moves (${(100 * d.changed).toFixed(1)} % of its pixels changed, mean ${d.mean.toFixed(1)} levels)`);
  } else check(false, 'the hand\'s picture moves (no page, or the pose never moved 30 degrees from the first picture\'s)');
} catch (e) {
  check(false, `the page test ran to its end: ${e}`);
} finally {
  await browser.close();
}
check(errors.length === 0, `no script error on the page (${errors.slice(0, 2).join(' | ')})`);
writeFileSync(posesOut, samples.map((s) => `${s.seq % 65536} ${s.a.map(cdeg).join(' ')}\n`).join(''));
console.log(`web host: ${failures() ? `FAIL ${failures()} of the host's checks failed` : 'PASS page, hand, moving frames, 401 without the token'}`);
process.exit(failures() ? 1 : 0);
