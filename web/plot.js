/* plot.js: a small canvas plotter for the design page: axes with nice
 * ticks, lines, points, shaded bands, markers and a legend, drawn at the
 * device's pixel ratio.  No dependency; everything is drawn on demand, so
 * a redraw costs a few milliseconds. */
'use strict';

const PlotColors = {
  weave: '#0072B2',
  capsize: '#D55E00',
  caster: '#009E73',
  other: '#CC79A7',
  a: '#0072B2',
  b: '#E69F00',
  grid: '#e8ecf1',
  axis: '#5b6675',
  text: '#1b2430',
  band: 'rgba(0, 158, 115, 0.13)',
  bandEdge: 'rgba(0, 120, 85, 0.55)',
};

/* Tick values between lo and hi, about n of them, at 1, 2 or 5 times a
 * power of ten. */
function niceTicks(lo, hi, n) {
  if (!(hi > lo)) { return [lo]; }
  const raw = (hi - lo) / Math.max(n, 1);
  const p = Math.pow(10, Math.floor(Math.log10(raw)));
  const m = raw / p;
  const step = (m < 1.5 ? 1 : m < 3 ? 2 : m < 7 ? 5 : 10) * p;
  const out = [];
  for (let t = Math.ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) {
    out.push(Math.abs(t) < step * 1e-9 ? 0 : t);
  }
  return out;
}

function fmtTick(t) {
  const a = Math.abs(t);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) { return t.toExponential(0); }
  return String(Math.round(t * 1e6) / 1e6);
}

class Plot {
  constructor(canvas, opts) {
    this.c = canvas;
    this.o = Object.assign({
      title: '', xlabel: '', ylabel: '', margin: [34, 16, 44, 58], equal: false,
      flipY: false,
    }, opts || {});
    this.ctx = canvas.getContext('2d');
  }

  /* Matches the backing store to the CSS size; returns false when the
   * canvas is not visible. */
  size() {
    const r = this.c.getBoundingClientRect();
    if (r.width < 10 || r.height < 10) { return false; }
    const dpr = window.devicePixelRatio || 1;
    const w = Math.round(r.width * dpr), h = Math.round(r.height * dpr);
    if (this.c.width !== w || this.c.height !== h) {
      this.c.width = w;
      this.c.height = h;
    }
    this.w = r.width;
    this.h = r.height;
    this.ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return true;
  }

  /* Starts a frame with data limits [x0, x1] x [y0, y1]. */
  begin(x0, x1, y0, y1) {
    if (!this.size()) { return false; }
    const [mt, mr, mb, ml] = this.o.margin;
    this.px0 = ml;
    this.px1 = this.w - mr;
    this.py0 = this.h - mb;
    this.py1 = mt;
    if (this.o.equal) {
      /* Same scale on both axes: widen the limits of the roomier one. */
      const sx = (this.px1 - this.px0) / (x1 - x0);
      const sy = (this.py0 - this.py1) / (y1 - y0);
      if (sx > sy) {
        const cx = 0.5 * (x0 + x1), half = 0.5 * (this.px1 - this.px0) / sy;
        x0 = cx - half;
        x1 = cx + half;
      } else if (this.o.flipY) {
        /* A view from above: centred both ways. */
        const cy = 0.5 * (y0 + y1), half = 0.5 * (this.py0 - this.py1) / sx;
        y0 = cy - half;
        y1 = cy + half;
      } else {
        /* Keep the bottom (the ground) where it is: extra room on top. */
        y1 = y0 + (this.py0 - this.py1) / sx;
      }
    }
    this.x0 = x0; this.x1 = x1; this.y0 = y0; this.y1 = y1;
    const g = this.ctx;
    g.clearRect(0, 0, this.w, this.h);
    g.fillStyle = '#ffffff';
    g.fillRect(0, 0, this.w, this.h);
    g.font = '12px system-ui, "DejaVu Sans", sans-serif';
    return true;
  }

  X(x) { return this.px0 + (x - this.x0) / (this.x1 - this.x0) * (this.px1 - this.px0); }
  /* flipY: y grows downwards (y to the right in a view from above with x
   * forward). */
  Y(y) {
    const f = (y - this.y0) / (this.y1 - this.y0) * (this.py0 - this.py1);
    return this.o.flipY ? this.py1 + f : this.py0 - f;
  }

  clip() {
    const g = this.ctx;
    g.save();
    g.beginPath();
    g.rect(this.px0, this.py1, this.px1 - this.px0, this.py0 - this.py1);
    g.clip();
  }

  unclip() { this.ctx.restore(); }

