// The page: controls, the worker, results and plots. All computing happens in the worker
// (worker.js → engine.js → the gyrowave wasm package); this thread only draws.

import { SignalPlot, waveletVariancePlot, allanPlot } from './plots.js';
import { fmt, exact } from './shared.js';
import { ADVANCED, USE_CASES, DEFAULT_USE_CASE, useCase, useCaseOptions } from './config.js';

const $ = (id) => document.getElementById(id);
const el = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v == null || v === false) continue;
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('data') || k.startsWith('aria') || k === 'role' || k === 'title' || k === 'scope' || k === 'for') e.setAttribute(k.replace(/[A-Z]/g, (c) => `-${c.toLowerCase()}`), v);
    else e[k] = v;
  }
  for (const c of children) if (c != null) e.append(c);
  return e;
};

// The options kept in localStorage (element id = key). `useCase` fills in `wavelet` and the
// Advanced options (config.js); the user can override them.
const DEFAULTS = {
  useCase: DEFAULT_USE_CASE, wavelet: 'db10', detrend: 'none', unit: 'deg/s',
  ...useCaseOptions(useCase(DEFAULT_USE_CASE), 0),
};
const STORE_KEY = 'gyrowave.options.v1';
const params = new URLSearchParams(location.search);
// Largest file the page reads: the bytes, their copy in wasm memory, the parsed columns and
// the rewritten CSV must all fit in the 4 GiB of wasm32 and the tab's memory.
// `?maxFileBytes=N` lowers it (a test hook for the "huge file" case).
const MAX_FILE_BYTES = Number(params.get('maxFileBytes')) || 512 * 1024 * 1024;
// How long Cancel waits for the worker to stop at a step before replacing it.
// `?cancelWaitMs=0` (a test hook) replaces it at once.
const CANCEL_WAIT_MS = params.has('cancelWaitMs') ? Number(params.get('cancelWaitMs')) : 4000;

const app = {
  worker: null,
  ready: null,
  engine: null, // { version, wavelets, has, reader }
  pending: new Map(),
  nextId: 1,
  source: null, // { kind: 'file', file } | { kind: 'demo' }
  loaded: null, // the worker's description of the current log
  result: null, // the last good run
  axis: 0,
  running: false,
  signal: null,
  wvar: null,
  allan: null,
};
window.gyrowave = app; // for the benchmark script and debugging

// ---------------------------------------------------------------- worker

function workerUrl() {
  const inline = document.getElementById('gw-worker');
  if (inline) return URL.createObjectURL(new Blob([inline.textContent], { type: 'text/javascript' }));
  return 'worker.js';
}

function wasmSource() {
  const inline = document.getElementById('gw-wasm');
  return inline ? { base64: inline.textContent.trim() } : 'gyrowave_bg.wasm';
}

function startWorker() {
  const w = new Worker(workerUrl());
  app.worker = w;
  w.onmessage = (ev) => {
    const m = ev.data;
    if (m.type === 'progress') return onProgress(m);
    const p = app.pending.get(m.id);
    if (!p) return;
    app.pending.delete(m.id);
    if (m.type === 'ok') p.resolve(m);
    else p.reject(Object.assign(new Error(m.message), { cancelled: !!m.cancelled }));
  };
  w.onerror = (ev) => {
    ev.preventDefault();
    showError(`The computing engine stopped: ${ev.message || 'unknown error'}. Reload the page.`);
  };
  app.ready = call('init', { wasm: wasmSource() }).then((info) => {
    app.engine = info;
    fillWavelets(info.wavelets);
    $('build-info').textContent = `gyrowave ${info.version}`;
    document.body.dataset.engine = 'ready'; // for tests: the worker and the wasm are up
    return info;
  });
  app.ready.catch((e) => { showError(`The page could not start its computing engine: ${e.message}`); setStatus('error'); });
  return app.ready;
}

function call(type, args = {}) {
  const id = app.nextId++;
  return new Promise((resolve, reject) => {
    app.pending.set(id, { resolve, reject });
    app.worker.postMessage({ id, type, ...args });
  });
}

function restartWorker() {
  app.worker.terminate();
  for (const p of app.pending.values()) p.reject(Object.assign(new Error('cancelled'), { cancelled: true }));
  app.pending.clear();
  return startWorker();
}

// ---------------------------------------------------------------- status and messages

function setStatus(s, label = '') {
  const o = $('status');
  o.textContent = s;
  o.className = `s-${s}`;
  $('progress-label').textContent = label;
  const running = s === 'running';
  app.running = running;
  $('cancel').disabled = !running;
  $('run').disabled = running || !app.loaded;
  $('demo').disabled = running;
  $('file-input').disabled = running;
  if (!running) $('progress').value = s === 'done' ? 1 : 0;
}

