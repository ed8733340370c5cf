//! The two-stage empirical Wiener filter ([`Rule::Wiener`], "WienerChop": Ghael, Sayeed &
//! Baraniuk, "Improved wavelet denoising via empirical Wiener filtering", Proc. SPIE 3169,
//! 1997; Choi & Baraniuk, "Analysis of wavelet-domain Wiener filters", IEEE-SP Symposium on
//! Time-Frequency and Time-Scale Analysis, 1998).
//!
//! 1. Pilot: ŝ = the denoising of y with [`WienerOptions::pilot`] in place of the rule, every
//!    other option unchanged (threshold function included).
//! 2. The transform of y and of ŝ, with the wavelet [`WienerOptions::wavelet`] (default the
//!    same), the same transform, mode, level and detrending. A second wavelet decorrelates
//!    the pilot's errors from the coefficients it weights.
//! 3. Each detail coefficient w of y at scale m: w · θ̂² / (θ̂² + σ_m²), θ̂ the pilot's
//!    coefficient at the same place ([`crate::threshold::wiener_gain`]), σ_m from the
//!    [`super::NoiseLevel`] measured on y's stage-2 bands (the model is fitted to them). The
//!    approximation band is kept.
//! 4. The inverse transform, the trend added back.

use super::prepared::{prepare, Input};
use super::{fit_model, rules, run_denoise, unscale, DenoiseOptions, Denoised, NoiseLevel};
use crate::error::{Error, Result};
use crate::threshold::{wiener_gain, Rule};

/// Options of the `wiener` rule ([`Rule::Wiener`]); the other rules ignore them.
/// Default: a `sure` pilot, the same wavelet in both stages.
#[derive(Debug, Clone, PartialEq)]
pub struct WienerOptions {
    /// The rule of the pilot estimate ŝ (stage 1; default `sure`), with the threshold
    /// function, noise level and every other option of the denoising; any rule but `wiener`.
    pub pilot: Rule,
    /// PyWavelets name of the wavelet of stage 2 (the Wiener gains); `None` (default) = the
    /// same as stage 1 ([`super::EstimateOptions::wavelet`]).
    pub wavelet: Option<String>,
}

impl Default for WienerOptions {
    fn default() -> Self {
        WienerOptions {
            pilot: Rule::Sure,
            wavelet: None,
        }
    }
}

/// The `wiener` rule. [`Denoised::thresholds`] are the pilot's thresholds; [`Denoised::model`]
/// is the model fitted to the stage-2 bands (noise level `model`), else the pilot's.
pub(crate) fn run_wiener(x: Input<'_>, o: &DenoiseOptions) -> Result<Denoised> {
    if o.wiener.pilot == Rule::Wiener {
        return Err(Error::InvalidParameter {
            name: "pilot",
            reason: "the pilot of the wiener rule must be another rule (e.g. sure)".into(),
        });
    }
    if let Some(w) = &o.wiener.wavelet {
        crate::wavelet::Wavelet::new(w)?; // an unknown name fails before the pilot runs
    }
    let pilot_options = DenoiseOptions {
        rule: o.wiener.pilot,
        ..o.clone()
    };
    let pilot = run_denoise(Input::Borrowed(x.as_slice()), &pilot_options)?;
    let mut stage2 = o.estimate.clone();
    if let Some(w) = &o.wiener.wavelet {
        stage2.wavelet = w.clone();
    }
    let mut p = prepare(x, &stage2)?;
    let s = prepare(Input::Owned(pilot.signal), &stage2)?;
    let mut model = if stage2.noise_level == NoiseLevel::Model {
        Some(fit_model(&mut p, &stage2)?)
    } else {
        None
    };
    let sigmas = rules::noise_sigmas(
        stage2.noise_level,
        &p.bands.details(),
        model.as_ref(),
        &mut p.work,
    );
    if let Some(e) = model.as_mut() {
        unscale(e, p.k)?;
    }
    // y was divided by 2^p.k, ŝ by 2^s.k: θ̂ in y's scaled unit is ŝ's coefficient · 2^(s.k − p.k).
    let to_y = crate::scale::ldexp(1.0, s.k - p.k);
    for ((band, theta), sigma) in p
        .bands
        .details_mut()
        .into_iter()
        .zip(s.bands.details())
        .zip(&sigmas)
    {
        let sigma2 = sigma * sigma;
        for (w, t) in band.iter_mut().zip(theta) {
            *w *= wiener_gain(t * to_y, sigma2);
        }
    }
    let mut warnings = pilot.warnings;
    let more = match &model {
        Some(e) => e.warnings.clone(),
        None => p.plan.warnings().to_vec(),
    };
    for w in more {
        if !warnings.contains(&w) {
            warnings.push(w);
        }
    }
    let signal = p.reconstruct(None)?;
    Ok(Denoised {
        signal,
        model: model.or(pilot.model),
        thresholds: pilot.thresholds,
        warnings,
    })
}
