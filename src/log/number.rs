//! Number text: parsing a cell (with or without a decimal comma) and writing the shortest text
//! that reads back as the same `f64`.
//!
//! Parsing is Rust's own `str::parse::<f64>` (an Eisel–Lemire fast path with a correct
//! fallback, so every decimal is rounded correctly); it accepts an optional sign, digits with an
//! optional `.` and an optional exponent (`1`, `-1.5`, `.5`, `1.`, `+2e-3`, `1E5`). Anything
//! else (`0x10`, `1_000`, `1,5` without a decimal comma, `12 abc`) is not a number. `nan`,
//! `inf`, `infinity` and values that overflow f64 (`1e400`) are rejected as not finite.
//!
//! In front of it sits [`fast_decimal`], Clinger's exact fast path for the cells a log is
//! made of (`12345.67`, `-0.012345`, `1.5e-3`): at most 19 digits whose value w < 2^53 and a
//! decimal exponent |e| ≤ 22, so that w and 10^|e| are exact f64s and one IEEE multiplication
//! or division, rounded once, gives the correctly rounded result, the same bits as
//! `str::parse`. The 17-digit texts of shortest round-trip writers (this one's too) have
//! 2^53 < w < 10^19: for those with a negative exponent, [`exact_quotient`] rounds w / 10^k
//! exactly with integer arithmetic and leaves only ties and edge cases to `str::parse`. Every
//! other text goes to `str::parse`, which therefore also decides what is and is not a number.
//!
//! Writing prints the shortest digits that round-trip (Ryū, the `ryu` crate), as plain
//! decimals when 1e-5 ≤ |x| < 1e16 (the text of Rust's `{}`), and in exponent form outside
//! that range (the text of `{:e}`: `1.5e-7`, `1e300`) so that tiny and huge values stay short.
//! The one difference from the standard library: where the exact value lies halfway between
//! two shortest texts (an exact value of 18 significant digits, so one with few fractional
//! bits: the smallest among the tests' 560 000 values is 9.5e11), Ryū takes the even last
//! digit and `{}` the upper one; both are as short and read back as the value.

/// Why a cell is not a usable number.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum NumError {
    /// The cell is empty.
    Empty,
    /// Not a number at all.
    NotNumber,
    /// `nan` or `inf`.
    NonFinite,
    /// Overflows f64.
    OutOfRange,
    /// A `.` in a file that uses the decimal comma.
    DotWithDecimalComma,
    /// A `,` in a file that does not use the decimal comma.
    CommaWithoutDecimalComma,
}

impl NumError {
    /// The message for a cell with text `text` (already trimmed).
    pub(crate) fn message(self, text: &str) -> String {
        let shown = shorten(text);
        match self {
            NumError::Empty => "empty cell: a number is needed".to_string(),
            NumError::NotNumber => format!("'{shown}' is not a number"),
            NumError::NonFinite => format!("'{shown}' is not a finite number"),
            NumError::OutOfRange => format!("'{shown}' is out of the range of a 64-bit float"),
            NumError::DotWithDecimalComma => {
                format!("'{shown}' is not a number: this log uses a decimal comma")
            }
            NumError::CommaWithoutDecimalComma => {
                format!("'{shown}' is not a number (a decimal comma? set decimal_comma to read it)")
            }
        }
    }
}

/// A cell's text for an error message, cut to 40 characters.
pub(crate) fn shorten(text: &str) -> String {
    if text.chars().count() > 40 {
        let cut: String = text.chars().take(37).collect();
        format!("{cut}...")
    } else {
        text.to_string()
    }
}

/// 10^0 .. 10^22, every one exact in f64.
const POW10: [f64; 23] = [
    1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16,
    1e17, 1e18, 1e19, 1e20, 1e21, 1e22,
];

