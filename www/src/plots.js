// The three plots (uPlot, bundled from npm and served locally).
//  1. signal: raw vs denoised over time, min/max-decimated by the worker for the visible range,
//     zoom by dragging, double-click (or "Reset zoom") for the whole log, residual on demand;
//  2. wavelet variance per scale with the fitted model and its two components (log y);
//  3. Allan deviation raw vs denoised (log-log) with N, B, K marked where they are read.

import uPlot from 'uplot';
import { fmt } from './shared.js';

export const COLORS = {
  raw: '#8a99ad',
  den: '#c2410c',
  res: '#15803d',
  model: '#1d4ed8',
  fractal: '#7c3aed',
  white: '#0f766e',
  fit: '#6b7280',
  ink: '#1f2937',
};

const font = '12px system-ui, sans-serif';
const axisBase = { stroke: COLORS.ink, font, labelFont: 'bold 12px system-ui, sans-serif', grid: { stroke: '#e5e7eb', width: 1 }, ticks: { stroke: '#d1d5db', width: 1 } };

const widthOf = (el) => Math.max(320, Math.floor(el.getBoundingClientRect().width));

/** Superscript-free tick labels for log axes: 1e-3 → "10⁻³", 2e-3 → "2e-3". */
function logTicks(u, splits) {
  return splits.map((v) => {
    if (v == null) return '';
    const e = Math.log10(v);
    if (Math.abs(e - Math.round(e)) < 1e-9) return fmt(10 ** Math.round(e), 1).replace(/^1×/, '');
    return '';
  });
}

/**
 * The signal plot. `fetchView(x0, x1, buckets)` resolves to { x, raw, den, res, exact };
 * x0 = x1 = null means the whole log.
 */
export class SignalPlot {
  constructor(el, { xLabel, unit, fetchView, showResidual, onView }) {
    this.el = el;
    this.fetchView = fetchView;
    this.onView = onView || (() => {});
    this.showResidual = showResidual;
    this.xLabel = xLabel;
    this.unit = unit;
    this.seq = 0;
    this.range = null; // [x0, x1] asked for the data currently set, null = full
    this.ownRange = null; // the x range this plot last set itself
    this.data = null;
    this.plot = null;
  }

  build() {
    if (this.plot) this.plot.destroy();
    const self = this;
    const opts = {
      width: widthOf(this.el),
      height: 300,
      scales: { x: { time: false }, y: {}, res: {} },
      series: [
        { label: 'time (s)', value: (u, v) => (v == null ? '—' : fmt(v, 7)) },
        // The residual is drawn first, under the two signals, and lighter.
        { label: 'removed noise (right axis)', stroke: 'rgba(21, 128, 61, 0.55)', width: 1, scale: 'res', show: this.showResidual, value: (u, v) => fmt(v) },
        { label: 'raw', stroke: COLORS.raw, width: 1, value: (u, v) => fmt(v) },
        { label: 'denoised', stroke: COLORS.den, width: 1.5, value: (u, v) => fmt(v) },
      ],
      axes: [
        { ...axisBase, label: this.xLabel, values: (u, s) => s.map((v) => fmt(v, 6)) },
        { ...axisBase, label: `rate (${this.unit})`, size: 70, values: (u, s) => s.map((v) => fmt(v, 3)) },
        { ...axisBase, scale: 'res', side: 1, label: 'removed noise', size: 70, grid: { show: false }, show: this.showResidual, values: (u, s) => s.map((v) => fmt(v, 3)) },
      ],
      cursor: { drag: { x: true, y: false, setScale: true }, bind: { dblclick: () => null } },
      legend: { live: true },
      hooks: {
        setScale: [(u, key) => {
          if (key !== 'x' || !self.data) return;
          const { min, max } = u.scales.x;
          // The range this plot set itself after loading data is not a new zoom.
          const own = self.ownRange;
          const same = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1e-300, Math.abs(a), Math.abs(b));
          if (own && same(min, own[0]) && same(max, own[1])) return;
          self.request(min, max);
        }],
      },
    };
    this.plot = new uPlot(opts, this.data ? this.aligned() : [[], [], [], []], this.el);
    this.plot.over.addEventListener('dblclick', () => this.request(null, null));
  }

  aligned() {
    const d = this.data;
    return [d.x, d.res, d.raw, d.den];
  }

  /** Loads the data for [x0, x1] (null, null = everything) and draws it. */
  async request(x0, x1) {
    const seq = ++this.seq;
    const buckets = Math.max(100, Math.floor(widthOf(this.el)));
    const d = await this.fetchView(x0, x1, buckets);
    if (seq !== this.seq || !d) return; // a newer request superseded this one
    this.data = d;
    this.range = x0 == null ? null : [x0, x1];
    if (!this.plot) this.build();
    this.plot.setData(this.aligned(), false);
    this.ownRange = x0 == null ? [d.x[0], d.x[d.x.length - 1]] : [Math.max(x0, d.x[0]), Math.min(x1, d.x[d.x.length - 1])];
    this.plot.batch(() => {
      this.plot.setScale('x', { min: this.ownRange[0], max: this.ownRange[1] });
      this.autoY();
    });
    this.onView(d, this.range);
  }

  /** y ranges of the visible data (setData without a reset keeps the old ones). */
  autoY() {
    const d = this.data;
    const pad = (lo, hi) => {
      if (!(hi > lo)) { const c = Number.isFinite(lo) ? lo : 0; return { min: c - 1, max: c + 1 }; }
      const p = 0.05 * (hi - lo);
      return { min: lo - p, max: hi + p };
    };
    const mm = (...arrs) => {
      let lo = Infinity, hi = -Infinity;
      for (const a of arrs) for (let i = 0; i < a.length; i++) { if (a[i] < lo) lo = a[i]; if (a[i] > hi) hi = a[i]; }
      return [lo, hi];
    };
    this.plot.setScale('y', pad(...mm(d.raw, d.den)));
    this.plot.setScale('res', pad(...mm(d.res)));
  }

  setResidual(show) {
    this.showResidual = show;
    this.build();
    if (this.data) {
      this.plot.setData(this.aligned(), false);
      this.plot.batch(() => {
        if (this.ownRange) this.plot.setScale('x', { min: this.ownRange[0], max: this.ownRange[1] });
        this.autoY();
      });
    }
  }

  resize() {
    if (!this.plot) return;
    this.plot.setSize({ width: widthOf(this.el), height: 300 });
    this.request(this.range ? this.range[0] : null, this.range ? this.range[1] : null);
  }

  destroy() {
    this.seq++;
    if (this.plot) this.plot.destroy();
    this.plot = null;
  }
}

