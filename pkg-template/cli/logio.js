// Files in and out. Logs are read through the Rust reader in WebAssembly (LogReader, the same
// one the web page uses), in chunks, with progress on stderr; outputs are written atomically.
import { openSync, readSync, closeSync, fstatSync, statSync, writeSync, fsyncSync, renameSync, unlinkSync, realpathSync } from 'node:fs';
import { dirname, basename, join, resolve } from 'node:path';
import { LogReader } from '../node.js';
import { DataError, UsageError } from './errors.js';
import { samplingReport } from './format.js';

const CHUNK = 1 << 20;
const PROGRESS_BYTES = 8 << 20;
// The most rows the CLI reads: the reader holds every column of the log in WebAssembly memory
// (8 bytes per cell), so this is kept below the 2^28 samples one call takes (MAX_SAMPLES of
// src/wasm/convert.rs). A longer log is refused as soon as its reader passes this many rows,
// before the rest is read. The variable lets the tests try the refusal on a small file.
const MAX_ROWS = Number(process.env.GYROWAVE_MAX_ROWS) > 0 ? Number(process.env.GYROWAVE_MAX_ROWS) : 2 ** 25;

/** A wasm error as a DataError for `file`, with the line number the Rust reader gives. */
export function dataError(file, e) {
  if (e instanceof DataError || e instanceof UsageError) return e;
  const msg = String(e?.message ?? e);
  const line = Number.isInteger(e?.line) && e.line > 0 ? e.line : undefined;
  // "line 12, column 3: not a number" -> "column 3: not a number", the line goes in front.
  const rest = line ? msg.replace(new RegExp(`^line ${line}(, |: )`), '') : msg;
  return new DataError(file, rest, line);
}

/**
 * Reads a log. Returns the parsed log (a ParsedLog from the wasm module) and, when `keep` is
 * set, the file's bytes (for the rewriter).
 * @param {string} file
 * @param {object} readOptions the ReadOptions of index.d.ts
 * @param {{ keep?: boolean, progress?: boolean, quiet?: boolean }} how
 */
export function readLogFile(file, readOptions, how = {}) {
  let fd;
  try {
    fd = openSync(file, 'r');
  } catch (e) {
    throw new DataError(file, `cannot open: ${e.code === 'ENOENT' ? 'no such file' : e.message}`);
  }
  try {
    const st = fstatSync(fd);
    if (st.isDirectory()) throw new DataError(file, 'is a directory, not a log file');
    const size = st.size;
    const show = how.progress ?? (process.stderr.isTTY && size > PROGRESS_BYTES && !how.quiet);
    const tty = process.stderr.isTTY;
    let reader;
    try {
      reader = new LogReader(readOptions);
    } catch (e) {
      throw new UsageError(e.message);
    }
    reader.sizeHint(size);
    const chunks = [];
    const buf = Buffer.allocUnsafe(CHUNK);
    let done = 0;
    let lastShown = -1;
    for (;;) {
      const n = readSync(fd, buf, 0, CHUNK, null);
      if (n === 0) break;
      const chunk = buf.subarray(0, n);
      try {
        reader.push(chunk);
      } catch (e) {
        throw dataError(file, e);
      }
      if (reader.rowsRead > MAX_ROWS) {
        throw new DataError(file, `has more than ${MAX_ROWS} data rows (the most one call processes; read ${((done + n) / 1e6).toFixed(1)} of ${(size / 1e6).toFixed(1)} MB): split the log`);
      }
      if (how.keep) chunks.push(Buffer.from(chunk));
      done += n;
      if (show) {
        const pct = size > 0 ? Math.min(100, Math.floor((100 * done) / size)) : 100;
        if (pct >= lastShown + (tty ? 1 : 10) || (pct === 100 && lastShown < 100)) {
          lastShown = pct;
          const text = `reading ${basename(file)}: ${pct}% (${(done / 1e6).toFixed(1)} MB, ${reader.rowsRead} rows)`;
          process.stderr.write(tty ? `\r${text}` : `${text}\n`);
        }
      }
    }
    if (show && tty) process.stderr.write('\n');
    let log;
    try {
      log = reader.finish();
    } catch (e) {
      throw dataError(file, e);
    }
    return { log, bytes: how.keep ? Buffer.concat(chunks, done) : null, size };
  } finally {
    closeSync(fd);
  }
}

/**
 * Checks that `output` may be written: not the input (by path or by inode), and not an
 * existing file unless `force`.
 */
export function checkOutput(cmd, output, { input, force }) {
  if (input !== undefined) {
    const same = resolve(output) === resolve(input) || sameFile(output, input);
    if (same) throw new UsageError(`refusing to overwrite the input ${input}: choose another -o`, cmd);
  }
  let st;
  try {
    st = statSync(output);
  } catch {
    return;
  }
  if (st.isDirectory()) throw new UsageError(`-o ${output} is a directory`, cmd);
  if (!force) throw new UsageError(`${output} exists; add --force to replace it`, cmd);
}

function sameFile(a, b) {
  try {
    const sa = statSync(a);
    const sb = statSync(b);
    return sa.dev === sb.dev && sa.ino === sb.ino;
  } catch {
    return false;
  }
}

/** Writes `bytes` to `output` atomically: a temporary file in the same folder, then rename. */
export function writeAtomically(output, bytes) {
  let dir = dirname(resolve(output));
  try {
    dir = realpathSync(dir);
  } catch {
    throw new DataError(output, `the folder ${dirname(output)} does not exist`);
  }
  const tmp = join(dir, `.${basename(output)}.${process.pid}.${Date.now()}.tmp`);
  let fd;
  try {
    fd = openSync(tmp, 'wx', 0o644);
    let off = 0;
    while (off < bytes.length) off += writeSync(fd, bytes, off, Math.min(bytes.length - off, 1 << 24));
    fsyncSync(fd);
    closeSync(fd);
    fd = undefined;
    renameSync(tmp, output);
  } catch (e) {
    if (fd !== undefined) closeSync(fd);
    try {
      unlinkSync(tmp);
    } catch {
      // already gone
    }
    throw new DataError(output, `cannot write: ${e.message}`);
  }
}

/** `samplingReport(log, givenRate)` (format.js), with a failure reported as a data error of
 * `file`. */
export function fileSamplingReport(file, log, givenRate) {
  try {
    return samplingReport(log, givenRate);
  } catch (e) {
    throw dataError(file, e);
  }
}
