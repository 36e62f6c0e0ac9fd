// The board's page (issue 27): the button's calibration run from here, step
// by step with the flow's own prompts (GET /calibration, the bridge's state),
// its result, and the bridge's recordings to download (GET /recordings).
// Actions are POSTs (/calibration/start, next, abort); the server checks the
// token (the page's cookie) and that they come from this page. A failed or
// stopped calibration changes nothing; a finished one is stored by the bridge.
// window.glovebridge.calibration holds the last state (the browser test waits on it).
const $ = (id) => document.getElementById(id);

export class BoardPanel {
  constructor(stats) {
    this.stats = stats;
    this.timer = null;
    $('cal-start').addEventListener('click', () => this.act('start'));
    $('cal-next').addEventListener('click', () => this.act('next'));
    $('cal-abort').addEventListener('click', () => this.act('abort'));
    $('rec-refresh').addEventListener('click', () => this.recordings());
    this.poll();
    this.recordings();
  }

  async act(what) {
    $('cal-said').textContent = '';
    try {
      const r = await fetch(`/calibration/${what}`, { method: 'POST' });
      if (!r.ok) $('cal-said').textContent = `${r.status}: ${(await r.json()).error}`;
    } catch (e) {
      $('cal-said').textContent = `not sent: ${e}`;
    }
    this.poll();
  }

  // Often while a calibration runs (a step is a second), seldom otherwise.
  async poll() {
    clearTimeout(this.timer);
    let st = null;
    try {
      const r = await fetch('/calibration');
      if (r.ok) st = await r.json();
    } catch { /* the bridge is restarting: try again */ }
    if (st) this.show(st);
    this.timer = setTimeout(() => this.poll(), st && st.running ? 250 : 2000);
  }

  show(st) {
    this.stats.calibration = st;
    $('board').hidden = st.available === false;
    if (st.available === false) return;
    $('cal-start').disabled = st.running;
    $('cal-next').disabled = !st.running || st.phase !== 'waiting';
    $('cal-abort').disabled = !st.running;
    $('cal-step').textContent = st.running ? `step ${st.step} of ${st.steps} (${st.phase})` : 'not running';
    $('cal-prompt').textContent = st.running ? st.prompt : '';
    $('cal-error').textContent = st.running ? st.error : '';
    $('cal-outcome').textContent = st.outcome;
    const fingers = ['thumb', 'index', 'middle', 'ring', 'little'];
    $('cal-result').innerHTML = (st.hands ?? []).map((h) =>
      `<tr><th>${h.hand}</th>${fingers.map((f, i) =>
        `<td title="${f}">${h.gain[i].toFixed(3)} / ${h.offset[i].toFixed(1)}</td>`).join('')}</tr>`).join('');
    if (st.hands && st.hands.length)
      $('cal-result').insertAdjacentHTML('afterbegin',
        `<tr><th></th>${fingers.map((f) => `<th>${f}</th>`).join('')}</tr>`);
  }

  async recordings() {
    let list = { files: [], error: 'not read' };
    try {
      const r = await fetch('/recordings');
      if (r.ok) list = await r.json();
    } catch { /* shown as not read */ }
    const ul = $('rec-list');
    ul.replaceChildren(...list.files.map((f) => {
      const li = document.createElement('li');
      const a = document.createElement('a');
      a.href = `/recordings/${encodeURIComponent(f.name)}`;
      a.download = f.name;
      a.textContent = f.name;
      li.append(a, ` ${(f.size / 1024).toFixed(1)} KB, ${new Date(f.mtime * 1000).toLocaleString()}`);
      return li;
    }));
    $('rec-note').textContent = list.error ?? (list.files.length ? '' : `none in ${list.dir}`);
    this.stats.recordings = list;
  }
}
