//! Lines and fields: the one splitter that the sniffer, the reader and the rewriter share, so
//! that they always agree on what a line, a comment, a record and a field are.
//!
//! * A line ends at `\n` (a `\r` before it belongs to the line ending) or, in a file with
//!   classic Mac line endings (no `\n` at all), at `\r`.
//! * A line whose first character other than space or tab is `#` is a comment. A line that
//!   has only spaces, tabs and the delimiter (spreadsheets write `,,,` for an empty row) is
//!   blank. Comments and blank lines are skipped wherever they are.
//! * Fields are split at the delimiter (or at runs of spaces and tabs for `Whitespace`). Spaces
//!   (and tabs, unless tab is the delimiter) around a field are not part of it. A field that
//!   starts with `"` is quoted: it ends at the next lone `"`, `""` inside stands for one `"`,
//!   and only spaces may follow before the delimiter; spaces just inside the quotes are
//!   ignored too. Quoted fields cannot span lines. A `"`
//!   inside an unquoted field is an ordinary character.

use super::Delimiter;
use crate::error::{Error, Result};

/// The UTF-8 byte order mark.
pub(crate) const BOM: &[u8] = b"\xEF\xBB\xBF";

/// Longest line accepted (bytes, without its ending).
pub(crate) const MAX_LINE: usize = 4 << 20;

/// How lines end: `\n` (with an optional `\r` before it) or a lone `\r`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LineMode {
    /// Lines end at `\n`; `\r\n` is also recognised.
    Lf,
    /// Lines end at `\r` (classic Mac).
    Cr,
}

/// Splits a stream of chunks into lines, whatever the chunk boundaries. Only the unfinished
/// last line is held.
#[derive(Debug)]
pub(crate) struct LineSplitter {
    mode: LineMode,
    carry: Vec<u8>,
    line_no: usize,
}

impl LineSplitter {
    pub(crate) fn new(mode: LineMode) -> Self {
        LineSplitter {
            mode,
            carry: Vec::new(),
            line_no: 0,
        }
    }

    fn too_long(line: usize) -> Error {
        Error::Parse {
            line,
            column: 0,
            message: format!(
                "the line is longer than {} MiB: this does not look like a line-based text log",
                MAX_LINE >> 20
            ),
        }
    }

    #[inline]
    fn emit<F>(mode: LineMode, line_no: usize, full: &[u8], f: &mut F) -> Result<()>
    where
        F: FnMut(usize, &[u8], &[u8]) -> Result<()>,
    {
        // `full` ends with its terminator.
        let cut = match mode {
            LineMode::Lf if full.len() >= 2 && full[full.len() - 2] == b'\r' => 2,
            _ => 1,
        };
        let (content, term) = full.split_at(full.len() - cut);
        if content.len() > MAX_LINE {
            return Err(Self::too_long(line_no));
        }
        f(line_no, content, term)
    }

    /// Feeds a chunk; `f(line_number, content, terminator)` is called for every completed line
    /// (1-based numbers; content without its terminator).
    pub(crate) fn push<F>(&mut self, chunk: &[u8], mut f: F) -> Result<()>
    where
        F: FnMut(usize, &[u8], &[u8]) -> Result<()>,
    {
        let term = match self.mode {
            LineMode::Lf => b'\n',
            LineMode::Cr => b'\r',
        };
        let mut rest = chunk;
        if !self.carry.is_empty() {
            match memchr(term, rest) {
                None => {
                    self.carry.extend_from_slice(rest);
                    if self.carry.len() > MAX_LINE + 2 {
                        return Err(Self::too_long(self.line_no + 1));
                    }
                    return Ok(());
                }
                Some(i) => {
                    self.carry.extend_from_slice(&rest[..=i]);
                    rest = &rest[i + 1..];
                    self.line_no += 1;
                    let carry = std::mem::take(&mut self.carry);
                    let r = Self::emit(self.mode, self.line_no, &carry, &mut f);
                    self.carry = carry;
                    self.carry.clear();
                    r?;
                }
            }
        }
        while let Some(i) = memchr(term, rest) {
            self.line_no += 1;
            Self::emit(self.mode, self.line_no, &rest[..=i], &mut f)?;
            rest = &rest[i + 1..];
        }
        self.carry.extend_from_slice(rest);
        if self.carry.len() > MAX_LINE + 2 {
            return Err(Self::too_long(self.line_no + 1));
        }
        Ok(())
    }

