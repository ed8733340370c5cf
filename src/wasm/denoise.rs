//! `estimateNoise` and `denoise`: the 1/f + white fit and the seed's thresholding pipeline.

use super::allan::{arw_term, rate_unit, sample_rate as sample_rate_opt};
use super::convert::{
    f64_array, f64_vec_for, js_err, options, out_array, out_option, set, strings, to_js, WasmResult,
};
use super::transform::{DEFAULT_LEVEL, DEFAULT_WAVELET};
use crate::allan::RateUnit;
use crate::denoise::{
    denoise_owned, estimate_owned, DenoiseOptions, Detrend, Estimate, EstimateOptions, Mode,
    NoiseLevel, Preset, Transform, WienerOptions,
};
use crate::noise::{FitOptions, Method};
use crate::threshold::{Rule, ThresholdFn};
use js_sys::Object;
use serde::Deserialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Options of `estimateNoise` (JS names; defaults are the Rust `EstimateOptions::default()`).
#[derive(Debug, Default, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct EstimateOpts {
    wavelet: Option<String>,
    level: Option<usize>,
    scales: Option<Vec<usize>>,
    method: Option<String>,
    max_iterations: Option<usize>,
    tolerance: Option<f64>,
    detrend: Option<String>,
    robust: Option<bool>,
    transform: Option<String>,
    mode: Option<String>,
    noise_level: Option<String>,
    sample_rate: Option<f64>,
    unit: Option<String>,
}

/// Options of `denoise`: those of `estimateNoise` and the threshold function and rule.
/// (Listed again rather than flattened: serde's `flatten` defeats `deny_unknown_fields`.)
#[derive(Debug, Default, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct DenoiseOpts {
    wavelet: Option<String>,
    level: Option<usize>,
    scales: Option<Vec<usize>>,
    method: Option<String>,
    max_iterations: Option<usize>,
    tolerance: Option<f64>,
    detrend: Option<String>,
    robust: Option<bool>,
    transform: Option<String>,
    mode: Option<String>,
    noise_level: Option<String>,
    threshold: Option<String>,
    rule: Option<String>,
    /// `rule: 'wiener'`: the pilot's rule and the stage-2 wavelet (`WienerOptions`).
    wiener_pilot: Option<String>,
    wiener_wavelet: Option<String>,
    preset: Option<String>,
    sample_rate: Option<f64>,
    unit: Option<String>,
    /// The array the signal is written into; read as a JS value by [`denoise`] itself
    /// ([`out_option`]), here only so that the key is known.
    #[allow(dead_code)]
    out: Option<serde::de::IgnoredAny>,
}

/// `Some(parsed)` when the option was given, else the base value.
fn pick<T>(given: Option<String>, base: T, parse: fn(&str) -> crate::Result<T>) -> WasmResult<T> {
    match given {
        Some(s) => parse(&s).map_err(js_err),
        None => Ok(base),
    }
}

impl EstimateOpts {
    /// Options given explicitly override `base` (the defaults, or a preset's options).
    fn into_rust_over(self, base: EstimateOptions) -> WasmResult<EstimateOptions> {
        let fd = base.fit.clone();
        Ok(EstimateOptions {
            wavelet: self.wavelet.unwrap_or(base.wavelet),
            level: self.level.unwrap_or(base.level),
            scales: self.scales.or(base.scales),
            fit: FitOptions {
                method: pick(self.method, fd.method, Method::from_name)?,
                max_iterations: self.max_iterations.unwrap_or(fd.max_iterations),
                tolerance: self.tolerance.unwrap_or(fd.tolerance),
            },
            detrend: pick(self.detrend, base.detrend, Detrend::from_name)?,
            robust: self.robust.unwrap_or(base.robust),
            transform: pick(self.transform, base.transform, Transform::from_name)?,
            mode: pick(self.mode, base.mode, Mode::from_name)?,
            noise_level: pick(self.noise_level, base.noise_level, NoiseLevel::from_name)?,
        })
    }

    fn into_rust(self) -> WasmResult<EstimateOptions> {
        let base = EstimateOptions {
            wavelet: DEFAULT_WAVELET.into(),
            level: DEFAULT_LEVEL,
            ..EstimateOptions::default()
        };
        self.into_rust_over(base)
    }
}

impl DenoiseOpts {
    fn into_rust(self) -> WasmResult<DenoiseOptions> {
        let base = match &self.preset {
            Some(p) => Preset::from_name(p).map_err(js_err)?.options(),
            None => {
                let mut d = DenoiseOptions::default();
                d.estimate.wavelet = DEFAULT_WAVELET.into();
                d.estimate.level = DEFAULT_LEVEL;
                d
            }
        };
        let estimate = EstimateOpts {
            wavelet: self.wavelet,
            level: self.level,
            scales: self.scales,
            method: self.method,
            max_iterations: self.max_iterations,
            tolerance: self.tolerance,
            detrend: self.detrend,
            robust: self.robust,
            transform: self.transform,
            mode: self.mode,
            noise_level: self.noise_level,
            sample_rate: None,
            unit: None,
        }
        .into_rust_over(base.estimate)?;
        Ok(DenoiseOptions {
            estimate,
            threshold: pick(self.threshold, base.threshold, ThresholdFn::from_name)?,
            rule: pick(self.rule, base.rule, Rule::from_name)?,
            wiener: WienerOptions {
                pilot: pick(self.wiener_pilot, base.wiener.pilot, Rule::from_name)?,
                wavelet: self.wiener_wavelet.or(base.wiener.wavelet),
            },
        })
    }
}

