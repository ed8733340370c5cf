// `make bench`: one table of the seed pipeline (denoise: db10, J = 5, fractal rule, soft) on
// the same machine in one run: gyrowave native (examples/denoise_throughput.rs), gyrowave wasm
// through the npm package in Node (pkg/), and PyWavelets' equivalent pipeline when a Python
// with PyWavelets is present (.venv from `bash scripts/setup.sh python`). Not a test.
//
//   bash scripts/build-pkg.sh && node benches/node-bench.mjs [--rounds N] [--no-native] [--no-python] [--json]
//
// Columns: best-of-k wall time of one denoise (and of the transform alone: decompose +
// reconstruct), Msamples/s, the ratio to PyWavelets, the multiply-add rate of the transform
// against the machine's measured peak (an AVX2 + FMA register loop), and the memory the call
// needs beyond its input, measured in a fresh process per engine and size (peak resident set
// minus the resident set just before the call; for wasm also the module's memory).
//
// A row "wasm, into out": the same denoise writing into one Float64Array the caller keeps
// between calls (the option out), so that no new array's memory pages are touched; time only.
//
// Two more rows when the machine has more than one core: the Rust crate's denoise_parallel
// (std threads) and the package's denoiseParallel (worker threads), one segment per thread,
// the same result as denoise; time only.
//
// PyWavelets' pipeline: wavedec(x, 'db10', 'periodization', 5), pywt.threshold(soft) per
// detail band, waverec. It fits no model; gyrowave's figure includes the maximum-likelihood fit.
import { spawnSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import os from 'node:os';

const root = fileURLToPath(new URL('..', import.meta.url));
const args = new Set(process.argv.slice(2));
const argValue = (flag) => {
  const i = process.argv.indexOf(flag);
  return i > 0 ? process.argv[i + 1] : undefined;
};
const SIZES = [
  [1 << 20, '2^20'],
  [7_200_000, '7.2M'],
];
// Multiply-adds per sample of a J = 5, 20-tap decompose + reconstruct: 2 filters × 20 taps per
// output pair, n/2 + n/4 + ... = (1 − 2^−5) × n output pairs each way (the reconstruction
// gathers the same products), i.e. 2 ways × 2 × 20 × (1 − 2^−5) = 77.5 per sample. (Before
// session 8 this counted one way only, 38.75, and so showed half the true rate.)
const MADDS_PER_SAMPLE = 2 * 2 * 20 * (1 - 2 ** -5);

if (!existsSync(new URL('../pkg/node.js', import.meta.url))) {
  console.error('node-bench: pkg/ is missing; run bash scripts/build-pkg.sh first');
  process.exit(1);
}
const g = await import('../pkg/node.js');

// A fresh process for each memory probe, so that earlier runs do not raise the peak.
if (process.argv[2] === '--memory-probe') {
  const n = Number(process.argv[3]);
  // Warm up on a short signal first, so that compiling the module's hot code is not counted.
  const w = lcg(1 << 16);
  for (let i = 0; i < 5; i++) g.denoise(w);
  const x = lcg(n);
  const rss = statusBytes('VmRSS');
  const wasm0 = g.memoryBytes();
  const out = g.denoise(x);
  const extraBytes = statusBytes('VmHWM') - rss;
  // The floor under the package's one output copy: a new Float64Array filled from another,
  // once, in memory this process has not touched yet (as a user's single call).
  const t0 = performance.now();
  const copy = new Float64Array(x);
  const copySeconds = (performance.now() - t0) / 1e3;
  console.log(JSON.stringify({ n, extraBytes, wasmGrowth: g.memoryBytes() - wasm0, copySeconds, len: out.signal.length + copy.length }));
  process.exit(0);
}

function lcg(n) {
  const x = new Float64Array(n);
  let s = 12345;
  for (let i = 0; i < n; i++) {
    s = (Math.imul(s, 1103515245) + 12345) >>> 0;
    x[i] = Math.sin(i * 1e-5) + (s / 2 ** 32 - 0.5);
  }
  return x;
}

function statusBytes(field) {
  try {
    const s = readFileSync('/proc/self/status', 'utf8');
    const m = new RegExp(`^${field}:\\s+(\\d+) kB`, 'm').exec(s);
    return m ? Number(m[1]) * 1024 : 0;
  } catch {
    return 0;
  }
}

async function bestAsync(fn, repeat) {
  let b = Infinity;
  for (let i = 0; i < repeat; i++) {
    const t0 = process.hrtime.bigint();
    await fn();
    b = Math.min(b, Number(process.hrtime.bigint() - t0) / 1e9);
  }
  return b;
}

function best(fn, repeat) {
  let b = Infinity;
  for (let i = 0; i < repeat; i++) {
    const t0 = process.hrtime.bigint();
    fn();
    b = Math.min(b, Number(process.hrtime.bigint() - t0) / 1e9);
  }
  return b;
}

const jsonLines = (out) =>
  out
    .trim()
    .split('\n')
    .filter((l) => l.startsWith('{'))
    .map((l) => JSON.parse(l));

// The engines take turns: each round times wasm, native and PyWavelets on one size, one
// after the other, and each figure is the best over all rounds. On a shared machine the
// speed drifts over seconds; taking turns keeps such a drift from landing on one engine only.
const rounds = Number(argValue('--rounds') ?? 3);
const rows = SIZES.map(([n, label]) => ({ n, label, repeat: n <= 2_000_000 ? 7 : 3, wasm: {}, into: {}, threads: {}, native: {}, nativeThreads: {}, pywt: {} }));
// denoiseParallel's threads: the machine's parallelism, at most 8 (the package's default).
const THREADS = Math.min(os.availableParallelism?.() ?? os.cpus().length, 8);
const keepBest = (into, key, v) => {
  if (v !== undefined && !(into[key] <= v)) into[key] = v;
};

const PY = `
import json, math, re, sys, time
import numpy as np, pywt
def best(fn, rep):
    b = math.inf
    for _ in range(rep):
        t0 = time.perf_counter(); fn(); b = min(b, time.perf_counter() - t0)
    return b
def pipeline(x):
    c = pywt.wavedec(x, "db10", mode="periodization", level=5)
    f = math.sqrt(2 * math.log(len(x)))
    out = [c[0]] + [pywt.threshold(d, 0.5 * f * np.std(d), mode="soft") for d in c[1:]]
    return pywt.waverec(out, "db10", mode="periodization")
def transform(x):
    return pywt.waverec(pywt.wavedec(x, "db10", mode="periodization", level=5), "db10", mode="periodization")
def status(field):
    m = re.search(field + r":\\s+(\\d+) kB", open("/proc/self/status").read())
    return int(m.group(1)) * 1024 if m else 0
if sys.argv[1] == "memory":
    n = int(sys.argv[2])
    x = np.sin(np.arange(n) * 1e-5) + np.random.default_rng(1).uniform(-0.5, 0.5, n)
    rss = status("VmRSS"); y = pipeline(x)
    print(json.dumps({"n": n, "extraBytes": status("VmHWM") - rss}))
else:
    rng = np.random.default_rng(1)
    for n in map(int, sys.argv[2:]):
        x = rng.standard_normal(n)
        rep = 7 if n <= 2_000_000 else 3
        pipeline(x)
        print(json.dumps({"n": n, "seconds": best(lambda: pipeline(x), rep), "transformSeconds": best(lambda: transform(x), rep), "pywt": pywt.__version__, "numpy": np.__version__}))
`;
// The Python with PyWavelets: the project's .venv, else python3.
let py = null;
let pyVersions = null;
if (!args.has('--no-python')) {
  for (const cand of [`${root}/.venv/bin/python`, 'python3']) {
    if (cand.includes('/') && !existsSync(cand)) continue;
    if (spawnSync(cand, ['-c', 'import pywt, numpy'], { stdio: 'ignore' }).status === 0) {
      py = cand;
      break;
    }
  }
  if (!py) console.error('node-bench: no Python with PyWavelets (bash scripts/setup.sh python); its rows are left out');
}
let native = !args.has('--no-native');
if (native) {
  const b = spawnSync('cargo', ['build', '--release', '--quiet', '--example', 'denoise_throughput'], { cwd: root, stdio: ['ignore', 'inherit', 'inherit'] });
  if (b.status !== 0) {
    console.error('node-bench: the native example failed to build; native figures left out');
    native = false;
  }
}
const nativeBin = `${root}/target/release/examples/denoise_throughput`;

const signals = new Map();
const outs = new Map();
for (let round = 0; round < rounds; round++) {
  for (const row of rows) {
    const { n, repeat } = row;
    if (!signals.has(n)) {
      signals.set(n, g.synthesize({ length: n, gamma: 1, q: 1, sigmaW2: 1, seed: 1 }));
      g.denoise(signals.get(n)); // warm-up: compiles the hot paths, grows the wasm memory once
      await g.denoiseParallel(signals.get(n), undefined, { threads: THREADS }); // starts the workers
    }
    const x = signals.get(n);
    keepBest(row.wasm, 'denoise', best(() => g.denoise(x), repeat));
    // The same call writing into one array the caller keeps (the option out): no new array.
    if (!outs.has(n)) outs.set(n, new Float64Array(n));
    const out = outs.get(n);
    keepBest(row.into, 'denoise', best(() => g.denoise(x, { out }), repeat));
    if (THREADS > 1) keepBest(row.threads, 'denoise', await bestAsync(() => g.denoiseParallel(x, undefined, { threads: THREADS }), repeat));
    keepBest(row.wasm, 'transform', best(() => g.waverec(g.wavedec(x), { length: n }), repeat));
    if (native) {
      const r = spawnSync(nativeBin, [String(n)], { encoding: 'utf8' });
      for (const j of jsonLines(r.stdout ?? '')) {
        keepBest(row.native, 'denoise', j.seconds);
        keepBest(row.native, 'transform', j.transformSeconds);
        if (j.threads > 1) {
          keepBest(row.nativeThreads, 'denoise', j.threadSeconds);
          row.nativeThreads.count = j.threads;
        }
      }
    }
    if (py) {
      const r = spawnSync(py, ['-c', PY, 'time', String(n)], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
      for (const j of jsonLines(r.stdout ?? '')) {
        pyVersions = `PyWavelets ${j.pywt}, numpy ${j.numpy}`;
        keepBest(row.pywt, 'denoise', j.seconds);
        keepBest(row.pywt, 'transform', j.transformSeconds);
      }
    }
  }
}
// The wasm transform row goes through wavedec/waverec, which return the bands as JS arrays;
// its time includes those copies (the denoise path does not make them).

// Memory, each in a fresh process.
for (const row of rows) {
  const probe = spawnSync(process.execPath, [fileURLToPath(import.meta.url), '--memory-probe', String(row.n)], { encoding: 'utf8' });
  const m = jsonLines(probe.stdout ?? '')[0];
  if (m) Object.assign(row.wasm, { extraBytes: m.extraBytes, wasmGrowth: m.wasmGrowth, copy: m.copySeconds });
  if (native) {
    const mem = spawnSync(nativeBin, ['--memory', String(row.n)], { encoding: 'utf8' });
    const j = jsonLines(mem.stdout ?? '')[0];
    if (j) row.native.extraBytes = j.extraBytes;
  }
  if (py) {
    const mem = spawnSync(py, ['-c', PY, 'memory', String(row.n)], { encoding: 'utf8' });
    const j = jsonLines(mem.stdout ?? '')[0];
    if (j) row.pywt.extraBytes = j.extraBytes;
  }
}
let peak = null;
if (native) {
  const r = spawnSync(nativeBin, ['--peak'], { encoding: 'utf8' });
  peak = jsonLines(r.stdout ?? '').find((j) => j.peakMaddsPerSecond) ?? null;
}

const cpu = os.cpus()[0]?.model ?? 'unknown CPU';
const machine = `${cpu}, ${os.cpus().length} cores, ${os.platform()} ${os.arch()}, Node ${process.version}, gyrowave ${g.version()}${pyVersions ? `, ${pyVersions}` : ''}`;
if (args.has('--json')) {
  console.log(JSON.stringify({ machine, madsPerSample: MADDS_PER_SAMPLE, peak, rows }, null, 2));
} else {
  const ms = (s) => (s === undefined ? '—' : (s * 1e3).toFixed(1));
  const rate = (n, s) => (s === undefined ? '—' : (n / s / 1e6).toFixed(1));
  const ratio = (a, b) => (a === undefined || b === undefined ? '—' : (a / b).toFixed(2));
  const gmadds = (n, s) => (s === undefined ? '—' : ((MADDS_PER_SAMPLE * n) / s / 1e9).toFixed(2));
  const ofPeak = (n, s) => (s === undefined || !peak ? '—' : `${((100 * (MADDS_PER_SAMPLE * n)) / s / peak.peakMaddsPerSecond).toFixed(1)} %`);
  const mem = (b, n) => (b === undefined ? '—' : `${(b / 2 ** 20).toFixed(0)} MiB (${(b / (8 * n)).toFixed(2)}×)`);
  console.log(machine);
  console.log(`denoise = db10, J = 5, fractal rule (PyWavelets: a fixed soft threshold per band), best of ${rounds} rounds × 7 (2^20) or 3 (7.2M) runs, the engines taking turns`);
  if (peak) console.log(`measured peak: ${(peak.peakMaddsPerSecond / 1e9).toFixed(1)} G multiply-adds/s (${peak.peakKind}, one core); the transform is ${MADDS_PER_SAMPLE.toFixed(2)} multiply-adds per sample`);
  console.log('');
  const head = ['size', 'engine', 'denoise ms', 'Msamples/s', 'vs PyWavelets', 'dec+rec ms', 'dec+rec G madd/s', 'of peak', 'memory beyond input'];
  const table = [];
  for (const r of rows) {
    const p = r.pywt.denoise;
    table.push([r.label, 'native', ms(r.native.denoise), rate(r.n, r.native.denoise), ratio(r.native.denoise, p), ms(r.native.transform), gmadds(r.n, r.native.transform), ofPeak(r.n, r.native.transform), mem(r.native.extraBytes, r.n)]);
    if (r.nativeThreads.count > 1) table.push([r.label, `native, ${r.nativeThreads.count} threads`, ms(r.nativeThreads.denoise), rate(r.n, r.nativeThreads.denoise), ratio(r.nativeThreads.denoise, p), '—', '—', '—', '—']);
    table.push([r.label, 'wasm (Node)', ms(r.wasm.denoise), rate(r.n, r.wasm.denoise), ratio(r.wasm.denoise, p), ms(r.wasm.transform), gmadds(r.n, r.wasm.transform), ofPeak(r.n, r.wasm.transform), mem(r.wasm.extraBytes, r.n)]);
    table.push([r.label, 'wasm, into out', ms(r.into.denoise), rate(r.n, r.into.denoise), ratio(r.into.denoise, p), '—', '—', '—', '—']);
    if (THREADS > 1) table.push([r.label, `wasm, ${THREADS} threads`, ms(r.threads.denoise), rate(r.n, r.threads.denoise), ratio(r.threads.denoise, p), '—', '—', '—', '—']);
    table.push([r.label, 'PyWavelets', ms(p), rate(r.n, p), p === undefined ? '—' : '1.00', ms(r.pywt.transform), gmadds(r.n, r.pywt.transform), ofPeak(r.n, r.pywt.transform), mem(r.pywt.extraBytes, r.n)]);
  }
  const w = head.map((h, j) => Math.max(h.length, ...table.map((t) => t[j].length)));
  const line = (c) => c.map((x, j) => (j < 2 ? x.padEnd(w[j]) : x.padStart(w[j]))).join('  ');
  console.log(line(head));
  for (const t of table) console.log(line(t));
  console.log('');
  console.log('vs PyWavelets = time / PyWavelets time (below 1: faster). Memory: peak resident set beyond the');
  console.log("input's, one denoise in a fresh process (the returned array included: 1.00× of it is the output).");
  const growth = rows.map((r) => (r.wasm.wasmGrowth === undefined ? null : `${r.label}: ${(r.wasm.wasmGrowth / (8 * r.n)).toFixed(2)}× the input`)).filter(Boolean);
  if (growth.length) console.log(`wasm memory grown by the call: ${growth.join(', ')} (the copy, reused as the output, + the packed bands).`);
  console.log('wasm has no FMA and 2-lane vectors: a multiply and an add per multiply-add, 2 lanes; a core that issues two vector multiplies and two vector adds per cycle (Zen 3) then reaches half the native FMA peak above.');
  if (rows.some((r) => r.nativeThreads.count > 1)) console.log('native, N threads: denoise_parallel (std threads, one segment each; the same result as denoise).');
  if (THREADS > 1) console.log(`wasm, ${THREADS} threads: denoiseParallel (the package's worker threads, one segment each; the same result as denoise, in a SharedArrayBuffer).`);
  const copies = rows.filter((r) => r.wasm.copy).map((r) => `${r.label}: ${(r.wasm.copy * 1e3).toFixed(1)} ms`);
  let thp = null;
  try {
    thp = /\[(\w+)\]/.exec(readFileSync('/sys/kernel/mm/transparent_hugepage/enabled', 'utf8'))?.[1] ?? null;
  } catch {}
  if (thp) console.log(`transparent huge pages: ${thp} (numpy asks for them on large arrays; Node's ArrayBuffers do not).`);
  if (copies.length) console.log(`a new Float64Array copied from another once in fresh memory (the floor under the package's one output copy, mostly the page faults of its first touch) takes ${copies.join(', ')} here.`);
}
await g.closeWorkers();
