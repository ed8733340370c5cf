// Throughput of the octave overlapping Allan deviation through the npm package in Node,
// beside the native crate and `allantools.oadev` (where .venv has it), all timed in the same
// run as the best of several wall-clock runs. Not a test: it prints a table (--json: JSON).
//
//   bash scripts/build-pkg.sh && bash scripts/setup.sh python && node benches/allan-bench.mjs
//   [--no-native] [--no-python] [--json]
//
// Every column is allan(x, { sampleRate: 100, taus: 'octave' }) on white noise: 20 taus at
// 2^20 samples, 22 at 7.2M. allantools: oadev(x, rate=100, data_type='freq', taus='octave').
// A second table does the same with taus: 'decade'.
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import os from 'node:os';

const root = fileURLToPath(new URL('..', import.meta.url));
const args = new Set(process.argv.slice(2));
const SIZES = [
  [1 << 20, '2^20'],
  [7_200_000, '7.2M'],
];

if (!existsSync(new URL('../pkg/node.js', import.meta.url))) {
  console.error('allan-bench: pkg/ is missing; run bash scripts/build-pkg.sh first');
  process.exit(1);
}
const { allan, noiseTerms, synthesize, version } = await import('../pkg/node.js');

function best(fn, repeat) {
  let b = Infinity;
  let out;
  for (let i = 0; i < repeat; i++) {
    const t0 = process.hrtime.bigint();
    out = fn();
    b = Math.min(b, Number(process.hrtime.bigint() - t0) / 1e9);
  }
  return [b, out];
}

const rows = [];
for (const [n, label] of SIZES) {
  const x = synthesize({ length: n, gamma: 0, q: 0, sigmaW2: 1, seed: 1 });
  const repeat = n <= 2_000_000 ? 7 : 3;
  allan(x, { sampleRate: 100 }); // warm-up: compiles the hot paths, grows the wasm memory once
  const [t, a] = best(() => allan(x, { sampleRate: 100, taus: 'octave' }), repeat);
  const [tTerms] = best(() => noiseTerms(a), repeat);
  const [tDecade, d] = best(() => allan(x, { sampleRate: 100, taus: 'decade' }), repeat);
  rows.push({ n, label, repeat, taus: a.tau.length, wasm: t, wasmTerms: tTerms, decadeTaus: d.tau.length, wasmDecade: tDecade });
}

if (!args.has('--no-native')) {
  const r = spawnSync('cargo', ['run', '--release', '--quiet', '--example', 'allan_throughput', '--', ...SIZES.map(([n]) => String(n))], {
    cwd: root,
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  if (r.status === 0) {
    for (const line of r.stdout.trim().split('\n')) {
      const j = JSON.parse(line);
      const row = rows.find((x) => x.n === j.n);
      if (row) {
        row.native = j.seconds;
        row.nativeDecade = j.decade_seconds;
        row.nativeTerms = j.terms_seconds;
      }
    }
  } else {
    console.error('allan-bench: the native example failed; native figures left out');
  }
}

const PY = `
import json, math, sys, time
import numpy as np, allantools
def best(fn, rep):
    b = math.inf
    for _ in range(rep):
        t0 = time.perf_counter(); fn(); b = min(b, time.perf_counter() - t0)
    return b
rng = np.random.default_rng(1)
for n in map(int, sys.argv[1:]):
    x = rng.standard_normal(n)
    rep = 7 if n <= 2_000_000 else 3
    run = lambda: allantools.oadev(x, rate=100.0, data_type="freq", taus="octave")
    run()
    dec = lambda: allantools.oadev(x, rate=100.0, data_type="freq", taus="decade")
    dec()
    print(json.dumps({"n": n, "seconds": best(run, rep), "decade_seconds": best(dec, rep), "allantools": allantools.__version__}))
`;
let atVersion = null;
if (!args.has('--no-python')) {
  const pythons = [`${root}/.venv/bin/python`, 'python3'];
  for (const py of pythons) {
    if (py.includes('/') && !existsSync(py)) continue;
    const r = spawnSync(py, ['-c', PY, ...SIZES.map(([n]) => String(n))], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
    if (r.status !== 0) continue;
    for (const line of r.stdout.trim().split('\n')) {
      const j = JSON.parse(line);
      atVersion = j.allantools;
      const row = rows.find((x) => x.n === j.n);
      if (row) {
        row.allantools = j.seconds;
        row.allantoolsDecade = j.decade_seconds;
      }
    }
    break;
  }
  if (!atVersion) console.error('allan-bench: no Python with allantools (bash scripts/setup.sh python); its column is left out');
}

const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
if (args.has('--json')) {
  console.log(JSON.stringify({ gyrowave: version(), node: process.version, cpu, cores: os.cpus().length, allantools: atVersion, rows }, null, 2));
} else {
  const ms = (s) => (s === undefined ? '—' : (s * 1e3).toFixed(1));
  const rate = (n, s) => (s === undefined ? '—' : (n / s / 1e6).toFixed(0));
  const ratio = (a, b) => (a === undefined || b === undefined ? '—' : (a / b).toFixed(1));
  console.log(`gyrowave ${version()}, Node ${process.version}, ${cpu}, ${os.cpus().length} cores${atVersion ? `, allantools ${atVersion}` : ''}`);
  console.log("octave overlapping Allan deviation at 100 Hz, best of 7 (2^20) or 3 (7.2M) runs");
  console.log('');
  const head = ['size', 'taus', 'wasm ms', 'wasm Ms/s', 'native ms', 'native Ms/s', 'allantools ms', 'allantools/wasm', 'allantools/native', 'noiseTerms wasm ms'];
  const table = rows.map((r) => [
    r.label,
    String(r.taus),
    ms(r.wasm),
    rate(r.n, r.wasm),
    ms(r.native),
    rate(r.n, r.native),
    ms(r.allantools),
    ratio(r.allantools, r.wasm),
    ratio(r.allantools, r.native),
    (r.wasmTerms * 1e3).toFixed(2),
  ]);
  const w = head.map((h, j) => Math.max(h.length, ...table.map((t) => t[j].length)));
  const line = (c) => c.map((x, j) => x.padStart(w[j])).join('  ');
  console.log(line(head));
  for (const t of table) console.log(line(t));
  console.log('\ndecade τ, same runs:\n');
  const dHead = ['size', 'taus', 'wasm ms', 'native ms', 'allantools ms', 'allantools/wasm', 'allantools/native'];
  const dTable = rows.map((r) => [
    r.label,
    String(r.decadeTaus),
    ms(r.wasmDecade),
    ms(r.nativeDecade),
    ms(r.allantoolsDecade),
    ratio(r.allantoolsDecade, r.wasmDecade),
    ratio(r.allantoolsDecade, r.nativeDecade),
  ]);
  const dw = dHead.map((h, j) => Math.max(h.length, ...dTable.map((t) => t[j].length)));
  const dLine = (c) => c.map((x, j) => x.padStart(dw[j])).join('  ');
  console.log(dLine(dHead));
  for (const t of dTable) console.log(dLine(t));
  console.log('\nallantools/x is a speed-up: above 1 means gyrowave is faster (target: 10).');
}
