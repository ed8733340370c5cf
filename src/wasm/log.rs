//! The text-log reader and writers (`crate::log`) for JS: `LogReader` (incremental), `readLog`,
//! the `ParsedLog` handle with its rewriter, `writeCsv`, `analyseTime`, `formatNumber`.
//!
//! Reading errors are JS `Error`s whose message is the Rust one ("line 12, column 3: ...") and
//! which also carry `line` and `column` (1-based; column 0 = the whole line) as properties,
//! so that the CLI and the page can point at the first bad row.

use super::convert::{describe, f64_array, f64_vec, get, js_err, options, set, strings, to_js};
use crate::log::{self, ColumnRef, Delimiter, Log, ReadOptions, Sampling};
use crate::Error;
use js_sys::{Array, Object, Uint8Array};
use serde::{Deserialize, Serialize};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

type LogResult<T> = Result<T, JsValue>;

/// A kernel error as a JS `Error`; parse errors get `line` and `column` properties.
fn log_err(e: Error) -> JsValue {
    let err = js_sys::Error::new(&e.to_string());
    if let Error::Parse { line, column, .. } = &e {
        let _ = js_sys::Reflect::set(&err, &"line".into(), &JsValue::from(*line as f64));
        let _ = js_sys::Reflect::set(&err, &"column".into(), &JsValue::from(*column as f64));
    }
    err.into()
}

fn js_error(msg: &str) -> JsValue {
    js_sys::Error::new(msg).into()
}

fn from_js_err(e: JsError) -> JsValue {
    e.into()
}

/// A column by 0-based index or by header name.
#[derive(Debug, Deserialize)]
#[serde(untagged)]
enum JsColumn {
    Index(usize),
    Name(String),
}

impl From<JsColumn> for ColumnRef {
    fn from(c: JsColumn) -> ColumnRef {
        match c {
            JsColumn::Index(i) => ColumnRef::Index(i),
            JsColumn::Name(s) => ColumnRef::parse(&s),
        }
    }
}

/// Options of `readLog` / `new LogReader` (camelCase mirror of `crate::log::ReadOptions`).
#[derive(Debug, Default, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct JsReadOptions {
    delimiter: Option<String>,
    has_header: Option<bool>,
    time_column: Option<JsColumn>,
    no_time_column: Option<bool>,
    columns: Option<Vec<JsColumn>>,
    decimal_comma: Option<bool>,
}

fn read_options(v: JsValue, func: &str) -> LogResult<ReadOptions> {
    let o: JsReadOptions = options(v, func).map_err(from_js_err)?;
    Ok(ReadOptions {
        delimiter: match o.delimiter {
            Some(d) => Some(Delimiter::from_name(&d).map_err(log_err)?),
            None => None,
        },
        has_header: o.has_header,
        time_column: o.time_column.map(Into::into),
        no_time_column: o.no_time_column.unwrap_or(false),
        columns: o
            .columns
            .unwrap_or_default()
            .into_iter()
            .map(Into::into)
            .collect(),
        decimal_comma: o.decimal_comma,
    })
}

/// `Sampling` with the JS names.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct JsSampling {
    sample_rate: f64,
    interval: f64,
    samples: usize,
    duration: f64,
    irregular: usize,
    gaps: usize,
    largest_gap: f64,
    non_monotonic: usize,
}

impl From<Sampling> for JsSampling {
    fn from(s: Sampling) -> Self {
        JsSampling {
            sample_rate: s.sample_rate,
            interval: s.interval,
            samples: s.samples,
            duration: s.duration,
            irregular: s.irregular,
            gaps: s.gaps,
            largest_gap: s.largest_gap,
            non_monotonic: s.non_monotonic,
        }
    }
}

