//! The incremental reader: [`LogReader`] takes chunks at any boundaries and keeps, besides the
//! parsed `f64` columns, only the unfinished last line (and, before the dialect is known, the
//! sample of at most 16 MiB, normally a few KiB).

use super::dialect::{sniff, Plan, SampleScan};
use super::fields::{
    blank_delims, check_text, is_clean_ascii, line_kind_at, memchr, split_bom, Fields, LineKind,
    LineSplitter, SplitError,
};
use super::number::{parse_number, scan_decimal, NumError};
use super::{Delimiter, Log, ReadOptions};
use crate::error::{Error, Result};

const SKIP: u32 = u32::MAX;

/// Why a data row failed.
enum RowError {
    Short(usize),
    Long(usize),
    Number {
        col: usize,
        kind: NumError,
        start: usize,
        end: usize,
        at_end: bool,
    },
    Split {
        col: usize,
        kind: SplitError,
    },
}

/// Turns data rows into columns.
#[derive(Debug)]
struct RowSink {
    plan: Plan,
    delims: &'static [u8],
    /// Per field: the slot in `values`, or SKIP.
    slots: Vec<u32>,
    /// Rate columns in `plan.rate_columns` order, then the time column.
    values: Vec<Vec<f64>>,
    rows: usize,
    data_start_line: usize,
    /// The lines now coming are known to be ASCII without NUL (their chunk was checked
    /// whole), so [`check_text`] is skipped for them.
    clean: bool,
    /// The delimiter byte, 0 for runs of whitespace.
    delim: u8,
    /// The decimal separator.
    sep: u8,
    /// Whether [`RowSink::row_fast`] may be tried: not when the decimal separator is also
    /// the delimiter (a decimal comma in a comma file, where numbers must be quoted).
    fast: bool,
}

impl RowSink {
    fn new(plan: Plan) -> Self {
        let mut slots = vec![SKIP; plan.dialect.fields];
        for (k, &c) in plan.rate_columns.iter().enumerate() {
            slots[c] = k as u32;
        }
        let n = plan.rate_columns.len();
        if let Some(t) = plan.time_column {
            slots[t] = n as u32;
        }
        let values = vec![Vec::new(); n + usize::from(plan.time_column.is_some())];
        let delim = match plan.dialect.delimiter {
            Delimiter::Comma => b',',
            Delimiter::Semicolon => b';',
            Delimiter::Tab => b'\t',
            Delimiter::Whitespace => 0,
        };
        let sep = if plan.dialect.decimal_comma {
            b','
        } else {
            b'.'
        };
        RowSink {
            delims: blank_delims(plan.dialect.delimiter),
            plan,
            slots,
            values,
            rows: 0,
            data_start_line: 0,
            clean: false,
            delim,
            sep,
            fast: delim != sep,
        }
    }

    /// The row reader for the usual line (unquoted numbers and text, nothing unusual): one
    /// pass that finds each field's end while it reads the number in it ([`scan_decimal`]),
    /// with no other per-cell work. `false` when the line is anything else (a quote, an
    /// empty or odd cell, a number outside the fast path, a short or long row): the values
    /// it pushed are then taken back and [`RowSink::row`] reads the line the general way,
    /// which gives the same numbers (the fast path's are `str::parse`'s) or the error.
    #[inline]
    fn row_fast(&mut self, b: &[u8]) -> bool {
        let n = b.len();
        let delim = self.delim;
        let pad = |c: u8| c == b' ' || (c == b'\t' && delim != b'\t');
        let fields = self.plan.dialect.fields;
        let mut i = 0;
        for idx in 0..fields {
            while i < n && pad(b[i]) {
                i += 1;
            }
            let slot = self.slots[idx];
            if slot != SKIP {
                match scan_decimal(b, i, self.sep) {
                    Some((v, end)) => {
                        self.values[slot as usize].push(v);
                        i = end;
                    }
                    None => return false,
                }
                while i < n && pad(b[i]) {
                    i += 1;
                }
            } else {
                if i >= n || b[i] == b'"' {
                    return false;
                }
                if delim == 0 {
                    while i < n && !pad(b[i]) {
                        i += 1;
                    }
                    while i < n && pad(b[i]) {
                        i += 1;
                    }
                } else {
                    i = memchr(delim, &b[i..]).map_or(n, |k| i + k);
                }
            }
            if idx + 1 < fields {
                // The next field: after the delimiter (whitespace: after the padding that
                // ended this field).
                if delim == 0 {
                    if i == n || !pad(b[i - 1]) {
                        return false;
                    }
                } else if i < n && b[i] == delim {
                    i += 1;
                } else {
                    return false;
                }
            } else {
                // After the last field only empty ones may follow (a trailing delimiter).
                return b[i..].iter().all(|&c| pad(c) || (delim != 0 && c == delim));
            }
        }
        true
    }

