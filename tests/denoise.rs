//! The denoising pipeline against PyWavelets' golden outputs and on synthetic gyro logs.

mod common;
use common::golden::{f64s, max_abs, max_abs_diff, parse};
use gyrowave::denoise::{
    denoise, denoise_owned, estimate, DenoiseOptions, Detrend, EstimateOptions, Transform,
};
use gyrowave::dwt::Dwt;
use gyrowave::synth::{synthesize_parts, SynthParams};
use gyrowave::threshold::{Rule, ThresholdFn};
use gyrowave::wavelet::Wavelet;
use gyrowave::Error;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const DENOISE: &str = include_str!("data/pywt/denoise.json");

fn opts(wavelet: &str, level: usize, rule: Rule, threshold: ThresholdFn) -> DenoiseOptions {
    DenoiseOptions {
        estimate: EstimateOptions {
            wavelet: wavelet.into(),
            level,
            ..Default::default()
        },
        threshold,
        rule,
        wiener: Default::default(),
    }
}

fn rmse(a: &[f64], b: &[f64]) -> f64 {
    (a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum::<f64>() / a.len() as f64).sqrt()
}

#[test]
fn fixed_thresholds_equal_pywavelets_threshold_and_waverec() {
    let g = parse(DENOISE);
    for c in g["cases"].as_array().unwrap() {
        let x = f64s(&c["x"]);
        let level = c["level"].as_u64().unwrap() as usize;
        let w = Wavelet::new(c["wavelet"].as_str().unwrap()).unwrap();
        let plan = Dwt::new(&w, x.len(), level).unwrap();
        let thr = f64s(&c["fixed_thresholds"]);
        for (f, key) in [
            (ThresholdFn::Soft, "fixed_soft"),
            (ThresholdFn::Hard, "fixed_hard"),
        ] {
            let mut coeffs = plan.decompose(&x).unwrap();
            for (band, &t) in coeffs.details.iter_mut().zip(&thr) {
                f.apply_band(band, t);
            }
            let y = plan.reconstruct(&coeffs).unwrap();
            let d = max_abs_diff(&y, &f64s(&c[key]));
            assert!(d <= 1e-12 * max_abs(&x), "{key} n={} diff {d}", x.len());
        }
    }
}

#[test]
fn universal_and_level_mad_rules_equal_pywavelets() {
    let g = parse(DENOISE);
    for c in g["cases"].as_array().unwrap() {
        let x = f64s(&c["x"]);
        let level = c["level"].as_u64().unwrap() as usize;
        let name = c["wavelet"].as_str().unwrap();
        let tol = 1e-12 * max_abs(&x);
        let u = denoise(&x, &opts(name, level, Rule::Universal, ThresholdFn::Soft)).unwrap();
        let tu = c["universal_threshold"].as_f64().unwrap();
        assert!(u.thresholds.iter().all(|t| (t - tu).abs() <= 1e-14 * tu));
        assert!(u.model.is_none());
        assert!(max_abs_diff(&u.signal, &f64s(&c["universal_soft"])) <= tol);
        let l = denoise(&x, &opts(name, level, Rule::LevelMad, ThresholdFn::Soft)).unwrap();
        let tl = f64s(&c["level_mad_thresholds"]);
        assert!(max_abs_diff(&l.thresholds, &tl) <= 1e-14 * max_abs(&tl));
        assert!(max_abs_diff(&l.signal, &f64s(&c["level_mad_soft"])) <= tol);
    }
}

#[test]
fn fractal_rule_thresholds_follow_the_fitted_model() {
    let p = SynthParams {
        length: 8192,
        gamma: 0.737,
        q: 1.0,
        sigma_w2: 1.0,
        bias: 3.0,
        seed: 11,
    };
    let x = synthesize_parts(&p).unwrap().total(p.bias);
    let o = DenoiseOptions::default();
    let out = denoise(&x, &o).unwrap();
    let m = out.model.as_ref().unwrap();
    assert_eq!(out.thresholds.len(), 5);
    let factor = (2.0 * (x.len() as f64).ln()).sqrt();
    for (i, s) in m.scales.iter().enumerate() {
        assert_eq!(s.m, i + 1);
        let sm2 = m.sigma2 * m.beta.powi(-(s.m as i32)) + m.sigma_w2;
        assert!((s.model_variance - sm2).abs() <= 1e-12 * sm2);
        assert!((out.thresholds[i] - sm2.sqrt() * factor).abs() <= 1e-12 * out.thresholds[i]);
    }
    // The pipeline equals its manual composition: decompose, soft-threshold, reconstruct.
    let plan = Dwt::new(&Wavelet::new("db10").unwrap(), x.len(), 5).unwrap();
    let mut c = plan.decompose(&x).unwrap();
    let approx = c.approx.clone();
    for (band, &t) in c.details.iter_mut().zip(&out.thresholds) {
        ThresholdFn::Soft.apply_band(band, t);
    }
    let y = plan.reconstruct(&c).unwrap();
    assert!(max_abs_diff(&y, &out.signal) <= 1e-12 * max_abs(&x));
    // The approximation band is kept unchanged.
    assert_eq!(
        plan.decompose(&out.signal).unwrap().approx.len(),
        approx.len()
    );
    assert!(
        max_abs_diff(&plan.decompose(&out.signal).unwrap().approx, &approx) <= 1e-12 * max_abs(&x)
    );
    // Estimate alone gives the same model.
    let e = estimate(&x, &EstimateOptions::default()).unwrap();
    assert_eq!(&e, m);
}