    /// Ends the stream: an unterminated last line is passed with an empty terminator (or `\r`
    /// when a CRLF file was cut between `\r` and `\n`).
    pub(crate) fn finish<F>(&mut self, mut f: F) -> Result<()>
    where
        F: FnMut(usize, &[u8], &[u8]) -> Result<()>,
    {
        if self.carry.is_empty() {
            return Ok(());
        }
        self.line_no += 1;
        let carry = std::mem::take(&mut self.carry);
        let cut = usize::from(self.mode == LineMode::Lf && carry.last() == Some(&b'\r'));
        let (content, term) = carry.split_at(carry.len() - cut);
        if content.len() > MAX_LINE {
            return Err(Self::too_long(self.line_no));
        }
        f(self.line_no, content, term)
    }

    /// Lines completed so far.
    pub(crate) fn lines(&self) -> usize {
        self.line_no
    }
}

const LO: u64 = 0x0101_0101_0101_0101;
const HI: u64 = 0x8080_8080_8080_8080;

/// The bytes of `c` (8 of them) as one little-endian word.
#[inline]
fn word(c: &[u8]) -> u64 {
    let mut b = [0u8; 8];
    b.copy_from_slice(c);
    u64::from_le_bytes(b)
}

/// Position of the first `needle` in `hay`, eight bytes at a time (wasm has no SIMD by
/// default, but it has 64-bit words): a word holds `needle` when `w ^ needle×8` has a zero
/// byte, and the lowest bit of `(x − LO) & !x & HI` marks the first one exactly.
#[inline]
pub(crate) fn memchr(needle: u8, hay: &[u8]) -> Option<usize> {
    let pat = LO.wrapping_mul(u64::from(needle));
    let mut chunks = hay.chunks_exact(8);
    let mut i = 0;
    for c in &mut chunks {
        let x = word(c) ^ pat;
        let z = x.wrapping_sub(LO) & !x & HI;
        if z != 0 {
            return Some(i + (z.trailing_zeros() / 8) as usize);
        }
        i += 8;
    }
    chunks
        .remainder()
        .iter()
        .position(|&b| b == needle)
        .map(|k| i + k)
}

/// Whether `bytes` are all ASCII without NUL, so that every line in them passes
/// [`check_text`] (a chunk that is not gets its lines checked one by one, for the error).
#[inline]
pub(crate) fn is_clean_ascii(bytes: &[u8]) -> bool {
    let mut chunks = bytes.chunks_exact(8);
    let mut acc = 0u64;
    for c in &mut chunks {
        let x = word(c);
        // A byte ≥ 0x80 sets its high bit in x; a zero byte sets it in (x − LO) & !x.
        acc |= x | (x.wrapping_sub(LO) & !x);
    }
    acc & HI == 0 && chunks.remainder().iter().all(|&b| b != 0 && b < 0x80)
}

/// Strips a UTF-8 BOM from line 1: returns (bom, rest).
#[inline]
pub(crate) fn split_bom(line_no: usize, content: &[u8]) -> (&[u8], &[u8]) {
    if line_no == 1 && content.starts_with(BOM) {
        content.split_at(BOM.len())
    } else {
        (&[], content)
    }
}

/// The error for a NUL byte or invalid UTF-8 on line `line`.
pub(crate) fn binary_error(line: usize, what: &str) -> Error {
    Error::Parse {
        line,
        column: 0,
        message: format!("this looks like a binary file, not a text log ({what})"),
    }
}

/// Checks that a line is text (no NUL byte, valid UTF-8) and returns it as such.
#[inline]
pub(crate) fn check_text(line_no: usize, content: &[u8]) -> Result<&str> {
    // One vectorisable pass for NUL; UTF-8 validation has an ASCII fast path.
    let nul = content.iter().fold(0u8, |acc, &b| acc | u8::from(b == 0));
    if nul != 0 {
        return Err(binary_error(line_no, "it contains NUL bytes"));
    }
    std::str::from_utf8(content).map_err(|_| {
        binary_error(
            line_no,
            "it is not valid UTF-8; a text log must be UTF-8 or ASCII",
        )
    })
}

/// What a line is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LineKind {
    /// Nothing but spaces, tabs and delimiters.
    Blank,
    /// First non-blank character `#`.
    Comment,
    /// A header or data row.
    Record,
}

#[inline]
fn is_space(b: u8) -> bool {
    b == b' ' || b == b'\t'
}

