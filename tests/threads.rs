//! `gyrowave::denoise::threads::denoise_parallel` (native) against `denoise`: the same
//! output sample for sample, model, thresholds and warnings, on the threaded path and on every
//! path it hands to `denoise`.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::segments::{assert_same as same_samples, signal};
use gyrowave::denoise::threads::{denoise_parallel, MIN_PER_THREAD};
use gyrowave::denoise::{denoise, DenoiseOptions, Denoised, Detrend, Mode, Transform};
use gyrowave::threshold::{NoiseLevel, Rule, ThresholdFn};

fn assert_same(got: &Denoised, want: &Denoised, what: &str) {
    assert_eq!(got.model, want.model, "{what}: model");
    assert_eq!(got.thresholds, want.thresholds, "{what}: thresholds");
    assert_eq!(got.warnings, want.warnings, "{what}: warnings");
    same_samples(&got.signal, &want.signal, &format!("{what}: output"));
}

#[test]
fn threads_give_denoises_result_for_every_rule() {
    // Three threads' worth and one block of 2^J more.
    let n = 3 * MIN_PER_THREAD + 32;
    let x = signal(n, 11);
    let cases = [
        (
            Rule::Fractal,
            ThresholdFn::Soft,
            NoiseLevel::FinestMad,
            false,
        ),
        (
            Rule::Fractal,
            ThresholdFn::Soft,
            NoiseLevel::FinestMad,
            true,
        ),
        (
            Rule::Universal,
            ThresholdFn::Hard,
            NoiseLevel::FinestMad,
            false,
        ),
        (
            Rule::LevelMad,
            ThresholdFn::Garrote,
            NoiseLevel::FinestMad,
            false,
        ),
        (Rule::Sure, ThresholdFn::Soft, NoiseLevel::LevelMad, false),
        (Rule::Bayes, ThresholdFn::Soft, NoiseLevel::Model, true),
    ];
    for (rule, threshold, noise, robust) in cases {
        let mut o = DenoiseOptions {
            rule,
            threshold,
            ..Default::default()
        };
        o.estimate.noise_level = noise;
        o.estimate.robust = robust;
        let want = denoise(&x, &o).unwrap();
        for threads in [2, 3, 8] {
            let got = denoise_parallel(&x, &o, threads).unwrap();
            assert_same(
                &got,
                &want,
                &format!("{rule:?} {threshold:?} robust={robust} threads={threads}"),
            );
        }
    }
    // The default configuration on the machine's parallelism.
    let o = DenoiseOptions::default();
    assert_same(
        &denoise_parallel(&x, &o, 0).unwrap(),
        &denoise(&x, &o).unwrap(),
        "threads = 0",
    );
}

#[test]
fn what_the_segments_do_not_cover_goes_to_denoise() {
    let n = 2 * MIN_PER_THREAD;
    let x = signal(n, 5);
    let base = DenoiseOptions::default();
    let mut wiener = base.clone();
    wiener.rule = Rule::Wiener;
    wiener.estimate.transform = Transform::Swt;
    wiener.estimate.level = 8;
    let mut swt = base.clone();
    swt.estimate.transform = Transform::Swt;
    let mut symmetric = base.clone();
    symmetric.estimate.mode = Mode::Symmetric;
    let mut detrend = base.clone();
    detrend.estimate.detrend = Detrend::Linear;
    for o in [&base, &wiener, &swt, &symmetric, &detrend] {
        assert_same(
            &denoise_parallel(&x, o, 2).unwrap(),
            &denoise(&x, o).unwrap(),
            &format!("{o:?}"),
        );
    }
    // One thread, too short for two, a length not a multiple of 2^J, magnitudes that
    // denoise rescales.
    let huge: Vec<f64> = x.iter().map(|v| v * 1e120).collect();
    let odd = signal(n + 7, 6);
    let short = signal(2 * MIN_PER_THREAD - 32, 7);
    for (y, threads, what) in [
        (&x, 1, "one thread"),
        (&short, 2, "short"),
        (&odd, 2, "odd length"),
        (&huge, 2, "huge magnitudes"),
    ] {
        assert_same(
            &denoise_parallel(y, &base, threads).unwrap(),
            &denoise(y, &base).unwrap(),
            what,
        );
    }
    // Errors are denoise's own.
    let mut bad = x.clone();
    bad[n - 3] = f64::NAN;
    assert_eq!(
        denoise_parallel(&bad, &base, 2).unwrap_err().to_string(),
        denoise(&bad, &base).unwrap_err().to_string()
    );
    for short in [vec![], vec![1.0; 7]] {
        assert_eq!(
            denoise_parallel(&short, &base, 2).unwrap_err().to_string(),
            denoise(&short, &base).unwrap_err().to_string()
        );
    }
    let mut unknown = base.clone();
    unknown.estimate.wavelet = "db99".into();
    assert_eq!(
        denoise_parallel(&x, &unknown, 2).unwrap_err().to_string(),
        denoise(&x, &unknown).unwrap_err().to_string()
    );
}