/// Clinger's fast path on a whole cell: `[+-]? digits [sep digits] ([eE] [+-]? digits)?`
/// with at least one mantissa digit, at most 19 mantissa digits of value w ≤ 2^53 and a
/// decimal exponent in [−22, 22], read exactly (one rounding, so the result is
/// `str::parse`'s, bit for bit). `None` for any other text (including valid numbers outside
/// the fast path): the caller then asks `str::parse`. `sep` is the decimal separator byte
/// (`.`, or `,` for a decimal comma).
#[inline]
pub(crate) fn fast_decimal(s: &[u8], sep: u8) -> Option<f64> {
    match scan_decimal(s, 0, sep) {
        Some((v, end)) if end == s.len() => Some(v),
        _ => None,
    }
}

/// [`fast_decimal`] on the longest prefix of `s[at..]` that the fast path's grammar takes:
/// `Some((value, end))` with `end` the index just after it, so a row reader can check what
/// follows (a delimiter, padding, the end of the line) without scanning the cell twice.
/// `None` when no prefix is a fast-path number, or when the text goes on in a way that
/// the fast path does not decide (more mantissa digits than it takes, an `e` not followed by
/// 1 to 4 exponent digits): `str::parse` must then see the whole cell.
#[inline]
pub(crate) fn scan_decimal(s: &[u8], at: usize, sep: u8) -> Option<(f64, usize)> {
    let n = s.len();
    let mut i = at;
    let neg = sign(s, &mut i);
    let mut w: u64 = 0;
    let mut digits = mantissa_digits(s, &mut i, &mut w);
    // The zeros in front of the first nonzero digit (of `0.000123`) hold no value: they count
    // in the exponent but not against the 19 digits.
    let mut lead = if w == 0 { digits } else { 0 };
    let mut frac = 0usize;
    if i < n && s[i] == sep {
        i += 1;
        let start = i;
        if w == 0 {
            while i < n && s[i] == b'0' {
                i += 1;
            }
            lead += i - start;
        }
        mantissa_digits(s, &mut i, &mut w);
        frac = i - start;
        digits += frac;
    }
    // Up to 19 digits fit in u64 (< 10^19 < 2^64): no wrap-around happened then.
    if digits == 0 || digits - lead > 19 {
        return None;
    }
    let mut e = -(frac as i64);
    if i < n && (s[i] == b'e' || s[i] == b'E') {
        i += 1;
        let eneg = sign(s, &mut i);
        let estart = i;
        let mut x: i64 = 0;
        while i < n && s[i].is_ascii_digit() {
            if i - estart == 4 {
                return None; // a long exponent (leading zeros, or out of range): str::parse
            }
            x = x * 10 + i64::from(s[i] - b'0');
            i += 1;
        }
        if i == estart {
            return None; // `1e`, `1e+`: not a number, str::parse says so
        }
        e += if eneg { -x } else { x };
    }
    let v = if w > (1u64 << 53) {
        // More digits than an f64 holds (a shortest round-trip text has up to 17).
        if !(-22..0).contains(&e) {
            return None;
        }
        exact_quotient(w, (-e) as usize)?
    } else if e >= 0 {
        *POW10.get(e as usize)? * w as f64
    } else {
        w as f64 / *POW10.get((-e) as usize)?
    };
    Some((if neg { -v } else { v }, i))
}

/// 5^0 .. 5^22, every one a u64.
const POW5: [u64; 23] = {
    let mut t = [1u64; 23];
    let mut k = 1;
    while k < 23 {
        t[k] = t[k - 1] * 5;
        k += 1;
    }
    t
};

