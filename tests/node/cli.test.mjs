// The installed `gyrowave` bin on the committed fixture logs (tests/data/cli, see its README):
// help, version, exit codes, the three commands, malformed files, output safety.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, readdirSync, copyFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { estimateNoise, denoise, synthesize, readLog, version } from 'gyrowave';
import { repo, throwsJsError } from './helpers.mjs';

const bin = process.env.GYROWAVE_BIN;
const fixtures = join(repo, 'tests/data/cli');
const fx = (name) => join(fixtures, name);
const work = mkdtempSync(join(tmpdir(), 'gyrowave-cli-'));

function run(...args) {
  const r = spawnSync(bin, args, { encoding: 'utf8', cwd: work });
  return { code: r.status, out: r.stdout, err: r.stderr };
}

/** Columns of a CSV/TSV text as numbers (through the package's own reader). */
function columns(file) {
  const log = readLog(readFileSync(file));
  return { log, rates: log.rateColumns.map((_, k) => log.rateValues(k)) };
}

test('the bin is installed', () => {
  assert.ok(bin && existsSync(bin), `GYROWAVE_BIN=${bin}`);
});

test('--version and --help', () => {
  const v = run('--version');
  assert.equal(v.code, 0);
  assert.equal(v.out.trim(), `gyrowave ${version()}`);
  for (const args of [['--help'], ['estimate', '--help'], ['denoise', '--help'], ['synth', '--help'], ['allan', '--help'], ['help', 'denoise'], ['help', 'allan']]) {
    const r = run(...args);
    assert.equal(r.code, 0, args.join(' '));
    assert.match(r.out, /Usage: gyrowave/);
  }
  assert.match(run('denoise', '--help').out, /--rule NAME.*\n.*\(default\)|default\)/);
});

test('usage errors exit 2', () => {
  const cases = [
    [[], /Usage: gyrowave/],
    [['frobnicate'], /unknown command 'frobnicate'; valid commands are: allan, denoise, estimate, synth/],
    [['estimate'], /the LOG file is missing/],
    [['estimate', fx('gyro3.csv'), '--levle', '3'], /Unknown option '--levle'/],
    [['estimate', fx('gyro3.csv'), '--level', 'x'], /--level needs a number/],
    [['estimate', fx('gyro3.csv'), '--wavelet', 'db99'], /unknown wavelet 'db99'; valid names are/],
    [['estimate', fx('gyro3.csv'), '--method', 'newton'], /--method must be one of ml, em/],
    [['estimate', fx('gyro3.csv'), '--scales', '0,1'], /--scales: 0 is not a scale/],
    [['estimate', fx('gyro3.csv'), '--header', '--no-header'], /exclude each other/],
    [['denoise', fx('gyro3.csv')], /-o OUT is required/],
    [['denoise', fx('gyro3.csv'), '-o', 'x.csv', '--rule', 'sure'], /--rule must be one of/],
    [['synth', '-o', 'y.csv', '--length', '100', '--q', '1', '--sigma-w2', '1'], /--gamma is required/],
    [['synth', '-o', 'y.csv', '--length', '100', '--gamma', '5', '--q', '1', '--sigma-w2', '1'], /--gamma must be ≤ 3/],
  ];
  for (const [args, pattern] of cases) {
    const r = run(...args);
    assert.equal(r.code, 2, `${args.join(' ')}: ${r.err}`);
    assert.match(r.err, pattern, args.join(' '));
  }
});

test('estimate prints a table per axis with the same numbers as estimateNoise', () => {
  const r = run('estimate', fx('gyro3.csv'));
  assert.equal(r.code, 0, r.err);
  for (const name of ['gyro_x_dps', 'gyro_y_dps', 'gyro_z_dps']) assert.match(r.out, new RegExp(`^${name} \\(column \\d\\)`, 'm'));
  assert.match(r.out, /β {4}= /);
  assert.match(r.out, /σ_w² = /);
  assert.match(r.out, /converged: (yes|NO)/);
  assert.match(r.out, /mean square +model σ_m²/);
  assert.match(r.out, /sample rate 100 Hz \(time column\)/);
  const j = run('estimate', fx('gyro3.csv'), '--json');
  assert.equal(j.code, 0, j.err);
  const doc = JSON.parse(j.out);
  assert.equal(doc.rows, 512);
  assert.equal(doc.timeColumn, 'time_s');
  assert.ok(Math.abs(doc.sampleRate - 100) < 1e-6);
  assert.deepEqual(doc.axes.map((a) => a.column), ['gyro_x_dps', 'gyro_y_dps', 'gyro_z_dps']);
  const { rates } = columns(fx('gyro3.csv'));
  doc.axes.forEach((a, k) => assert.deepEqual(a.estimate, estimateNoise(rates[k])));
});