/// Classifies a line (BOM and terminator removed). `delims` are the bytes that, with spaces and
/// tabs, make a line blank.
#[inline]
pub(crate) fn line_kind(content: &[u8], delims: &[u8]) -> LineKind {
    match content.iter().position(|&b| !is_space(b)) {
        None => LineKind::Blank,
        Some(i) => match content[i] {
            b'#' => LineKind::Comment,
            b if delims.contains(&b) => {
                if content[i..]
                    .iter()
                    .all(|&c| is_space(c) || delims.contains(&c))
                {
                    LineKind::Blank
                } else {
                    LineKind::Record
                }
            }
            _ => LineKind::Record,
        },
    }
}

/// The delimiter named by an Excel `sep=;` directive (`sep=,`, `sep=;`, `sep=<tab>`, `sep= `).
pub(crate) fn sep_directive(content: &[u8]) -> Option<Delimiter> {
    match content.strip_prefix(b"sep=")? {
        b"," => Some(Delimiter::Comma),
        b";" => Some(Delimiter::Semicolon),
        b"\t" => Some(Delimiter::Tab),
        b" " => Some(Delimiter::Whitespace),
        _ => None,
    }
}

/// [`line_kind`] for line `no`: an Excel `sep=` directive on line 1 counts as a comment.
#[inline]
pub(crate) fn line_kind_at(no: usize, content: &[u8], delims: &[u8]) -> LineKind {
    if no == 1 && sep_directive(content).is_some() {
        LineKind::Comment
    } else {
        line_kind(content, delims)
    }
}

/// The bytes that make a line blank (with spaces and tabs) for a delimiter.
pub(crate) fn blank_delims(delimiter: Delimiter) -> &'static [u8] {
    match delimiter {
        Delimiter::Comma => b",",
        Delimiter::Semicolon => b";",
        Delimiter::Tab | Delimiter::Whitespace => b"",
    }
}

/// One field: the byte range of its text (inside the quotes, without surrounding spaces).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Span {
    pub start: usize,
    pub end: usize,
    /// The field was quoted.
    pub quoted: bool,
    /// The quoted text holds `""` escapes.
    pub escaped: bool,
}

impl Span {
    #[inline]
    pub(crate) fn is_empty(&self) -> bool {
        self.start == self.end
    }
}

/// Why a line could not be split.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SplitError {
    /// A quoted field has no closing quote on its line.
    UnterminatedQuote,
    /// Something other than spaces follows a closing quote.
    TextAfterQuote,
}

impl SplitError {
    pub(crate) fn message(self) -> &'static str {
        match self {
            SplitError::UnterminatedQuote => {
                "unterminated quoted field (a quoted field must end on its own line)"
            }
            SplitError::TextAfterQuote => {
                "unexpected text after the closing quote of a quoted field"
            }
        }
    }
}

/// Iterator over the fields of a line.
#[derive(Debug, Clone)]
pub(crate) struct Fields<'a> {
    line: &'a [u8],
    pos: usize,
    /// The delimiter byte; 0 for runs of whitespace.
    delim: u8,
    done: bool,
}

impl<'a> Fields<'a> {
    #[inline]
    pub(crate) fn new(line: &'a [u8], delimiter: Delimiter) -> Self {
        let delim = match delimiter {
            Delimiter::Comma => b',',
            Delimiter::Semicolon => b';',
            Delimiter::Tab => b'\t',
            Delimiter::Whitespace => 0,
        };
        Fields {
            line,
            pos: 0,
            delim,
            done: false,
        }
    }

    /// Whether the last field has been returned (nothing follows the last one yielded).
    #[inline]
    pub(crate) fn is_done(&self) -> bool {
        self.done
    }

    #[inline]
    fn is_pad(&self, b: u8) -> bool {
        b == b' ' || (b == b'\t' && self.delim != b'\t')
    }

    /// Parses a quoted field whose opening quote is at `open`; returns the span and the
    /// position just after the closing quote.
    #[inline]
    fn quoted(&mut self, open: usize) -> std::result::Result<(Span, usize), SplitError> {
        let b = self.line;
        let start = open + 1;
        let mut j = start;
        let mut escaped = false;
        loop {
            match memchr(b'"', &b[j..]) {
                None => {
                    self.done = true;
                    return Err(SplitError::UnterminatedQuote);
                }
                Some(k) => {
                    let q = j + k;
                    if q + 1 < b.len() && b[q + 1] == b'"' {
                        escaped = true;
                        j = q + 2;
                    } else {
                        // Spaces just inside the quotes are not part of the text either.
                        let (mut s, mut e) = (start, q);
                        while s < e && is_space(b[s]) {
                            s += 1;
                        }
                        while e > s && is_space(b[e - 1]) {
                            e -= 1;
                        }
                        return Ok((
                            Span {
                                start: s,
                                end: e,
                                quoted: true,
                                escaped,
                            },
                            q + 1,
                        ));
                    }
                }
            }
        }
    }
}