/// The bytes of a JS `Uint8Array` (or `ArrayBuffer`, or Node `Buffer`).
fn bytes(v: &JsValue, what: &str) -> LogResult<Vec<u8>> {
    // `instanceof` below runs a Proxy's getPrototypeOf trap; a trap that throws would unwind
    // through this frame and leave a LogReader borrowed for good ("recursive use of an
    // object"). Probe with the catching Reflect first so that such a value is a plain error.
    if v.is_object() && js_sys::Reflect::get_prototype_of(v).is_err() {
        return Err(js_error(&format!(
            "{what} must be a Uint8Array (or ArrayBuffer) of the file's bytes, got an object that cannot be inspected"
        )));
    }
    if let Some(a) = v.dyn_ref::<Uint8Array>() {
        return Ok(a.to_vec());
    }
    if let Some(b) = v.dyn_ref::<js_sys::ArrayBuffer>() {
        // `new Uint8Array` throws on a detached (transferred) buffer, and a throw from there
        // would unwind through this frame (see above): check first.
        if js_sys::Reflect::get(v, &JsValue::from_str("detached")).ok() == Some(JsValue::TRUE) {
            return Err(js_error(&format!(
                "{what} is a detached ArrayBuffer (it was transferred): pass the bytes again"
            )));
        }
        if b.byte_length() == 0 {
            return Ok(Vec::new());
        }
        return Ok(Uint8Array::new(v).to_vec());
    }
    Err(js_error(&format!(
        "{what} must be a Uint8Array (or ArrayBuffer) of the file's bytes, got {}",
        describe(v)
    )))
}

/// An incremental log reader: `push` chunks of the file (any boundaries), then `finish`.
#[wasm_bindgen(js_name = LogReader)]
pub struct JsLogReader {
    inner: Option<log::LogReader>,
}

#[wasm_bindgen(js_class = LogReader)]
impl JsLogReader {
    /// A reader with the given read options (all detected by default).
    #[wasm_bindgen(constructor)]
    pub fn new(opts: JsValue) -> LogResult<JsLogReader> {
        let o = read_options(opts, "LogReader")?;
        Ok(JsLogReader {
            inner: Some(log::LogReader::new(o).map_err(log_err)?),
        })
    }

    fn reader(&mut self) -> LogResult<&mut log::LogReader> {
        self.inner
            .as_mut()
            .ok_or_else(|| js_error("this LogReader has finished; make a new one"))
    }

    /// Tells the reader the file's size in bytes so that it reserves the columns once.
    #[wasm_bindgen(js_name = sizeHint)]
    pub fn size_hint(&mut self, total_bytes: f64) -> LogResult<()> {
        if total_bytes.is_finite() && total_bytes >= 0.0 {
            self.reader()?.size_hint(total_bytes as u64);
        }
        Ok(())
    }

    /// Feeds the next chunk of the file (a `Uint8Array`).
    pub fn push(&mut self, chunk: JsValue) -> LogResult<()> {
        let b = bytes(&chunk, "the chunk")?;
        self.reader()?.push(&b).map_err(log_err)
    }

    /// Bytes pushed so far.
    #[wasm_bindgen(getter, js_name = bytesRead)]
    pub fn bytes_read(&self) -> f64 {
        self.inner.as_ref().map_or(0.0, |r| r.bytes_read() as f64)
    }

    /// Data rows parsed so far.
    #[wasm_bindgen(getter, js_name = rowsRead)]
    pub fn rows_read(&self) -> f64 {
        self.inner.as_ref().map_or(0.0, |r| r.rows_read() as f64)
    }

    /// Ends the file and returns the parsed log. The reader cannot be used afterwards.
    pub fn finish(&mut self) -> LogResult<ParsedLog> {
        let r = self
            .inner
            .take()
            .ok_or_else(|| js_error("this LogReader has finished already"))?;
        Ok(ParsedLog {
            log: r.finish().map_err(log_err)?,
            dropped: false,
        })
    }
}

/// Reads a whole log from its bytes.
#[wasm_bindgen(js_name = readLog)]
pub fn read_log(data: JsValue, opts: JsValue) -> LogResult<ParsedLog> {
    let o = read_options(opts, "readLog")?;
    let b = bytes(&data, "the log")?;
    Ok(ParsedLog {
        log: log::read_log(&b, &o).map_err(log_err)?,
        dropped: false,
    })
}

