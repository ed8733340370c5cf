// CSV reading speed (not a test): a 100 MB 3-axis 100 Hz gyro log (time + 3 rate columns, the
// format of benches/browser-bench.mjs: `12345.67,0.123456,-0.012345,0.054321`) is written to a
// temporary folder once, then read by
//   1. the CLI's reader (pkg/cli/logio.js readLogFile: the file in 1 MiB chunks through
//      LogReader, what `gyrowave estimate|denoise|allan LOG` does before computing),
//   2. the package's readLog(bytes) on the whole file in memory (what the page's worker does),
//   3. the whole CLI, `node pkg/bin/gyrowave.js estimate big.csv` (read + fit of 3 axes), for
//      scale,
// and MB/s (10^6 bytes per second) are printed, best of N runs.
//
//   node benches/csv-bench.mjs [MB] [RUNS]     (default 100 MB, 5 runs; needs pkg/: make pkg)
//   GYROWAVE_PKG=DIR                           another package build
import { existsSync, mkdirSync, readFileSync, statSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve, dirname } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { spawnSync } from 'node:child_process';
import { BYTES_PER_ROW, writeSyntheticLog } from './synthetic-log.mjs';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');
const pkg = resolve(process.env.GYROWAVE_PKG || join(root, 'pkg'));
const mb = Number(process.argv[2]) > 0 ? Number(process.argv[2]) : 100;
const runs = Number(process.argv[3]) > 0 ? Number(process.argv[3]) : 5;
if (!existsSync(join(pkg, 'node.js'))) {
  console.error(`${pkg}/node.js is missing: build the package first (make pkg)`);
  process.exit(1);
}
const gw = await import(pathToFileURL(join(pkg, 'node.js')).href);
const { readLogFile } = await import(pathToFileURL(join(pkg, 'cli/logio.js')).href);

const dir = join(tmpdir(), 'gyrowave-bench');
mkdirSync(dir, { recursive: true });
const file = join(dir, `csv-bench-${mb}MB.csv`);

if (!existsSync(file) || statSync(file).size < mb * 1e6 * 0.99) {
  process.stderr.write(`writing ${file} …\n`);
  await writeSyntheticLog(gw, file, Math.ceil((mb * 1e6) / BYTES_PER_ROW), mb * 1e6);
}
const size = statSync(file).size;

function best(label, f) {
  let bestMs = Infinity;
  let info = '';
  for (let k = 0; k < runs; k++) {
    const t0 = performance.now();
    info = f();
    const ms = performance.now() - t0;
    bestMs = Math.min(bestMs, ms);
  }
  console.log(`${label.padEnd(46)} ${(bestMs / 1000).toFixed(3).padStart(7)} s  ${(size / 1e6 / (bestMs / 1000)).toFixed(1).padStart(6)} MB/s  ${info}`);
  return bestMs;
}

console.log(`file: ${file}, ${(size / 1e6).toFixed(1)} MB; best of ${runs} runs; Node ${process.version}`);
best('CLI reader (readLogFile, 1 MiB chunks)', () => {
  const { log } = readLogFile(file, {}, { progress: false });
  const info = `${log.rows} rows × ${log.rateColumns.length} rate columns`;
  log.free();
  return info;
});
const bytes = readFileSync(file);
best('package readLog(bytes), file in memory', () => {
  const log = gw.readLog(bytes);
  const info = `${log.rows} rows`;
  log.free();
  return info;
});
// The whole CLI once (process start, read, three fits, output), for scale.
const t0 = performance.now();
const r = spawnSync(process.execPath, [join(pkg, 'bin/gyrowave.js'), 'estimate', file], { encoding: 'utf8' });
const cliMs = performance.now() - t0;
if (r.status !== 0) {
  console.error(r.stderr);
  process.exit(1);
}
console.log(`${'CLI `gyrowave estimate` (read + 3 fits), once'.padEnd(46)} ${(cliMs / 1000).toFixed(3).padStart(7)} s`);
