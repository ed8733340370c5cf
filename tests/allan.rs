//! Allan deviation: golden vectors from allantools (tests/data/allan/, made by
//! scripts/golden_allan.py), noise terms of synthetic logs with known parameters, and
//! robustness (errors, constant signals, never NaN).

use gyrowave::allan::{
    arw_from_white_variance, noise_terms, overlapping_adev, AllanDeviation, NoiseReport, RateUnit,
    TauSet, Term,
};
use gyrowave::synth::{synthesize, SynthParams};
use gyrowave::Error;
use proptest::prelude::*;
use serde_json::Value;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

// ---------------------------------------------------------------- golden vectors

/// The golden files are embedded, so the same tests run natively and in WebAssembly.
fn load(name: &str) -> Value {
    let text = match name {
        "all_short" => include_str!("data/allan/all_short.json"),
        "decade_mixed" => include_str!("data/allan/decade_mixed.json"),
        "explicit" => include_str!("data/allan/explicit.json"),
        "large_bias" => include_str!("data/allan/large_bias.json"),
        "octave_odd" => include_str!("data/allan/octave_odd.json"),
        "octave_white" => include_str!("data/allan/octave_white.json"),
        "tiny_length" => include_str!("data/allan/tiny_length.json"),
        other => panic!("no golden file {other}"),
    };
    serde_json::from_str(text).unwrap()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn taus_of(v: &Value) -> TauSet {
    match v {
        Value::String(s) => TauSet::from_name(s).unwrap(),
        other => TauSet::Explicit(floats(other)),
    }
}

/// Checks one golden file against `overlapping_adev`; returns the largest relative error of
/// adev and error. τ and count must be identical.
fn golden(name: &str) -> f64 {
    let g = load(name);
    let x = floats(&g["x"]);
    let fs = g["sample_rate"].as_f64().unwrap();
    let got = overlapping_adev(&x, fs, &taus_of(&g["taus"])).unwrap();
    compare(name, &got, &g["expected"])
}

fn compare(name: &str, got: &AllanDeviation, want: &Value) -> f64 {
    let tau = floats(&want["tau"]);
    let count: Vec<usize> = want["count"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_u64().unwrap() as usize)
        .collect();
    assert_eq!(got.tau, tau, "{name}: tau");
    assert_eq!(got.count, count, "{name}: count");
    let mut worst: f64 = 0.0;
    for (key, values) in [("adev", &got.adev), ("error", &got.error)] {
        for (i, (g, w)) in values.iter().zip(floats(&want[key])).enumerate() {
            let rel = (g - w).abs() / w.abs();
            assert!(
                rel <= 1e-10,
                "{name}: {key}[{i}] = {g}, allantools {w} (rel {rel:e})"
            );
            worst = worst.max(rel);
        }
    }
    eprintln!("{name}: {} taus, max relative error {worst:.2e}", tau.len());
    worst
}

#[test]
fn golden_octave_white_noise() {
    golden("octave_white");
}

#[test]
fn golden_octave_odd_length() {
    golden("octave_odd");
}

#[test]
fn golden_decade() {
    golden("decade_mixed");
}

#[test]
fn golden_all_taus_short_signal() {
    golden("all_short");
}

#[test]
fn golden_explicit_taus_rounding_duplicates_and_drops() {
    golden("explicit");
    // The rounding is ties-to-even like numpy: 0.0125 s · 200 Hz = 2.5 → m = 2.
    let g = load("explicit");
    let got = overlapping_adev(&floats(&g["x"]), 200.0, &TauSet::Explicit(vec![0.0125])).unwrap();
    assert_eq!(got.tau, vec![0.01]);
}

#[test]
fn golden_three_samples() {
    golden("tiny_length");
}

#[test]
fn golden_large_bias_equals_the_mean_removed_reference() {
    // x = 1e4 + noise; the reference is allantools on x − (exact mean).
    golden("large_bias");
    // allantools on the raw x (its own mean removal) agrees as well.
    let g = load("large_bias");
    let got = overlapping_adev(&floats(&g["x"]), 1.0, &TauSet::Octave).unwrap();
    compare(
        "large_bias (allantools on raw x)",
        &got,
        &g["allantools_on_raw"],
    );
    // And the bias itself changes nothing: the same noise without it.
    let x = floats(&g["x"]);
    let shifted: Vec<f64> = x.iter().map(|v| v - 1e4).collect();
    let b = overlapping_adev(&shifted, 1.0, &TauSet::Octave).unwrap();
    for (p, q) in got.adev.iter().zip(&b.adev) {
        assert!((p / q - 1.0).abs() < 1e-9, "{p} vs {q}");
    }
}

// ---------------------------------------------------------------- naive oracle

/// The overlapping Allan deviation at τ = m τ0 computed directly on the rate, O(n m): each
/// term is the difference of the sums of two adjacent windows of m samples, taken as one
/// Neumaier-compensated sum of ±x (no mean removed, no cumulative angle), so each term is
/// within about one rounding of exact even under a bias 10^9 times the noise.
fn naive_adev(x: &[f64], m: usize) -> f64 {
    let n = x.len();
    let count = n + 1 - 2 * m;
    let (mut total, mut total_c) = (0.0f64, 0.0f64);
    for k in 0..count {
        let (mut s, mut c) = (0.0f64, 0.0f64);
        let terms = x[k + m..k + 2 * m]
            .iter()
            .copied()
            .chain(x[k..k + m].iter().map(|v| -v));
        for v in terms {
            let t = s + v;
            c += if s.abs() >= v.abs() {
                (s - t) + v
            } else {
                (v - t) + s
            };
            s = t;
        }
        let d = s + c;
        let t = total + d * d;
        total_c += (total - t) + d * d;
        total = t;
    }
    ((total + total_c) / (2.0 * count as f64)).sqrt() / m as f64
}

/// Largest relative difference of `overlapping_adev` from [`naive_adev`] over `taus`.
fn against_naive(what: &str, x: &[f64], taus: &TauSet) -> f64 {
    let a = overlapping_adev(x, 1.0, taus).unwrap();
    let mut worst: f64 = 0.0;
    for (&tau, &dev) in a.tau.iter().zip(&a.adev) {
        let m = tau as usize;
        let want = naive_adev(x, m);
        let rel = (dev - want).abs() / want;
        assert!(
            rel <= 1e-12,
            "{what}: m = {m}: {dev} vs naive {want} (rel {rel:e})"
        );
        worst = worst.max(rel);
    }
    eprintln!(
        "{what}: {} taus, max relative error vs naive {worst:.2e}",
        a.len()
    );
    worst
}

fn synth(length: usize, gamma: f64, q: f64, sigma_w2: f64, bias: f64, seed: u64) -> Vec<f64> {
    let p = SynthParams {
        length,
        gamma,
        q,
        sigma_w2,
        bias,
        seed,
    };
    synthesize(&p).unwrap()
}

/// Factors on both sides of the angle's block boundaries (blocks of 1024 points), where the
/// three points of a term fall in different blocks.
fn boundary_taus() -> TauSet {
    TauSet::Explicit(vec![
        1.0, 2.0, 3.0, 7.0, 511.0, 1023.0, 1024.0, 1025.0, 2047.0, 2500.0,
    ])
}

#[test]
fn equals_the_naive_oracle_on_random_signals() {
    for (seed, gamma, q, w) in [(1, 0.0, 0.0, 1.0), (2, 1.0, 1.0, 0.1), (3, 2.0, 1e-4, 1e-6)] {
        let x = synth(6000, gamma, q, w, 0.0, seed);
        let what = format!("γ = {gamma}, seed {seed}");
        against_naive(&format!("{what}, octave"), &x, &TauSet::Octave);
        against_naive(&format!("{what}, decade"), &x, &TauSet::Decade);
        against_naive(&format!("{what}, block edges"), &x, &boundary_taus());
    }
    // Short records: every length and every factor.
    for n in [3, 4, 5, 17, 64] {
        against_naive(
            &format!("n = {n}, all"),
            &synth(n, 1.0, 1.0, 1.0, 0.3, n as u64),
            &TauSet::All,
        );
    }
}

#[test]
fn equals_the_naive_oracle_under_a_large_bias() {
    // A bias 10^9 times the noise, over twenty blocks of the angle: a plain cumulative sum
    // would keep no digit of the second differences.
    let x = synth(20_000, 1.0, 1e-6, 1e-6, 1e6, 7);
    against_naive("bias 1e6 + noise 1e-3, octave", &x, &TauSet::Octave);
    against_naive("bias 1e6 + noise 1e-3, block edges", &x, &boundary_taus());
    // Negative, and far larger than the noise again.
    let y: Vec<f64> = synth(5000, 0.0, 0.0, 1.0, 0.0, 8)
        .iter()
        .map(|v| v - 3e8)
        .collect();
    against_naive("bias −3e8 + white noise, octave", &y, &TauSet::Octave);
}

// ---------------------------------------------------------------- known noise terms

fn terms_of(gamma: f64, q: f64, sigma_w2: f64, length: usize, fs: f64, seed: u64) -> NoiseReport {
    let p = SynthParams {
        length,
        gamma,
        q,
        sigma_w2,
        bias: 0.0,
        seed,
    };
    let x = synthesize(&p).unwrap();
    let a = overlapping_adev(&x, fs, &TauSet::Octave).unwrap();
    noise_terms(&a, RateUnit::DegPerS).unwrap()
}

fn assert_close(what: &str, t: &Term, want: f64, tol: f64) {
    let rel = t.value / want - 1.0;
    eprintln!(
        "{what}: {} {} (want {want:.6}, {:+.2} %)",
        t.value,
        t.unit,
        100.0 * rel
    );
    assert!(t.present && rel.abs() <= tol, "{what}: {t:?}, want {want}");
}

#[test]
fn white_noise_angle_random_walk_within_2_percent() {
    // σ_w² = 1e-4 (deg/s)² per sample at 100 Hz: N = σ_w/√fs = 1e-3 deg/√s = 0.06 deg/√h.
    let (sw2, fs) = (1e-4, 100.0);
    let r = terms_of(0.0, 0.0, sw2, 1 << 20, fs, 1);
    let want = arw_from_white_variance(sw2, fs, RateUnit::DegPerS);
    assert!((want.value - 0.06).abs() < 1e-15 && want.unit == "deg/√h");
    assert_close("white: slope N", &r.slope.n, want.value, 0.02);
    assert_close("white: fit N", &r.fit.n, want.value, 0.02);
    assert_eq!(r.slope.n.tau, Some(1.0));
    // The slope readings find nothing else on this record.
    let s = &r.slope;
    assert!(
        !s.q.present && !s.b.present && !s.k.present && !s.r.present,
        "{s:?}"
    );
}

#[test]
fn random_walk_rate_random_walk_within_5_percent() {
    // A cumulative sum of white increments of variance q per sample is, in continuous
    // time, Ω = K W(t) with K² τ0 = q, so K = √(q fs) deg/s/√s (σ² = K²τ/3). Exactly, its
    // AVAR is q m/3 + q/(6m) = K²τ/3 + (q τ0/6)/τ: a white part the fit separates, which
    // biases the classic slope line (read from the +½ region's short-τ end) a few % high.
    let (q, fs) = (1e-8, 100.0);
    let r = terms_of(2.0, q, 0.0, 1 << 20, fs, 1);
    let want = (q * fs).sqrt() * 216_000.0;
    assert_close("random walk: slope K", &r.slope.k, want, 0.05);
    assert_close("random walk: fit K", &r.fit.k, want, 0.05);
    assert_eq!(r.slope.k.tau, Some(3.0));
    assert!(r.slope.k.unit == "deg/h/√h" && r.fit.k.unit == "deg/h/√h");
}

#[test]
fn flicker_is_flat_over_decades_and_gives_bias_instability() {
    // Kasdin γ = 1 with driving variance q has the one-sided PSD q/(π f) at low f, so
    // σ² = 2 ln2 q/π = (2 ln2/π) B² with B = √q.
    let (q, fs) = (1e-6, 100.0);
    let p = SynthParams {
        length: 1 << 18,
        gamma: 1.0,
        q,
        sigma_w2: 0.0,
        bias: 0.0,
        seed: 1,
    };
    let x = synthesize(&p).unwrap();
    let a = overlapping_adev(&x, fs, &TauSet::Octave).unwrap();
    // Least-squares log-log slope over m = 8 .. 2048 (2.4 decades of τ).
    let pts: Vec<(f64, f64)> = a
        .tau
        .iter()
        .zip(&a.adev)
        .filter(|(t, _)| (0.08..=20.48).contains(*t))
        .map(|(t, d)| (t.ln(), d.ln()))
        .collect();
    assert_eq!(pts.len(), 9);
    let mx = pts.iter().map(|p| p.0).sum::<f64>() / pts.len() as f64;
    let my = pts.iter().map(|p| p.1).sum::<f64>() / pts.len() as f64;
    let slope = pts.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum::<f64>()
        / pts.iter().map(|p| (p.0 - mx).powi(2)).sum::<f64>();
    eprintln!("flicker: log-log slope {slope:+.4} over τ = 0.08 .. 20.48 s");
    assert!(slope.abs() <= 0.15, "slope {slope}");
    // Every local (adjacent-point) slope in that range is flat too.
    for w in pts.windows(2) {
        let s = (w[1].1 - w[0].1) / (w[1].0 - w[0].0);
        assert!(s.abs() <= 0.15, "local slope {s}");
    }
    let r = noise_terms(&a, RateUnit::DegPerS).unwrap();
    let want = q.sqrt() * 3600.0;
    // The minimum of a noisy floor is biased low; the fit is not.
    assert_close("flicker: slope B", &r.slope.b, want, 0.2);
    assert_close("flicker: fit B", &r.fit.b, want, 0.05);
    let tau_b = r.slope.b.tau.unwrap();
    assert!(
        a.tau.contains(&tau_b),
        "B is read at a grid point, got {tau_b}"
    );
}

#[test]
fn units_scale_as_documented() {
    // The same white noise read as deg/s, deg/h and rad/s.
    let p = SynthParams {
        length: 1 << 14,
        gamma: 0.0,
        q: 0.0,
        sigma_w2: 1.0,
        bias: 0.0,
        seed: 3,
    };
    let x = synthesize(&p).unwrap();
    let a = overlapping_adev(&x, 10.0, &TauSet::Octave).unwrap();
    let dps = noise_terms(&a, RateUnit::DegPerS).unwrap();
    let dph = noise_terms(&a, RateUnit::DegPerH).unwrap();
    let rad = noise_terms(&a, RateUnit::RadPerS).unwrap();
    assert_eq!(
        (dps.unit, dph.unit, rad.unit),
        (RateUnit::DegPerS, RateUnit::DegPerH, RateUnit::RadPerS)
    );
    let n = rad.slope.n.value;
    assert!(n > 0.0 && rad.slope.n.unit == "rad/√s");
    assert!((dps.slope.n.value / (60.0 * n) - 1.0).abs() < 1e-12);
    assert!((dph.slope.n.value / (n / 60.0) - 1.0).abs() < 1e-12);
    assert_eq!(dps.fit_curve, rad.fit_curve);
    assert_eq!(dph.slope.n.unit, "deg/√h");
    assert_eq!(dph.fit.b.unit, "deg/h");
    assert_eq!(dph.fit.q.unit, "deg");
    assert_eq!(dph.fit.r.unit, "deg/h²");
    assert_eq!(rad.fit.k.unit, "rad/s/√s");
}

// ---------------------------------------------------------------- robustness

fn all_terms(r: &NoiseReport) -> Vec<&Term> {
    [&r.slope, &r.fit]
        .iter()
        .flat_map(|t| [&t.q, &t.n, &t.b, &t.k, &t.r])
        .collect()
}

#[test]
fn constant_signal_gives_zero_adev_and_no_terms() {
    for (c, fs) in [(0.0, 1.0), (5.0, 100.0), (1e4, 400.0), (-0.3, 1.0)] {
        for taus in [TauSet::Octave, TauSet::Decade, TauSet::All] {
            let a = overlapping_adev(&vec![c; 1001], fs, &taus).unwrap();
            assert!(
                a.adev.iter().chain(&a.error).all(|&v| v == 0.0),
                "{c}: {a:?}"
            );
            let r = noise_terms(&a, RateUnit::DegPerH).unwrap();
            for t in all_terms(&r) {
                assert!(!t.present && t.value == 0.0 && t.tau.is_none(), "{t:?}");
            }
            assert!(r.fit_curve.iter().all(|&v| v == 0.0));
        }
    }
}

#[test]
fn errors_are_typed_and_readable() {
    let x = vec![1.0, 2.0, 3.0, 4.0, 5.0];
    let oct = TauSet::Octave;
    assert_eq!(overlapping_adev(&[], 1.0, &oct), Err(Error::EmptySignal));
    assert!(matches!(
        overlapping_adev(&[1.0, f64::NAN, 2.0], 1.0, &oct),
        Err(Error::NonFinite { index: 1, .. })
    ));
    for fs in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(
                overlapping_adev(&x, fs, &oct),
                Err(Error::InvalidParameter {
                    name: "sample_rate",
                    ..
                })
            ),
            "fs {fs}"
        );
    }
    for n in [1, 2] {
        let e = overlapping_adev(&x[..n], 1.0, &oct).unwrap_err();
        assert!(matches!(e, Error::InvalidParameter { name: "rate", .. }));
        assert!(e.to_string().contains("at least 3 samples"), "{e}");
    }
    let e = overlapping_adev(&x, 1.0, &TauSet::Explicit(vec![3.0, 100.0])).unwrap_err();
    assert!(matches!(e, Error::InvalidParameter { name: "taus", .. }));
    assert!(e.to_string().contains("1..=2"), "{e}");
    for bad in [vec![], vec![1.0, f64::NAN]] {
        assert!(matches!(
            overlapping_adev(&x, 1.0, &TauSet::Explicit(bad)),
            Err(Error::InvalidParameter { name: "taus", .. })
        ));
    }
    let e = TauSet::from_name("octaves").unwrap_err().to_string();
    assert!(
        e.contains("unknown tau set 'octaves'") && e.contains("all, decade, octave"),
        "{e}"
    );
    let e = RateUnit::from_name("deg/min").unwrap_err().to_string();
    assert!(e.contains("deg/h, deg/s, rad/s"), "{e}");
}

