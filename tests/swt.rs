//! The stationary transform against PyWavelets' swt/iswt, and its properties at any length.

mod common;
use common::golden::{f64s, max_abs, max_abs_diff, parse};
use gyrowave::denoise::{denoise, DenoiseOptions, EstimateOptions, Transform};
use gyrowave::dwt::{Coeffs, Dwt};
use gyrowave::swt::{iswt, swt, Swt, SwtNorm};
use gyrowave::synth::{synthesize, SynthParams};
use gyrowave::threshold::{Rule, ThresholdFn};
use gyrowave::wavelet::Wavelet;
use gyrowave::Error;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const SWT: &str = include_str!("data/pywt/swt.json");

fn coeffs(c: &serde_json::Value, approx: &str, details: &str) -> Coeffs {
    Coeffs {
        approx: f64s(&c[approx]),
        details: c[details].as_array().unwrap().iter().map(f64s).collect(),
    }
}

fn lcg(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed;
    (0..n)
        .map(|_| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
        })
        .collect()
}

#[test]
fn swt_and_iswt_equal_pywavelets_for_both_norms() {
    let g = parse(SWT);
    for c in g["cases"].as_array().unwrap() {
        let x = f64s(&c["x"]);
        let level = c["level"].as_u64().unwrap() as usize;
        let w = Wavelet::new(c["wavelet"].as_str().unwrap()).unwrap();
        let norm = if c["norm"].as_bool().unwrap() {
            SwtNorm::Energy
        } else {
            SwtNorm::Plain
        };
        let plan = Swt::new(&w, x.len(), level, norm).unwrap();
        assert!(plan.pywt_compatible());
        let got = plan.decompose(&x).unwrap();
        let want = coeffs(c, "approx", "details");
        let tol = 1e-12 * max_abs(&x).max(1.0) * (1u64 << level) as f64;
        assert!(max_abs_diff(&got.approx, &want.approx) <= tol, "{c:?}");
        for (a, b) in got.details.iter().zip(&want.details) {
            assert!(max_abs_diff(a, b) <= tol);
        }
        // The inverse on coefficients that are not those of any signal.
        let pert = coeffs(c, "perturbed_approx", "perturbed_details");
        let y = plan.reconstruct(&pert).unwrap();
        assert!(max_abs_diff(&y, &f64s(&c["iswt_perturbed"])) <= tol);
    }
}

#[test]
fn swt_universal_rule_equals_visushrink_on_pywavelets_swt() {
    let g = parse(SWT);
    for c in g["denoise"].as_array().unwrap() {
        let x = f64s(&c["x"]);
        let o = DenoiseOptions {
            estimate: EstimateOptions {
                wavelet: c["wavelet"].as_str().unwrap().into(),
                level: c["level"].as_u64().unwrap() as usize,
                transform: Transform::Swt,
                ..Default::default()
            },
            rule: Rule::Universal,
            threshold: ThresholdFn::Soft,
            wiener: Default::default(),
        };
        let out = denoise(&x, &o).unwrap();
        let tu = c["universal_threshold"].as_f64().unwrap();
        assert!(out.thresholds.iter().all(|t| (t - tu).abs() <= 1e-12 * tu));
        let d = max_abs_diff(&out.signal, &f64s(&c["universal_soft"]));
        assert!(d <= 1e-11 * max_abs(&x), "diff {d}");
    }
}

/// The defining formula, summed directly (the oracle for lengths PyWavelets refuses).
fn naive_swt(x: &[f64], w: &Wavelet, level: usize) -> Coeffs {
    let n = x.len();
    let f = w.len();
    let c = std::f64::consts::FRAC_1_SQRT_2;
    let mut a = x.to_vec();
    let mut details = vec![Vec::new(); level];
    for j in 1..=level {
        let st = 1usize << (j - 1);
        let s = f * st / 2;
        let idx = |k: usize, l: usize| (k + s + n * f * st - l * st) % n;
        let na: Vec<f64> = (0..n)
            .map(|k| (0..f).map(|l| c * w.dec_lo()[l] * a[idx(k, l)]).sum())
            .collect();
        let nd: Vec<f64> = (0..n)
            .map(|k| (0..f).map(|l| c * w.dec_hi()[l] * a[idx(k, l)]).sum())
            .collect();
        details[level - j] = nd;
        a = na;
    }
    Coeffs { approx: a, details }
}