impl Iterator for Fields<'_> {
    type Item = std::result::Result<Span, SplitError>;

    #[inline]
    fn next(&mut self) -> Option<Self::Item> {
        if self.done {
            return None;
        }
        let b = self.line;
        let n = b.len();
        let mut i = self.pos;
        if self.delim == 0 {
            while i < n && is_space(b[i]) {
                i += 1;
            }
            if i == n {
                self.done = true;
                return None;
            }
            if b[i] == b'"' {
                let (span, after) = match self.quoted(i) {
                    Ok(x) => x,
                    Err(e) => return Some(Err(e)),
                };
                if after < n && !is_space(b[after]) {
                    self.done = true;
                    return Some(Err(SplitError::TextAfterQuote));
                }
                self.pos = after;
                if !b[after..].iter().any(|&c| !is_space(c)) {
                    self.done = true;
                }
                return Some(Ok(span));
            }
            let end = b[i..]
                .iter()
                .position(|&c| is_space(c))
                .map_or(n, |k| i + k);
            self.pos = end;
            if !b[end..].iter().any(|&c| !is_space(c)) {
                self.done = true;
            }
            return Some(Ok(Span {
                start: i,
                end,
                quoted: false,
                escaped: false,
            }));
        }
        while i < n && self.is_pad(b[i]) {
            i += 1;
        }
        if i < n && b[i] == b'"' {
            let (span, mut k) = match self.quoted(i) {
                Ok(x) => x,
                Err(e) => return Some(Err(e)),
            };
            while k < n && self.is_pad(b[k]) {
                k += 1;
            }
            if k == n {
                self.done = true;
            } else if b[k] == self.delim {
                self.pos = k + 1;
            } else {
                self.done = true;
                return Some(Err(SplitError::TextAfterQuote));
            }
            return Some(Ok(span));
        }
        let end = match memchr(self.delim, &b[i..]) {
            Some(k) => {
                self.pos = i + k + 1;
                i + k
            }
            None => {
                self.done = true;
                n
            }
        };
        let mut e = end;
        while e > i && self.is_pad(b[e - 1]) {
            e -= 1;
        }
        Some(Ok(Span {
            start: i,
            end: e,
            quoted: false,
            escaped: false,
        }))
    }
}

/// The text of a field, with `""` unescaped.
pub(crate) fn field_text(line: &[u8], span: Span) -> String {
    let raw = String::from_utf8_lossy(&line[span.start..span.end]);
    if span.escaped {
        raw.replace("\"\"", "\"")
    } else {
        raw.into_owned()
    }
}

/// Splits a line into field texts, dropping trailing empty fields. On a split error, returns
/// the 0-based field index and the error.
pub(crate) fn split_texts(
    line: &[u8],
    delimiter: Delimiter,
) -> std::result::Result<Vec<String>, (usize, SplitError)> {
    let mut out = Vec::new();
    for (i, f) in Fields::new(line, delimiter).enumerate() {
        match f {
            Ok(span) => out.push(field_text(line, span)),
            Err(e) => return Err((i, e)),
        }
    }
    while out.len() > 1 && out.last().is_some_and(|s| s.is_empty()) {
        out.pop();
    }
    Ok(out)
}

