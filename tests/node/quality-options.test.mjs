// The denoising options beyond the seed's (transform, mode, robust, noiseLevel, preset, the
// sure/bayes rules and the garrote function) cross the wasm boundary as documented.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as g from 'gyrowave';
import { throwsJsError } from './helpers.mjs';

const x = g.synthesize({ length: 8192, gamma: 0.7, q: 1, sigmaW2: 1, bias: 2, seed: 9 });

const variance = (a) => {
  const m = a.reduce((s, v) => s + v, 0) / a.length;
  return a.reduce((s, v) => s + (v - m) ** 2, 0) / a.length;
};

test('the seed preset is the default configuration', () => {
  const plain = g.denoise(x);
  const seed = g.denoise(x, { preset: 'zhang-deng-2004' });
  assert.deepEqual(Array.from(seed.signal), Array.from(plain.signal));
  assert.deepEqual(seed.thresholds, plain.thresholds);
});

test('robust-swt-sure runs, lowers the variance, and explicit options override it', () => {
  const r = g.denoise(x, { preset: 'robust-swt-sure' });
  assert.equal(r.signal.length, x.length);
  assert.equal(r.thresholds.length, 12);
  assert.ok(variance(r.signal) < variance(x));
  const r8 = g.denoise(x, { preset: 'robust-swt-sure', level: 8, scales: [3, 4, 5, 6, 7, 8] });
  assert.equal(r8.thresholds.length, 8);
});

test('every rule × function × transform × mode returns a finite signal of the same length', () => {
  for (const rule of ['fractal', 'universal', 'level-mad', 'sure', 'bayes', 'wiener']) {
    for (const threshold of ['soft', 'hard', 'garrote']) {
      for (const transform of ['dwt', 'swt']) {
        for (const mode of ['periodization', 'symmetric']) {
          const out = g.denoise(x, { rule, threshold, transform, mode });
          assert.equal(out.signal.length, x.length, `${rule} ${threshold} ${transform} ${mode}`);
          assert.ok(out.signal.every(Number.isFinite));
        }
      }
    }
  }
});

test('robust-swt-wiener runs over its robust-swt-sure pilot; the wiener options cross', () => {
  const w = g.denoise(x, { preset: 'robust-swt-wiener' });
  const s = g.denoise(x, { preset: 'robust-swt-sure' });
  assert.equal(w.signal.length, x.length);
  assert.deepEqual(w.thresholds, s.thresholds);
  assert.ok(w.model && w.model.robust);
  assert.ok(variance(w.signal) < variance(x));
  const same = g.denoise(x, { preset: 'robust-swt-wiener', wienerWavelet: 'db10' });
  assert.notDeepEqual(Array.from(same.signal), Array.from(w.signal));
  const u = g.denoise(x, { rule: 'wiener', wienerPilot: 'universal', transform: 'swt' });
  assert.ok(u.signal.every(Number.isFinite));
  throwsJsError(() => g.denoise(x, { rule: 'wiener', wienerPilot: 'wiener' }), /pilot/);
  throwsJsError(() => g.denoise(x, { rule: 'wiener', wienerWavelet: 'db99' }), /db99/);
});

test('robust estimation reports the classic fit beside it', () => {
  const e = g.estimateNoise(x, { robust: true });
  assert.equal(e.robust, true);
  assert.ok(e.classic && Number.isFinite(e.classic.gamma));
  assert.equal(e.classic.modelVariances.length, 5);
  assert.ok(e.scales.every((s) => s.robustVariance > 0));
  assert.equal(g.estimateNoise(x).classic ?? null, null);
  const b = g.denoise(x, { rule: 'bayes', noiseLevel: 'model' });
  assert.ok(b.model, 'noiseLevel model fits the model');
});

test('unknown names list the valid ones', () => {
  throwsJsError(() => g.denoise(x, { preset: 'fast' }), /robust-swt-sure, robust-swt-wiener, zhang-deng-2004/);
  throwsJsError(() => g.denoise(x, { transform: 'cwt' }), /dwt, swt/);
  throwsJsError(() => g.denoise(x, { mode: 'zero' }), /periodization, symmetric/);
  throwsJsError(() => g.denoise(x, { noiseLevel: 'x' }), /finest-mad, level-mad, model/);
  throwsJsError(() => g.denoise(x, { threshold: 'firm' }), /garrote, hard, soft/);
  throwsJsError(() => g.denoise(x, { rule: 'minimax' }), /bayes, fractal, level-mad, sure, universal/);
});
