// The page's one adapter to the gyrowave package (runs in the Web Worker).
//
// Everything the page asks of the Rust code goes through this file: which package functions
// exist, their option names and their result shapes. When a binding lands or changes, this is
// the one file to edit. `gyrowave/core` is resolved at build time (www/build.mjs) to the
// package's `core.js` in pkg/ (the entry without automatic initialisation, for workers that
// bring the wasm themselves); index.d.ts there documents every function used here.
//
// Bindings used:
//   synthesize, denoise, estimateNoise, wavelets,   required
//   readLog (ParsedLog: timeValues, rateValues,
//   rewrite, free), writeCsv, analyseTime
//   allan, noiseTerms                               used when the build has them; otherwise
//                                                   the page says the Allan deviation is not
//                                                   in this build (they are not bound yet)

import * as gw from 'gyrowave/core';
import { fitScales } from './config.js';

export const has = { allan: false };

/** True unless calling `probe` says the binding is missing from this build. */
function available(probe) {
  try {
    probe();
    return true;
  } catch (e) {
    return !/not available in this build|is not a function|is not defined/.test(String(e && e.message));
  }
}

/** Instantiates the wasm module (a WebAssembly.Module or its bytes) and sees what it has. */
export async function initEngine(module) {
  await gw.init(module);
  has.allan = typeof gw.allan === 'function' && typeof gw.noiseTerms === 'function'
    && available(() => gw.allan(new Float64Array(16).map((_, i) => i % 3), { sampleRate: 1 }));
}

export const version = () => gw.version();
export const wavelets = () => Array.from(gw.wavelets());

// Logs are fed to the Rust reader (LogReader) in 4 MiB chunks, as the CLI does, so that
// only a chunk at a time is copied into wasm memory (which never shrinks) instead of the
// whole file next to its parsed columns. The result is the same as readLog on the whole
// file (tests/log.rs checks any chunking). The file itself is read whole first: reading it in
// slices while parsing, which would overlap the two, measured slower on 2 shared cores
// (0.72 s instead of 0.55 s for 104 MB), as each slice is a round trip to the browser.
const CHUNK = 4 << 20;

/**
 * Reads a text log held in memory (every numeric column) into
 * { header, timeColumn|null, timeScale, columns: Map<index, Float64Array>, numericColumns,
 *   rateColumns, rows, dialect, warnings, dataStartLine, sampling, timing }.
 * @throws {Error} a message for the user that names the line and column when it can.
 */
export function readLog(bytes, readMs = 0) {
  const t0 = performance.now();
  const reader = new gw.LogReader({});
  let r;
  try {
    reader.sizeHint(bytes.length);
    for (let off = 0; off < bytes.length; off += CHUNK) reader.push(bytes.subarray(off, off + CHUNK));
    r = reader.finish();
  } finally {
    reader.free();
  }
  return wrapLog(r, bytes, { readMs, parseMs: performance.now() - t0 });
}

/** readLog for a File (or Blob); its bytes are kept for the CSV download. */
export async function readLogFile(file) {
  const t0 = performance.now();
  const bytes = new Uint8Array(await file.arrayBuffer());
  return readLog(bytes, performance.now() - t0);
}

function wrapLog(r, bytes, timing) {
  const t1 = performance.now();
  const columns = new Map();
  const timeColumn = r.timeColumn ?? null;
  if (timeColumn != null) columns.set(timeColumn, r.timeValues());
  const rateColumns = Array.from(r.rateColumns);
  rateColumns.forEach((c, k) => columns.set(c, r.rateValues(k)));
  const t2 = performance.now();
  // The time column's sampling, computed where the column already is (no copy into wasm).
  let samp = null;
  if (timeColumn != null) {
    try {
      samp = { ok: true, ...r.sampling() };
    } catch (e) {
      samp = { ok: false, problem: e.message };
    }
  }
  return {
    header: Array.from(r.header), timeColumn, timeScale: r.timeScale, columns,
    numericColumns: [...columns.keys()].sort((a, b) => a - b), rateColumns,
    rows: r.rows, dialect: r.dialect, warnings: Array.from(r.warnings), dataStartLine: r.dataStartLine,
    sampling: samp,
    timing: { ...timing, columnsMs: t2 - t1, samplingMs: performance.now() - t2 },
    _native: r, _bytes: bytes,
  };
}

/** Frees what a log holds in wasm memory (the Rust reader's ParsedLog). */
export function release(log) {
  if (log && log._native) {
    log._native.free();
    log._native = null;
  }
}

