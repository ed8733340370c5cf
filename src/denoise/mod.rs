//! The seed's pipeline: transform, fit the 1/f + white model, threshold per scale,
//! reconstruct (Zhang & Deng 2004, Acta Electronica Sinica 32(1)).
//!
//! 1. Optionally remove a trend ([`Detrend`]).
//! 2. Periodized DWT, J levels ([`crate::dwt`]).
//! 3. Fit (β, σ², σ_w²) by maximum likelihood on the detail bands ([`crate::noise`]).
//! 4. Threshold each detail band m with its own t_m ([`crate::threshold`]); the approximation
//!    band is kept unchanged.
//! 5. Inverse DWT, add the trend back.
//!
//! That is the default ([`Preset::ZhangDeng2004`]). The options extend each step:
//! - [`EstimateOptions::transform`]: the decimated DWT or the stationary transform
//!   ([`Transform::Swt`], translation-invariant);
//! - [`EstimateOptions::mode`]: PyWavelets' `periodization` or `symmetric` boundary;
//! - [`EstimateOptions::robust`]: fit the model to robust per-scale variances
//!   (MAD_m / 0.6745)² instead of mean squares, so that motion in the log does not inflate
//!   the coarse-scale σ_m (the classic fit is reported beside it, [`Estimate::classic`]);
//! - [`DenoiseOptions::rule`] and [`DenoiseOptions::threshold`]: the rules `fractal`,
//!   `universal`, `level-mad`, `sure`, `bayes` and the functions soft, hard, garrote;
//!   [`EstimateOptions::noise_level`] gives `sure` and `bayes` their σ_m;
//! - the rule `wiener` replaces step 4 by the two-stage empirical Wiener filter: a pilot
//!   denoising by another rule, then each detail coefficient times θ̂² / (θ̂² + σ_m²), θ̂ the
//!   pilot's coefficient ([`WienerOptions`]).
//!
//! Units: σ², σ_w², variances and model variances are in (signal unit)²; thresholds are in
//! the signal unit, on the scale of the decimated transform's coefficients (for the SWT:
//! PyWavelets' `norm=False` coefficients; divide by 2^(j/2), j = J + 1 − m, for
//! `norm=True`). Scale m = 1 is the coarsest detail band, m = J the finest.

mod detrend;
mod prepared;
mod preset;
mod rules;
pub mod segments;
#[cfg(not(target_arch = "wasm32"))]
pub mod threads;
mod transform;
mod wiener;

pub use crate::dwt::Mode;
pub use crate::threshold::NoiseLevel;
pub use detrend::Detrend;
pub use preset::Preset;
pub use transform::Transform;
pub use wiener::WienerOptions;

use crate::error::{Error, Result};
use crate::noise::{fit, FitOptions, Method, ScaleStat};
use crate::threshold::{mad_and_sum_sq_in, universal_factor, Rule, ThresholdFn, MAD_TO_SIGMA};
use prepared::{prepare, Input, Prepared};
use serde::Serialize;

/// Options of [`estimate`]. Defaults: db10, J = 5, every detail scale, `ml`, tolerance 1e-12,
/// no detrending, classic (mean-square) fit, periodized DWT, noise level `finest-mad`.
#[derive(Debug, Clone, PartialEq)]
pub struct EstimateOptions {
    /// PyWavelets name of the wavelet (default `"db10"`).
    pub wavelet: String,
    /// Number of levels J (default 5).
    pub level: usize,
    /// The scales m (1 = coarsest .. J) used in the fit; `None` = all (default).
    pub scales: Option<Vec<usize>>,
    /// Fit method, iterations and tolerance.
    pub fit: FitOptions,
    /// Trend removed before the transform (default none).
    pub detrend: Detrend,
    /// Fit the model to the robust per-scale variances (MAD_m / 0.6745)² instead of the mean
    /// squares s_m (default false, the seed's classic fit). The count N(m) and the rest of
    /// the fit are unchanged. On pure Gaussian noise both estimate the same σ_m²; when the
    /// log contains motion, the few large coefficients it adds barely move the median, so
    /// the coarse-scale σ_m are not inflated.
    pub robust: bool,
    /// The transform (default the decimated DWT).
    pub transform: Transform,
    /// The boundary mode (default periodization).
    pub mode: Mode,
    /// Where the `sure` and `bayes` rules take σ_m from (default one MAD of the finest band);
    /// [`NoiseLevel::Model`] fits the model (classic or robust, as `robust` says).
    pub noise_level: NoiseLevel,
}

