//! Threshold functions and the rules that choose thresholds per scale.
//!
//! Functions (Donoho 1995, IEEE Trans. IT 41(3), doi:10.1109/18.382009), as in
//! `pywt.threshold`:
//! - soft: η_t(w) = sgn(w) · max(|w| − t, 0);
//! - hard: η_t(w) = w when |w| ≥ t, else 0;
//! - garrote (non-negative garrote, Gao 1998, J. Comput. Graph. Stat. 7(4),
//!   doi:10.1080/10618600.1998.10474789): η_t(w) = w · max(1 − t²/w², 0), that is
//!   w − t²/w for |w| > t, else 0.
//!
//! Rules, each giving one threshold per detail scale m = 1 (coarsest) .. J (finest), with
//! n the signal length:
//! - `fractal` (the seed's rule, Zhang & Deng 2004): t_m = σ̂_m √(2 ln n), with
//!   σ̂_m² = σ̂² β̂^(−m) + σ̂_w² from the fitted 1/f + white model;
//! - `universal` (VisuShrink): one σ = MAD(finest band) / 0.6745, t = σ √(2 ln n) at every
//!   scale;
//! - `level-mad`: σ_m = MAD(band m) / 0.6745 per scale;
//! - `sure` (SureShrink, Donoho & Johnstone 1995, per level): [`sure_threshold`];
//! - `bayes` (BayesShrink, Chang, Yu & Vetterli 2000, per level): [`bayes_threshold`];
//! - `wiener` (the two-stage empirical Wiener filter, "WienerChop": Ghael, Sayeed &
//!   Baraniuk, "Improved wavelet denoising via empirical Wiener filtering", Proc. SPIE 3169,
//!   1997): not a threshold but a gain per coefficient, [`wiener_gain`]; a pilot estimate ŝ
//!   from another rule gives the signal coefficients θ̂, and each detail coefficient of the
//!   data is multiplied by θ̂² / (θ̂² + σ_m²) (see [`crate::denoise::WienerOptions`]).
//!
//! `sure`, `bayes` and `wiener` need a noise level σ_m per scale; [`NoiseLevel`] says where it comes
//! from (one MAD of the finest band, as in the papers and scikit-image; each band's MAD; or
//! the fitted 1/f + white model).
//!
//! MAD here is median(|d|), not centred, as PyWavelets and scikit-image users expect; 0.6745
//! is the normal distribution's 0.75 quantile, so MAD / 0.6745 estimates σ of Gaussian noise.

mod bayes;
mod median;
mod sure;

pub use bayes::bayes_threshold;
pub use sure::{sure_risk, sure_threshold};

use crate::error::{unknown_name, Result};

/// The normal distribution's 0.75 quantile (rounded as in the literature and PyWavelets
/// examples): MAD / 0.6745 estimates the standard deviation of Gaussian noise. It is also the
/// consistency constant of the robust per-scale variance (MAD / 0.6745)².
pub const MAD_TO_SIGMA: f64 = 0.6745;

/// How a coefficient is shrunk towards zero.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ThresholdFn {
    /// sgn(w) · max(|w| − t, 0) (the seed's choice).
    #[default]
    Soft,
    /// w when |w| ≥ t, else 0.
    Hard,
    /// w · max(1 − t²/w², 0), PyWavelets' `garrote`.
    Garrote,
}

