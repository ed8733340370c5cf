//! Threshold rules beyond the seed (sure, bayes), the garrote, the robust fit and presets.

mod common;
use common::golden::{f64s, max_abs, max_abs_diff, parse};
use gyrowave::denoise::{
    denoise, estimate, DenoiseOptions, EstimateOptions, Mode, NoiseLevel, Preset, Transform,
};
use gyrowave::synth::{synthesize, SynthParams};
use gyrowave::threshold::{bayes_threshold, sure_threshold, Rule, ThresholdFn};
use gyrowave::wavelet::Wavelet;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const RULES: &str = include_str!("data/pywt/rules.json");

fn opts(c: &serde_json::Value, rule: Rule, threshold: ThresholdFn) -> DenoiseOptions {
    DenoiseOptions {
        estimate: EstimateOptions {
            wavelet: c["wavelet"].as_str().unwrap().into(),
            level: c["level"].as_u64().unwrap() as usize,
            mode: Mode::from_name(c["mode"].as_str().unwrap()).unwrap(),
            ..Default::default()
        },
        rule,
        threshold,
        wiener: Default::default(),
    }
}

#[test]
fn garrote_equals_pywavelets() {
    let g = parse(RULES);
    for c in g["garrote"].as_array().unwrap() {
        let t = c["t"].as_f64().unwrap();
        let w = f64s(&c["w"]);
        let want = f64s(&c["out"]);
        for (x, y) in w.iter().zip(&want) {
            let got = ThresholdFn::Garrote.apply(*x, t);
            assert!(
                (got - y).abs() <= 1e-15 * x.abs().max(1.0),
                "{x} {t}: {got} vs {y}"
            );
        }
    }
}

#[test]
fn sure_threshold_equals_the_brute_force_reference() {
    let g = parse(RULES);
    for b in g["sure_bands"].as_array().unwrap() {
        let d = f64s(&b["d"]);
        let sigma = b["sigma"].as_f64().unwrap();
        let want = b["threshold"].as_f64().unwrap();
        let got = sure_threshold(&d, sigma, d.len());
        assert!(
            (got - want).abs() <= 1e-12 * want.max(1.0),
            "{got} vs {want}"
        );
    }
}

#[test]
fn sure_and_bayes_pipelines_equal_the_references() {
    let g = parse(RULES);
    for c in g["cases"].as_array().unwrap() {
        let x = f64s(&c["x"]);
        let tol = 1e-11 * max_abs(&x);
        let what = format!("{} n={} {}", c["wavelet"], x.len(), c["mode"]);
        let s = denoise(&x, &opts(c, Rule::Sure, ThresholdFn::Soft)).unwrap();
        assert!(
            max_abs_diff(&s.thresholds, &f64s(&c["sure_thresholds"])) <= 1e-12,
            "{what}"
        );
        assert!(
            max_abs_diff(&s.signal, &f64s(&c["sure_soft"])) <= tol,
            "{what}"
        );
        let mut o = opts(c, Rule::Sure, ThresholdFn::Soft);
        o.estimate.noise_level = NoiseLevel::LevelMad;
        let s = denoise(&x, &o).unwrap();
        let want = f64s(&c["sure_level_mad_thresholds"]);
        assert!(max_abs_diff(&s.thresholds, &want) <= 1e-12, "{what}");

        let want_t: Vec<Option<f64>> = c["bayes_thresholds"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64())
            .collect();
        for (f, key) in [
            (ThresholdFn::Soft, "bayes_soft"),
            (ThresholdFn::Hard, "bayes_hard"),
            (ThresholdFn::Garrote, "bayes_garrote"),
        ] {
            let b = denoise(&x, &opts(c, Rule::Bayes, f)).unwrap();
            for (got, want) in b.thresholds.iter().zip(&want_t) {
                match want {
                    Some(w) => assert!((got - w).abs() <= 1e-12 * w, "{what}"),
                    None => assert!(got.is_finite() && *got > 0.0, "{what}"),
                }
            }
            assert!(
                max_abs_diff(&b.signal, &f64s(&c[key])) <= tol,
                "{what} {key}"
            );
        }
        if let Some(sk) = c.get("bayes_soft_skimage") {
            let b = denoise(&x, &opts(c, Rule::Bayes, ThresholdFn::Soft)).unwrap();
            assert!(max_abs_diff(&b.signal, &f64s(sk)) <= tol, "{what} skimage");
        }
    }
}

