// gyrowave without automatic initialisation: call `await init(...)` or `initSync(bytes)` once,
// then use the functions. `import 'gyrowave'` does this for you (node.js, browser.js); this
// entry, `gyrowave/core`, is for pages and workers that load the .wasm bytes themselves.
// Every function is the Rust binding of src/wasm/; types and docs are in index.d.ts.
import initGlue, * as glue from './gyrowave.js';
import { checkParallelOptions } from './parallel-options.js';

let ready = false;
let exports = null;

function ensure() {
  if (!ready) {
    throw new Error(
      "gyrowave is not initialised: call `await init()` or `initSync(bytes)` from 'gyrowave/core' first, or import 'gyrowave', which initialises itself",
    );
  }
}

/**
 * Initialises the WebAssembly module once; later calls return at once.
 * @param {BufferSource | WebAssembly.Module | URL | string | Response | Promise<Response>} [input]
 *   the .wasm bytes, a compiled module, or where to fetch it; by default the
 *   `gyrowave_bg.wasm` next to this file.
 */
export async function init(input) {
  if (ready) return;
  exports = await initGlue({ module_or_path: input ?? new URL('./gyrowave_bg.wasm', import.meta.url) });
  ready = true;
}

/**
 * Initialises synchronously from the .wasm bytes or a compiled `WebAssembly.Module`.
 * @param {BufferSource | WebAssembly.Module} bytes
 */
export function initSync(bytes) {
  if (ready) return;
  exports = glue.initSync({ module: bytes });
  ready = true;
}

/** True once `init` or `initSync` has run. */
export function isInitialised() {
  return ready;
}

/**
 * The size of the module's WebAssembly memory in bytes (0 before initialisation). It grows to
 * the largest call's needs and never shrinks (at most 4 GiB); freed memory is reused.
 */
export function memoryBytes() {
  return exports?.memory?.buffer?.byteLength ?? 0;
}

const call = (name, args) => {
  ensure();
  const f = glue[name];
  if (typeof f !== 'function') throw new Error(`${name} is not available in this build of gyrowave`);
  return f(...args);
};

export const version = () => call('version', []);
export const wavelets = () => call('wavelets', []);
export const wavedec = (signal, options) => call('wavedec', [signal, options]);
export const waverec = (coeffs, options) => call('waverec', [coeffs, options]);
export const estimateNoise = (signal, options) => call('estimateNoise', [signal, options]);
export const denoise = (signal, options) => call('denoise', [signal, options]);
/**
 * denoise(), resolved as a promise. This is the browser's (and the core entry's)
 * denoiseParallel: it runs on the calling thread. Node's entry has the threaded one
 * (parallel.js); in a page, run one worker per axis instead.
 */
export async function denoiseParallel(signal, options, parallel) {
  checkParallelOptions(parallel);
  return denoise(signal, options);
}

/** Nothing to stop outside Node (see denoiseParallel). */
export async function closeWorkers() {}

export const synthesize = (params) => call('synthesize', [params]);
export const allan = (signal, options) => call('allan', [signal, options]);
export const noiseTerms = (x, options) => call('noiseTerms', [x, options]);
export const arwFromWhiteVariance = (sigmaW2, options) => call('arwFromWhiteVariance', [sigmaW2, options]);
export const readLog = (bytes, options) => call('readLog', [bytes, options]);
export const writeCsv = (header, columns) => call('writeCsv', [header, columns]);
export const analyseTime = (time) => call('analyseTime', [time]);
export const formatNumber = (x) => call('formatNumber', [x]);

/** The incremental log reader (see index.d.ts); checks initialisation first. */
export class LogReader extends (glue.LogReader ?? class {}) {
  constructor(options) {
    ensure();
    if (!glue.LogReader) throw new Error('LogReader is not available in this build of gyrowave');
    super(options);
  }
}
