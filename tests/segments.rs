//! Denoising in segments (`gyrowave::denoise::segments`, the npm package's
//! `denoiseParallel`) against the whole-signal pipeline: the same coefficients, model,
//! thresholds and output, bit for bit, and `None` for what the segments do not cover.

mod common;

use common::segments::{assert_same, signal};
use gyrowave::denoise::segments::{decide, decide_from_stats, Layout, Segment};
use gyrowave::denoise::{
    denoise, BandStats, DenoiseOptions, Detrend, EstimateOptions, Mode, Transform,
};
use gyrowave::dwt::Dwt;
use gyrowave::threshold::{NoiseLevel, Rule, ThresholdFn};
use gyrowave::wavelet::Wavelet;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

fn options(wavelet: &str, level: usize, rule: Rule, threshold: ThresholdFn) -> DenoiseOptions {
    DenoiseOptions {
        estimate: EstimateOptions {
            wavelet: wavelet.into(),
            level,
            ..Default::default()
        },
        rule,
        threshold,
        ..Default::default()
    }
}

/// The three steps of the module docs, run one part after the other: the assembled packed
/// bands, the decision and the output.
fn by_segments(
    x: &[f64],
    o: &DenoiseOptions,
    parts: usize,
) -> (Vec<f64>, gyrowave::denoise::segments::Decision, Vec<f64>) {
    let layout = Layout::new(x.len(), o, parts).unwrap().expect("covered");
    let mut bands = vec![f64::NAN; layout.packed_len()];
    let offsets = layout.packed_offsets().to_vec();
    let mut segments = Vec::new();
    for i in 0..parts {
        let s = Segment::forward(&layout, i, layout.segment_of(x, i))
            .unwrap()
            .expect("ordinary magnitudes");
        for (b, at, v) in s.own_bands() {
            let dst = &mut bands[offsets[b] + at..offsets[b] + at + v.len()];
            assert!(dst.iter().all(|d| d.is_nan()), "band {b} written twice");
            dst.copy_from_slice(v);
        }
        segments.push(s);
    }
    assert!(
        bands.iter().all(|v| !v.is_nan()),
        "every coefficient owned once"
    );
    let decision = decide(&layout, bands.clone(), o).unwrap();
    // The shared form of step 2: each part's bands' statistics, then the decision from them.
    let offsets = layout.packed_offsets();
    let mut stats = vec![None; offsets.len() - 2];
    for i in 0..parts {
        for m in layout.stats_bands(i) {
            let band = &bands[offsets[m]..offsets[m + 1]];
            assert!(stats[m - 1].is_none(), "scale {m} dealt twice");
            stats[m - 1] = Some(BandStats::of(band, &mut vec![0.0; band.len()]));
        }
    }
    let stats: Vec<BandStats> = stats
        .into_iter()
        .map(|s| s.expect("every scale dealt"))
        .collect();
    match decide_from_stats(&layout, &stats, o) {
        Ok(d) => assert_eq!(d, decision, "from the statistics"),
        Err(e) => assert!(!Layout::decides_from_stats(o), "{e}"),
    }
    let mut out = vec![f64::NAN; x.len()];
    for s in segments {
        let owned = layout.owned(s.part());
        let (buf, r) = s.reconstruct(o, &decision.thresholds);
        out[owned].copy_from_slice(&buf[r]);
    }
    (bands, decision, out)
}

