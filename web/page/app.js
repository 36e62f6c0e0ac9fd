// The glovebridge web view: frames arrive as server-sent events (/events);
// the hand, the mix and the status are drawn from the newest one on each
// animation frame, the plot keeps all of them. A two-glove board's frames say
// their hand: the first hand named is drawn in #hand with the panels and the
// plot, the other one beside it in #hand2 (the left hand mirrored, on the
// left, each its own model). EventSource reconnects by itself (the server
// asks for a 1 s retry), so a restarted glovebridge is picked up without a
// reload. window.glovebridge holds counters the real-browser test reads
// (web/test/); window.__handState (read-only) the angles measured back from
// each drawn hand's bones, with the frame they show.
import { Hand } from './hand.js';
import { Plot } from './plot.js';
import { BoardPanel } from './board.js';

const STATUS = [
  ['glove ok', false], ['calibrating', false], ['glove lost', true], ['clamped', true],
  ['default model', false],
];
const $ = (id) => document.getElementById(id);
const stats = {
  frames: 0, seqs: [], opens: 0, errors: 0, metas: 0, last: null, recognised: '',
  hands: [], handFrames: {}, otherLast: null,
};
window.glovebridge = stats;
// Per drawn hand: its model's side, the frame its bones show, the 15 angles
// measured from the bones and where its joints are (null until the model is loaded).
Object.defineProperty(window, '__handState', {
  get: () => Object.fromEntries([...drawn].map(([name, d]) => [name, {
    side: d.view.side, seq: d.shown, joints: d.view.flexions(), points: d.view.points(),
  }])),
});

const hand = new Hand($('hand'));
const plot = new Plot($('plot'));
let meta = { joints: [], motions: [], title: 'glovebridge' };
let newest = null, dirty = false;
// hand name -> { view, newest, dirty }; the first one is `hand` above.
const drawn = new Map();
function viewOf(name) {
  let d = drawn.get(name);
  if (d) return d;
  if (drawn.size === 0) {
    hand.setSide(name);
    d = { view: hand };
  } else {
    document.querySelector('main').classList.add('two');
    const box = $('hand2');
    box.hidden = false;
    box.style.order = name === 'left' ? '-1' : '1';
    box.setAttribute('aria-label', `the ${name} hand`);
    d = { view: new Hand(box, name) };
    hand.resize();
  }
  d.newest = null;
  d.dirty = false;
  d.shown = null;  // seq of the frame the bones were last set from
  drawn.set(name, d);
  stats.hands = [...drawn.keys()];
  return d;
}

function buildPanels() {
  $('title').textContent = meta.title;
  $('ratios').innerHTML = meta.motions.map((m, i) =>
    `<div class="bar" id="r${i}"><span class="name"></span><span class="track"><span class="fill"></span></span><span class="val"></span></div>`).join('');
  meta.motions.forEach((m, i) => { $(`r${i}`).querySelector('.name').textContent = m; });
  $('status').innerHTML = STATUS.map(([n, warn], b) => `<span id="s${b}" class="${warn ? 'warn' : ''}">${n}</span>`).join('');
  $('joints').innerHTML = meta.joints.map((j, i) => `<span>${j}: <b id="j${i}"></b></span>`).join('');
  const picked = new Set(['thumb_mcp', 'index_pip', 'middle_pip', 'little_pip']);
  $('plotpick').innerHTML = meta.joints.map((j, i) =>
    `<label><input type="checkbox" data-j="${i}" ${picked.has(j) ? 'checked' : ''}>${j}</label>`).join('');
  const choose = () => plot.setJoints(meta.joints,
    [...$('plotpick').querySelectorAll('input:checked')].map((e) => Number(e.dataset.j)));
  $('plotpick').addEventListener('change', choose);
  choose();
}

function draw() {
  requestAnimationFrame(draw);
  for (const d of drawn.values()) {
    if (d.view === hand || !d.dirty) continue;
    d.dirty = false;
    d.view.setAngles(d.newest.a);
    d.shown = d.newest.seq;
    d.view.render();
  }
  if (!dirty || !newest) return;
  dirty = false;
  const f = newest;
  hand.setAngles(f.a);
  if (drawn.size) drawn.values().next().value.shown = f.seq;
  hand.render();
  let top = -1;
  f.r.forEach((v, i) => { if (top < 0 || v > f.r[top]) top = i; });
  f.r.forEach((v, i) => {
    const row = $(`r${i}`);
    if (!row) return;
    row.classList.toggle('top', i === top);
    row.querySelector('.fill').style.width = `${(100 * v).toFixed(1)}%`;
    row.querySelector('.val').textContent = v.toFixed(2);
  });
  stats.recognised = top >= 0 ? meta.motions[top] ?? '' : '';
  $('recognised').textContent = stats.recognised ? `— ${stats.recognised}` : '';
  STATUS.forEach((_, b) => $(`s${b}`)?.classList.toggle('set', (f.s >> b) & 1));
  f.a.forEach((v, i) => { const e = $(`j${i}`); if (e) e.textContent = v.toFixed(1); });
  plot.draw();
}

function connect() {
  const es = new EventSource('/events');
  let count = 0, since = performance.now();
  es.onopen = () => { stats.opens++; $('conn').textContent = 'live'; $('conn').className = 'on'; };
  es.onerror = () => {
    stats.errors++;
    $('conn').textContent = 'reconnecting';
    $('conn').className = 'off';
    // EventSource retries by itself after a dropped stream, but gives up for
    // good on an HTTP error (e.g. 503 while a server shuts down): start afresh.
    if (es.readyState === EventSource.CLOSED) setTimeout(connect, 1000);
  };
  es.addEventListener('meta', (e) => { stats.metas++; meta = JSON.parse(e.data); buildPanels(); });
  es.onmessage = (e) => {
    const f = JSON.parse(e.data);
    const name = f.hand ?? 'right';
    stats.handFrames[name] = (stats.handFrames[name] ?? 0) + 1;
    const d = viewOf(name);
    if (d.view !== hand) {  // the other hand: drawn, not in the panels or the plot
      d.newest = f;
      d.dirty = true;
      stats.otherLast = f;
      return;
    }
    stats.frames++;
    stats.seqs.push(f.seq);
    if (stats.seqs.length > 20000) stats.seqs.splice(0, 10000);
    stats.last = f;
    newest = f;
    dirty = true;
    plot.push(f.a);
    if (++count >= 75) {
      const now = performance.now();
      $('rate').textContent = `${(1000 * count / (now - since)).toFixed(0)} frames/s`;
      count = 0; since = now;
    }
  };
}

hand.render();
connect();
new BoardPanel(stats);
requestAnimationFrame(draw);
