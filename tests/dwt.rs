//! The periodized DWT against PyWavelets' golden vectors, a naive oracle, and round trips.

mod common;
use common::golden::{f64s, max_abs, max_abs_diff, parse};
use common::naive_dwt;
use gyrowave::dwt::{max_level, wavedec, waverec, Coeffs, Dwt};
use gyrowave::wavelet::{wavelet_names, Wavelet};
use gyrowave::Error;

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

const FILTERS: &str = include_str!("data/pywt/filters.json");
const DWT: &str = include_str!("data/pywt/dwt.json");

fn lcg_signal(n: usize, seed: u64) -> Vec<f64> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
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
fn filters_equal_pywavelets() {
    let g = parse(FILTERS);
    let table = g["filters"].as_object().unwrap();
    assert_eq!(table.len(), wavelet_names().len());
    for name in wavelet_names() {
        let w = Wavelet::new(name).unwrap();
        let f = &table[name];
        for (key, ours) in [
            ("dec_lo", w.dec_lo()),
            ("dec_hi", w.dec_hi()),
            ("rec_lo", w.rec_lo()),
            ("rec_hi", w.rec_hi()),
        ] {
            let theirs = f64s(&f[key]);
            assert!(max_abs_diff(ours, &theirs) <= 1e-14, "{name} {key}");
        }
    }
}

#[test]
fn wavedec_and_waverec_equal_pywavelets() {
    let g = parse(DWT);
    let cases = g["cases"].as_array().unwrap();
    assert!(cases.len() > 300, "golden file has {} cases", cases.len());
    for c in cases {
        let name = c["wavelet"].as_str().unwrap();
        let level = c["level"].as_u64().unwrap() as usize;
        let x = f64s(&c["x"]);
        let tol = 1e-12 * max_abs(&x);
        let w = Wavelet::new(name).unwrap();
        let plan = Dwt::new(&w, x.len(), level).unwrap();
        let pywt_max = c["pywt_max_level"].as_u64().unwrap() as usize;
        assert_eq!(
            plan.warnings().is_empty(),
            level <= pywt_max,
            "{name} n={} level={level}",
            x.len()
        );
        let ours = plan.decompose(&x).unwrap();
        let ctx = format!("{name} n={} level={level}", x.len());
        assert!(
            max_abs_diff(&ours.approx, &f64s(&c["approx"])) <= tol,
            "approx {ctx}"
        );
        let details = c["details"].as_array().unwrap();
        assert_eq!(details.len(), level);
        for (m, d) in details.iter().enumerate() {
            assert!(
                max_abs_diff(&ours.details[m], &f64s(d)) <= tol,
                "detail m={} {ctx}",
                m + 1
            );
        }
        // waverec of PyWavelets' own coefficients.
        let theirs = Coeffs {
            approx: f64s(&c["approx"]),
            details: details.iter().map(f64s).collect(),
        };
        let rec = plan.reconstruct(&theirs).unwrap();
        assert!(
            max_abs_diff(&rec, &f64s(&c["waverec"])) <= tol,
            "waverec {ctx}"
        );
    }
}

#[test]
fn fast_path_equals_naive_oracle() {
    for name in ["haar", "db2", "db10", "db20", "sym7", "coif4"] {
        let w = Wavelet::new(name).unwrap();
        for n in (2..=70).chain([127, 128, 129, 513]) {
            let x = lcg_signal(n, n as u64);
            for level in 1..=max_level(n).min(6) {
                let (a, d) = naive_dwt::wavedec(&x, w.dec_lo(), w.dec_hi(), level);
                let ours = wavedec(&x, &w, level).unwrap();
                assert!(
                    max_abs_diff(&ours.approx, &a) <= 1e-13,
                    "{name} n={n} J={level}"
                );
                assert_eq!(ours.details.len(), d.len());
                for (m, (theirs, naive)) in ours.details.iter().zip(&d).enumerate() {
                    assert!(
                        max_abs_diff(theirs, naive) <= 1e-13,
                        "{name} n={n} J={level} m={}",
                        m + 1
                    );
                }
            }
        }
    }
}