function onProgress({ fraction, label }) {
  $('progress').value = fraction;
  if (app.running) $('progress-label').textContent = label;
}

function showError(msg) {
  const e = $('error');
  e.textContent = msg;
  e.hidden = false;
}

function clearError() {
  $('error').hidden = true;
  $('error').textContent = '';
}

// ---------------------------------------------------------------- options

/** The value of an option's control (level a number, robust a boolean). */
function readOption(k) {
  const v = $(k).value;
  if (k === 'level') return Number(v);
  if (k === 'robust') return v === 'true';
  return v;
}

function writeOption(k, v) {
  const input = $(k);
  if (input.tagName === 'SELECT' && ![...input.options].some((op) => op.value === String(v))) {
    if (k === 'useCase') return; // a use case this page no longer offers: keep the default
    input.append(el('option', { value: String(v), text: String(v) }));
  }
  input.value = String(v);
}

function loadOptions() {
  $('useCase').replaceChildren(...USE_CASES.map((u) => el('option', { value: u.id, text: u.label })));
  let saved = {};
  try { saved = JSON.parse(localStorage.getItem(STORE_KEY) || '{}') || {}; } catch { saved = {}; }
  if (typeof saved !== 'object' || Array.isArray(saved)) saved = {};
  const o = { ...DEFAULTS, ...saved };
  for (const k of Object.keys(DEFAULTS)) writeOption(k, o[k]);
  showUseCase();
}

function saveOptions() {
  const o = {};
  for (const k of Object.keys(DEFAULTS)) o[k] = readOption(k);
  try { localStorage.setItem(STORE_KEY, JSON.stringify(o)); } catch { /* storage off: nothing remembered */ }
}

/** The use case's values for this log (its "largest level" needs the log's length). */
const caseValues = (u, rows = app.loaded ? app.loaded.rows : 0) => ({ wavelet: 'db10', ...useCaseOptions(u, rows) });

/** The options that differ from what the chosen use case sets: [[key, value], ...]. */
function changedOptions() {
  const want = caseValues(useCase($('useCase').value));
  return Object.keys(want).filter((k) => readOption(k) !== want[k]).map((k) => [k, readOption(k)]);
}

/** Fills in the use case's values, the wavelet too (every recommendation is db10's). */
function applyUseCase() {
  const want = caseValues(useCase($('useCase').value));
  for (const [k, v] of Object.entries(want)) writeOption(k, v);
  saveOptions();
  showUseCase();
}

/** The explanation next to the use case, and what the user changed from it. */
function showUseCase() {
  const u = useCase($('useCase').value);
  $('use-case-explain').textContent = u.explain;
  const changed = changedOptions();
  const p = $('use-case-changes');
  p.hidden = changed.length === 0;
  p.replaceChildren(...(changed.length ? [
    `Changed from the use case: ${changed.map(([k, v]) => `${OPTION_NAMES[k] || k} ${v}`).join(', ')}. `,
    el('button', { type: 'button', class: 'link small', text: 'Use the use case’s values', onclick: applyUseCase }),
  ] : []));
  $('noiseLevel').disabled = !(['sure', 'bayes', 'wiener'].includes(readOption('rule')));
}

const OPTION_NAMES = { wavelet: 'wavelet', rule: 'rule', threshold: 'threshold', transform: 'transform', mode: 'mode', robust: 'robust fit', noiseLevel: 'noise level', level: 'J =' };

function fillWavelets(names) {
  const sel = $('wavelet');
  const cur = sel.value || DEFAULTS.wavelet;
  sel.replaceChildren(...names.map((n) => el('option', { value: n, text: n })));
  sel.value = names.includes(cur) ? cur : DEFAULTS.wavelet;
  showUseCase();
}

function gatherOptions() {
  const columns = [...document.querySelectorAll('#rate-col-list input:checked')].map((i) => Number(i.value));
  const tc = $('time-col').value;
  const srText = $('sample-rate').value.trim();
  const level = Number($('level').value);
  if (!Number.isInteger(level) || level < 1) throw new Error(`Levels J must be a whole number ≥ 1, got '${$('level').value}'.`);
  let sampleRate = null;
  if (srText !== '') {
    sampleRate = Number(srText);
    if (!(Number.isFinite(sampleRate) && sampleRate > 0)) throw new Error(`The sample rate must be a number of Hz > 0, got '${srText}'.`);
  }
  if (!columns.length) throw new Error('Choose at least one rate column.');
  const u = useCase($('useCase').value);
  const o = {
    columns, timeColumn: tc === '' ? null : Number(tc), sampleRate,
    useCase: u.id, preset: u.preset || null, changed: changedOptions().map(([k]) => k),
    wavelet: $('wavelet').value, detrend: $('detrend').value, unit: $('unit').value,
  };
  for (const k of ADVANCED) o[k] = readOption(k);
  o.level = level;
  return o;
}

