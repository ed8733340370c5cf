// The Web Worker: holds the log and the results, runs the package (through engine.js) and
// decimates the signals for the plots, so that the page itself never blocks.
//
// Protocol: the page posts { id, type, ... }; the worker answers { id, type: 'ok', ... } or
// { id, type: 'fail', message }, and sends { type: 'progress', fraction, label } while it runs.
// A run cannot be interrupted inside a wasm call, so "cancel" terminates this worker and the
// page starts a new one (main.js).

import * as engine from './engine.js';
import { Pyramid, decimate, lowerBound } from './decimate.js';
import { demoSpec } from './shared.js';
import { ruleHasModel } from './config.js';

const state = {
  source: null, // { kind: 'file'|'demo', name, size }
  log: null,
  result: null, // { axes: [{ column, den, pyr: {raw, den, res} }], xAt, n, log }
  cancel: false, // set by a 'cancel' message; the run stops at its next step
};

class Cancelled extends Error {}

/** Lets queued messages ('cancel', 'view') in between two steps of a run. */
async function checkpoint() {
  await new Promise((r) => setTimeout(r, 0));
  if (state.cancel) throw new Cancelled('cancelled');
}

const post = (m, transfer) => self.postMessage(m, transfer || []);
const now = () => performance.now();

const handlers = {
  async init({ wasm }) {
    let module;
    if (typeof wasm === 'string') {
      const res = await fetch(wasm);
      if (!res.ok) throw new Error(`could not load ${wasm}: HTTP ${res.status}`);
      // Streaming compilation needs the server to say application/wasm; else compile the bytes.
      module = /application\/wasm/.test(res.headers.get('content-type') || '')
        ? await WebAssembly.compileStreaming(res)
        : await WebAssembly.compile(await res.arrayBuffer());
    } else {
      module = await WebAssembly.compile(base64Bytes(wasm.base64));
    }
    await engine.initEngine(module);
    return { version: engine.version(), wavelets: engine.wavelets(), has: engine.has };
  },

  async load({ file, maxBytes }) {
    if (file.size > maxBytes) {
      throw new Error(`${file.name} is ${mb(file.size)}; this page reads logs up to ${mb(maxBytes)}. Split the log, or use the command-line tool.`);
    }
    const log = await engine.readLogFile(file);
    return openLog(log, { kind: 'file', name: file.name, size: file.size });
  },

  async demo() {
    const t0 = now();
    const spec = demoSpec();
    const cols = [];
    const time = new Float64Array(spec.length);
    for (let i = 0; i < spec.length; i++) time[i] = i / spec.sampleRate;
    cols.push(time);
    for (const ax of spec.axes) cols.push(engine.synthesize({ length: spec.length, ...ax.params }));
    const names = ['time_s', ...spec.axes.map((a) => a.name)];
    const bytes = engine.writeCsv(names, cols);
    const t1 = now();
    const info = openLog(engine.readLog(bytes), { kind: 'demo', name: 'demo-gyro-log.csv', size: bytes.length, spec });
    info.timing = { ...info.timing, synthMs: t1 - t0 };
    return info;
  },

  async run({ options }) {
    const log = state.log;
    if (!log) throw new Error('open a log first');
    const cols = options.columns;
    if (!cols.length) throw new Error('choose at least one rate column');
    for (const c of cols) if (!log.columns.has(c)) throw new Error(`column ${c} does not hold numbers`);
    const n = log.rows;
    // Sample rate and x axis.
    let fs = options.sampleRate;
    let samp = null;
    if (options.timeColumn != null) {
      samp = engine.sampling(log.columns.get(options.timeColumn), options.timeColumn === log.timeColumn ? log.timeScale : 1);
      if (fs == null) {
        if (!samp.ok) throw new Error(`cannot take the sample rate from column '${log.header[options.timeColumn]}': ${samp.problem}. Enter the sample rate.`);
        fs = samp.sampleRate;
      }
    }
    if (fs == null) throw new Error('enter the sample rate (Hz), or choose a time column');
    if (!(Number.isFinite(fs) && fs > 0)) throw new Error(`the sample rate must be a number of Hz > 0, got ${fs}`);
    let xAt;
    let xLabel;
    if (options.timeColumn != null && samp && samp.ok && samp.nonMonotonic === 0) {
      const sc = options.timeColumn === log.timeColumn ? log.timeScale : 1;
      const t = log.columns.get(options.timeColumn);
      xAt = sc === 1 ? (i) => t[i] : (i) => t[i] * sc;
      xLabel = `time (s), column '${log.header[options.timeColumn]}'`;
    } else {
      xAt = (i) => i / fs;
      xLabel = 'time (s) = sample index / sample rate';
    }

    state.cancel = false;
    const steps = cols.length * (engine.has.allan ? 3 : 1) + (ruleHasModel(options) ? 0 : cols.length);
    let done = 0;
    const step = async (label) => {
      post({ type: 'progress', fraction: done / steps, label });
      await checkpoint();
    };
    const axes = [];
    const timing = { denoiseMs: 0, allanMs: 0 };
    for (let k = 0; k < cols.length; k++) {
      const c = cols[k];
      const name = log.header[c];
      const where = `${name} (${k + 1} of ${cols.length})`;
      const raw = log.columns.get(c);
      await step(`${where}: wavelet transform, noise fit, thresholds`);
      let t0 = now();
      let d;
      try {
        d = engine.denoise(raw, options);
      } catch (e) {
        throw new Error(`column '${name}': ${e.message}`);
      }
      let model = d.model;
      const fitted = model != null;
      let modelError = null;
      done++;
      if (!model) {
        // The rule fits no model: the per-scale variances (and, for reference, the 1/f +
        // white fit) come from estimateNoise with the same transform.
        await step(`${where}: wavelet variances and a reference noise fit`);
        try {
          model = engine.estimateNoise(raw, options);
        } catch (e) {
          modelError = e.message;
        }
        done++;
      }
      timing.denoiseMs += now() - t0;
      const den = d.signal;
      const axis = {
        column: c, name, model, fitted, modelError, thresholds: d.thresholds, warnings: d.warnings,
        rawStats: stats(raw), resStats: stats(raw, den),
        allan: null, terms: null, allanError: null,
      };
      if (engine.has.allan) {
        t0 = now();
        try {
          await step(`${where}: Allan deviation of the raw signal`);
          const ar = engine.allan(raw, { sampleRate: fs });
          done++;
          await step(`${where}: Allan deviation of the denoised signal`);
          const ad = engine.allan(den, { sampleRate: fs });
          done++;
          axis.allan = { raw: ar, den: ad };
          axis.terms = {
            raw: engine.noiseTerms(ar, { sampleRate: fs, unit: options.unit }),
            den: engine.noiseTerms(ad, { sampleRate: fs, unit: options.unit }),
          };
        } catch (e) {
          if (e instanceof Cancelled) throw e;
          axis.allanError = e.message;
          done = Math.ceil(((k + 1) * steps) / cols.length);
        }
        timing.allanMs += now() - t0;
      }
      axis.pyr = { raw: new Pyramid(raw), den: new Pyramid(den), res: new Pyramid(raw, den) };
      axis.den = den;
      axes.push(axis);
    }
    post({ type: 'progress', fraction: 1, label: 'done' });
    await checkpoint();
    const old = state.result;
    state.result = { axes, xAt, n, fs, options, log };
    if (old && old.log !== log && old.log !== state.log) engine.release(old.log);
    const x0 = xAt(0);
    const x1 = xAt(n - 1);
    return {
      denoiseOptions: engine.denoiseOptions(options),
      sampleRate: fs, sampling: samp, xLabel, xRange: [x0, x1], rows: n, timing,
      source: publicSource(),
      axes: axes.map(({ pyr, den, ...a }) => a),
    };
  },

  async view({ axis, x0, x1, buckets }) {
    const r = state.result;
    if (!r) throw new Error('no result');
    const a = r.axes[axis];
    let i0 = 0;
    let i1 = r.n;
    if (x0 != null) i0 = Math.max(0, lowerBound(r.n, r.xAt, x0) - 1);
    if (x1 != null) i1 = Math.min(r.n, lowerBound(r.n, r.xAt, x1) + 1);
    if (i1 - i0 < 2) { i0 = Math.max(0, i0 - 1); i1 = Math.min(r.n, i0 + 2); }
    const d = decimate(r.xAt, [a.pyr.raw, a.pyr.den, a.pyr.res], i0, i1, buckets);
    return { x: d.x, raw: d.ys[0], den: d.ys[1], res: d.ys[2], exact: d.exact, count: i1 - i0 };
  },

  async sampling({ column }) {
    const log = state.log;
    if (!log || !log.columns.has(column)) throw new Error('no such numeric column');
    return { sampling: engine.sampling(log.columns.get(column), column === log.timeColumn ? log.timeScale : 1) };
  },

  async exportCsv() {
    const r = state.result;
    if (!r) throw new Error('run first');
    const rep = new Map();
    for (const a of r.axes) rep.set(a.column, a.den);
    const parts = engine.rewriteColumns(r.log, rep);
    return { blob: new Blob(parts, { type: 'text/csv' }) };
  },
};