#[test]
fn bayes_zeroes_a_band_whose_energy_is_below_the_noise() {
    let g = parse(RULES);
    let c = &g["cases"][0];
    let x = f64s(&c["x"]);
    let o = opts(c, Rule::Bayes, ThresholdFn::Hard);
    let w = Wavelet::new("db10").unwrap();
    let dec = gyrowave::dwt::wavedec(&x, &w, 5).unwrap();
    let b = denoise(&x, &o).unwrap();
    // In this case (db10, n = 1000) scales m = 4, 5 hold noise only: their mean square is below
    // σ², so BayesShrink zeroes them, whatever the threshold function.
    for m in [4usize, 5] {
        let band = &dec.details[m - 1];
        assert!(b.thresholds[m - 1] > max_abs(band));
    }
    let y = gyrowave::dwt::wavedec(&b.signal, &w, 5).unwrap();
    assert!(max_abs(&y.details[4]) < 1e-9 * max_abs(&x));
}

fn noise(n: usize, gamma: f64, q: f64, sigma_w2: f64, seed: u64) -> Vec<f64> {
    synthesize(&SynthParams {
        length: n,
        gamma,
        q,
        sigma_w2,
        bias: 0.0,
        seed,
    })
    .unwrap()
}

#[test]
fn bayes_with_model_noise_uses_the_fitted_scale_variances() {
    let x = noise(8192, 0.737, 1.0, 1.0, 21);
    for robust in [false, true] {
        let o = DenoiseOptions {
            estimate: EstimateOptions {
                noise_level: NoiseLevel::Model,
                robust,
                ..Default::default()
            },
            rule: Rule::Bayes,
            threshold: ThresholdFn::Soft,
            wiener: Default::default(),
        };
        let out = denoise(&x, &o).unwrap();
        let m = out.model.as_ref().unwrap();
        assert_eq!(m.robust, robust);
        let dec = gyrowave::dwt::wavedec(&x, &Wavelet::new("db10").unwrap(), 5).unwrap();
        for (i, s) in m.scales.iter().enumerate() {
            let t = bayes_threshold(&dec.details[i], s.model_variance.sqrt());
            assert!((out.thresholds[i] - t).abs() <= 1e-14 * t);
        }
    }
}

fn variance(x: &[f64]) -> f64 {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64
}

