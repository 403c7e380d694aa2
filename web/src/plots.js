// Live plots with uPlot: commanded vs measured roll and pitch, and each foot's load. The data
// is a ring of the last `span` seconds; the plots are redrawn a few times a second (the frames
// come at ~50 Hz; redrawing each would cost the 3D view its frame rate).
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

const COLOURS = ['#1565c0', '#ef6c00', '#2e7d32', '#c62828', '#6a1b9a', '#00838f', '#8d6e63', '#ad1457'];

// tick labels with as many decimals as the spacing of the ticks needs (0.05 apart: two), so
// that neighbours never read the same ("0 0 0") and a small one keeps its leading zero ("0.05",
// not ".05"); -0 is 0
export function tickLabels(splits) {
  const finite = splits.filter((v) => v !== null && Number.isFinite(v));
  let step = Infinity;
  for (let i = 1; i < finite.length; i++) step = Math.min(step, Math.abs(finite[i] - finite[i - 1]));
  // the fewest decimals that write the spacing exactly (0.25 apart: two, 0.5: one, 2: none)
  let decimals = 2;
  if (Number.isFinite(step) && step > 0) {
    for (decimals = 0; decimals < 4; decimals++) {
      const x = step * 10 ** decimals;
      if (x >= 1 - 1e-9 && Math.abs(x - Math.round(x)) < 1e-6 * x) break;
    }
  }
  return splits.map((v) => (v === null || !Number.isFinite(v) ? '' : (Math.abs(v) < 0.5 * 10 ** -decimals ? 0 : v).toFixed(decimals)));
}
const ticks = (u, splits) => tickLabels(splits);

// the data's range, widened to `least` = [lo, hi] at least, with 5 % of room
function yRange(lo, hi, least) {
  const a = Math.min(lo ?? least[0], least[0]), b = Math.max(hi ?? least[1], least[1]);
  const pad = 0.05 * (b - a);
  return [a - pad, b + pad];
}

class RollingPlot {
  // least: the y range always spans at least this (a flat line at 0 would get a range of 1e-6
  // and labels of six decimals)
  constructor(el, labels, dashed, least, span = 10) {
    this.span = span;
    this.data = [[], ...labels.map(() => [])];
    const series = [{}, ...labels.map((label, i) => ({
      label, stroke: COLOURS[dashed ? Math.floor(i / 2) : i % COLOURS.length],
      dash: dashed && i % 2 === 1 ? [4, 3] : undefined, width: 1.5, spanGaps: false,
    }))];
    this.plot = new uPlot({
      width: el.clientWidth || 350, height: 130, series, legend: { show: true, live: false },
      scales: { x: { time: false }, y: { range: (u, lo, hi) => yRange(lo, hi, least) } }, cursor: { show: false },
      axes: [{ size: 24, values: ticks }, { size: 44, values: ticks }],
    }, this.data, el);
    this.dirty = false;
    // as wide as its box at every size (the panel's width follows the window's)
    new ResizeObserver(() => {
      const w = el.clientWidth;
      if (w > 0 && w !== this.plot.width) this.plot.setSize({ width: w, height: 130 });
    }).observe(el);
  }

  push(t, values) {
    const d = this.data;
    d[0].push(t);
    for (let i = 0; i < values.length; i++) d[i + 1].push(values[i] ?? null);
    while (d[0].length && d[0][0] < t - this.span) for (const s of d) s.shift();
    this.dirty = true;
  }

  reset() { for (const s of this.data) s.length = 0; this.dirty = true; }

  draw() { if (this.dirty) { this.plot.setData(this.data); this.dirty = false; } }
}

export class Plots {
  constructor(attitudeEl, loadsEl) {
    this.attitudeEl = attitudeEl; this.loadsEl = loadsEl;
    this.attitude = new RollingPlot(attitudeEl, ['roll cmd', 'roll meas', 'pitch cmd', 'pitch meas'], true, [-1, 1]);
    this.loads = null;
    this.lastDraw = 0;
  }

  setLegs(names) {
    this.loadsEl.textContent = '';
    this.loads = new RollingPlot(this.loadsEl, names.map((n) => `leg ${n}`), false, [0, 1]);
  }

  push(frame) {
    const c = frame.attitude_cmd, m = frame.attitude_meas || [null, null];
    this.attitude.push(frame.t, [c[0], m[0], c[1], m[1]]);
    if (this.loads && frame.loads) this.loads.push(frame.t, frame.loads);
  }

  reset() { this.attitude.reset(); if (this.loads) this.loads.reset(); }

  draw(now) {
    if (now - this.lastDraw < 200) return;
    this.lastDraw = now;
    this.attitude.draw();
    if (this.loads) this.loads.draw();
  }
}
