//! The bindings under the package's `denoiseParallel` (`pkg-template/parallel.js`): the
//! segment steps of [`crate::denoise::segments`], with the signal, the assembled bands and
//! the output in `Float64Array`s the caller shares between threads (views of
//! `SharedArrayBuffer`s). Internal: the names start with `_` and are not in `index.d.ts`.

use super::convert::{js_err, reserve_heap, WasmResult, MAX_SAMPLES};
use super::denoise::{denoise_options, denoised_object};
use crate::allan::RateUnit;
use crate::denoise::segments::{decide, decide_from_stats, Layout, Segment};
use crate::denoise::{BandStats, DenoiseOptions};
use js_sys::{Array, Float64Array, Object};
use wasm_bindgen::prelude::*;

/// A layout and the parsed options of one `denoiseParallel` call.
#[wasm_bindgen(js_name = _SegmentLayout)]
pub struct SegmentLayout {
    layout: Layout,
    options: DenoiseOptions,
    arw: Option<(f64, RateUnit)>,
}

/// Samples of a JS length, checked against the package's limit.
fn samples(n: f64, what: &str) -> WasmResult<usize> {
    if !(n.fract() == 0.0 && n >= 1.0 && n <= MAX_SAMPLES as f64) {
        return Err(JsError::new(&format!(
            "{what} must be a whole number of samples from 1 to {MAX_SAMPLES}, got {n}"
        )));
    }
    Ok(n as usize)
}

/// `[start, end)` as a JS array of two numbers.
fn range(r: std::ops::Range<usize>) -> Array {
    Array::of2(&(r.start as f64).into(), &(r.end as f64).into())
}

#[wasm_bindgen(js_class = _SegmentLayout)]
impl SegmentLayout {
    /// The layout of `parts` segments of an n-sample signal denoised with `opts`
    /// (`denoise`'s options), or `undefined` when the segments do not cover the options or
    /// the length (then `denoise` runs). Throws `denoise`'s errors for bad options.
    #[wasm_bindgen(js_name = create)]
    pub fn create(n: f64, opts: JsValue, parts: u32) -> WasmResult<Option<SegmentLayout>> {
        let n = samples(n, "signal length")?;
        let (options, arw) = denoise_options(opts, "denoiseParallel")?;
        let layout = Layout::new(n, &options, parts as usize).map_err(js_err)?;
        Ok(layout.map(|layout| SegmentLayout {
            layout,
            options,
            arw,
        }))
    }

    /// The number of parts.
    #[wasm_bindgen(getter)]
    pub fn parts(&self) -> u32 {
        self.layout.parts() as u32
    }

    /// `[start, end)`: the samples part `i` owns.
    pub fn owned(&self, i: u32) -> Array {
        range(self.layout.owned(i as usize))
    }

    /// The forward levels of part `i`, its segment read from `signal` (the whole signal);
    /// `undefined` when the segment holds a bad sample or magnitudes that need scaling.
    pub fn forward(&self, i: u32, signal: &Float64Array) -> WasmResult<Option<SegmentBands>> {
        let i = i as usize;
        if i >= self.layout.parts() || signal.length() as usize != self.layout.packed_len() {
            return Err(JsError::new(
                "denoiseParallel: segment index or signal length out of step",
            ));
        }
        let len = self.layout.segment_len(i);
        // The segment's copy (then the chain and the output) and its packed bands.
        reserve_heap(len, 16, "a segment of the signal")?;
        let mut x = vec![0.0; len];
        let mut at = 0;
        for r in self.layout.sources(i) {
            let piece = signal.subarray(r.start as u32, r.end as u32);
            piece.copy_to(&mut x[at..at + r.len()]);
            at += r.len();
        }
        let seg = Segment::forward(&self.layout, i, x).map_err(js_err)?;
        Ok(seg.map(|segment| SegmentBands { segment }))
    }

    /// Whether `decideFromStats` covers the options' rule.
    #[wasm_bindgen(getter, js_name = decidesFromStats)]
    pub fn decides_from_stats(&self) -> bool {
        Layout::decides_from_stats(&self.options)
    }

    /// The detail scales m whose statistics part `i` computes (`bandStats`).
    #[wasm_bindgen(js_name = statsBands)]
    pub fn stats_bands(&self, i: u32) -> Vec<u32> {
        let bands = self.layout.stats_bands(i as usize);
        bands.into_iter().map(|m| m as u32).collect()
    }