// ---------------------------------------------------------------- loading

async function openFile(file) {
  if (!file || app.running) return;
  performance.mark('gw:file-chosen');
  clearError();
  $('progress-label').textContent = `reading ${file.name}…`;
  try {
    await app.ready;
    const info = await call('load', { file, maxBytes: MAX_FILE_BYTES });
    app.source = { kind: 'file', file };
    showLoaded(info);
  } catch (e) {
    if (e.cancelled) return;
    showError(`Could not read ${file.name}: ${e.message}${app.result ? '\nThe results below are still those of the previous log.' : ''}`);
    setStatus('error');
  } finally {
    $('file-input').value = '';
  }
}

async function openDemo() {
  if (app.running) return;
  performance.mark('gw:file-chosen');
  clearError();
  $('progress-label').textContent = 'making the demo log…';
  try {
    await app.ready;
    const info = await call('demo');
    app.source = { kind: 'demo' };
    showLoaded(info);
  } catch (e) {
    if (e.cancelled) return;
    showError(`Could not make the demo log: ${e.message}`);
    setStatus('error');
  }
}

function showLoaded(info) {
  // A use case with "the largest level" follows the log's length, unless the user set J.
  const before = app.loaded ? app.loaded.rows : 0;
  const u = useCase($('useCase').value);
  const followLevel = u.options.level === 'max' && readOption('level') === useCaseOptions(u, before).level;
  app.loaded = info;
  if (followLevel) { writeOption('level', useCaseOptions(u, info.rows).level); saveOptions(); }
  showUseCase();
  performance.mark('gw:loaded');
  const s = info.source;
  const kb = s.size >= 1 << 20 ? `${(s.size / (1 << 20)).toFixed(1)} MB` : `${(s.size / 1024).toFixed(1)} kB`;
  $('log-info').replaceChildren(
    el('b', { text: s.name }), ` · ${kb} · ${info.rows.toLocaleString('en')} rows · ${info.header.length} columns · ${info.dialect.delimiter}-separated${info.dialect.hasHeader ? ', with a header' : ', no header'}`,
    ...(s.kind === 'demo' ? [el('span', { class: 'muted', text: ' · synthetic, known parameters (see the results)' })] : []),
  );
  // Columns: time select and rate checkboxes.
  const tsel = $('time-col');
  tsel.replaceChildren(el('option', { value: '', text: 'none (enter the sample rate)' }),
    ...info.numericColumns.map((c) => el('option', { value: String(c), text: info.header[c] })));
  tsel.value = info.timeColumn == null ? '' : String(info.timeColumn);
  tsel.disabled = false;
  renderRateColumns(new Set(info.rateColumns));
  $('rate-cols').disabled = false;
  const unit = unitFromNames(info.rateColumns.map((c) => info.header[c]));
  if (unit) $('unit').value = unit;
  $('sample-rate').value = s.kind === 'demo' || info.timeColumn != null ? '' : $('sample-rate').value;
  showSampling(info.sampling, info.timeColumn);
  // Preview.
  $('preview-name').textContent = s.name;
  const head = el('tr', {}, ...info.header.map((h, c) => el('th', {
    scope: 'col', text: h,
    class: c === info.timeColumn ? 'time' : info.numericColumns.includes(c) ? null : 'off',
    title: c === info.timeColumn ? 'time column' : info.numericColumns.includes(c) ? 'numeric column' : 'text column (not read)',
  })));
  const rows = info.preview.map((r) => el('tr', {}, ...r.map((v, c) => el('td', { text: v == null ? 'text' : String(v), class: v == null ? 'off' : null }))));
  if (info.rows > info.preview.length) rows.push(el('tr', {}, el('td', { colSpan: info.header.length, class: 'off', text: `… ${(info.rows - info.preview.length).toLocaleString('en')} more rows` })));
  $('preview').replaceChildren(el('thead', {}, head), el('tbody', {}, ...rows));
  $('log-warnings').replaceChildren(...info.warnings.map((w) => el('li', { text: w })));
  $('preview-box').hidden = false;
  $('preview-box').open = true;
  setStatus('idle');
}

