//! Property tests of issue 7 (proptest): reconstruction of random signals at random levels,
//! thresholding invariants, the pipeline's estimate against random feasible parameters, and
//! finite denoised output for random finite inputs of any scale.
//!
//! The estimator on random per-scale statistics (finite, in the domain, L at least that of 20
//! random feasible points) is `random_stats_fit_is_finite_in_domain_and_beats_random_points`
//! in `tests/estimator.rs`; here the same property is checked end to end from signals.
//! Fewer cases run in WebAssembly, where the tests are ~3x slower.

use gyrowave::denoise::{denoise, estimate, DenoiseOptions, EstimateOptions};
use gyrowave::dwt::{max_level, wavedec, waverec};
use gyrowave::noise::{log_likelihood, NoiseModel, ScaleStat};
use gyrowave::threshold::{Rule, ThresholdFn};
use gyrowave::wavelet::{wavelet_names, Wavelet};
use proptest::prelude::*;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const CASES: u32 = if cfg!(target_arch = "wasm32") {
    24
} else {
    256
};

/// A fixed seed, so that a CI run is repeatable; `PROPTEST_RNG_SEED=<u64>` explores others.
fn config(cases: u32) -> ProptestConfig {
    let default = ProptestConfig::default();
    let rng_seed = if std::env::var_os("PROPTEST_RNG_SEED").is_some() {
        default.rng_seed
    } else {
        proptest::test_runner::RngSeed::Fixed(20_261_215)
    };
    ProptestConfig {
        cases,
        failure_persistence: None,
        rng_seed,
        ..default
    }
}

/// A random finite signal: values in ±1 times 10^exp, with some repeated values and zeros.
fn signal(len: std::ops::Range<usize>) -> impl Strategy<Value = Vec<f64>> {
    prop::collection::vec(
        prop_oneof![
            8 => -1.0f64..1.0,
            1 => Just(0.0),
            1 => prop::sample::select(vec![-0.05, 0.05, 1.0]),
        ],
        len,
    )
}

fn wavelet() -> impl Strategy<Value = &'static str> {
    prop::sample::select(wavelet_names())
}

proptest! {
    #![proptest_config(config(CASES))]

    /// waverec(wavedec(x)) = x for every wavelet, length 2..2000 and level 1..=max.
    #[test]
    fn reconstruction_of_random_signals(
        x in signal(2..2000),
        name in wavelet(),
        level_frac in 0.0f64..1.0,
    ) {
        let w = Wavelet::new(name).unwrap();
        let max = max_level(x.len());
        let level = 1 + ((max - 1) as f64 * level_frac) as usize;
        let c = wavedec(&x, &w, level).unwrap();
        prop_assert_eq!(c.details.len(), level);
        let y = waverec(&c, &w, x.len()).unwrap();
        prop_assert_eq!(y.len(), x.len());
        // Symlet tables are orthonormal only to ~1e-11 (see the README).
        let tol = if name.starts_with("sym") { 1e-9 } else { 1e-11 };
        for (a, b) in x.iter().zip(&y) {
            prop_assert!((a - b).abs() <= tol, "{} level {}: {} vs {}", name, level, a, b);
        }
    }

    /// Soft and hard thresholding never increase |w|, keep the sign, a zero threshold is the
    /// identity, and soft thresholding is non-expansive: |η(a) − η(b)| ≤ |a − b|.
    #[test]
    fn thresholding_invariants(
        a in -1e6f64..1e6,
        b in -1e6f64..1e6,
        t in prop_oneof![Just(0.0), 0.0f64..1e6],
    ) {
        for f in [ThresholdFn::Soft, ThresholdFn::Hard] {
            let ya = f.apply(a, t);
            prop_assert!(ya.abs() <= a.abs(), "{:?} {} {} -> {}", f, a, t, ya);
            prop_assert!(ya == 0.0 || ya.signum() == a.signum());
            prop_assert_eq!(f.apply(a, 0.0), a);
            prop_assert_eq!(f.apply(0.0, t), 0.0);
            let mut band = vec![a, b];
            f.apply_band(&mut band, t);
            prop_assert_eq!(band, vec![ya, f.apply(b, t)]);
        }
        let s = ThresholdFn::Soft;
        // Up to the rounding of |a| − t and |b| − t (half an ulp of each).
        let rounding = f64::EPSILON * a.abs().max(b.abs());
        prop_assert!((s.apply(a, t) - s.apply(b, t)).abs() <= (a - b).abs() * (1.0 + 1e-15) + rounding);
        // Soft is |a| − t when |a| > t, else 0.
        let want = (a.abs() - t).max(0.0);
        prop_assert!((s.apply(a, t).abs() - want).abs() <= 1e-9 * a.abs().max(1.0));
    }
}