impl ThresholdFn {
    /// All valid names.
    pub const NAMES: [&'static str; 3] = ["garrote", "hard", "soft"];

    /// Parses `"soft"`, `"hard"` or `"garrote"`.
    ///
    /// # Errors
    /// [`crate::Error::UnknownName`] listing the valid names.
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "soft" => Ok(ThresholdFn::Soft),
            "hard" => Ok(ThresholdFn::Hard),
            "garrote" => Ok(ThresholdFn::Garrote),
            _ => Err(unknown_name("threshold function", name, &Self::NAMES)),
        }
    }

    /// The name, as [`ThresholdFn::from_name`] takes it.
    pub fn name(&self) -> &'static str {
        match self {
            ThresholdFn::Soft => "soft",
            ThresholdFn::Hard => "hard",
            ThresholdFn::Garrote => "garrote",
        }
    }

    /// η_t(w).
    #[inline]
    pub fn apply(&self, w: f64, t: f64) -> f64 {
        match self {
            ThresholdFn::Soft => {
                let a = w.abs() - t;
                if a > 0.0 {
                    a.copysign(w)
                } else {
                    0.0
                }
            }
            ThresholdFn::Hard => {
                if w.abs() >= t {
                    w
                } else {
                    0.0
                }
            }
            ThresholdFn::Garrote => {
                // As pywt: w · clip(1 − t²/|w|², 0); w = 0 gives 0 (pywt gives NaN for t = 0).
                if w == 0.0 {
                    return 0.0;
                }
                let g = 1.0 - (t * t) / (w * w);
                if g > 0.0 {
                    w * g
                } else {
                    0.0
                }
            }
        }
    }

    /// Applies η_t to every coefficient of `band` in place.
    pub fn apply_band(&self, band: &mut [f64], t: f64) {
        // One loop per function, so that each is a branch-free loop the compiler vectorises.
        match self {
            ThresholdFn::Soft => band
                .iter_mut()
                .for_each(|w| *w = ThresholdFn::Soft.apply(*w, t)),
            ThresholdFn::Hard => band
                .iter_mut()
                .for_each(|w| *w = ThresholdFn::Hard.apply(*w, t)),
            ThresholdFn::Garrote => band
                .iter_mut()
                .for_each(|w| *w = ThresholdFn::Garrote.apply(*w, t)),
        }
    }
}

/// How the per-scale thresholds are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Rule {
    /// t_m = σ̂_m √(2 ln n) from the fitted 1/f + white model (the seed's rule).
    #[default]
    Fractal,
    /// VisuShrink: one σ from the finest band's MAD.
    Universal,
    /// σ_m from each band's own MAD.
    LevelMad,
    /// SureShrink per level (Donoho & Johnstone 1995), σ_m from a [`NoiseLevel`].
    Sure,
    /// BayesShrink per level (Chang, Yu & Vetterli 2000), σ_m from a [`NoiseLevel`].
    Bayes,
    /// The two-stage empirical Wiener filter (Ghael, Sayeed & Baraniuk 1997): a pilot
    /// estimate from another rule ([`crate::denoise::WienerOptions::pilot`]), then each
    /// detail coefficient w of the data times [`wiener_gain`]`(θ̂, σ_m²)`, θ̂ the pilot's
    /// coefficient at the same place and σ_m from a [`NoiseLevel`].
    Wiener,
}

impl Rule {
    /// All valid names.
    pub const NAMES: [&'static str; 6] = [
        "bayes",
        "fractal",
        "level-mad",
        "sure",
        "universal",
        "wiener",
    ];

    /// Parses `"fractal"`, `"universal"`, `"level-mad"`, `"sure"`, `"bayes"` or `"wiener"`.
    ///
    /// # Errors
    /// [`crate::Error::UnknownName`] listing the valid names.
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "fractal" => Ok(Rule::Fractal),
            "universal" => Ok(Rule::Universal),
            "level-mad" => Ok(Rule::LevelMad),
            "sure" => Ok(Rule::Sure),
            "bayes" => Ok(Rule::Bayes),
            "wiener" => Ok(Rule::Wiener),
            _ => Err(unknown_name("threshold rule", name, &Self::NAMES)),
        }
    }

    /// The name, as [`Rule::from_name`] takes it.
    pub fn name(&self) -> &'static str {
        match self {
            Rule::Fractal => "fractal",
            Rule::Universal => "universal",
            Rule::LevelMad => "level-mad",
            Rule::Sure => "sure",
            Rule::Bayes => "bayes",
            Rule::Wiener => "wiener",
        }
    }

    /// Whether the rule always needs the fitted noise model (`sure` and `bayes` need it only
    /// with [`NoiseLevel::Model`]).
    pub fn needs_model(&self) -> bool {
        matches!(self, Rule::Fractal)
    }

    /// Whether the rule takes its σ_m from a [`NoiseLevel`] (`sure`, `bayes`, `wiener`).
    pub fn uses_noise_level(&self) -> bool {
        matches!(self, Rule::Sure | Rule::Bayes | Rule::Wiener)
    }
}