test('estimate --column by name and index, in the order given; model options pass through', () => {
  const r = run('estimate', fx('gyro3.csv'), '--json', '-c', 'gyro_z_dps', '--column', '1', '--wavelet', 'sym8', '-J', '4', '--scales', '2-4');
  assert.equal(r.code, 0, r.err);
  const doc = JSON.parse(r.out);
  assert.deepEqual(doc.axes.map((a) => a.column), ['gyro_z_dps', 'gyro_x_dps']);
  const { rates } = columns(fx('gyro3.csv'));
  assert.deepEqual(doc.axes[1].estimate, estimateNoise(rates[0], { wavelet: 'sym8', level: 4, scales: [2, 3, 4] }));
});

test('denoise writes the log back with the rate columns replaced by denoise()', () => {
  const out = join(work, 'gyro3-clean.csv');
  const r = run('denoise', fx('gyro3.csv'), '-o', out);
  assert.equal(r.code, 0, r.err);
  const inLines = readFileSync(fx('gyro3.csv'), 'utf8').split('\n');
  const outLines = readFileSync(out, 'utf8').split('\n');
  assert.equal(outLines.length, inLines.length);
  assert.equal(outLines[0], inLines[0]); // comment
  assert.equal(outLines[1], inLines[1]); // header
  for (let i = 2; i < inLines.length - 1; i++) assert.equal(outLines[i].split(',')[0], inLines[i].split(',')[0]);
  const before = columns(fx('gyro3.csv')).rates;
  const after = columns(out).rates;
  before.forEach((x, k) => assert.deepEqual(after[k], denoise(x).signal, `axis ${k}`));
  assert.deepEqual(readdirSync(work).filter((f) => f.endsWith('.tmp')), []);
});

test('denoise never overwrites the input and refuses an existing output without --force', () => {
  const input = join(work, 'mine.csv');
  copyFileSync(fx('gyro3.csv'), input);
  const original = readFileSync(input, 'utf8');
  const same = run('denoise', input, '-o', input, '--force');
  assert.equal(same.code, 2);
  assert.match(same.err, /refusing to overwrite the input/);
  const viaDot = run('denoise', input, '-o', join(work, '.', 'mine.csv'), '--force');
  assert.equal(viaDot.code, 2);
  assert.equal(readFileSync(input, 'utf8'), original);
  const out = join(work, 'exists.csv');
  writeFileSync(out, 'keep me\n');
  const refused = run('denoise', input, '-o', out);
  assert.equal(refused.code, 2);
  assert.match(refused.err, /exists; add --force/);
  assert.equal(readFileSync(out, 'utf8'), 'keep me\n');
  const forced = run('denoise', input, '-o', out, '--force', '--rule', 'universal', '--threshold', 'hard');
  assert.equal(forced.code, 0, forced.err);
  assert.notEqual(readFileSync(out, 'utf8'), 'keep me\n');
  const x = columns(input).rates[1];
  assert.deepEqual(columns(out).rates[1], denoise(x, { rule: 'universal', threshold: 'hard' }).signal);
});

test('TSV with CRLF and comments keeps its line endings and comments', () => {
  const out = join(work, 'tab-out.tsv');
  const r = run('denoise', fx('crlf-tab.tsv'), '-o', out, '--level', '4');
  assert.equal(r.code, 0, r.err);
  const a = readFileSync(fx('crlf-tab.tsv'), 'utf8').split('\r\n');
  const b = readFileSync(out, 'utf8').split('\r\n');
  assert.equal(b.length, a.length);
  a.forEach((line, i) => {
    if (line.startsWith('#') || line.startsWith('t\t')) assert.equal(b[i], line);
    else if (line) assert.equal(b[i].split('\t')[0], line.split('\t')[0]);
  });
  assert.ok(!/[^\r]\n/.test(readFileSync(out, 'utf8')), 'a bare LF crept in');
});

test('a text column and a millisecond time column pass through unchanged', () => {
  const out = join(work, 'status-out.csv');
  const r = run('denoise', fx('status.csv'), '-o', out, '-J', '4');
  assert.equal(r.code, 0, r.err);
  const a = readFileSync(fx('status.csv'), 'utf8').trim().split('\n').map((l) => l.split(','));
  const b = readFileSync(out, 'utf8').trim().split('\n').map((l) => l.split(','));
  a.forEach((row, i) => {
    assert.equal(b[i][0], row[0]);
    assert.equal(b[i][2], row[2]);
  });
  const e = JSON.parse(run('estimate', fx('status.csv'), '--json', '-J', '4').out);
  assert.ok(Math.abs(e.sampleRate - 100) < 1e-6, `ms time scale: ${e.sampleRate}`);
  assert.deepEqual(e.axes.map((x) => x.column), ['gz']);
});

