// denoiseParallel for Node: denoise() with the signal cut into segments, one per worker
// thread (src/denoise/segments.rs). Each worker transforms its segment (the owned samples
// plus a margin each side) and copies its owned coefficients into the assembled bands; the
// workers then share out the bands' MADs and sums, from which the calling thread fits the
// model and picks the thresholds (rules that need the bands themselves, sure and bayes, run
// that step on the calling thread); each worker reconstructs its owned samples into the
// output. The
// result is denoise()'s, value for value; `signal` is a Float64Array over a
// SharedArrayBuffer, which the workers fill directly.
//
// The signal goes to the workers through one SharedArrayBuffer the module keeps and reuses
// (as the assembled bands do): n · 8 bytes each, held until closeWorkers(). Calls run one at
// a time; the workers are unreferenced between calls, so they never keep a process alive.
import os from 'node:os';
import { Worker } from 'node:worker_threads';
import { denoise } from './core.js';
import { checkParallelOptions } from './parallel-options.js';
import { _SegmentLayout as SegmentLayout } from './gyrowave.js';

/** @type {{ worker: Worker, calls: Map<number, { resolve: Function, reject: Function }> }[]} */
let pool = [];
// The fewest samples a thread takes: below this the messages cost more than the thread saves.
const MIN_PER_THREAD = 1 << 16;
let nextId = 0;
let queue = Promise.resolve();
const scratch = { input: null, bands: null };

function spawn() {
  const worker = new Worker(new URL('./parallel-worker.js', import.meta.url));
  const entry = { worker, calls: new Map() };
  worker.on('message', (m) => {
    const call = entry.calls.get(m.id);
    if (!call) return;
    entry.calls.delete(m.id);
    if (m.ok) call.resolve(m.value);
    else call.reject(new Error(m.error));
  });
  const fail = (e) => {
    pool = pool.filter((p) => p !== entry);
    for (const c of entry.calls.values()) c.reject(e instanceof Error ? e : new Error(`gyrowave worker stopped: ${e}`));
    entry.calls.clear();
  };
  worker.on('error', fail);
  worker.on('exit', (code) => fail(new Error(`gyrowave worker exited with code ${code}`)));
  worker.unref();
  return entry;
}

function send(entry, message) {
  return new Promise((resolve, reject) => {
    const id = nextId++;
    entry.calls.set(id, { resolve, reject });
    entry.worker.postMessage({ ...message, id });
  });
}

/** A SharedArrayBuffer of at least `bytes`, the one kept in `scratch[key]` when large enough. */
function shared(key, bytes) {
  if (!scratch[key] || scratch[key].byteLength < bytes) {
    scratch[key] = null; // let the old one go before the new one is allocated
    scratch[key] = new SharedArrayBuffer(bytes);
  }
  return scratch[key];
}

async function run(signal, options, parts) {
  const layout = SegmentLayout.create(signal.length, options, parts);
  if (!layout) return denoise(signal, options);
  try {
    const n = signal.length;
    while (pool.length < parts) pool.push(spawn());
    const workers = pool.slice(0, parts);
    for (const w of workers) w.worker.ref();
    try {
      const input = shared('input', n * 8);
      const bands = shared('bands', n * 8);
      new Float64Array(input, 0, n).set(signal);
      const job = { n, options: options ?? {}, parts, input, bands };
      const taken = await Promise.all(workers.map((w, part) => send(w, { op: 'forward', ...job, part })));
      if (!taken.every(Boolean)) {
        // A bad sample or magnitudes that need scaling: denoise reports or handles them.
        await Promise.all(workers.map((w) => send(w, { op: 'drop' })));
        return denoise(signal, options);
      }
      const out = new SharedArrayBuffer(n * 8);
      let result;
      if (layout.decidesFromStats) {
        // Each worker reads the bands the layout deals it and returns their MADs and sums.
        const dealt = await Promise.all(workers.map((w) => send(w, { op: 'stats' })));
        const stats = new Float64Array(dealt.flat().sort((a, b) => a[0] - b[0]).flatMap((s) => s.slice(1)));
        result = layout.decideFromStats(stats, new Float64Array(out));
      } else {
        result = layout.decide(new Float64Array(bands, 0, n), new Float64Array(out));
      }
      const thresholds = result.thresholds;
      await Promise.all(workers.map((w) => send(w, { op: 'reconstruct', thresholds, out })));
      return result;
    } finally {
      for (const w of workers) w.worker.unref();
    }
  } finally {
    layout.free();
  }
}

/**
 * denoise() on worker threads; see index.d.ts.
 * @param {Float64Array | ArrayLike<number>} signal
 * @param {object} [options] denoise()'s options
 * @param {{ threads?: number }} [parallel]
 */
export async function denoiseParallel(signal, options, parallel) {
  const threads = checkParallelOptions(parallel) ?? Math.min(os.availableParallelism?.() ?? os.cpus().length, 8);
  // Anything but a Float64Array (other typed arrays, arrays of numbers, bad values) takes
  // denoise's own path, which converts or rejects it.
  let parts = signal instanceof Float64Array ? Math.min(threads, Math.floor(signal.length / MIN_PER_THREAD)) : 1;
  // `out`: the threads write a shared array, copied into `out` at the end. An `out` that is not
  // a Float64Array of the signal's length goes to denoise, which rejects it.
  const out = options?.out;
  if (out !== undefined && !(out instanceof Float64Array && out.length === signal.length)) parts = 1;
  const threaded = async () => {
    if (out === undefined) return run(signal, options, parts);
    const { out: _, ...rest } = options;
    const result = await run(signal, rest, parts);
    out.set(result.signal);
    return { ...result, signal: out };
  };
  const task = queue.then(() => (parts > 1 ? threaded() : denoise(signal, options)));
  queue = task.catch(() => {});
  return task;
}

/** Stops the worker threads and frees the shared buffers; a later call starts new ones. */
export async function closeWorkers() {
  await queue;
  const stopping = pool.map((p) => p.worker.terminate());
  pool = [];
  scratch.input = null;
  scratch.bands = null;
  await Promise.all(stopping);
}
