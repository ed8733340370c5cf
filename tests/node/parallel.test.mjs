// denoiseParallel: denoise() on worker threads (the signal in segments, src/denoise/segments.rs)
// through the installed package. Its results must be denoise()'s, value for value, on the
// threaded path and on every path it hands to denoise().
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { denoise, denoiseParallel, closeWorkers, synthesize } from 'gyrowave';
import { assertSameDenoised as assertSame } from './helpers.mjs';

after(() => closeWorkers());

const signal = (length, seed = 1) => synthesize({ length, gamma: 1, q: 1, sigmaW2: 2, bias: 0.1, seed });

test('the threaded path gives denoise()s result, for the rules and options it covers', async () => {
  const x = signal(1 << 18);
  const cases = [
    [undefined, undefined],
    [{}, { threads: 2 }],
    [{ robust: true, sampleRate: 100, unit: 'deg/s' }, { threads: 3 }],
    [{ wavelet: 'db4', level: 4, rule: 'level-mad', threshold: 'hard' }, { threads: 2 }],
    [{ rule: 'universal', threshold: 'garrote' }, { threads: 4 }],
    // sure and bayes need the bands themselves: the calling thread decides.
    [{ rule: 'sure', noiseLevel: 'level-mad' }, { threads: 2 }],
    [{ rule: 'bayes', noiseLevel: 'model' }, { threads: 2 }],
  ];
  for (const [options, parallel] of cases) {
    const what = JSON.stringify({ options, parallel });
    const got = await denoiseParallel(x, options, parallel);
    assertSame(got, denoise(x, options), what);
    // Filled by the workers in place: a view of a SharedArrayBuffer.
    assert.ok(got.signal.buffer instanceof SharedArrayBuffer, what);
  }
});

test('lengths, options and inputs the segments do not cover go to denoise()', async () => {
  const long = signal(1 << 17);
  const paths = [
    [signal((1 << 17) + 1), undefined, undefined], // not a multiple of 2^J
    [signal(4096), undefined, undefined], // segments too short
    [long, { transform: 'swt' }, undefined],
    [long, { mode: 'symmetric' }, undefined],
    [long, { detrend: 'linear' }, undefined],
    [long, { rule: 'wiener' }, undefined],
    [long, undefined, { threads: 1 }],
    [Array.from(long.subarray(0, 1 << 16)), undefined, undefined], // not a Float64Array
    [long.map((v) => v * 1e-95), undefined, undefined], // rescaled by denoise
  ];
  for (const [x, options, parallel] of paths) {
    const what = `${x.length} ${JSON.stringify(options)} ${JSON.stringify(parallel)}`;
    const got = await denoiseParallel(x, options, parallel);
    assertSame(got, denoise(x, options), what);
    assert.ok(got.signal.buffer instanceof ArrayBuffer, `${what}: denoise's own array`);
  }
});

test('bad signals, options and thread counts reject with a readable Error', async () => {
  const x = signal(1 << 17);
  const nan = Float64Array.from(x);
  nan[70000] = NaN;
  const message = (() => {
    try {
      denoise(nan);
    } catch (e) {
      return e.message;
    }
  })();
  assert.match(message, /70000/);
  await assert.rejects(denoiseParallel(nan), (e) => e instanceof Error && e.message === message);
  await assert.rejects(denoiseParallel(x, { levle: 3 }), /denoiseParallel.*levle/);
  await assert.rejects(denoiseParallel(x, { wavelet: 'db99' }), /db99/);
  for (const parallel of [{ threads: 0 }, { threads: 2.5 }, { threads: '2' }, { thread: 2 }, 'fast']) {
    await assert.rejects(denoiseParallel(x, undefined, parallel), /invalid parallel options for denoiseParallel/);
  }
  // The workers still work afterwards.
  assertSame(await denoiseParallel(x), denoise(x), 'after the errors');
});

test('concurrent calls each get their own result; closeWorkers, then new workers', async () => {
  const xs = [signal(1 << 17, 1), signal(1 << 18, 2), signal(3 << 16, 3)];
  const got = await Promise.all(xs.map((x, i) => denoiseParallel(x, { level: 4 + (i % 2) })));
  got.forEach((r, i) => assertSame(r, denoise(xs[i], { level: 4 + (i % 2) }), `call ${i}`));
  await closeWorkers();
  assertSame(await denoiseParallel(xs[0]), denoise(xs[0]), 'after closeWorkers');
});

test('a script that calls denoiseParallel exits by itself (the idle workers hold nothing open)', () => {
  const code = `import { denoiseParallel, synthesize } from 'gyrowave';
    const x = synthesize({ length: 1 << 17, gamma: 1, q: 1, sigmaW2: 1, seed: 4 });
    const r = await denoiseParallel(x, undefined, { threads: 2 });
    console.log(r.signal.length);`;
  // In the app folder, so that 'gyrowave' resolves to the installed package.
  const dir = mkdtempSync(join(process.cwd(), 'exit-probe-'));
  const file = join(dir, 'probe.mjs');
  writeFileSync(file, code);
  const r = spawnSync(process.execPath, [file], { encoding: 'utf8', timeout: 60_000 });
  rmSync(dir, { recursive: true, force: true });
  assert.equal(r.status, 0, r.stderr);
  assert.equal(r.stdout.trim(), String(1 << 17));
});