/// A committed synthetic dynamic case at 100 Hz: rest, slow sinusoidal turns, a 20 s
/// plateau and a tanh step, in deg/s.
fn dynamic_profile(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| {
            let t = i as f64 / 100.0;
            let turns = if (60.0..300.0).contains(&t) {
                10.0 * (2.0 * std::f64::consts::PI * (t - 60.0) / 60.0).sin()
            } else {
                0.0
            };
            let plateau = if (350.0..370.0).contains(&t) {
                5.0
            } else {
                0.0
            };
            let step = 3.0 * (1.0 + ((t - 450.0) / 2.0).tanh());
            turns + plateau + step
        })
        .collect()
}

#[test]
fn white_dominated_dynamic_case_halves_the_rmse() {
    let n = 1 << 16;
    let clean = dynamic_profile(n);
    let p = SynthParams {
        length: n,
        gamma: 0.737,
        q: 0.01,
        sigma_w2: 1.0,
        bias: 0.0,
        seed: 3,
    };
    let noise = synthesize_parts(&p).unwrap().total(0.0);
    let raw: Vec<f64> = clean.iter().zip(&noise).map(|(c, z)| c + z).collect();
    let out = denoise(&raw, &DenoiseOptions::default()).unwrap();
    let ratio = rmse(&out.signal, &clean) / rmse(&raw, &clean);
    assert!(ratio <= 0.5, "RMSE ratio {ratio}");
}

#[test]
fn linear_detrend_avoids_the_wrap_around_edge_effect() {
    let n = 4096;
    let clean: Vec<f64> = (0..n).map(|i| 0.01 * i as f64).collect(); // a drift of 41 units
    let p = SynthParams {
        length: n,
        gamma: 0.0,
        q: 0.0,
        sigma_w2: 0.01,
        bias: 0.0,
        seed: 5,
    };
    let noise = synthesize_parts(&p).unwrap().total(0.0);
    let raw: Vec<f64> = clean.iter().zip(&noise).map(|(c, z)| c + z).collect();
    let edge_error = |d: Detrend| {
        let mut o = DenoiseOptions::default();
        o.estimate.detrend = d;
        let y = denoise(&raw, &o).unwrap().signal;
        let e: Vec<f64> = y.iter().zip(&clean).map(|(a, b)| a - b).collect();
        max_abs(&e[..40]).max(max_abs(&e[n - 40..]))
    };
    let none = edge_error(Detrend::None);
    let linear = edge_error(Detrend::Linear);
    assert!(
        none > 5.0,
        "without detrending the wrap jump shows at the edges: {none}"
    );
    assert!(
        linear < 0.5,
        "with linear detrending the edges are clean: {linear}"
    );
}

#[test]
fn constant_signal_is_returned_unchanged() {
    let x = vec![2.5; 1000];
    let out = denoise(&x, &DenoiseOptions::default()).unwrap();
    assert!(max_abs_diff(&out.signal, &x) <= 1e-12);
    let m = out.model.unwrap();
    assert!(
        m.beta.is_finite()
            && m.sigma2.is_finite()
            && m.sigma_w2.is_finite()
            && m.log_likelihood.is_finite()
    );
}

