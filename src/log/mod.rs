//! Reading and writing gyroscope text logs (CSV, TSV, semicolon or whitespace separated).
//!
//! [`read_log`] (or the incremental [`LogReader`]) turns the bytes of a log into a [`Log`]:
//! the detected [`Dialect`], the column names, and the parsed `f64` values of the time column
//! and of the selected rate columns. [`rewrite_columns`] (or the incremental [`LogRewriter`])
//! writes the same file back with some columns' numbers replaced, everything else byte for
//! byte. [`write_csv`] writes a plain CSV from columns. [`analyse_time`] measures the sampling
//! of a time column.
//!
//! # What is read
//!
//! * **Encoding.** UTF-8 or ASCII, with or without a BOM. A NUL byte or invalid UTF-8 is an
//!   error, "this looks like a binary file, not a text log", reported at once (within the first
//!   chunk) for a binary file.
//! * **Lines.** `\n`, `\r\n` or (when there is no `\n` in the first lines) a lone `\r`; mixed
//!   endings are kept as they are by the rewriter. Lines longer than 4 MiB are an error.
//! * **Comments and blank lines.** A line whose first character other than spaces and tabs is
//!   `#` is a comment. A line of only spaces, tabs and delimiters (`,,,`) is blank. Both are
//!   skipped anywhere in the file. There are **no trailing comments**: a `#` after data is an
//!   ordinary character (text columns may hold `#`); in a rate column it gives a "not a number"
//!   error that names the cell.
//! * **Delimiter** ([`Delimiter`]): given, or detected from the first 64 records (non-blank,
//!   non-comment lines; at most the first 1 MiB). Each candidate splits every sample record;
//!   the candidate whose most common field count (≥ 2) is shared by the largest fraction of the
//!   records wins; ties go to the candidate with more numeric fields, then to tab, semicolon,
//!   comma, whitespace in that order. When no candidate gives 2 fields the file has one column
//!   (delimiter `Comma`). An Excel `sep=;` first line names the delimiter and is skipped like a
//!   comment.
//! * **Fields.** Spaces (and tabs, unless tab is the delimiter) around a field are ignored. CSV
//!   quoting: a field starting with `"` ends at the next lone `"`, `""` is an escaped quote;
//!   quoted fields cannot span lines. Empty trailing fields (a trailing delimiter) are ignored.
//! * **Decimal comma**: given, or detected when the delimiter is not a comma (or numbers are
//!   quoted) and the sample has numbers like `1,5` and none like `1.5`. With a decimal comma a
//!   `.` in a number is an error (so `1.234,5` is never misread). Thousands separators are not
//!   supported.
//! * **Header**: given, or detected: the first record is a header when one of its cells is not
//!   a number while that column holds numbers below it (or, with nothing below, when any cell is
//!   not a number). When the first record is data and the last comment line before it (such as
//!   NumPy's `savetxt` writes, `# time gx gy gz`) splits into as many fields as the data, none of
//!   them numbers, its fields are the names. Empty names become `col<i>`; without a header the
//!   names are `col0`, `col1`, ….
//! * **Numbers**: see [`format_number`] and the rules in [`ReadOptions`]. `nan`, `inf` and
//!   overflowing numbers are rejected with their line and column: the numeric core needs finite
//!   samples, and a NaN in a log is a gap that the user must decide about.
//! * **Time column**: given, or detected by name (the first column whose name passes
//!   [`time_name_scale`] and that is not listed in `columns`), or, in a file without a header,
//!   column 0 when there are other columns and it is strictly increasing over the (≥ 3) data
//!   rows of the sample, with a warning. A name-detected column whose values are not numbers is not used,
//!   with a warning. The unit in the name (`time_ms`, `t [us]`, `millis`) gives
//!   [`Log::time_scale`]; the values are stored as they are in the file.
//! * **Rate columns**: given, or every column other than the time column at least half of
//!   whose non-empty cells in the sample are numbers (so a typo in row 3 of a rate column is an
//!   error at row 3, not a silently dropped column). The other columns (a status text) are
//!   never parsed, with a warning, and the rewriter passes them through.
//! * **Rows.** Every data row must have the header's number of fields (or the first data
//!   row's, without a header); extra empty fields are fine. A selected cell must be a finite
//!   number; an empty one is an error. The one tolerance: a **last line without a line
//!   ending** that is short, or whose last field is empty or a cut-off number (`1.2e`, `-`),
//!   is taken for a log cut off while it was written: it is dropped with a warning, and the
//!   rewriter passes it through unchanged.
//!
//! Errors name the 1-based line and column (field) ([`Error::Parse`]),
//! column 0 for the whole line; the caller adds the file name.