/// Where the `sure`, `bayes` and `wiener` rules take the noise level σ_m of scale m from. The
/// other rules fix their own: `universal` the finest MAD, `level-mad` each band's MAD, `fractal`
/// the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NoiseLevel {
    /// One σ = MAD(finest band) / 0.6745 for every scale (as in both papers and
    /// scikit-image's `denoise_wavelet`; right for white noise).
    #[default]
    FinestMad,
    /// σ_m = MAD(band m) / 0.6745 (Johnstone & Silverman 1997 for correlated noise).
    LevelMad,
    /// σ_m² = σ̂² β̂^(−m) + σ̂_w² from the fitted 1/f + white model (classic or robust fit).
    Model,
}

impl NoiseLevel {
    /// All valid names.
    pub const NAMES: [&'static str; 3] = ["finest-mad", "level-mad", "model"];

    /// Parses `"finest-mad"`, `"level-mad"` or `"model"`.
    ///
    /// # Errors
    /// [`crate::Error::UnknownName`] listing the valid names.
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "finest-mad" => Ok(NoiseLevel::FinestMad),
            "level-mad" => Ok(NoiseLevel::LevelMad),
            "model" => Ok(NoiseLevel::Model),
            _ => Err(unknown_name("noise level", name, &Self::NAMES)),
        }
    }

    /// The name, as [`NoiseLevel::from_name`] takes it.
    pub fn name(&self) -> &'static str {
        match self {
            NoiseLevel::FinestMad => "finest-mad",
            NoiseLevel::LevelMad => "level-mad",
            NoiseLevel::Model => "model",
        }
    }
}

/// The empirical Wiener gain θ̂² / (θ̂² + σ²) of a coefficient whose signal part is estimated
/// as θ̂ (signal unit) in noise of variance σ² ((signal unit)²): in [0, 1], 0 for θ̂ = 0 and
/// σ² > 0, and 1 when σ² = 0 (no noise to remove).
#[inline]
pub fn wiener_gain(theta: f64, sigma2: f64) -> f64 {
    let s = theta * theta;
    if sigma2 > 0.0 {
        s / (s + sigma2)
    } else {
        1.0
    }
}

/// √(2 ln n), the universal threshold factor; 0 for n ≤ 1.
pub fn universal_factor(n: usize) -> f64 {
    if n <= 1 {
        0.0
    } else {
        (2.0 * (n as f64).ln()).sqrt()
    }
}

/// median(|d|), not centred (the mean of the two middle values for an even count); 0 for an
/// empty band.
pub fn mad(d: &[f64]) -> f64 {
    mad_in(d, &mut vec![0.0; d.len()])
}

/// [`mad`] using `work` (at least `d.len()` values, overwritten) instead of allocating.
/// Exact; long bands take about one pass (a sampled bracket, then a selection on the few
/// values inside it). (A radix pre-pass on the top 16 bits measured 4 ms slower per
/// 2^20-sample denoise in wasm than a plain selection.)
///
/// # Panics
/// When `work` is shorter than `d`.
pub fn mad_in(d: &[f64], work: &mut [f64]) -> f64 {
    median::median_abs(d, work)
}