    /// Room for `rows` more values in every column. A long column grows by an eighth of its
    /// length (at least `rows`), not by doubling: at tens of millions of rows a doubling would
    /// ask for far more memory than the few percent needed (a wasm32 module has 4 GiB). With
    /// the size hint's `expected` row count it grows at once to that, by at most 4× (so a
    /// bogus hint on a small log asks for little): one reallocation of each column instead of
    /// several, whose freed blocks would fragment the module's memory.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] (`log`) when the memory cannot be had.
    fn make_room(&mut self, rows: usize, expected: Option<usize>) -> Result<()> {
        let columns = self.values.len();
        // Towards the hint's estimate in one step (at most 4× the length, 2^28 rows and 3 GiB
        // of columns): a 24 h log at 1 kHz passes 2^25 rows with 39 % read.
        let cap = (1usize << 28).min((3usize << 30) / 8 / columns.max(1));
        for v in &mut self.values {
            if v.capacity() - v.len() >= rows {
                continue;
            }
            let len = v.len();
            let towards = expected.map_or(0, |e| e.min(len.saturating_mul(4)).min(cap));
            let target = (len + rows.max(len / 8)).max(towards);
            if v.try_reserve_exact(target - len).is_err() && v.try_reserve_exact(rows).is_err() {
                let mib = (v.len() * columns * 8) >> 20;
                return Err(Error::InvalidParameter {
                    name: "log",
                    reason: format!(
                        "its {columns} columns read so far ({} rows, {mib} MiB) need more memory than can be had: read fewer columns, or split the log",
                        v.len()
                    ),
                });
            }
        }
        Ok(())
    }

    fn reserve(&mut self, rows: usize) {
        // A hint only: a size that cannot be reserved (a bogus or huge `size_hint`) is ignored
        // rather than aborting on "capacity overflow" or an allocation failure.
        for v in &mut self.values {
            let _ = v.try_reserve(rows.saturating_sub(v.len()));
        }
    }

    #[inline]
    fn row(&mut self, content: &[u8]) -> std::result::Result<(), RowError> {
        if self.fast {
            if self.row_fast(content) {
                return Ok(());
            }
            for v in &mut self.values {
                v.truncate(self.rows);
            }
        }
        let fields = self.plan.dialect.fields;
        let dc = self.plan.dialect.decimal_comma;
        let mut it = Fields::new(content, self.plan.dialect.delimiter);
        let mut idx = 0;
        while let Some(f) = it.next() {
            let span = f.map_err(|kind| RowError::Split { col: idx, kind })?;
            if idx < fields {
                let slot = self.slots[idx];
                if slot != SKIP {
                    let cell =
                        std::str::from_utf8(&content[span.start..span.end]).unwrap_or("\u{fffd}");
                    match parse_number(cell, dc) {
                        Ok(v) => self.values[slot as usize].push(v),
                        Err(kind) => {
                            return Err(RowError::Number {
                                col: idx,
                                kind,
                                start: span.start,
                                end: span.end,
                                at_end: it.is_done(),
                            })
                        }
                    }
                }
            } else if !span.is_empty() {
                let mut got = idx + 1;
                let mut n = got;
                for s in it.by_ref() {
                    n += 1;
                    if s.is_ok_and(|s| !s.is_empty()) {
                        got = n;
                    }
                }
                return Err(RowError::Long(got));
            }
            idx += 1;
        }
        if idx < fields {
            return Err(RowError::Short(idx));
        }
        Ok(())
    }

    fn count_context(&self) -> String {
        match self.plan.dialect.header_line {
            Some(h) => format!("as the header on line {h}"),
            None if self.rows > 0 => {
                format!("as the first data row on line {}", self.data_start_line)
            }
            None => "as the first data row".to_string(),
        }
    }

    fn describe(&self, no: usize, content: &[u8], e: &RowError) -> Error {
        let text = std::str::from_utf8(content).unwrap_or("");
        let expected = self.plan.dialect.fields;
        let (column, message) = match *e {
            RowError::Short(got) | RowError::Long(got) => (
                0,
                format!(
                    "expected {expected} fields ({}), got {got}",
                    self.count_context()
                ),
            ),
            RowError::Number {
                col,
                kind,
                start,
                end,
                ..
            } => (
                col + 1,
                format!(
                    "{} (column '{}')",
                    kind.message(text.get(start..end).unwrap_or("")),
                    self.plan.header[col]
                ),
            ),
            RowError::Split { col, kind } => (col + 1, kind.message().to_string()),
        };
        Error::Parse {
            line: no,
            column,
            message,
        }
    }

