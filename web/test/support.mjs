// What the real-browser tests share (browser.test.mjs, hand.test.mjs,
// phone.test.mjs): Debian's chromium through puppeteer-core, the programs
// they start, bounded waits on the page, pass/fail counting.
// Debian's chromium draws WebGL headless only through ANGLE's SwiftShader
// (--use-angle=swiftshader --enable-unsafe-swiftshader).
import { spawn } from 'node:child_process';
import puppeteer from 'puppeteer-core';

export const JOINTS = ['thumb_cmc', 'thumb_mcp', 'thumb_ip', 'index_mcp', 'index_pip', 'index_dip',
  'middle_mcp', 'middle_pip', 'middle_dip', 'ring_mcp', 'ring_pip', 'ring_dip', 'little_mcp',
  'little_pip', 'little_dip'];

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export function checker() {
  let failures = 0;
  return {
    check(ok, what) {
      console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
      if (!ok) failures++;
    },
    failures: () => failures,
  };
}

export function launch(width = 1280, height = 900, extra = []) {
  return puppeteer.launch({
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-dev-shm-usage', `--window-size=${width},${height}`, ...extra],
    defaultViewport: { width, height },
  });
}

export function start(cmd, args, opts = {}) {
  const p = spawn(cmd, args, { stdio: ['pipe', 'ignore', 'pipe'], ...opts });
  p.stderrText = '';
  p.stderr.on('data', (d) => { p.stderrText += d; });
  p.exited = new Promise((r) => p.on('exit', (code, sig) => r({ code, sig })));
  return p;
}

export async function stop(p) {
  if (p.exitCode === null && p.signalCode === null) p.kill('SIGTERM');
  return p.exited;
}

// Waits for a condition in the page, polling; the bound is generous (busy machine).
export async function until(page, fn, ms, ...args) {
  try {
    await page.waitForFunction(fn, { timeout: ms, polling: 100 }, ...args);
    return true;
  } catch { return false; }
}

export async function waitListening(p) {
  for (let i = 0; i < 200; ++i) {
    if (p.stderrText.includes('web view on')) return true;
    if (p.exitCode !== null) return false;
    await sleep(50);
  }
  return false;
}

// A pose line as glovebridge writes it (angles by name), for glovectl view.
export function poseLine(seq, deg, hand) {
  const angles = Object.fromEntries(JOINTS.map((j, k) => [j, deg[k]]));
  return JSON.stringify({ seq, t: 0, ...(hand ? { hand } : {}), angles, ratios: { grip: 1 }, status: 1 }) + '\n';
}

// Two PNG screenshots (base64) decoded by the browser itself: the mean
// absolute difference per channel and the share of pixels that differ by
// more than 24 levels.
export async function compareShots(page, a, b) {
  return page.evaluate(async (a, b) => {
    const load = async (b64) => {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    };
    const x = await load(a), y = await load(b);
    let sum = 0, changed = 0;
    for (let i = 0; i < x.length; i += 4) {
      const d = Math.abs(x[i] - y[i]) + Math.abs(x[i + 1] - y[i + 1]) + Math.abs(x[i + 2] - y[i + 2]);
      sum += d / 3;
      if (d / 3 > 24) changed++;
    }
    return { mean: sum / (x.length / 4), changed: changed / (x.length / 4) };
  }, a, b);
}
