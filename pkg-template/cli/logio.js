// Files in and out. Logs are read through the Rust reader in WebAssembly (LogReader, the same
// one the web page uses), in chunks, with progress on stderr; outputs are written atomically.
import { openSync, readSync, closeSync, fstatSync, statSync, writeSync, fsyncSync, renameSync, unlinkSync, realpathSync } from 'node:fs';
import { dirname, basename, join, resolve } from 'node:path';
import { LogReader } from '../node.js';
import { DataError, UsageError } from './errors.js';
import { samplingReport } from './format.js';

const CHUNK = 1 << 20;
const PROGRESS_BYTES = 8 << 20;
// The most rows the CLI reads: 2^28, the most samples one call takes (MAX_SAMPLES of
// src/wasm/convert.rs). The reader holds the time and rate columns in WebAssembly memory
// (8 bytes per cell, at most 4 GiB in all) and says so when it cannot grow them. A longer log
// is refused as soon as its reader passes this many rows, before the rest is read. The
// variable lets the tests try the refusal on a small file.
const MAX_ROWS = Number(process.env.GYROWAVE_MAX_ROWS) > 0 ? Number(process.env.GYROWAVE_MAX_ROWS) : 2 ** 28;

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
 * A progress line on stderr for a pass over `size` bytes of `file` (`verb`: reading,
 * writing): shown when asked, or on a terminal for files over 8 MB unless quiet. Returns
 * `update(doneBytes, extra)` and `end()`.
 */
function progressLine(verb, file, size, how) {
  const show = how.progress ?? (process.stderr.isTTY && size > PROGRESS_BYTES && !how.quiet);
  const tty = process.stderr.isTTY;
  let lastShown = -1;
  return {
    update(done, extra = '') {
      if (!show) return;
      const pct = size > 0 ? Math.min(100, Math.floor((100 * done) / size)) : 100;
      if (pct >= lastShown + (tty ? 1 : 10) || (pct === 100 && lastShown < 100)) {
        lastShown = pct;
        const text = `${verb} ${basename(file)}: ${pct}% (${(done / 1e6).toFixed(1)} MB${extra})`;
        process.stderr.write(tty ? `\r${text}` : `${text}\n`);
      }
    },
    end() {
      if (show && tty && lastShown >= 0) process.stderr.write('\n');
    },
  };
}

/** What identifies a file's contents between two reads: size, modification time, inode. */
const identity = (st) => ({ size: st.size, mtimeMs: st.mtimeMs, ino: st.ino, dev: st.dev });
const sameIdentity = (a, b) => a.size === b.size && a.mtimeMs === b.mtimeMs && a.ino === b.ino && a.dev === b.dev;

/**
 * Reads a log. Returns the parsed log (a ParsedLog from the wasm module), the file's size and
 * its identity (for {@link rewriteLogFile}, which reads it again).
 * @param {string} file
 * @param {object} readOptions the ReadOptions of index.d.ts
 * @param {{ progress?: boolean, quiet?: boolean }} how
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
    const progress = progressLine('reading', file, size, how);
    let reader;
    try {
      reader = new LogReader(readOptions);
    } catch (e) {
      throw new UsageError(e.message);
    }
    reader.sizeHint(size);
    const buf = Buffer.allocUnsafe(CHUNK);
    let done = 0;
    for (;;) {
      const n = readSync(fd, buf, 0, CHUNK, null);
      if (n === 0) break;
      try {
        reader.push(buf.subarray(0, n));
      } catch (e) {
        throw dataError(file, e);
      }
      if (reader.rowsRead > MAX_ROWS) {
        throw new DataError(file, `has more than ${MAX_ROWS} data rows (the most one call processes; read ${((done + n) / 1e6).toFixed(1)} of ${(size / 1e6).toFixed(1)} MB): split the log`);
      }
      done += n;
      progress.update(done, `, ${reader.rowsRead} rows`);
    }
    progress.end();
    let log;
    try {
      log = reader.finish();
    } catch (e) {
      throw dataError(file, e);
    }
    return { log, size, identity: identity(st) };
  } finally {
    closeSync(fd);
  }
}

/**
 * Writes `file` (read into `log` by {@link readLogFile}, whose `identity` is given) to
 * `output` with the `replacements` ({ column, values }) in place of those columns' numbers,
 * every other byte unchanged, atomically. The original is read again in chunks and each
 * chunk's rewritten lines are written at once, so neither file is ever whole in memory. The
 * original must be unchanged since it was read (size, modification time and inode, checked
 * before and after): otherwise a DataError, and `output` is not written. `how.beforeRename`
 * is passed to {@link writeAtomicallyWith}; `how.progress` and `how.quiet` as for reading.
 */