/** Makes `log` (engine.readLog's) the current one and describes it for the page. */
function openLog(log, source) {
  // Only now that the log is good does it replace the previous one (bad files keep it).
  const old = state.log;
  state.log = log;
  if (old && (!state.result || state.result.log !== old)) engine.release(old);
  state.source = source;
  const preview = [];
  for (let i = 0; i < Math.min(8, log.rows); i++) {
    preview.push(log.header.map((_, c) => (log.columns.has(c) ? log.columns.get(c)[i] : null)));
  }

  return {
    source: publicSource(),
    header: log.header, rows: log.rows, timeColumn: log.timeColumn, timeScale: log.timeScale,
    numericColumns: log.numericColumns, rateColumns: log.rateColumns,
    dialect: log.dialect, warnings: log.warnings, preview, sampling: log.sampling,
    timing: log.timing,
  };
}

function publicSource() {
  const s = state.source;
  return s ? { kind: s.kind, name: s.name, size: s.size, spec: s.spec ?? null } : null;
}

/** Mean and standard deviation of a, or of a − b. */
function stats(a, b = null) {
  const n = a.length;
  let s = 0;
  for (let i = 0; i < n; i++) s += b ? a[i] - b[i] : a[i];
  const mean = s / n;
  let v = 0;
  for (let i = 0; i < n; i++) v += ((b ? a[i] - b[i] : a[i]) - mean) ** 2;
  return { mean, std: Math.sqrt(v / Math.max(1, n - 1)) };
}

function base64Bytes(b64) {
  const bin = atob(b64);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

const mb = (b) => (b >= 1 << 20 ? `${(b / (1 << 20)).toFixed(1)} MB` : `${(b / 1024).toFixed(1)} kB`);

// Messages are handled as they come (a 'view' or 'cancel' can arrive while a run waits at a
// checkpoint), but none before the engine is ready.
let engineReady = null;

self.onmessage = async (ev) => {
  const { id, type, ...args } = ev.data;
  if (type === 'cancel') { state.cancel = true; return; }
  try {
    if (type === 'init') engineReady = handlers.init(args);
    else if (!engineReady) throw new Error('the engine was not started');
    const ready = await engineReady;
    const out = type === 'init' ? ready : await handlers[type](args);
    const transfer = [];
    if (out && type === 'view') transfer.push(out.x.buffer, out.raw.buffer, out.den.buffer, out.res.buffer);
    post({ id, type: 'ok', ...out }, transfer);
  } catch (e) {
    post({ id, type: 'fail', message: e && e.message ? e.message : String(e), cancelled: e instanceof Cancelled });
  }
};
