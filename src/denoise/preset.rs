//! Named configurations of [`super::denoise`].

use super::{DenoiseOptions, EstimateOptions, Mode, NoiseLevel, Transform, WienerOptions};
use crate::error::{unknown_name, Result};
use crate::threshold::{Rule, ThresholdFn};

/// A named, complete set of [`DenoiseOptions`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Preset {
    /// The seed's method (Zhang & Deng 2004), the default of [`super::denoise`]: db10, J = 5,
    /// periodized DWT, all five detail scales, classic (non-robust) maximum-likelihood fit of
    /// the 1/f + white model, soft thresholds t_m = σ_m √(2 ln n).
    #[default]
    ZhangDeng2004,
    /// The benchmark's previous recommendation for logs with motion, and the pilot of
    /// [`Preset::RobustSwtWiener`] (benches/quality/RESULTS.md):
    /// db10, J = 12, the stationary transform (translation-invariant), SureShrink per level
    /// with σ_m from the 1/f + white model fitted robustly ((MAD_m / 0.6745)²) to the eight
    /// finest scales m = 5 .. 12 only and extrapolated to the four coarsest, soft thresholds.
    /// The deep level takes most of the noise out of the approximation band; leaving the
    /// coarse scales, where motion dominates, out of the fit keeps their σ_m from being
    /// inflated by it. Needs at least 2^12 = 4096 samples.
    RobustSwtSure,
    /// The benchmark's recommendation (benches/quality/RESULTS.md): the two-stage empirical
    /// Wiener filter ([`Rule::Wiener`]) on top of [`Preset::RobustSwtSure`]. Stage 1 is
    /// `robust-swt-sure` itself (db10, J = 12, SWT, soft SureShrink per level, σ_m from the
    /// robust 1/f + white fit to the scales m = 5 .. 12); stage 2 takes the SWT of the log
    /// and of that pilot with sym6, fits the same robust model to the log's stage-2
    /// bands, and multiplies each detail coefficient by θ̂² / (θ̂² + σ_m²), θ̂ the pilot's
    /// coefficient. The stage-2 wavelet is sym6, chosen on the benchmark's dev draws among
    /// db10, sym6, sym8, sym10, db6, db8, coif3 and coif5. Needs at least 2^12 = 4096
    /// samples. About twice the time of `robust-swt-sure`.
    RobustSwtWiener,
}

impl Preset {
    /// All valid names.
    pub const NAMES: [&'static str; 3] =
        ["robust-swt-sure", "robust-swt-wiener", "zhang-deng-2004"];

    /// Parses a preset name.
    ///
    /// # Errors
    /// [`crate::Error::UnknownName`] listing the valid names.
    pub fn from_name(name: &str) -> Result<Self> {
        match name {
            "zhang-deng-2004" => Ok(Preset::ZhangDeng2004),
            "robust-swt-sure" => Ok(Preset::RobustSwtSure),
            "robust-swt-wiener" => Ok(Preset::RobustSwtWiener),
            _ => Err(unknown_name("preset", name, &Self::NAMES)),
        }
    }

    /// The name, as [`Preset::from_name`] takes it.
    pub fn name(&self) -> &'static str {
        match self {
            Preset::ZhangDeng2004 => "zhang-deng-2004",
            Preset::RobustSwtSure => "robust-swt-sure",
            Preset::RobustSwtWiener => "robust-swt-wiener",
        }
    }

    /// The options this preset stands for.
    pub fn options(&self) -> DenoiseOptions {
        match self {
            Preset::ZhangDeng2004 => DenoiseOptions {
                estimate: EstimateOptions {
                    wavelet: "db10".into(),
                    level: 5,
                    scales: None,
                    robust: false,
                    transform: Transform::Dwt,
                    mode: Mode::Periodization,
                    noise_level: NoiseLevel::FinestMad,
                    ..EstimateOptions::default()
                },
                threshold: ThresholdFn::Soft,
                rule: Rule::Fractal,
                wiener: WienerOptions::default(),
            },
            Preset::RobustSwtSure => DenoiseOptions {
                estimate: EstimateOptions {
                    wavelet: "db10".into(),
                    level: 12,
                    scales: Some((5..=12).collect()),
                    robust: true,
                    transform: Transform::Swt,
                    mode: Mode::Periodization,
                    noise_level: NoiseLevel::Model,
                    ..EstimateOptions::default()
                },
                threshold: ThresholdFn::Soft,
                rule: Rule::Sure,
                wiener: WienerOptions::default(),
            },
            Preset::RobustSwtWiener => DenoiseOptions {
                rule: Rule::Wiener,
                wiener: WienerOptions {
                    pilot: Rule::Sure,
                    wavelet: Some("sym6".into()),
                },
                ..Preset::RobustSwtSure.options()
            },
        }
    }
}