  grid(opts) {
    const g = this.ctx, o = Object.assign({ nx: 8, ny: 6, noX: false }, opts || {});
    const xt = niceTicks(this.x0, this.x1, o.nx), yt = niceTicks(this.y0, this.y1, o.ny);
    g.lineWidth = 1;
    g.strokeStyle = PlotColors.grid;
    g.beginPath();
    for (const t of xt) { const x = Math.round(this.X(t)) + 0.5; g.moveTo(x, this.py0); g.lineTo(x, this.py1); }
    for (const t of yt) { const y = Math.round(this.Y(t)) + 0.5; g.moveTo(this.px0, y); g.lineTo(this.px1, y); }
    g.stroke();
    this.xt = xt;
    this.yt = yt;
  }

  axes() {
    const g = this.ctx;
    g.strokeStyle = PlotColors.axis;
    g.lineWidth = 1;
    g.strokeRect(this.px0 + 0.5, this.py1 + 0.5, this.px1 - this.px0, this.py0 - this.py1);
    g.fillStyle = PlotColors.text;
    g.textAlign = 'center';
    g.textBaseline = 'top';
    for (const t of this.xt || []) {
      const x = this.X(t);
      g.beginPath(); g.moveTo(x, this.py0); g.lineTo(x, this.py0 + 4); g.stroke();
      g.fillText(fmtTick(t), x, this.py0 + 6);
    }
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const t of this.yt || []) {
      const y = this.Y(t);
      g.beginPath(); g.moveTo(this.px0 - 4, y); g.lineTo(this.px0, y); g.stroke();
      g.fillText(fmtTick(t), this.px0 - 6, y);
    }
    g.textAlign = 'center';
    g.textBaseline = 'bottom';
    g.font = '12.5px system-ui, "DejaVu Sans", sans-serif';
    if (this.o.xlabel) { g.fillText(this.o.xlabel, 0.5 * (this.px0 + this.px1), this.h - 6); }
    if (this.o.ylabel) {
      g.save();
      g.translate(14, 0.5 * (this.py0 + this.py1));
      g.rotate(-Math.PI / 2);
      g.textBaseline = 'middle';
      g.fillText(this.o.ylabel, 0, 0);
      g.restore();
    }
    if (this.o.title) {
      g.textAlign = 'left';
      g.textBaseline = 'bottom';
      g.font = '600 13px system-ui, "DejaVu Sans", sans-serif';
      g.fillText(this.o.title, this.px0, this.py1 - 8);
    }
    g.font = '12px system-ui, "DejaVu Sans", sans-serif';
  }

  /* A polyline through (xs[i], ys[i]); NaN and null break it. */
  line(xs, ys, o) {
    const g = this.ctx;
    o = Object.assign({ color: '#000', width: 1.6, dash: null }, o || {});
    g.strokeStyle = o.color;
    g.lineWidth = o.width;
    g.setLineDash(o.dash || []);
    g.lineJoin = 'round';
    g.beginPath();
    let pen = false;
    for (let i = 0; i < xs.length; i++) {
      const x = xs[i], y = ys[i];
      if (x === null || y === null || !isFinite(x) || !isFinite(y)) { pen = false; continue; }
      /* Keep far-off values drawable (canvas dislikes huge numbers). */
      const py = Math.max(-1e4, Math.min(1e4, this.Y(y)));
      if (pen) { g.lineTo(this.X(x), py); } else { g.moveTo(this.X(x), py); pen = true; }
    }
    g.stroke();
    g.setLineDash([]);
  }

  points(xs, ys, o) {
    const g = this.ctx;
    o = Object.assign({ color: '#000', r: 2, stroke: null }, o || {});
    g.fillStyle = o.color;
    for (let i = 0; i < xs.length; i++) {
      if (!isFinite(xs[i]) || !isFinite(ys[i])) { continue; }
      g.beginPath();
      g.arc(this.X(xs[i]), this.Y(ys[i]), o.r, 0, 2 * Math.PI);
      g.fill();
      if (o.stroke) { g.strokeStyle = o.stroke; g.lineWidth = 1; g.stroke(); }
    }
  }

  /* Shades x in [a, b] over the full height. */
  band(a, b, color) {
    const g = this.ctx;
    const xa = Math.max(this.px0, this.X(a)), xb = Math.min(this.px1, this.X(b));
    if (!(xb > xa)) { return; }
    g.fillStyle = color;
    g.fillRect(xa, this.py1, xb - xa, this.py0 - this.py1);
  }

  hline(y, o) {
    o = Object.assign({ color: PlotColors.axis, width: 1, dash: null }, o || {});
    this.line([this.x0, this.x1], [y, y], o);
  }

  /* A vertical marker with a label at the top. */
  vline(x, label, o) {
    if (!(x >= this.x0 && x <= this.x1)) { return; }
    const g = this.ctx;
    o = Object.assign({ color: PlotColors.axis, dash: [5, 4], width: 1.3, row: 0 }, o || {});
    const px = this.X(x);
    g.strokeStyle = o.color;
    g.lineWidth = o.width;
    g.setLineDash(o.dash);
    g.beginPath(); g.moveTo(px, this.py0); g.lineTo(px, this.py1); g.stroke();
    g.setLineDash([]);
    if (label) {
      g.font = '600 11.5px system-ui, "DejaVu Sans", sans-serif';
      const w = g.measureText(label).width + 8;
      let lx = px + 4;
      if (lx + w > this.px1) { lx = px - 4 - w; }
      const ly = this.py1 + 4 + 17 * o.row;
      g.fillStyle = 'rgba(255,255,255,0.92)';
      g.fillRect(lx, ly, w, 15);
      g.fillStyle = o.color;
      g.textAlign = 'left';
      g.textBaseline = 'top';
      g.fillText(label, lx + 4, ly + 1.5);
      g.font = '12px system-ui, "DejaVu Sans", sans-serif';
    }
  }

  text(x, y, s, o) {
    const g = this.ctx;
    o = Object.assign({ color: PlotColors.text, align: 'left', base: 'middle', font: null }, o || {});
    if (o.font) { g.font = o.font; }
    g.fillStyle = o.color;
    g.textAlign = o.align;
    g.textBaseline = o.base;
    g.fillText(s, this.X(x), this.Y(y));
    g.font = '12px system-ui, "DejaVu Sans", sans-serif';
  }

  /* The box [x, y, w, h] (pixels) of a legend of items in corner where:
   * 'right' (top right), 'left', 'bottom' (bottom right), 'bottom-left'. */
  legendBox(items, where) {
    const g = this.ctx;
    g.font = '12px system-ui, "DejaVu Sans", sans-serif';
    const rowH = 17, pad = 7;
    let w = 0;
    for (const it of items) { w = Math.max(w, g.measureText(it.label).width); }
    w += 36 + 2 * pad;
    const h = items.length * rowH + 2 * pad - 3;
    const right = !(where === 'left' || where === 'bottom-left');
    const bx = right ? this.px1 - w - 8 : this.px0 + 8;
    const bottom = (where === 'bottom' || where === 'bottom-left');
    const by = bottom ? this.py0 - h - 8 : this.py1 + 8;
    return [bx, by, w, h];
  }

  /* The corner for a legend of items that covers the fewest points of
   * lines ([xs, ys] pairs in data units); top right when they tie. */
  bestCorner(items, lines) {
    let best = 'right', fewest = Infinity;
    for (const where of ['right', 'left', 'bottom', 'bottom-left']) {
      const [bx, by, w, h] = this.legendBox(items, where);
      let n = 0;
      for (const [xs, ys] of lines) {
        for (let i = 0; i < xs.length; i++) {
          const x = this.X(xs[i]), y = this.Y(ys[i]);
          if (x >= bx - 4 && x <= bx + w + 4 && y >= by - 4 && y <= by + h + 4) { n++; }
        }
      }
      if (n < fewest) { fewest = n; best = where; }
    }
    return best;
  }

  /* Legend in a corner: items [{label, color, dash, kind}]. */
  legend(items, where) {
    const g = this.ctx;
    const rowH = 17, pad = 7;
    const [bx, by, w, h] = this.legendBox(items, where);
    g.fillStyle = 'rgba(255,255,255,0.93)';
    g.strokeStyle = '#cfd6df';
    g.lineWidth = 1;
    g.fillRect(bx, by, w, h);
    g.strokeRect(bx + 0.5, by + 0.5, w, h);
    items.forEach((it, i) => {
      const y = by + pad + i * rowH + 6;
      if (it.kind === 'box') {
        g.fillStyle = it.color;
        g.fillRect(bx + pad, y - 5, 24, 10);
      } else if (it.kind === 'dot') {
        g.fillStyle = it.color;
        g.beginPath(); g.arc(bx + pad + 12, y, 3, 0, 2 * Math.PI); g.fill();
      } else {
        g.strokeStyle = it.color;
        g.lineWidth = it.width || 2;
        g.setLineDash(it.dash || []);
        g.beginPath(); g.moveTo(bx + pad, y); g.lineTo(bx + pad + 24, y); g.stroke();
        g.setLineDash([]);
      }
      g.fillStyle = PlotColors.text;
      g.textAlign = 'left';
      g.textBaseline = 'middle';
      g.fillText(it.label, bx + pad + 30, y);
    });
  }

  message(s) {
    if (!this.size()) { return; }
    const g = this.ctx;
    g.clearRect(0, 0, this.w, this.h);
    g.fillStyle = '#fff';
    g.fillRect(0, 0, this.w, this.h);
    g.fillStyle = '#718096';
    g.font = '13px system-ui, "DejaVu Sans", sans-serif';
    g.textAlign = 'center';
    g.textBaseline = 'middle';
    g.fillText(s, this.w / 2, this.h / 2);
  }
}

window.Plot = Plot;
window.PlotColors = PlotColors;
window.niceTicks = niceTicks;