/// w / 10^k rounded to the nearest f64 (as `str::parse` rounds it), for 2^53 < w < 10^19 and
/// 1 ≤ k ≤ 22; `None` where this does not decide, and `str::parse` then does: a decimal
/// exactly halfway between two f64s, a result below about 1e-6 or of 2^(53 − k) or more, one
/// at the bottom of its binade (where the spacing below halves).
///
/// The candidate r = fl(fl(w) / 10^k) has a relative error below 2^−52, so with r = m / 2^s
/// (m the 53-bit significand) |m − (w / 10^k)·2^s| ≤ 2. m is the nearest iff
/// (2m − 1)·10^k < w·2^(s+1) < (2m + 1)·10^k, that is iff |d| < 5^k with
/// d = w·2^(s+1−k) − 2m·5^k. Since |d| ≤ 4·5^k < 2^54, d is exact in i64 when computed
/// modulo 2^64 (wrapping), though its terms reach 2^128; m moves by one (d by 2·5^k) at most
/// twice until it holds.
fn exact_quotient(w: u64, k: usize) -> Option<f64> {
    let r = w as f64 / POW10[k];
    let bits = r.to_bits();
    let biased = (bits >> 52) & 0x7ff;
    // r = m · 2^(biased − 1075), so s = 1075 − biased.
    let shift = 1076 - biased as i64 - k as i64;
    if !(0..=64).contains(&shift) {
        return None;
    }
    const HIDDEN: u64 = 1 << 52;
    let mut m = (bits & (HIDDEN - 1)) | HIDDEN;
    // w·2^shift modulo 2^64 (the bits shifted out are multiples of 2^64).
    let x = if shift == 64 { 0 } else { w << shift };
    let p = POW5[k] as i64;
    let mut d = x.wrapping_sub((2 * m).wrapping_mul(p as u64)) as i64;
    for _ in 0..3 {
        if d > -p && d < p {
            return (m != HIDDEN).then(|| f64::from_bits((biased << 52) | (m - HIDDEN)));
        }
        if d == p || d == -p {
            return None;
        }
        if d < 0 {
            m -= 1;
            d += 2 * p;
        } else {
            m += 1;
            d -= 2 * p;
        }
        if !(HIDDEN..2 * HIDDEN).contains(&m) {
            return None;
        }
    }
    None
}

/// An optional `-` or `+` at `s[*i]`, stepped over: whether it was `-`.
#[inline(always)]
fn sign(s: &[u8], i: &mut usize) -> bool {
    match s.get(*i) {
        Some(b'-') => {
            *i += 1;
            true
        }
        Some(b'+') => {
            *i += 1;
            false
        }
        _ => false,
    }
}

/// The decimal digits from `s[*i]` on, stepped over and appended to `w` (wrapping: the caller
/// rejects more than 19 digits); how many there were.
#[inline(always)]
fn mantissa_digits(s: &[u8], i: &mut usize, w: &mut u64) -> usize {
    let start = *i;
    while *i < s.len() {
        let d = s[*i].wrapping_sub(b'0');
        if d > 9 {
            break;
        }
        *w = w.wrapping_mul(10).wrapping_add(u64::from(d));
        *i += 1;
    }
    *i - start
}

#[inline]
fn parse_plain(text: &str) -> Option<f64> {
    text.parse::<f64>().ok()
}

#[inline]
fn parse_bytes(text: &[u8]) -> Option<f64> {
    std::str::from_utf8(text).ok()?.parse::<f64>().ok()
}