impl Default for EstimateOptions {
    fn default() -> Self {
        EstimateOptions {
            wavelet: "db10".into(),
            level: 5,
            scales: None,
            fit: FitOptions::default(),
            detrend: Detrend::None,
            robust: false,
            transform: Transform::Dwt,
            mode: Mode::Periodization,
            noise_level: NoiseLevel::FinestMad,
        }
    }
}

/// One detail scale of a fitted model.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct ScaleRow {
    /// Scale index m (1 = coarsest).
    pub m: usize,
    /// N(m), the number of coefficients (for the SWT, the number of independent ones: the
    /// decimated band's length).
    pub count: usize,
    /// s_m = R_m / N(m), the mean square of the coefficients (not a centred variance).
    pub variance: f64,
    /// (MAD_m / 0.6745)², the robust variance (MAD = median |d|, not centred). Much smaller
    /// than `variance` at a scale means a few large coefficients there: motion, steps.
    pub robust_variance: f64,
    /// σ_m² = σ² β^(−m) + σ_w².
    pub model_variance: f64,
    /// t_m = σ_m √(2 ln n).
    pub threshold: f64,
    /// Whether this scale took part in the fit.
    pub used: bool,
}

/// The fitted 1/f + white noise model of a signal.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Estimate {
    /// β = 2^γ.
    pub beta: f64,
    /// γ = log2 β, the spectral exponent of the 1/f^γ part.
    pub gamma: f64,
    /// σ² of the fractal part (depends on the wavelet and J).
    pub sigma2: f64,
    /// σ_w², the white-noise variance.
    pub sigma_w2: f64,
    /// The log-likelihood L at the estimate.
    pub log_likelihood: f64,
    /// EM + Newton iterations.
    pub iterations: usize,
    /// Whether the stopping rule was met.
    pub converged: bool,
    /// Parameters on an edge of the domain: a subset of `beta`, `sigma2`, `sigmaW2`.
    pub boundary: Vec<String>,
    /// Anything the user should know (identifiability, levels, non-convergence).
    pub warnings: Vec<String>,
    /// Per-scale table, m = 1 .. J.
    pub scales: Vec<ScaleRow>,
    /// Fit method used (`ml` or `em`).
    pub method: String,
    /// Whether the fit used the robust variances (MAD_m / 0.6745)² ([`EstimateOptions::robust`]).
    pub robust: bool,
    /// The classic (mean-square) fit of the same bands, beside a robust one; `None` when this
    /// estimate is itself the classic fit.
    pub classic: Option<FitSummary>,
}

/// The parameters of one fit, reported beside another.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct FitSummary {
    /// β = 2^γ.
    pub beta: f64,
    /// γ = log2 β.
    pub gamma: f64,
    /// σ² of the fractal part.
    pub sigma2: f64,
    /// σ_w², the white-noise variance.
    pub sigma_w2: f64,
    /// The log-likelihood L at the estimate.
    pub log_likelihood: f64,
    /// Whether the stopping rule was met.
    pub converged: bool,
    /// σ_m² = σ² β^(−m) + σ_w², m = 1 .. J.
    pub model_variances: Vec<f64>,
}

/// Options of [`denoise`]. Defaults: the seed's configuration — db10, J = 5, periodized DWT,
/// classic fit, soft, `fractal`, no detrending ([`Preset::ZhangDeng2004`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct DenoiseOptions {
    /// Wavelet, level, scales, fit and detrending, as for [`estimate`].
    pub estimate: EstimateOptions,
    /// Threshold function (default soft).
    pub threshold: ThresholdFn,
    /// Threshold rule (default fractal).
    pub rule: Rule,
    /// The pilot rule and stage-2 wavelet of the `wiener` rule (ignored by the others).
    pub wiener: WienerOptions,
}

/// The result of [`denoise`].
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Denoised {
    /// The filtered signal, same length as the input.
    pub signal: Vec<f64>,
    /// The fitted model (rule `fractal`, and `sure`/`bayes` with noise level `model`).
    pub model: Option<Estimate>,
    /// t_m per scale, index m − 1.
    pub thresholds: Vec<f64>,
    /// Warnings from the transform and the fit.
    pub warnings: Vec<String>,
}

