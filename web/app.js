/* app.js: the design page of bikedesign serve.
 *
 * Every number on the page comes from the server's API (README "serve"):
 * the page keeps the design being edited, sends it with each edit to
 * /api/eig (eigenvalues at 1,001 speeds, the exact stable set, the design
 * quantities) and redraws.  Edits that arrive while a request is on its
 * way are merged and sent once it is back, so the page never queues more
 * than one request behind the one in flight.  window.bikeStats holds the
 * measured edit-to-redraw times (the browser test and `make bench` read
 * them). */
'use strict';

(function () {
  const DEG = Math.PI / 180;
  const $ = (sel) => document.querySelector(sel);

  /* ---- state ---------------------------------------------------------- */
  const S = {
    params: [],        /* the table from /api/params */
    quantUnits: {},
    design: null,      /* the design being edited (SI, radians) */
    file: '',
    eig: null,         /* the last /api/eig answer */
    designs: [],
    configs: [],
    config: null,      /* the opened search config */
    result: null,      /* the last search result */
    compare: null,
  };
  const stats = { draws: 0, edits: 0, sims: 0, last: null, history: [] };
  window.bikeStats = stats;

  /* Slider ranges when no search config says otherwise (SI; lambda in
   * radians), and what each quantity is. */
  const QUANT = {
    w: { lo: 0.6, hi: 1.6, label: 'wheelbase' },
    c: { lo: -0.05, hi: 0.2, label: 'trail' },
    lambda: { lo: 0, hi: 45 * DEG, label: 'steer axis tilt' },
    rR: { lo: 0.1, hi: 0.45, label: 'rear wheel radius' },
    rF: { lo: 0.1, hi: 0.45, label: 'front wheel radius' },
    mR: { lo: 0.2, hi: 6, label: 'rear wheel mass' },
    mB: { lo: 10, hi: 150, label: 'rear frame + rider mass' },
    mH: { lo: 0.5, hi: 40, label: 'front assembly mass (inertias scale)' },
    mF: { lo: 0.2, hi: 6, label: 'front wheel mass' },
    kR: { lo: 0.3, hi: 1.0, label: 'rear wheel IRyy / (mR rR\u00b2)' },
    kF: { lo: 0.3, hi: 1.0, label: 'front wheel IFyy / (mF rF\u00b2)' },
    xB_frac: { lo: 0.1, hi: 0.7, label: 'xB / w' },
    zB: { lo: -1.5, hi: -0.3, label: 'rear frame mass centre z (up < 0)' },
    uH: { lo: -0.2, hi: 0.4, label: 'front mass centre ahead of steer axis' },
    hH: { lo: 0.2, hi: 1.4, label: 'front mass centre height' },
  };
  const GROUPS = [
    ['Geometry', ['w', 'c', 'lambda', 'g']],
    ['Rear wheel R', ['rR', 'mR', 'IRxx', 'IRyy']],
    ['Rear frame and rider B', ['xB', 'zB', 'mB', 'IBxx', 'IByy', 'IBzz', 'IBxz']],
    ['Front frame H (fork, handlebar)', ['xH', 'zH', 'mH', 'IHxx', 'IHyy', 'IHzz', 'IHxz']],
    ['Front wheel F', ['rF', 'mF', 'IFxx', 'IFyy']],
  ];

  const isAngle = (name) => name === 'lambda';
  const toShown = (name, v) => (isAngle(name) ? v / DEG : v);
  const fromShown = (name, v) => (isAngle(name) ? v * DEG : v);
  /* A quantity without a unit ("1" in the server's tables) shows none: an
   * empty cell, nothing after a number (withUnit), no brackets. */
  const shownUnit = (name, unit) => (isAngle(name) ? 'deg' : unit === '1' ? '' : unit.replace('^2', '\u00b2'));
  const withUnit = (text, name, unit) => { const u = shownUnit(name, unit); return u ? text + ' ' + u : text; };

  function fmt(v, digits) {
    if (v === null || v === undefined || !isFinite(v)) { return '\u2013'; }
    return String(Number(v.toPrecision(digits || 6)));
  }
  const speed = (v) => (v === null || v === undefined ? null : fmt(v, 5) + ' m/s');

  /* ---- API -------------------------------------------------------------- */
  async function call(method, path, body) {
    const init = { method, headers: {} };
    if (body !== undefined) {
      init.headers['Content-Type'] = 'application/json';
      init.body = JSON.stringify(body);
    }
    let res;
    try {
      res = await fetch(path, init);
    } catch (e) {
      return { ok: false, status: 0, data: { error: 'the server does not answer (' + e.message + ')' } };
    }
    let data = null;
    try { data = await res.json(); } catch (e) { data = { error: 'not JSON: HTTP ' + res.status }; }
    return { ok: res.ok, status: res.status, data };
  }
  const get = (p) => call('GET', p);
  const post = (p, b) => call('POST', p, b);

  /* ---- banner ----------------------------------------------------------- */
  /* A message with up to two choices (action, action2: {label, fn}); the
   * close button chooses neither. */
  let bannerActions = [null, null];
  function banner(text, kind, action, action2) {
    const b = $('#banner');
    b.classList.remove('hidden', 'info', 'warn');
    if (kind) { b.classList.add(kind); }
    $('#banner-text').textContent = text;
    bannerActions = [action || null, action2 || null];
    ['#banner-action', '#banner-action2'].forEach((id, i) => {
      const a = bannerActions[i];
      $(id).classList.toggle('hidden', !a);
      if (a) { $(id).textContent = a.label; }
    });
  }
  function clearBanner() { $('#banner').classList.add('hidden'); bannerActions = [null, null]; }

  /* ---- the parameter table and the sliders ------------------------------ */
  function buildTable() {
    const t = $('#params');
    t.textContent = '';
    const cg = document.createElement('colgroup');
    for (const w of ['52px', '116px', '56px', 'auto']) {
      const c = document.createElement('col');
      c.style.width = w;
      cg.appendChild(c);
    }
    t.appendChild(cg);
    const byName = {};
    S.params.forEach((p) => { byName[p.name] = p; });
    for (const [title, keys] of GROUPS) {
      const hr = t.insertRow();
      const th = document.createElement('th');
      th.colSpan = 4;
      th.className = 'group';
      th.textContent = title;
      hr.appendChild(th);
      for (const k of keys) {
        const p = byName[k];
        if (!p) { continue; }
        const r = t.insertRow();
        r.insertCell().textContent = p.name;
        r.cells[0].className = 'key';
        const cin = r.insertCell();
        const inp = document.createElement('input');
        inp.type = 'text';
        inp.id = 'p-' + p.name;
        inp.spellcheck = false;
        inp.dataset.param = p.name;
        inp.title = shownUnit(p.name, p.unit) ? p.description + ' [' + shownUnit(p.name, p.unit) + ']' : p.description;
        inp.addEventListener('input', onParamInput);
        cin.appendChild(inp);
        r.insertCell().textContent = shownUnit(p.name, p.unit);
        r.cells[2].className = 'unit';
        r.insertCell().textContent = p.description;
        r.cells[3].className = 'desc';
        r.cells[3].title = p.description;
      }
    }
  }

  function buildSliders() {
    const box = $('#sliders');
    box.textContent = '';
    for (const name of Object.keys(QUANT)) {
      const q = QUANT[name];
      const lab = document.createElement('span');
      lab.className = 'q';
      lab.id = 'ql-' + name;
      lab.textContent = name;
      lab.title = q.label;
      const sl = document.createElement('input');
      sl.type = 'range';
      sl.id = 'qs-' + name;
      sl.dataset.q = name;
      sl.title = q.label;
      sl.addEventListener('input', onSlider);
      const num = document.createElement('input');
      num.type = 'number';
      num.step = 'any';
      num.id = 'qn-' + name;
      num.dataset.q = name;
      num.addEventListener('change', onSliderNumber);
      const u = document.createElement('span');
      u.className = 'u';
      u.textContent = shownUnit(name, S.quantUnits[name] || '');
      box.append(lab, sl, num, u);
    }
    setSliderRanges(null);
  }

  /* Ranges from a search config's variables (vars: [{name, lower, upper}])
   * or the defaults. */
  function setSliderRanges(vars) {
    const from = {};
    (vars || []).forEach((v) => { from[v.name] = v; });
    for (const name of Object.keys(QUANT)) {
      const sl = $('#qs-' + name);
      const v = from[name];
      const lo = v ? v.lower : QUANT[name].lo, hi = v ? v.upper : QUANT[name].hi;
      sl.min = toShown(name, lo);
      sl.max = toShown(name, hi);
      /* About 1000 steps of 1, 2 or 5 times a power of ten. */
      sl.step = niceTicks(0, toShown(name, hi) - toShown(name, lo), 1000)[1] || 'any';
      $('#ql-' + name).classList.toggle('searched', !!v);
    }
    $('#slider-source').textContent = vars ? 'bounds of ' + S.config.file + ', base ' + S.config.base : 'default ranges';
  }

  function showDesign() {
    const d = S.design;
    for (const p of S.params) {
      const inp = $('#p-' + p.name);
      if (inp && document.activeElement !== inp) {
        inp.value = fmt(toShown(p.name, d[p.name]), 10);
        inp.classList.remove('bad');
      }
    }
    $('#design-name').textContent = d.name || S.file || 'design';
    $('#edited').classList.toggle('hidden', !isEdited());
    $('#design-desc').textContent = d.description || '';
  }

  /* The quantities on the sliders; a value outside its slider's range
   * (typed in, or of a design loaded after a config's bounds) is marked
   * and named below the sliders, never shown as the slider's end alone. */
  function showQuantities(q) {
    const outside = [];
    for (const name of Object.keys(QUANT)) {
      const v = q[name];
      const sl = $('#qs-' + name), num = $('#qn-' + name);
      if (v === null || v === undefined) { continue; }
      if (document.activeElement !== sl) { sl.value = toShown(name, v); }
      if (document.activeElement !== num) { num.value = fmt(toShown(name, v), 6); }
      const x = toShown(name, v), lo = Number(sl.min), hi = Number(sl.max);
      const out = outsideRange(x, lo, hi);
      $('#ql-' + name).classList.toggle('outside', out);
      num.classList.toggle('outside', out);
      num.title = out ? 'outside the range ' + fmt(lo, 4) + ' to ' + fmt(hi, 4) : '';
      if (out) {
        outside.push(name + ' ' + withUnit(fmt(x, 4), name, S.quantUnits[name] || '') + ' (' + fmt(lo, 4) + ' to ' + fmt(hi, 4) + ')');
      }
    }
    const el = $('#slider-outside');
    el.textContent = outside.length ? 'Outside the ' + (S.config ? 'bounds of ' + S.config.file : 'sliders\' ranges') + ': ' +
      outside.join(', ') + '.' : '';
    el.classList.toggle('hidden', outside.length === 0);
  }
  /* Past [lo, hi] by more than rounding (a billionth of the range). */
  const outsideRange = (x, lo, hi) => x < lo - 1e-9 * (hi - lo) || x > hi + 1e-9 * (hi - lo);

  function onParamInput(ev) {
    const name = ev.target.dataset.param;
    const v = Number(ev.target.value);
    if (ev.target.value.trim() === '' || !isFinite(v)) {
      ev.target.classList.add('bad');
      return;
    }
    ev.target.classList.remove('bad');
    edit({ set: { [name]: fromShown(name, v) } });
  }

  function onSlider(ev) {
    const name = ev.target.dataset.q;
    const v = fromShown(name, Number(ev.target.value));
    $('#qn-' + name).value = fmt(toShown(name, v), 6);
    edit({ apply: { [name]: v } });
  }

  function onSliderNumber(ev) {
    const name = ev.target.dataset.q;
    const v = Number(ev.target.value);
    if (!isFinite(v)) { return; }
    edit({ apply: { [name]: fromShown(name, v) } });
  }

  /* ---- the edit -> /api/eig -> redraw loop ----------------------------- */
  let inflight = false;
  let queued = null;

  function edit(job) {
    stats.edits++;
    const t = performance.now();
    if (!queued) {
      queued = { set: {}, apply: {}, t, tFirst: t };
    }
    Object.assign(queued.set, job.set || {});
    Object.assign(queued.apply, job.apply || {});
    /* A table edit overrides a pending slider move of the same name. */
    for (const k of Object.keys(job.set || {})) { delete queued.apply[k]; }
    queued.t = t;
    if (!inflight) { pump(); }
  }

  function range() {
    let from = Number($('#v-from').value), to = Number($('#v-to').value);
    if (!isFinite(from) || from < 0) { from = 0; }
    if (!isFinite(to) || to <= from) { to = from + 10; }
    return { from: Math.min(from, 99), to: Math.min(to, 100) };
  }

  async function pump() {
    if (!queued || !S.design) { return; }
    const job = queued;
    queued = null;
    inflight = true;
    const design = Object.assign({}, S.design, job.set);
    const body = Object.assign({ design, points: 1001 }, range());
    if (Object.keys(job.apply).length > 0) { body.apply = job.apply; }
    const t0 = performance.now();
    const res = await post('/api/eig', body);
    const t1 = performance.now();
    inflight = false;
    if (res.ok) {
      S.design = res.data.applied_design;
      S.eig = res.data;
      clearBannerIfError();
      showDesign();
      showQuantities(res.data.quantities);
      showSummary(res.data);
      drawEig();
      drawGeom();
      const t2 = performance.now();
      /* The frame is on screen at the next animation frame. */
      await new Promise((r) => requestAnimationFrame(() => r()));
      const t3 = performance.now();
      stats.draws++;
      stats.last = {
        edit_to_redraw_ms: t3 - job.t, fetch_ms: t1 - t0, draw_ms: t2 - t1,
        server_ms: res.data.compute_ms, points: res.data.points,
      };
      stats.history.push(stats.last);
      if (stats.history.length > 2000) { stats.history.shift(); }
      $('#timing').textContent = 'edit \u2192 redraw ' + (t3 - job.t).toFixed(0) + ' ms (server ' +
        res.data.compute_ms.toFixed(1) + ' ms, transfer ' + (t1 - t0).toFixed(0) + ' ms, drawing ' +
        (t2 - t1).toFixed(0) + ' ms)';
      scheduleSim();
    } else {
      showError(res.data.error);
      /* Keep the design as it was before the bad edit. */
      showDesignMarkingBad(job.set, res.data.error);
    }
    if (queued) { pump(); }
  }

  let errorShown = false;
  function showError(msg) {
    errorShown = true;
    banner(msg || 'error');
  }
  function clearBannerIfError() {
    if (errorShown) { clearBanner(); errorShown = false; }
  }

  function showDesignMarkingBad(set, msg) {
    const m = /"([A-Za-z_]+)"/.exec(msg || '');
    const key = m ? m[1] : Object.keys(set || {})[0];
    const inp = key ? $('#p-' + key) : null;
    if (inp) { inp.classList.add('bad'); }
  }

  function showSummary(e) {
    const iv = e.stable_intervals;
    const el = $('#stable-range');
    if (iv.length === 0) {
      el.textContent = 'none';
      el.className = 'v none';
    } else {
      el.textContent = iv.map((p) => fmt(p[0], 4) + ' \u2013 ' + (p[1] === null ? '\u221e' : fmt(p[1], 4))).join(', ') + ' m/s';
      el.className = 'v good';
    }
    $('#weave-speed').textContent = speed(e.weave_speed) || 'none';
    $('#capsize-speed').textContent = speed(e.capsize_speed) || 'none';
    $('#onset-speed').textContent = speed(e.weave_onset_speed) || 'none';
    $('#total-mass').textContent = fmt(e.total.mass, 5) + ' kg';
    $('#fork-offset').textContent = fmt(e.total.fork_offset * 1000, 4) + ' mm';
  }

  /* ---- the eigenvalue figure ------------------------------------------- */
  const plots = {};
  function plot(id, opts) {
    if (!plots[id]) { plots[id] = new Plot(document.getElementById(id), opts); }
    return plots[id];
  }

  function drawEig() {
    const e = S.eig;
    if (!e) { return; }
    const lim = Number($('#y-lim').value);
    const p = plot('eig-plot', { xlabel: 'speed v [m/s]', ylabel: 'eigenvalue \u03bb [1/s]', margin: [14, 16, 44, 56] });
    if (!p.begin(e.from, e.to, -lim, lim)) { return; }
    for (const iv of e.stable_intervals) {
      p.band(iv[0], iv[1] === null ? e.to + 1 : iv[1], PlotColors.band);
    }
    p.grid({ nx: 10, ny: 8 });
    p.clip();
    p.hline(0, { color: '#8795a8', width: 1 });
    const names = e.mode_names;
    const seen = {};
    for (let j = 0; j < 4; j++) {
      const re = e.real[j], im = e.imag[j], md = e.modes[j];
      for (let m = 0; m < names.length; m++) {
        const ys = re.map((y, i) => (md[i] === m ? y : NaN));
        if (ys.every((y) => Number.isNaN(y))) { continue; }
        seen[names[m]] = true;
        p.line(e.speeds, ys, { color: PlotColors[names[m]], width: 2 });
        const yi = im.map((y, i) => (md[i] === m && y > 1e-9 ? y : NaN));
        p.line(e.speeds, yi, { color: PlotColors[names[m]], width: 1.6, dash: [6, 4] });
      }
    }
    const simV = Number($('#sim-speed').value);
    if (isFinite(simV)) { p.vline(simV, '', { color: '#a0aec0', dash: [2, 3], width: 1 }); }
    p.unclip();
    if (e.weave_onset_speed !== null) {
      p.vline(e.weave_onset_speed, 'v_d ' + fmt(e.weave_onset_speed, 4), { color: '#5b6675', row: 2 });
    }
    if (e.weave_speed !== null) {
      p.vline(e.weave_speed, 'v_w ' + fmt(e.weave_speed, 5) + ' m/s', { color: PlotColors.weave, row: 0 });
    }
    if (e.capsize_speed !== null) {
      p.vline(e.capsize_speed, 'v_c ' + fmt(e.capsize_speed, 5) + ' m/s', { color: PlotColors.capsize, row: 1 });
    }
    p.axes();
    const items = [];
    for (const n of names) {
      if (seen[n]) { items.push({ label: n, color: PlotColors[n] }); }
    }
    items.push({ label: 'Re (solid), Im (dashed)', color: '#5b6675', dash: [6, 4] });
    items.push({ label: 'self-stable', color: PlotColors.band, kind: 'box' });
    p.legend(items, 'bottom');
  }

  /* ---- the geometry drawing -------------------------------------------- */
  function geomLimits(list) {
    let x0 = -0.2, x1 = 1.0, y1 = 0.5;
    for (const d of list) {
      x0 = Math.min(x0, Math.min(-d.rR, d.xB) - 0.12);
      x1 = Math.max(x1, Math.max(d.w + Math.max(d.rF, d.c), d.xH, d.xB) + 0.35);
      y1 = Math.max(y1, topHeight(d) + 0.25);
    }
    return [x0, x1, -0.18, y1];
  }

  function topHeight(d) {
    return Math.max(0.3, 2 * d.rR, 2 * d.rF, -d.zB, -d.zH);
  }

  function totalCom(d) {
    const m = d.mR + d.mB + d.mH + d.mF;
    return [(d.xB * d.mB + d.xH * d.mH + d.w * d.mF) / m,
      (-d.rR * d.mR + d.zB * d.mB + d.zH * d.mH - d.rF * d.mF) / m, m];
  }

  function massCentre(p, x, y, r, color) {
    const g = p.ctx, cx = p.X(x), cy = p.Y(y);
    for (let q = 0; q < 4; q++) {
      g.beginPath();
      g.moveTo(cx, cy);
      g.arc(cx, cy, r, -q * Math.PI / 2, -(q + 1) * Math.PI / 2, true);
      g.closePath();
      g.fillStyle = q % 2 === 0 ? (color || '#1b2430') : '#ffffff';
      g.fill();
    }
    g.beginPath();
    g.arc(cx, cy, r, 0, 2 * Math.PI);
    g.strokeStyle = color || '#1b2430';
    g.lineWidth = 1.2;
    g.stroke();
  }

  function circle(p, x, y, r, color, width, dash) {
    const g = p.ctx;
    const s = (p.px1 - p.px0) / (p.x1 - p.x0);
    g.beginPath();
    g.arc(p.X(x), p.Y(y), Math.max(r * s, 0.5), 0, 2 * Math.PI);
    g.strokeStyle = color;
    g.lineWidth = width;
    g.setLineDash(dash || []);
    g.stroke();
    g.setLineDash([]);
  }

  /* The page draws its own bicycle, simpler than the report's
   * (report_geom.c, which places every label clear of every line): the
   * mass centres carry their body's letter at a fixed side (B left, the
   * total below right: the two that sit close), and the masses are written
   * in the caption under the canvas (#geom-masses), so no placement
   * search runs on each redraw. */
  const MASS_SIDE = { R: [-1, -1], B: [-1, -1], H: [1, -1], F: [1, -1], T: [1, 1] };
  function massLetter(p, cx, cy, r, text, color, side) {
    const g = p.ctx;
    g.font = '11.5px system-ui, sans-serif';
    g.fillStyle = color;
    g.textAlign = side[0] < 0 ? 'right' : 'left';
    g.textBaseline = side[1] < 0 ? 'bottom' : 'top';
    g.fillText(text, cx + side[0] * (r + 2), cy + side[1] * (r + 1));
    g.font = '12px system-ui, "DejaVu Sans", sans-serif';
  }

  /* Draws design d: style.mono (a colour) draws everything in one colour
   * (the second design of an overlay), without letters.  Returns the
   * masses' words for a caption. */
  function drawBike(p, d, style) {
    style = style || {};
    const mono = style.mono, dash = style.dash || null;
    const col = (c) => mono || c;
    const sl = Math.sin(d.lambda), cl = Math.cos(d.lambda);
    const gx = d.w + d.c;
    const htop = topHeight(d) + 0.05;
    const hlow = Math.max(d.rF, 0.05) + 0.12;
    const sLow = hlow / cl, sTop = htop / cl;
    const h1 = [gx - sLow * sl, hlow], h2 = [gx - sTop * sl, htop];
    const seg = (a, b, c, w, ds) => {
      p.line([a[0], b[0]], [a[1], b[1]], { color: c, width: w, dash: ds || dash });
    };
    const sc = (p.px1 - p.px0) / (p.x1 - p.x0);
    const wheel = (x, r) => {
      circle(p, x, r, r, col('#1b2430'), 2.2, dash);
    };
    if (d.rR > 0) { wheel(0, d.rR); } else { seg([-0.06, 0], [0.06, 0], col('#1b2430'), 4); }
    if (d.rF > 0) { wheel(d.w, d.rF); } else { seg([d.w - 0.06, 0], [d.w + 0.06, 0], col('#1b2430'), 4); }
    /* Steer axis. */
    seg([gx, 0], [gx - (sTop + 0.15) * sl, (sTop + 0.15) * cl], col('#8795a8'), 1.2, [6, 5]);
    /* Rear frame. */
    seg([0, d.rR], h1, col('#0072B2'), 3);
    seg([0, d.rR], h2, col('#0072B2'), 3);
    seg(h1, h2, col('#0072B2'), 3);
    /* Fork: hub to its foot on the axis, then up. */
    const t = (d.w - gx) * (-sl) + d.rF * cl;
    const foot = [gx - t * sl, t * cl];
    seg([d.w, d.rF], foot, col('#D55E00'), 3);
    seg(foot, h2, col('#D55E00'), 3);
    /* Trail. */
    if (!mono) {
      seg([d.w, -0.035], [gx, -0.035], '#009E73', 3.5, []);
      const tt = 'trail ' + fmt(d.c * 1000, 3) + ' mm';
      p.text(0.5 * (d.w + gx), -0.085, tt, { color: '#0b7a55', align: 'center' });
    }
    const bodies = [['R', 0, d.rR, d.mR], ['B', d.xB, -d.zB, d.mB], ['H', d.xH, -d.zH, d.mH], ['F', d.w, d.rF, d.mF]];
    const words = [];
    for (const [n, x, y, m] of bodies) {
      if (!(m > 0)) { continue; }
      const r = Math.max(4, Math.min(11, 0.02 * sc * (0.6 + 0.4 * Math.cbrt(m / 85))));
      massCentre(p, x, y, r, mono);
      if (!mono) { massLetter(p, p.X(x), p.Y(y), r, n, '#1b2430', MASS_SIDE[n]); }
      words.push(n + ' ' + fmt(m, 3));
    }
    const [xT, zT, mT] = totalCom(d);
    massCentre(p, xT, -zT, 8, mono || '#b42318');
    if (!mono) { massLetter(p, p.X(xT), p.Y(-zT), 8, 'total', '#b42318', MASS_SIDE.T); }
    return 'masses ' + words.join(', ') + ' kg; total ' + fmt(mT, 4) + ' kg';
  }

  function drawGeom() {
    const d = S.design;
    if (!d) { return; }
    const p = plot('geom-plot', { equal: true, xlabel: 'x [m]', ylabel: 'height [m]', margin: [28, 12, 40, 48] });
    p.o.title = 'w ' + fmt(d.w, 4) + ' m,  \u03bb ' + fmt(d.lambda / DEG, 4) + '\u00b0,  rR ' +
      fmt(d.rR, 3) + ' m,  rF ' + fmt(d.rF, 3) + ' m';
    const [x0, x1, y0, y1] = geomLimits([d]);
    if (!p.begin(x0, x1, y0, y1)) { return; }
    p.grid({ nx: 8, ny: 5 });
    p.hline(0, { color: '#5b6675', width: 1.2 });
    const masses = drawBike(p, d);
    p.axes();
    const m = $('#geom-masses');
    if (m) { m.textContent = masses + '.'; }
  }

  /* ---- time responses and the root locus ------------------------------- */
  let simTimer = null, simSeq = 0;
  function scheduleSim() {
    clearTimeout(simTimer);
    simTimer = setTimeout(runSim, 120);
  }

  /* The request of one run: model 'linear' or 'nonlinear' (the forward
   * speed free, or held with "hold speed"). */
  /* The x0 field as `sim --x0` reads it: 1 to 4 decimal numbers (deg,
   * deg, deg/s, deg/s; spaces around them allowed), the values not given
   * 0.  Anything else (a fifth value, an empty one, a word) is refused by
   * the field with sim's rule, and null returned: nothing is run. */
  function readX0() {
    const f = $('#sim-x0'), parts = f.value.split(',').map((t) => t.trim());
    const ok = parts.length <= 4 && parts.every((t) => /^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t) && isFinite(Number(t)));
    f.classList.toggle('bad', !ok);
    const msg = $('#sim-x0-msg');
    msg.textContent = ok ? '' : 'x\u2080 \u2018' + f.value + '\u2019: needs 1 to 4 finite numbers (deg, deg, deg/s, deg/s; the values not given are 0), as sim --x0';
    msg.classList.toggle('hidden', ok);
    return ok ? [0, 1, 2, 3].map((j) => (j < parts.length ? Number(parts[j]) : 0)) : null;
  }

  function simBody(control, gain, model, sched, x0) {
    const dur = Math.min(Math.max(Number($('#sim-duration').value) || 5, 0.1), 60);
    const body = {
      design: S.design,
      speed: Math.min(Math.max(Number($('#sim-speed').value) || 0, 0), 100),
      model,
      control: sched ? control + ':' + sched : control,
      duration: dur,
      /* No "step": the server's default is sim's output step (and its
       * tolerances), so a run here is `bikedesign sim`'s, row for row. */
      x0: x0.map((x) => x * DEG),
    };
    if (!sched) { body.gain = gain; }
    if (model === 'nonlinear') { body.hold_speed = $('#sim-hold').checked; }
    return body;
  }

  async function runSim() {
    if (!S.design) { return; }
    const seq = ++simSeq;
    const fb = $('#sim-fb').value;
    const nonlinear = $('#sim-model').value === 'nonlinear';
    const v = Math.min(Math.max(Number($('#sim-speed').value) || 0, 0), 100);
    $('#sim-gain-unit').textContent = fb === 'roll-rate' ? 'N m s/rad' : 'N m/rad';
    $('#sim-hold-label').classList.toggle('hidden', !nonlinear);
    $('#sim-nl').classList.toggle('hidden', !nonlinear);
    const x0 = readX0();
    if (!x0) {
      $('#sim-summary').textContent = 'Not run: the x\u2080 field is refused (see its message).';
      return;
    }
    const gains = await post('/api/gains', { design: S.design, speed: v, feedback: fb });
    if (seq !== simSeq) { return; }
    let k = Number($('#sim-gain').value);
    if (gains.ok && $('#sim-auto').checked && gains.data.gain !== null) {
      k = gains.data.gain;
      $('#sim-gain').value = fmt(k, 5);
    }
    if (!isFinite(k)) { k = 0; }
    /* With the nonlinear model, the linear runs too (drawn beside it). */
    /* A schedule (sim --control FEEDBACK:SCHEDULE) in place of k: the
     * server checks its syntax. */
    const sched = $('#sim-sched').value.trim();
    const bodies = [simBody('none', 0, 'linear', '', x0), simBody(fb, k, 'linear', sched, x0)];
    if (nonlinear) { bodies.push(simBody('none', 0, 'nonlinear', '', x0), simBody(fb, k, 'nonlinear', sched, x0)); }
    const rs = await Promise.all(bodies.map((q) => post('/api/sim', q)));
    if (seq !== simSeq) { return; }
    const bad = rs.find((r) => !r.ok);
    if (bad) {
      showError(bad.data.error);
      return;
    }
    const d = rs.map((r) => r.data);
    if (nonlinear) {
      drawSim(d[2], d[3], gains.ok ? gains.data : null, d[0], d[1]);
    } else {
      drawSim(d[0], d[1], gains.ok ? gains.data : null, null, null);
    }
  }

  function simText(r) {
    const mr = r.max_real_part;
    let end = '';
    if (r.failed) {
      end = ', integration stopped at ' + fmt(r.fail_time, 3) + ' s';
    } else if (r.model === 'nonlinear' && r.ended) {
      /* The one rule of the nonlinear model (README: "The nonlinear
       * model"): where the run ended and why. */
      const why = { ground: 'fell (a part reached the ground)', front_wheel_lifts: 'the front wheel left the ground',
        rear_wheel_lifts: 'the rear wheel left the ground', model_limit: 'a limit of the model' };
      end = ', ' + (why[r.end_reason] || 'ended') + ' at ' + fmt(r.end_time, 3) + ' s';
    } else if (r.ended) {
      end = ', diverged: the run stopped at ' + fmt(r.end_time, 3) + ' s';
    }
    let s = 'max Re \u03bb = ' + fmt(mr, 4) + ' 1/s (' + (r.linear_stable ? 'stable' : 'unstable') + '), response ' +
      (r.decays ? 'decays' : 'does not decay') + end;
    if (r.model === 'nonlinear') {
      s += ', speed ' + fmt(r.speed_range[0], 4) + ' to ' + fmt(r.speed_range[1], 4) + ' m/s, energy drift ' + fmt(r.energy_drift, 2) +
        (r.energy_drift > 1e-6 ? ' (above 1e-6: not resolved)' : '');
    }
    return s;
  }

  /* The runs a (no feedback) and b (feedback) of the chosen model; la, lb
   * the linear runs beside the nonlinear ones (null for the linear
   * model). */
  function drawSim(a, b, g, la, lb) {
    const fbName = b.control === 'roll-rate' ? 'roll-rate' : 'roll-angle';
    const nl = a.model === 'nonlinear';
    $('#sim-summary').textContent = 'v = ' + fmt(a.speed, 4) + ' m/s, ' +
      (nl ? 'nonlinear Whipple model (speed ' + (a.hold_speed ? 'held' : 'free') + ')' : 'linear model') +
      '.  No feedback: ' + simText(a) + '.  With ' + fbName +
      ' feedback k = ' + fmt(b.gain, 5) + (b.gain_schedule ? ' (scheduled: k(v) at the start speed)' : '') + ': ' + simText(b) + ', peak steer torque ' + fmt(b.peak_steer_torque, 3) + ' N m.' +
      (g && g.gain === null ? '  Root locus: ' + g.outcome + ' (|Im \u03bb| \u2264 ' + fmt(g.max_freq, 3) + ' rad/s).' : '');
    const series = [['sim-roll', 'phi', 'roll angle \u03c6 [deg]'], ['sim-steer', 'delta', 'steer angle \u03b4 [deg]']];
    const thin = { width: 1.2, dash: [2, 3] };
    for (const [id, key, ylabel] of series) {
      const p = plot(id, { xlabel: 'time [s]', ylabel, margin: [12, 12, 40, 54] });
      const deg = (r) => r[key].map((y) => y / DEG);
      const ya = deg(a), yb = deg(b);
      /* The feedback run and the start set the scale; a run that grows
       * (or falls) is shown up to six times that, never past 90 deg (a
       * bicycle on the ground). */
      let ref = Math.max(...a.x0.map((x) => Math.abs(x) / DEG), 0.5);
      for (const y of yb) { ref = Math.max(ref, Math.abs(y)); }
      const cap = Math.min(90, 6 * ref);
      /* The linear model's rows end where |roll| or |steer| passes 90
       * deg (the first row past it drawn, leaving the frame): beyond, the
       * small-angle model describes no bicycle (as in sim's figure). */
      const lin = la ? [la, lb].map((r) => {
        let n = r.t.length;
        for (let i = 0; i < n; i++) {
          if (Math.abs(r.phi[i]) > 0.5 * Math.PI || Math.abs(r.delta[i]) > 0.5 * Math.PI) { n = i + 1; break; }
        }
        return [r.t.slice(0, n), deg(r).slice(0, n)];
      }) : [];
      const lines = [[a.t, ya], [b.t, yb]].concat(lin);
      let m = 0;
      for (const [, ys] of lines) {
        for (const y of ys) { if (isFinite(y)) { m = Math.max(m, Math.min(Math.abs(y), cap)); } }
      }
      m = Math.max(m * 1.1, 0.5);
      const t1 = a.duration;
      const items = [{ label: 'no feedback', color: PlotColors.a }, { label: fbName + ' k = ' + fmt(b.gain, 4), color: PlotColors.b, dash: [7, 4] }];
      if (la) { items.push({ label: 'linear model', color: '#5b6675', width: 1.2, dash: [2, 3] }); }
      if (!beginBelowLegend(p, 0, t1, -m, m, items, lines)) { continue; }
      p.grid({ nx: 6, ny: 6 });
      p.clip();
      p.hline(0, { color: '#8795a8' });
      if (la) {
        p.line(lin[0][0], lin[0][1], Object.assign({ color: PlotColors.a }, thin));
        p.line(lin[1][0], lin[1][1], Object.assign({ color: PlotColors.b }, thin));
      }
      p.line(a.t, ya, { color: PlotColors.a, width: 2 });
      p.line(b.t, yb, { color: PlotColors.b, width: 2, dash: [7, 4] });
      p.unclip();
      p.axes();
      p.legend(items, 'right');
    }
    drawLocus(g);
    if (nl) {
      drawForward(a, b);
      drawPaths(a, b);
    }
    stats.sims++;
  }

  /* Starts a frame of p over [x0, x1] x [lo, hi'] with hi' >= hi such that
   * the lines ([xs, ys] pairs) stay below the legend of items in the top
   * right: only the points in the frame and under the legend's width
   * count, so a run that falls over early does not stretch the axis for a
   * legend that sits past its end. */
  function beginBelowLegend(p, x0, x1, lo, hi, items, lines) {
    if (!p.begin(x0, x1, lo, hi)) { return false; }
    const [bx, by, , h] = p.legendBox(items, 'right');
    const r = Math.min((by - p.py1 + h + 4) / (p.py0 - p.py1), 0.6);
    const xl = x0 + (bx - 4 - p.px0) / (p.px1 - p.px0) * (x1 - x0);
    let top = lo;
    for (const [xs, ys] of lines) {
      for (let i = 0; i < xs.length; i++) {
        if (xs[i] >= xl && ys[i] >= lo && ys[i] <= hi) { top = Math.max(top, ys[i]); }
      }
    }
    return p.begin(x0, x1, lo, Math.max(hi, lo + (top - lo) / (1 - r)));
  }

  /* The nonlinear model's forward speed; the linear model's is constant. */
  function drawForward(a, b) {
    const p = plot('sim-fwd', { xlabel: 'time [s]', ylabel: 'forward speed v [m/s]', margin: [12, 12, 40, 58] });
    let lo = a.speed, hi = a.speed;
    for (const r of [a, b]) {
      lo = Math.min(lo, r.speed_range[0]);
      hi = Math.max(hi, r.speed_range[1]);
    }
    const pad = Math.max(0.15 * (hi - lo), 0.02 * Math.max(Math.abs(a.speed), 1));
    const items = [{ label: 'no feedback', color: PlotColors.a }, { label: 'feedback', color: PlotColors.b, dash: [7, 4] },
      { label: 'linear model (v constant)', color: '#5b6675', width: 1.2, dash: [2, 3] }];
    const lines = [[a.t, a.forward_speed], [b.t, b.forward_speed], [[0, a.duration], [a.speed, a.speed]]];
    if (!beginBelowLegend(p, 0, a.duration, lo - pad, hi + pad, items, lines)) { return; }
    p.grid({ nx: 6, ny: 5 });
    p.clip();
    p.hline(a.speed, { color: '#5b6675', width: 1.2, dash: [2, 3] });
    p.line(a.t, a.forward_speed, { color: PlotColors.a, width: 2 });
    p.line(b.t, b.forward_speed, { color: PlotColors.b, width: 2, dash: [7, 4] });
    p.unclip();
    p.axes();
    p.legend(items, 'right');
  }

  /* The wheels' contact points from above: x forward, y to the right (down
   * on the screen), the same scale both ways. */
  function drawPaths(a, b) {
    const p = plot('sim-path', { equal: true, flipY: true, xlabel: 'x forward [m]', ylabel: 'y right [m]', margin: [12, 14, 40, 54] });
    let x0 = Infinity, x1 = -Infinity, y0 = Infinity, y1 = -Infinity;
    for (const r of [a, b]) {
      for (const xs of [r.rear_x, r.front_x]) { for (const x of xs) { if (isFinite(x)) { x0 = Math.min(x0, x); x1 = Math.max(x1, x); } } }
      for (const ys of [r.rear_y, r.front_y]) { for (const y of ys) { if (isFinite(y)) { y0 = Math.min(y0, y); y1 = Math.max(y1, y); } } }
    }
    if (!isFinite(x0)) { p.message('no rows'); return; }
    const span = Math.max(x1 - x0, y1 - y0, 0.5);
    if (!p.begin(x0 - 0.06 * span, x1 + 0.06 * span, y0 - 0.06 * span, y1 + 0.06 * span)) { return; }
    p.grid({ nx: 8, ny: 5 });
    p.clip();
    p.hline(0, { color: '#c3ccd6' });
    p.line(a.rear_x, a.rear_y, { color: PlotColors.a, width: 2 });
    p.line(a.front_x, a.front_y, { color: PlotColors.a, width: 1.2, dash: [4, 3] });
    p.line(b.rear_x, b.rear_y, { color: PlotColors.b, width: 2 });
    p.line(b.front_x, b.front_y, { color: PlotColors.b, width: 1.2, dash: [4, 3] });
    for (const r of [a, b]) {
      const n = r.rear_x.length - 1;
      if (n >= 0 && r.ended) {
        /* Where it ended: a cross at the rear contact. */
        const x = p.X(r.rear_x[n]), y = p.Y(r.rear_y[n]), c = p.ctx;
        c.strokeStyle = r === a ? PlotColors.a : PlotColors.b; c.lineWidth = 2;
        c.beginPath(); c.moveTo(x - 5, y - 5); c.lineTo(x + 5, y + 5); c.moveTo(x - 5, y + 5); c.lineTo(x + 5, y - 5); c.stroke();
      }
    }
    p.points([0], [0], { color: '#1b2430', r: 3 });
    p.unclip();
    p.axes();
    const items = [{ label: 'rear wheel, no feedback', color: PlotColors.a }, { label: 'front wheel', color: PlotColors.a, width: 1.2, dash: [4, 3] },
      { label: 'rear wheel, feedback', color: PlotColors.b }, { label: 'front wheel', color: PlotColors.b, width: 1.2, dash: [4, 3] }];
    if (a.ended || b.ended) { items.push({ label: '\u00d7 end (fell, or a wheel left the ground)', color: '#ffffff', width: 0 }); }
    p.legend(items, p.bestCorner(items, [[a.rear_x, a.rear_y], [a.front_x, a.front_y], [b.rear_x, b.rear_y], [b.front_x, b.front_y]]));
  }

  function drawLocus(g) {
    const p = plot('sim-locus', { xlabel: 'Re \u03bb [1/s]', ylabel: 'Im \u03bb [rad/s]', margin: [12, 12, 40, 54] });
    if (!g) { p.message('no root locus'); return; }
    const L = g.locus;
    let rmin = -2, rmax = 2, imax = 2;
    for (let j = 0; j < 4; j++) {
      for (let i = 0; i < L.k.length; i++) {
        const r = L.real[j][i], im = Math.abs(L.imag[j][i]);
        if (!isFinite(r) || !isFinite(im)) { continue; }
        if (r > -25) { rmin = Math.min(rmin, r); }
        rmax = Math.max(rmax, Math.min(r, 15));
        imax = Math.max(imax, Math.min(im, 25));
      }
    }
    imax = Math.max(imax, g.max_freq * 1.15);
    const items = [{ label: 'locus over k', color: '#0072B2', kind: 'dot' }, { label: 'open loop (k = 0)', color: '#1b2430', kind: 'dot' },
      { label: g.gain === null ? 'no gain chosen' : 'chosen k = ' + fmt(g.gain, 4), color: PlotColors.b, kind: 'dot' },
      { label: '\u00b1 ' + fmt(g.max_freq, 3) + ' rad/s bandwidth', color: '#a0aec0', dash: [4, 4] }];
    /* The frame reaches above the locus, the poles, the chosen roots and
     * the bandwidth line far enough that the legend (top right) covers
     * none of them. */
    const poles = g.transfer_function.poles;
    const xs = Array.from({ length: 41 }, (_, i) => rmin * 1.05 + (rmax - rmin) * 1.05 * i / 40);
    const drawn = [0, 1, 2, 3].map((j) => [L.real[j], L.imag[j]]).concat([
      [poles.map((z) => z[0]), poles.map((z) => z[1])],
      [g.closed_loop_eigenvalues.map((z) => z[0]), g.closed_loop_eigenvalues.map((z) => z[1])],
      [xs, xs.map(() => g.max_freq)]]);
    if (!beginBelowLegend(p, rmin * 1.05, rmax * 1.05, -imax, imax, items, drawn)) { return; }
    p.band(0, rmax * 2, 'rgba(213, 94, 0, 0.07)');
    p.grid({ nx: 6, ny: 6 });
    p.clip();
    p.hline(g.max_freq, { color: '#a0aec0', dash: [4, 4] });
    p.hline(-g.max_freq, { color: '#a0aec0', dash: [4, 4] });
    p.line([0, 0], [-imax, imax], { color: '#8795a8', width: 1 });
    const cols = ['#0072B2', '#56B4E9', '#D55E00', '#009E73'];
    for (let j = 0; j < 4; j++) {
      p.points(L.real[j], L.imag[j], { color: cols[j], r: 1.3 });
    }
    for (const [r, im] of poles) {
      const x = p.X(r), y = p.Y(im), c = p.ctx;
      c.strokeStyle = '#1b2430'; c.lineWidth = 1.6;
      c.beginPath(); c.moveTo(x - 5, y - 5); c.lineTo(x + 5, y + 5); c.moveTo(x - 5, y + 5); c.lineTo(x + 5, y - 5); c.stroke();
    }
    if (g.closed_loop_eigenvalues.length > 0) {
      p.points(g.closed_loop_eigenvalues.map((z) => z[0]), g.closed_loop_eigenvalues.map((z) => z[1]), { color: PlotColors.b, r: 5, stroke: '#1b2430' });
    }
    p.unclip();
    p.axes();
    p.legend(items, 'right');
  }

  /* ---- designs: list, load, save ---------------------------------------- */
  async function refreshList(select) {
    const r = await get('/api/designs');
    if (!r.ok) { showError(r.data.error); return; }
    S.designs = r.data.designs;
    S.configs = r.data.configs;
    const fill = (el, items, keep) => {
      const old = keep || el.value;
      el.textContent = '';
      for (const it of items) {
        const o = document.createElement('option');
        o.value = it.file;
        o.textContent = it.file + (it.name && it.name + '.json' !== it.file.split('/').pop() ? ' \u2014 ' + it.name : '');
        o.title = it.description || '';
        el.appendChild(o);
      }
      if (items.some((it) => it.file === old)) { el.value = old; }
    };
    fill($('#design-file'), S.designs, select);
    fill($('#compare-file'), S.designs);
    fill($('#search-config'), S.configs);
    if (r.data.invalid.length > 0) {
      $('#design-file').title = 'not listed (invalid): ' + r.data.invalid.map((e) => e.error).join('; ');
    }
  }

  /* Loads the design file of the designs list (asking first over unsaved
   * edits; kept, the list shows the page's file again). */
  async function loadDesign(file) {
    const r = await get('/api/design?file=' + encodeURIComponent(file));
    if (!r.ok) { showError(r.data.error); return false; }
    askBeforeReplacing('Loading ' + file + ' loads it', 'Load ' + file, () => useDesign(r.data.design, file), () => {
      if (S.designs.some((d) => d.file === S.file)) { $('#design-file').value = S.file; }
    });
    return true;
  }

  function useDesign(design, file) {
    S.design = design;
    S.loaded = Object.assign({}, design);
    S.file = file;
    $('#save-name').value = file;
    $('#design-file').value = file;
    clearBannerIfError();
    showDesign();
    edit({});
  }

  async function saveDesign(overwrite) {
    const file = $('#save-name').value.trim();
    const body = { file, design: S.design };
    if (overwrite) { body.overwrite = true; }
    const r = await post('/api/design', body);
    if (r.ok) {
      S.file = file;
      S.loaded = Object.assign({}, S.design);
      showDesign();
      banner('saved ' + file + (r.data.replaced ? ' (replaced)' : ''), 'info');
      errorShown = false;
      await refreshList(file);
    } else if (r.status === 409 && !overwrite && /not written by this server/.test(r.data.error)) {
      banner(r.data.error, 'warn', { label: 'Overwrite', fn: () => saveDesign(true) });
    } else {
      showError(r.data.error);
    }
  }

  /* ---- overlays (search result, compare) -------------------------------- */
  async function eigOf(design) {
    const r = await post('/api/eig', { design, from: 0, to: 10, points: 501 });
    return r.ok ? r.data : null;
  }

  function drawOverlayEig(id, list, title) {
    const p = plot(id, { xlabel: 'speed v [m/s]', ylabel: 'Re \u03bb [1/s]', title, margin: [30, 16, 44, 56] });
    let lo = 0, hi = 0;
    for (const it of list) {
      for (const col of it.eig.real) { for (const y of col) { if (isFinite(y)) { lo = Math.min(lo, y); hi = Math.max(hi, y); } } }
    }
    lo = Math.max(lo, -2 * Math.max(hi, 5));
    const band = 0.07 * (hi - lo + 1e-9);
    if (!p.begin(0, 10, lo - 0.3 * band, hi + band * (list.length + 0.8))) { return; }
    p.grid({ nx: 10, ny: 6 });
    p.clip();
    p.hline(0, { color: '#8795a8' });
    list.forEach((it, i) => {
      for (const col of it.eig.real) { p.line(it.eig.speeds, col, { color: it.color, width: 1.8, dash: it.dash }); }
      const y = hi + band * (i + 0.5);
      for (const iv of it.eig.stable_intervals) {
        p.line([iv[0], iv[1] === null ? 10 : Math.min(iv[1], 10)], [y, y], { color: it.color, width: 6 });
      }
    });
    p.unclip();
    p.axes();
    p.legend(list.map((it) => ({ label: it.label + ': ' + stableText(it.eig.stable_intervals), color: it.color, dash: it.dash })), 'bottom');
  }

  function stableText(iv) {
    if (!iv || iv.length === 0) { return 'no self-stable speed'; }
    return iv.map((p) => fmt(p[0], 4) + '\u2013' + (p[1] === null ? '\u221e' : fmt(p[1], 4))).join(', ') + ' m/s';
  }

  function drawOverlayGeom(id, a, b, la, lb) {
    const p = plot(id, { equal: true, xlabel: 'x [m]', ylabel: 'height [m]', margin: [26, 12, 40, 48] });
    const [x0, x1, y0, y1] = geomLimits([a, b]);
    if (!p.begin(x0, x1, y0, y1)) { return; }
    p.grid({ nx: 8, ny: 5 });
    p.hline(0, { color: '#5b6675', width: 1.2 });
    const items = [{ label: la, color: '#1b2430' }, { label: lb, color: PlotColors.b, dash: [6, 4] }];
    drawBike(p, b, { mono: PlotColors.b, dash: [6, 4] });
    drawBike(p, a);
    p.axes();
    p.legend(items, 'right');
  }

  /* ---- the search ------------------------------------------------------- */
  /* A config's goals in the rows' own words: "goals" of the API's config
     view comes from the server's tables of objectives and constraints, so
     a new row shows here without an edit. */
  function goalsText(settings) {
    const g = (settings && settings.goals) || [];
    const of = (obj) => g.filter((x) => (x.role === 'objective') === obj).map((x) => x.text).join('; ');
    const con = of(false);
    return 'objective: ' + of(true) + (con ? '; constraints: ' + con : '');
  }

  /* Opens the config of the selector: its bounds on the sliders and its
   * base design as the page's design.  A design with unsaved edits is
   * replaced only when the user says so: the banner offers the base or the
   * edited design in the new bounds (or neither: closed, nothing changes).
   * then() runs once the config is applied. */
  async function openConfig(then) {
    const file = $('#search-config').value;
    if (!file) { return; }
    const r = await get('/api/config?file=' + encodeURIComponent(file));
    if (!r.ok) { showError(r.data.error); return; }
    const c = r.data, go = typeof then === 'function' ? then : null;
    askBeforeReplacing('Opening ' + c.file + ' loads its base design ' + c.base, 'Load its base',
      () => applyConfig(c, true, go), () => applyConfig(c, false, go));
  }

  function isEdited() {
    return !!(S.loaded && S.design && S.params.some((p) => S.loaded[p.name] !== S.design[p.name]));
  }

  /* Every action that replaces the page's design goes through here: with
   * no unsaved edits replace() runs at once; with them the banner asks
   * first ("WHAT in place of the unsaved edits of NAME."): label runs
   * replace(), "Keep my edits" runs keep() (when given) and leaves the
   * design; closed, nothing happens.  Nothing changes before the answer. */
  function askBeforeReplacing(what, label, replace, keep) {
    if (!isEdited()) { replace(); return; }
    errorShown = false;
    banner(what + ' in place of the unsaved edits of ' + (S.design.name || S.file) + '.', 'warn',
      { label, fn: replace }, { label: 'Keep my edits', fn: keep || (() => {}) });
  }

  /* The config c in effect: its bounds, and its base design (useBase) or
   * the page's.  A value outside the bounds is moved onto the nearer
   * bound and the page says which moved; then every variable of the
   * config is set at once, as a search sets a candidate of its box onto
   * the base (bike_quant_apply), so that moving one (w) does not move
   * another (uH: the front frame's position is held). */
  function applyConfig(c, useBase, then) {
    S.config = c;
    const o = c.settings.optimizer;
    $('#config-desc').textContent = (c.description || '') + '  [' + c.variables.length + ' variables, base ' +
      c.base + ', ' + o.global + (o.local ? ' + ' + o.local : '') + ', ' + o.starts + ' starts \u00d7 ' + o.max_evals + ' evaluations; ' +
      goalsText(c.settings) + ']';
    setSliderRanges(c.variables);
    const now = {};
    for (const v of c.variables) { now[v.name] = useBase ? v.base : (S.eig ? S.eig.quantities[v.name] : null); }
    const set = {}, words = [];
    for (const v of c.variables) {
      const x = now[v.name];
      if (!QUANT[v.name] || x === null || x === undefined || !isFinite(x)) { continue; }
      set[v.name] = Math.min(Math.max(x, v.lower), v.upper);
      if (outsideRange(x, v.lower, v.upper)) {
        words.push(v.name + ' ' + fmt(toShown(v.name, x), 4) + ' \u2192 ' +
          withUnit(fmt(toShown(v.name, set[v.name]), 4), v.name, S.quantUnits[v.name] || ''));
      }
    }
    if (useBase) {
      S.design = Object.assign({}, c.base_design);
      S.loaded = Object.assign({}, c.base_design);
      S.file = c.base;
      $('#save-name').value = c.base;
      if (S.designs.some((d) => d.file === c.base)) { $('#design-file').value = c.base; }
    }
    const note = $('#slider-note');
    note.textContent = 'Opened ' + c.file + ': ' + (useBase ? 'its base design ' + c.base : 'your design') + ' in its bounds' +
      (words.length ? '; moved into them: ' + words.join(', ') + '.' : ' (every value within them).');
    note.classList.remove('hidden');
    showDesign();
    /* Nothing outside: the design as it is (setting the values it has
     * could change its inertias in the last digit). */
    edit({ apply: words.length ? set : {} });
    if (then) { then(); }
  }

  let pollTimer = null;
  async function runSearch() {
    const body = { file: $('#search-config').value };
    const num = (id) => { const v = $(id).value.trim(); return v === '' ? null : Number(v); };
    if (num('#search-starts') !== null) { body.starts = num('#search-starts'); }
    if (num('#search-evals') !== null) { body.max_evals = num('#search-evals'); }
    if (num('#search-seed') !== null) { body.seed = num('#search-seed'); }
    if (!S.config || S.config.file !== body.file) {
      /* The config first (it may ask about unsaved edits), then the run. */
      await openConfig(runSearch);
      return;
    }
    const r = await post('/api/search/start', body);
    if (!r.ok) { showError(r.data.error); return; }
    $('#search-result').classList.add('hidden');
    $('#search-bar').className = 'bar-fill';
    $('#search-run').disabled = true;
    $('#search-cancel').disabled = false;
    poll();
  }

  async function poll() {
    clearTimeout(pollTimer);
    const r = await get('/api/search');
    if (!r.ok) { showError(r.data.error); return; }
    const s = r.data;
    const frac = s.budget > 0 ? Math.min(1, s.evaluations / s.budget) : 0;
    const bar = $('#search-bar');
    bar.style.width = (100 * (s.state === 'done' ? 1 : frac)).toFixed(1) + '%';
    $('#search-status').textContent = s.name + ': ' + s.state + ', ' + s.evaluations.toLocaleString('en') + ' / ' +
      s.budget.toLocaleString('en') + ' evaluations, ' + s.seconds.toFixed(1) + ' s' +
      (s.best !== null ? ', best score ' + fmt(s.best, 6) + ' m/s' : '') + (s.message ? ' \u2014 ' + s.message : '');
    if (s.state === 'running') {
      pollTimer = setTimeout(poll, 200);
      return;
    }
    $('#search-run').disabled = false;
    $('#search-cancel').disabled = true;
    bar.classList.add(s.state === 'done' ? 'done' : 'stopped');
    if (s.state === 'done') { await showResult(); }
  }

  async function cancelSearch() {
    const r = await post('/api/search/cancel', {});
    if (!r.ok) { showError(r.data.error); }
    poll();
  }

  async function showResult() {
    const r = await get('/api/search/result');
    if (!r.ok) { showError(r.data.error); return; }
    const R = r.data;
    S.result = R;
    $('#search-result').classList.remove('hidden');
    $('#result-title').textContent = R.name + ': the winner beside its base design';
    /* Variables. */
    const t = $('#result-vars');
    t.textContent = '';
    const h = t.insertRow();
    for (const c of ['variable', 'base', 'winner', 'lower', 'upper', 'unit', 'at bound']) {
      const th = document.createElement('th'); th.textContent = c; h.appendChild(th);
    }
    /* search --json's variables: {name: {value, base, lower, upper, unit, at_bound}}. */
    const vars = Object.entries(R.variables).map(([name, v]) => Object.assign({ name }, v));
    for (const v of vars) {
      const row = t.insertRow();
      const sh = (x) => fmt(toShown(v.name, x), 5);
      const cells = [v.name, sh(v.base), sh(v.value), sh(v.lower), sh(v.upper), shownUnit(v.name, v.unit), v.at_bound === 'none' ? '' : v.at_bound];
      cells.forEach((c) => { row.insertCell().textContent = c; });
      if (v.at_bound !== 'none') { row.cells[6].className = 'bound'; }
      if (Math.abs(v.value - v.base) > 1e-12 * Math.max(1, Math.abs(v.base))) { row.className = 'changed'; }
    }
    /* Report. */
    const rep = $('#result-report');
    rep.textContent = '';
    const para = (html) => { const p = document.createElement('p'); p.textContent = html; rep.appendChild(p); return p; };
    para(R.feasible
      ? 'The winner is self-stable from ' + fmt(R.lowest_stable_speed, 6) + ' m/s (exact stable set: ' + stableText(R.stable_intervals) +
        '); the base design from ' + stableText(R.base_stable_intervals) + '.'
      : 'No candidate met the objective and the constraints (best score ' + fmt(R.score, 6) + ').');
    para('Weave speed ' + (speed(R.weave_speed) || 'none') + ' (base ' + (speed(R.base_weave_speed) || 'none') + '), capsize speed ' +
      (speed(R.capsize_speed) || 'none') + ' (base ' + (speed(R.base_capsize_speed) || 'none') + '); weave frequency at the lowest stable speed ' +
      fmt(R.weave_freq, 4) + ' Hz; fork offset ' + fmt(R.fork_offset * 1000, 4) + ' mm.');
    para('Search: ' + R.evaluations.toLocaleString('en') + ' evaluations in ' + R.seconds.toFixed(2) + ' s, ' + R.global +
      (R.local ? ' then ' + R.local : '') + ', ' + R.starts + ' starts, seed ' + R.seed + ', ' + R.scorer +
      ' scorer; ' + goalsText(R.settings) + '.');
    para(R.verified ? 'The winner passed its verification (time responses, gains' + (R.verification.nonlinear ? ', the nonlinear bicycle' : '') + ').'
      : 'The winner FAILED its verification: ' + R.verification.failures.join('; ') + '.');
    const bound = vars.filter((v) => v.at_bound !== 'none').map((v) => v.name + ' (' + v.at_bound + ')');
    para(bound.length ? 'At a bound: ' + bound.join(', ') + ' \u2014 a wider range might do better.' : 'No variable ends at a bound.');
    const ul = document.createElement('ul');
    R.top.forEach((c, i) => {
      const li = document.createElement('li');
      li.className = 'mono';
      li.textContent = '#' + (i + 1) + ' score ' + fmt(c.score, 8) + (c.feasible ? ' (feasible)' : ' (infeasible)') + ', start ' + c.start;
      ul.appendChild(li);
    });
    para('Distinct top candidates:');
    rep.appendChild(ul);
    /* Figures. */
    const [eb, ew] = await Promise.all([eigOf(R.base_design), eigOf(R.winner_design)]);
    if (eb && ew) {
      drawOverlayEig('result-eig', [{ label: 'base ' + R.base_design.name, eig: eb, color: PlotColors.a },
        { label: 'winner', eig: ew, color: PlotColors.b, dash: [7, 4] }], 'Real parts and self-stable ranges');
    }
    drawOverlayGeom('result-geom', R.base_design, R.winner_design, 'base ' + R.base_design.name, 'winner');
  }

  /* The search's winner as the page's design (asking first over unsaved
   * edits); save: then saved as NAME_web_best.json. */
  function openWinner(save) {
    const R = S.result;
    if (!R) { return; }
    const file = save ? R.name + '_web_best.json' : R.winner_design.name + '.json';
    askBeforeReplacing((save ? 'Saving the winner of ' + R.name + ' as ' + file : 'Opening the winner of ' + R.name) +
      ' puts it in the editor', save ? 'Save the winner' : 'Open the winner', () => {
      S.design = Object.assign({}, R.winner_design);
      $('#save-name').value = file;
      showDesign();
      edit({});
      if (save) { saveDesign(false); } else { window.scrollTo(0, 0); }
    });
  }

  /* ---- compare ---------------------------------------------------------- */
  async function runCompare() {
    const file = $('#compare-file').value;
    const r = await get('/api/design?file=' + encodeURIComponent(file));
    if (!r.ok) { showError(r.data.error); return; }
    const B = r.data.design, A = S.design;
    const [ea, eb] = await Promise.all([eigOf(A), eigOf(B)]);
    if (!ea || !eb) { showError('the eigenvalues of a design could not be computed'); return; }
    S.compare = { A, B, ea, eb };
    $('#compare-result').classList.remove('hidden');
    const la = (A.name || 'editor') + ' (editor)', lb = B.name || file;
    drawOverlayEig('compare-eig', [{ label: la, eig: ea, color: PlotColors.a }, { label: lb, eig: eb, color: PlotColors.b, dash: [7, 4] }],
      'Real parts and self-stable ranges');
    drawOverlayGeom('compare-geom', A, B, la, lb);
    const t = $('#compare-table');
    t.textContent = '';
    const h = t.insertRow();
    for (const c of ['', la, lb, 'B \u2212 A', 'unit']) { const th = document.createElement('th'); th.textContent = c; h.appendChild(th); }
    const add = (name, a, b, unit, digits) => {
      const row = t.insertRow();
      const d = (a !== null && b !== null && isFinite(a) && isFinite(b)) ? b - a : null;
      [name, fmt(a, digits || 6), fmt(b, digits || 6), d === null ? '' : (d > 0 ? '+' : '') + fmt(d, 4), unit].forEach((c) => { row.insertCell().textContent = c; });
      if (d !== null && Math.abs(d) > 1e-12 * Math.max(1, Math.abs(a))) { row.className = 'changed'; }
    };
    add('lowest stable speed', ea.lowest_stable_speed, eb.lowest_stable_speed, 'm/s');
    add('weave speed', ea.weave_speed, eb.weave_speed, 'm/s');
    add('capsize speed', ea.capsize_speed, eb.capsize_speed, 'm/s');
    add('total mass', ea.total.mass, eb.total.mass, 'kg');
    add('fork offset', ea.total.fork_offset, eb.total.fork_offset, 'm');
    for (const p of S.params) {
      add(p.name, toShown(p.name, A[p.name]), toShown(p.name, B[p.name]), shownUnit(p.name, p.unit));
    }
    for (const q of ['kF', 'kR', 'xB_frac', 'uH', 'hH']) {
      add(q, ea.quantities[q], eb.quantities[q], shownUnit(q, S.quantUnits[q] || ''));
    }
  }

  /* ---- wiring ----------------------------------------------------------- */
  function tabs() {
    document.querySelectorAll('.tab').forEach((b) => {
      b.addEventListener('click', () => {
        document.querySelectorAll('.tab').forEach((x) => x.classList.toggle('active', x === b));
        for (const id of ['sim', 'search', 'compare']) {
          $('#tab-' + id).classList.toggle('hidden', id !== b.dataset.tab);
        }
        if (b.dataset.tab === 'sim') { scheduleSim(); }
        if (b.dataset.tab === 'search' && S.result) { showResult(); }
        if (b.dataset.tab === 'compare' && S.compare) { runCompare(); }
      });
    });
  }

  function wire() {
    $('#load-btn').addEventListener('click', () => loadDesign($('#design-file').value));
    $('#save-btn').addEventListener('click', () => saveDesign(false));
    $('#banner-close').addEventListener('click', () => { clearBanner(); errorShown = false; });
    ['#banner-action', '#banner-action2'].forEach((id, i) => {
      $(id).addEventListener('click', () => { const a = bannerActions[i]; clearBanner(); if (a) { a.fn(); } });
    });
    $('#v-from').addEventListener('change', () => edit({}));
    $('#v-to').addEventListener('change', () => edit({}));
    $('#y-lim').addEventListener('input', () => { $('#y-lim-val').textContent = $('#y-lim').value; drawEig(); });
    const speedIn = $('#sim-speed'), speedRange = $('#sim-speed-range');
    speedIn.addEventListener('input', () => { speedRange.value = speedIn.value; drawEig(); scheduleSim(); });
    speedRange.addEventListener('input', () => { speedIn.value = speedRange.value; drawEig(); scheduleSim(); });
    for (const id of ['#sim-fb', '#sim-duration', '#sim-x0', '#sim-model', '#sim-hold', '#sim-auto', '#sim-sched']) {
      $(id).addEventListener('change', scheduleSim);
    }
    $('#sim-gain').addEventListener('change', () => { $('#sim-auto').checked = false; scheduleSim(); });
    $('#config-open').addEventListener('click', openConfig);
    $('#search-run').addEventListener('click', runSearch);
    $('#search-cancel').addEventListener('click', cancelSearch);
    $('#result-open').addEventListener('click', () => openWinner(false));
    $('#result-save').addEventListener('click', () => openWinner(true));
    $('#compare-btn').addEventListener('click', runCompare);
    window.addEventListener('resize', () => { drawEig(); drawGeom(); scheduleSim(); });
    tabs();
  }

  async function start() {
    wire();
    const pr = await get('/api/params');
    if (!pr.ok) { showError(pr.data.error); return; }
    S.params = pr.data.params;
    pr.data.quantities.forEach((q) => { S.quantUnits[q.name] = q.unit; });
    buildTable();
    buildSliders();
    await refreshList();
    const first = S.designs.some((d) => d.file === 'benchmark.json') ? 'benchmark.json' : (S.designs[0] || {}).file;
    if (first) {
      await loadDesign(first);
    } else {
      banner('the designs folder holds no design file', 'warn');
    }
    const search = await get('/api/search');
    if (search.ok && search.data.state === 'running') { poll(); }
    /* For the browser test: redraws from the state as it is. */
    window.bikePage = { redraw: () => { drawEig(); drawGeom(); } };
    document.body.dataset.ready = '1';
  }

  document.addEventListener('DOMContentLoaded', start);
})();
