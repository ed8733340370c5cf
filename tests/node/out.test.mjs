// denoise's `out` option: the signal is written into the caller's Float64Array, which is
// returned as `signal`, with the same values as a new array would hold; bad arrays are refused
// before anything is written, and `out` is left as it was on every error.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { denoise, denoiseParallel, closeWorkers, estimateNoise, synthesize } from 'gyrowave';
import { throwsJsError, assertSameDenoised } from './helpers.mjs';

after(() => closeWorkers());

const signal = (length, seed = 1) => synthesize({ length, gamma: 1, q: 1, sigmaW2: 2, bias: 0.1, seed });

/** The result written into `out` is denoise()'s without it, and its signal is out itself. */
function assertSameInto(got, want, out, what) {
  assert.equal(got.signal, out, `${what}: signal is out itself`);
  assertSameDenoised(got, want, what);
}

test('out receives the result denoise would return, for several rules and transforms', () => {
  const x = signal(4096 * 3 + 17);
  const cases = [{}, { rule: 'sure' }, { rule: 'universal', threshold: 'hard' }, { transform: 'swt', level: 4 }, { mode: 'symmetric' }, { rule: 'wiener' }, { detrend: 'linear', sampleRate: 100 }];
  for (const opts of cases) {
    const want = denoise(x, opts);
    const out = new Float64Array(x.length).fill(Number.NaN);
    assertSameInto(denoise(x, { ...opts, out }), want, out, JSON.stringify(opts));
  }
});

test('out may be the input itself (denoised in place), a view at an offset, or take a converted signal', () => {
  const x = signal(1 << 14, 2);
  const want = denoise(x);
  const y = Float64Array.from(x);
  assertSameInto(denoise(y, { out: y }), want, y, 'in place');
  const buf = new Float64Array(x.length + 10);
  const view = buf.subarray(5, 5 + x.length);
  assertSameInto(denoise(x, { out: view }), want, view, 'view');
  assert.ok(buf.subarray(0, 5).every((v) => v === 0) && buf.subarray(5 + x.length).every((v) => v === 0), 'nothing written outside the view');
  const f32 = Float32Array.from(x);
  const out = new Float64Array(x.length);
  assertSameInto(denoise(f32, { out }), denoise(f32), out, 'Float32Array signal');
  const arr = Array.from(x.subarray(0, 1024));
  const out2 = new Float64Array(1024);
  assertSameInto(denoise(arr, { out: out2 }), denoise(arr), out2, 'Array signal');
});

test('an out that is not a Float64Array of the signal length is refused, and out is untouched', () => {
  const x = signal(2048, 3);
  const msg = (got) => new RegExp(`out must be a Float64Array of the signal's length \\(2048\\), got ${got}`);
  throwsJsError(() => denoise(x, { out: new Float64Array(2047) }), msg('a Float64Array of 2047 values'));
  throwsJsError(() => denoise(x, { out: new Float32Array(2048) }), msg('a Float32Array'));
  throwsJsError(() => denoise(x, { out: Array.from(x) }), msg('an Array'));
  throwsJsError(() => denoise(x, { out: null }), msg('null'));
  throwsJsError(() => denoise(x, { out: 'result' }), msg('a string'));
  // Errors of the signal and of the other options come first and leave out as it was.
  const out = new Float64Array(2048).fill(7);
  const bad = Float64Array.from(x);
  bad[100] = Number.NaN;
  throwsJsError(() => denoise(bad, { out }), /non-finite value \(NaN\) at index 100/);
  throwsJsError(() => denoise(x, { out, rule: 'minimax' }), /unknown threshold rule 'minimax'/);
  throwsJsError(() => denoise(x, { out, levle: 3 }), /unknown key 'levle'; valid keys are: .*out, preset/);
  throwsJsError(() => denoise(x, { out, level: 20 }), /level 20 is too high/);
  assert.ok(out.every((v) => v === 7), 'out was written on an error');
  // Only denoise writes a signal.
  throwsJsError(() => estimateNoise(x, { out }), /invalid options for estimateNoise: unknown key 'out'/);
});

test('denoiseParallel writes into out too, on the threaded path and the paths it hands to denoise', async () => {
  const x = signal(1 << 18, 4);
  const want = denoise(x);
  const out = new Float64Array(x.length).fill(Number.NaN);
  assertSameInto(await denoiseParallel(x, { out }, { threads: 2 }), want, out, 'threads');
  const y = Float64Array.from(x);
  assertSameInto(await denoiseParallel(y, { out: y }, { threads: 2 }), want, y, 'threads, in place');
  const short = signal(4096, 5);
  const out2 = new Float64Array(4096);
  assertSameInto(await denoiseParallel(short, { out: out2 }, { threads: 2 }), denoise(short), out2, 'short signal');
  await assert.rejects(denoiseParallel(x, { out: new Float64Array(10) }, { threads: 2 }), /out must be a Float64Array of the signal's length \(262144\), got a Float64Array of 10 values/);
});