#[test]
fn every_rule_lowers_the_variance_of_a_pure_noise_log() {
    let x = noise(4099, 0.737, 0.3, 1.0, 5);
    let vx = variance(&x);
    for rule in Rule::NAMES.map(|n| Rule::from_name(n).unwrap()) {
        for threshold in ThresholdFn::NAMES.map(|n| ThresholdFn::from_name(n).unwrap()) {
            for transform in [Transform::Dwt, Transform::Swt] {
                for mode in [Mode::Periodization, Mode::Symmetric] {
                    for (robust, noise_level) in [
                        (false, NoiseLevel::FinestMad),
                        (false, NoiseLevel::LevelMad),
                        (true, NoiseLevel::Model),
                    ] {
                        let o = DenoiseOptions {
                            estimate: EstimateOptions {
                                transform,
                                mode,
                                robust,
                                noise_level,
                                ..Default::default()
                            },
                            rule,
                            threshold,
                            wiener: Default::default(),
                        };
                        let y = denoise(&x, &o).unwrap().signal;
                        assert_eq!(y.len(), x.len());
                        let vy = variance(&y);
                        assert!(
                            vy < vx,
                            "{} {} {} {} robust={robust} {}: {vy} >= {vx}",
                            rule.name(),
                            threshold.name(),
                            transform.name(),
                            mode.name(),
                            noise_level.name()
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn every_preset_lowers_the_variance_of_a_pure_noise_log() {
    let x = noise(4099, 0.737, 0.3, 1.0, 6);
    for p in Preset::NAMES.map(|n| Preset::from_name(n).unwrap()) {
        let y = denoise(&x, &p.options()).unwrap();
        assert!(variance(&y.signal) < variance(&x), "{}", p.name());
        assert!(y.thresholds.iter().all(|t| t.is_finite() && *t >= 0.0));
    }
    let short = noise(4000, 0.737, 0.3, 1.0, 6);
    assert!(matches!(
        denoise(&short, &Preset::RobustSwtSure.options()),
        Err(gyrowave::Error::InvalidLevel { level: 12, .. })
    ));
}

#[test]
fn robust_fit_reduces_to_the_classic_fit_on_pure_noise() {
    // Where fractal and white noise are both visible (the seed-like mixes). Where one of them
    // is invisible (a pure white log, or σ_w² far below the fractal part), the split σ², σ_w²
    // is poorly identified by either fit, and only the per-scale σ_m² are compared.
    for (gamma, q, sigma_w2, seed, split) in [
        (0.737, 1.0, 1.0, 1, true),
        (1.0, 0.2, 1.0, 1, true),
        (0.5, 1.0, 0.1, 3, false),
        (0.0, 0.0, 1.0, 1, false),
    ] {
        let x = noise(1 << 20, gamma, q, sigma_w2, seed);
        let classic = estimate(&x, &EstimateOptions::default()).unwrap();
        let robust = estimate(
            &x,
            &EstimateOptions {
                robust: true,
                ..Default::default()
            },
        )
        .unwrap();
        assert!(robust.robust && !classic.robust && classic.classic.is_none());
        for (r, c) in robust.scales.iter().zip(&classic.scales) {
            assert!((r.model_variance / c.model_variance - 1.0).abs() < 0.05);
            assert!((r.robust_variance / r.variance - 1.0).abs() < 0.05);
        }
        if !split {
            continue;
        }
        assert!(
            (robust.gamma - classic.gamma).abs() < 0.05,
            "gamma {} vs {}",
            robust.gamma,
            classic.gamma
        );
        assert!(
            (robust.sigma_w2 / classic.sigma_w2 - 1.0).abs() < 0.05,
            "sigma_w2 {} vs {}",
            robust.sigma_w2,
            classic.sigma_w2
        );
        let c = robust.classic.as_ref().unwrap();
        assert_eq!(
            (c.beta, c.sigma2, c.sigma_w2),
            (classic.beta, classic.sigma2, classic.sigma_w2)
        );
    }
}

#[test]
fn robust_fit_is_not_inflated_by_motion() {
    let n = 1 << 15;
    let mut x = noise(n, 0.737, 0.1, 1.0, 9);
    for (i, v) in x.iter_mut().enumerate() {
        let t = i as f64 / 100.0;
        // A 10 s manoeuvre at 2 Hz: its energy lands in the coarsest detail band (1.6–3.1 Hz).
        if (100.0..110.0).contains(&t) {
            *v += 40.0 * (2.0 * std::f64::consts::PI * 2.0 * t).sin();
        }
    }
    let o = EstimateOptions {
        robust: true,
        ..Default::default()
    };
    let r = estimate(&x, &o).unwrap();
    let c = r.classic.as_ref().unwrap();
    assert!(
        r.scales[0].model_variance < 0.5 * c.model_variances[0],
        "{r:?}"
    );
    assert!(
        r.warnings.iter().any(|w| w.contains("motion")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn seed_preset_is_the_default_and_names_are_checked() {
    assert_eq!(Preset::ZhangDeng2004.options(), DenoiseOptions::default());
    for n in Preset::NAMES {
        assert_eq!(Preset::from_name(n).unwrap().name(), n);
    }
    let e = Preset::from_name("seed").unwrap_err().to_string();
    assert!(
        e.contains("robust-swt-sure, robust-swt-wiener, zhang-deng-2004"),
        "{e}"
    );
    for n in Transform::NAMES {
        assert_eq!(Transform::from_name(n).unwrap().name(), n);
    }
    assert!(Transform::from_name("cwt")
        .unwrap_err()
        .to_string()
        .contains("dwt, swt"));
}

#[test]
fn wiener_gain_on_a_hand_case() {
    use gyrowave::threshold::wiener_gain;
    // θ̂ = 3, σ² = 1: 9 / (9 + 1).
    assert_eq!(wiener_gain(3.0, 1.0), 0.9);
    assert_eq!(wiener_gain(-3.0, 1.0), 0.9);
    // θ̂ = σ: one half; no signal: 0; no noise: 1.
    assert_eq!(wiener_gain(2.0, 4.0), 0.5);
    assert_eq!(wiener_gain(0.0, 1.0), 0.0);
    assert_eq!(wiener_gain(0.0, 0.0), 1.0);
    assert_eq!(wiener_gain(5.0, 0.0), 1.0);
}

/// The rule by hand: the pilot from the public `denoise`, the stage-2 SWT (`norm=False`) of
/// the data and of the pilot, the gains with σ = MAD(finest band of the data) / 0.6745.
#[test]
fn wiener_rule_equals_its_definition() {
    use gyrowave::denoise::WienerOptions;
    use gyrowave::swt::{Swt, SwtNorm};
    use gyrowave::threshold::{mad, wiener_gain, MAD_TO_SIGMA};
    let n = 1000;
    let x: Vec<f64> = noise(n, 0.737, 0.3, 1.0, 17)
        .iter()
        .enumerate()
        .map(|(i, v)| v + 5.0 * (i as f64 / 80.0).sin() + if i > 600 { 4.0 } else { 0.0 })
        .collect();
    let level = 4;
    let o = DenoiseOptions {
        estimate: EstimateOptions {
            wavelet: "db4".into(),
            level,
            transform: Transform::Swt,
            noise_level: NoiseLevel::FinestMad,
            ..Default::default()
        },
        rule: Rule::Wiener,
        threshold: ThresholdFn::Hard,
        wiener: WienerOptions {
            pilot: Rule::Sure,
            wavelet: Some("sym8".into()),
        },
    };
    let got = denoise(&x, &o).unwrap();
    let pilot = denoise(
        &x,
        &DenoiseOptions {
            rule: Rule::Sure,
            ..o.clone()
        },
    )
    .unwrap();
    assert_eq!(got.thresholds, pilot.thresholds);
    let plan = Swt::new(&Wavelet::new("sym8").unwrap(), n, level, SwtNorm::Plain).unwrap();
    let mut cy = plan.decompose(&x).unwrap();
    let cs = plan.decompose(&pilot.signal).unwrap();
    let sigma = mad(&cy.details[level - 1]) / MAD_TO_SIGMA;
    for (d, t) in cy.details.iter_mut().zip(&cs.details) {
        for (w, th) in d.iter_mut().zip(t) {
            *w *= wiener_gain(*th, sigma * sigma);
        }
    }
    let want = plan.reconstruct(&cy).unwrap();
    assert!(max_abs_diff(&got.signal, &want) <= 1e-12 * max_abs(&x));
    // Not the pilot itself.
    assert!(max_abs_diff(&got.signal, &pilot.signal) > 1e-6);
    // A wiener pilot is refused.
    let mut bad = o.clone();
    bad.wiener.pilot = Rule::Wiener;
    assert!(matches!(
        denoise(&x, &bad),
        Err(gyrowave::Error::InvalidParameter { name: "pilot", .. })
    ));
}

#[test]
fn robust_swt_wiener_preset_is_the_wiener_rule_over_robust_swt_sure() {
    use gyrowave::denoise::WienerOptions;
    let p = Preset::from_name("robust-swt-wiener").unwrap();
    assert_eq!(p, Preset::RobustSwtWiener);
    assert_eq!(p.name(), "robust-swt-wiener");
    let o = p.options();
    let base = Preset::RobustSwtSure.options();
    assert_eq!(o.rule, Rule::Wiener);
    assert_eq!(
        o.wiener,
        WienerOptions {
            pilot: Rule::Sure,
            wavelet: Some("sym6".into()),
        }
    );
    assert_eq!(o.threshold, ThresholdFn::Soft);
    assert_eq!(o.estimate, base.estimate);
    assert_eq!(o.estimate.wavelet, "db10");
    assert_eq!(o.estimate.level, 12);
    assert_eq!(o.estimate.scales, Some((5..=12).collect()));
    assert!(o.estimate.robust);
    assert_eq!(o.estimate.transform, Transform::Swt);
    assert_eq!(o.estimate.noise_level, NoiseLevel::Model);
    // The pilot is robust-swt-sure: the thresholds are its thresholds.
    let x = noise(8192, 0.737, 0.3, 1.0, 8);
    let w = denoise(&x, &o).unwrap();
    let s = denoise(&x, &base).unwrap();
    assert_eq!(w.thresholds, s.thresholds);
    assert!(w.model.as_ref().is_some_and(|m| m.robust));
    assert!(variance(&w.signal) < variance(&x));
}

/// `mad` on long bands (where the sampled bracket and, in the SIMD build, the vector pass
/// run) equals the sorted median bit for bit: odd and even lengths, ties and zeros, a band
/// whose strided sample lies (so the fallback runs), and lengths that leave a tail.
#[test]
fn mad_of_long_bands_equals_the_sorted_median() {
    fn sorted_median(d: &[f64]) -> f64 {
        let mut a: Vec<f64> = d.iter().map(|v| v.abs()).collect();
        a.sort_by(f64::total_cmp);
        let n = a.len();
        if n % 2 == 1 {
            a[n / 2]
        } else {
            0.5 * (a[n / 2 - 1] + a[n / 2])
        }
    }
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let mut next = move || rng.random_range(-0.5..0.5f64);
    for n in [16_384, 16_385, 40_001, 65_538, 100_003] {
        let noise: Vec<f64> = (0..n).map(|_| next()).collect();
        let ties: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 - 6.0).collect();
        let zeros: Vec<f64> = (0..n)
            .map(|i| if i % 3 == 0 { 0.0 } else { next() })
            .collect();
        // Every 4th value huge: a strided sample of 4096 may see only those.
        let spiky: Vec<f64> = (0..n)
            .map(|i| if i % 4 == 0 { 1e6 } else { next() })
            .collect();
        for (name, d) in [
            ("noise", noise),
            ("ties", ties),
            ("zeros", zeros),
            ("spiky", spiky),
        ] {
            assert_eq!(
                gyrowave::threshold::mad(&d).to_bits(),
                sorted_median(&d).to_bits(),
                "{name}, n = {n}"
            );
        }
    }
}