/**
 * Wavelet variance per scale: measured s_m (filled = used in the fit, hollow = not used),
 * model σ_m² = σ²β^(−m) + σ_w² and its parts σ²β^(−m) and σ_w². With `robust`, the measured
 * points are the robust variances (MAD_m/0.6745)² the model was fitted to, and the mean
 * squares are drawn small beside them. With `fitted: false` (a rule that fits no model) only
 * the measured mean squares are drawn.
 */
export function waveletVariancePlot(el, { model, level, sampleRate, unit, fitted = true, robust = false }) {
  const ms = model.scales.map((s) => s.m);
  const pos = (v) => (v > 0 && Number.isFinite(v) ? v : null);
  const meas = (s) => (fitted && robust ? s.robustVariance : s.variance);
  const used = model.scales.map((s) => (s.used || !fitted ? pos(meas(s)) : null));
  const unused = model.scales.map((s) => (s.used || !fitted ? null : pos(meas(s))));
  const period = (m) => 2 ** (level - m + 1) / sampleRate; // detail level j = J − m + 1 spans ≈ 2^j samples
  const series = [
    { label: 'scale m', value: (u, v) => (v == null ? '—' : `${v} (≈${fmt(period(v), 3)} s)`) },
    { label: fitted && robust ? 'robust (MAD/0.6745)²' : 'measured s_m', stroke: COLORS.ink, paths: () => null, points: { show: true, size: 8, fill: COLORS.ink }, value: (u, v) => fmt(v) },
  ];
  const data = [ms, used];
  if (fitted) {
    series.push({ label: 'measured, not in fit', stroke: COLORS.ink, paths: () => null, points: { show: true, size: 8, fill: '#fff' }, value: (u, v) => fmt(v) });
    data.push(unused);
    if (robust) {
      series.push({ label: 'mean square s_m', stroke: COLORS.fit, paths: () => null, points: { show: true, size: 5, fill: COLORS.fit }, value: (u, v) => fmt(v) });
      data.push(model.scales.map((s) => pos(s.variance)));
    }
    series.push(
      { label: 'model σ_m²', stroke: COLORS.model, width: 2, value: (u, v) => fmt(v) },
      { label: 'fractal σ²β^−m', stroke: COLORS.fractal, width: 1.5, dash: [6, 4], value: (u, v) => fmt(v) },
      { label: 'white σ_w²', stroke: COLORS.white, width: 1.5, dash: [2, 3], value: (u, v) => fmt(v) },
    );
    data.push(model.scales.map((s) => pos(s.modelVariance)), ms.map((m) => pos(model.sigma2 * model.beta ** -m)), ms.map(() => pos(model.sigmaW2)));
  }
  const opts = {
    width: widthOf(el),
    height: 300,
    scales: { x: { time: false, range: [0.7, level + 0.3] }, y: { distr: 3 } },
    series,
    axes: [
      { ...axisBase, label: 'scale m (1 = coarsest) · time scale ≈ 2^(J−m+1)/fs', incrs: [1, 2, 3, 4, 6, 8], space: 40, values: (u, s) => s.map((m) => (Number.isInteger(m) ? `${m}\n${fmt(period(m), 2)} s` : '')), size: 54 },
      { ...axisBase, label: `variance (${unit})²`, size: 70, values: logTicks },
    ],
    cursor: { drag: { x: false, y: false } },
  };
  if (!fitted) {
    // Says so on the chart itself, so a screenshot or a glance cannot take it for a fit.
    opts.hooks = {
      draw: [(u) => {
        const ctx = u.ctx;
        const r = uPlot.pxRatio;
        ctx.save();
        ctx.font = `${12 * r}px system-ui, sans-serif`;
        ctx.fillStyle = COLORS.fit;
        ctx.textAlign = 'right';
        ctx.textBaseline = 'top';
        ctx.fillText('no model fitted by this rule', u.bbox.left + u.bbox.width - 6 * r, u.bbox.top + 6 * r);
        ctx.restore();
      }],
    };
  }
  return new uPlot(opts, data, el);
}