test('no header and no time column: --sample-rate gives the rate, else a warning', () => {
  const r = run('estimate', fx('noheader.txt'), '--json');
  assert.equal(r.code, 0, r.err);
  const doc = JSON.parse(r.out);
  assert.deepEqual(doc.axes.map((a) => a.column), ['col0', 'col1']);
  assert.equal(doc.sampleRate, null);
  assert.match(r.err, /sample rate is unknown/);
  const s = JSON.parse(run('estimate', fx('noheader.txt'), '--json', '--sample-rate', '200').out);
  assert.equal(s.sampleRate, 200);
  const bad = run('estimate', fx('noheader.txt'), '--sample-rate', '-5');
  assert.equal(bad.code, 2);
});

test('gaps and irregular sampling are reported, not ignored', () => {
  const r = run('estimate', fx('gaps.csv'), '--json');
  assert.equal(r.code, 0, r.err);
  const doc = JSON.parse(r.out);
  assert.equal(doc.sampling.gaps, 1);
  assert.ok(doc.sampling.irregular >= 2);
  assert.ok(Math.abs(doc.sampling.largestGap - 0.22) < 1e-9, String(doc.sampling.largestGap));
  assert.match(r.err, /1 gap in the time column .* the largest 0\.22 s/);
  assert.match(r.err, /irregular sampling/);
  assert.ok(doc.warnings.some((w) => /gap/.test(w)));
  const d = run('denoise', fx('gaps.csv'), '-o', join(work, 'gaps-out.csv'));
  assert.equal(d.code, 0);
  assert.match(d.err, /gap/);
});

test('malformed files exit 1 with the file name and the line of the first bad row', () => {
  const cases = [
    ['bad-cell.csv', /bad-cell\.csv:40: /],
    ['ragged.csv', /ragged\.csv:25: /],
    ['short.csv', /short\.csv: column 'gyro_x_dps': level 5 is too high for a signal of 20 samples/],
    ['header-only.csv', /header-only\.csv/],
    ['empty.csv', /empty\.csv/],
    ['binary.bin', /binary\.bin.*binary/],
    ['does-not-exist.csv', /does-not-exist\.csv: cannot open: no such file/],
  ];
  for (const [name, pattern] of cases) {
    for (const cmd of [['estimate', fx(name)], ['denoise', fx(name), '-o', join(work, `never-${name}`)]]) {
      const r = run(...cmd);
      assert.equal(r.code, 1, `${cmd.join(' ')}: ${r.err}`);
      assert.match(r.err, pattern, cmd[0]);
      assert.doesNotMatch(r.err, /internal error|RuntimeError|unreachable/);
    }
    assert.ok(!existsSync(join(work, `never-${name}`)), `an output was written for ${name}`);
  }
});

test('synth writes the same stream as synthesize(), readable by estimate', () => {
  const out = join(work, 'synth.csv');
  const r = run('synth', '-o', out, '--length', '4096', '--gamma', '0.7', '--q', '2', '--sigma-w2', '0.5', '--bias=-1.5', '--seed', '11', '--sample-rate', '100');
  assert.equal(r.code, 0, r.err);
  const { log, rates } = columns(out);
  assert.deepEqual(log.header, ['time_s', 'rate']);
  assert.deepEqual(rates[0], synthesize({ length: 4096, gamma: 0.7, q: 2, sigmaW2: 0.5, bias: -1.5, seed: 11 }));
  const t = log.timeValues();
  assert.equal(t[1], 0.01);
  assert.equal(t[4095], 40.95);
  assert.equal(run('synth', '-o', out, '--length', '10', '--gamma', '1', '--q', '1', '--sigma-w2', '1').code, 2, 'exists without --force');
  const e = run('estimate', out);
  assert.equal(e.code, 0, e.err);
});

test('--progress reports on stderr', () => {
  const r = run('estimate', fx('gyro3.csv'), '--progress', '--quiet');
  assert.equal(r.code, 0);
  assert.match(r.err, /reading gyro3\.csv: 100% \(0\.0 MB, 512 rows\)/);
});