export function rewriteLogFile(file, identityRead, log, replacements, output, how = {}) {
  let fd;
  try {
    fd = openSync(file, 'r');
  } catch (e) {
    throw new DataError(file, `cannot open it again to rewrite it: ${e.message}`);
  }
  const changed = () => new DataError(file, 'changed while it was being processed; run again on a file that is not being written');
  let rewriter;
  try {
    try {
      rewriter = log.rewriter(replacements);
    } catch (e) {
      throw dataError(file, e);
    }
    if (!sameIdentity(identity(fstatSync(fd)), identityRead)) throw changed();
    const progress = progressLine('writing', output, identityRead.size, how);
    writeAtomicallyWith(output, (write) => {
      const buf = Buffer.allocUnsafe(CHUNK);
      let done = 0;
      for (;;) {
        const n = readSync(fd, buf, 0, CHUNK, done);
        if (n === 0) break;
        let out;
        try {
          out = rewriter.push(buf.subarray(0, n));
        } catch (e) {
          throw dataError(file, e);
        }
        write(out);
        done += n;
        progress.update(done);
      }
      let rest;
      try {
        rest = rewriter.finish();
      } catch (e) {
        throw dataError(file, e);
      }
      // A failed write is the output's error (writeAtomicallyWith), not the log's.
      write(rest);
      progress.end();
      if (!sameIdentity(identity(fstatSync(fd)), identityRead) || done !== identityRead.size) throw changed();
    }, how.beforeRename);
  } finally {
    closeSync(fd);
    rewriter?.free();
  }
}

/**
 * The rate columns' values copied out of `log` (one Float64Array each, `rateColumns` order),
 * after which the log frees them in WebAssembly memory (`dropValues`): on a long log the
 * module's memory is needed for the calls that follow (a wasm32 module has 4 GiB). Take the
 * sampling report first.
 */
export function takeRateColumns(log) {
  const columns = log.rateColumns.map((col, k) => log.rateValues(k));
  log.dropValues();
  return columns;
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
  writeAtomicallyWith(output, (write) => write(bytes));
}

/**
 * Writes `output` atomically from `fill(write)`, which calls `write(bytes)` for each piece in
 * order: a temporary file in the same folder, synced, then renamed over `output`. When `fill`
 * throws, the temporary file is removed and its error passes through (a DataError or
 * UsageError as it is; any other as "cannot write"). `beforeRename()`, when given, runs just
 * before the rename and may throw to keep `output` as it is.
 */
export function writeAtomicallyWith(output, fill, beforeRename) {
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
    fill((bytes) => {
      let off = 0;
      while (off < bytes.length) off += writeSync(fd, bytes, off, Math.min(bytes.length - off, 1 << 24));
    });
    fsyncSync(fd);
    closeSync(fd);
    fd = undefined;
    beforeRename?.();
    renameSync(tmp, output);
  } catch (e) {
    if (fd !== undefined) closeSync(fd);
    try {
      unlinkSync(tmp);
    } catch {
      // already gone
    }
    if (e instanceof DataError || e instanceof UsageError) throw e;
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
