// Issue 7, across the wasm boundary: EVERY export of the package is driven with hostile
// inputs (undefined, null, strings, objects, huge lengths, negative numbers, NaN options,
// detached and shared ArrayBuffers, frozen objects, throwing getters, Proxies, values near
// the f64 limits). Each call must return or throw an `Error` with a message — never a
// `WebAssembly.RuntimeError` (a panic or a trap) — and a valid call afterwards still works.
// A new export that is not listed in `valid` below fails the first test: add it here.
// (errors.test.mjs checks the documented messages; this file checks survival.)
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as g from 'gyrowave';
import { lcgSignal } from './helpers.mjs';

const x = lcgSignal(512, 3);
const csv = new TextEncoder().encode('t,gx\n0,1\n0.01,2\n0.02,1.5\n0.03,1.25\n');

/** One valid call per export, returning something checkable. Exports of other branches
 * (allan, noiseTerms, arwFromWhiteVariance) are listed so that a merge stays covered. */
const valid = {
  version: () => assert.match(g.version(), /^\d+\.\d+\.\d+/),
  wavelets: () => assert.ok(g.wavelets().includes('db10')),
  wavedec: () => assert.equal(g.wavedec(x, { level: 3 }).details.length, 3),
  waverec: () => {
    const y = g.waverec(g.wavedec(x, { level: 3 }), { length: x.length });
    assert.ok(Math.abs(y[7] - x[7]) < 1e-12);
  },
  estimateNoise: () => assert.ok(Number.isFinite(g.estimateNoise(x).sigmaW2)),
  denoise: () => assert.equal(g.denoise(x).signal.length, x.length),
  synthesize: () => assert.equal(g.synthesize({ length: 64, gamma: 1, q: 1, sigmaW2: 1, seed: 1 }).length, 64),
  readLog: () => assert.equal(g.readLog(csv).rows, 4),
  LogReader: () => {
    const r = new g.LogReader();
    r.push(csv);
    assert.equal(r.finish().rows, 4);
  },
  writeCsv: () => assert.ok(g.writeCsv(['a'], [[1, 2]]) instanceof Uint8Array),
  analyseTime: () => assert.ok(g.analyseTime([0, 0.01, 0.02, 0.03]) !== undefined),
  formatNumber: () => assert.equal(g.formatNumber(1.5), '1.5'),
  allan: () => assert.ok(g.allan(x, { sampleRate: 100 }) !== undefined),
  noiseTerms: () => assert.ok(g.noiseTerms(x, { sampleRate: 100 }) !== undefined),
  arwFromWhiteVariance: () => assert.ok(g.arwFromWhiteVariance(1, { sampleRate: 100 }) !== undefined),
  // Initialisation helpers of gyrowave/core, re-exported by the Node entry.
  init: async () => g.init(),
  denoiseParallel: async () => assert.equal((await g.denoiseParallel(x)).signal.length, x.length),
  closeWorkers: async () => g.closeWorkers(),
  initSync: () => g.initSync(new Uint8Array(0)),
  isInitialised: () => assert.equal(g.isInitialised(), true),
  memoryBytes: () => assert.ok(g.memoryBytes() >= 65536),
};

/** A Float64Array whose buffer has been transferred away (length 0, detached). */
function detachedView() {
  const a = new Float64Array(16).fill(1);
  structuredClone(a.buffer, { transfer: [a.buffer] });
  return a;
}

function detached() {
  const buf = new ArrayBuffer(64);
  structuredClone(buf, { transfer: [buf] });
  assert.equal(buf.byteLength, 0);
  return buf;
}

function throwingGetters() {
  const o = {};
  for (const k of ['wavelet', 'level', 'approx', 'details', 'length', 'rule', 'sampleRate', 'delimiter']) {
    Object.defineProperty(o, k, { enumerable: true, get() { throw new Error(`getter ${k} throws`); } });
  }
  return o;
}

const trap = () => { throw new TypeError('proxy trap'); };
const hostileProxy = new Proxy({}, { get: trap, has: trap, ownKeys: trap, getOwnPropertyDescriptor: trap, getPrototypeOf: trap });
const hugeArrayLike = { length: 2 ** 32 - 1, 0: 1 };
const huge = Object.freeze({ level: 2 ** 53, length: 2 ** 53, maxIterations: 2 ** 53 });