/// Number of fields of a line, trailing empty fields not counted; `None` on a split error.
pub(crate) fn count_fields(line: &[u8], delimiter: Delimiter) -> Option<usize> {
    let mut count = 0;
    let mut nonempty = 0;
    for f in Fields::new(line, delimiter) {
        let span = f.ok()?;
        count += 1;
        if !span.is_empty() {
            nonempty = count;
        }
    }
    Some(nonempty.max(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn split(line: &str, d: Delimiter) -> Vec<String> {
        split_texts(line.as_bytes(), d).unwrap()
    }

    #[test]
    fn splits_delimited() {
        assert_eq!(split("1,2,3", Delimiter::Comma), ["1", "2", "3"]);
        assert_eq!(split(" 1 , 2 ,3 ", Delimiter::Comma), ["1", "2", "3"]);
        assert_eq!(split("1,,3", Delimiter::Comma), ["1", "", "3"]);
        assert_eq!(split("1,2,", Delimiter::Comma), ["1", "2"]);
        assert_eq!(split("a\t b \tc", Delimiter::Tab), ["a", "b", "c"]);
        assert_eq!(split("1,5;2,25", Delimiter::Semicolon), ["1,5", "2,25"]);
        assert_eq!(
            split(r#""a,b", "say ""hi""" ,c"#, Delimiter::Comma),
            ["a,b", r#"say "hi""#, "c"]
        );
        assert_eq!(split(r#"5",6"#, Delimiter::Comma), [r#"5""#, "6"]);
        assert_eq!(split(r#"" 1.5 ",x"#, Delimiter::Comma), ["1.5", "x"]);
    }

    #[test]
    fn splits_whitespace() {
        assert_eq!(
            split("  1   2\t3  ", Delimiter::Whitespace),
            ["1", "2", "3"]
        );
        assert_eq!(
            split(r#"1 "a b" 3"#, Delimiter::Whitespace),
            ["1", "a b", "3"]
        );
        assert_eq!(count_fields(b"   ", Delimiter::Whitespace), Some(1));
    }

    #[test]
    fn split_errors() {
        assert_eq!(
            split_texts(br#"1,"ab"#, Delimiter::Comma),
            Err((1, SplitError::UnterminatedQuote))
        );
        assert_eq!(
            split_texts(br#"1,"ab"x,3"#, Delimiter::Comma),
            Err((1, SplitError::TextAfterQuote))
        );
        assert_eq!(
            split_texts(br#""ab"x 3"#, Delimiter::Whitespace),
            Err((0, SplitError::TextAfterQuote))
        );
    }

    #[test]
    fn classifies_lines() {
        assert_eq!(line_kind(b"", b","), LineKind::Blank);
        assert_eq!(line_kind(b" \t", b","), LineKind::Blank);
        assert_eq!(line_kind(b",, ,", b","), LineKind::Blank);
        assert_eq!(line_kind(b",,1", b","), LineKind::Record);
        assert_eq!(line_kind(b"  # x", b","), LineKind::Comment);
        assert_eq!(line_kind(b"1 # x", b","), LineKind::Record);
    }

    fn lines(mode: LineMode, chunks: &[&[u8]]) -> Vec<(usize, Vec<u8>, Vec<u8>)> {
        let mut s = LineSplitter::new(mode);
        let mut out = Vec::new();
        for c in chunks {
            s.push(c, |n, l, t| {
                out.push((n, l.to_vec(), t.to_vec()));
                Ok(())
            })
            .unwrap();
        }
        s.finish(|n, l, t| {
            out.push((n, l.to_vec(), t.to_vec()));
            Ok(())
        })
        .unwrap();
        out
    }

    #[test]
    fn splits_lines_across_chunks() {
        let whole = lines(LineMode::Lf, &[b"a\r\nb\nc"]);
        assert_eq!(
            whole,
            vec![
                (1, b"a".to_vec(), b"\r\n".to_vec()),
                (2, b"b".to_vec(), b"\n".to_vec()),
                (3, b"c".to_vec(), b"".to_vec())
            ]
        );
        assert_eq!(lines(LineMode::Lf, &[b"a\r", b"\nb", b"\nc"]), whole);
        assert_eq!(
            lines(LineMode::Lf, &[b"a\r"]),
            vec![(1, b"a".to_vec(), b"\r".to_vec())]
        );
        assert_eq!(
            lines(LineMode::Cr, &[b"a\rb", b"\r"]),
            vec![
                (1, b"a".to_vec(), b"\r".to_vec()),
                (2, b"b".to_vec(), b"\r".to_vec())
            ]
        );
    }

    #[test]
    fn word_at_a_time_search_equals_the_bytewise_one() {
        let mut x = 0x9e37_79b9_7f4a_7c15u64;
        for len in 0..80 {
            for _ in 0..40 {
                let hay: Vec<u8> = (0..len)
                    .map(|_| {
                        x ^= x << 13;
                        x ^= x >> 7;
                        x ^= x << 17;
                        [b'0', b',', b'\n', 0, 0x80, 0xff, b'1', b'\r'][(x % 8) as usize]
                    })
                    .collect();
                for needle in [b',', b'\n', 0, 0x80, 0xff, b'x'] {
                    assert_eq!(
                        memchr(needle, &hay),
                        hay.iter().position(|&b| b == needle),
                        "{hay:?} {needle}"
                    );
                }
                assert_eq!(
                    is_clean_ascii(&hay),
                    hay.iter().all(|&b| b != 0 && b < 0x80),
                    "{hay:?}"
                );
            }
        }
    }

    #[test]
    fn checks_text() {
        assert!(check_text(1, "é,1".as_bytes()).is_ok());
        assert_eq!(
            check_text(3, b"a\0b"),
            Err(binary_error(3, "it contains NUL bytes"))
        );
        assert!(check_text(1, b"\xff\xfe").is_err());
    }
}
