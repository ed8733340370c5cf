// Issue 7, the CLI's output safety and odd files: the input is never overwritten, whatever
// spelling names it (./x.csv, x.csv, a/../x.csv, a symlink, a hard link); an existing output
// needs --force; a failed run leaves neither an output nor a temporary file; a log with more
// rows than one call processes is refused while reading, with its size in the message.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { mkdtempSync, mkdirSync, readFileSync, writeFileSync, readdirSync, copyFileSync, existsSync, symlinkSync, linkSync, utimesSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { repo } from './helpers.mjs';

const bin = process.env.GYROWAVE_BIN;
const fx = (name) => join(repo, 'tests/data/cli', name);
const work = mkdtempSync(join(tmpdir(), 'gyrowave-safety-'));
mkdirSync(join(work, 'sub'));

function run(args, env = {}) {
  const r = spawnSync(bin, args, { encoding: 'utf8', cwd: work, env: { ...process.env, ...env } });
  return { code: r.status, out: r.stdout, err: r.stderr };
}

const leftovers = () => readdirSync(work).filter((f) => f.endsWith('.tmp'));

test('the input is never overwritten, by any spelling of its path', () => {
  copyFileSync(fx('gyro3.csv'), join(work, 'x.csv'));
  symlinkSync(join(work, 'x.csv'), join(work, 'link.csv'));
  linkSync(join(work, 'x.csv'), join(work, 'hard.csv'));
  const original = readFileSync(join(work, 'x.csv'));
  const spellings = [
    ['x.csv', 'x.csv'], ['x.csv', './x.csv'], ['./x.csv', 'sub/../x.csv'], ['x.csv', join(work, 'x.csv')],
    ['x.csv', 'link.csv'], ['link.csv', 'x.csv'], ['x.csv', 'hard.csv'], ['x.csv', './/x.csv'],
  ];
  for (const cmd of ['denoise']) {
    for (const [input, output] of spellings) {
      for (const force of [[], ['--force']]) {
        const r = run([cmd, input, '-o', output, ...force]);
        assert.equal(r.code, 2, `${cmd} ${input} -o ${output} ${force}: ${r.err}`);
        assert.match(r.err, /refusing to overwrite the input/);
        assert.deepEqual(readFileSync(join(work, 'x.csv')), original, `${input} -o ${output}`);
      }
    }
  }
  assert.deepEqual(leftovers(), []);
});

test('an existing output is kept without --force and replaced atomically with it', () => {
  writeFileSync(join(work, 'out.csv'), 'keep me\n');
  const r = run(['denoise', fx('gyro3.csv'), '-o', 'out.csv']);
  assert.equal(r.code, 2);
  assert.match(r.err, /exists; add --force/);
  assert.equal(readFileSync(join(work, 'out.csv'), 'utf8'), 'keep me\n');
  const f = run(['denoise', fx('gyro3.csv'), '-o', './out.csv', '--force']);
  assert.equal(f.code, 0, f.err);
  assert.notEqual(readFileSync(join(work, 'out.csv'), 'utf8'), 'keep me\n');
  assert.deepEqual(leftovers(), []);
});

test('a failed run leaves no output and no temporary file', () => {
  for (const [file, pattern] of [
    ['bad-cell.csv', /bad-cell\.csv:\d+:/],
    ['binary.bin', /binary\.bin/],
    ['empty.csv', /empty\.csv/],
    ['short.csv', /short\.csv/],
  ]) {
    const out = `fail-${file}.csv`;
    const r = run(['denoise', fx(file), '-o', out]);
    assert.equal(r.code, 1, `${file}: ${r.err}`);
    assert.match(r.err, pattern);
    assert.ok(!existsSync(join(work, out)), `${file} left ${out}`);
  }
  // An existing output stays intact when the run fails, even with --force.
  writeFileSync(join(work, 'intact.csv'), 'intact\n');
  const r = run(['denoise', fx('bad-cell.csv'), '-o', 'intact.csv', '--force']);
  assert.equal(r.code, 1);
  assert.equal(readFileSync(join(work, 'intact.csv'), 'utf8'), 'intact\n');
  // A missing folder is a clear error, and nothing is created.
  const m = run(['denoise', fx('gyro3.csv'), '-o', 'nope/out.csv']);
  assert.notEqual(m.code, 0);
  assert.match(m.err, /does not exist/);
  assert.deepEqual(leftovers(), []);
  assert.deepEqual(readdirSync(join(work, 'sub')), []);
});