/** Every hostile argument; functions so that detached buffers are fresh each time. */
const hostile = [
  () => undefined, () => null, () => 0, () => -1, () => -0, () => NaN, () => Infinity, () => -Infinity,
  () => 2 ** 53, () => -(2 ** 31), () => 1e308, () => 5e-324, () => '', () => 'db10', () => '1,2,3',
  () => true, () => 5n, () => Symbol('s'), () => () => 1, () => ({}), () => [], () => [NaN],
  () => [1e300, -1e300, 1e300, 5], () => [5e-324, 0, 5e-324, 1e-310], () => new Array(5),
  () => ['1', '2'], () => [{}, null],
  () => detachedView(), () => detached(), () => new Uint8Array(detachedView().buffer),
  () => new Float64Array(new SharedArrayBuffer(8 * 256)).fill(0.5),
  () => new Uint8Array(new SharedArrayBuffer(16)).fill(48), () => new SharedArrayBuffer(16),
  () => new BigInt64Array(4), () => new DataView(new ArrayBuffer(8)), () => new Float32Array([NaN, 1]),
  () => Object.freeze({ level: 1 }), () => Object.freeze([1, 2, 3, 4]), () => Object.freeze(Float64Array.from(x)),
  () => throwingGetters(), () => hostileProxy, () => new Proxy([1, 2, 3, 4], { get: trap }),
  () => hugeArrayLike, () => huge,
  () => ({ level: NaN }), () => ({ level: -1 }), () => ({ tolerance: NaN }), () => ({ sampleRate: NaN }),
  () => ({ sampleRate: -1 }), () => ({ wavelet: 'nope', levle: 2 }), () => ({ __proto__: { level: 2 } }),
  () => ({ approx: detachedView(), details: [detachedView()] }),
  () => ({ approx: [1], details: new Proxy([], { get: trap }) }),
  () => ({ length: -5, gamma: NaN, q: Infinity, sigmaW2: -1, seed: -1 }),
  () => ({ length: 2 ** 40, gamma: 1, q: 1, sigmaW2: 1, seed: 1 }),
  () => new Date(), () => new Map(), () => /re/, () => new Error('e'),
];

