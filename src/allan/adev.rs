//! The overlapping Allan deviation of rate samples, and the sets of averaging times.
//!
//! # Convention (method.md §8, IEEE Std 952-1997 Annex C, NIST SP 1065 eq. 11)
//!
//! For rate samples Ω_1 .. Ω_N at interval τ0 = 1/fs, the mean is removed first (the Allan
//! variance does not change, and a large bias would otherwise cost digits in the cumulative
//! sum). The angle has N + 1 points starting from zero, θ_0 = 0 and θ_k = τ0 Σ_(i=1..k) Ω_i,
//! and for τ = m τ0
//!
//! ```text
//! σ²(τ) = Σ_(k=0)^(n−1) (θ_(k+2m) − 2 θ_(k+m) + θ_k)² / (2 τ² n),   n = N + 1 − 2m
//! ```
//!
//! This is exactly `allantools.oadev(x, rate=fs, data_type='freq', taus=...)`, including
//! which averaging factors are kept: a point is produced only when its number of terms n
//! is at least 2, that is 1 ≤ m ≤ (N − 1)/2, so at least 3 samples are needed.
//!
//! # Precision and speed
//!
//! The mean is a compensated (Neumaier) sum. The angle is block-local (`src/allan/angle.rs`): one
//! f64 per point, the sum since the start of its block of 1024 points, plus one exact
//! double-double offset per block, so a large bias or a long record never reaches the f64
//! part. Every τ is then summed in one cache-blocked pass over the record
//! (`src/allan/sweep.rs`), whose doc comments bound the error: each second difference is within
//! u (15 Λ + 2|d|) of exact (u = 2^−53, Λ the largest block-local partial sum), whatever N.
//! The whole set costs O(N · number of τ) (so `TauSet::All` is O(N²)).

use super::angle::BlockAngle;
use super::prepass::summarize;
use super::sweep::second_difference_sums;
use crate::error::{check_signal, unknown_name, Error, Result};
use serde::Serialize;

/// Which averaging times τ = m τ0 to evaluate, generated as allantools does.
///
/// In every case the averaging factors m are kept only when 1 ≤ m ≤ (N − 1)/2 (at least two
/// terms), sorted and without duplicates.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum TauSet {
    /// m = 1, 2, 4, 8, ... (allantools `'octave'`). The default.
    #[default]
    Octave,
    /// m = 1, 2, 4, 10, 20, 40, 100, ... (allantools `'decade'`, Stable32 spacing).
    Decade,
    /// Every m = 1, 2, 3, ... (allantools `'all'`). Costs O(N²) in total: use it on short
    /// records only.
    All,
    /// Averaging times in seconds. Each is rounded to the nearest multiple of τ0,
    /// m = round(τ·fs) with ties to even (numpy's `np.round`, as allantools does), so the
    /// returned τ is m/fs and may differ from the one asked for. Values giving m < 1 (zero,
    /// negative or below τ0/2) or too few terms are dropped, duplicates after rounding are
    /// merged, and the result is sorted. NaN or infinite values are an error (allantools
    /// drops them silently), and so is an empty list.
    Explicit(Vec<f64>),
}

impl TauSet {
    /// The valid names for [`TauSet::from_name`].
    pub const NAMES: [&'static str; 3] = ["all", "decade", "octave"];

    /// Parses `"octave"`, `"decade"` or `"all"` (lower case, as allantools spells them).
    ///
    /// # Errors
    /// [`Error::UnknownName`] listing the valid names, sorted.
    pub fn from_name(name: &str) -> Result<TauSet> {
        match name {
            "octave" => Ok(TauSet::Octave),
            "decade" => Ok(TauSet::Decade),
            "all" => Ok(TauSet::All),
            _ => Err(unknown_name("tau set", name, &Self::NAMES)),
        }
    }

    /// The averaging factors m for a record of `n` rate samples at `sample_rate` Hz, sorted
    /// and unique, each with at least two terms (1 ≤ m ≤ (n − 1)/2). May be empty.
    ///
    /// # Errors
    /// [`Error::InvalidParameter`] for an empty explicit list or a non-finite τ in it.
    pub fn factors(&self, n: usize, sample_rate: f64) -> Result<Vec<usize>> {
        let max_m = n.saturating_sub(1) / 2;
        let mut m: Vec<usize> = match self {
            TauSet::Octave => {
                // allantools: 2^k for k = 0 ..= floor(log2(N + 1)); those past max_m are
                // dropped anyway, so the float log is not needed.
                std::iter::successors(Some(1usize), |&m| m.checked_mul(2))
                    .take_while(|&m| m <= max_m)
                    .collect()
            }
            TauSet::Decade => {
                let mut v = Vec::new();
                let mut p = 1usize;
                'outer: loop {
                    for k in [1usize, 2, 4] {
                        match p.checked_mul(k) {
                            Some(m) if m <= max_m => v.push(m),
                            _ => break 'outer,
                        }
                    }
                    match p.checked_mul(10) {
                        Some(q) => p = q,
                        None => break,
                    }
                }
                v
            }
            TauSet::All => (1..=max_m).collect(),
            TauSet::Explicit(taus) => {
                if taus.is_empty() {
                    return Err(Error::InvalidParameter {
                        name: "taus",
                        reason: "the explicit list of averaging times is empty".into(),
                    });
                }
                if let Some((i, t)) = taus.iter().enumerate().find(|(_, t)| !t.is_finite()) {
                    return Err(Error::InvalidParameter {
                        name: "taus",
                        reason: format!("tau[{i}] = {t} is not a finite number of seconds"),
                    });
                }
                taus.iter()
                    .map(|&t| (t * sample_rate).round_ties_even())
                    .filter(|&m| m >= 1.0 && m <= max_m as f64)
                    .map(|m| m as usize)
                    .collect()
            }
        };
        m.sort_unstable();
        m.dedup();
        Ok(m)
    }
}