/// Brings an estimate made on data divided by 2^k back to the original units: variances
/// times 4^k, thresholds times 2^k, L − k ln 2 · Σ N(m) over the fitted scales.
///
/// # Errors
/// [`Error::InvalidParameter`] (`signal`) when a variance overflows f64.
fn unscale(e: &mut Estimate, k: i32) -> Result<()> {
    use crate::scale::ldexp;
    if k == 0 {
        return Ok(());
    }
    let fitted = e.sigma2 > 0.0 || e.sigma_w2 > 0.0;
    e.sigma2 = ldexp(e.sigma2, 2 * k);
    e.sigma_w2 = ldexp(e.sigma_w2, 2 * k);
    let mut n_used = 0usize;
    for r in &mut e.scales {
        r.variance = ldexp(r.variance, 2 * k);
        r.model_variance = ldexp(r.model_variance, 2 * k);
        r.robust_variance = ldexp(r.robust_variance, 2 * k);
        r.threshold = ldexp(r.threshold, k);
        if r.used {
            n_used += r.count;
        }
    }
    let shift = f64::from(k) * std::f64::consts::LN_2 * n_used as f64;
    if e.log_likelihood != f64::MAX {
        e.log_likelihood -= shift;
    }
    if let Some(c) = e.classic.as_mut() {
        c.sigma2 = ldexp(c.sigma2, 2 * k);
        c.sigma_w2 = ldexp(c.sigma_w2, 2 * k);
        c.model_variances
            .iter_mut()
            .for_each(|v| *v = ldexp(*v, 2 * k));
        if c.log_likelihood != f64::MAX {
            c.log_likelihood -= shift;
        }
    }
    let finite = e.sigma2.is_finite()
        && e.sigma_w2.is_finite()
        && e.log_likelihood.is_finite()
        && e.scales
            .iter()
            .all(|r| r.variance.is_finite() && r.model_variance.is_finite());
    if !finite {
        return Err(Error::InvalidParameter {
            name: "signal",
            reason: format!(
                "its fitted noise variances (about 2^{} (signal unit)^2) exceed the range of f64; the noise model needs magnitudes below about 1e150 (rescale the signal, e.g. change its unit)",
                2 * k
            ),
        });
    }
    if fitted && e.sigma2 == 0.0 && e.sigma_w2 == 0.0 {
        e.warnings.push(format!(
            "the fitted noise variances (about 2^{} (signal unit)^2) are below the range of f64 and are reported as 0; thresholds and the denoised signal are exact",
            2 * k
        ));
    }
    Ok(())
}

fn selected_scales(o: &EstimateOptions) -> Result<Vec<usize>> {
    let Some(s) = &o.scales else {
        return Ok((1..=o.level).collect());
    };
    let mut v = s.clone();
    v.sort_unstable();
    v.dedup();
    if v.len() != s.len() {
        return Err(Error::InvalidParameter {
            name: "scales",
            reason: format!("must not repeat a scale, got {s:?}"),
        });
    }
    if let Some(&bad) = v.iter().find(|&&m| m == 0 || m > o.level) {
        return Err(Error::InvalidParameter {
            name: "scales",
            reason: format!("scale {bad} is not a detail scale of a {}-level transform (valid: 1 = coarsest .. {} = finest)", o.level, o.level),
        });
    }
    if v.len() < 2 {
        return Err(Error::InvalidParameter {
            name: "scales",
            reason: format!("at least 2 scales are needed to fit the 1/f + white model, got {s:?}"),
        });
    }
    Ok(v)
}

/// The classic statistic (R_m over the effective count N(m)) of band m, from its length and
/// its sum of squares.
fn classic_stat(m: usize, len: usize, sum_sq: f64, count: usize) -> ScaleStat {
    let s = ScaleStat {
        m,
        count: len,
        sum_sq,
    };
    if count == len {
        s
    } else {
        ScaleStat {
            m,
            count,
            sum_sq: s.mean_square() * count as f64,
        }
    }
}

