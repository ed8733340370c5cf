// The Node entry of gyrowave: reads the .wasm next to this file and initialises synchronously,
// so `import { denoise } from 'gyrowave'` just works. Node cannot fetch file: URLs, hence fs.
import { readFileSync } from 'node:fs';
import { initSync } from './core.js';

initSync(readFileSync(new URL('./gyrowave_bg.wasm', import.meta.url)));

export * from './core.js';
// The threaded denoiseParallel (these names shadow core.js's single-thread ones).
export { denoiseParallel, closeWorkers } from './parallel.js';