#[test]
fn bad_input_gives_typed_errors() {
    let o = DenoiseOptions::default();
    assert_eq!(denoise(&[], &o).unwrap_err(), Error::EmptySignal);
    let mut x = vec![0.0; 100];
    x[42] = f64::INFINITY;
    assert!(matches!(
        denoise(&x, &o),
        Err(Error::NonFinite { index: 42, .. })
    ));
    assert!(matches!(
        denoise(&[1.0; 20], &o),
        Err(Error::InvalidLevel {
            level: 5,
            max: 4,
            length: 20
        })
    ));
    let mut bad = o.clone();
    bad.estimate.wavelet = "db0".into();
    assert!(matches!(
        denoise(&[1.0; 64], &bad),
        Err(Error::UnknownName {
            kind: "wavelet",
            ..
        })
    ));
    let mut bad = o.clone();
    bad.estimate.scales = Some(vec![1, 6]);
    let e = estimate(&[1.0; 64], &bad.estimate).unwrap_err().to_string();
    assert!(e.contains("scale 6"), "{e}");
    bad.estimate.scales = Some(vec![2]);
    assert!(estimate(&[1.0; 64], &bad.estimate).is_err());
    bad.estimate.scales = Some(vec![2, 2, 3]);
    assert!(estimate(&[1.0; 64], &bad.estimate).is_err());
}

#[test]
fn leaving_out_coarse_scales_fits_the_rest() {
    let p = SynthParams {
        length: 1 << 14,
        gamma: 1.0,
        q: 1.0,
        sigma_w2: 1.0,
        bias: 0.0,
        seed: 8,
    };
    let x = synthesize_parts(&p).unwrap().total(0.0);
    let o = EstimateOptions {
        scales: Some(vec![3, 4, 5]),
        ..Default::default()
    };
    let e = estimate(&x, &o).unwrap();
    let used: Vec<bool> = e.scales.iter().map(|s| s.used).collect();
    assert_eq!(used, vec![false, false, true, true, true]);
    assert_eq!(e.scales.len(), 5);
}

/// The real ADIS16405 log of ../shared/data (not in the repository): the figures its README
/// records for gyro_x. Skipped, with a message, where the file is absent.
#[cfg(not(target_arch = "wasm32"))]
#[test]
fn real_adis_log_reaches_the_recorded_maximum() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/data/adis16405-static-100hz.csv"
    );
    let Ok(text) = std::fs::read_to_string(path) else {
        eprintln!("skipped: {path} is not here");
        return;
    };
    let x: Vec<f64> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse().unwrap())
        .collect();
    assert_eq!(x.len(), 1_000_000);
    let e = estimate(&x, &EstimateOptions::default()).unwrap();
    assert!((e.beta - 1.2018).abs() < 5e-4, "beta {}", e.beta);
    assert!((e.sigma2 - 0.2554).abs() < 5e-4, "sigma2 {}", e.sigma2);
    assert!(
        (e.log_likelihood - -342798.0).abs() < 1.0,
        "L {}",
        e.log_likelihood
    );
    assert!(
        e.sigma_w2 < 1e-9 && e.boundary.contains(&"sigmaW2".to_string()),
        "{e:?}"
    );
    assert!(e.converged);
}

/// `denoise_owned` (the in-place path the npm package takes) gives exactly `denoise`'s result
/// for every rule, detrending, odd lengths, huge magnitudes and the SWT; with the periodized
/// DWT it returns the caller's own buffer when its capacity holds the packed bands.
#[test]
fn owned_input_is_denoised_in_place_with_the_same_result() {
    let rules = [
        Rule::Fractal,
        Rule::Universal,
        Rule::LevelMad,
        Rule::Sure,
        Rule::Bayes,
    ];
    for (i, n) in [64usize, 100, 1001, 4096, 5000].into_iter().enumerate() {
        let p = SynthParams {
            length: n,
            gamma: 0.7,
            q: 1.0,
            sigma_w2: 0.5,
            bias: 3.0,
            seed: i as u64 + 1,
        };
        let x = synthesize_parts(&p).unwrap().total(p.bias);
        for (r, rule) in rules.into_iter().enumerate() {
            let mut o = opts("db10", 5, rule, ThresholdFn::Soft);
            o.estimate.detrend = [Detrend::None, Detrend::Mean, Detrend::Linear][r % 3];
            if r == 4 {
                o.estimate.transform = Transform::Swt;
            }
            for scale in [1.0, 2f64.powi(400), 2f64.powi(-700)] {
                let y: Vec<f64> = x.iter().map(|v| v * scale).collect();
                let a = denoise(&y, &o).unwrap();
                let b = denoise_owned(y.clone(), &o).unwrap();
                assert!(a == b, "n={n} {rule:?} scale={scale}");
            }
        }
        let o = DenoiseOptions::default();
        let y = x.clone();
        let ptr = y.as_ptr();
        let b = denoise_owned(y, &o).unwrap();
        if n % 32 == 0 {
            assert_eq!(b.signal.as_ptr(), ptr, "n={n}: the input buffer is reused");
        }
        assert!(b == denoise(&x, &o).unwrap());
    }
}