// report unit = native (input unit, τ in s) × factor; method.md §8 and src/allan/units.rs.
const TO_REPORT = {
  'deg/s': { q: 1, n: 60, b: 3600, k: 216000, r: 3600 * 3600 },
  'deg/h': { q: 1 / 3600, n: 1 / 60, b: 1, k: 60, r: 3600 },
  'rad/s': { q: 1, n: 1, b: 1, k: 1, r: 1 },
};
const BIAS_FLOOR = 0.6642824770640923; // √(2 ln 2 / π)

/** Where a slope reading sits on the Allan plot: (τ, σ) in the input unit. */
export function markerOf(key, term, unit) {
  if (!term || !term.present || term.tau == null) return null;
  const native = term.value / TO_REPORT[unit][key];
  // σ(τ) of each term's line at the τ it is read at: N/√τ at 1 s, K√(τ/3) at 3 s,
  // √3 Q/τ at √3 s, Rτ/√2 at √2 s: all equal the coefficient there; B's floor is 0.664 B.
  const sigma = key === 'b' ? BIAS_FLOOR * native : native;
  return { tau: term.tau, sigma };
}

/** Allan deviation, raw vs denoised, log-log, with the slope readings marked. */
export function allanPlot(el, { allan, terms, unit }) {
  const tau = allan.raw.tau;
  const pos = (v) => (v > 0 && Number.isFinite(v) ? v : null);
  const markers = [];
  for (const [key, label] of [['n', 'N'], ['b', 'B'], ['k', 'K']]) {
    const m = markerOf(key, terms.raw.slope[key], unit);
    if (m) markers.push({ ...m, label, color: COLORS.model });
    const d = markerOf(key, terms.den.slope[key], unit);
    if (d) markers.push({ ...d, label, color: COLORS.den });
  }
  const opts = {
    width: widthOf(el),
    height: 300,
    scales: { x: { time: false, distr: 3 }, y: { distr: 3 } },
    series: [
      { label: 'τ (s)', value: (u, v) => (v == null ? '—' : fmt(v)) },
      { label: 'raw', stroke: COLORS.model, width: 2, points: { show: true, size: 5 }, value: (u, v) => fmt(v) },
      { label: 'denoised', stroke: COLORS.den, width: 2, points: { show: true, size: 5 }, value: (u, v) => fmt(v) },
      { label: 'model fit (raw)', stroke: COLORS.fit, width: 1, dash: [5, 4], value: (u, v) => fmt(v) },
    ],
    axes: [
      { ...axisBase, label: 'averaging time τ (s)', values: logTicks },
      { ...axisBase, label: `Allan deviation (${unit})`, size: 70, values: logTicks },
    ],
    cursor: { drag: { x: false, y: false } },
    hooks: {
      draw: [(u) => {
        const ctx = u.ctx;
        const r = uPlot.pxRatio;
        ctx.save();
        ctx.font = `bold ${12 * r}px system-ui, sans-serif`;
        ctx.textBaseline = 'bottom';
        for (const m of markers) {
          const x = u.valToPos(m.tau, 'x', true);
          const y = u.valToPos(m.sigma, 'y', true);
          if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
          if (x < u.bbox.left || x > u.bbox.left + u.bbox.width || y < u.bbox.top || y > u.bbox.top + u.bbox.height) continue;
          ctx.fillStyle = '#fff';
          ctx.strokeStyle = m.color;
          ctx.lineWidth = 2 * r;
          ctx.beginPath();
          ctx.rect(x - 5 * r, y - 5 * r, 10 * r, 10 * r);
          ctx.fill();
          ctx.stroke();
          ctx.fillStyle = m.color;
          ctx.fillText(m.label, x + 7 * r, y - 4 * r);
        }
        ctx.restore();
      }],
    },
  };
  return new uPlot(opts, [tau, tau.map((_, i) => pos(allan.raw.adev[i])), tau.map((_, i) => pos(allan.den.adev[i])), tau.map((_, i) => pos(terms.raw.fitCurve[i]))], el);
}
