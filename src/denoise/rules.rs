//! The per-scale thresholds of each rule (see [`crate::threshold`]).

use super::Estimate;
use crate::threshold::{
    bayes_threshold, mad_in, sure_threshold, universal_factor, NoiseLevel, Rule, MAD_TO_SIGMA,
};

/// t_m, index m − 1, for `details` (scale m = 1 coarsest first) of a signal of n samples.
/// `counts` are the independent coefficient counts N(m); `model` must be given for
/// `fractal` and for [`NoiseLevel::Model`]; `work` holds at least as many values as the
/// longest band (for the MADs).
pub(crate) fn thresholds(
    rule: Rule,
    noise: NoiseLevel,
    details: &[&[f64]],
    counts: &[usize],
    n: usize,
    model: Option<&Estimate>,
    work: &mut [f64],
) -> Vec<f64> {
    let level = details.len();
    match rule {
        Rule::Fractal => from_mads(rule, &[], level, n, model).unwrap_or_default(),
        Rule::Universal => {
            // Only the finest band's MAD is used.
            let mut mads = vec![0.0; level];
            mads[level - 1] = mad_in(details[level - 1], work);
            from_mads(rule, &mads, level, n, model).unwrap_or_default()
        }
        Rule::LevelMad => {
            let mads: Vec<f64> = details.iter().map(|d| mad_in(d, work)).collect();
            from_mads(rule, &mads, level, n, model).unwrap_or_default()
        }
        // The Wiener rule has no thresholds of its own (see `super::wiener`); reached only when
        // called directly.
        Rule::Wiener => vec![0.0; level],
        Rule::Sure | Rule::Bayes => {
            let sigmas = noise_sigmas(noise, details, model, work);
            details
                .iter()
                .zip(&sigmas)
                .zip(counts)
                .map(|((d, &s), &c)| match rule {
                    Rule::Sure => sure_threshold(d, s, c),
                    _ => bayes_threshold(d, s),
                })
                .collect()
        }
    }
}

/// t_m of the rules that need no more of the bands than their MADs (`mads[m − 1]`, median
/// |d| of scale m; `fractal` needs none, `universal` the finest only), J = `level`; `None` for
/// the other rules.
pub(crate) fn from_mads(
    rule: Rule,
    mads: &[f64],
    level: usize,
    n: usize,
    model: Option<&Estimate>,
) -> Option<Vec<f64>> {
    let factor = universal_factor(n);
    Some(match rule {
        Rule::Fractal => model
            .map(|e| e.scales.iter().map(|s| s.threshold).collect())
            .unwrap_or_else(|| vec![0.0; level]),
        Rule::Universal => vec![mads[level - 1] / MAD_TO_SIGMA * factor; level],
        Rule::LevelMad => mads.iter().map(|m| m / MAD_TO_SIGMA * factor).collect(),
        _ => return None,
    })
}

/// σ_m (signal unit), index m − 1, of the noise in `details` as `noise` says: one MAD of the
/// finest band, each band's MAD, or the model's σ_m² (0 at every scale without a model);
/// `work` as for [`thresholds`].
pub(crate) fn noise_sigmas(
    noise: NoiseLevel,
    details: &[&[f64]],
    model: Option<&Estimate>,
    work: &mut [f64],
) -> Vec<f64> {
    let level = details.len();
    match noise {
        NoiseLevel::FinestMad => vec![mad_in(details[level - 1], work) / MAD_TO_SIGMA; level],
        NoiseLevel::LevelMad => details
            .iter()
            .map(|d| mad_in(d, work) / MAD_TO_SIGMA)
            .collect(),
        NoiseLevel::Model => model
            .map(|e| e.scales.iter().map(|s| s.model_variance.sqrt()).collect())
            .unwrap_or_else(|| vec![0.0; level]),
    }
}
