//! Conversions at the JS boundary: signals in, typed arrays and plain objects out, options.

use js_sys::{Array, ArrayBuffer, Float64Array, Object, Reflect};
use serde::de::DeserializeOwned;
use serde::Serialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The result type of every binding: an error becomes a thrown JS `Error`.
pub(crate) type WasmResult<T> = Result<T, JsError>;

/// The longest signal a call accepts, 2^28 samples (about 74 h at 1 kHz; its copy alone is
/// 2 GiB). Within it, each call first makes sure the WebAssembly memory can hold everything the
/// call will allocate ([`reserve_heap`]), so that reaching the 4 GiB a wasm32 module can
/// address is a thrown `Error`, never an abort inside the allocator.
pub(crate) const MAX_SAMPLES: usize = 1 << 28;

/// Fixed allowance of [`reserve_heap`] beyond the per-sample bytes (plans, tables, results).
const HEAP_SLACK: usize = 1 << 20;

/// Makes sure `n · bytes_per_sample` bytes (plus a small fixed allowance) can be allocated in
/// the WebAssembly memory, by allocating them once and freeing them: the allocator keeps the
/// freed block (wasm memory never shrinks) and the call's own allocations then come out of it.
///
/// # Errors
/// A readable `Error` naming `what`, the size and the 4 GiB ceiling when the memory cannot
/// grow that far.
pub(crate) fn reserve_heap(n: usize, bytes_per_sample: usize, what: &str) -> WasmResult<()> {
    let bytes = n
        .checked_mul(bytes_per_sample)
        .and_then(|b| b.checked_add(HEAP_SLACK));
    let mut probe: Vec<u8> = Vec::new();
    match bytes.map(|b| probe.try_reserve_exact(b)) {
        Some(Ok(())) => Ok(()),
        _ => {
            let mib = |b: f64| b / (1u64 << 20) as f64;
            let need = mib(n as f64 * bytes_per_sample as f64);
            let now = mib((core::arch::wasm32::memory_size(0) as f64) * 65536.0);
            Err(JsError::new(&format!(
                "{what} has {n} samples, which need about {need:.0} MiB of WebAssembly memory with these options; the module cannot get that much (a wasm32 module addresses at most 4096 MiB, and {now:.0} MiB are in use or reserved now): split the log into shorter pieces"
            )))
        }
    }
}

/// A kernel error as a JS `Error` with the Rust message.
pub(crate) fn js_err(e: crate::Error) -> JsError {
    JsError::new(&e.to_string())
}

/// What a JS value is, for error messages: "a string", "null", "an object", ...
pub(crate) fn describe(v: &JsValue) -> String {
    if v.is_undefined() {
        return "undefined".into();
    }
    if v.is_null() {
        return "null".into();
    }
    if Array::is_array(v) {
        return "an Array".into();
    }
    if ArrayBuffer::is_view(v) {
        return format!("a {}", tag(v).unwrap_or_else(|| "typed array".into()));
    }
    match v.js_typeof().as_string().as_deref() {
        Some("string") => "a string".into(),
        Some("number") => "a number".into(),
        Some("boolean") => "a boolean".into(),
        Some("bigint") => "a bigint".into(),
        Some("function") => "a function".into(),
        Some("symbol") => "a symbol".into(),
        _ => "an object".into(),
    }
}

/// `v[Symbol.toStringTag]` ("Float64Array", "DataView", ...), which works across realms.
fn tag(v: &JsValue) -> Option<String> {
    Reflect::get(v, &js_sys::Symbol::to_string_tag())
        .ok()
        .and_then(|t| t.as_string())
}

/// Reads a signal: a `Float64Array`, another numeric typed array (converted to f64), or an
/// Array of numbers. `what` names the argument in messages ("signal", "details[2]").
///
/// Finiteness is left to the kernels, which report the index of the first NaN.
///
/// # Errors
/// When `v` is none of these, when an Array element is not a number, or when it is longer
/// than [`MAX_SAMPLES`].
pub(crate) fn f64_vec(v: &JsValue, what: &str) -> WasmResult<Vec<f64>> {
    f64_vec_for(v, what, 8)
}