    /// `[length, mad, sumSq]` of the detail band of scale m in `bands` (the assembled packed
    /// bands, n values).
    #[wasm_bindgen(js_name = bandStats)]
    pub fn band_stats(&self, m: u32, bands: &Float64Array) -> WasmResult<Vec<f64>> {
        let offsets = self.layout.packed_offsets();
        let m = m as usize;
        if m == 0 || m + 1 >= offsets.len() || bands.length() as usize != self.layout.packed_len() {
            return Err(JsError::new(
                "denoiseParallel: scale or bands length out of step",
            ));
        }
        let len = offsets[m + 1] - offsets[m];
        // The band's copy and the MAD's scratch.
        reserve_heap(len, 16, "a band of the signal")?;
        let mut d = vec![0.0; len];
        bands
            .subarray(offsets[m] as u32, offsets[m + 1] as u32)
            .copy_to(&mut d);
        let s = BandStats::of(&d, &mut vec![0.0; len]);
        Ok(vec![s.len as f64, s.mad, s.sum_sq])
    }

    /// `decide` from the bands' statistics: `stats` holds `bandStats`' three values for
    /// m = 1 .. J in turn.
    #[wasm_bindgen(js_name = decideFromStats)]
    pub fn decide_from_stats(&self, stats: Vec<f64>, signal: &JsValue) -> WasmResult<Object> {
        let stats: Vec<BandStats> = stats
            .chunks_exact(3)
            .map(|s| BandStats {
                len: s[0] as usize,
                mad: s[1],
                sum_sq: s[2],
            })
            .collect();
        let d = decide_from_stats(&self.layout, &stats, &self.options).map_err(js_err)?;
        denoised_object(signal, &d.model, &d.thresholds, &d.warnings, self.arw)
    }

    /// The fit and the thresholds from the assembled packed bands (`bands`, n values):
    /// `denoise`'s result object with `signal` set to `signal` (the caller fills it in step 3).
    pub fn decide(&self, bands: &Float64Array, signal: &JsValue) -> WasmResult<Object> {
        let n = self.layout.packed_len();
        if bands.length() as usize != n {
            return Err(JsError::new("denoiseParallel: bands length out of step"));
        }
        // The bands' copy and the MADs' scratch (n/2 values).
        reserve_heap(n, 12, "signal")?;
        let mut b = vec![0.0; n];
        bands.copy_to(&mut b);
        let d = decide(&self.layout, b, &self.options).map_err(js_err)?;
        denoised_object(signal, &d.model, &d.thresholds, &d.warnings, self.arw)
    }
}

/// One part after the forward levels.
#[wasm_bindgen(js_name = _SegmentBands)]
pub struct SegmentBands {
    segment: Segment,
}

#[wasm_bindgen(js_class = _SegmentBands)]
impl SegmentBands {
    /// Copies the part's owned coefficients into `bands`, the whole signal's packed bands.
    #[wasm_bindgen(js_name = writeBands)]
    pub fn write_bands(&self, layout: &SegmentLayout, bands: &Float64Array) -> WasmResult<()> {
        let offsets = layout.layout.packed_offsets();
        if bands.length() as usize != layout.layout.packed_len() {
            return Err(JsError::new("denoiseParallel: bands length out of step"));
        }
        for (b, at, v) in self.segment.own_bands() {
            let start = (offsets[b] + at) as u32;
            bands.subarray(start, start + v.len() as u32).copy_from(v);
        }
        Ok(())
    }

    /// The inverse with `thresholds` (the decision's): writes the part's owned samples into
    /// `out`, the whole output signal. Consumes the segment.
    pub fn reconstruct(
        self,
        layout: &SegmentLayout,
        thresholds: Vec<f64>,
        out: &Float64Array,
    ) -> WasmResult<()> {
        let level = layout.options.estimate.level;
        if thresholds.len() != level || out.length() as usize != layout.layout.packed_len() {
            return Err(JsError::new(
                "denoiseParallel: thresholds or output out of step",
            ));
        }
        let owned = layout.layout.owned(self.segment.part());
        let (buf, r) = self.segment.reconstruct(&layout.options, &thresholds);
        out.subarray(owned.start as u32, owned.end as u32)
            .copy_from(&buf[r]);
        Ok(())
    }
}