/// Parses a trimmed cell. With `decimal_comma`, the decimal separator must be `,` and a `.` is
/// an error (so that `1.234,5` is never read as 1.234).
#[inline]
pub(crate) fn parse_number(text: &str, decimal_comma: bool) -> Result<f64, NumError> {
    if text.is_empty() {
        return Err(NumError::Empty);
    }
    if let Some(v) = fast_decimal(text.as_bytes(), if decimal_comma { b',' } else { b'.' }) {
        return Ok(v);
    }
    let parsed = if decimal_comma {
        if text.contains('.') {
            return Err(if text.contains(',') || parse_plain(text).is_some() {
                NumError::DotWithDecimalComma
            } else {
                NumError::NotNumber
            });
        }
        match text.find(',') {
            None => parse_plain(text),
            Some(p) => {
                let mut buf = [0u8; 64];
                if text.len() <= buf.len() {
                    buf[..text.len()].copy_from_slice(text.as_bytes());
                    buf[p] = b'.';
                    parse_bytes(&buf[..text.len()])
                } else {
                    let mut v = text.as_bytes().to_vec();
                    v[p] = b'.';
                    parse_bytes(&v)
                }
            }
        }
    } else {
        parse_plain(text)
    };
    match parsed {
        Some(v) if v.is_finite() => Ok(v),
        Some(v) if v.is_nan() => Err(NumError::NonFinite),
        Some(_) => {
            if text.to_ascii_lowercase().contains("inf") {
                Err(NumError::NonFinite)
            } else {
                Err(NumError::OutOfRange)
            }
        }
        None => {
            let comma = !decimal_comma
                && text.contains(',')
                && parse_plain(&text.replace(',', ".")).is_some();
            Err(if comma {
                NumError::CommaWithoutDecimalComma
            } else {
                NumError::NotNumber
            })
        }
    }
}

/// Whether a trimmed cell reads as a finite number.
pub(crate) fn is_number(text: &str, decimal_comma: bool) -> bool {
    parse_number(text, decimal_comma).is_ok()
}

/// Appends the shortest round-trip text of the finite `x` to `out`, with a decimal comma when
/// asked. The caller checks finiteness.
///
/// The digits are Ryū's (the `ryu` crate): the same shortest, closest digits as the standard
/// library's `{}` and `{:e}`, in about a third of the time (a rewrite writes tens of millions).
/// Ryū's text differs from `{}` only by a trailing `.0` on whole numbers of the plain
/// range (the same range, 1e-5 ≤ |x| < 1e16), which is dropped here; the tests compare the two
/// formatters on random and edge values.
#[inline]
pub(crate) fn write_number(out: &mut Vec<u8>, x: f64, decimal_comma: bool) {
    debug_assert!(x.is_finite());
    let start = out.len();
    let mut buf = ryu::Buffer::new();
    let text = buf.format_finite(x).as_bytes();
    let text = text.strip_suffix(b".0").unwrap_or(text);
    out.extend_from_slice(text);
    if decimal_comma {
        if let Some(dot) = out[start..].iter().position(|&b| b == b'.') {
            out[start + dot] = b',';
        }
    }
}