mod dialect;
mod fields;
mod number;
mod reader;
mod sampling;
mod writer;

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

use crate::error::{unknown_name, Error, Result};

pub use dialect::time_name_scale;
pub use number::format_number;
pub use reader::{read_log, LogReader};
pub use sampling::{analyse_time, Sampling, GAP_FACTOR, IRREGULAR_TOLERANCE};
pub use writer::{rewrite_columns, write_csv, LogRewriter};

/// How fields are separated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Delimiter {
    /// `,` (name `"comma"`).
    Comma,
    /// `;` (name `"semicolon"`), usual with a decimal comma.
    Semicolon,
    /// A tab (name `"tab"`): TSV.
    Tab,
    /// Runs of spaces and tabs, leading and trailing ones ignored (name `"whitespace"`).
    Whitespace,
}

impl Delimiter {
    /// Every delimiter, in the order detection prefers them on a tie.
    pub const ALL: [Delimiter; 4] = [
        Delimiter::Tab,
        Delimiter::Semicolon,
        Delimiter::Comma,
        Delimiter::Whitespace,
    ];

    /// The name: `"comma"`, `"semicolon"`, `"tab"` or `"whitespace"`.
    pub fn name(self) -> &'static str {
        match self {
            Delimiter::Comma => "comma",
            Delimiter::Semicolon => "semicolon",
            Delimiter::Tab => "tab",
            Delimiter::Whitespace => "whitespace",
        }
    }

    /// Parses a name (`comma`, `semicolon`, `tab`, `whitespace`, case-insensitive; also the
    /// characters `,` `;`, a tab, `\t`, and `space`).
    ///
    /// # Errors
    /// [`Error::UnknownName`] listing the four names.
    pub fn from_name(name: &str) -> Result<Delimiter> {
        let lower = name.to_ascii_lowercase();
        let key = match lower.trim() {
            "" => lower.as_str(),
            t => t,
        };
        match key {
            "comma" | "," => Ok(Delimiter::Comma),
            "semicolon" | ";" => Ok(Delimiter::Semicolon),
            "tab" | "\t" | "\\t" => Ok(Delimiter::Tab),
            "whitespace" | "space" | " " => Ok(Delimiter::Whitespace),
            _ => Err(unknown_name(
                "delimiter",
                name,
                &["comma", "semicolon", "tab", "whitespace"],
            )),
        }
    }
}

impl fmt::Display for Delimiter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Delimiter {
    type Err = Error;
    fn from_str(s: &str) -> Result<Delimiter> {
        Delimiter::from_name(s)
    }
}

/// A column, by name or by 0-based index.
///
/// `Name(s)` is the column whose header cell is `s` exactly, else the only one equal to `s`
/// ignoring case; if none and `s` is all ASCII digits, it is the 0-based index `s`. So the
/// CLI's `--column NAME|INDEX` is simply `ColumnRef::parse(arg)`: `3` means the column named
/// `3` if the header has one, else index 3. `Index(i)` is always the index. Without a header
/// the names are `col0`, `col1`, …. A name found twice is an error (select it by index).
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ColumnRef {
    /// 0-based index.
    Index(usize),
    /// Header name (or, when no header cell matches and it is all digits, an index).
    Name(String),
}