/// [`f64_vec`] for a call that will use `bytes_per_sample` bytes of wasm memory per sample in
/// all (the copy's 8 included; see [`reserve_heap`]).
///
/// # Errors
/// As [`f64_vec`] and [`reserve_heap`].
pub(crate) fn f64_vec_for(
    v: &JsValue,
    what: &str,
    bytes_per_sample: usize,
) -> WasmResult<Vec<f64>> {
    let budget = |n: usize| -> WasmResult<Vec<f64>> {
        check_len(n, what)?;
        reserve_heap(n, bytes_per_sample.max(8), what)?;
        let mut out = Vec::new();
        out.try_reserve_exact(n)
            .map_err(|_| JsError::new(&format!("{what} has {n} samples: out of WebAssembly memory for its copy (split the log into shorter pieces)")))?;
        Ok(out)
    };
    let out = if ArrayBuffer::is_view(v) {
        match tag(v).as_deref() {
            Some("Float64Array") => {
                let a = v.unchecked_ref::<Float64Array>();
                let n = a.length() as usize;
                let mut out = budget(n)?;
                // Straight into the spare capacity: no pass to zero it first.
                let filled = a.copy_to_uninit(&mut out.spare_capacity_mut()[..n]).len();
                // SAFETY: copy_to_uninit initialised the first n values (it returns them).
                unsafe { out.set_len(filled) };
                out
            }
            Some(
                "Float32Array" | "Int8Array" | "Uint8Array" | "Uint8ClampedArray" | "Int16Array"
                | "Uint16Array" | "Int32Array" | "Uint32Array",
            ) => {
                // A view of a detached buffer has length 0, and `new Float64Array` would throw.
                let n = Reflect::get(v, &JsValue::from_str("length"))
                    .ok()
                    .and_then(|l| l.as_f64())
                    .unwrap_or(0.0) as usize;
                if n == 0 {
                    return Ok(Vec::new());
                }
                let mut out = budget(n)?;
                let a = Float64Array::new(v);
                out.resize(a.length() as usize, 0.0);
                a.copy_to(&mut out);
                out
            }
            _ => {
                return Err(JsError::new(&format!(
                    "{what} must be a Float64Array or an array of numbers, got {}",
                    describe(v)
                )))
            }
        }
    } else if Array::is_array(v) {
        let a = v.unchecked_ref::<Array>();
        let n = a.length() as usize;
        let mut out = budget(n)?;
        for i in 0..a.length() {
            let x = a.get(i);
            match x.as_f64() {
                Some(f) => out.push(f),
                None => {
                    return Err(JsError::new(&format!(
                        "{what}[{i}] must be a number, got {}",
                        describe(&x)
                    )))
                }
            }
        }
        out
    } else {
        return Err(JsError::new(&format!(
            "{what} must be a Float64Array or an array of numbers, got {}",
            describe(v)
        )));
    };
    Ok(out)
}

fn check_len(n: usize, what: &str) -> WasmResult<()> {
    if n > MAX_SAMPLES {
        return Err(JsError::new(&format!(
            "{what} has {n} samples; at most {MAX_SAMPLES} (2^28) are accepted per call: split the log"
        )));
    }
    Ok(())
}

/// A `Float64Array` copy of `v`.
pub(crate) fn f64_array(v: &[f64]) -> Float64Array {
    Float64Array::from(v)
}

/// The `out` key of an options object (`undefined` when absent or when the options are not an
/// object, which [`options`] then reports).
pub(crate) fn out_option(opts: &JsValue) -> JsValue {
    if !opts.is_object() {
        return JsValue::UNDEFINED;
    }
    Reflect::get(opts, &JsValue::from_str("out")).unwrap_or(JsValue::UNDEFINED)
}

/// `out` checked as the array a result of `n` samples is written into: a `Float64Array` of
/// length n. `None` when `out` is undefined.
///
/// # Errors
/// Anything else, named in the message (`func`'s options).
pub(crate) fn out_array(out: &JsValue, n: usize, func: &str) -> WasmResult<Option<Float64Array>> {
    if out.is_undefined() {
        return Ok(None);
    }
    let what = if tag(out).as_deref() == Some("Float64Array") {
        let a = out.unchecked_ref::<Float64Array>();
        if a.length() as usize == n {
            return Ok(Some(a.clone()));
        }
        format!("a Float64Array of {} values", a.length())
    } else {
        describe(out)
    };
    Err(JsError::new(&format!(
        "invalid options for {func}: out must be a Float64Array of the signal's length ({n}), got {what}"
    )))
}

/// Reads an options object into `T` (a camelCase struct with `deny_unknown_fields`).
/// `undefined` and `null` give `T::default()`. Messages name the offending key:
/// `invalid options for wavedec: level: invalid type: string "5", expected usize`.
///
/// # Errors
/// When `v` is not a plain object, has an unknown key, or a value of the wrong type.
pub(crate) fn options<T: DeserializeOwned + Default>(v: JsValue, func: &str) -> WasmResult<T> {
    if v.is_undefined() || v.is_null() {
        return Ok(T::default());
    }
    if !v.is_object() || Array::is_array(&v) || ArrayBuffer::is_view(&v) {
        return Err(JsError::new(&format!(
            "the options of {func} must be an object, got {}",
            describe(&v)
        )));
    }
    record(v, &format!("options for {func}"))
}