    fn line(&mut self, no: usize, content: &[u8], term: &[u8]) -> Result<()> {
        // A line that starts with a digit, a sign or a point is a record (no BOM, not blank,
        // not a comment, not `sep=`), the usual case; the others are classified in full.
        let number_first = matches!(content.first(), Some(b'0'..=b'9' | b'-' | b'+' | b'.'));
        let content = if number_first {
            content
        } else {
            split_bom(no, content).1
        };
        if !self.clean {
            check_text(no, content)?;
        }
        if (!number_first && line_kind_at(no, content, self.delims) != LineKind::Record)
            || self.plan.dialect.header_line == Some(no)
        {
            return Ok(());
        }
        match self.row(content) {
            Ok(()) => {
                if self.rows == 0 {
                    self.data_start_line = no;
                }
                self.rows += 1;
                Ok(())
            }
            Err(e) => {
                let cut = term.is_empty()
                    && match e {
                        RowError::Short(_) => true,
                        RowError::Number {
                            at_end, start, end, ..
                        } => {
                            at_end
                                && content[start..end]
                                    .iter()
                                    .all(|b| b"0123456789+-.eE,".contains(b))
                        }
                        RowError::Split { kind, .. } => kind == SplitError::UnterminatedQuote,
                        RowError::Long(_) => false,
                    };
                let err = self.describe(no, content, &e);
                if !cut {
                    return Err(err);
                }
                for v in &mut self.values {
                    v.truncate(self.rows);
                }
                self.plan.warnings.push(format!(
                    "{err}: the last line has no line ending and is incomplete, so it is ignored \
                     (the log was probably cut off while being written)"
                ));
                Ok(())
            }
        }
    }
}

#[derive(Debug)]
struct Parser {
    splitter: LineSplitter,
    sink: RowSink,
    /// The unfinished line the splitter holds is ASCII without NUL.
    carry_clean: bool,
}

impl Parser {
    fn push(&mut self, chunk: &[u8]) -> Result<()> {
        // One check of the whole chunk instead of one per line (the lines of a chunk that
        // is not clean, or that continue an unclean carry, are checked one by one).
        let clean = is_clean_ascii(chunk);
        let before = self.splitter.lines();
        let sink = &mut self.sink;
        sink.clean = clean && self.carry_clean;
        let r = self.splitter.push(chunk, |no, c, t| sink.line(no, c, t));
        // The carry is now this chunk's tail, or, when no line ended in it, the old carry
        // and the whole chunk.
        self.carry_clean = clean && (self.carry_clean || self.splitter.lines() > before);
        r
    }

    fn finish(&mut self) -> Result<()> {
        let sink = &mut self.sink;
        sink.clean = self.carry_clean;
        self.splitter.finish(|no, c, t| sink.line(no, c, t))
    }
}

#[derive(Debug)]
enum State {
    Sniffing { buf: Vec<u8>, scan: SampleScan },
    Parsing(Box<Parser>),
}

/// Incremental log reader: push chunks (any boundaries: mid-line, mid-character, mid-CRLF),
/// then [`finish`](LogReader::finish).
///
/// ```
/// use gyrowave::log::{LogReader, ReadOptions};
/// let mut r = LogReader::new(ReadOptions::default()).unwrap();
/// r.push(b"time,gx\n0.0,1.5\n0.01,").unwrap();
/// r.push(b"2.5\n").unwrap();
/// let log = r.finish().unwrap();
/// assert_eq!(log.time.as_deref(), Some(&[0.0, 0.01][..]));
/// assert_eq!(log.rates, vec![vec![1.5, 2.5]]);
/// ```
///
/// Memory: the parsed columns, the unfinished last line (≤ 4 MiB), and until the dialect is
/// decided the sample (the first 64 records, normally a few KiB, ≤ 16 MiB). After an error,
/// every later call returns the same error.
#[derive(Debug)]
pub struct LogReader {
    opts: ReadOptions,
    bytes: u64,
    size_hint: Option<u64>,
    state: State,
    failed: Option<Error>,
    /// Whether rows may take [`RowSink::row_fast`] (always, except in the test that checks
    /// it against the general path).
    fast_rows: bool,
}