/** The rate unit the column names state (gyro_x_dps, rate [deg/h], wz_rad_s), if they agree. */
function unitFromNames(names) {
  const of = (n) => {
    if (/dps|deg\W?\/?\W?s(ec)?\b|deg_s\b|°\/s/i.test(n)) return 'deg/s';
    if (/dph|deg\W?\/?\W?h(r|our)?\b|deg_h\b|°\/h/i.test(n)) return 'deg/h';
    if (/rad\W?\/?\W?s(ec)?\b|rad_s\b|rps\b/i.test(n)) return 'rad/s';
    return null;
  };
  const units = new Set(names.map(of));
  return units.size === 1 ? [...units][0] : null;
}

function renderRateColumns(checked) {
  const info = app.loaded;
  const tc = $('time-col').value === '' ? null : Number($('time-col').value);
  const list = info.numericColumns.filter((c) => c !== tc);
  $('rate-col-list').replaceChildren(...(list.length ? list.map((c) => el('label', {},
    el('input', { type: 'checkbox', value: String(c), checked: checked.has(c) }), info.header[c])) : [el('span', { class: 'muted', text: 'No numeric column besides the time column.' })]));
}

function showSampling(s, column) {
  const p = $('sampling-info');
  if (column == null) { p.textContent = 'No time column: enter the sample rate.'; return; }
  if (!s) { p.textContent = ''; return; }
  if (!s.ok) { p.textContent = `The time column cannot give the sample rate: ${s.problem}. Enter it.`; return; }
  const bits = [`${fmt(s.sampleRate, 6)} Hz from the time column (median interval ${fmt(s.interval, 6)} s)`];
  if (s.gaps) bits.push(`${s.gaps.toLocaleString('en')} gap${s.gaps > 1 ? 's' : ''} (longest ${fmt(s.largestGap, 4)} s)`);
  if (s.nonMonotonic) bits.push(`${s.nonMonotonic.toLocaleString('en')} repeated or backward time stamp${s.nonMonotonic > 1 ? 's' : ''}`);
  if (s.irregular > s.gaps) bits.push(`${(s.irregular - s.gaps).toLocaleString('en')} interval${s.irregular - s.gaps > 1 ? 's' : ''} off by more than 1 %`);
  if (!s.irregular && !s.nonMonotonic) bits.push('uniform');
  p.textContent = `${bits.join(' · ')}. Type a rate to override.`;
}

async function onTimeColumnChange() {
  const checked = new Set([...document.querySelectorAll('#rate-col-list input:checked')].map((i) => Number(i.value)));
  renderRateColumns(checked);
  const v = $('time-col').value;
  if (v === '') return showSampling(null, null);
  try {
    const r = await call('sampling', { column: Number(v) });
    showSampling(r.sampling, Number(v));
  } catch (e) {
    showSampling({ ok: false, problem: e.message }, Number(v));
  }
}

// ---------------------------------------------------------------- running

async function run() {
  if (app.running || !app.loaded) return;
  clearError();
  let options;
  try {
    options = gatherOptions();
  } catch (e) {
    showError(e.message);
    setStatus('error');
    return;
  }
  saveOptions();
  performance.mark('gw:run-start');
  setStatus('running', 'starting…');
  $('progress').value = 0;
  try {
    const res = await call('run', { options });
    const loaded = app.loaded;
    app.result = { ...res, options, loaded, demo: loaded.source.kind === 'demo' ? loaded.source.spec : null };
    app.axis = 0;
    await showResults();
    performance.mark('gw:plots-drawn');
    setStatus('done', `${res.rows.toLocaleString('en')} samples × ${res.axes.length} axis${res.axes.length > 1 ? 'es' : ''} in ${((res.timing.denoiseMs + res.timing.allanMs) / 1000).toFixed(2)} s`);
  } catch (e) {
    if (e.cancelled) { if (app.onCancelled) app.onCancelled(true); return; }
    showError(`The run failed: ${e.message}${app.result ? '\nThe results below are those of the previous run.' : ''}`);
    setStatus('error');
  }
}

