// The third argument of denoiseParallel, shared by core.js (one thread) and parallel.js (Node).

/**
 * The `threads` of denoiseParallel's third argument (undefined: the default), checked.
 * @param {{ threads?: number } | undefined} parallel
 */
export function checkParallelOptions(parallel) {
  if (parallel === undefined || parallel === null) return undefined;
  if (typeof parallel !== 'object' || Array.isArray(parallel)) {
    throw new Error(`invalid parallel options for denoiseParallel: expected an object like { threads: 2 }, got ${typeof parallel}`);
  }
  for (const k of Object.keys(parallel)) {
    if (k !== 'threads') throw new Error(`invalid parallel options for denoiseParallel: unknown option '${k}' (valid: threads)`);
  }
  const t = parallel.threads;
  if (t === undefined) return undefined;
  if (!Number.isInteger(t) || t < 1 || t > 64) {
    throw new Error(`invalid parallel options for denoiseParallel: threads must be a whole number from 1 to 64, got ${String(t)}`);
  }
  return t;
}

