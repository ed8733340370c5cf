//! The full pipeline on arbitrary input. The first byte chooses the wavelet, level, rule and
//! threshold function; the rest is either a text log (read with default options, then every
//! rate column goes through the pipeline) or raw little-endian f64 samples (any bit pattern:
//! NaN, ±Inf, subnormals, 1e308). For each signal: `wavedec`/`waverec`, `estimate`,
//! `denoise` and the Allan deviation either return finite results or a typed error with a
//! message — never a panic, never Inf/NaN out.
#![no_main]

use gyrowave::allan::{noise_terms, overlapping_adev, RateUnit, TauSet};
use gyrowave::denoise::{denoise, estimate, DenoiseOptions, EstimateOptions};
use gyrowave::dwt::{max_level, wavedec, waverec};
use gyrowave::log::{read_log, ReadOptions};
use gyrowave::threshold::{Rule, ThresholdFn};
use gyrowave::wavelet::Wavelet;
use libfuzzer_sys::fuzz_target;

const WAVELETS: [&str; 6] = ["haar", "db2", "db10", "sym4", "coif1", "db20"];

fn ok<T>(r: gyrowave::Result<T>) -> Option<T> {
    match r {
        Ok(v) => Some(v),
        Err(e) => {
            assert!(!e.to_string().is_empty());
            None
        }
    }
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn run(x: &[f64], sel: u8) {
    let wavelet = WAVELETS[usize::from(sel) % WAVELETS.len()];
    let level = 1 + usize::from(sel >> 3) % 6;
    let rule = [Rule::Fractal, Rule::Universal, Rule::LevelMad][usize::from(sel >> 6) % 3];
    let threshold = if sel & 0x80 != 0 {
        ThresholdFn::Hard
    } else {
        ThresholdFn::Soft
    };
    let w = Wavelet::new(wavelet).unwrap();
    if let Some(c) = ok(wavedec(x, &w, level)) {
        assert!(finite(&c.approx) && c.details.iter().all(|d| finite(d)));
        let y = waverec(&c, &w, x.len()).unwrap();
        assert!(finite(&y));
    }
    let eo = EstimateOptions {
        wavelet: wavelet.into(),
        level: level.min(max_level(x.len()).max(1)),
        ..Default::default()
    };
    if let Some(e) = ok(estimate(x, &eo)) {
        assert!(e.beta.is_finite() && (0.5..=8.0).contains(&e.beta), "{e:?}");
        assert!(e.sigma2.is_finite() && e.sigma_w2.is_finite() && e.log_likelihood.is_finite());
        assert!(e.sigma2 >= 0.0 && e.sigma_w2 >= 0.0);
    }
    let o = DenoiseOptions {
        estimate: eo,
        threshold,
        rule,
        wiener: Default::default(),
    };
    if let Some(d) = ok(denoise(x, &o)) {
        assert_eq!(d.signal.len(), x.len());
        assert!(finite(&d.signal), "{x:?} -> {:?}", d.signal);
        assert!(finite(&d.thresholds));
    }
    if let Some(a) = ok(overlapping_adev(x, 100.0, &TauSet::Octave)) {
        assert!(finite(&a.adev) && finite(&a.error), "{a:?}");
        if let Some(r) = ok(noise_terms(&a, RateUnit::DegPerS)) {
            let s = format!("{r:?}");
            assert!(!s.contains("NaN") && !s.contains("inf"), "{s}");
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let Some((&sel, rest)) = data.split_first() else {
        return;
    };
    let Some((&mode, rest)) = rest.split_first() else {
        return;
    };
    if mode & 1 == 0 {
        let x: Vec<f64> = rest
            .chunks_exact(8)
            .take(4096)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect();
        run(&x, sel);
    } else if let Ok(log) = read_log(rest, &ReadOptions::default()) {
        for col in log.rates.iter().take(3) {
            run(&col[..col.len().min(4096)], sel);
        }
    }
});