#[test]
fn any_length_matches_the_formula_keeps_energy_and_inverts() {
    for name in ["haar", "db2", "db10", "sym7", "coif1"] {
        let w = Wavelet::new(name).unwrap();
        for n in [1usize, 2, 3, 5, 7, 12, 31, 33, 100, 127] {
            for level in 1..=gyrowave::dwt::max_level(n).min(4) {
                let x = lcg(n, (n * 31 + level) as u64);
                let c = swt(&x, &w, level).unwrap();
                let want = naive_swt(&x, &w, level);
                let tol = 1e-12 * (1u64 << level) as f64;
                assert!(
                    max_abs_diff(&c.approx, &want.approx) <= tol,
                    "{name} {n} {level}"
                );
                for (a, b) in c.details.iter().zip(&want.details) {
                    assert!(max_abs_diff(a, b) <= tol, "{name} {n} {level}");
                }
                let e_x: f64 = x.iter().map(|v| v * v).sum();
                let e_c: f64 = c
                    .approx
                    .iter()
                    .chain(c.details.iter().flatten())
                    .map(|v| v * v)
                    .sum();
                assert!(
                    (e_x - e_c).abs() <= 1e-10 * e_x.max(1.0),
                    "{name} {n} {level}: {e_x} {e_c}"
                );
                let y = iswt(&c, &w).unwrap();
                assert!(max_abs_diff(&y, &x) <= 1e-10, "{name} {n} {level}");
            }
        }
    }
}

#[test]
fn inverse_is_the_adjoint_at_any_length() {
    // <S x, c> = <x, S* c> for random x and c (n = 45, not a multiple of 2^J).
    let w = Wavelet::new("db4").unwrap();
    let (n, level) = (45, 3);
    let plan = Swt::new(&w, n, level, SwtNorm::Energy).unwrap();
    let x = lcg(n, 1);
    let c = Coeffs {
        approx: lcg(n, 2),
        details: (0..level).map(|i| lcg(n, 3 + i as u64)).collect(),
    };
    let sx = plan.decompose(&x).unwrap();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(p, q)| p * q).sum::<f64>();
    let lhs = dot(&sx.approx, &c.approx)
        + sx.details
            .iter()
            .zip(&c.details)
            .map(|(a, b)| dot(a, b))
            .sum::<f64>();
    let rhs = dot(&x, &plan.reconstruct(&c).unwrap());
    assert!(
        (lhs - rhs).abs() < 1e-12 * lhs.abs().max(1.0),
        "{lhs} {rhs}"
    );
}

#[test]
fn swt_denoising_equals_cycle_spinning_over_all_shifts() {
    // Coifman & Donoho: thresholding the (plain) SWT and inverting is the average over the 2^J
    // circular shifts of the decimated denoising with the same thresholds.
    let (n, level) = (256, 3);
    let w = Wavelet::new("db3").unwrap();
    let x = synthesize(&SynthParams {
        length: n,
        gamma: 0.7,
        q: 1.0,
        sigma_w2: 1.0,
        bias: 0.0,
        seed: 4,
    })
    .unwrap();
    let t = [0.9, 0.7, 0.5];
    let plan = Swt::new(&w, n, level, SwtNorm::Plain).unwrap();
    let mut c = plan.decompose(&x).unwrap();
    for (band, &tm) in c.details.iter_mut().zip(&t) {
        ThresholdFn::Soft.apply_band(band, tm);
    }
    let ti = plan.reconstruct(&c).unwrap();
    let dwt = Dwt::new(&w, n, level).unwrap();
    let mut avg = vec![0.0; n];
    let shifts = 1usize << level;
    for s in 0..shifts {
        let xs: Vec<f64> = (0..n).map(|i| x[(i + s) % n]).collect();
        let mut d = dwt.decompose(&xs).unwrap();
        for (band, &tm) in d.details.iter_mut().zip(&t) {
            ThresholdFn::Soft.apply_band(band, tm);
        }
        let y = dwt.reconstruct(&d).unwrap();
        for i in 0..n {
            avg[(i + s) % n] += y[i] / shifts as f64;
        }
    }
    assert!(
        max_abs_diff(&ti, &avg) <= 1e-12 * max_abs(&x),
        "{}",
        max_abs_diff(&ti, &avg)
    );
}

#[test]
fn bad_plans_and_coefficients_give_typed_errors() {
    let w = Wavelet::new("db2").unwrap();
    assert_eq!(
        Swt::new(&w, 0, 1, SwtNorm::Energy).unwrap_err(),
        Error::EmptySignal
    );
    assert!(matches!(
        Swt::new(&w, 20, 5, SwtNorm::Energy),
        Err(Error::InvalidLevel {
            level: 5,
            max: 4,
            length: 20
        })
    ));
    let plan = Swt::new(&w, 20, 2, SwtNorm::Energy).unwrap();
    assert!(plan.pywt_compatible()); // 2^2 divides 20
    assert!(!Swt::new(&w, 20, 3, SwtNorm::Energy)
        .unwrap()
        .pywt_compatible()); // 2^3 does not
    assert!(matches!(
        plan.decompose(&[0.0; 19]),
        Err(Error::LengthMismatch { .. })
    ));
    let mut x = vec![0.0; 20];
    x[3] = f64::NAN;
    assert!(matches!(
        plan.decompose(&x),
        Err(Error::NonFinite { index: 3, .. })
    ));
    let mut c = plan.decompose(&[1.0; 20]).unwrap();
    c.details[1].pop();
    assert!(matches!(
        plan.reconstruct(&c),
        Err(Error::LengthMismatch { .. })
    ));
    c.details.pop();
    assert!(matches!(
        plan.reconstruct(&c),
        Err(Error::LengthMismatch { .. })
    ));
}
