// A scrolling plot of the chosen joints over the last `seconds`, on a 2-D canvas.
const COLOURS = ['#c33', '#36c', '#393', '#c80', '#839', '#088', '#666', '#a52'];

export class Plot {
  constructor(canvas, seconds = 10, rate = 75) {
    this.canvas = canvas;
    this.ctx = canvas.getContext('2d');
    this.size = Math.round(seconds * rate);
    this.rows = [];  // newest last: Float32Array(15)
    this.chosen = [];
    this.names = [];
  }
  setJoints(names, chosen) { this.names = names; this.chosen = chosen; }
  push(a) {
    this.rows.push(Float32Array.from(a));
    if (this.rows.length > this.size) this.rows.splice(0, this.rows.length - this.size);
  }
  draw() {
    const { ctx, canvas } = this;
    const w = canvas.width, h = canvas.height, lo = -30, hi = 110;
    ctx.clearRect(0, 0, w, h);
    ctx.strokeStyle = '#ddd';
    ctx.fillStyle = '#888';
    ctx.font = '11px sans-serif';
    for (let v = -20; v <= 100; v += 20) {
      const y = h - ((v - lo) / (hi - lo)) * h;
      ctx.beginPath(); ctx.moveTo(0, y); ctx.lineTo(w, y); ctx.stroke();
      ctx.fillText(`${v}°`, 2, y - 2);
    }
    this.chosen.forEach((j, k) => {
      ctx.strokeStyle = COLOURS[k % COLOURS.length];
      ctx.beginPath();
      this.rows.forEach((r, i) => {
        const x = w - (this.rows.length - 1 - i) * (w / this.size);
        const y = h - ((r[j] - lo) / (hi - lo)) * h;
        if (i === 0) ctx.moveTo(x, y); else ctx.lineTo(x, y);
      });
      ctx.stroke();
      ctx.fillStyle = ctx.strokeStyle;
      ctx.fillText(this.names[j] ?? `joint ${j}`, 40 + k * 90, 12);
    });
  }
}