/// The shortest text that reads back (with [`str::parse`] or this module's reader) as exactly
/// `x`: plain decimals for 1e-5 ≤ |x| < 1e16 (`0.001`, `-12.5`, `0`, `-0`), exponent form
/// outside (`1.5e-7`, `1e300`, `5e-324`). Non-finite values give `None`: a log never holds
/// NaN or infinity.
pub fn format_number(x: f64) -> Option<String> {
    if !x.is_finite() {
        return None;
    }
    let mut v = Vec::with_capacity(24);
    write_number(&mut v, x, false);
    // The formatter writes ASCII only.
    Some(String::from_utf8(v).unwrap_or_default())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(s: &str) -> Result<f64, NumError> {
        parse_number(s, false)
    }
    fn pc(s: &str) -> Result<f64, NumError> {
        parse_number(s, true)
    }

    #[test]
    fn parses_std_grammar() {
        assert_eq!(p("1"), Ok(1.0));
        assert_eq!(p("-1.5"), Ok(-1.5));
        assert_eq!(p("+2e-3"), Ok(2e-3));
        assert_eq!(p(".5"), Ok(0.5));
        assert_eq!(p("1."), Ok(1.0));
        assert_eq!(p("1E5"), Ok(1e5));
        assert_eq!(p(""), Err(NumError::Empty));
        assert_eq!(p("abc"), Err(NumError::NotNumber));
        assert_eq!(p("0x10"), Err(NumError::NotNumber));
        assert_eq!(p("1_0"), Err(NumError::NotNumber));
        assert_eq!(p("nan"), Err(NumError::NonFinite));
        assert_eq!(p("NaN"), Err(NumError::NonFinite));
        assert_eq!(p("-inf"), Err(NumError::NonFinite));
        assert_eq!(p("Infinity"), Err(NumError::NonFinite));
        assert_eq!(p("1e400"), Err(NumError::OutOfRange));
        assert_eq!(p("1,5"), Err(NumError::CommaWithoutDecimalComma));
    }

    #[test]
    fn parses_decimal_comma() {
        assert_eq!(pc("1,5"), Ok(1.5));
        assert_eq!(pc("-2,25e-3"), Ok(-2.25e-3));
        assert_eq!(pc("7"), Ok(7.0));
        assert_eq!(pc("1.5"), Err(NumError::DotWithDecimalComma));
        assert_eq!(pc("1.234,5"), Err(NumError::DotWithDecimalComma));
        assert_eq!(pc("1,2,3"), Err(NumError::NotNumber));
        let long = format!("0,{}1", "0".repeat(80));
        assert_eq!(pc(&long), Ok(1e-81));
    }

    /// xorshift64*, deterministic.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
        }
        fn below(&mut self, n: u64) -> usize {
            (self.next() % n) as usize
        }
    }

    /// A random decimal of the shapes logs hold and of the shapes around the fast path's
    /// limits: 0–25 digits, a point anywhere (or none), an exponent of 0–5 digits, signs.
    fn decimal(r: &mut Rng) -> String {
        let mut t = String::new();
        match r.below(4) {
            0 => t.push('-'),
            1 if r.below(4) == 0 => t.push('+'),
            _ => {}
        }
        let digits = r.below(26);
        let point = r.below(digits as u64 + 2);
        for k in 0..digits {
            if k == point {
                t.push('.');
            }
            // Runs of 9s and 0s reach the rounding edges and 2^53 more often.
            let d = match r.below(4) {
                0 => 9,
                1 => 0,
                _ => r.below(10),
            };
            t.push(char::from(b'0' + d as u8));
        }
        if point == digits && r.below(3) == 0 {
            t.push('.');
        }
        if r.below(3) == 0 {
            t.push(if r.below(2) == 0 { 'e' } else { 'E' });
            match r.below(3) {
                0 => t.push('-'),
                1 => t.push('+'),
                _ => {}
            }
            for _ in 0..r.below(6) {
                let top = if r.below(2) == 0 { 3 } else { 10 };
                t.push(char::from(b'0' + r.below(top) as u8));
            }
        }
        t
    }

    /// The reader's number parsing must give exactly `str::parse::<f64>`'s value (correct
    /// rounding, the sign of zero) and accept and reject the same texts.
    #[test]
    fn parsing_equals_str_parse_on_random_decimals() {
        let mut r = Rng(0x1234_5678_9abc_def1);
        let mut fast = 0;
        for _ in 0..400_000 {
            let t = decimal(&mut r);
            let want = t.parse::<f64>().ok().filter(|v| v.is_finite());
            let got = parse_number(&t, false).ok();
            assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "{t:?}");
            if let Some(v) = fast_decimal(t.as_bytes(), b'.') {
                assert_eq!(
                    Some(v.to_bits()),
                    want.map(f64::to_bits),
                    "fast path on {t:?}"
                );
                fast += 1;
            }
            // The same text with a decimal comma.
            if !t.contains(',') {
                let c = t.replace('.', ",");
                let got = parse_number(&c, true).ok();
                assert_eq!(got.map(f64::to_bits), want.map(f64::to_bits), "{c:?}");
            }
        }
        // Most of the random texts are in the fast path, many are not.
        assert!(fast > 100_000 && fast < 350_000, "{fast} in the fast path");
    }

    #[test]
    fn parsing_equals_str_parse_on_random_text() {
        let mut r = Rng(42);
        let alphabet = b"0123456789.eE+-, xni";
        for _ in 0..300_000 {
            let len = r.below(12);
            let t: String = (0..len)
                .map(|_| char::from(alphabet[r.below(alphabet.len() as u64)]))
                .collect();
            let t = t.trim();
            let want = t.parse::<f64>().ok().filter(|v| v.is_finite());
            assert_eq!(
                parse_number(t, false).ok().map(f64::to_bits),
                want.map(f64::to_bits),
                "{t:?}"
            );
        }
    }

    /// The shortest round-trip texts the writer makes (17 digits and fewer), of random values
    /// and of the values at and around every power of two, read by the fast path with the
    /// bits of `str::parse`; those whose digits' value exceeds 2^53 go through
    /// `exact_quotient`, which must decide nearly all of them.
    #[test]
    fn fast_path_reads_the_writers_17_digit_texts_exactly() {
        let mut r = Rng(0x5eed_0017);
        let (mut long, mut decided) = (0, 0);
        let mut check = |x: f64| {
            let mut out = Vec::new();
            write_number(&mut out, x, false);
            let want = std::str::from_utf8(&out).unwrap().parse::<f64>().unwrap();
            let digits = out.iter().filter(|c| c.is_ascii_digit()).count();
            if let Some(v) = fast_decimal(&out, b'.') {
                assert_eq!(
                    v.to_bits(),
                    want.to_bits(),
                    "{:?}",
                    String::from_utf8_lossy(&out)
                );
                if digits >= 17 {
                    decided += 1;
                }
            }
            if digits >= 17 {
                long += 1;
            }
        };
        for _ in 0..300_000 {
            // Rates of a gyro log: magnitudes 1e-3 .. 1e3, both signs.
            let mag = 10f64.powf(r.below(6_000) as f64 / 1000.0 - 3.0);
            let frac = (r.next() >> 11) as f64 / (1u64 << 53) as f64;
            let x = mag * (1.0 + frac);
            check(if r.below(2) == 0 { x } else { -x });
        }
        for k in -10..52 {
            let p = 2f64.powi(k);
            let mut x = next_down(next_down(p));
            for _ in 0..5 {
                check(x);
                x = next_up(x);
            }
        }
        assert!(long > 100_000, "{long} texts of 17 digits");
        assert!(
            decided * 100 > long * 99,
            "exact_quotient decided {decided} of {long}"
        );
    }

    /// The decimal text of w / 10^k: w's digits with a point k from the right (`0.00…` in
    /// front when k is at least their count).
    fn with_point(w: u64, k: usize) -> String {
        let digits = w.to_string();
        if k < digits.len() {
            let (int, frac) = digits.split_at(digits.len() - k);
            format!("{int}.{frac}")
        } else {
            format!("0.{}{digits}", "0".repeat(k - digits.len()))
        }
    }

    /// Decimals exactly halfway between two f64s (and one unit in the last digit either side):
    /// w / 10^k = (2m + 1) / 2^(s + 1), which a 19-digit w reaches for s ≤ 2. Ties are left to
    /// `str::parse` (round half to even); the neighbours are decided, with its bits.
    #[test]
    fn exact_quotient_leaves_ties_and_decides_their_neighbours() {
        let mut r = Rng(7);
        for _ in 0..20_000 {
            let m = (1u64 << 52) + (r.next() >> 12);
            let s = 1 + r.below(2) as u32; // 1 or 2
            let k = (s + 1) as usize;
            let w = (2 * m + 1) * 5u64.pow(s + 1);
            assert!(w > (1 << 53) && w < 10_000_000_000_000_000_000);
            for (wt, tie) in [(w, true), (w - 1, false), (w + 1, false)] {
                let text = with_point(wt, k);
                let want = text.parse::<f64>().unwrap();
                let got = exact_quotient(wt, k);
                if tie {
                    assert_eq!(got, None, "{text}");
                } else {
                    assert_eq!(got.map(f64::to_bits), Some(want.to_bits()), "{text}");
                }
                let parsed = parse_number(&text, false).unwrap();
                assert_eq!(parsed.to_bits(), want.to_bits(), "{text}");
            }
        }
    }

    /// Random 17–19-digit mantissas with 1–22 fractional digits (and leading zeros): the
    /// fast path's value is `str::parse`'s whenever it gives one, and it gives one for nearly
    /// all that `exact_quotient` covers (results from about 1e-6 to 2^(53 − k)).
    #[test]
    fn long_mantissas_equal_str_parse() {
        let mut r = Rng(0x0019_d161);
        let (mut covered, mut decided) = (0, 0);
        for _ in 0..400_000 {
            let w = (1u64 << 53) + r.next() % (10_000_000_000_000_000_000 - (1 << 53));
            let k = 1 + r.below(22);
            let text = with_point(w, k);
            let want = text.parse::<f64>().unwrap();
            let got = fast_decimal(text.as_bytes(), b'.');
            if let Some(v) = got {
                assert_eq!(v.to_bits(), want.to_bits(), "{text}");
            }
            if (1e-6..2f64.powi(53 - k as i32)).contains(&want) {
                covered += 1;
                decided += usize::from(got.is_some());
            }
            assert_eq!(
                parse_number(&text, false).unwrap().to_bits(),
                want.to_bits(),
                "{text}"
            );
        }
        assert!(
            covered > 100_000 && decided * 100 > covered * 99,
            "{decided} of {covered}"
        );
    }

    #[test]
    fn fast_path_edges() {
        let f = |s: &str| fast_decimal(s.as_bytes(), b'.');
        assert_eq!(f("9007199254740992"), Some(9007199254740992.0)); // 2^53
        assert_eq!(f("9007199254740993"), None); // 2^53 + 1: str::parse rounds it
        assert_eq!(f("1e22"), Some(1e22));
        assert_eq!(f("1e23"), None);
        assert_eq!(f("1e-22"), Some(1e-22));
        assert_eq!(f("1e-23"), None);
        assert_eq!(f("1e0022"), Some(1e22));
        assert_eq!(f("1e00022"), None); // more than 4 exponent digits: str::parse
        assert_eq!(f("-0.0").map(f64::to_bits), Some((-0.0f64).to_bits()));
        assert_eq!(f("1."), Some(1.0));
        assert_eq!(f(".5"), Some(0.5));
        assert_eq!(f("."), None);
        assert_eq!(f("-"), None);
        assert_eq!(f("1e"), None);
        assert_eq!(f("1e+"), None);
        assert_eq!(f("1.5x"), None);
        assert_eq!(scan_decimal(b"12.5,3", 0, b'.'), Some((12.5, 4)));
        assert_eq!(scan_decimal(b"a,-2e3 ", 2, b'.'), Some((-2000.0, 6)));
        assert_eq!(fast_decimal(b"1,25", b','), Some(1.25));
        assert_eq!(fast_decimal(b"1.25", b','), None);
    }

    /// The standard library's shortest text, plain or exponent form by the same range: the
    /// formatter `write_number` replaced, kept here as its oracle.
    fn by_std(x: f64) -> String {
        let a = x.abs();
        if a == 0.0 || (1e-5..1e16).contains(&a) {
            format!("{x}")
        } else {
            format!("{x:e}")
        }
    }

    #[test]
    fn ryu_text_equals_the_standard_librarys() {
        let mut r = Rng(0x9E37_79B9_7F4A_7C15);
        let mut values: Vec<f64> = Vec::new();
        // Every bit pattern class: random bits over all exponents (finite ones).
        values.extend(
            (0..300_000)
                .map(|_| f64::from_bits(r.next()))
                .filter(|x| x.is_finite()),
        );
        // Gyro-like values: a few digits of rate, and short decimals read from logs.
        values.extend((0..100_000).map(|_| (r.next() >> 11) as f64 / (1u64 << 53) as f64 - 0.5));
        values.extend(
            (0..100_000).map(|_| (r.below(2_000_000) as f64 - 1e6) / 10f64.powi(r.below(9) as i32)),
        );
        // The edges of the plain range, whole numbers, powers of ten, subnormals.
        for e in -324..=308 {
            let p: f64 = format!("1e{e}").parse().unwrap();
            for v in [p, next_up(p), next_down(p), 2.0 * p, 9.5 * p] {
                values.push(v);
                values.push(-v);
            }
        }
        values.extend([
            0.0,
            -0.0,
            1.0,
            2.0,
            1e15,
            1e16,
            9_007_199_254_740_993.0,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
        ]);
        values.extend((0..2000).map(|i| i as f64 * 0.5));
        let mut v = Vec::new();
        let (mut ties, mut small, mut smallest_tie) = (0, 0, f64::INFINITY);
        let total = values.len();
        for x in values.into_iter().filter(|x| x.is_finite()) {
            v.clear();
            write_number(&mut v, x, false);
            let (got, want) = (std::str::from_utf8(&v).unwrap(), by_std(x));
            small += usize::from(x.abs() < 1e3);
            if got == want {
                continue;
            }
            // A tie: the exact value lies halfway between two shortest texts; Ryū takes the
            // even last digit, the standard library the upper one. Both are as short and read
            // back as x. A tie needs an exact value of at most 18 significant digits, so a
            // value with few fractional bits: large magnitudes, never a gyro rate.
            let (g, w) = (got.as_bytes(), want.as_bytes());
            let k = g.iter().zip(w).position(|(a, b)| a != b).unwrap_or(g.len());
            assert!(
                g.len() == w.len()
                    && g[k + 1..] == w[k + 1..]
                    && g[k].abs_diff(w[k]) == 1
                    && got.parse::<f64>().unwrap().to_bits() == x.to_bits()
                    && x.abs() >= 1e11,
                "bits {:#x}: {got} against {want}",
                x.to_bits()
            );
            ties += 1;
            smallest_tie = smallest_tie.min(x.abs());
        }
        // Measured: 81 ties among the ~560 000 values, the smallest at 9.5e11 (9.5 · 10^11,
        // an edge value with few bits).
        assert!(
            small > 200_000 && ties * 1000 < total,
            "{ties} ties (the smallest {smallest_tie:e}), {small} values below 1e3"
        );
    }

    fn next_up(x: f64) -> f64 {
        if x.is_finite() && x >= 0.0 {
            f64::from_bits(x.to_bits() + 1)
        } else {
            x
        }
    }

    fn next_down(x: f64) -> f64 {
        if x > 0.0 {
            f64::from_bits(x.to_bits() - 1)
        } else {
            x
        }
    }

    #[test]
    fn writes_shortest() {
        let f = |x: f64| format_number(x).unwrap();
        assert_eq!(f(0.1), "0.1");
        assert_eq!(f(-12.5), "-12.5");
        assert_eq!(f(0.0), "0");
        assert_eq!(f(-0.0), "-0");
        assert_eq!(f(1e-5), "0.00001");
        assert_eq!(f(1.5e-7), "1.5e-7");
        assert_eq!(f(1e300), "1e300");
        assert_eq!(f(1e15), "1000000000000000");
        assert_eq!(f(1e16), "1e16");
        assert_eq!(f(5e-324), "5e-324");
        assert_eq!(f(f64::MAX), "1.7976931348623157e308");
        assert_eq!(format_number(f64::NAN), None);
        assert_eq!(format_number(f64::INFINITY), None);
        let mut v = Vec::new();
        write_number(&mut v, -2.25, true);
        assert_eq!(v, b"-2,25");
    }
}