/// Long signals, several chunks of the streaming levels at each of several levels, every
/// level transformed in place: the packed decomposition, the reconstruction, and the
/// thresholded reconstruction (mostly zero details, the inverse's skipped blocks) against the
/// naive formulas.
#[test]
fn streaming_levels_equal_the_naive_oracle_on_long_signals() {
    for name in ["db10", "sym8", "db20"] {
        let w = Wavelet::new(name).unwrap();
        for n in [1031usize, 2085, 4099, 6000] {
            let x = lcg_signal(n, 3 * n as u64 + 1);
            for level in [1, 3, 5] {
                let plan = Dwt::new(&w, n, level).unwrap();
                let (a, d) = naive_dwt::wavedec(&x, w.dec_lo(), w.dec_hi(), level);
                let mut buf = vec![f64::NAN; plan.packed_len()];
                buf[..n].copy_from_slice(&x);
                let mut scratch = vec![f64::NAN; plan.packed_scratch_len()];
                plan.decompose_packed_in_place(&mut buf, &mut scratch)
                    .unwrap();
                let offsets = plan.packed_offsets();
                assert!(
                    max_abs_diff(&buf[..offsets[1]], &a) <= 1e-13,
                    "{name} n={n} J={level}"
                );
                for m in 1..=level {
                    let band = &buf[offsets[m]..offsets[m + 1]];
                    assert!(
                        max_abs_diff(band, &d[m - 1]) <= 1e-13,
                        "{name} n={n} J={level} m={m}"
                    );
                }
                // Keep about one detail coefficient in 50 (hard threshold at the 98th
                // percentile of |d| per band), as the denoiser's thresholds do.
                let cut: Vec<f64> = d
                    .iter()
                    .map(|b| {
                        let mut s: Vec<f64> = b.iter().map(|v| v.abs()).collect();
                        s.sort_by(f64::total_cmp);
                        // Halfway between two order statistics, so that rounding cannot
                        // move a coefficient across it.
                        let i = (s.len() * 98 / 100).min(s.len() - 2);
                        0.5 * (s[i] + s[i + 1])
                    })
                    .collect();
                let kept: Vec<Vec<f64>> = d
                    .iter()
                    .zip(&cut)
                    .map(|(b, &t)| {
                        b.iter()
                            .map(|&v| if v.abs() > t { v } else { 0.0 })
                            .collect()
                    })
                    .collect();
                let want = naive_dwt::waverec(&a, &kept, w.dec_lo(), w.dec_hi(), n);
                let mut y = buf.clone();
                plan.reconstruct_packed_in_place_mapped(&mut y, &mut scratch, |m, v| {
                    if v.abs() > cut[m - 1] {
                        v
                    } else {
                        0.0
                    }
                })
                .unwrap();
                assert!(
                    max_abs_diff(&y[..n], &want) <= 1e-12,
                    "{name} n={n} J={level} sparse"
                );
                plan.reconstruct_packed_in_place(&mut buf, &mut scratch)
                    .unwrap();
                let full = naive_dwt::waverec(&a, &d, w.dec_lo(), w.dec_hi(), n);
                assert!(
                    max_abs_diff(&buf[..n], &full) <= 1e-12,
                    "{name} n={n} J={level}"
                );
                assert!(
                    max_abs_diff(&buf[..n], &x) <= 1e-11,
                    "{name} n={n} J={level}"
                );
            }
        }
    }
}