/// Reads a required object argument (no default) into `T`.
///
/// # Errors
/// As [`options`], and when `v` is `undefined` or `null`.
pub(crate) fn record<T: DeserializeOwned>(v: JsValue, what: &str) -> WasmResult<T> {
    if !v.is_object() || Array::is_array(&v) || ArrayBuffer::is_view(&v) {
        return Err(JsError::new(&format!(
            "{what} must be an object, got {}",
            describe(&v)
        )));
    }
    check_keys::<T>(&v, what)?;
    let de = serde_wasm_bindgen::Deserializer::from(v);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let full = e.into_inner().to_string();
        // serde-wasm-bindgen's messages are JS errors' toString(): drop the "Error: ".
        let inner = full
            .strip_prefix("Error: ")
            .or_else(|| full.strip_prefix("TypeError: "))
            .unwrap_or(&full);
        // A sequence read from a non-array surfaces as a JS TypeError from serde-wasm-bindgen.
        let inner = if inner.contains("called on non-object") || inner.contains("is not iterable") {
            "invalid type: expected an array"
        } else {
            inner
        };
        let inner = inner
            .replace("expected usize", "expected a non-negative integer")
            .replace("expected u64", "expected a non-negative integer");
        if path == "." || path.is_empty() {
            JsError::new(&format!("invalid {what}: {inner}"))
        } else {
            JsError::new(&format!("invalid {what}: {path}: {inner}"))
        }
    })
}

/// Rejects keys of `v` that are not fields of `T`. serde-wasm-bindgen reads structs by
/// looking up the known field names only, so `deny_unknown_fields` alone never fires
/// (serde-wasm-bindgen issue 39); the names come from `T`'s own `Deserialize`.
fn check_keys<T: DeserializeOwned>(v: &JsValue, what: &str) -> WasmResult<()> {
    let fields = probe::struct_fields::<T>();
    let obj = v.unchecked_ref::<Object>();
    for key in Object::keys(obj).iter() {
        let key = key.as_string().unwrap_or_default();
        if !fields.contains(&key.as_str()) {
            let mut valid: Vec<&str> = fields.to_vec();
            valid.sort_unstable();
            return Err(JsError::new(&format!(
                "invalid {what}: unknown key '{key}'; valid keys are: {}",
                valid.join(", ")
            )));
        }
    }
    Ok(())
}

mod probe {
    //! Finds a struct's field names by letting its `Deserialize` ask for them.
    use serde::de::{self, DeserializeOwned, Deserializer, Visitor};
    use std::cell::Cell;

    struct Probe<'a>(&'a Cell<&'static [&'static str]>);

    impl<'de> Deserializer<'de> for Probe<'_> {
        type Error = de::value::Error;
        fn deserialize_any<V: Visitor<'de>>(self, _: V) -> Result<V::Value, Self::Error> {
            Err(de::Error::custom("not a struct"))
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            _name: &'static str,
            fields: &'static [&'static str],
            _: V,
        ) -> Result<V::Value, Self::Error> {
            self.0.set(fields);
            Err(de::Error::custom("probed"))
        }
        serde::forward_to_deserialize_any! {
            bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes
            byte_buf option unit unit_struct newtype_struct seq tuple tuple_struct map enum
            identifier ignored_any
        }
    }

    /// The (renamed) field names of struct `T`; empty for anything else.
    pub(super) fn struct_fields<T: DeserializeOwned>() -> &'static [&'static str] {
        let cell = Cell::new(&[][..]);
        let _ = T::deserialize(Probe(&cell));
        cell.get()
    }
}

/// Serializes a result struct into a plain JS object: numbers (never BigInt), `null` for
/// `None`, objects for maps.
pub(crate) fn to_js<T: Serialize>(v: &T) -> WasmResult<JsValue> {
    let ser = serde_wasm_bindgen::Serializer::new()
        .serialize_missing_as_null(true)
        .serialize_maps_as_objects(true)
        .serialize_large_number_types_as_bigints(false);
    v.serialize(&ser)
        .map_err(|e| JsError::new(&format!("internal error while returning a result: {e}")))
}

/// `obj[key] = value`.
pub(crate) fn set(obj: &Object, key: &str, value: &JsValue) -> WasmResult<()> {
    Reflect::set(obj, &JsValue::from_str(key), value)
        .map(|_| ())
        .map_err(|_| JsError::new(&format!("internal error: cannot set '{key}'")))
}

/// `obj[key]`, `undefined` when absent.
pub(crate) fn get(obj: &JsValue, key: &str) -> JsValue {
    Reflect::get(obj, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

/// A JS array of strings.
pub(crate) fn strings<S: AsRef<str>>(items: &[S]) -> Array {
    items
        .iter()
        .map(|s| JsValue::from_str(s.as_ref()))
        .collect()
}
