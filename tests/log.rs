//! Integration tests of the text-log reader and writer, on the fixtures in tests/data/logs/.

use gyrowave::log::{
    analyse_time, format_number, read_log, rewrite_columns, write_csv, ColumnRef, Delimiter,
    LineEnding, Log, LogReader, LogRewriter, ReadOptions,
};
use gyrowave::Error;
use proptest::prelude::*;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const GOOD: [&str; 11] = [
    "header_time.csv",
    "headerless.txt",
    "tabs.tsv",
    "semicolon_decimal_comma.csv",
    "crlf_bom.csv",
    "comments_blank.csv",
    "numpy_header.txt",
    "quoted.csv",
    "status_column.csv",
    "cr_only.csv",
    "truncated.csv",
];

const BAD: [&str; 11] = [
    "bad_ragged.csv",
    "bad_extra_field.csv",
    "bad_number.csv",
    "bad_nan.csv",
    "bad_empty_cell.csv",
    "bad_quote.csv",
    "bad_empty.csv",
    "bad_header_only.csv",
    "bad_comments_only.csv",
    "bad_binary.bin",
    "bad_latin1.csv",
];

/// A fixture's bytes, embedded at compile time so that these tests also run in WebAssembly
/// (Node and headless Chrome), where there is no file system.
fn fixture(name: &str) -> Vec<u8> {
    macro_rules! embedded {
        ($($file:literal,)*) => {
            match name {
                $($file => include_bytes!(concat!("data/logs/", $file)).to_vec(),)*
                _ => panic!("tests/data/logs/{name} is not embedded in tests/log.rs"),
            }
        };
    }
    embedded!(
        "bad_binary.bin",
        "bad_comments_only.csv",
        "bad_empty.csv",
        "bad_empty_cell.csv",
        "bad_extra_field.csv",
        "bad_header_only.csv",
        "bad_latin1.csv",
        "bad_nan.csv",
        "bad_number.csv",
        "bad_quote.csv",
        "bad_ragged.csv",
        "comments_blank.csv",
        "cr_only.csv",
        "crlf_bom.csv",
        "header_time.csv",
        "headerless.txt",
        "numpy_header.txt",
        "quoted.csv",
        "semicolon_decimal_comma.csv",
        "status_column.csv",
        "tabs.tsv",
        "truncated.csv",
    )
}