impl ColumnRef {
    /// From a command-line argument: `Name(arg.trim())`, which resolves as described on the type.
    pub fn parse(arg: &str) -> ColumnRef {
        ColumnRef::Name(arg.trim().to_string())
    }
}

impl From<usize> for ColumnRef {
    fn from(i: usize) -> Self {
        ColumnRef::Index(i)
    }
}

impl From<&str> for ColumnRef {
    fn from(s: &str) -> Self {
        ColumnRef::parse(s)
    }
}

impl From<String> for ColumnRef {
    fn from(s: String) -> Self {
        ColumnRef::parse(&s)
    }
}

impl fmt::Display for ColumnRef {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ColumnRef::Index(i) => write!(f, "{i}"),
            ColumnRef::Name(s) => f.write_str(s),
        }
    }
}

/// How to read a log. `ReadOptions::default()` detects everything.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ReadOptions {
    /// Field separator. Default `None`: detected (see the [module docs](self)).
    pub delimiter: Option<Delimiter>,
    /// Whether the first record is a header. Default `None`: detected. `Some(true)` makes the
    /// first non-comment, non-blank line the header even if it looks numeric; `Some(false)`
    /// reads it as data (names `col0`, `col1`, …).
    pub has_header: Option<bool>,
    /// The time column. Default `None`: detected by name ([`time_name_scale`]), or column 0 of
    /// a headerless file when it is strictly increasing. Its cells must all be numbers.
    pub time_column: Option<ColumnRef>,
    /// No time column at all, not even a detected one (default `false`). Conflicts with
    /// `time_column`.
    pub no_time_column: bool,
    /// The rate columns, in this order. Default empty: every numeric column other than the
    /// time column, in file order. Naming the time column here is an error.
    pub columns: Vec<ColumnRef>,
    /// Whether numbers use a decimal comma (`1,5`). Default `None`: detected. `Some(true)` with
    /// a comma delimiter works only for quoted numbers (`"1,5"`).
    pub decimal_comma: Option<bool>,
}

/// Line ending of a log (the first line's).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LineEnding {
    /// `\n` (also for a one-line file without a line ending).
    Lf,
    /// `\r\n`.
    CrLf,
    /// `\r` alone (classic Mac).
    Cr,
}

/// The dialect a log was read with: detected or given.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Dialect {
    /// Field separator.
    pub delimiter: Delimiter,
    /// The log has a header (a first record, or a comment line; see `header_in_comment`).
    pub has_header: bool,
    /// The header is a `#` comment line (NumPy `savetxt` style).
    pub header_in_comment: bool,
    /// 1-based line of the header, if any.
    pub header_line: Option<usize>,
    /// Numbers use a decimal comma.
    pub decimal_comma: bool,
    /// The first line's ending.
    pub line_ending: LineEnding,
    /// The file starts with a UTF-8 byte order mark.
    pub bom: bool,
    /// Fields per row (the header's, or the first data row's), trailing empty fields not
    /// counted.
    pub fields: usize,
}

/// A parsed log.
///
/// Layout: `time` holds the time column's values (as written in the file, in units of
/// `time_scale` seconds), `rates[k]` the values of column `rate_columns[k]`; all have `rows`
/// values, row `i` being the `i`-th data row of the file.
#[derive(Debug, Clone, PartialEq)]
pub struct Log {
    /// How the file was read.
    pub dialect: Dialect,
    /// Column names: the header's (`col<i>` for empty cells), or `col0`, `col1`, … without one.
    /// One per field.
    pub header: Vec<String>,
    /// Index of the time column, if any.
    pub time_column: Option<usize>,
    /// Seconds per unit of the time column, from its name (`time_ms` → 0.001); 1 otherwise.
    pub time_scale: f64,
    /// The time column's values, if there is a time column.
    pub time: Option<Vec<f64>>,
    /// Indices (into `header`) of the rate columns, in the order asked for.
    pub rate_columns: Vec<usize>,
    /// The rate columns' values, `rates[k]` for `rate_columns[k]`.
    pub rates: Vec<Vec<f64>>,
    /// 1-based line of the first data row.
    pub data_start_line: usize,
    /// Number of data rows.
    pub rows: usize,
    /// Things the user should know (columns not read, a dropped incomplete last line, a
    /// guessed time column), one sentence each.
    pub warnings: Vec<String>,
}