async function cancel() {
  if (!app.running) return;
  $('progress-label').textContent = 'cancelling…';
  app.worker.postMessage({ type: 'cancel' });
  // The worker stops at its next step (between wasm calls). If a single call takes longer,
  // the worker is replaced: the log is read again and results of earlier runs are dropped.
  const stopped = await Promise.race([
    new Promise((r) => { app.onCancelled = r; }),
    new Promise((r) => setTimeout(() => r(false), CANCEL_WAIT_MS)),
  ]);
  app.onCancelled = null;
  if (!stopped) {
    restartWorker();
    clearResults();
    app.loaded = null; // the new worker has no log until it has read it again
    setStatus('cancelled', 'stopped; reading the log again…');
    const src = app.source;
    try {
      await app.ready;
      const info = src.kind === 'file' ? await call('load', { file: src.file, maxBytes: MAX_FILE_BYTES }) : await call('demo');
      showLoaded(info);
    } catch (e) {
      showError(`Could not read the log again: ${e.message}`);
    }
  }
  setStatus('cancelled');
}

function clearResults() {
  app.result = null;
  for (const k of ['signal', 'wvar', 'allan']) if (app[k]) { app[k].destroy(); app[k] = null; }
  $('results-box').hidden = true;
  $('placeholder').hidden = false;
}

// ---------------------------------------------------------------- results

const PARAM_ROWS = [
  ['beta', 'β = 2^γ', (m) => m.beta],
  ['gamma', 'γ (spectral exponent)', (m) => m.gamma],
  ['sigma2', 'σ² (fractal part)', (m) => m.sigma2, '²'],
  ['sigmaw2', 'σ_w² (white part)', (m) => m.sigmaW2, '²'],
  ['loglik', 'log-likelihood', (m) => m.logLikelihood],
];

async function showResults() {
  const r = app.result;
  $('preview-box').open = false; // the results take the first screen; the preview stays one click away
  $('placeholder').hidden = true;
  $('results-box').hidden = false;
  const o = r.options;
  const uc = useCase(o.useCase);
  $('results-for').textContent = `· ${r.source.name} · ${r.rows.toLocaleString('en')} samples at ${fmt(r.sampleRate, 6)} Hz · ${configText(o)} · use case: ${uc.label}${o.changed.length ? ` (changed: ${o.changed.map((k) => OPTION_NAMES[k] || k).join(', ')})` : ''}`;
  const u = r.options.unit;
  const noFit = r.axes.some((a) => !a.fitted);
  $('model-note').hidden = !noFit;
  $('model-note').textContent = noFit
    ? `The rule '${o.rule}'${['sure', 'bayes', 'wiener'].includes(o.rule) ? ` with noise level '${o.noiseLevel}'` : ''} fits no noise model: the parameters below are a separate fit of the 1/f + white model (estimateNoise, same wavelet, level and transform), for reference; the thresholds did not use it.`
    : '';
  // Parameter table: one column per axis; the first axis carries the test hooks.
  const head = el('tr', {}, el('th', { scope: 'col', text: 'parameter' }), ...r.axes.map((a) => el('th', { scope: 'col', text: a.name })));
  const body = [];
  for (const [key, label, get, sq] of PARAM_ROWS) {
    body.push(el('tr', {}, el('th', { scope: 'row', text: sq ? `${label}, (${u})²` : label }), ...r.axes.map((a, i) => {
      const v = a.model ? get(a.model) : null;
      return el('td', { text: fmt(v, key === 'loglik' ? 8 : 4), title: exact(v), dataValue: exact(v), dataTestid: i === 0 && key !== 'loglik' ? `result-${key}` : null });
    })));
  }
  const none = () => el('td', { class: 'muted', text: '—' });
  body.push(el('tr', {}, el('th', { scope: 'row', text: 'iterations / converged' }), ...r.axes.map((a) => (!a.model ? none() : el('td', {},
    `${a.model.iterations} / `, el('span', { class: a.model.converged ? 'ok' : 'no', text: a.model.converged ? 'yes' : 'no' }))))));
  body.push(el('tr', {}, el('th', { scope: 'row', text: 'on a boundary' }), ...r.axes.map((a) => (!a.model ? none() : el('td', {},
    ...(a.model.boundary.length ? a.model.boundary.map((b) => el('span', { class: 'flag', text: b, title: `${b} sits on an edge of its domain` })) : ['none']))))));
  body.push(el('tr', {}, el('th', { scope: 'row', text: 'white noise as ARW, from σ_w²' }), ...r.axes.map((a) => (!a.model ? none() : el('td', { text: arwText(a.model.sigmaW2, r.sampleRate, u) })))));
  if (noFit) body.push(el('tr', { class: 'sub' }, el('th', { scope: 'row', text: 'model used by the rule' }), ...r.axes.map((a) => el('td', { text: a.fitted ? 'yes' : 'no (reference fit)' }))));
  if (r.demo) {
    const known = (a) => r.demo.axes.find((d) => d.name === a.name)?.params;
    body.push(el('tr', { class: 'sub' }, el('th', { scope: 'row', text: 'demo: known γ' }), ...r.axes.map((a) => el('td', { text: known(a) ? fmt(known(a).gamma) : '—' }))));
    body.push(el('tr', { class: 'sub' }, el('th', { scope: 'row', text: `demo: known σ_w², (${u})²` }), ...r.axes.map((a) => el('td', { text: known(a) ? fmt(known(a).sigmaW2) : '—' }))));
  }
  $('params').replaceChildren(el('thead', {}, head), el('tbody', {}, ...body));
  const warns = [];
  for (const a of r.axes) {
    for (const w of new Set([...(a.warnings || []), ...((a.model && a.model.warnings) || [])])) warns.push(`${a.name}: ${w}`);
    if (a.modelError) warns.push(`${a.name}: no reference noise fit: ${a.modelError}`);
    if (a.allanError) warns.push(`${a.name}: Allan deviation: ${a.allanError}`);
  }
  if (!app.engine.has.allan) warns.push('This build of the package has no Allan deviation yet: the Allan plot and terms are empty.');
  if (r.sampling && r.sampling.ok && r.sampling.gaps) warns.push(`The time column has ${r.sampling.gaps} gaps: the transform and the Allan deviation treat the samples as evenly spaced.`);
  $('run-warnings').replaceChildren(...warns.map((w) => el('li', { text: w })));
  // Axis tabs.
  $('axis-tabs').replaceChildren(...r.axes.map((a, i) => el('button', {
    type: 'button', role: 'tab', text: a.name, ariaSelected: String(i === app.axis),
    onclick: () => selectAxis(i),
  })));
  await drawAxis();
}