fn read(name: &str) -> Log {
    read_log(&fixture(name), &ReadOptions::default()).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn read_with(bytes: &[u8], opts: ReadOptions) -> Result<Log, Error> {
    read_log(bytes, &opts)
}

fn parse_err(line: usize, column: usize, message: &str) -> Error {
    Error::Parse {
        line,
        column,
        message: message.to_string(),
    }
}

fn names(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

/// Pushes `bytes` cut at the given chunk lengths (cycled).
fn read_chunked(bytes: &[u8], opts: &ReadOptions, sizes: &[usize]) -> Result<Log, Error> {
    let mut r = LogReader::new(opts.clone())?;
    let mut rest = bytes;
    let mut k = 0;
    while !rest.is_empty() {
        let n = sizes[k % sizes.len()].clamp(1, rest.len());
        r.push(&rest[..n])?;
        rest = &rest[n..];
        k += 1;
    }
    r.finish()
}

/// A small deterministic generator (xorshift64*).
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

// ---------------------------------------------------------------- good fixtures

#[test]
fn header_csv_with_time_column() {
    let log = read("header_time.csv");
    assert_eq!(log.dialect.delimiter, Delimiter::Comma);
    assert!(log.dialect.has_header);
    assert_eq!(log.dialect.header_line, Some(1));
    assert_eq!(log.dialect.line_ending, LineEnding::Lf);
    assert_eq!(log.dialect.fields, 4);
    assert_eq!(log.header, names(&["time", "gx", "gy", "gz"]));
    assert_eq!(log.time_column, Some(0));
    assert_eq!(log.time_scale, 1.0);
    assert_eq!(log.rate_columns, vec![1, 2, 3]);
    assert_eq!(log.rows, 10);
    assert_eq!(log.data_start_line, 2);
    assert_eq!(log.time.as_ref().unwrap()[4], 0.0405);
    assert_eq!(log.rates[0][..3], [0.0012, 0.0015, 0.0011]);
    assert_eq!(log.rates[2][5], 0.00051);
    assert_eq!(log.column(2), Some(&log.rates[1][..]));
    assert_eq!(log.rate("gz"), Some(&log.rates[2][..]));
    assert_eq!(log.rate("time"), None);
    assert!(log.warnings.is_empty());
}

#[test]
fn headerless_whitespace_takes_increasing_first_column_as_time() {
    let log = read("headerless.txt");
    assert_eq!(log.dialect.delimiter, Delimiter::Whitespace);
    assert!(!log.dialect.has_header);
    assert_eq!(log.dialect.header_line, None);
    assert_eq!(log.header, names(&["col0", "col1", "col2"]));
    assert_eq!(log.time_column, Some(0));
    assert_eq!(log.time, Some(vec![0.0, 0.005, 0.01, 0.015]));
    assert_eq!(log.rate_columns, vec![1, 2]);
    assert_eq!(log.rates[1], [-0.0031, -0.0029, -0.0033, -0.003]);
    assert_eq!(log.data_start_line, 1);
    assert_eq!(log.warnings.len(), 1);
    assert!(log.warnings[0].contains("taken as the time column"));

    let opts = ReadOptions {
        no_time_column: true,
        ..Default::default()
    };
    let log = read_with(&fixture("headerless.txt"), opts).unwrap();
    assert_eq!((log.time_column, log.rate_columns), (None, vec![0, 1, 2]));
    assert!(log.warnings.is_empty());

    let opts = ReadOptions {
        time_column: Some(ColumnRef::Index(0)),
        ..Default::default()
    };
    let log = read_with(&fixture("headerless.txt"), opts).unwrap();
    assert_eq!(log.time_column, Some(0));
    assert!(log.warnings.is_empty());
}

#[test]
fn headerless_without_increasing_column_has_no_time() {
    let log = read_with(b"1 2\n0 3\n2 1\n", ReadOptions::default()).unwrap();
    assert_eq!(log.time_column, None);
    assert_eq!(log.rates, vec![vec![1.0, 0.0, 2.0], vec![2.0, 3.0, 1.0]]);
}

#[test]
fn tsv_with_units_in_names() {
    let log = read("tabs.tsv");
    assert_eq!(log.dialect.delimiter, Delimiter::Tab);
    assert_eq!(
        log.header,
        names(&["t [s]", "rate x (°/s)", "rate y (°/s)"])
    );
    assert_eq!(log.time_column, Some(0));
    assert_eq!(
        log.rates,
        vec![vec![0.5, 0.75, 1e-3], vec![-0.25, -0.5, 2e-2]]
    );
}

#[test]
fn semicolon_with_decimal_comma_and_ms_time() {
    let log = read("semicolon_decimal_comma.csv");
    assert_eq!(log.dialect.delimiter, Delimiter::Semicolon);
    assert!(log.dialect.decimal_comma);
    assert_eq!(log.time_column, Some(0));
    assert_eq!(log.time_scale, 1e-3);
    assert_eq!(log.time, Some(vec![0.0, 10.0, 20.0, 30.0]));
    assert_eq!(
        log.rates,
        vec![vec![1.5, 1.75, 0.125, -0.5], vec![-2.25, -2.5, 3.0, 0.0]]
    );
    let s = log.sampling().unwrap().unwrap();
    assert!((s.sample_rate - 100.0).abs() < 1e-9);
}

#[test]
fn crlf_and_bom() {
    let log = read("crlf_bom.csv");
    assert!(log.dialect.bom);
    assert_eq!(log.dialect.line_ending, LineEnding::CrLf);
    assert_eq!(log.header, names(&["Time (s)", "GyroX", "GyroY"]));
    assert_eq!(log.time_column, Some(0));
    assert_eq!(log.rates, vec![vec![1.0, 3.0, 5.0], vec![2.0, 4.0, 6.0]]);
}

#[test]
fn classic_mac_line_endings() {
    let log = read("cr_only.csv");
    assert_eq!(log.dialect.line_ending, LineEnding::Cr);
    assert_eq!(log.rates, vec![vec![1.0, 2.0, 4.0]]);
}

#[test]
fn comments_and_blank_lines_are_skipped() {
    let log = read("comments_blank.csv");
    assert_eq!(log.dialect.header_line, Some(4));
    assert_eq!(log.data_start_line, 6);
    assert_eq!(log.time, Some(vec![0.0, 0.01, 0.02, 0.03]));
    assert_eq!(log.rates, vec![vec![0.1, 0.2, 0.3, 0.4]]);
}

#[test]
fn numpy_comment_header() {
    let log = read("numpy_header.txt");
    assert!(log.dialect.has_header && log.dialect.header_in_comment);
    assert_eq!(log.dialect.header_line, Some(1));
    assert_eq!(log.header, names(&["time", "gx", "gy", "gz"]));
    assert_eq!(log.time_column, Some(0));
    assert_eq!(log.data_start_line, 2);
    assert_eq!(log.rates[2], [3.0, 3.1, 3.2]);
}

#[test]
fn quoted_fields() {
    let log = read("quoted.csv");
    assert_eq!(log.header, names(&["time", "rate, deg/s", "note"]));
    assert_eq!(log.time, Some(vec![0.0, 0.1, 0.2]));
    assert_eq!(log.rate_columns, vec![1]);
    assert_eq!(log.rates, vec![vec![1.5, 2.5, 3.5]]);
    assert_eq!(
        log.warnings,
        vec!["column 'note' does not hold numbers: it is not read".to_string()]
    );
    let by_name = read_with(
        &fixture("quoted.csv"),
        ReadOptions {
            columns: vec![ColumnRef::parse("rate, deg/s")],
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(by_name.rates, log.rates);
}

#[test]
fn status_text_column_is_not_selected() {
    let log = read("status_column.csv");
    assert_eq!(log.header, names(&["timestamp", "gx", "status", "gy"]));
    assert_eq!(log.time_column, Some(0));
    assert_eq!(log.rate_columns, vec![1, 3]);
    assert_eq!(
        log.warnings,
        vec!["column 'status' does not hold numbers: it is not read".to_string()]
    );
}

#[test]
fn truncated_last_line_is_dropped_with_a_warning() {
    let log = read("truncated.csv");
    assert_eq!(log.rows, 2);
    assert_eq!(log.rates, vec![vec![1.0, 3.0], vec![2.0, 4.0]]);
    assert_eq!(log.warnings.len(), 1);
    assert!(
        log.warnings[0].starts_with("line 4: expected 3 fields (as the header on line 1), got 2"),
        "{}",
        log.warnings[0]
    );
    // A cut-off number at the very end is dropped too; text is not.
    let log = read_with(b"time,gx\n0,1\n1,2.5e", ReadOptions::default()).unwrap();
    assert_eq!((log.rows, log.warnings.len()), (1, 1));
    let e = read_with(b"time,gx\n0,1\n1,abc", ReadOptions::default()).unwrap_err();
    assert_eq!(e, parse_err(3, 2, "'abc' is not a number (column 'gx')"));
    // With a line ending, a short last line is an error.
    let e = read_with(b"time,gx,gy\n0,1,2\n1,2\n", ReadOptions::default()).unwrap_err();
    assert_eq!(
        e,
        parse_err(3, 0, "expected 3 fields (as the header on line 1), got 2")
    );
}

#[test]
fn single_column_files() {
    let log = read_with(b"0.1\n0.2\n0.3\n", ReadOptions::default()).unwrap();
    assert_eq!(log.header, names(&["col0"]));
    assert_eq!(
        (log.time_column, log.rates.clone()),
        (None, vec![vec![0.1, 0.2, 0.3]])
    );
    let log = read_with(b"gyro\n0.1\n-0.2\n", ReadOptions::default()).unwrap();
    assert_eq!(log.header, names(&["gyro"]));
    assert_eq!(log.rates, vec![vec![0.1, -0.2]]);
}

#[test]
fn trailing_delimiters_and_spaces_are_fine() {
    let log = read_with(b"time, gx ,\n0, 1 ,\n1 ,2,,\n", ReadOptions::default()).unwrap();
    assert_eq!(log.header, names(&["time", "gx"]));
    assert_eq!(log.rates, vec![vec![1.0, 2.0]]);
}

#[test]
fn time_name_with_text_values_is_not_time() {
    let text = b"timestamp,gx\n2024-01-01T00:00:00,1\n2024-01-01T00:00:01,2\n";
    let log = read_with(text, ReadOptions::default()).unwrap();
    assert_eq!(log.time_column, None);
    assert_eq!(log.rate_columns, vec![1]);
    assert_eq!(
        log.warnings[0],
        "column 'timestamp' looks like a time column but does not hold numbers: it is not used as time"
    );
}

#[test]
fn decimal_comma_in_quoted_comma_file() {
    let text = b"time,gx\n0,\"1,5\"\n1,2\n";
    let log = read_with(text, ReadOptions::default()).unwrap();
    assert!(log.dialect.decimal_comma);
    assert_eq!(log.rates, vec![vec![1.5, 2.0]]);
    let out = rewrite_columns(text, &log, &[(1, &[2.5, -0.75])]).unwrap();
    assert_eq!(out, b"time,gx\n0,\"2,5\"\n1,\"-0,75\"\n");
    assert_eq!(
        read_with(&out, ReadOptions::default()).unwrap().rates[0],
        [2.5, -0.75]
    );
}

// ---------------------------------------------------------------- options

#[test]
fn select_columns_by_name_index_and_digits() {
    let bytes = fixture("status_column.csv");
    let opts = ReadOptions {
        columns: vec![ColumnRef::parse("GY"), ColumnRef::parse("1")],
        ..Default::default()
    };
    let log = read_with(&bytes, opts).unwrap();
    assert_eq!(log.rate_columns, vec![3, 1]);
    assert_eq!(log.rates[0], [1.0, 1.1, 1.2, 1.3]);
    assert!(log.warnings.is_empty());

    // An all-digit name is a header name first, an index otherwise.
    let opts = ReadOptions {
        has_header: Some(true),
        columns: vec![ColumnRef::parse("1")],
        no_time_column: true,
        ..Default::default()
    };
    let log = read_with(b"2,1\n3,4\n", opts).unwrap();
    assert_eq!(log.header, names(&["2", "1"]));
    assert_eq!((log.rate_columns, log.rates), (vec![1], vec![vec![4.0]]));
}

#[test]
fn column_not_found_lists_the_columns() {
    let opts = ReadOptions {
        columns: vec![ColumnRef::parse("gz")],
        ..Default::default()
    };
    let e = read_with(&fixture("status_column.csv"), opts).unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid column: no column named 'gz'; the columns are: 'timestamp', 'gx', 'status', \
         'gy' (or a 0-based index 0 to 3)"
    );
    let opts = ReadOptions {
        time_column: Some(ColumnRef::Index(9)),
        ..Default::default()
    };
    let e = read_with(&fixture("status_column.csv"), opts).unwrap_err();
    assert!(
        matches!(
            e,
            Error::InvalidParameter {
                name: "time column",
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn selecting_a_text_column_errors_at_its_first_cell() {
    let opts = ReadOptions {
        columns: vec![ColumnRef::parse("status")],
        ..Default::default()
    };
    let e = read_with(&fixture("status_column.csv"), opts).unwrap_err();
    assert_eq!(e, parse_err(2, 3, "'OK' is not a number (column 'status')"));
}

#[test]
fn conflicting_options() {
    let opts = ReadOptions {
        time_column: Some(ColumnRef::parse("time")),
        no_time_column: true,
        ..Default::default()
    };
    assert!(matches!(
        LogReader::new(opts),
        Err(Error::InvalidParameter { .. })
    ));
    let opts = ReadOptions {
        time_column: Some(ColumnRef::parse("time")),
        columns: vec![ColumnRef::parse("time")],
        ..Default::default()
    };
    assert!(matches!(
        read_with(&fixture("header_time.csv"), opts),
        Err(Error::InvalidParameter { name: "column", .. })
    ));
    let opts = ReadOptions {
        columns: vec![ColumnRef::parse("gx"), ColumnRef::Index(1)],
        ..Default::default()
    };
    assert!(matches!(
        read_with(&fixture("header_time.csv"), opts),
        Err(Error::InvalidParameter { name: "column", .. })
    ));
}

#[test]
fn selecting_the_time_named_column_as_rate_skips_time_detection() {
    let opts = ReadOptions {
        columns: vec![ColumnRef::parse("time"), ColumnRef::parse("gx")],
        ..Default::default()
    };
    let log = read_with(&fixture("header_time.csv"), opts).unwrap();
    assert_eq!((log.time_column, log.rate_columns), (None, vec![0, 1]));
}

#[test]
fn forced_dialect_options() {
    let e = read_with(
        &fixture("header_time.csv"),
        ReadOptions {
            has_header: Some(false),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert_eq!(e, parse_err(1, 1, "'time' is not a number (column 'col0')"));

    let e = read_with(
        &fixture("semicolon_decimal_comma.csv"),
        ReadOptions {
            decimal_comma: Some(false),
            columns: vec![ColumnRef::parse("gx")],
            ..Default::default()
        },
    )
    .unwrap_err();
    assert_eq!(
        e,
        parse_err(
            2,
            2,
            "'1,5' is not a number (a decimal comma? set decimal_comma to read it) (column 'gx')"
        )
    );

    let e = read_with(
        b"t;gx\n0;1.5\n",
        ReadOptions {
            decimal_comma: Some(true),
            ..Default::default()
        },
    )
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid columns: the log has no numeric rate column (line 2, column 2: '1.5' is not a \
         number: this log uses a decimal comma); the columns are: 't', 'gx' (or a 0-based index 0 \
         to 1)"
    );

    let log = read_with(
        b"a b,c d\n1 2,3 4\n",
        ReadOptions {
            delimiter: Some(Delimiter::Whitespace),
            has_header: Some(true),
            columns: vec![ColumnRef::Index(0), ColumnRef::Index(2)],
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(log.header, names(&["a", "b,c", "d"]));
    assert_eq!(log.rates, vec![vec![1.0], vec![4.0]]);
}

// ---------------------------------------------------------------- malformed fixtures

#[test]
fn malformed_fixtures_give_exact_errors() {
    let cases: [(&str, Error); 11] = [
        (
            "bad_ragged.csv",
            parse_err(4, 0, "expected 3 fields (as the header on line 1), got 2"),
        ),
        (
            "bad_extra_field.csv",
            parse_err(4, 0, "expected 3 fields (as the header on line 1), got 4"),
        ),
        (
            "bad_number.csv",
            parse_err(5, 3, "'abc' is not a number (column 'gy')"),
        ),
        (
            "bad_nan.csv",
            parse_err(3, 2, "'nan' is not a finite number (column 'gx')"),
        ),
        (
            "bad_empty_cell.csv",
            parse_err(3, 2, "empty cell: a number is needed (column 'gx')"),
        ),
        (
            "bad_quote.csv",
            parse_err(
                3,
                2,
                "unterminated quoted field (a quoted field must end on its own line)",
            ),
        ),
        ("bad_empty.csv", parse_err(1, 0, "the file is empty")),
        (
            "bad_header_only.csv",
            parse_err(2, 0, "no data rows after the header on line 1"),
        ),
        (
            "bad_comments_only.csv",
            parse_err(
                4,
                0,
                "no data rows: the file has only comments and blank lines",
            ),
        ),
        (
            "bad_binary.bin",
            parse_err(
                1,
                0,
                "this looks like a binary file, not a text log (it contains NUL bytes)",
            ),
        ),
        (
            "bad_latin1.csv",
            parse_err(
                1,
                0,
                "this looks like a binary file, not a text log (it is not valid UTF-8; a text \
                 log must be UTF-8 or ASCII)",
            ),
        ),
    ];
    for (name, want) in cases {
        let got = read_log(&fixture(name), &ReadOptions::default()).unwrap_err();
        assert_eq!(got, want, "{name}");
    }
    assert_eq!(
        parse_err(57, 3, "'abc' is not a number").to_string(),
        "line 57, column 3: 'abc' is not a number"
    );
}

#[test]
fn binary_file_fails_on_its_first_chunk() {
    let bytes = fixture("bad_binary.bin");
    let mut r = LogReader::new(ReadOptions::default()).unwrap();
    let e = r.push(&bytes[..64]).unwrap_err();
    assert!(e.to_string().contains("binary file"), "{e}");
    // The reader stays failed.
    assert_eq!(r.push(b"1,2\n").unwrap_err(), e);
    assert_eq!(r.finish().unwrap_err(), e);
}

#[test]
fn bad_number_after_the_sample() {
    let mut text = String::from("time,gx\n");
    for i in 0..200 {
        text.push_str(&format!("{i},{}\n", if i == 150 { "x1" } else { "1" }));
    }
    let e = read_with(text.as_bytes(), ReadOptions::default()).unwrap_err();
    assert_eq!(e, parse_err(152, 2, "'x1' is not a number (column 'gx')"));
    for size in [1, 7, 4096] {
        let e2 = read_chunked(text.as_bytes(), &ReadOptions::default(), &[size]).unwrap_err();
        assert_eq!(e2, e);
    }
}

#[test]
fn overlong_line_is_an_error() {
    let mut text = b"time,gx\n0,1\n1,2\n".to_vec();
    text.extend(vec![b'1'; 5 << 20]);
    text.push(b'\n');
    let e = read_chunked(&text, &ReadOptions::default(), &[1 << 20]).unwrap_err();
    assert!(
        matches!(
            e,
            Error::Parse {
                line: 4,
                column: 0,
                ..
            }
        ),
        "{e}"
    );
    assert_eq!(read_with(&text, ReadOptions::default()).unwrap_err(), e);
}

// ---------------------------------------------------------------- chunk boundaries

#[test]
fn every_chunking_gives_the_same_result() {
    let mut big = String::from("# generated\r\ntime,gx,gy\r\n");
    for i in 0..150 {
        big.push_str(&format!(
            "{},{},\"{}\"\r\n",
            i as f64 * 0.01,
            i % 7,
            -(i as f64) / 3.0
        ));
    }
    let mut inputs: Vec<(String, Vec<u8>)> = GOOD
        .iter()
        .chain(BAD.iter())
        .map(|n| (n.to_string(), fixture(n)))
        .collect();
    inputs.push(("generated".into(), big.into_bytes()));
    let opts = ReadOptions::default();
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    for (name, bytes) in &inputs {
        let whole = read_log(bytes, &opts);
        for size in 1..=17 {
            assert_eq!(
                read_chunked(bytes, &opts, &[size]),
                whole,
                "{name}, chunks of {size}"
            );
        }
        for _ in 0..20 {
            let sizes: Vec<usize> = (0..8).map(|_| 1 + rng.below(40)).collect();
            assert_eq!(
                read_chunked(bytes, &opts, &sizes),
                whole,
                "{name}, chunks {sizes:?}"
            );
        }
    }
}

#[test]
fn long_lines_past_the_sample_limit_are_chunk_independent() {
    let mut text = b"note,gx\n".to_vec();
    let long = "y".repeat(400_000);
    for i in 0..4 {
        text.extend_from_slice(format!("{long},{i}\n").as_bytes());
    }
    let opts = ReadOptions::default();
    let whole = read_log(&text, &opts).unwrap();
    assert_eq!(whole.rates, vec![vec![0.0, 1.0, 2.0, 3.0]]);
    for size in [1000, 65_536, 333_333] {
        assert_eq!(read_chunked(&text, &opts, &[size]).unwrap(), whole);
    }
}

#[test]
fn progress_counters_and_size_hint() {
    let mut text = String::from("time,gx\n");
    for i in 0..5000 {
        text.push_str(&format!("{i},{}\n", i % 13));
    }
    let bytes = text.as_bytes();
    let mut r = LogReader::new(ReadOptions::default()).unwrap();
    r.size_hint(bytes.len() as u64);
    let mut last_rows = 0;
    for c in bytes.chunks(1000) {
        r.push(c).unwrap();
        assert!(r.rows_read() >= last_rows);
        last_rows = r.rows_read();
    }
    assert_eq!(r.bytes_read(), bytes.len() as u64);
    assert!(last_rows > 4900);
    let log = r.finish().unwrap();
    assert_eq!(log, read_with(bytes, ReadOptions::default()).unwrap());
    assert_eq!(log.rows, 5000);
}

// ---------------------------------------------------------------- rewriting

/// Raw pieces of a line: for a character delimiter the fields as written (spaces and quotes
/// included); for whitespace, alternating separators and fields. Returns the pieces and, for
/// each, its field index.
fn raw_pieces(line: &str, d: Delimiter) -> Vec<(Option<usize>, String)> {
    let mut out = Vec::new();
    if d == Delimiter::Whitespace {
        let mut field = 0;
        let mut cur = String::new();
        let mut in_space = true;
        let mut quoted = false;
        for ch in line.chars() {
            if ch == '"' {
                quoted = !quoted;
            }
            let sp = !quoted && (ch == ' ' || ch == '\t');
            if sp != in_space && !cur.is_empty() {
                let idx = if in_space { None } else { Some(field) };
                if !in_space {
                    field += 1;
                }
                out.push((idx, std::mem::take(&mut cur)));
            }
            in_space = sp;
            cur.push(ch);
        }
        if !cur.is_empty() {
            out.push((if in_space { None } else { Some(field) }, cur));
        }
        return out;
    }
    let delim = match d {
        Delimiter::Comma => ',',
        Delimiter::Semicolon => ';',
        _ => '\t',
    };
    let mut quoted = false;
    let mut cur = String::new();
    for ch in line.chars() {
        if ch == '"' {
            quoted = !quoted;
        }
        if ch == delim && !quoted {
            out.push((Some(out.len()), std::mem::take(&mut cur)));
        } else {
            cur.push(ch);
        }
    }
    out.push((Some(out.len()), cur));
    out
}

fn lines_of(bytes: &[u8], ending: LineEnding) -> Vec<String> {
    let text = String::from_utf8(bytes.to_vec()).unwrap();
    let t = if ending == LineEnding::Cr { '\r' } else { '\n' };
    text.split_inclusive(t).map(str::to_string).collect()
}

/// Checks that `out` differs from `original` only inside the cells of `replaced` columns of
/// data lines.
fn assert_only_cells_changed(original: &[u8], out: &[u8], log: &Log, replaced: &[usize]) {
    let a = lines_of(original, log.dialect.line_ending);
    let b = lines_of(out, log.dialect.line_ending);
    assert_eq!(a.len(), b.len());
    for (i, (la, lb)) in a.iter().zip(&b).enumerate() {
        if la == lb {
            continue;
        }
        let no = i + 1;
        assert!(
            no >= log.data_start_line,
            "line {no} changed: {la:?} -> {lb:?}"
        );
        let pa = raw_pieces(la, log.dialect.delimiter);
        let pb = raw_pieces(lb, log.dialect.delimiter);
        assert_eq!(pa.len(), pb.len(), "line {no}: {la:?} -> {lb:?}");
        for ((ia, sa), (ib, sb)) in pa.iter().zip(&pb) {
            assert_eq!(ia, ib);
            if !ia.is_some_and(|c| replaced.contains(&c)) {
                assert_eq!(sa, sb, "line {no}: {la:?} -> {lb:?}");
            }
        }
    }
}

/// Each rate column's replacement by its own values, for `rewrite_columns`.
fn own_values(log: &Log) -> Vec<(usize, &[f64])> {
    log.rate_columns
        .iter()
        .zip(&log.rates)
        .map(|(&c, v)| (c, &v[..]))
        .collect()
}

#[test]
fn rewriting_with_own_values_round_trips() {
    for name in GOOD {
        let original = fixture(name);
        let log = read(name);
        let all = own_values(&log);
        for repl in [&all[..], &all[..1]] {
            let out = rewrite_columns(&original, &log, repl).unwrap();
            let again = read_log(&out, &ReadOptions::default()).unwrap();
            assert_eq!(again, log, "{name}");
            let cols: Vec<usize> = repl.iter().map(|r| r.0).collect();
            assert_only_cells_changed(&original, &out, &log, &cols);
        }
        // No replacement: the same bytes.
        assert_eq!(
            rewrite_columns(&original, &log, &[]).unwrap(),
            original,
            "{name}"
        );
    }
}

#[test]
fn rewriting_writes_new_values_in_the_dialect() {
    let original = fixture("semicolon_decimal_comma.csv");
    let log = read("semicolon_decimal_comma.csv");
    let doubled: Vec<f64> = log.rates[0].iter().map(|v| v * 2.0).collect();
    let out = rewrite_columns(&original, &log, &[(1, &doubled)]).unwrap();
    assert_eq!(
        String::from_utf8(out).unwrap(),
        "time_ms;gx;gy\n0;3,0;-2,25\n10;3,5;-2,5\n20;0,25;3\n30;-1,0;0\n"
    );

    let original = fixture("quoted.csv");
    let log = read("quoted.csv");
    let out = rewrite_columns(&original, &log, &[(1, &[7.0, 1e-7, -0.0])]).unwrap();
    assert_eq!(
        String::from_utf8(out).unwrap(),
        "\"time\",\"rate, deg/s\",\"note\"\n\"0.0\",\"7.0\",\"start, ok\"\n\"0.1\", \"1.0e-7\" ,\"say \
         \"\"hi\"\"\"\n0.2,-0.0,plain\n"
    );

    let original = fixture("crlf_bom.csv");
    let log = read("crlf_bom.csv");
    let out = rewrite_columns(&original, &log, &[(0, &[0.5, 0.25, 0.125])]).unwrap();
    assert_eq!(
        out,
        "\u{feff}Time (s),GyroX,GyroY\r\n0.5,1,2\r\n0.25,3,4\r\n0.125,5,6\r\n".as_bytes()
    );

    let original = fixture("truncated.csv");
    let log = read("truncated.csv");
    let out = rewrite_columns(&original, &log, &[(2, &[9.0, 8.0])]).unwrap();
    assert_eq!(out, b"time,gx,gy\n0,1,9\n1,3,8\n2,5");
}

#[test]
fn rewriter_is_chunk_independent() {
    for name in GOOD {
        let original = fixture(name);
        let log = read(name);
        let vals: Vec<Vec<f64>> = log
            .rates
            .iter()
            .map(|v| v.iter().map(|x| x * 3.0).collect())
            .collect();
        let repl: Vec<(usize, &[f64])> = log
            .rate_columns
            .iter()
            .zip(&vals)
            .map(|(&c, v)| (c, &v[..]))
            .collect();
        let whole = rewrite_columns(&original, &log, &repl).unwrap();
        for size in 1..=9 {
            let mut w = LogRewriter::new(&log, &repl).unwrap();
            let mut out = Vec::new();
            for c in original.chunks(size) {
                w.push(c, &mut out).unwrap();
            }
            w.finish(&mut out).unwrap();
            assert_eq!(out, whole, "{name}, chunks of {size}");
        }
    }
}

#[test]
fn rewrite_errors() {
    let original = fixture("header_time.csv");
    let log = read("header_time.csv");
    assert!(matches!(
        rewrite_columns(&original, &log, &[(1, &[1.0])]),
        Err(Error::LengthMismatch {
            expected: 10,
            got: 1,
            ..
        })
    ));
    let mut v = log.rates[0].clone();
    v[3] = f64::NAN;
    assert!(matches!(
        rewrite_columns(&original, &log, &[(1, &v)]),
        Err(Error::NonFinite { index: 3, .. })
    ));
    assert!(matches!(
        rewrite_columns(&original, &log, &[(4, &log.rates[0])]),
        Err(Error::InvalidParameter { .. })
    ));
    assert!(matches!(
        rewrite_columns(&original, &log, &[(1, &log.rates[0]), (1, &log.rates[0])]),
        Err(Error::InvalidParameter { .. })
    ));
    assert!(matches!(
        rewrite_columns(&original[..60], &log, &[(1, &log.rates[0])]),
        Err(Error::LengthMismatch { .. })
    ));
}

// ---------------------------------------------------------------- write_csv

#[test]
fn write_csv_round_trips() {
    let header = names(&["time", "rate, x", "#y"]);
    let t = [0.0, 0.01, 0.02];
    let x = [5e-324, 1e300, -0.0];
    let y = [f64::MAX, f64::MIN_POSITIVE, 1.0 / 3.0];
    let csv = write_csv(&header, &[&t, &x, &y]).unwrap();
    let text = String::from_utf8(csv.clone()).unwrap();
    assert!(
        text.starts_with("time,\"rate, x\",\"#y\"\n0,5e-324,"),
        "{text}"
    );
    let log = read_log(&csv, &ReadOptions::default()).unwrap();
    assert_eq!(log.header, header);
    assert_eq!(log.time.as_deref(), Some(&t[..]));
    assert_eq!(log.rates[0], x);
    assert!(log.rates[0][2].is_sign_negative());
    assert_eq!(log.rates[1], y);

    assert!(matches!(
        write_csv(&header, &[&t]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        write_csv(&names(&["a", "b"]), &[&t, &x[..2]]),
        Err(Error::LengthMismatch { .. })
    ));
    assert!(matches!(
        write_csv(&names(&["a"]), &[&[1.0, f64::INFINITY]]),
        Err(Error::NonFinite { index: 1, .. })
    ));
    assert!(matches!(
        write_csv(&[], &[]),
        Err(Error::InvalidParameter { .. })
    ));
}

// ---------------------------------------------------------------- sampling

#[test]
fn sampling_with_a_gap_and_jitter() {
    let log = read("header_time.csv");
    let s = log.sampling().unwrap().unwrap();
    assert!((s.sample_rate - 100.0).abs() < 1e-6, "{s:?}");
    assert!((s.interval - 0.01).abs() < 1e-12);
    assert_eq!(s.samples, 10);
    assert!((s.duration - 0.1).abs() < 1e-12);
    assert_eq!(s.irregular, 3); // 0.0105, 0.0095 and the gap
    assert_eq!(s.gaps, 1);
    assert!((s.largest_gap - 0.02).abs() < 1e-12);
    assert_eq!(s.non_monotonic, 0);

    let s = analyse_time(&[0.0, 0.01, 0.02, 0.015, 0.035, 0.045, 0.055]).unwrap();
    assert_eq!((s.irregular, s.gaps, s.non_monotonic), (2, 1, 1));
    assert!((s.largest_gap - 0.02).abs() < 1e-12);

    assert!(read("headerless.txt").sampling().unwrap().is_some());
    let no_time = read_with(b"1 2\n0 3\n", ReadOptions::default()).unwrap();
    assert_eq!(no_time.sampling().unwrap(), None);
    assert!(analyse_time(&[1.0]).is_err());
    assert!(analyse_time(&[1.0, 1.0, 1.0]).is_err());
}

// ---------------------------------------------------------------- number formatting

#[test]
fn number_formatting_edge_cases() {
    for (x, s) in [
        (0.0, "0"),
        (-0.0, "-0"),
        (1.0, "1"),
        (0.1, "0.1"),
        (1e300, "1e300"),
        (5e-324, "5e-324"),
        (2.2250738585072014e-308, "2.2250738585072014e-308"),
        (1.7976931348623157e308, "1.7976931348623157e308"),
        (123456.789, "123456.789"),
        (0.00001, "0.00001"),
        (0.000001, "1e-6"),
    ] {
        assert_eq!(format_number(x).as_deref(), Some(s));
    }
    assert_eq!(format_number(f64::NAN), None);
    assert_eq!(format_number(f64::NEG_INFINITY), None);
}

fn finite_f64() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<u64>().prop_map(f64::from_bits),
        (0u64..(1 << 52)).prop_map(f64::from_bits), // subnormals
        -1e3f64..1e3,
    ]
    .prop_filter("finite", |x| x.is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2000, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn formatted_numbers_round_trip(x in finite_f64()) {
        let s = format_number(x).unwrap();
        prop_assert!(s.len() <= 24, "{}", s);
        prop_assert!(!s.contains("NaN") && !s.contains("inf"));
        prop_assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn write_csv_then_read_round_trips(
        cols in prop::collection::vec(prop::collection::vec(finite_f64(), 2..20), 1..4)
    ) {
        let n = cols.iter().map(Vec::len).min().unwrap();
        let cols: Vec<&[f64]> = cols.iter().map(|c| &c[..n]).collect();
        let header: Vec<String> = (0..cols.len()).map(|i| format!("g{i}")).collect();
        let csv = write_csv(&header, &cols).unwrap();
        let opts = ReadOptions { no_time_column: true, ..Default::default() };
        let log = read_log(&csv, &opts).unwrap();
        prop_assert_eq!(&log.header, &header);
        for (k, c) in cols.iter().enumerate() {
            let bits: Vec<u64> = c.iter().map(|x| x.to_bits()).collect();
            let got: Vec<u64> = log.rates[k].iter().map(|x| x.to_bits()).collect();
            prop_assert_eq!(got, bits);
        }
    }

    #[test]
    fn rewritten_values_read_back_exactly(
        vals in prop::collection::vec(finite_f64(), 4),
        dc in any::<bool>(),
    ) {
        let name = if dc { "semicolon_decimal_comma.csv" } else { "status_column.csv" };
        let original = fixture(name);
        let log = read(name);
        let col = log.rate_columns[1];
        let out = rewrite_columns(&original, &log, &[(col, &vals)]).unwrap();
        let again = read_log(&out, &ReadOptions::default()).unwrap();
        let got: Vec<u64> = again.rates[1].iter().map(|x| x.to_bits()).collect();
        let want: Vec<u64> = vals.iter().map(|x| x.to_bits()).collect();
        prop_assert_eq!(got, want);
        prop_assert_eq!(&again.rates[0], &log.rates[0]);
        prop_assert_eq!(&again.time, &log.time);
        assert_only_cells_changed(&original, &out, &log, &[col]);
    }
}

/// Text made of the characters that matter to the reader.
fn log_like_text() -> impl Strategy<Value = Vec<u8>> {
    let alphabet: Vec<u8> = b"0123456789.,;\t \"#\r\n\n\n-eEax".to_vec();
    prop::collection::vec(prop::sample::select(alphabet), 0..200).prop_map(|mut v| {
        // Mostly start from something that has a header and numbers.
        if v.first() == Some(&b'a') {
            let mut head = b"time,gx\n0,1\n".to_vec();
            head.append(&mut v);
            v = head;
        }
        v
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics_and_is_chunk_independent(
        text in log_like_text(),
        sizes in prop::collection::vec(1usize..12, 1..6),
    ) {
        let opts = ReadOptions::default();
        let whole = read_log(&text, &opts);
        prop_assert_eq!(&read_chunked(&text, &opts, &sizes), &whole);
        if let Ok(log) = whole {
            let repl = own_values(&log);
            let out = rewrite_columns(&text, &log, &repl).unwrap();
            // Detection on text like this can decide differently once the numbers are written
            // in their shortest form (`0,` becomes `0,0`, which a whitespace-delimited file's
            // sniffer may take as two comma-separated fields): the log's pinned options read
            // the rewritten file as the original was read.
            let again = read_log(&out, &log.pinned_options()).unwrap();
            prop_assert_eq!(&again.rates, &log.rates);
            prop_assert_eq!(&again.time, &log.time);
        }
    }
}

#[test]
fn pinned_options_read_a_rewritten_file_as_the_original_was_read() {
    // Texts on which the shortest-form numbers change what detection decides (found by the
    // property above): a decimal comma with nothing after it in a whitespace-delimited file,
    // a stray quote, a cut-off last line.
    for text in [&b"0,\t.\r,1 ."[..], b".0\" 1,\r0;", b"0\t0\n0;\t0.\n,0"] {
        let log = read_log(text, &ReadOptions::default()).unwrap();
        let repl = own_values(&log);
        let out = rewrite_columns(text, &log, &repl).unwrap();
        let again = read_log(&out, &log.pinned_options()).unwrap();
        assert_eq!(
            again.rates,
            log.rates,
            "{:?}",
            String::from_utf8_lossy(text)
        );
        assert_eq!(again.time, log.time);
        assert_eq!(again.rate_columns, log.rate_columns);
    }
    // On a plain log the pinned options read what detection reads.
    for name in [
        "semicolon_decimal_comma.csv",
        "quoted.csv",
        "crlf_bom.csv",
        "status_column.csv",
    ] {
        let log = read(name);
        let again = read_log(&fixture(name), &log.pinned_options()).unwrap();
        assert_eq!(again.rates, log.rates, "{name}");
        assert_eq!(again.time, log.time, "{name}");
        assert_eq!(again.header, log.header, "{name}");
        assert_eq!(again.dialect, log.dialect, "{name}");
    }
}

/// A generated table and the text of it in some dialect.
#[derive(Debug, Clone)]
struct Table {
    text: Vec<u8>,
    values: Vec<Vec<f64>>,
    header: Option<Vec<String>>,
    delimiter: Delimiter,
}

fn value() -> impl Strategy<Value = f64> {
    prop_oneof![
        (-1000i32..1000).prop_map(|i| f64::from(i) / 8.0),
        (-1e6f64..1e6),
        finite_f64(),
    ]
}

fn table() -> impl Strategy<Value = Table> {
    (1usize..4, 1usize..12).prop_flat_map(|(ncols, nrows)| {
        (
            prop::collection::vec(prop::collection::vec(value(), ncols), nrows),
            0usize..4,                                    // delimiter
            any::<bool>(),                                // decimal comma wish
            any::<bool>(),                                // header
            any::<bool>(),                                // CRLF
            any::<bool>(),                                // BOM
            prop::collection::vec(0u8..8, nrows * ncols), // cell decoration
            prop::collection::vec(0u8..10, nrows),        // line decoration
        )
            .prop_map(move |(rows, d, dc, header, crlf, bom, cell, line)| {
                let delimiter = [
                    Delimiter::Comma,
                    Delimiter::Semicolon,
                    Delimiter::Tab,
                    Delimiter::Whitespace,
                ][d];
                let sep = [",", ";", "\t", "  "][d];
                let dc = dc && ncols > 1 && delimiter != Delimiter::Comma;
                let eol = if crlf { "\r\n" } else { "\n" };
                let mut text = String::new();
                if bom {
                    text.push('\u{feff}');
                }
                let names: Vec<String> = (0..ncols).map(|i| format!("g{i}")).collect();
                if header {
                    text.push_str(&names.join(sep));
                    text.push_str(eol);
                }
                for (r, row) in rows.iter().enumerate() {
                    match line[r] {
                        0 => text.push_str(&format!("# comment {r}{eol}")),
                        1 => text.push_str(eol),
                        _ => {}
                    }
                    let cells: Vec<String> = row
                        .iter()
                        .enumerate()
                        .map(|(c, &v)| {
                            let mut s = format_number(v).unwrap();
                            if dc {
                                s = s.replace('.', ",");
                            }
                            match cell[r * ncols + c] {
                                0 => format!("\"{s}\""),
                                1 if delimiter != Delimiter::Whitespace => format!(" {s} "),
                                2 => format!("\" {s}\""),
                                _ => s,
                            }
                        })
                        .collect();
                    text.push_str(&cells.join(sep));
                    if line[r] == 2 && ncols > 1 && delimiter != Delimiter::Whitespace {
                        text.push_str(sep);
                    }
                    text.push_str(eol);
                }
                let values = (0..ncols)
                    .map(|c| rows.iter().map(|r| r[c]).collect())
                    .collect();
                Table {
                    text: text.into_bytes(),
                    values,
                    header: header.then_some(names),
                    delimiter,
                }
            })
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn generated_tables_read_back_in_any_chunks(
        t in table(),
        sizes in prop::collection::vec(1usize..20, 1..5),
        scale in -1.0f64..1.0,
    ) {
        let opts = ReadOptions { no_time_column: true, ..Default::default() };
        let text = String::from_utf8_lossy(&t.text).into_owned();
        let log = read_log(&t.text, &opts).map_err(|e| TestCaseError::fail(format!("{e}\n{text}")))?;
        let bits = |v: &[Vec<f64>]| -> Vec<Vec<u64>> {
            v.iter().map(|c| c.iter().map(|x| x.to_bits()).collect()).collect()
        };
        prop_assert_eq!(bits(&log.rates), bits(&t.values), "{}", text);
        if let Some(h) = &t.header {
            prop_assert_eq!(&log.header, h);
        }
        if t.values.len() > 1 {
            prop_assert_eq!(log.dialect.delimiter, t.delimiter);
        }
        prop_assert_eq!(&read_chunked(&t.text, &opts, &sizes).unwrap(), &log);

        let new: Vec<Vec<f64>> = t.values.iter().map(|c| c.iter().map(|x| x * scale).collect()).collect();
        let repl: Vec<(usize, &[f64])> = log.rate_columns.iter().zip(&new).map(|(&c, v)| (c, &v[..])).collect();
        let out = rewrite_columns(&t.text, &log, &repl).unwrap();
        let again = read_log(&out, &opts).map_err(|e| TestCaseError::fail(format!("{e}\n{}", String::from_utf8_lossy(&out))))?;
        prop_assert_eq!(bits(&again.rates), bits(&new));
        assert_only_cells_changed(&t.text, &out, &log, &log.rate_columns);
    }
}

/// Found by `arbitrary_text_never_panics_and_is_chunk_independent` in CI: the only cell with a
/// dot was `0.`, rewritten as `0`, and with the dot gone the cut-off last line `,0` made the
/// new file read with a decimal comma. Rewritten cells keep their decimal separator.
#[test]
fn rewriting_keeps_the_decimal_separator_the_sniffer_decided_on() {
    let text = b"0\t0\n0;\t0.\n,0";
    let log = read_log(text, &ReadOptions::default()).unwrap();
    assert!(!log.dialect.decimal_comma);
    assert_eq!(log.rate_columns, vec![1]);
    let out = rewrite_columns(text, &log, &[(1, &log.rates[0])]).unwrap();
    assert_eq!(out, b"0\t0\n0;\t0.0\n,0");
    let again = read_log(&out, &ReadOptions::default()).unwrap();
    assert_eq!(again, log);

    // Both separators, integers and exponents; a cell without a separator stays without.
    let text = b"time;gx;gy\n0;1,000;2\n1;1,5;3\n";
    let log = read_log(text, &ReadOptions::default()).unwrap();
    let out = rewrite_columns(text, &log, &[(1, &[2.0, 1e-7][..]), (2, &[4.0, 5.0][..])]).unwrap();
    assert_eq!(out, b"time;gx;gy\n0;2,0;4\n1;1,0e-7;5\n");
    let text = b"time,gx\n0,1.000\n1,\"1.5\"\n";
    let log = read_log(text, &ReadOptions::default()).unwrap();
    let out = rewrite_columns(text, &log, &[(1, &[-3.0, 2e22][..])]).unwrap();
    assert_eq!(out, b"time,gx\n0,-3.0\n1,\"2.0e22\"\n");
    let again = read_log(&out, &ReadOptions::default()).unwrap();
    assert_eq!(again.rates, vec![vec![-3.0, 2e22]]);
}

#[test]
fn excel_sep_directive() {
    let text = b"sep=;\ntime;gx\n0;1,5\n1;2\n";
    let log = read_with(text, ReadOptions::default()).unwrap();
    assert_eq!(log.dialect.delimiter, Delimiter::Semicolon);
    assert_eq!(log.dialect.header_line, Some(2));
    assert_eq!(log.rates, vec![vec![1.5, 2.0]]);
    let out = rewrite_columns(text, &log, &[(1, &[3.0, 4.5])]).unwrap();
    assert_eq!(out, b"sep=;\ntime;gx\n0;3,0\n1;4,5\n");
}

/// A random decimal text that `str::parse` reads as a finite f64: the shapes logs hold
/// (`12345.67`, `-0.012345`, `1.5e-3`) and the ones around the reader's fast path's limits
/// (more than 19 digits, beyond 2^53, exponents past ±22, leading zeros).
fn random_decimal(r: &mut Rng) -> String {
    loop {
        let mut t = String::new();
        match r.below(4) {
            0 => t.push('-'),
            1 if r.below(4) == 0 => t.push('+'),
            _ => {}
        }
        let digits = 1 + r.below(24);
        let point = r.below(digits as u64 + 1);
        for k in 0..digits {
            if k == point && k > 0 {
                t.push('.');
            }
            let d = match r.below(4) {
                0 => 9,
                1 => 0,
                _ => r.below(10),
            };
            t.push(char::from(b'0' + d as u8));
        }
        if r.below(3) == 0 {
            t.push(['e', 'E'][r.below(2)]);
            t.push_str(["", "-", "+"][r.below(3)]);
            let top = [10, 30, 400][r.below(3)];
            t.push_str(&r.below(top).to_string());
        }
        if t.parse::<f64>().is_ok_and(f64::is_finite) {
            return t;
        }
    }
}

/// Logs of random decimal texts in every dialect (with padding, quotes and a text column
/// here and there, so both of the reader's row paths are taken): every value is exactly
/// `str::parse::<f64>`'s, whole and in random chunks.
#[test]
fn random_decimal_texts_read_exactly_as_str_parse() {
    let mut r = Rng(0x5eed_cafe_f00d_0001);
    for round in 0..48 {
        let d = round % 4;
        let (delimiter, sep) = [
            (Delimiter::Comma, ","),
            (Delimiter::Semicolon, ";"),
            (Delimiter::Tab, "\t"),
            (Delimiter::Whitespace, " "),
        ][d];
        let dc = delimiter == Delimiter::Semicolon && round % 8 == 1;
        let ncols = 1 + r.below(4);
        let text_col = round % 3 == 0;
        let mut text = String::new();
        let mut names: Vec<String> = (0..ncols).map(|i| format!("g{i}")).collect();
        if text_col {
            names.insert(1.min(ncols), "status".to_string());
        }
        text.push_str(&names.join(sep));
        text.push('\n');
        let mut values = vec![Vec::new(); ncols];
        for _ in 0..400 {
            let mut cells = Vec::new();
            for (c, col) in values.iter_mut().enumerate() {
                let t = random_decimal(&mut r);
                col.push(t.parse::<f64>().unwrap());
                let t = if dc { t.replace('.', ",") } else { t };
                cells.push(match r.below(12) {
                    0 if delimiter == Delimiter::Tab => format!("  {t} "),
                    0 if delimiter != Delimiter::Whitespace => format!("  {t}\t"),
                    1 if delimiter != Delimiter::Whitespace && delimiter != Delimiter::Tab => {
                        format!("\"{t}\"")
                    }
                    2 if delimiter == Delimiter::Whitespace => format!("{t}\t "),
                    _ => t,
                });
                if text_col && c == 0 {
                    cells.push(
                        ["OK", "warn-1.5", "\"a b\"", "x\"y", "1e5x"][r.below(5)].to_string(),
                    );
                }
            }
            text.push_str(&cells.join(sep));
            if r.below(10) == 0 && delimiter != Delimiter::Whitespace {
                text.push_str(sep); // a trailing delimiter
            }
            text.push('\n');
        }
        let opts = ReadOptions {
            delimiter: Some(delimiter),
            decimal_comma: Some(dc),
            has_header: Some(true),
            no_time_column: true,
            columns: (0..ncols)
                .map(|c| ColumnRef::Index(if text_col && c >= 1 { c + 1 } else { c }))
                .collect(),
            ..ReadOptions::default()
        };
        let bytes = text.as_bytes();
        let log = read_log(bytes, &opts).unwrap_or_else(|e| panic!("{e}\n{text}"));
        let bits = |v: &[Vec<f64>]| -> Vec<Vec<u64>> {
            v.iter()
                .map(|c| c.iter().map(|x| x.to_bits()).collect())
                .collect()
        };
        assert_eq!(bits(&log.rates), bits(&values), "round {round}:\n{text}");
        let sizes = [1 + r.below(7), 1 + r.below(300), 1 + r.below(5000)];
        assert_eq!(
            read_chunked(bytes, &opts, &sizes).unwrap(),
            log,
            "round {round}"
        );
    }
}

/// Without a size hint the columns grow by an eighth of their length at a time, not by
/// doubling (a doubling at tens of millions of rows asks a wasm32 module for gigabytes it may
/// not have): the capacity stays within an eighth of the length plus one chunk's room.
#[test]
fn columns_grow_by_an_eighth_not_by_doubling() {
    let rows = 1_500_000;
    // Rows of one width, as a log's are, so that the hint's estimate is close.
    let mut text = String::from("t,gx\n");
    for i in 0..rows {
        text.push_str(&format!("{i:07},{}\n", i % 7));
    }
    let chunk = 1 << 16;
    // Without a hint; with the file's size (reserved once, about 2 % over); with a bogus
    // size (2^40 bytes: at most 2^25 rows are reserved ahead).
    for (hint, most) in [
        (None, rows / 8 + chunk / 2 + 1),
        (Some(text.len() as u64), rows / 25),
        (Some(1u64 << 40), 1 << 25),
    ] {
        let mut r = LogReader::new(ReadOptions::default()).unwrap();
        if let Some(h) = hint {
            r.size_hint(h);
        }
        for c in text.as_bytes().chunks(chunk) {
            r.push(c).unwrap();
        }
        let log = r.finish().unwrap();
        assert_eq!(log.rows, rows);
        for v in log.rates.iter().chain(log.time.iter()) {
            assert_eq!(v.len(), rows);
            let room = v.capacity() - v.len();
            assert!(
                room <= most,
                "hint {hint:?}: capacity {} for {rows} values",
                v.capacity()
            );
        }
    }
}