/// max_s |Σ_i h_i h_(i+2s) − δ_s|: how far a filter is from orthonormal. PyWavelets' own
/// symlet tables miss by up to 1.4e-11 (sym20), which bounds any periodized reconstruction.
fn orthonormality_defect(h: &[f64]) -> f64 {
    (0..h.len())
        .step_by(2)
        .map(|s| {
            let dot: f64 = (0..h.len() - s).map(|i| h[i] * h[i + s]).sum();
            (dot - if s == 0 { 1.0 } else { 0.0 }).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn perfect_reconstruction_every_wavelet_length_level() {
    for name in wavelet_names() {
        let w = Wavelet::new(name).unwrap();
        let defect = orthonormality_defect(w.dec_lo());
        for n in 2..=300 {
            let x = lcg_signal(n, 7 * n as u64 + 1);
            let mut scratch = Vec::new();
            for level in 1..=max_level(n) {
                let plan = Dwt::new(&w, n, level).unwrap();
                scratch.resize(plan.scratch_len(), f64::NAN); // dirty scratch must not matter
                let mut c = plan.make_coeffs();
                plan.decompose_with_scratch(&x, &mut c, &mut scratch)
                    .unwrap();
                let mut y = vec![f64::NAN; n];
                plan.reconstruct_with_scratch(&c, &mut y, &mut scratch)
                    .unwrap();
                // 1e-12 for db, coif and haar (defect ~1e-16); symlets as PyWavelets' filters allow.
                let tol = 1e-12 + 10.0 * level as f64 * defect;
                assert!(max_abs_diff(&x, &y) <= tol, "{name} n={n} J={level}");
            }
        }
    }
}

#[test]
fn energy_is_preserved_when_two_to_the_level_divides_n() {
    let w = Wavelet::new("db10").unwrap();
    for (n, level) in [(64, 6), (96, 5), (1024, 5), (1000, 3)] {
        let x = lcg_signal(n, 3);
        let c = wavedec(&x, &w, level).unwrap();
        let ex: f64 = x.iter().map(|v| v * v).sum();
        let ec: f64 = c
            .approx
            .iter()
            .chain(c.details.iter().flatten())
            .map(|v| v * v)
            .sum();
        assert!((ex - ec).abs() <= 1e-12 * ex, "n={n} J={level}");
    }
    // Otherwise the energy is that of the extended signal (last sample repeated per level).
    let x = lcg_signal(7, 5);
    let c = wavedec(&x, &w, 1).unwrap();
    let ext: f64 = x.iter().map(|v| v * v).sum::<f64>() + x[6] * x[6];
    let ec: f64 = c.approx.iter().chain(&c.details[0]).map(|v| v * v).sum();
    assert!((ext - ec).abs() <= 1e-12 * ext);
}

#[test]
fn band_lengths_and_order() {
    let w = Wavelet::new("db10").unwrap();
    let plan = Dwt::new(&w, 1000, 5).unwrap();
    // 1000 → 500 → 250 → 125 → 63 → 32: scale m = 1 is the coarsest band.
    let lens: Vec<usize> = (1..=5).map(|m| plan.band_len(m).unwrap()).collect();
    assert_eq!(plan.band_len(0), None);
    assert_eq!(plan.band_len(6), None);
    assert_eq!(lens, vec![32, 63, 125, 250, 500]);
    let c = plan.make_coeffs();
    assert_eq!(c.approx.len(), 32);
    assert_eq!(c.details[4].len(), 500);
}

#[test]
fn bad_input_gives_typed_errors() {
    let w = Wavelet::new("db10").unwrap();
    assert_eq!(wavedec(&[], &w, 1).unwrap_err(), Error::EmptySignal);
    assert!(matches!(
        wavedec(&[1.0; 10], &w, 0),
        Err(Error::InvalidLevel { level: 0, .. })
    ));
    let e = wavedec(&[1.0; 10], &w, 4).unwrap_err();
    assert_eq!(
        e,
        Error::InvalidLevel {
            level: 4,
            max: 3,
            length: 10
        }
    );
    assert!(e.to_string().contains("maximum is 3"), "{e}");
    assert!(matches!(
        wavedec(&[1.0], &w, 1),
        Err(Error::InvalidLevel { .. })
    ));
    let mut x = vec![0.0; 16];
    x[9] = f64::NAN;
    let e = wavedec(&x, &w, 2).unwrap_err();
    assert!(matches!(e, Error::NonFinite { index: 9, .. }));
    assert!(e.to_string().contains("index 9"));
    let plan = Dwt::new(&w, 16, 2).unwrap();
    assert!(matches!(
        plan.decompose(&[0.0; 15]),
        Err(Error::LengthMismatch { .. })
    ));
    let mut c = plan.make_coeffs();
    c.details[1].pop();
    let e = plan.reconstruct(&c).unwrap_err();
    assert!(e.to_string().contains("detail band m = 2"), "{e}");
    assert!(waverec(&c, &w, 16).is_err());
}

/// The packed in-place transforms hold exactly the bands of the `Coeffs` API, concatenated
/// in PyWavelets' `wavedec` order, and reconstruct exactly as it does; dirty buffers and
/// odd intermediate lengths included.
#[test]
fn packed_in_place_transforms_equal_the_band_api_bit_for_bit() {
    for name in ["haar", "db2", "db10", "sym8", "coif5", "db20"] {
        let w = Wavelet::new(name).unwrap();
        for n in (1..=130).chain([255, 256, 257, 1000, 1001, 4099]) {
            let x = lcg_signal(n, 11 * n as u64 + 5);
            for level in 1..=max_level(n).clamp(1, 8) {
                let Ok(plan) = Dwt::new(&w, n, level) else {
                    assert_eq!(n, 1);
                    continue;
                };
                let c = plan.decompose(&x).unwrap();
                let flat: Vec<f64> = c
                    .approx
                    .iter()
                    .chain(c.details.iter().flatten())
                    .copied()
                    .collect();
                let offsets = plan.packed_offsets();
                assert_eq!(plan.packed_len(), flat.len(), "{name} n={n} J={level}");
                assert_eq!(offsets.len(), level + 2);
                assert_eq!(offsets[level + 1], flat.len());
                assert!(plan.packed_len() <= n + level);
                let mut scratch = vec![f64::NAN; plan.packed_scratch_len()];
                let mut buf = vec![f64::NAN; plan.packed_len()];
                plan.decompose_packed(&x, &mut buf, &mut scratch).unwrap();
                assert!(buf == flat, "{name} n={n} J={level}: borrowed input");
                let mut inplace = vec![f64::NAN; plan.packed_len()];
                inplace[..n].copy_from_slice(&x);
                scratch.fill(f64::NAN);
                plan.decompose_packed_in_place(&mut inplace, &mut scratch)
                    .unwrap();
                assert!(inplace == flat, "{name} n={n} J={level}: in place");
                for m in 1..=level {
                    assert!(buf[offsets[m]..offsets[m + 1]] == c.details[m - 1][..]);
                }
                let y = plan.reconstruct(&c).unwrap();
                scratch.fill(f64::NAN);
                plan.reconstruct_packed_in_place(&mut inplace, &mut scratch)
                    .unwrap();
                assert!(inplace[..n] == y[..], "{name} n={n} J={level}: reconstruct");
            }
        }
    }
}

#[test]
fn packed_transforms_reject_wrong_sizes() {
    let w = Wavelet::new("db4").unwrap();
    let plan = Dwt::new(&w, 100, 3).unwrap();
    let x = lcg_signal(100, 1);
    let mut buf = vec![0.0; plan.packed_len()];
    let mut scratch = vec![0.0; plan.packed_scratch_len()];
    let short = plan.packed_scratch_len() - 1;
    for err in [
        plan.decompose_packed(&x[..99], &mut buf, &mut scratch),
        plan.decompose_packed(&x, &mut buf[..99], &mut scratch),
        plan.decompose_packed(&x, &mut buf, &mut scratch[..short]),
        plan.reconstruct_packed_in_place(&mut buf[..99], &mut scratch),
    ] {
        assert!(matches!(err, Err(Error::LengthMismatch { .. })), "{err:?}");
    }
    let mut bad = x.clone();
    bad[42] = f64::NAN;
    assert!(matches!(
        plan.decompose_packed(&bad, &mut buf, &mut scratch),
        Err(Error::NonFinite { index: 42, .. })
    ));
}