/// The ARW options `sampleRate` and `unit`: `Some((fs, unit))` when `sampleRate` is given.
fn arw_options(
    sample_rate: Option<f64>,
    unit: Option<&str>,
    func: &str,
) -> WasmResult<Option<(f64, RateUnit)>> {
    match sample_rate {
        None if unit.is_some() => Err(JsError::new(&format!(
            "invalid options for {func}: 'unit' is used for the ARW only, which needs 'sampleRate'"
        ))),
        None => Ok(None),
        Some(_) => Ok(Some((
            sample_rate_opt(sample_rate, func)?,
            rate_unit(unit)?,
        ))),
    }
}

/// Bytes of wasm memory per sample a fit or a denoising with these options allocates at its
/// peak, the signal's copy included (the returned array lives outside the wasm memory).
/// The periodized DWT: the copy (the transform's chain, then the output) and the packed
/// bands, n values. The other transforms
/// hold separate bands: the symmetric DWT about three signal lengths beyond the copy, the SWT
/// J + 1 bands of n values (2n with the symmetric mode) and its scratch.
fn heap_per_sample(o: &EstimateOptions) -> usize {
    match (o.transform, o.mode) {
        (Transform::Dwt, Mode::Periodization) => 16,
        (Transform::Dwt, Mode::Symmetric) => 40,
        (Transform::Swt, mode) => {
            let per_band = if mode == Mode::Symmetric { 16 } else { 8 };
            8 + per_band * (o.level.min(64) + 4)
        }
    }
}

/// Fits the 1/f + white noise model; see `index.d.ts` for the result's shape.
#[wasm_bindgen(js_name = estimateNoise)]
pub fn estimate_noise(signal: JsValue, opts: JsValue) -> WasmResult<JsValue> {
    let o = options::<EstimateOpts>(opts, "estimateNoise")?;
    let arw = arw_options(o.sample_rate, o.unit.as_deref(), "estimateNoise")?;
    let o = o.into_rust()?;
    let x = f64_vec_for(&signal, "signal", heap_per_sample(&o))?;
    let e = estimate_owned(x, &o).map_err(js_err)?;
    let out = to_js(&e)?;
    if let Some((fs, unit)) = arw {
        let obj = out.unchecked_ref::<Object>();
        set(obj, "arw", &to_js(&arw_term(e.sigma_w2, fs, unit))?)?;
    }
    Ok(out)
}

/// The options of `denoise` (and `denoiseParallel`, named `func` in errors): the pipeline's
/// options and the ARW's sample rate and unit when given.
pub(super) fn denoise_options(
    opts: JsValue,
    func: &str,
) -> WasmResult<(DenoiseOptions, Option<(f64, RateUnit)>)> {
    let o = options::<DenoiseOpts>(opts, func)?;
    let arw = arw_options(o.sample_rate, o.unit.as_deref(), func)?;
    Ok((o.into_rust()?, arw))
}

/// `denoise`'s result object: `{ signal, model, thresholds, warnings }`, and `arw` when the
/// options asked for it (null for a rule without a model).
pub(super) fn denoised_object(
    signal: &JsValue,
    model: &Option<Estimate>,
    thresholds: &[f64],
    warnings: &[String],
    arw: Option<(f64, RateUnit)>,
) -> WasmResult<Object> {
    // Built by hand: serializing the signal through serde would make a JS Array of numbers.
    let obj = Object::new();
    set(&obj, "signal", signal)?;
    set(&obj, "model", &to_js(model)?)?;
    set(&obj, "thresholds", &to_js(&thresholds)?)?;
    set(&obj, "warnings", &strings(warnings))?;
    if let Some((fs, unit)) = arw {
        let arw = match model {
            Some(m) => to_js(&arw_term(m.sigma_w2, fs, unit))?,
            None => JsValue::NULL,
        };
        set(&obj, "arw", &arw)?;
    }
    Ok(obj)
}

/// Denoises a signal; returns `{ signal: Float64Array, model, thresholds, warnings }`.
///
/// With the option `out` (a `Float64Array` of the signal's length) the signal is written into
/// that array, which is returned as `signal`: no new array. The input is copied into the
/// module first, so `out` may be the input itself. On an error `out` is left as it was.
#[wasm_bindgen(js_name = denoise)]
pub fn denoise(signal: JsValue, opts: JsValue) -> WasmResult<Object> {
    let out = out_option(&opts);
    let (o, arw) = denoise_options(opts, "denoise")?;
    // The wiener rule holds the transforms of the data and of the pilot at once.
    let stages = if o.rule == Rule::Wiener { 2 } else { 1 };
    let x = f64_vec_for(&signal, "signal", stages * heap_per_sample(&o.estimate))?;
    let out = out_array(&out, x.len(), "denoise")?;
    let d = denoise_owned(x, &o).map_err(js_err)?;
    let signal: JsValue = match out {
        Some(a) => {
            a.copy_from(&d.signal);
            a.into()
        }
        None => f64_array(&d.signal).into(),
    };
    denoised_object(&signal, &d.model, &d.thresholds, &d.warnings, arw)
}
