// Shared helpers of the node:test suites. They run from a temporary install of the packed
// tarball (scripts/test-node.sh), so data files are found through GYROWAVE_REPO.
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';

export const repo = process.env.GYROWAVE_REPO ?? new URL('../..', import.meta.url).pathname;

/** Parses a committed data file, path relative to the repository root. */
export function readJson(rel) {
  return JSON.parse(readFileSync(join(repo, rel), 'utf8'));
}

export function maxAbs(a) {
  let m = 0;
  for (const v of a) m = Math.max(m, Math.abs(v));
  return m;
}

export function maxAbsDiff(a, b) {
  assert.equal(a.length, b.length, 'lengths differ');
  let m = 0;
  for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i] - b[i]));
  return m;
}

/** Asserts that `fn` throws a plain `Error` (not a `WebAssembly.RuntimeError`, so not a panic
 * or a trap) whose message matches `pattern`. Returns the error. */
export function throwsJsError(fn, pattern) {
  let caught;
  try {
    fn();
  } catch (e) {
    caught = e;
  }
  assert.ok(caught !== undefined, `expected an error matching ${pattern}, nothing was thrown`);
  assert.ok(caught instanceof Error, `expected an Error, got ${String(caught)}`);
  assert.ok(!(caught instanceof WebAssembly.RuntimeError), `a WebAssembly trap: ${caught.message}`);
  assert.ok(caught.message.length > 0, 'the error has no message');
  assert.match(caught.message, pattern);
  return caught;
}

/** A deterministic pseudo-random signal in [-1, 1). */
export function lcgSignal(n, seed = 1) {
  let s = BigInt(seed) * 6364136223846793005n + 1442695040888963407n;
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    s = (s * 6364136223846793005n + 1442695040888963407n) & 0xffffffffffffffffn;
    out[i] = Number(s >> 11n) / 2 ** 53 * 2 - 1;
  }
  return out;
}

/** Two denoise() results are equal: every sample (===), the model, thresholds, warnings. */
export function assertSameDenoised(got, want, what) {
  assert.equal(got.signal.length, want.signal.length, what);
  let differ = 0;
  for (let i = 0; i < want.signal.length; i++) if (got.signal[i] !== want.signal[i]) differ++;
  assert.equal(differ, 0, `${what}: ${differ} samples differ`);
  const { signal: _a, ...restGot } = got;
  const { signal: _b, ...restWant } = want;
  assert.deepEqual(restGot, restWant, what);
}