/// A parsed log, held in WebAssembly memory. Array getters copy on every call.
#[wasm_bindgen]
pub struct ParsedLog {
    log: Log,
    /// The values were freed (`dropValues`).
    dropped: bool,
}

#[wasm_bindgen]
impl ParsedLog {
    /// Column names (the header's, or `col0`, `col1`, … without one).
    #[wasm_bindgen(getter)]
    pub fn header(&self) -> Array {
        strings(&self.log.header)
    }

    /// Index of the time column in `header`, `undefined` without one.
    #[wasm_bindgen(getter, js_name = timeColumn)]
    pub fn time_column(&self) -> Option<u32> {
        self.log.time_column.map(|c| c as u32)
    }

    /// Seconds per unit of the time column (from its name: `time_ms` → 0.001), else 1.
    #[wasm_bindgen(getter, js_name = timeScale)]
    pub fn time_scale(&self) -> f64 {
        self.log.time_scale
    }

    /// Indices in `header` of the rate columns, in the order asked for.
    #[wasm_bindgen(getter, js_name = rateColumns)]
    pub fn rate_columns(&self) -> Array {
        self.log
            .rate_columns
            .iter()
            .map(|&c| JsValue::from(c as f64))
            .collect()
    }

    /// Number of data rows.
    #[wasm_bindgen(getter)]
    pub fn rows(&self) -> f64 {
        self.log.rows as f64
    }

    /// 1-based line of the first data row.
    #[wasm_bindgen(getter, js_name = dataStartLine)]
    pub fn data_start_line(&self) -> f64 {
        self.log.data_start_line as f64
    }

    /// What the reader noticed (columns not read, a dropped incomplete last line, ...).
    #[wasm_bindgen(getter)]
    pub fn warnings(&self) -> Array {
        strings(&self.log.warnings)
    }

    /// How the file was read: `{ delimiter, hasHeader, headerInComment, headerLine,
    /// decimalComma, lineEnding, bom, fields }`.
    #[wasm_bindgen(getter)]
    pub fn dialect(&self) -> Result<JsValue, JsError> {
        let d = &self.log.dialect;
        let obj = Object::new();
        set(&obj, "delimiter", &d.delimiter.name().into())?;
        set(&obj, "hasHeader", &d.has_header.into())?;
        set(&obj, "headerInComment", &d.header_in_comment.into())?;
        set(
            &obj,
            "headerLine",
            &d.header_line.map_or(JsValue::NULL, |l| (l as f64).into()),
        )?;
        set(&obj, "decimalComma", &d.decimal_comma.into())?;
        let ending = to_js(&d.line_ending)?;
        set(&obj, "lineEnding", &ending)?;
        set(&obj, "bom", &d.bom.into())?;
        set(&obj, "fields", &(d.fields as f64).into())?;
        Ok(obj.into())
    }

    /// Frees the time and rate values in WebAssembly memory, keeping the rest (header, rows,
    /// dialect, warnings): what `rewriter` and `rewrite` need. For long logs, once the values
    /// have been copied out, so that the module's memory serves the next calls. `timeValues`,
    /// `rateValues` and `sampling` throw afterwards.
    #[wasm_bindgen(js_name = dropValues)]
    pub fn drop_values(&mut self) {
        self.log.time = self.log.time.as_ref().map(|_| Vec::new());
        self.log.rates = Vec::new();
        self.dropped = true;
    }

    fn values_kept(&self) -> Result<(), JsError> {
        if self.dropped {
            return Err(JsError::new(
                "this log's values were freed (dropValues): read the log again for them",
            ));
        }
        Ok(())
    }

    /// The time column's values as written (× `timeScale` for seconds), `undefined` without one.
    #[wasm_bindgen(js_name = timeValues)]
    pub fn time_values(&self) -> Result<Option<js_sys::Float64Array>, JsError> {
        self.values_kept()?;
        Ok(self.log.time.as_deref().map(f64_array))
    }

