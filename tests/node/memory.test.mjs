// Memory: a 50M-sample signal (400 MB) denoises in Node; the seed's pipeline needs, beyond the
// caller's array, its copy in WebAssembly memory and the returned array, one scratch of about
// the input's size; a call that would pass the 4 GiB a wasm32 module addresses throws a
// readable Error before allocating, and the module keeps working.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as g from 'gyrowave';

const N = 50_000_000;
const MiB = 1 << 20;

/** A rate-like signal: a slow sinusoid plus uniform noise from an LCG (no wasm allocation). */
function bigSignal(n) {
  const x = new Float64Array(n);
  let s = 12345;
  for (let i = 0; i < n; i++) {
    s = (Math.imul(s, 1103515245) + 12345) >>> 0;
    x[i] = Math.sin(i * 1e-5) + (s / 2 ** 32 - 0.5);
  }
  return x;
}

test('a 50M-sample signal denoises with one input-sized scratch in the wasm memory', () => {
  const x = bigSignal(N);
  const before = g.memoryBytes();
  const out = g.denoise(x);
  assert.equal(out.signal.length, N);
  const bytes = g.memoryBytes();
  const input = 8 * N;
  // The copy (reused as the output's buffer) and one scratch: 2 × 400 MB, plus the module's
  // own few MiB and allocator rounding. Anything more (a second scratch, a band-per-vector
  // layout) would be at least 200 MB more.
  assert.ok(
    bytes <= 2 * input + 64 * MiB,
    `wasm memory ${(bytes / MiB).toFixed(0)} MiB after a ${input / MiB} MiB denoise (before: ${(before / MiB).toFixed(0)} MiB)`,
  );
  // The output is a denoised version of the input: finite, and closer to the sinusoid.
  let errIn = 0;
  let errOut = 0;
  for (let i = 0; i < N; i += 97) {
    const clean = Math.sin(i * 1e-5);
    assert.ok(Number.isFinite(out.signal[i]));
    errIn += (x[i] - clean) ** 2;
    errOut += (out.signal[i] - clean) ** 2;
  }
  assert.ok(errOut < 0.5 * errIn, `residual ${errOut} vs ${errIn}`);
  // White noise of variance 1/12 at every scale (the fit may put it in σ_w² or on the β ≈ 1
  // ridge in σ²: the model variances are what is identified).
  for (const s of out.model.scales) {
    assert.ok(Math.abs(s.modelVariance * 12 - 1) < 0.05, `scale ${s.m}: σ_m² ${s.modelVariance}`);
  }
});

test('a call past the 4 GiB wasm32 ceiling throws a readable Error before allocating', () => {
  const x = bigSignal(N);
  const before = g.memoryBytes();
  // The stationary transform at level 12 holds 13 bands of n values: about 5.4 GB here.
  assert.throws(
    () => g.denoise(x, { transform: 'swt', level: 12 }),
    (e) => {
      assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), String(e));
      assert.match(e.message, /signal has 50000000 samples, which need about \d+ MiB of WebAssembly memory/);
      assert.match(e.message, /4096 MiB/);
      assert.match(e.message, /split the log/);
      return true;
    },
  );
  assert.ok(g.memoryBytes() <= Math.max(before, 2 * 8 * N + 64 * MiB), 'nothing was allocated for the refused call');
  // The module still works, on the same big signal and on a small one.
  assert.equal(g.denoise(x.subarray(0, 4096)).signal.length, 4096);
  assert.equal(g.estimateNoise(x).scales.length, 5);
});

test('more than 2^28 samples are refused by length, with the limit in the message', () => {
  // A holey Array has the length without the memory; the length is checked before any copy.
  const huge = new Array(2 ** 28 + 1);
  assert.throws(
    () => g.denoise(huge),
    (e) => {
      assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), String(e));
      assert.match(e.message, /signal has 268435457 samples; at most 268435456 \(2\^28\)/);
      return true;
    },
  );
});