/// [`mad_in`] and Σ d² (as [`crate::noise::ScaleStat::from_coeffs`], the same bits) with one
/// read of the band from memory.
pub(crate) fn mad_and_sum_sq_in(d: &[f64], work: &mut [f64]) -> (f64, f64) {
    median::median_abs_and_sum_sq(d, work)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The median of |d| by sorting, the definition.
    pub(super) fn mad_by_sorting(d: &[f64]) -> f64 {
        let mut a: Vec<f64> = d.iter().map(|v| v.abs()).collect();
        a.sort_by(f64::total_cmp);
        let n = a.len();
        if n % 2 == 1 {
            a[n / 2]
        } else {
            0.5 * (a[n / 2 - 1] + a[n / 2])
        }
    }

    #[test]
    fn mad_equals_the_sorted_median() {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        for n in [1usize, 2, 3, 10, 16383, 16384, 16385, 40000, 40001, 100_000] {
            for kind in 0..5 {
                let d: Vec<f64> = (0..n)
                    .map(|i| {
                        let u = (next() >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
                        match kind {
                            0 => u,
                            1 => (u * 8.0).round(), // many ties and zeros
                            2 => u * 1e-300,
                            3 => {
                                if i % 2 == 0 {
                                    0.0
                                } else {
                                    u
                                }
                            } // half zeros
                            _ => u * (10f64).powi((i % 40) as i32 - 20), // wide range
                        }
                    })
                    .collect();
                let mut work = vec![f64::NAN; n];
                let got = mad_in(&d, &mut work);
                assert_eq!(
                    got.to_bits(),
                    mad_by_sorting(&d).to_bits(),
                    "n={n} kind={kind}"
                );
            }
        }
    }

    #[test]
    fn soft_hard_and_garrote_follow_their_formulas() {
        let s = ThresholdFn::Soft;
        assert_eq!(s.apply(3.0, 1.0), 2.0);
        assert_eq!(s.apply(-3.0, 1.0), -2.0);
        assert_eq!(s.apply(0.5, 1.0), 0.0);
        assert_eq!(s.apply(-1.0, 1.0), 0.0);
        let h = ThresholdFn::Hard;
        assert_eq!(h.apply(1.0, 1.0), 1.0);
        assert_eq!(h.apply(-0.999, 1.0), 0.0);
        assert_eq!(h.apply(-3.0, 1.0), -3.0);
        let g = ThresholdFn::Garrote;
        assert_eq!(g.apply(2.0, 1.0), 1.5);
        assert_eq!(g.apply(-4.0, 2.0), -3.0);
        assert_eq!(g.apply(1.0, 1.0), 0.0);
        assert_eq!(g.apply(-0.5, 1.0), 0.0);
        assert_eq!(g.apply(0.0, 0.0), 0.0);
        for w in [-2.5, -0.1, 0.0, 0.7, 9.0] {
            assert_eq!(s.apply(w, 0.0), w);
            assert_eq!(h.apply(w, 0.0), w);
            assert_eq!(g.apply(w, 0.0), w);
        }
    }

    #[test]
    fn mad_is_the_uncentred_median_of_magnitudes() {
        assert_eq!(mad(&[1.0, -5.0, 2.0]), 2.0);
        assert_eq!(mad(&[1.0, -4.0, 2.0, -3.0]), 2.5);
        assert_eq!(mad(&[10.0, 10.0, 10.0]), 10.0);
        assert_eq!(mad(&[]), 0.0);
    }

    #[test]
    fn names_round_trip_and_unknown_names_list_valid_ones() {
        for n in Rule::NAMES {
            assert_eq!(Rule::from_name(n).unwrap().name(), n);
        }
        for n in ThresholdFn::NAMES {
            assert_eq!(ThresholdFn::from_name(n).unwrap().name(), n);
        }
        for n in NoiseLevel::NAMES {
            assert_eq!(NoiseLevel::from_name(n).unwrap().name(), n);
        }
        let e = Rule::from_name("minimax").unwrap_err().to_string();
        assert!(
            e.contains("bayes, fractal, level-mad, sure, universal"),
            "{e}"
        );
        let e = ThresholdFn::from_name("firm").unwrap_err().to_string();
        assert!(e.contains("garrote, hard, soft"), "{e}");
        let e = NoiseLevel::from_name("x").unwrap_err().to_string();
        assert!(e.contains("finest-mad, level-mad, model"), "{e}");
    }
}