    /// The values of rate column k (k indexes `rateColumns`).
    #[wasm_bindgen(js_name = rateValues)]
    pub fn rate_values(&self, k: u32) -> Result<js_sys::Float64Array, JsError> {
        self.values_kept()?;
        self.log
            .rates
            .get(k as usize)
            .map(|r| f64_array(r))
            .ok_or_else(|| {
                JsError::new(&format!(
                    "rate column {k} does not exist: the log has {} rate columns",
                    self.log.rates.len()
                ))
            })
    }

    /// Sampling of the time column in seconds, `null` without a time column.
    pub fn sampling(&self) -> LogResult<JsValue> {
        self.values_kept().map_err(JsValue::from)?;
        match self.log.sampling().map_err(log_err)? {
            None => Ok(JsValue::NULL),
            Some(s) => to_js(&JsSampling::from(s)).map_err(from_js_err),
        }
    }

    /// `readLog` options that read a file of this layout as this log was read (see
    /// `Log::pinned_options`): `{ delimiter, decimalComma, columns, hasHeader?, timeColumn? |
    /// noTimeColumn }`, columns by index.
    #[wasm_bindgen(js_name = pinnedOptions)]
    pub fn pinned_options(&self) -> LogResult<JsValue> {
        let p = self.log.pinned_options();
        let index = |c: &ColumnRef| match c {
            ColumnRef::Index(i) => JsValue::from(*i as f64),
            ColumnRef::Name(n) => JsValue::from(n.as_str()),
        };
        let obj = Object::new();
        if let Some(d) = p.delimiter {
            set(&obj, "delimiter", &d.name().into())?;
        }
        if let Some(dc) = p.decimal_comma {
            set(&obj, "decimalComma", &dc.into())?;
        }
        if let Some(h) = p.has_header {
            set(&obj, "hasHeader", &h.into())?;
        }
        if let Some(t) = &p.time_column {
            set(&obj, "timeColumn", &index(t))?;
        }
        if p.no_time_column {
            set(&obj, "noTimeColumn", &true.into())?;
        }
        let columns: Array = p.columns.iter().map(index).collect();
        set(&obj, "columns", &columns)?;
        Ok(obj.into())
    }

    /// The original file with the numbers of some columns replaced, everything else byte for
    /// byte: `replacements` is an array of `{ column, values }` (column indexes `header`).
    pub fn rewrite(&self, original: JsValue, replacements: JsValue) -> LogResult<Uint8Array> {
        let original = bytes(&original, "the original file")?;
        let list = replacement_list(&replacements)?;
        let refs: Vec<(usize, &[f64])> = list.iter().map(|(c, v)| (*c, v.as_slice())).collect();
        let out = log::rewrite_columns(&original, &self.log, &refs).map_err(log_err)?;
        Ok(Uint8Array::from(&out[..]))
    }

    /// [`ParsedLog::rewrite`] in pieces: a rewriter that takes the original in chunks and
    /// returns the rewritten bytes of each as its lines complete, so that neither the whole
    /// original nor the whole output is ever in WebAssembly memory.
    pub fn rewriter(&self, replacements: JsValue) -> LogResult<JsLogRewriter> {
        let list = replacement_list(&replacements)?;
        Ok(JsLogRewriter {
            inner: Some(log::LogRewriter::from_owned(&self.log, list).map_err(log_err)?),
            out: Vec::new(),
        })
    }
}

/// The incremental rewriter of [`ParsedLog::rewriter`]: `push` the original's chunks (any
/// boundaries), then `finish`; each returns the bytes that are complete.
#[wasm_bindgen(js_name = LogRewriter)]
pub struct JsLogRewriter {
    inner: Option<log::LogRewriter<Vec<f64>>>,
    /// The output of one call, reused.
    out: Vec<u8>,
}