function arwText(sigmaW2, fs, unit) {
  // White noise of variance σ_w² at rate fs is angle random walk N = σ_w/√fs (unit·√s).
  const n = Math.sqrt(sigmaW2 / fs);
  if (unit === 'deg/s') return `${fmt(n * 60)} deg/√h`;
  if (unit === 'deg/h') return `${fmt(n / 60)} deg/√h`;
  return `${fmt(n)} rad/√s`;
}

async function selectAxis(i) {
  app.axis = i;
  [...$('axis-tabs').children].forEach((b, k) => b.setAttribute('aria-selected', String(k === i)));
  await drawAxis();
}

async function drawAxis() {
  const r = app.result;
  const a = r.axes[app.axis];
  const u = r.options.unit;
  for (const k of ['signal', 'wvar', 'allan']) if (app[k]) { app[k].destroy(); app[k] = null; }
  ['plot-signal', 'plot-wvar', 'plot-allan'].forEach((id) => $(id).replaceChildren());
  const axisIndex = app.axis;
  app.signal = new SignalPlot($('plot-signal'), {
    xLabel: r.xLabel, unit: u, showResidual: $('show-residual').checked,
    fetchView: async (x0, x1, buckets) => {
      try {
        return await call('view', { axis: axisIndex, x0, x1, buckets });
      } catch (e) {
        if (!e.cancelled) $('signal-info').textContent = `cannot redraw: ${e.message}`;
        return null;
      }
    },
    onView: (d) => {
      $('signal-info').textContent = d.exact
        ? `${d.count.toLocaleString('en')} samples shown`
        : `${d.count.toLocaleString('en')} samples, min/max per pixel column`;
    },
  });
  await app.signal.request(null, null);
  const rule = r.options.rule;
  $('wvar-caption').replaceChildren(el('b', { text: 'Wavelet variance per scale' }), a.fitted
    ? ` (${r.options.robust ? 'robust, (MAD/0.6745)²' : 'mean squares'}) and the fitted model σ_m² = σ²β^−m + σ_w²`
    : ` (mean squares): no model fitted by this rule (${rule}${['sure', 'bayes', 'wiener'].includes(rule) ? `, noise level ${r.options.noiseLevel}` : ''})`);
  if (a.model) {
    app.wvar = waveletVariancePlot($('plot-wvar'), {
      model: a.model, level: r.options.level, sampleRate: r.sampleRate, unit: u, fitted: a.fitted, robust: !!r.options.robust,
    });
  } else {
    $('plot-wvar').append(el('p', { class: 'muted', text: `No wavelet variances: ${a.modelError}` }));
  }
  $('plot-wvar').dataset.model = a.fitted ? 'fitted' : 'none'; // for tests
  scaleTable(a);
  if (a.allan) {
    app.allan = allanPlot($('plot-allan'), { allan: a.allan, terms: a.terms, unit: u });
  } else {
    $('plot-allan').append(el('p', { class: 'muted', text: a.allanError ? `No Allan deviation: ${a.allanError}` : 'The Allan deviation is not in this build of the package yet.' }));
  }
  termsTable(a, u);
}