proptest! {
    #![proptest_config(config(CASES / 4))]

    /// The pipeline's estimate is finite, in the domain, and its L is at least that of 20
    /// random feasible (β, σ², σ_w²) on the same per-scale statistics.
    #[test]
    fn pipeline_estimate_beats_random_feasible_points(
        x in signal(64..3000),
        pts in prop::collection::vec((0.5f64..8.0, -8.0f64..3.0, -8.0f64..3.0, 0u8..5), 20),
    ) {
        let level = max_level(x.len()).min(5);
        let o = EstimateOptions { wavelet: "db4".into(), level, ..Default::default() };
        let e = estimate(&x, &o).unwrap();
        prop_assert!(e.beta.is_finite() && (0.5..=8.0).contains(&e.beta));
        prop_assert!(e.sigma2.is_finite() && e.sigma2 >= 0.0);
        prop_assert!(e.sigma_w2.is_finite() && e.sigma_w2 >= 0.0);
        prop_assert!(e.log_likelihood.is_finite());
        let c = wavedec(&x, &Wavelet::new("db4").unwrap(), level).unwrap();
        let stats: Vec<ScaleStat> =
            (1..=level).map(|m| ScaleStat::from_coeffs(m, &c.details[m - 1])).collect();
        if e.log_likelihood == f64::MAX {
            prop_assert!(stats.iter().all(|s| s.sum_sq == 0.0));
            return Ok(());
        }
        let ms: f64 = stats.iter().map(|s| s.sum_sq).sum::<f64>()
            / stats.iter().map(|s| s.count as f64).sum::<f64>();
        let l = e.log_likelihood;
        for (beta, la, lb, z) in pts {
            let p = NoiseModel {
                beta,
                sigma2: if z == 0 { 0.0 } else { ms * la.exp() * beta },
                sigma_w2: if z == 1 { 0.0 } else { ms * lb.exp() },
            };
            let lp = log_likelihood(&stats, &p);
            prop_assert!(l >= lp - 1e-9 * l.abs().max(1.0), "L = {} < {} at {:?}", l, lp, p);
        }
    }

    /// Denoised output is finite and of the input's length for random finite signals at any
    /// magnitude from subnormal to 1e300, every rule and function.
    #[test]
    fn denoise_is_finite_at_any_scale(
        x in signal(32..1500),
        exp in prop_oneof![Just(0i32), -1074i32..-1000, -330i32..-280, 280i32..330, 990i32..996],
        rule in prop::sample::select(vec![Rule::Fractal, Rule::Universal, Rule::LevelMad]),
        f in prop::sample::select(vec![ThresholdFn::Soft, ThresholdFn::Hard]),
    ) {
        let s = 2f64.powi(exp / 2) * 2f64.powi(exp - exp / 2);
        let y: Vec<f64> = x.iter().map(|v| v * s).collect();
        let level = max_level(y.len()).min(5);
        let o = DenoiseOptions {
            estimate: EstimateOptions { wavelet: "db4".into(), level, ..Default::default() },
            threshold: f,
            rule,
            wiener: Default::default(),
        };
        match denoise(&y, &o) {
            Ok(d) => {
                prop_assert_eq!(d.signal.len(), y.len());
                prop_assert!(d.signal.iter().all(|v| v.is_finite()));
                prop_assert!(d.thresholds.iter().all(|v| v.is_finite() && *v >= 0.0));
                if let Some(m) = &d.model {
                    prop_assert!(m.sigma2.is_finite() && m.sigma_w2.is_finite());
                }
            }
            // Only the noise model of 1e300-scale data may be out of range: a typed error.
            Err(gyrowave::Error::InvalidParameter { name: "signal", reason }) => {
                prop_assert!(exp > 900 && rule == Rule::Fractal, "{}", reason);
            }
            Err(other) => prop_assert!(false, "{}", other),
        }
    }
}