impl Log {
    /// The values of column `index` (into `header`) if it was read (time or rate column).
    pub fn column(&self, index: usize) -> Option<&[f64]> {
        if self.time_column == Some(index) {
            return self.time.as_deref();
        }
        let k = self.rate_columns.iter().position(|&c| c == index)?;
        Some(&self.rates[k])
    }

    /// The values of the rate column named `name` (exact header name), if it was read.
    pub fn rate(&self, name: &str) -> Option<&[f64]> {
        let k = self
            .rate_columns
            .iter()
            .position(|&c| self.header[c] == name)?;
        Some(&self.rates[k])
    }

    /// Options that read a file of this layout the way this log was read, with nothing left
    /// to detection except a header in a comment line: its delimiter, decimal separator,
    /// header, time column and rate columns (by index). Re-reading a rewritten file
    /// ([`rewrite_columns`]) with them gives the new values whatever
    /// the new numbers' text would make the detection decide.
    pub fn pinned_options(&self) -> ReadOptions {
        ReadOptions {
            delimiter: Some(self.dialect.delimiter),
            has_header: (!self.dialect.header_in_comment).then_some(self.dialect.has_header),
            time_column: self.time_column.map(ColumnRef::Index),
            no_time_column: self.time_column.is_none(),
            columns: self
                .rate_columns
                .iter()
                .copied()
                .map(ColumnRef::Index)
                .collect(),
            decimal_comma: Some(self.dialect.decimal_comma),
        }
    }

    /// Sampling of the time column in seconds (values × `time_scale`), `None` without one.
    ///
    /// # Errors
    /// As [`analyse_time`].
    pub fn sampling(&self) -> Result<Option<Sampling>> {
        match &self.time {
            None => Ok(None),
            Some(t) if self.time_scale == 1.0 => analyse_time(t).map(Some),
            Some(t) => {
                let s: Vec<f64> = t.iter().map(|v| v * self.time_scale).collect();
                analyse_time(&s).map(Some)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn delimiter_names() {
        for d in Delimiter::ALL {
            assert_eq!(Delimiter::from_name(d.name()).unwrap(), d);
            assert_eq!(d.to_string().parse::<Delimiter>().unwrap(), d);
        }
        assert_eq!(Delimiter::from_name(";").unwrap(), Delimiter::Semicolon);
        assert_eq!(Delimiter::from_name("\t").unwrap(), Delimiter::Tab);
        assert_eq!(Delimiter::from_name(" ").unwrap(), Delimiter::Whitespace);
        assert_eq!(Delimiter::from_name("TAB").unwrap(), Delimiter::Tab);
        let e = Delimiter::from_name("pipe").unwrap_err();
        assert_eq!(
            e.to_string(),
            "unknown delimiter 'pipe'; valid names are: comma, semicolon, tab, whitespace"
        );
        assert!(Delimiter::from_name("").is_err());
    }

    #[test]
    fn options_from_json() {
        let o: ReadOptions =
            serde_json::from_str(r#"{"delimiter":"semicolon","columns":["gx",2]}"#).unwrap();
        assert_eq!(o.delimiter, Some(Delimiter::Semicolon));
        assert_eq!(
            o.columns,
            vec![ColumnRef::Name("gx".into()), ColumnRef::Index(2)]
        );
        assert_eq!(o.time_column, None);
    }
}