/// The rows a file of `size_hint` bytes will have, from the `bytes` read so far holding `rows`
/// rows (2 % more, and at most one row per two bytes).
fn expected_rows(size_hint: Option<u64>, bytes: u64, rows: usize) -> Option<usize> {
    let total = size_hint? as f64;
    let per_row = (bytes as f64 / rows.max(1) as f64).max(2.0);
    // f64 → usize saturates, also on 32-bit targets.
    Some((total / per_row * 1.02 + 16.0).min(total / 2.0 + 16.0) as usize)
}

impl LogReader {
    /// A reader with these options.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] when `time_column` is given with `no_time_column`. Column
    /// names are checked against the header once it is read (errors from `push` or `finish`).
    pub fn new(opts: ReadOptions) -> Result<LogReader> {
        if opts.no_time_column && opts.time_column.is_some() {
            return Err(Error::InvalidParameter {
                name: "time column",
                reason: "a time column is given together with no_time_column".to_string(),
            });
        }
        Ok(LogReader {
            opts,
            bytes: 0,
            size_hint: None,
            state: State::Sniffing {
                buf: Vec::new(),
                scan: SampleScan::default(),
            },
            failed: None,
            fast_rows: true,
        })
    }

    /// Tells the reader the file's total size so that it reserves the columns once (from the
    /// bytes per row of what it has read) instead of growing them; optional.
    pub fn size_hint(&mut self, total_bytes: u64) {
        self.size_hint = Some(total_bytes);
        self.apply_hint();
    }

    fn apply_hint(&mut self) {
        let State::Parsing(p) = &mut self.state else {
            return;
        };
        let Some(est) = expected_rows(self.size_hint, self.bytes, p.sink.rows) else {
            return;
        };
        // At most 2^25 rows ahead: a bogus hint must not reserve gigabytes. A longer log grows
        // its columns as it is read ([`RowSink::make_room`], towards the hint's estimate).
        p.sink.reserve(est.min(1 << 25));
    }

    /// Feeds the next chunk of the file.
    ///
    /// # Errors
    /// [`Error::Parse`] for the first bad line met (binary data, a bad cell, a ragged row), or
    /// [`Error::InvalidParameter`] for a column that the header does not have.
    pub fn push(&mut self, chunk: &[u8]) -> Result<()> {
        if let Some(e) = &self.failed {
            return Err(e.clone());
        }
        self.bytes += chunk.len() as u64;
        let r = self.push_inner(chunk);
        if let Err(e) = &r {
            self.failed = Some(e.clone());
        }
        r
    }

    fn push_inner(&mut self, chunk: &[u8]) -> Result<()> {
        match &mut self.state {
            State::Parsing(p) => {
                let expected = expected_rows(self.size_hint, self.bytes, p.sink.rows);
                // A row takes at least two bytes, and one line may be carried over.
                p.sink.make_room(chunk.len() / 2 + 1, expected)?;
                p.push(chunk)
            }
            State::Sniffing { buf, scan } => {
                if buf.is_empty() {
                    // Sniff straight from the chunk when it holds the whole sample.
                    if let Some(end) = scan.scan(chunk, false)? {
                        let plan = sniff(&chunk[..end], &self.opts, false)?;
                        return self.start(plan, chunk);
                    }
                    buf.extend_from_slice(chunk);
                    return Ok(());
                }
                buf.extend_from_slice(chunk);
                match scan.scan(buf, false)? {
                    None => Ok(()),
                    Some(end) => {
                        let buf = std::mem::take(buf);
                        let plan = sniff(&buf[..end], &self.opts, false)?;
                        self.start(plan, &buf)
                    }
                }
            }
        }
    }

    fn start(&mut self, plan: Plan, buffered: &[u8]) -> Result<()> {
        let mut parser = Box::new(Parser {
            splitter: LineSplitter::new(plan.mode),
            sink: RowSink::new(plan),
            carry_clean: true,
        });
        parser.sink.fast &= self.fast_rows;
        parser.push(buffered)?;
        self.state = State::Parsing(parser);
        self.apply_hint();
        Ok(())
    }

    /// Bytes pushed so far (for progress).
    pub fn bytes_read(&self) -> u64 {
        self.bytes
    }

    /// Data rows parsed so far (0 until the dialect is decided, after the first 64 records).
    pub fn rows_read(&self) -> usize {
        match &self.state {
            State::Parsing(p) => p.sink.rows,
            State::Sniffing { .. } => 0,
        }
    }