#[wasm_bindgen(js_class = LogRewriter)]
impl JsLogRewriter {
    /// Feeds the next chunk of the original; returns the rewritten lines it completed. After
    /// an error the rewriter cannot be used.
    pub fn push(&mut self, chunk: JsValue) -> LogResult<Uint8Array> {
        let b = bytes(&chunk, "the chunk")?;
        let w = self
            .inner
            .as_mut()
            .ok_or_else(|| js_error("this LogRewriter has finished or failed; make a new one"))?;
        self.out.clear();
        if let Err(e) = w.push(&b, &mut self.out) {
            self.inner = None;
            return Err(log_err(e));
        }
        Ok(Uint8Array::from(&self.out[..]))
    }

    /// Ends the original; returns the rest. Throws when the original has fewer data rows than
    /// the log. The rewriter cannot be used afterwards.
    pub fn finish(&mut self) -> LogResult<Uint8Array> {
        let w = self
            .inner
            .take()
            .ok_or_else(|| js_error("this LogRewriter has finished or failed; make a new one"))?;
        self.out.clear();
        w.finish(&mut self.out).map_err(log_err)?;
        let out = Uint8Array::from(&self.out[..]);
        self.out = Vec::new();
        Ok(out)
    }
}

fn replacement_list(v: &JsValue) -> LogResult<Vec<(usize, Vec<f64>)>> {
    if !Array::is_array(v) {
        return Err(js_error(&format!(
            "replacements must be an array of {{ column, values }}, got {}",
            describe(v)
        )));
    }
    let mut out = Vec::new();
    for (i, item) in v.unchecked_ref::<Array>().iter().enumerate() {
        let col = get(&item, "column").as_f64();
        let col = match col {
            Some(c) if c >= 0.0 && c.fract() == 0.0 && c < u32::MAX as f64 => c as usize,
            _ => {
                return Err(js_error(&format!(
                    "replacements[{i}].column must be a column index (an integer ≥ 0)"
                )))
            }
        };
        let values = f64_vec(&get(&item, "values"), &format!("replacements[{i}].values"))
            .map_err(from_js_err)?;
        out.push((col, values));
    }
    Ok(out)
}

/// A plain CSV (header row, shortest round-trip numbers, `\n` line ends) as bytes.
#[wasm_bindgen(js_name = writeCsv)]
pub fn write_csv(header: JsValue, columns: JsValue) -> LogResult<Uint8Array> {
    if !Array::is_array(&header) {
        return Err(js_error(&format!(
            "header must be an array of names, got {}",
            describe(&header)
        )));
    }
    let names: Vec<String> = header
        .unchecked_ref::<Array>()
        .iter()
        .enumerate()
        .map(|(i, n)| {
            n.as_string().ok_or_else(|| {
                js_error(&format!(
                    "header[{i}] must be a string, got {}",
                    describe(&n)
                ))
            })
        })
        .collect::<LogResult<_>>()?;
    if !Array::is_array(&columns) {
        return Err(js_error(&format!(
            "columns must be an array of Float64Array, got {}",
            describe(&columns)
        )));
    }
    let cols: Vec<Vec<f64>> = columns
        .unchecked_ref::<Array>()
        .iter()
        .enumerate()
        .map(|(i, c)| f64_vec(&c, &format!("columns[{i}]")).map_err(from_js_err))
        .collect::<LogResult<_>>()?;
    let refs: Vec<&[f64]> = cols.iter().map(Vec::as_slice).collect();
    let out = log::write_csv(&names, &refs).map_err(log_err)?;
    Ok(Uint8Array::from(&out[..]))
}

/// Sampling of a time column in seconds: rate, median interval, irregular intervals, gaps.
#[wasm_bindgen(js_name = analyseTime)]
pub fn analyse_time(time: JsValue) -> Result<JsValue, JsError> {
    let t = f64_vec(&time, "time")?;
    let s = log::analyse_time(&t).map_err(js_err)?;
    to_js(&JsSampling::from(s))
}

/// The shortest text that reads back as the same f64 (as the writers write numbers).
#[wasm_bindgen(js_name = formatNumber)]
pub fn format_number(x: f64) -> Result<String, JsError> {
    log::format_number(x).ok_or_else(|| {
        JsError::new(&format!(
            "{x} is not finite: only finite numbers are written"
        ))
    })
}
