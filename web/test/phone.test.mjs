// The page on a phone (issue 27, must-hold 4): chromium's mobile emulation
// (puppeteer's iPhone 12 profile: 390 x 844 CSS px, touch, a phone's user
// agent) on the simulator's two-glove board. Checked: nothing is wider than
// the screen (no horizontal scroll), both hands' canvases are on the screen
// and of a usable size, and a one-finger drag on a hand (touch events through
// the DevTools protocol) turns the view: its picture changes while the pose
// it shows stays the same. Leaves phone.png in OUT_DIR.
//   node web/test/phone.test.mjs BUILD_DIR [OUT_DIR]   (scripts/ci.d/40-web.sh)
import { mkdirSync } from 'node:fs';
import path from 'node:path';
import { KnownDevices } from 'puppeteer-core';
import { checker, compareShots, launch, start, stop, until, waitListening } from './support.mjs';

const top = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
const build = path.resolve(process.argv[2] ?? path.join(top, 'build/sim-release'));
const out = path.resolve(process.argv[3] ?? path.join(build, 'web-test'));
mkdirSync(out, { recursive: true });
const port = Number(process.env.WEB_TEST_PORT ?? 18075) + 2;
const { check, failures } = checker();

const browser = await launch(390, 844);
const bridge = start(path.join(build, 'firmware/bridge/glovebridge'), ['--board',
  path.join(top, 'boards/sim-two-hands.board'), '--view', 'web', '--listen', `127.0.0.1:${port}`]);
try {
  const page = await browser.newPage();
  await page.emulate(KnownDevices['iPhone 12']);
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  check(await waitListening(bridge), 'glovebridge serves a two-glove board');
  await page.goto(`http://127.0.0.1:${port}/`, { waitUntil: 'domcontentloaded', timeout: 90000 });
  const both = await until(page, () => {
    const h = window.__handState;
    return h && h.left && h.right && h.left.joints && h.right.joints;
  }, 60000);
  check(both, 'both hands are drawn');
  const layout = await page.evaluate(() => {
    const box = (s) => { const r = document.querySelector(s).getBoundingClientRect(); return { l: r.left, r: r.right, w: r.width, h: r.height }; };
    return { inner: window.innerWidth, scroll: document.documentElement.scrollWidth,
      body: document.body.scrollWidth, a: box('#hand canvas'), b: box('#hand2 canvas'),
      touch: navigator.maxTouchPoints };
  });
  console.log('     layout:', JSON.stringify(layout));
  check(layout.inner === 390 && layout.touch > 0, 'the emulated phone: 390 CSS px wide, touch');
  check(layout.scroll <= layout.inner && layout.body <= layout.inner, 'no horizontal overflow at 390 px');
  const fits = (c) => c.l >= 0 && c.r <= layout.inner && c.w >= 300 && c.h >= 200;
  check(fits(layout.a) && fits(layout.b), 'both hands\' canvases are on the screen, at least 300 x 200 px');
  await page.screenshot({ path: path.join(out, 'phone.png') });

  // A drag across the first hand: its view turns. The simulator moves the
  // hand meanwhile, so the frames are held: the bridge is stopped first
  // (the page keeps its last pose), then the same pose is shot before and after.
  await stop(bridge);
  // Down, and every frame it got drawn.
  await until(page, () => document.getElementById('conn').className === 'off' &&
    window.__handState[window.glovebridge.hands[0]].seq === window.glovebridge.last.seq, 20000);
  const canvas = await page.$('#hand canvas');
  const seq = await page.evaluate(() => window.__handState[window.glovebridge.hands[0]].seq);
  const before = await canvas.screenshot({ encoding: 'base64' });
  const r = layout.a, y = r.h / 2 + (await canvas.boundingBox()).y;
  await page.touchscreen.touchStart(r.l + r.w * 0.3, y);
  for (let k = 1; k <= 10; ++k) await page.touchscreen.touchMove(r.l + r.w * (0.3 + 0.04 * k), y);
  await page.touchscreen.touchEnd();
  await page.evaluate(() => new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res))));
  const after = await canvas.screenshot({ encoding: 'base64' });
  const same = await page.evaluate(() => window.__handState[window.glovebridge.hands[0]].seq);
  const d = await compareShots(page, before, after);
  console.log(`     drag: ${(100 * d.changed).toFixed(1)} % of the hand's pixels changed, pose ${seq} -> ${same}`);
  check(same === seq && d.changed > 0.02, 'a one-finger drag turns the view of the hand (same pose, another picture)');
  check(errors.length === 0, `no page error (${errors.join(' | ')})`);
} finally {
  await stop(bridge);
  await browser.close();
}
console.log(failures() ? `phone test: ${failures()} failed` : 'phone test: all passed');
process.exit(failures() ? 1 : 0);
