// The board's page (issue 27, must-hold 3) in Debian's chromium: the
// button's calibration run from the page, and the recordings downloaded.
// The bridge listens on 0.0.0.0 (so the token is needed) with a model file
// that holds the stored calibration. Checked:
//   - actions: POST without the token is 401, from another origin 403, a GET
//     405; with the token from the page they run;
//   - a whole calibration from the page's buttons, as the button's (eq. 4's
//     five steps, then a capture of each of the model's five motions): every
//     step's prompt on the page is the flow's own (the line the bridge prints
//     for the button too),
//     the result is shown, the model file is rewritten (a valid model: the
//     bridge restarts on it);
//   - stopped half-way from the page: the model file is byte for byte as before;
//   - a bad calibration (a glove whose sensors never move: a recording that
//     holds one pose, no noise) fails with its reason: the file as before;
//   - recordings: the page lists the folder's files (not a symlink out of it,
//     a subfolder or a hidden file); a download is the file's bytes.
// Every wait is bounded (generous: the machine may be busy).
//   node web/test/board.test.mjs BUILD_DIR [OUT_DIR]   (scripts/ci.d/40-web.sh)
import { createHash } from 'node:crypto';
import { mkdirSync, mkdtempSync, readFileSync, rmSync, symlinkSync, writeFileSync, copyFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { JOINTS, checker, launch, sleep, start, stop, until } from './support.mjs';

const top = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../..');
const build = path.resolve(process.argv[2] ?? path.join(top, 'build/sim-release'));
const out = path.resolve(process.argv[3] ?? path.join(build, 'web-test'));
mkdirSync(out, { recursive: true });
const port = Number(process.env.WEB_TEST_PORT ?? 18075) + 3;
const { check, failures } = checker();
const md5 = (f) => createHash('md5').update(readFileSync(f)).digest('hex');

const dir = mkdtempSync(path.join(os.tmpdir(), 'gb-board-'));
const model = path.join(dir, 'right.gbm');
copyFileSync(path.join(top, 'firmware/model/default/default.gbm'), model);
const rec = path.join(dir, 'recordings');
mkdirSync(path.join(rec, 'sub'), { recursive: true });
writeFileSync(path.join(rec, 'grip.csv'), 't,thumb_cmc\n0,1.5\n');
writeFileSync(path.join(rec, 'grip.bvh'), 'HIERARCHY\n');
writeFileSync(path.join(rec, '.hidden'), 'no');
writeFileSync(path.join(dir, 'secret.txt'), 'outside the folder');
symlinkSync(path.join(dir, 'secret.txt'), path.join(rec, 'link.csv'));
// A glove whose sensors never move: 120 s of one pose, played without noise.
const still = path.join(dir, 'still.csv');
writeFileSync(still, `t,${JOINTS.join(',')},trial,motion\n` + Array.from({ length: 9000 },
  (_, i) => `${(i / 75).toFixed(4)},${JOINTS.map(() => '10').join(',')},1,still`).join('\n') + '\n');
// motions: the button's whole calibration (eq. 4, then each of the model's
// motions); else eq. 4's five steps (`set calibrate_motions=no`).
const board = (source, motions) => {
  const f = path.join(dir, `${source.split(' ')[0]}.board`);
  writeFileSync(f, `board pagecal\nsource ${source}\n${motions ? '' : 'set calibrate_motions=no\n'}` +
    `sink web listen=0.0.0.0:${port} recordings=${rec}\n`);
  return f;
};

async function bridgeOn(boardFile) {
  const b = start(path.join(build, 'firmware/bridge/glovebridge'), ['--board', boardFile, '--model', model,
    '--view', 'none']);
  for (let i = 0; i < 400 && !b.token && b.exitCode === null; ++i) {
    b.token = (b.stderrText.match(/127\.0\.0\.1:\d+\/\?token=([0-9a-f]{32})/) ?? [])[1];
    await sleep(50);
  }
  return b;
}

const browser = await launch();
let bridge = await bridgeOn(board('sim-synthetic rate_hz=75 noise_deg=0.5 cycle=model period_s=3.0', true));
const base = `http://127.0.0.1:${port}`;
try {
  check(!!bridge.token, 'the bridge serves the page on 0.0.0.0 with a token');
  // Actions need the token and the page's own origin.
  const bare = await fetch(`${base}/calibration/start`, { method: 'POST' });
  check(bare.status === 401, `POST without the token: ${bare.status}`);
  const auth = { Authorization: `Bearer ${bridge.token}` };
  const foreign = await fetch(`${base}/calibration/start`, { method: 'POST',
    headers: { ...auth, Origin: 'http://attacker.example' } });
  check(foreign.status === 403 && /another origin/.test((await foreign.json()).error),
    `POST from another origin: ${foreign.status}`);
  const get = await fetch(`${base}/calibration/start`, { headers: auth });
  check(get.status === 405, `an action by GET: ${get.status}`);
  check((await (await fetch(`${base}/calibration`, { headers: auth })).json()).running === false,
    'none of them started a calibration');

  const page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${base}/?token=${bridge.token}`, { waitUntil: 'domcontentloaded', timeout: 90000 });
  check(await until(page, () => window.glovebridge.calibration && !document.getElementById('board').hidden,
    60000), 'the page shows the board panel');
  const state = () => page.evaluate(() => window.glovebridge.calibration);
  const click = (id) => page.click(`#${id}`);
  // Waits for the flow to wait for a press at `step` (the page's own state, polled from the bridge).
  const waitingAt = (step) => until(page, (k) => {
    const s = window.glovebridge.calibration;
    return s && s.running && s.step === k && s.phase === 'waiting' &&
      document.getElementById('cal-prompt').textContent === s.prompt && !document.getElementById('cal-next').disabled;
  }, 30000, step);

  // 1. A whole calibration from the page.
  const before = md5(model);
  await click('cal-start');
  let prompts = 0, steps = 0;
  for (let k = 1; ; ++k) {
    if (!(await waitingAt(k))) { check(false, `step ${k} waits for a press`); break; }
    const s = await state();
    steps = s.steps;
    const shown = await page.$eval('#cal-prompt', (e) => e.textContent);
    if (shown === s.prompt && bridge.stderrText.includes(`glovebridge: calibration: ${shown}\n`)) ++prompts;
    await click('cal-next');
    if (k === s.steps) break;
  }
  // The default model's 5 motions after eq. 4's 5 steps.
  check(steps === 10 && prompts === steps, `each of the ${steps} steps shows the flow's own prompt (${prompts} did)`);
  const done = await until(page, () => {
    const s = window.glovebridge.calibration;
    return s && !s.running && /stored in/.test(s.outcome) && document.querySelectorAll('#cal-result tr').length === 2;
  }, 60000);
  const outcome = await page.$eval('#cal-outcome', (e) => e.textContent);
  console.log(`     finished: ${outcome}`);
  check(done && outcome.includes(model) && outcome.includes('5 motions'),
    'the page shows the result: eq. 4 and the 5 motions stored in the model file, the line per finger');
  check(md5(model) !== before, 'the model file holds the new calibration');
  await page.screenshot({ path: path.join(out, 'board.png'), fullPage: true });

  // 2. Stopped half-way: nothing changes.
  const good = md5(model);
  await click('cal-start');
  check(await waitingAt(1), 'a second calibration starts');
  await click('cal-next');
  check(await waitingAt(2), 'and takes its first step');
  await click('cal-abort');
  const stopped = await until(page, () => {
    const s = window.glovebridge.calibration;
    return s && !s.running && /stopped, nothing changed/.test(s.outcome);
  }, 30000);
  check(stopped && md5(model) === good, 'stopped from the page: the page says so, the model file is as before');

  // 3. Recordings: listed and downloaded through the page.
  await page.click('#rec-refresh');
  check(await until(page, () => window.glovebridge.recordings &&
    [...document.querySelectorAll('#rec-list a')].map((a) => a.textContent).join(' ') === 'grip.bvh grip.csv', 30000),
  'the page lists the recordings (not the symlink, the subfolder, the hidden file)');
  const got = await page.evaluate(async () => {
    const a = [...document.querySelectorAll('#rec-list a')].find((x) => x.textContent === 'grip.csv');
    const r = await fetch(a.href);
    return { status: r.status, disp: r.headers.get('content-disposition'), text: await r.text() };
  });
  check(got.status === 200 && got.text === readFileSync(path.join(rec, 'grip.csv'), 'utf8') &&
    /attachment/.test(got.disp), `a recording downloads as itself (${got.status}, ${got.disp})`);
  const refused = {};
  // (Raw paths a client would normalise, such as /recordings/../x: tests/web/test_web_board.cpp.)
  for (const p of ['link.csv', '..%2fsecret.txt', '.hidden', 'sub', '%2e%2e%2fsecret.txt']) {
    refused[p] = (await fetch(`${base}/recordings/${p}`, { headers: auth })).status;
  }
  console.log('     refused:', JSON.stringify(refused));
  check(Object.values(refused).every((s) => s === 400 || s === 404), 'outside the folder nothing is served');
  check(errors.length === 0, `no page error (${errors.join(' | ')})`);
  await page.close();
  await stop(bridge);

  // 4. A bad calibration (sensors that never move) fails with its reason; the
  // model file (now the calibration stored in 1) stays as it is, and the
  // bridge starts on it.
  bridge = await bridgeOn(board(`sim-play file=${still}`));
  check(!!bridge.token && bridge.stderrText.includes('right.gbm'), 'the bridge restarts on the stored calibration');
  const p2 = await browser.newPage();
  await p2.goto(`${base}/?token=${bridge.token}`, { waitUntil: 'domcontentloaded', timeout: 90000 });
  check(await until(p2, () => window.glovebridge.calibration && !document.getElementById('board').hidden, 60000),
    'the page is back');
  const kept = md5(model);
  await p2.click('#cal-start');
  let failed = false;
  for (let k = 1; k <= 5 && !failed; ++k) {
    const ok = await until(p2, (k) => {
      const s = window.glovebridge.calibration;
      return s && ((s.running && s.step === k && s.phase === 'waiting' && !document.getElementById('cal-next').disabled) ||
        (!s.running && /failed/.test(s.outcome)));
    }, 30000, k);
    failed = (await p2.evaluate(() => !window.glovebridge.calibration.running));
    if (!ok || failed) break;
    await p2.click('#cal-next');
  }
  const bad = await until(p2, () => /calibration failed, nothing changed/.test(document.getElementById('cal-outcome').textContent), 30000);
  console.log(`     bad: ${await p2.$eval('#cal-outcome', (e) => e.textContent)}`);
  check(bad && md5(model) === kept, 'a bad calibration fails with its reason on the page; the model file is as before');
  await p2.close();
} finally {
  await stop(bridge);
  await browser.close();
  rmSync(dir, { recursive: true, force: true });
}
console.log(failures() ? `board test: ${failures()} failed` : 'board test: all passed');
process.exit(failures() ? 1 : 0);