test('rewrite keeps decimal marks, and pinnedOptions reads a rewritten file as the original was read', () => {
  const enc = new TextEncoder();
  const log = readLog(enc.encode('time;gx;gy\n0;1,000;2\n1;1,5;3\n'));
  assert.deepEqual(log.pinnedOptions(), { delimiter: 'semicolon', decimalComma: true, hasHeader: true, timeColumn: 0, columns: [1, 2] });
  const out = log.rewrite(enc.encode('time;gx;gy\n0;1,000;2\n1;1,5;3\n'), [{ column: 1, values: [2, 1e-7] }, { column: 2, values: [4, 5] }]);
  assert.equal(new TextDecoder().decode(out), 'time;gx;gy\n0;2,0;4\n1;1,0e-7;5\n');
  // Odd text on which detection decides differently once `0,` is written `0,0`: the pinned
  // options still read the values that were written.
  const odd = enc.encode('0,\t.\r,1 .');
  const first = readLog(odd);
  const values = first.rateValues(0);
  const back = first.rewrite(odd, [{ column: first.rateColumns[0], values }]);
  const pinned = readLog(back, first.pinnedOptions());
  assert.deepEqual([...pinned.rateValues(0)], [...values]);
  assert.deepEqual(first.pinnedOptions(), { delimiter: 'whitespace', decimalComma: true, hasHeader: false, noTimeColumn: true, columns: [0] });
});

test('ParsedLog.rewriter in chunks of any size gives rewrite\'s bytes, and refuses what rewrite refuses', () => {
  const files = ['gyro3.csv', 'crlf-tab.tsv', 'gaps.csv', 'noheader.txt', 'status.csv', 'short.csv'];
  let compared = 0;
  for (const name of files) {
    const bytes = readFileSync(fx(name));
    const log = readLog(bytes);
    const repl = log.rateColumns.map((column, k) => ({ column, values: log.rateValues(k).map((v, i) => v * 3 - i * 1e-3) }));
    const whole = Buffer.from(log.rewrite(bytes, repl));
    for (const size of [1, 7, 64, 4096, bytes.length + 1]) {
      const w = log.rewriter(repl);
      const parts = [];
      for (let at = 0; at < bytes.length; at += size) parts.push(w.push(bytes.subarray(at, at + size)));
      parts.push(w.finish());
      assert.deepEqual(Buffer.concat(parts), whole, `${name}, chunks of ${size}`);
      compared++;
      throwsJsError(() => w.push(bytes), /has finished or failed/);
    }
  }
  assert.equal(compared, files.length * 5);
  // A different file: an error with its line, and the rewriter is spent.
  const log = readLog(readFileSync(fx('gyro3.csv')));
  const repl = log.rateColumns.map((column, k) => ({ column, values: log.rateValues(k) }));
  const w = log.rewriter(repl);
  const other = new TextEncoder().encode('# synthetic static gyro log, deg/s, 100 Hz\ntime_s,gyro_x_dps,gyro_y_dps,gyro_z_dps\n0.00,0.1\n');
  const e = throwsJsError(() => w.push(other), /fewer fields than when the log was read/);
  assert.equal(e.line, 3);
  throwsJsError(() => w.finish(), /has finished or failed/);
  // A file that ends early: finish says so.
  const early = log.rewriter(repl);
  const g = readFileSync(fx('gyro3.csv'));
  early.push(g.subarray(0, g.lastIndexOf(10, 200) + 1));
  throwsJsError(() => early.finish(), /data rows of the original file/);
  // The replacements rewrite refuses.
  throwsJsError(() => log.rewriter([{ column: 99, values: log.rateValues(0) }]), /out of range/);
  throwsJsError(() => log.rewriter([{ column: 1, values: [1, 2] }]), /expected|rows|values/);
  throwsJsError(() => log.rewriter('nope'), /must be an array/);
});

test('ParsedLog.dropValues frees the values and keeps what the rewriters need', () => {
  const bytes = readFileSync(fx('gyro3.csv'));
  const log = readLog(bytes);
  const repl = log.rateColumns.map((column, k) => ({ column, values: log.rateValues(k).map((v) => -v) }));
  const before = { header: log.header, rows: log.rows, rateColumns: log.rateColumns, dialect: log.dialect, pinned: log.pinnedOptions() };
  const whole = Buffer.from(log.rewrite(bytes, repl));
  log.dropValues();
  for (const f of [() => log.rateValues(0), () => log.timeValues(), () => log.sampling()]) throwsJsError(f, /values were freed \(dropValues\)/);
  assert.deepEqual({ header: log.header, rows: log.rows, rateColumns: log.rateColumns, dialect: log.dialect, pinned: log.pinnedOptions() }, before);
  assert.deepEqual(Buffer.from(log.rewrite(bytes, repl)), whole);
  const w = log.rewriter(repl);
  assert.deepEqual(Buffer.concat([w.push(bytes), w.finish()]), whole);
  log.dropValues(); // twice: nothing more to free
  assert.equal(log.rows, before.rows);
});
