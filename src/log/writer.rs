//! Writing: the rewriter, which replaces some columns' numbers in the original text and keeps
//! every other byte, and a plain CSV writer.

use super::fields::{
    blank_delims, line_kind_at, split_bom, Fields, LineKind, LineMode, LineSplitter,
};
use super::number::write_number;
use super::{Delimiter, LineEnding, Log};
use crate::error::{Error, Result};

/// Writes one line of the original, replacing cells of data rows.
#[derive(Debug)]
struct LineWriter<R> {
    delimiter: Delimiter,
    delims: &'static [u8],
    decimal_comma: bool,
    header_line: Option<usize>,
    total: usize,
    row: usize,
    /// (column, values), sorted by column.
    repl: Vec<(usize, R)>,
}

impl<R: AsRef<[f64]>> LineWriter<R> {
    fn line(&mut self, no: usize, content: &[u8], term: &[u8], out: &mut Vec<u8>) -> Result<()> {
        let (bom, body) = split_bom(no, content);
        let is_data = self.row < self.total
            && line_kind_at(no, body, self.delims) == LineKind::Record
            && self.header_line != Some(no);
        if !is_data || self.repl.is_empty() {
            out.extend_from_slice(content);
            out.extend_from_slice(term);
            self.row += usize::from(is_data);
            return Ok(());
        }
        out.extend_from_slice(bom);
        let mut last = 0;
        let mut j = 0;
        for (idx, f) in Fields::new(body, self.delimiter).enumerate() {
            let span = f.map_err(|e| Error::Parse {
                line: no,
                column: idx + 1,
                message: e.message().to_string(),
            })?;
            if idx != self.repl[j].0 {
                continue;
            }
            out.extend_from_slice(&body[last..span.start]);
            let at = out.len();
            write_number(out, self.repl[j].1.as_ref()[self.row], self.decimal_comma);
            let sep = if self.decimal_comma { b',' } else { b'.' };
            if body[span.start..span.end].contains(&sep) {
                keep_separator(out, at, sep);
            }
            if !span.quoted && self.decimal_comma && self.delimiter == Delimiter::Comma {
                // "1,5" must be quoted in a comma-separated file.
                if out[at..].contains(&b',') {
                    out.insert(at, b'"');
                    out.push(b'"');
                }
            }
            last = span.end;
            j += 1;
            if j == self.repl.len() {
                break;
            }
        }
        if j < self.repl.len() {
            return Err(Error::Parse {
                line: no,
                column: 0,
                message: "the row has fewer fields than when the log was read: is this the same \
                          file?"
                    .to_string(),
            });
        }
        out.extend_from_slice(&body[last..]);
        out.extend_from_slice(term);
        self.row += 1;
        Ok(())
    }
}

/// Gives the number written at `out[at..]` a decimal separator when it has none (`2` →
/// `2.0`, `1e-7` → `1.0e-7`), for a cell whose original had one. The sniffer decides the
/// decimal separator from the cells that hold one, so a rewrite that drops them all could make
/// the new file read with the other separator.
fn keep_separator(out: &mut Vec<u8>, at: usize, sep: u8) {
    if out[at..].contains(&sep) {
        return;
    }
    let end = out[at..]
        .iter()
        .position(|&b| b == b'e')
        .map_or(out.len(), |e| at + e);
    out.splice(end..end, [sep, b'0']);
}

/// Incremental form of [`rewrite_columns`]: push the original in chunks (any boundaries), get
/// the rewritten bytes appended to `out` as lines complete.
///
/// ```
/// use gyrowave::log::{read_log, LogRewriter, ReadOptions};
/// let text = b"time,gx,note\n0,1.25,a\n1,2.5,b\n";
/// let log = read_log(text, &ReadOptions::default()).unwrap();
/// let mut w = LogRewriter::new(&log, &[(1, &[0.5, -1.0][..])]).unwrap();
/// let mut out = Vec::new();
/// for chunk in text.chunks(5) {
///     w.push(chunk, &mut out).unwrap();
/// }
/// w.finish(&mut out).unwrap();
/// assert_eq!(out, b"time,gx,note\n0,0.5,a\n1,-1.0,b\n");
/// ```
///
/// The values are borrowed (`R = &[f64]`, [`LogRewriter::new`]) or owned (`R = Vec<f64>`,
/// [`LogRewriter::from_owned`], for a rewriter that outlives its caller's buffers, as the
/// npm package's).
#[derive(Debug)]
pub struct LogRewriter<R> {
    splitter: LineSplitter,
    writer: LineWriter<R>,
}