/// An overlapping Allan deviation curve, one entry per averaging time, τ increasing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AllanDeviation {
    /// Averaging times τ = m/fs, in seconds.
    pub tau: Vec<f64>,
    /// Allan deviation σ(τ), in the unit of the input rate.
    pub adev: Vec<f64>,
    /// allantools' error bar σ(τ)/√count, in the unit of the input rate. It treats the
    /// overlapping terms as independent, so it is optimistic at large τ.
    pub error: Vec<f64>,
    /// Number of terms n = N + 1 − 2m in the sum (allantools' `ns`), at least 2.
    pub count: Vec<usize>,
}

impl AllanDeviation {
    /// Number of points.
    pub fn len(&self) -> usize {
        self.tau.len()
    }

    /// True when there are no points.
    pub fn is_empty(&self) -> bool {
        self.tau.is_empty()
    }
}

/// The overlapping Allan deviation of rate samples (see the module docs for the formula).
///
/// `rate` is in any rate unit (deg/s, deg/h, rad/s, ...): `adev` and `error` come out in the
/// same unit. `sample_rate` is fs in Hz (τ0 = 1/fs). The result equals
/// `allantools.oadev(rate, rate=fs, data_type='freq', taus=...)`.
///
/// # Errors
/// - [`Error::EmptySignal`] / [`Error::NonFinite`] for an empty signal or a NaN/∞ sample;
/// - [`Error::InvalidParameter`] (`sample_rate`) when fs is not a finite number > 0;
/// - [`Error::InvalidParameter`] (`rate`) for fewer than 3 samples, where no τ has two terms;
/// - [`Error::InvalidParameter`] (`taus`) for an empty or non-finite explicit list, or when
///   no τ is left after rounding and dropping (for example all too large).
pub fn overlapping_adev(rate: &[f64], sample_rate: f64, taus: &TauSet) -> Result<AllanDeviation> {
    if rate.is_empty() {
        check_signal(rate)?;
    }
    // One pass for the checks of `check_signal`, the largest |x|, constancy and the sum.
    let summary = summarize(rate);
    // Rates far from 1 (|x| up to 1e300, subnormals) are scaled by an exact power of two so
    // that the squares cannot overflow or underflow (see crate::scale).
    let k = if summary.valid {
        crate::scale::exponent_of_max(summary.max_abs)
    } else {
        // A NaN, ±∞ or too large sample: `check_signal` names the first. Otherwise the sum
        // overflowed, which takes samples near 1e300 (far above 2^300, so they are scaled).
        check_signal(rate)?;
        crate::scale::exponent(rate)
    };
    if k != 0 {
        let mut a = overlapping_adev(&crate::scale::scaled(rate, -k), sample_rate, taus)?;
        crate::scale::apply(&mut a.adev, k);
        crate::scale::apply(&mut a.error, k);
        return Ok(a);
    }
    if !(sample_rate.is_finite() && sample_rate > 0.0) {
        return Err(Error::InvalidParameter {
            name: "sample_rate",
            reason: format!("must be a finite number of Hz > 0, got {sample_rate}"),
        });
    }
    let n = rate.len();
    if n < 3 {
        return Err(Error::InvalidParameter {
            name: "rate",
            reason: format!(
                "an Allan deviation needs at least 3 samples (τ = τ0 then has 2 terms), got {n}"
            ),
        });
    }
    let factors = taus.factors(n, sample_rate)?;
    if factors.is_empty() {
        let max_m = (n - 1) / 2;
        return Err(Error::InvalidParameter {
            name: "taus",
            reason: format!(
                "no averaging time is usable: with {n} samples at {sample_rate} Hz, τ must round \
                 to m = round(τ·fs) in 1..={max_m}, i.e. τ in [{}, {}] s",
                0.5 / sample_rate,
                (max_m as f64 + 0.5) / sample_rate
            ),
        });
    }
    // A constant signal has its own value as the exact mean (so the ADEV is exactly 0).
    let mean = if summary.constant {
        rate[0]
    } else {
        summary.sum / n as f64
    };
    let angle = BlockAngle::new(rate, mean);
    let sums = second_difference_sums(&angle, &factors);
    let mut out = AllanDeviation {
        tau: Vec::with_capacity(factors.len()),
        adev: Vec::with_capacity(factors.len()),
        error: Vec::with_capacity(factors.len()),
        count: Vec::with_capacity(factors.len()),
    };
    for (m, s) in factors.into_iter().zip(sums) {
        let count = angle.len() - 2 * m;
        // θ is in units of τ0, so σ² = τ0² S / (2 τ² n) = S / (2 m² n).
        let dev = (s / (2.0 * count as f64)).sqrt() / m as f64;
        out.tau.push(m as f64 / sample_rate);
        out.adev.push(dev);
        out.error.push(dev / (count as f64).sqrt());
        out.count.push(count);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, StandardNormal};

    /// Direct O(N m) oracle: averages of Ω over adjacent windows, no cumulative sum.
    fn naive(x: &[f64], m: usize) -> f64 {
        let n = x.len();
        let mean = x.iter().sum::<f64>() / n as f64;
        let count = n + 1 - 2 * m;
        let mut s = 0.0;
        for k in 0..count {
            let a: f64 = x[k..k + m].iter().map(|v| v - mean).sum::<f64>() / m as f64;
            let b: f64 = x[k + m..k + 2 * m].iter().map(|v| v - mean).sum::<f64>() / m as f64;
            s += (b - a) * (b - a);
        }
        (s / (2.0 * count as f64)).sqrt()
    }

    fn noise(n: usize, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n).map(|_| StandardNormal.sample(&mut rng)).collect()
    }

    #[test]
    fn fast_path_equals_naive_oracle_for_every_length_and_factor() {
        for n in 3..=120 {
            let x: Vec<f64> = noise(n, n as u64).iter().map(|v| 3.0 + v).collect();
            let a = overlapping_adev(&x, 1.0, &TauSet::All).unwrap();
            assert_eq!(a.len(), (n - 1) / 2, "n={n}");
            for (i, &tau) in a.tau.iter().enumerate() {
                let m = tau as usize;
                assert_eq!(a.count[i], n + 1 - 2 * m);
                let r = naive(&x, m);
                assert!(
                    (a.adev[i] - r).abs() <= 1e-12 * r,
                    "n={n} m={m}: {} vs {r}",
                    a.adev[i]
                );
                assert!((a.error[i] - a.adev[i] / (a.count[i] as f64).sqrt()).abs() == 0.0);
            }
        }
    }

    #[test]
    fn tau_is_in_seconds_and_dev_does_not_depend_on_fs() {
        let x = noise(1000, 9);
        let a = overlapping_adev(&x, 1.0, &TauSet::Octave).unwrap();
        let b = overlapping_adev(&x, 400.0, &TauSet::Octave).unwrap();
        assert_eq!(a.adev, b.adev);
        for (ta, tb) in a.tau.iter().zip(&b.tau) {
            assert_eq!(ta / 400.0, *tb);
        }
    }

    #[test]
    fn factor_sets() {
        assert_eq!(TauSet::Octave.factors(3, 1.0).unwrap(), vec![1]);
        assert_eq!(TauSet::Octave.factors(2, 1.0).unwrap(), Vec::<usize>::new());
        assert_eq!(
            TauSet::Octave.factors(33, 1.0).unwrap(),
            vec![1, 2, 4, 8, 16]
        );
        assert_eq!(TauSet::Octave.factors(32, 1.0).unwrap(), vec![1, 2, 4, 8]);
        assert_eq!(
            TauSet::Decade.factors(1000, 1.0).unwrap(),
            vec![1, 2, 4, 10, 20, 40, 100, 200, 400]
        );
        assert_eq!(
            TauSet::Decade.factors(81, 1.0).unwrap(),
            vec![1, 2, 4, 10, 20, 40]
        );
        assert_eq!(TauSet::All.factors(9, 1.0).unwrap(), vec![1, 2, 3, 4]);
        let e = TauSet::Explicit(vec![2.5, 3.5, 0.49, 0.5, 0.51, -2.0, 4.0, 4.6, 1e300]);
        assert_eq!(e.factors(11, 1.0).unwrap(), vec![1, 2, 4, 5]);
        assert!(TauSet::Explicit(vec![]).factors(11, 1.0).is_err());
        assert!(TauSet::Explicit(vec![1.0, f64::NAN])
            .factors(11, 1.0)
            .is_err());
        assert!(TauSet::Explicit(vec![f64::INFINITY])
            .factors(11, 1.0)
            .is_err());
    }

    #[test]
    fn names() {
        assert_eq!(TauSet::from_name("decade").unwrap(), TauSet::Decade);
        assert_eq!(TauSet::from_name("octave").unwrap(), TauSet::default());
        assert_eq!(TauSet::from_name("all").unwrap(), TauSet::All);
        match TauSet::from_name("Octave") {
            Err(Error::UnknownName { valid, .. }) => assert_eq!(valid, ["all", "decade", "octave"]),
            other => panic!("{other:?}"),
        }
    }
}