/// The robust statistic: N(m) (MAD_m / 0.6745)² in place of R_m.
fn robust_stat(m: usize, mad_m: f64, count: usize) -> ScaleStat {
    let v = mad_m / MAD_TO_SIGMA;
    ScaleStat {
        m,
        count,
        sum_sq: v * v * count as f64,
    }
}

fn fit_model(p: &mut Prepared, o: &EstimateOptions) -> Result<Estimate> {
    let bands = p.bands.details();
    // One read of each band: its MAD and the classic statistic, m = 1 .. J.
    let stats: Vec<BandStats> = bands
        .iter()
        .map(|d| BandStats::of(d, &mut p.work))
        .collect();
    fit_stats(&stats, &p.counts, p.n, p.plan.warnings(), o)
}

/// What the fit needs of one detail band: its length, median |d| and Σ d².
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BandStats {
    /// The band's length.
    pub len: usize,
    /// median |d| (not centred), as [`crate::threshold::mad`].
    pub mad: f64,
    /// Σ d², in the band's order (the bits of [`crate::noise::ScaleStat::from_coeffs`]).
    pub sum_sq: f64,
}

impl BandStats {
    /// The statistics of one band, with one read of it; `work` (at least `d.len()` values)
    /// is overwritten.
    pub fn of(d: &[f64], work: &mut [f64]) -> BandStats {
        let (mad, sum_sq) = mad_and_sum_sq_in(d, work);
        BandStats {
            len: d.len(),
            mad,
            sum_sq,
        }
    }
}

/// The fit from each detail band's statistics (`stats[m − 1]`), the counts N(m), the signal
/// length and the transform's warnings; in the units of the bands (not unscaled).
fn fit_stats(
    stats: &[BandStats],
    counts: &[usize],
    n: usize,
    plan_warnings: &[String],
    o: &EstimateOptions,
) -> Result<Estimate> {
    let used = selected_scales(o)?;
    let mads: Vec<f64> = stats.iter().map(|s| s.mad).collect();
    let all_classic: Vec<ScaleStat> = (1..=o.level)
        .map(|m| {
            let s = stats[m - 1];
            classic_stat(m, s.len, s.sum_sq, counts[m - 1])
        })
        .collect();
    let classic: Vec<ScaleStat> = used.iter().map(|&m| all_classic[m - 1]).collect();
    let f = if o.robust {
        let robust: Vec<ScaleStat> = used
            .iter()
            .map(|&m| robust_stat(m, mads[m - 1], counts[m - 1]))
            .collect();
        fit(&robust, &o.fit)?
    } else {
        fit(&classic, &o.fit)?
    };
    let factor = universal_factor(n);
    let scales: Vec<ScaleRow> = (1..=o.level)
        .map(|m| {
            let s = all_classic[m - 1];
            let mv = f.model.scale_variance(m);
            let r = mads[m - 1] / MAD_TO_SIGMA;
            ScaleRow {
                m,
                count: s.count,
                variance: s.mean_square(),
                robust_variance: r * r,
                model_variance: mv,
                threshold: mv.sqrt() * factor,
                used: used.contains(&m),
            }
        })
        .collect();
    let mut warnings: Vec<String> = plan_warnings.to_vec();
    warnings.extend(f.warnings.iter().cloned());
    let classic = if o.robust {
        let c = fit(&classic, &o.fit)?;
        let inflated: Vec<usize> = scales
            .iter()
            .filter(|s| s.used && s.variance > 4.0 * s.robust_variance)
            .map(|s| s.m)
            .collect();
        if !inflated.is_empty() {
            warnings.push(format!(
                "at scales {inflated:?} the mean square exceeds 4 times the robust variance: the log likely contains motion there, which the robust fit discounts and the classic fit does not"
            ));
        }
        Some(FitSummary {
            beta: c.model.beta,
            gamma: c.model.gamma(),
            sigma2: c.model.sigma2,
            sigma_w2: c.model.sigma_w2,
            log_likelihood: c.log_likelihood,
            converged: c.converged,
            model_variances: (1..=o.level).map(|m| c.model.scale_variance(m)).collect(),
        })
    } else {
        None
    };
    Ok(Estimate {
        beta: f.model.beta,
        gamma: f.model.gamma(),
        sigma2: f.model.sigma2,
        sigma_w2: f.model.sigma_w2,
        log_likelihood: f.log_likelihood,
        iterations: f.iterations,
        converged: f.converged,
        boundary: f.boundary.iter().map(|b| b.name().to_string()).collect(),
        warnings,
        scales,
        method: match o.fit.method {
            Method::Ml => "ml",
            Method::Em => "em",
        }
        .into(),
        robust: o.robust,
        classic,
    })
}