impl<'a> LogRewriter<&'a [f64]> {
    /// A rewriter of the file `log` was read from, replacing column `c`'s cells (an index into
    /// `log.header`) by `values` for every `(c, values)`.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for a column index out of range or given twice,
    /// [`Error::LengthMismatch`] when `values` does not have `log.rows` values,
    /// [`Error::NonFinite`] for a NaN or infinite value (index = row).
    pub fn new(log: &Log, replacements: &[(usize, &'a [f64])]) -> Result<Self> {
        LogRewriter::from_owned(log, replacements.to_vec())
    }
}

impl<R: AsRef<[f64]>> LogRewriter<R> {
    /// [`LogRewriter::new`] taking the `(column, values)` pairs by value.
    ///
    /// # Errors
    /// As [`LogRewriter::new`].
    pub fn from_owned(log: &Log, replacements: Vec<(usize, R)>) -> Result<Self> {
        let mut repl = replacements;
        repl.sort_by_key(|r| r.0);
        for (k, (c, v)) in repl.iter().enumerate() {
            let (c, v) = (*c, v.as_ref());
            if c >= log.header.len() {
                return Err(Error::InvalidParameter {
                    name: "column",
                    reason: format!(
                        "column index {c} is out of range: the log has {} columns",
                        log.header.len()
                    ),
                });
            }
            if k > 0 && repl[k - 1].0 == c {
                return Err(Error::InvalidParameter {
                    name: "column",
                    reason: format!("column '{}' ({c}) is replaced twice", log.header[c]),
                });
            }
            if v.len() != log.rows {
                return Err(Error::LengthMismatch {
                    what: format!("replacement values for column '{}'", log.header[c]),
                    expected: log.rows,
                    got: v.len(),
                });
            }
            if let Some((index, &value)) = v.iter().enumerate().find(|(_, x)| !x.is_finite()) {
                return Err(Error::NonFinite { index, value });
            }
        }
        let mode = if log.dialect.line_ending == LineEnding::Cr {
            LineMode::Cr
        } else {
            LineMode::Lf
        };
        Ok(LogRewriter {
            splitter: LineSplitter::new(mode),
            writer: LineWriter {
                delimiter: log.dialect.delimiter,
                delims: blank_delims(log.dialect.delimiter),
                decimal_comma: log.dialect.decimal_comma,
                header_line: if log.dialect.header_in_comment {
                    None
                } else {
                    log.dialect.header_line
                },
                total: log.rows,
                row: 0,
                repl,
            },
        })
    }

    /// Feeds the next chunk of the original; appends what is complete to `out`.
    ///
    /// # Errors
    /// [`Error::Parse`] when the original does not match the log (a different file).
    pub fn push(&mut self, chunk: &[u8], out: &mut Vec<u8>) -> Result<()> {
        let w = &mut self.writer;
        self.splitter.push(chunk, |no, c, t| w.line(no, c, t, out))
    }

    /// Ends the original; appends the rest to `out`.
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] when the original has fewer data rows than the log.
    pub fn finish(mut self, out: &mut Vec<u8>) -> Result<()> {
        let w = &mut self.writer;
        self.splitter.finish(|no, c, t| w.line(no, c, t, out))?;
        if w.row < w.total {
            return Err(Error::LengthMismatch {
                what: "data rows of the original file (is it the file the log was read from?)"
                    .to_string(),
                expected: w.total,
                got: w.row,
            });
        }
        Ok(())
    }
}

/// Writes `original` (the file `log` was read from) back with the numbers of the given columns
/// replaced, `(column index into log.header, values)`, one value per data row.
///
/// The new numbers are the shortest text that reads back as the same `f64` (see
/// [`format_number`](super::format_number)), with a decimal comma when the log uses one (quoted
/// when the delimiter is also a comma). A number whose cell held a decimal separator keeps one
/// (`1.000` becomes `2.0`, not `2`), so the new file's separator is detected as the old one's.
/// Everything else is passed through byte for byte: BOM, comments, blank lines, the header,
/// line endings, the other columns (including text ones), the spaces and quotes around the
/// replaced numbers, and a dropped incomplete last line.
///
/// # Errors
/// As [`LogRewriter::new`], [`LogRewriter::push`] and [`LogRewriter::finish`].
pub fn rewrite_columns(
    original: &[u8],
    log: &Log,
    replacements: &[(usize, &[f64])],
) -> Result<Vec<u8>> {
    let mut w = LogRewriter::new(log, replacements)?;
    let extra = replacements
        .len()
        .saturating_mul(log.rows)
        .saturating_mul(4);
    let mut out = Vec::with_capacity(original.len().saturating_add(extra));
    w.push(original, &mut out)?;
    w.finish(&mut out)?;
    Ok(out)
}

fn write_header_cell(out: &mut Vec<u8>, name: &str) {
    let needs_quotes = name.contains([',', '"', '\r', '\n'])
        || name.starts_with([' ', '\t', '#'])
        || name.ends_with([' ', '\t']);
    if needs_quotes {
        out.push(b'"');
        out.extend_from_slice(name.replace('"', "\"\"").as_bytes());
        out.push(b'"');
    } else {
        out.extend_from_slice(name.as_bytes());
    }
}

/// A plain CSV: a header row, then one row per sample with the shortest round-trip numbers,
/// `,` between fields and `\n` after each row. Header cells are quoted when they need it.
/// [`read_log`](super::read_log) reads it back exactly (a column named like a time column is
/// taken as time).
///
/// ```
/// use gyrowave::log::write_csv;
/// let csv = write_csv(&["time".into(), "gx".into()], &[&[0.0, 0.01], &[1.5, -2.0]]).unwrap();
/// assert_eq!(csv, b"time,gx\n0,1.5\n0.01,-2\n");
/// ```
///
/// # Errors
/// [`Error::InvalidParameter`] for no column, [`Error::LengthMismatch`] when `header` and
/// `columns` differ in number or the columns in length, [`Error::NonFinite`] for a NaN or
/// infinite value (index = row).
pub fn write_csv(header: &[String], columns: &[&[f64]]) -> Result<Vec<u8>> {
    if columns.is_empty() {
        return Err(Error::InvalidParameter {
            name: "columns",
            reason: "at least one column is needed".to_string(),
        });
    }
    if header.len() != columns.len() {
        return Err(Error::LengthMismatch {
            what: "header names (one per column)".to_string(),
            expected: columns.len(),
            got: header.len(),
        });
    }
    let rows = columns[0].len();
    for (name, c) in header.iter().zip(columns) {
        if c.len() != rows {
            return Err(Error::LengthMismatch {
                what: format!("column '{name}'"),
                expected: rows,
                got: c.len(),
            });
        }
        if let Some((index, &value)) = c.iter().enumerate().find(|(_, x)| !x.is_finite()) {
            return Err(Error::NonFinite { index, value });
        }
    }
    let mut out = Vec::with_capacity(rows.saturating_mul(columns.len()).saturating_mul(22));
    for (k, name) in header.iter().enumerate() {
        if k > 0 {
            out.push(b',');
        }
        write_header_cell(&mut out, name);
    }
    out.push(b'\n');
    for i in 0..rows {
        for (k, c) in columns.iter().enumerate() {
            if k > 0 {
                out.push(b',');
            }
            write_number(&mut out, c[i], false);
        }
        out.push(b'\n');
    }
    Ok(out)
}