#[test]
fn explicit_taus_are_rounded_to_multiples_of_tau0() {
    let x: Vec<f64> = (0..100).map(|i| ((i * 37) % 11) as f64).collect();
    let a = overlapping_adev(
        &x,
        10.0,
        &TauSet::Explicit(vec![0.26, 0.1, 0.14, 0.0, 0.04]),
    )
    .unwrap();
    assert_eq!(a.tau, vec![0.1, 0.3]);
    let b = overlapping_adev(&x, 10.0, &TauSet::All).unwrap();
    assert_eq!(a.adev, vec![b.adev[0], b.adev[2]]);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn never_nan(
        len in 3usize..400,
        seed in 0u64..1000,
        gamma in 0.0f64..2.0,
        scale in -12i32..12,
        bias in -1e6f64..1e6,
        fs in 0.01f64..1000.0,
        which in 0usize..3,
        quantize in proptest::bool::ANY,
    ) {
        let p = SynthParams { length: len, gamma, q: 1.0, sigma_w2: 1.0, bias: 0.0, seed };
        let s = 10f64.powi(scale);
        let mut x: Vec<f64> = synthesize(&p).unwrap().iter().map(|v| bias + s * v).collect();
        if quantize {
            // Mostly constant with a few steps: many zero or tiny deviations.
            x.iter_mut().for_each(|v| *v = (*v / (4.0 * s)).round());
        }
        let taus = [TauSet::Octave, TauSet::Decade, TauSet::All][which].clone();
        let a = overlapping_adev(&x, fs, &taus).unwrap();
        prop_assert!(!a.is_empty());
        for i in 0..a.len() {
            prop_assert!(a.adev[i].is_finite() && a.adev[i] >= 0.0);
            prop_assert!(a.error[i].is_finite() && a.error[i] >= 0.0);
            prop_assert!(a.count[i] >= 2);
            prop_assert_eq!(a.count[i], len + 1 - 2 * (a.tau[i] * fs).round() as usize);
        }
        for unit in [RateUnit::DegPerS, RateUnit::DegPerH, RateUnit::RadPerS] {
            let r = noise_terms(&a, unit).unwrap();
            prop_assert_eq!(r.fit_curve.len(), a.len());
            prop_assert!(r.fit_curve.iter().all(|v| v.is_finite() && *v >= 0.0));
            for t in all_terms(&r) {
                prop_assert!(t.value.is_finite() && t.value >= 0.0);
                prop_assert_eq!(t.present, t.value > 0.0);
                prop_assert!(t.tau.map_or(true, |v| v.is_finite() && v > 0.0));
            }
        }
    }
}