#[test]
fn segments_give_the_whole_signals_bands_model_and_output() {
    let cases: &[(&str, usize, usize)] = &[
        ("db10", 5, 2),
        ("db10", 5, 3),
        ("haar", 2, 2),
        ("db2", 3, 4),
        ("sym8", 6, 2),
        ("coif5", 4, 3),
        ("db20", 5, 2),
    ];
    for &(wavelet, level, parts) in cases {
        let mut o = options(wavelet, level, Rule::Fractal, ThresholdFn::Soft);
        o.estimate.robust = parts == 3;
        let w = Wavelet::new(wavelet).unwrap();
        let margin = (1 << level) * (2 * w.rec_lo().len() + 4);
        // Parts just long enough, and one block of 2^J more than a round number.
        let n = (parts * 4 * margin).next_multiple_of(1 << level) + (1 << level);
        let x = signal(n, 7 + level as u64);
        let (bands, decision, out) = by_segments(&x, &o, parts);
        let dwt = Dwt::new(&w, n, level).unwrap();
        let mut want = vec![0.0; dwt.packed_len()];
        let mut scratch = vec![0.0; dwt.packed_scratch_len()];
        dwt.decompose_packed(&x, &mut want, &mut scratch).unwrap();
        let what = format!("{wavelet} J={level} parts={parts} n={n}");
        assert_same(&bands, &want, &format!("{what} bands"));
        let whole = denoise(&x, &o).unwrap();
        assert_eq!(decision.model, whole.model, "{what} model");
        assert_eq!(decision.thresholds, whole.thresholds, "{what} thresholds");
        assert_eq!(decision.warnings, whole.warnings, "{what} warnings");
        assert_same(&out, &whole.signal, &format!("{what} output"));
    }
}

#[test]
fn segments_follow_every_rule_and_threshold_function() {
    let n = 1 << 15;
    let x = signal(n, 3);
    let rules = [
        (Rule::Universal, NoiseLevel::FinestMad),
        (Rule::LevelMad, NoiseLevel::FinestMad),
        (Rule::Sure, NoiseLevel::LevelMad),
        (Rule::Bayes, NoiseLevel::Model),
    ];
    for (rule, noise) in rules {
        for f in [ThresholdFn::Soft, ThresholdFn::Hard, ThresholdFn::Garrote] {
            let mut o = options("db4", 4, rule, f);
            o.estimate.noise_level = noise;
            o.estimate.robust = rule == Rule::Bayes;
            let (_, decision, out) = by_segments(&x, &o, 2);
            let whole = denoise(&x, &o).unwrap();
            assert_eq!(decision.model, whole.model, "{rule:?} {f:?}");
            assert_eq!(decision.thresholds, whole.thresholds, "{rule:?} {f:?}");
            assert_same(&out, &whole.signal, &format!("{rule:?} {f:?}"));
        }
    }
}

#[test]
fn what_the_segments_do_not_cover_is_none() {
    let n = 1 << 16;
    let base = DenoiseOptions::default();
    assert!(Layout::new(n, &base, 2).unwrap().is_some());
    let mut wiener = base.clone();
    wiener.rule = Rule::Wiener;
    let mut swt = base.clone();
    swt.estimate.transform = Transform::Swt;
    let mut symmetric = base.clone();
    symmetric.estimate.mode = Mode::Symmetric;
    let mut detrend = base.clone();
    detrend.estimate.detrend = Detrend::Linear;
    for o in [&wiener, &swt, &symmetric, &detrend] {
        assert!(Layout::new(n, o, 2).unwrap().is_none(), "{o:?}");
    }
    // One part, a length that is not a multiple of 2^J, parts shorter than 4 margins.
    assert!(Layout::new(n, &base, 1).unwrap().is_none());
    assert!(Layout::new(n + 1, &base, 2).unwrap().is_none());
    assert!(Layout::new(4 * 32 * 44 * 2 - 32, &base, 2)
        .unwrap()
        .is_none());
    // The options' errors are the pipeline's.
    let mut bad = base.clone();
    bad.estimate.wavelet = "db99".into();
    let e = Layout::new(n, &bad, 2).unwrap_err().to_string();
    assert_eq!(e, denoise(&signal(64, 1), &bad).unwrap_err().to_string());
    // A bad sample or magnitudes that need scaling: the segment declines.
    let layout = Layout::new(n, &base, 2).unwrap().unwrap();
    let mut x = signal(n, 5);
    x[10] = f64::NAN;
    assert!(Segment::forward(&layout, 0, layout.segment_of(&x, 0))
        .unwrap()
        .is_none());
    let huge: Vec<f64> = signal(n, 5).iter().map(|v| v * 1e200).collect();
    assert!(Segment::forward(&layout, 1, layout.segment_of(&huge, 1))
        .unwrap()
        .is_none());
    let short = vec![0.0; 10];
    assert!(Segment::forward(&layout, 0, short).is_err());
}