    /// Ends the file and returns the log.
    ///
    /// # Errors
    /// As [`push`](LogReader::push), and [`Error::Parse`] when the file has no data row.
    pub fn finish(mut self) -> Result<Log> {
        if let Some(e) = self.failed.take() {
            return Err(e);
        }
        if let State::Sniffing { buf, scan } = &mut self.state {
            let buf = std::mem::take(buf);
            let end = scan.scan(&buf, true)?.unwrap_or(buf.len());
            let plan = sniff(&buf[..end], &self.opts, end == buf.len())?;
            self.start(plan, &buf)?;
        }
        let State::Parsing(mut p) = self.state else {
            unreachable!("the reader is parsing after start")
        };
        p.finish()?;
        let lines = p.splitter.lines();
        let RowSink {
            plan,
            mut values,
            rows,
            data_start_line,
            ..
        } = p.sink;
        if rows == 0 {
            return Err(Error::Parse {
                line: lines + 1,
                column: 0,
                message: "no complete data rows".to_string(),
            });
        }
        let time = plan.time_column.map(|_| values.pop().unwrap_or_default());
        Ok(Log {
            dialect: plan.dialect,
            header: plan.header,
            time_column: plan.time_column,
            time_scale: plan.time_scale,
            time,
            rate_columns: plan.rate_columns,
            rates: values,
            data_start_line,
            rows,
            warnings: plan.warnings,
        })
    }
}

/// Reads a whole log held in memory: [`LogReader`] with one chunk.
///
/// ```
/// use gyrowave::log::{read_log, ReadOptions, Delimiter};
/// let log = read_log(b"t;gx\n0;1,5\n0,01;2,25\n", &ReadOptions::default()).unwrap();
/// assert_eq!(log.dialect.delimiter, Delimiter::Semicolon);
/// assert!(log.dialect.decimal_comma);
/// assert_eq!(log.rates[0], [1.5, 2.25]);
/// ```
///
/// # Errors
/// As [`LogReader::push`] and [`LogReader::finish`].
pub fn read_log(bytes: &[u8], opts: &ReadOptions) -> Result<Log> {
    let mut r = LogReader::new(opts.clone())?;
    r.push(bytes)?;
    r.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(bytes: &[u8], fast: bool, chunk: usize) -> Result<Log> {
        let mut r = LogReader::new(ReadOptions::default())?;
        r.fast_rows = fast;
        for c in bytes.chunks(chunk.max(1)) {
            r.push(c)?;
        }
        r.finish()
    }

    /// The fast row path and the general one give the same log or the same error, on random
    /// log-like texts (every dialect's bytes, quotes, comments, junk, cut last lines).
    #[test]
    fn fast_rows_equal_the_general_path() {
        let mut x = 0x2545_f491_4f6c_dd1du64;
        let mut next = move |n: usize| {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x % n as u64) as usize
        };
        let pieces: [&[u8]; 24] = [
            b"0", b"1", b"7", b"25", b".", b"-", b"+", b"e", b"E", b"e-5", b"1e400", b"nan", b",",
            b",", b";", b"\t", b" ", b"  ", b"\"", b"a", b"#", b"\n", b"\r\n", b"0.125",
        ];
        let mut same_ok = 0;
        for round in 0..4000 {
            let mut t: Vec<u8> = match round % 4 {
                0 => b"t,gx,gy\n".to_vec(),
                1 => b"t;gx;gy\n".to_vec(),
                2 => b"t\tgx\tstatus\n".to_vec(),
                _ => b"t gx gy\n".to_vec(),
            };
            let sep: &[u8] = [b",", b";", b"\t", b" "][round % 4];
            // Mostly well-formed rows, with random pieces spliced in.
            for _ in 0..(1 + next(12)) {
                for c in 0..3 {
                    if c > 0 {
                        t.extend_from_slice(sep);
                    }
                    let status = round % 4 == 2 && c == 2;
                    t.extend_from_slice(if status {
                        &b"OK"[..]
                    } else {
                        [&b"1.5"[..], b"-0.25", b"12", b"3e2"][next(4)]
                    });
                    if next(4 + 30 * (round % 3)) == 0 {
                        t.extend_from_slice(pieces[next(pieces.len())]);
                    }
                }
                t.extend_from_slice(if next(8) == 0 { b"" } else { b"\n" });
            }
            let chunk = 1 + next(40);
            let a = read(&t, true, t.len());
            let b = read(&t, false, t.len());
            assert_eq!(a, b, "{:?}", String::from_utf8_lossy(&t));
            assert_eq!(
                read(&t, true, chunk),
                a,
                "chunks of {chunk}: {:?}",
                String::from_utf8_lossy(&t)
            );
            same_ok += usize::from(a.is_ok());
        }
        assert!(
            same_ok > 1000 && same_ok < 3900,
            "{same_ok} of the random logs were read without an error"
        );
    }
}