function scaleTable(a) {
  const fig = $('plot-wvar').parentElement;
  fig.querySelector('details')?.remove();
  if (!a.model) return;
  // Without a model from the rule, the model columns are the reference fit's: not shown.
  const rows = a.model.scales.map((s, i) => el('tr', {},
    el('td', { text: String(s.m) }), el('td', { text: s.count.toLocaleString('en') }),
    el('td', { text: fmt(s.variance), title: exact(s.variance) }), el('td', { text: fmt(s.robustVariance), title: exact(s.robustVariance) }),
    a.fitted ? el('td', { text: fmt(s.modelVariance), title: exact(s.modelVariance) }) : el('td', { class: 'muted', text: '—' }),
    el('td', { text: fmt(a.thresholds[i] ?? s.threshold), title: exact(a.thresholds[i] ?? s.threshold) }),
    el('td', { text: a.fitted ? (s.used ? 'yes' : 'no') : '—' })));
  fig.append(el('details', {}, el('summary', { class: 'small', text: 'Per-scale table' }),
    el('table', { class: 'params' }, el('thead', {}, el('tr', {}, ...['m', 'N(m)', 's_m (mean square)', '(MAD/0.6745)²', 'σ_m² (model)', 'threshold t_m', 'in fit'].map((h) => el('th', { scope: 'col', text: h })))), el('tbody', {}, ...rows))));
}

/** The configuration in a few words: "db10, J = 12, soft, sure, swt, periodization, robust, noise level model". */
function configText(o) {
  const bits = [o.wavelet, `J = ${o.level}`, o.threshold, o.rule, o.transform, o.mode];
  if (o.robust) bits.push('robust');
  if (['sure', 'bayes', 'wiener'].includes(o.rule)) bits.push(`noise level ${o.noiseLevel}`);
  if (o.detrend !== 'none') bits.push(`detrend ${o.detrend}`);
  return bits.join(', ');
}

const TERM_NAMES = { q: 'Q quantization', n: 'N angle random walk', b: 'B bias instability', k: 'K rate random walk', r: 'R rate ramp' };

function termsTable(a, unit) {
  $('terms-axis').textContent = `· ${a.name}`;
  if (!a.terms) { $('terms').replaceChildren(el('tbody', {}, el('tr', {}, el('td', { class: 'muted', text: 'not available' })))); return; }
  const cell = (t) => (t.present ? el('td', { text: fmt(t.value), title: exact(t.value) }) : el('td', { class: 'muted', text: '—' }));
  const tauCell = (t) => el('td', { class: 'muted', text: t.present && t.tau != null ? `${fmt(t.tau, 3)} s` : '' });
  const rows = ['n', 'b', 'k', 'q', 'r'].map((k) => el('tr', {},
    el('th', { scope: 'row', text: TERM_NAMES[k] }),
    cell(a.terms.raw.slope[k]), tauCell(a.terms.raw.slope[k]),
    cell(a.terms.den.slope[k]), tauCell(a.terms.den.slope[k]),
    cell(a.terms.raw.fit[k]),
    el('td', { class: 'muted', text: a.terms.raw.slope[k].unit }),
  ));
  $('terms').replaceChildren(
    el('thead', {}, el('tr', {}, ...['term', 'raw', 'read at', 'denoised', 'read at', 'fit (raw)', 'unit'].map((h) => el('th', { scope: 'col', text: h })))),
    el('tbody', {}, ...rows));
}

// ---------------------------------------------------------------- downloads