/// Fits the 1/f + white noise model to the detail bands of `x`.
///
/// # Errors
/// Bad signals ([`Error::EmptySignal`], [`Error::NonFinite`]), levels
/// ([`Error::InvalidLevel`]), names ([`Error::UnknownName`]) and options
/// ([`Error::InvalidParameter`]).
pub fn estimate(x: &[f64], o: &EstimateOptions) -> Result<Estimate> {
    run_estimate(Input::Borrowed(x), o)
}

/// [`estimate`] taking the signal by value: with the periodized DWT its buffer holds the
/// approximations, so the only other memory is one buffer of about n values (the bands).
///
/// # Errors
/// As [`estimate`].
pub fn estimate_owned(x: Vec<f64>, o: &EstimateOptions) -> Result<Estimate> {
    run_estimate(Input::Owned(x), o)
}

fn run_estimate(x: Input<'_>, o: &EstimateOptions) -> Result<Estimate> {
    let mut p = prepare(x, o)?;
    let mut e = fit_model(&mut p, o)?;
    unscale(&mut e, p.k)?;
    Ok(e)
}

/// Denoises `x` by thresholding its detail bands (see the module docs).
///
/// With the periodized DWT the pipeline needs, beyond `x` and the returned signal, one
/// scratch buffer of about n values.
///
/// # Errors
/// As [`estimate`].
pub fn denoise(x: &[f64], o: &DenoiseOptions) -> Result<Denoised> {
    run_denoise(Input::Borrowed(x), o)
}

/// [`denoise`] taking the signal by value: with the periodized DWT its buffer is transformed
/// in place and returned as [`Denoised::signal`], so the only other memory is one
/// buffer of about n values (the npm package calls this one).
///
/// # Errors
/// As [`estimate`].
pub fn denoise_owned(x: Vec<f64>, o: &DenoiseOptions) -> Result<Denoised> {
    run_denoise(Input::Owned(x), o)
}

fn run_denoise(x: Input<'_>, o: &DenoiseOptions) -> Result<Denoised> {
    if o.rule == Rule::Wiener {
        return wiener::run_wiener(x, o);
    }
    let mut p = prepare(x, &o.estimate)?;
    let (model, thresholds, warnings) = decide(&mut p, o)?;
    let k = p.k;
    let signal = p.reconstruct(Some((o.threshold, &thresholds)))?;
    let mut thresholds = thresholds;
    crate::scale::apply(&mut thresholds, k);
    Ok(Denoised {
        signal,
        model,
        thresholds,
        warnings,
    })
}

/// Steps 3–4 on transformed bands: the model when the rule needs one (in the signal's units),
/// the thresholds t_m, index m − 1, in the units of the prepared data (divided by 2^k), and
/// the warnings.
fn decide(
    p: &mut Prepared,
    o: &DenoiseOptions,
) -> Result<(Option<Estimate>, Vec<f64>, Vec<String>)> {
    let wants_model = o.rule.needs_model()
        || (o.rule.uses_noise_level() && o.estimate.noise_level == NoiseLevel::Model);
    let mut model = if wants_model {
        Some(fit_model(p, &o.estimate)?)
    } else {
        None
    };
    let thresholds = rules::thresholds(
        o.rule,
        o.estimate.noise_level,
        &p.bands.details(),
        &p.counts,
        p.n,
        model.as_ref(),
        &mut p.work,
    );
    if let Some(e) = model.as_mut() {
        unscale(e, p.k)?;
    }
    let warnings = decision_warnings(&model, p.plan.warnings());
    Ok((model, thresholds, warnings))
}

/// A decision's warnings: the model's (which include the transform's), else the transform's.
fn decision_warnings(model: &Option<Estimate>, plan_warnings: &[String]) -> Vec<String> {
    match model {
        Some(e) => e.warnings.clone(),
        None => plan_warnings.to_vec(),
    }
}