test('a log longer than one call processes is refused while reading, with file and size', () => {
  const rows = ['t,gx', ...Array.from({ length: 5000 }, (_, i) => `${i / 100},${(i % 7) / 10}`)].join('\n');
  writeFileSync(join(work, 'long.csv'), `${rows}\n`);
  const r = run(['estimate', 'long.csv'], { GYROWAVE_MAX_ROWS: '1000' });
  assert.equal(r.code, 1, r.err);
  assert.match(r.err, /long\.csv: has more than 1000 data rows .*MB\): split the log/);
  const ok = run(['estimate', 'long.csv']);
  assert.equal(ok.code, 0, ok.err);
});

test('NaN, Inf and 1e300-scale cells: an error naming file, line and column, or finite output', () => {
  writeFileSync(join(work, 'nan.csv'), 't,gx\n0,1\n0.01,nan\n0.02,2\n');
  const n = run(['estimate', 'nan.csv']);
  assert.equal(n.code, 1);
  assert.match(n.err, /nan\.csv:3:/);
  const big = ['t,gx', ...Array.from({ length: 400 }, (_, i) => `${i / 100},${((i * 7919) % 13) * 1e301}`)].join('\n');
  writeFileSync(join(work, 'big.csv'), `${big}\n`);
  const b = run(['denoise', 'big.csv', '-o', 'big-out.csv']);
  assert.equal(b.code, 1, b.err);
  assert.match(b.err, /1e300/);
  assert.ok(!existsSync(join(work, 'big-out.csv')));
});

// The CLI's own file module (not a package export): from the installed package's folder.
const logio = () => import(new URL('./cli/logio.js', import.meta.resolve('gyrowave')));

test('a log that changes between its read and its rewrite is not written', async () => {
  const { readLogFile, rewriteLogFile } = await logio();
  const { DataError } = await import(new URL('./cli/errors.js', import.meta.resolve('gyrowave')));
  const changes = [
    // A row appended (the size changes).
    (p) => writeFileSync(p, `${readFileSync(p, 'utf8')}5.12,0.1,0.2,0.3\n`),
    // One digit changed in place (same size, a later modification time).
    (p) => {
      const t = readFileSync(p, 'utf8');
      const i = t.lastIndexOf('1');
      writeFileSync(p, `${t.slice(0, i)}2${t.slice(i + 1)}`);
      utimesSync(p, new Date(), new Date(Date.now() + 5000));
    },
  ];
  for (const [k, change] of changes.entries()) {
    const p = join(work, `moving-${k}.csv`);
    copyFileSync(fx('gyro3.csv'), p);
    const { log, identity } = readLogFile(p, {}, { quiet: true });
    const replacements = log.rateColumns.map((column, j) => ({ column, values: log.rateValues(j) }));
    change(p);
    const out = join(work, `moving-${k}-out.csv`);
    assert.throws(
      () => rewriteLogFile(p, identity, log, replacements, out, { quiet: true }),
      (e) => e instanceof DataError && /changed while it was being processed/.test(e.message),
    );
    assert.ok(!existsSync(out), 'no output');
    assert.deepEqual(leftovers(), [], 'no temporary file');
    // Unchanged, the same call writes the file, equal to the whole-buffer rewrite.
    copyFileSync(fx('gyro3.csv'), p);
    const again = readLogFile(p, {}, { quiet: true });
    const repl = again.log.rateColumns.map((column, j) => ({ column, values: again.log.rateValues(j).map((v) => v * 2) }));
    rewriteLogFile(p, again.identity, again.log, repl, out, { quiet: true });
    assert.deepEqual(readFileSync(out), Buffer.from(again.log.rewrite(readFileSync(p), repl)));
  }
});