function save(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = el('a', { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

const baseName = (n) => n.replace(/\.[^.]*$/, '') || 'log';

async function downloadCsv() {
  if (!app.result) return;
  try {
    const { blob } = await call('exportCsv');
    save(blob, `${baseName(app.result.source.name)}-denoised.csv`);
  } catch (e) {
    showError(`Could not write the CSV: ${e.message}`);
  }
}

function report() {
  const r = app.result;
  const term = (t) => ({ value: t.value, unit: t.unit, tau: t.tau, present: t.present });
  const terms = (x) => ({ slope: Object.fromEntries(Object.entries(x.slope).map(([k, t]) => [k.toUpperCase(), term(t)])), fit: Object.fromEntries(Object.entries(x.fit).map(([k, t]) => [k.toUpperCase(), term(t)])), fitCurve: x.fitCurve });
  return {
    generator: { name: 'gyrowave', version: app.engine.version, page: 'www' },
    created: new Date().toISOString(),
    source: { name: r.source.name, kind: r.source.kind, bytes: r.source.size, rows: r.rows, header: r.loaded.header, dialect: r.loaded.dialect, warnings: r.loaded.warnings },
    demo: r.demo,
    options: { ...r.options, columns: r.options.columns.map((c) => r.loaded.header[c]), timeColumn: r.options.timeColumn == null ? null : r.loaded.header[r.options.timeColumn] },
    configuration: {
      useCase: r.options.useCase, useCaseLabel: useCase(r.options.useCase).label, preset: r.options.preset,
      changedFromUseCase: r.options.changed, summary: configText(r.options),
      denoiseOptions: r.denoiseOptions, // exactly what the package's denoise() was given
    },
    sampleRate: r.sampleRate,
    sampling: r.sampling,
    axes: r.axes.map((a) => ({
      column: a.name,
      // fitted: the rule's own model; otherwise estimateNoise's reference fit (or null).
      modelFittedByRule: a.fitted,
      parameters: a.model ? {
        beta: a.model.beta, gamma: a.model.gamma, sigma2: a.model.sigma2, sigmaW2: a.model.sigmaW2,
        logLikelihood: a.model.logLikelihood, iterations: a.model.iterations, converged: a.model.converged,
        boundary: a.model.boundary, method: a.model.method ?? 'ml', ...(a.fitted ? {} : { reference: true }),
      } : null,
      scales: a.model ? a.model.scales.map((s, i) => ({ ...s, threshold: a.thresholds[i] ?? s.threshold })) : [],
      thresholds: a.thresholds,
      warnings: [...new Set([...(a.warnings || []), ...((a.model && a.model.warnings) || [])])],
      raw: a.rawStats,
      removed: a.resStats,
      allan: a.allan ? { raw: a.allan.raw, denoised: a.allan.den } : null,
      noiseTerms: a.terms ? { raw: terms(a.terms.raw), denoised: terms(a.terms.den) } : null,
      allanError: a.allanError,
    })),
  };
}

function downloadJson() {
  if (!app.result) return;
  const text = JSON.stringify(report(), null, 2);
  save(new Blob([text], { type: 'application/json' }), `${baseName(app.result.source.name)}-gyrowave.json`);
}

// ---------------------------------------------------------------- wiring

function wire() {
  $('file-input').addEventListener('change', (e) => openFile(e.target.files[0]));
  $('demo').addEventListener('click', openDemo);
  $('run').addEventListener('click', run);
  $('cancel').addEventListener('click', cancel);
  $('time-col').addEventListener('change', onTimeColumnChange);
  $('useCase').addEventListener('change', applyUseCase);
  for (const k of Object.keys(DEFAULTS)) if (k !== 'useCase') $(k).addEventListener('change', () => { saveOptions(); showUseCase(); });
  $('reset-options').addEventListener('click', () => {
    for (const [k, v] of Object.entries(DEFAULTS)) writeOption(k, v);
    saveOptions();
    showUseCase();
  });
  $('show-residual').addEventListener('change', (e) => app.signal && app.signal.setResidual(e.target.checked));
  $('reset-zoom').addEventListener('click', () => app.signal && app.signal.request(null, null));
  $('download-csv').addEventListener('click', downloadCsv);
  $('download-json').addEventListener('click', downloadJson);
  // Drag and drop anywhere on the page.
  const drop = $('drop');
  let depth = 0;
  window.addEventListener('dragenter', (e) => { e.preventDefault(); depth++; drop.classList.add('over'); });
  window.addEventListener('dragleave', () => { if (--depth <= 0) { depth = 0; drop.classList.remove('over'); } });
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    drop.classList.remove('over');
    const f = e.dataTransfer && e.dataTransfer.files[0];
    if (f) openFile(f);
  });
  // Plots follow the width of their boxes (a change of height, as a full-page screenshot
  // makes, leaves them alone).
  let resizeTimer = 0;
  let lastWidth = window.innerWidth;
  window.addEventListener('resize', () => {
    clearTimeout(resizeTimer);
    resizeTimer = setTimeout(() => {
      if (window.innerWidth === lastWidth) return;
      lastWidth = window.innerWidth;
      if (app.signal) app.signal.resize();
      for (const [k, id] of [['wvar', 'plot-wvar'], ['allan', 'plot-allan']]) {
        if (app[k]) app[k].setSize({ width: Math.max(320, Math.floor($(id).getBoundingClientRect().width)), height: 300 });
      }
    }, 200);
  });
}

loadOptions();
wire();
setStatus('idle');
startWorker();