function assertSurvives(name, f) {
  let r;
  try {
    r = f();
  } catch (e) {
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${name}: a WebAssembly trap: ${e && e.message}`);
    assert.ok(e instanceof Error, `${name}: threw a non-Error ${String(e)}`);
    assert.ok(typeof e.message === 'string' && e.message.length > 0, `${name}: an Error without a message`);
    return;
  }
  // A returned typed array or object must not carry NaN/Inf produced by the library itself
  // from finite input; that is checked where inputs are finite (below), here only survival.
  if (r && typeof r.free === 'function') r.free();
}

/** The second arguments tried with every first one. */
const seconds = [
  () => undefined, () => null, () => ({}), () => throwingGetters(), () => hostileProxy, () => huge,
  () => ({ level: NaN, tolerance: NaN }), () => detachedView(),
];

const exportsOf = () => Object.keys(g).filter((k) => typeof g[k] === 'function').sort();

test('every export of the package is covered by this file', () => {
  const missing = exportsOf().filter((k) => !(k in valid));
  assert.deepEqual(missing, [], `exports without a hostile test: ${missing.join(', ')}`);
});

for (const name of exportsOf().filter((k) => !['init', 'initSync', 'denoiseParallel', 'closeWorkers'].includes(k))) {
  test(`${name}: hostile arguments return or throw an Error, and the module stays alive`, () => {
    const f = g[name];
    const call = name === 'LogReader' ? (...a) => new f(...a) : (...a) => f(...a);
    let calls = 0;
    for (const a of hostile) {
      assertSurvives(`${name}(${String(a).slice(6, 40)})`, () => call(a()));
      calls++;
      for (const b of seconds) {
        assertSurvives(`${name}(${String(a).slice(6, 40)}, ${String(b).slice(6, 30)})`, () => call(a(), b()));
        assertSurvives(`${name}(x, ...)`, () => call(x, b()));
        calls += 2;
      }
    }
    assert.ok(calls > 100);
    valid[name]();
    // The other exports still work after this one's abuse.
    valid.denoise();
    valid.readLog();
  });
}

test('denoiseParallel: hostile arguments resolve or reject with an Error, and the module stays alive', async () => {
  let calls = 0;
  const settle = async (what, run) => {
    try {
      await run();
    } catch (e) {
      assert.ok(!(e instanceof WebAssembly.RuntimeError), `${what}: a WebAssembly trap: ${e && e.message}`);
      assert.ok(e instanceof Error && typeof e.message === 'string' && e.message.length > 0, `${what}: ${String(e)}`);
    }
    calls++;
  };
  for (const a of hostile) {
    const name = String(a).slice(6, 40);
    await settle(`denoiseParallel(${name})`, () => g.denoiseParallel(a()));
    await settle(`denoiseParallel(x, undefined, ${name})`, () => g.denoiseParallel(x, undefined, a()));
    for (const b of seconds) {
      await settle(`denoiseParallel(${name}, ...)`, () => g.denoiseParallel(a(), b()));
      await settle('denoiseParallel(x, ...)', () => g.denoiseParallel(x, b()));
    }
  }
  assert.ok(calls > 100);
  await valid.denoiseParallel();
  valid.denoise();
  await g.closeWorkers();
});

test('LogReader methods: hostile chunks, use after finish, and free', () => {
  const r = new g.LogReader();
  for (const a of hostile) {
    assertSurvives(`push(${String(a).slice(6, 40)})`, () => r.push(a()));
    assertSurvives(`sizeHint(${String(a).slice(6, 40)})`, () => r.sizeHint(a()));
    // Still usable: an empty chunk is accepted.
    r.push(new Uint8Array(0));
  }
  r.push(csv);
  const log = r.finish();
  assert.equal(log.rows, 4);
  assertSurvives('push after finish', () => r.push(csv));
  assertSurvives('finish twice', () => r.finish());
  for (const k of Object.getOwnPropertyNames(Object.getPrototypeOf(log))) {
    if (k === 'constructor' || k === 'free') continue;
    for (const a of hostile.slice(0, 12)) assertSurvives(`ParsedLog.${k}`, () => (typeof log[k] === 'function' ? log[k](a()) : log[k]));
  }
  // The rewriter of a fresh log (the loop above also ran wasm-bindgen's internal
  // __destroy_into_raw on that one): hostile chunks (each rejected with an Error, or a chunk
  // that fails as a different file, which spends it), use after finish, free.
  const fresh = g.readLog(csv);
  const repl = fresh.rateColumns.map((column, k) => ({ column, values: fresh.rateValues(k) }));
  for (const a of hostile) {
    const w = fresh.rewriter(repl);
    assertSurvives(`LogRewriter.push(${String(a).slice(6, 40)})`, () => w.push(a()));
    assertSurvives('LogRewriter.finish', () => w.finish());
    assertSurvives('LogRewriter.push after finish', () => w.push(csv));
    w.free();
  }
  const w = fresh.rewriter(repl);
  assert.ok(w.push(csv) instanceof Uint8Array);
  assert.ok(w.finish() instanceof Uint8Array);
  r.free();
  valid.LogReader();
});

test('init and initSync on an initialised module are no-ops, whatever they are given', async () => {
  for (const a of hostile) {
    assertSurvives('initSync', () => g.initSync(a()));
    try {
      await g.init(a());
    } catch (e) {
      assert.ok(e instanceof Error && !(e instanceof WebAssembly.RuntimeError), String(e));
    }
  }
  valid.denoise();
});

test('values near the f64 limits give finite results or an Error naming the limit', () => {
  const scaled = (s) => Float64Array.from(x, (v) => v * s);
  for (const s of [1e300, 1e200, 1e154, 1e-300, 1e-310, 5e-324 * 1e6]) {
    const y = scaled(s);
    for (const [name, f] of [
      ['wavedec', () => g.wavedec(y).approx],
      ['waverec', () => g.waverec(g.wavedec(y), { length: y.length })],
      ['denoise', () => g.denoise(y).signal],
      ['denoise universal', () => g.denoise(y, { rule: 'universal' }).signal],
      ['estimateNoise', () => [g.estimateNoise(y).sigma2, g.estimateNoise(y).sigmaW2]],
    ]) {
      let out;
      try {
        out = f();
      } catch (e) {
        assert.ok(!(e instanceof WebAssembly.RuntimeError), `${name} at ${s}: trap`);
        assert.match(e.message, /range of f64|1e300|1e150/, `${name} at ${s}: ${e.message}`);
        assert.ok(s > 1e150, `${name} at ${s} should not fail: ${e.message}`);
        continue;
      }
      for (const v of out) assert.ok(Number.isFinite(v), `${name} at ${s}: ${v}`);
    }
  }
  // Above 1e300: an Error naming the index.
  const big = Float64Array.from(x);
  big[9] = 1e301;
  assert.throws(() => g.denoise(big), (e) => e instanceof Error && /index 9/.test(e.message) && /1e300/.test(e.message));
  valid.denoise();
});
