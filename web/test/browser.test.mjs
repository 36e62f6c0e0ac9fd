// The web view in a real browser: Debian's chromium, headless, driven by
// puppeteer-core. Run by scripts/ci.d/40-web.sh (which bounds its time);
// by hand:
//   node web/test/browser.test.mjs BUILD_DIR [OUT_DIR]
// Checks (issue 13): the page loads with no console error; an open hand and a
// fist differ clearly in a screenshot of the hand's region; >= 90 % of a
// 75 Hz stream's frames reach the page over 10 s (frame numbers counted in the
// page); the page reconnects by itself after the server restarts; a two-glove
// board's hands are both drawn; on 0.0.0.0 the page needs the printed token.
import { spawnSync } from 'node:child_process';
import { mkdirSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { checker, compareShots as compare, launch, poseLine, sleep, start, stop, until,
  waitListening } from './support.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const top = path.resolve(here, '../..');
const build = path.resolve(process.argv[2] ?? path.join(top, 'build/sim-release'));
const out = path.resolve(process.argv[3] ?? path.join(build, 'web-test'));
mkdirSync(out, { recursive: true });
const glovebridge = path.join(build, 'firmware/bridge/glovebridge');
const glovectl = path.join(build, 'host_tools/glovectl/glovectl');
const port = Number(process.env.WEB_TEST_PORT ?? 18075);
const url = `http://127.0.0.1:${port}/`;

const { check, failures } = checker();
const OPEN = Array(15).fill(0);
const FIST = [40, 50, 60, 85, 100, 70, 85, 100, 70, 85, 100, 70, 85, 100, 70];

const browser = await launch();
// Console errors, tagged with the phase: while a server is down on purpose the
// browser logs its failed reconnection attempts (net::ERR_...), nothing else may appear.
const consoleErrors = [];
let phase = 'load';
const downWindow = () => phase.startsWith('down');
let page;
try {
  page = await browser.newPage();
  page.on('console', (m) => {
    if (m.type() !== 'error') return;
    const network = /net::ERR_|Failed to load resource/.test(m.text());
    if (!(network && downWindow())) consoleErrors.push(`[${phase}] ${m.text()}`);
  });
  page.on('pageerror', (e) => consoleErrors.push(`[${phase}] ${e}`));

  // 1. Open hand vs fist, streamed through glovectl view from its stdin.
  const view = start(glovectl, ['view', '--from', 'json', '-', '--listen', `127.0.0.1:${port}`]);
  check(await waitListening(view), 'glovectl view serves the page');
  // Generous bounds: the machine may be busy (SwiftShader draws on the CPU).
  await page.goto(url, { waitUntil: 'domcontentloaded', timeout: 90000 });
  check(await until(page, () => window.glovebridge && window.glovebridge.metas > 0, 60000),
    'the page connects and receives the meta event');
  const show = async (deg, seq0) => {
    for (let k = 0; k < 5; ++k) view.stdin.write(poseLine(seq0 + k, deg));
    return until(page, (s) => {
      const h = window.__handState.right;  // the model loaded, its bones set from the frame
      return window.glovebridge.last && window.glovebridge.last.seq === s && h && h.seq === s && h.joints;
    }, 20000, seq0 + 4);
  };
  const hand = await page.$('#hand canvas');
  const shot = async () => {
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    return hand.screenshot({ encoding: 'base64' });
  };
  check(await show(OPEN, 1), 'open hand frames reach the page');
  const open = await shot();
  check(await show(FIST, 100), 'fist frames reach the page');
  const fist = await shot();
  writeFileSync(path.join(out, 'open.png'), Buffer.from(open, 'base64'));
  writeFileSync(path.join(out, 'fist.png'), Buffer.from(fist, 'base64'));
  const d = await compare(page, open, fist);
  console.log(`     open vs fist: mean difference ${d.mean.toFixed(1)} levels, ${(100 * d.changed).toFixed(1)} % of pixels changed`);
  check(d.changed > 0.03 && d.mean > 3, 'open hand and fist differ clearly in the hand region');
  const same = await compare(page, fist, await shot());
  check(same.changed < 0.005, 'the same pose draws the same picture (the difference is the pose)');
  phase = 'down: glovectl view ends';
  view.stdin.end();
  await stop(view);

  // 1b. The HID output read back through glovectl view --from hid (glovectl hid's
  // decoder as the reader): the page shows the last report's pose.
  const emit = path.join(build, 'hal/outputs/glovebridge-emit');
  const hidFile = path.join(out, 'view-from-hid.bin');
  const sent = spawnSync(emit, ['--sink', `hid-file path=${hidFile}`, '--count', '40', '--rate', '2000',
    '--linger-ms', '0', '--json'], { encoding: 'utf8' });
  check(sent.status === 0, 'glovebridge-emit wrote HID reports');
  const lastSent = JSON.parse(sent.stdout.trim().split('\n').pop());
  const opensHid = await page.evaluate(() => window.glovebridge.opens);
  const fromHid = start(glovectl, ['view', '--from', 'hid', '--reader', `--file ${hidFile}`, '--hold',
    '--listen', `127.0.0.1:${port}`]);
  check(await waitListening(fromHid), 'glovectl view --from hid serves the page');
  const hidPose = await until(page, (o, s) => window.glovebridge.opens > o && window.glovebridge.last &&
    window.glovebridge.last.seq === s, 30000, opensHid, lastSent.seq);
  check(hidPose, `the page shows the last HID report's pose (seq ${lastSent.seq})`);
  phase = 'view --from hid';
  if (hidPose) {
    const a = await page.evaluate(() => window.glovebridge.last.a);
    const worst = Math.max(...a.map((v, k) => Math.abs(v - lastSent.angles[k])));
    console.log(`     view --from hid: worst angle difference ${worst.toFixed(3)} degrees`);
    check(worst <= 0.011, 'its angles are the sent ones within the HID report\'s 0.01 degrees');
  }
  phase = 'down: view --from hid ends';
  await stop(fromHid);

  // 2. The simulator at 75 Hz through glovebridge --view web: frames reaching the page.
  const args = ['--board', path.join(top, 'boards/sim.board'), '--view', 'web', '--listen',
    `127.0.0.1:${port}`];
  let bridge = start(glovebridge, args);
  check(await waitListening(bridge), 'glovebridge --view web serves the page');
  check(await until(page, () => window.glovebridge.opens >= 2 && window.glovebridge.frames > 5, 30000),
    'the page reconnects to the new server by itself');
  phase = 'stream';
  const first = await page.evaluate(() => window.glovebridge.seqs.length);
  const startSeq = await page.evaluate(() => window.glovebridge.last.seq);
  // 10 s of stream, measured in frame numbers: wait until 750 frame numbers have passed.
  const passed = await until(page, (s) => window.glovebridge.last.seq >= s + 750, 60000, startSeq);
  const got = await page.evaluate((n) => window.glovebridge.seqs.slice(n), first);
  const lastSeq = got.length ? got[got.length - 1] : startSeq;
  const span = lastSeq - startSeq;
  const inSpan = new Set(got.filter((s) => s > startSeq && s <= lastSeq)).size;
  const rate = span > 0 ? inSpan / span : 0;
  console.log(`     75 Hz stream: ${inSpan} of ${span} frames reached the page (${(100 * rate).toFixed(1)} %)`);
  check(passed && rate >= 0.9, '>= 90 % of a 75 Hz stream over 10 s reach the page');
  const rec = await page.evaluate(() => window.glovebridge.recognised);
  check(typeof rec === 'string' && rec.length > 0, `the page names the recognised motion (${rec})`);
  // The picture for the README: a moment where a motion stands out (not a check).
  await until(page, () => Math.max(...window.glovebridge.last.r) > 0.4, 15000);
  await page.screenshot({ path: path.join(out, 'page.png') });

  // 3. Restart the server: the page picks it up by itself.
  const [opensBefore, errorsBefore] = await page.evaluate(() => [window.glovebridge.opens, window.glovebridge.errors]);
  phase = 'down: restart';
  await stop(bridge);
  check(await until(page, (e) => window.glovebridge.errors > e, 20000, errorsBefore), 'the page notices the server is gone');
  const framesBefore = await page.evaluate(() => window.glovebridge.frames);
  bridge = start(glovebridge, args);
  check(await waitListening(bridge), 'glovebridge restarted');
  const flowing = await until(page, (o, f) => window.glovebridge.opens > o && window.glovebridge.frames > f + 20,
    30000, opensBefore, framesBefore);
  if (!flowing) {
    console.log('     before:', opensBefore, framesBefore, 'server:', await (await fetch(`${url}stats`)).text());
  }
  check(flowing, 'frames flow again after the restart without a reload');
  console.log('     page counters:', JSON.stringify(await page.evaluate(() => {
    const { frames, opens, errors, metas } = window.glovebridge;
    return { frames, opens, errors, metas };
  })));
  await stop(bridge);

  // 4. Two gloves (boards/sim-two-hands.board): both hands drawn, the left one
  // mirrored beside the right, each from its own frames.
  // The last server's stream was just cut: its error may come late.
  phase = 'down: two hands start';
  const [opensTwo, rightBefore] = await page.evaluate(
    () => [window.glovebridge.opens, window.glovebridge.handFrames.right ?? 0]);
  bridge = start(glovebridge, ['--board', path.join(top, 'boards/sim-two-hands.board'), '--view',
    'web', '--listen', `127.0.0.1:${port}`]);
  check(await waitListening(bridge), 'glovebridge --view web serves a two-glove board');
  const both = await until(page, (o, r) => {
    const s = window.glovebridge;
    return s.opens > o && s.hands.length === 2 && (s.handFrames.left ?? 0) > 50 &&
      (s.handFrames.right ?? 0) > r + 50;
  }, 30000, opensTwo, rightBefore);
  phase = 'two hands';
  const shown = await page.evaluate(() => {
    const c = document.querySelector('#hand2 canvas');
    return { hands: window.glovebridge.hands, frames: window.glovebridge.handFrames,
      second: c ? c.offsetWidth * c.offsetHeight : 0,
      otherHand: window.glovebridge.otherLast && window.glovebridge.otherLast.hand };
  });
  console.log('     two gloves:', JSON.stringify(shown));
  check(both && shown.second > 0 && shown.otherHand !== (await page.evaluate(() => window.glovebridge.last.hand)),
    'a two-glove board draws both hands, each from its own frames');
  // The README's picture (docs/web-view.png): both hands, the panels, the plot.
  const bottom = await page.evaluate(() => document.getElementById('plotbox').getBoundingClientRect().bottom);
  await page.screenshot({ path: path.join(out, 'two-hands.png'),
    clip: { x: 0, y: 0, width: 1280, height: Math.ceil(bottom) } });
  phase = 'down: two hands ends';
  await stop(bridge);

  // 5. Beyond loopback (issue 27): the bridge makes a token and prints the
  // addresses with it; without it the page is refused, through the printed
  // address the page, its scripts and its stream load (the cookie it sets).
  bridge = start(glovebridge, ['--board', path.join(top, 'boards/sim.board'), '--view', 'web',
    '--listen', `0.0.0.0:${port}`]);
  let token = null;
  for (let i = 0; i < 200 && !token && bridge.exitCode === null; ++i) {
    token = (bridge.stderrText.match(/127\.0\.0\.1:\d+\/\?token=([0-9a-f]{32})/) ?? [])[1] ?? null;
    await sleep(50);
  }
  check(token !== null && bridge.stderrText.includes('WARNING: the web view listens beyond this machine'),
    'on 0.0.0.0 the bridge warns and prints each address with a token');
  const guarded = await browser.newPage();
  const guardedErrors = [];
  guarded.on('pageerror', (e) => guardedErrors.push(String(e)));
  const refused = await guarded.goto(url, { waitUntil: 'load' });
  check(refused.status() === 401, `without the token the page is refused (${refused.status()})`);
  const opened = await guarded.goto(`${url}?token=${token}`, { waitUntil: 'load' });
  const live = await until(guarded, () => window.glovebridge && window.glovebridge.frames > 20, 30000);
  check(opened.status() === 200 && live && guardedErrors.length === 0,
    `through the printed address the page and its stream load (${opened.status()}, ${guardedErrors.join(' | ')})`);
  await guarded.close();
  await stop(bridge);
} finally {
  await browser.close();
}
check(consoleErrors.length === 0, `no console error (${consoleErrors.length}: ${consoleErrors.slice(0, 3).join(' | ')})`);
console.log(failures() ? `web test: ${failures()} failed` : 'web test: all passed');
process.exit(failures() ? 1 : 0);