/**
 * The original file with the given columns' numbers replaced (index → values), every other
 * byte unchanged (header, time column, comments, line endings), as Blob parts: the package's
 * rewriter in 1 MiB chunks, so that neither the original nor the output is ever whole in
 * WebAssembly memory.
 */
export function rewriteColumns(log, replacements) {
  const list = [...replacements].map(([column, values]) => ({ column, values }));
  const w = log._native.rewriter(list);
  const bytes = log._bytes;
  const parts = [];
  try {
    for (let at = 0; at < bytes.length; at += 1 << 20) parts.push(w.push(bytes.subarray(at, at + (1 << 20))));
    parts.push(w.finish());
  } finally {
    w.free();
  }
  return parts;
}

/** A plain CSV (header row + one row per sample) as bytes. */
export function writeCsv(names, columns) {
  return gw.writeCsv(names, columns);
}

/**
 * Sampling of a time column (values × scale = seconds):
 * { ok, problem?, sampleRate, interval, samples, duration, irregular, gaps, largestGap,
 *   nonMonotonic } (the package's `Sampling`, plus ok/problem).
 */
export function sampling(values, scale = 1) {
  let t = values;
  if (scale !== 1) { t = new Float64Array(values.length); for (let i = 0; i < t.length; i++) t[i] = values[i] * scale; }
  try {
    return { ok: true, ...gw.analyseTime(t) };
  } catch (e) {
    return { ok: false, problem: e.message };
  }
}

/** bias + Kasdin 1/f^γ (driving variance q) + white noise, seeded. */
export function synthesize({ length, gamma, q, sigmaW2, bias = 0, seed }) {
  return gw.synthesize({ length, gamma, q, sigmaW2, bias, seed });
}

/**
 * The options the page passes to the package's `denoise` for its configuration `o` (a use
 * case's preset, if any, and every option of the Advanced disclosure on top of it). This
 * object goes into the JSON report as it is, so the report says which call made the result.
 */
export function denoiseOptions(o) {
  const d = {};
  if (o.preset) d.preset = o.preset;
  Object.assign(d, {
    wavelet: o.wavelet, level: o.level, threshold: o.threshold, rule: o.rule, transform: o.transform,
    mode: o.mode, robust: o.robust, noiseLevel: o.noiseLevel, detrend: o.detrend,
  });
  const scales = fitScales(o.preset, o.level);
  if (scales) d.scales = scales;
  return d;
}

/** The `estimateNoise` options that go with `denoiseOptions(o)` (same transform and fit). */
export function estimateOptions(o) {
  const { wavelet, level, transform, mode, robust, detrend, scales } = denoiseOptions(o);
  return scales ? { wavelet, level, transform, mode, robust, detrend, scales } : { wavelet, level, transform, mode, robust, detrend };
}

/**
 * One axis through the package's `denoise`: { signal: Float64Array, model|null, thresholds,
 * warnings }. `model` is the package's NoiseEstimate: { beta, gamma, sigma2, sigmaW2,
 * logLikelihood, iterations, converged, boundary, warnings, scales: [{ m, count, variance,
 * modelVariance, threshold, used, robustVariance }], method }, or null for a rule that fits
 * none (universal, level-mad; sure and bayes unless noiseLevel is 'model').
 */
export function denoise(signal, o) {
  const r = gw.denoise(signal, denoiseOptions(o));
  return { signal: r.signal, model: r.model ?? null, thresholds: Array.from(r.thresholds), warnings: Array.from(r.warnings ?? []) };
}

/** The noise model alone, with the same transform (shown for rules without a model). */
export function estimateNoise(signal, o) {
  return gw.estimateNoise(signal, estimateOptions(o));
}

/** Overlapping Allan deviation { tau, adev, error, count } on the package's default τ grid. */
export function allan(signal, { sampleRate }) {
  const r = gw.allan(signal, { sampleRate });
  return { tau: Array.from(r.tau), adev: Array.from(r.adev), error: Array.from(r.error), count: Array.from(r.count) };
}

/** IEEE Std 952 terms read off an Allan deviation: { slope: {q,n,b,k,r}, fit, fitCurve }. */
export function noiseTerms(a, { sampleRate, unit }) {
  const r = gw.noiseTerms(a, { sampleRate, unit });
  const norm = (t) => {
    const o = {};
    for (const k of ['q', 'n', 'b', 'k', 'r']) {
      const v = t[k] ?? t[k.toUpperCase()];
      o[k] = { value: v.value, unit: v.unit, tau: v.tau ?? null, present: v.present };
    }
    return o;
  };
  return { slope: norm(r.slope), fit: norm(r.fit), fitCurve: Array.from(r.fitCurve ?? []) };
}
