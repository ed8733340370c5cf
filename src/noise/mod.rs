//! The 1/f + white noise model in the wavelet domain, and its maximum-likelihood fit.
//!
//! # Model (Wornell 1993; Wornell & Oppenheim 1992)
//!
//! The detail coefficients z_n^m of the noise at scale m are modelled as independent
//! zero-mean Gaussians with
//!
//! ```text
//! σ_m² = σ² β^(−m) + σ_w²        β = 2^γ
//! ```
//!
//! where σ² β^(−m) is the variance of the fractal (1/f^γ) part and σ_w² that of the white
//! part. Given the per-scale sufficient statistics N(m) (number of coefficients) and
//! R_m = Σ_n (z_n^m)², with s_m = R_m / N(m), the observed-data log-likelihood is
//!
//! ```text
//! L(θ) = −½ Σ_m N(m) [ ln(2π σ_m²) + s_m / σ_m² ]
//! ```
//!
//! # Conventions
//!
//! - **Scale index.** m = 1 is the coarsest detail band of a J-level decomposition and m = J
//!   the finest (Wornell's convention); N(m) grows like 2^m. Any set of at least two distinct
//!   scales 1 ≤ m ≤ [`MAX_SCALE`] may be given (for example m = 3..J when the coarsest bands
//!   carry real motion).
//! - **Units.** σ² and σ_w² are in unit² of the input signal (for a gyro in deg/s, they are
//!   in (deg/s)²); β and γ are dimensionless. σ² is the fractal variance extrapolated to
//!   "m = 0", so its value depends on the wavelet and on J (the same signal analysed with
//!   J = 5 and J = 6 gives different σ², because m = 1 names a different band). The
//!   per-scale variances σ_m² = [`NoiseModel::scale_variance`] are what thresholding uses.
//! - **Domain.** σ² ≥ 0, σ_w² ≥ 0, β ∈ [0.5, 8] (γ ∈ [−1, 3]). A parameter that ends on an
//!   edge of this domain is listed in [`Fit::boundary`].
//!
//! # Methods
//!
//! - [`Method::Ml`] (default) returns the maximiser of L over the domain:
//!   1. five EM steps from the EM start (a candidate starting point);
//!   2. a grid of 101 points over ln β ∈ [ln 0.5, ln 8]; at each β, L is maximised over
//!      (σ², σ_w²) ≥ 0 with the overall level in closed form and the fractal share of the
//!      energy by a 21-point grid plus golden-section refinement (the faces σ² = 0 and
//!      σ_w² = 0 included); the best three peaks are refined in ln β by golden section;
//!   3. a damped projected Newton polish in (ln β, σ², σ_w²) from the better of the two
//!      starts, with the analytic gradient and Hessian, a Levenberg–Marquardt shift when the
//!      Hessian is not negative definite, a backtracking line search that never lets L fall,
//!      and an active set for the bounds. Near the maximum, where L can no longer resolve a
//!      step, full Newton steps continue as long as they shrink the gradient, so the
//!      parameters (not only L) converge.
//!
//!   On synthetic 1/f + white cases (γ 0.3–1.5, SNR 0.1–10, n from 4,000 to 2^20) this takes
//!   5 EM + 2 Newton iterations and matches an independent multi-start maximiser to rounding.
//! - [`Method::Em`] is the seed's plain EM (Wornell & Oppenheim 1992), kept as the reference
//!   algorithm. It never decreases L but is very slow on this model (thousands of iterations
//!   are common, tens of thousands on real logs): a fixed iteration count returns wrong
//!   parameters. See [`em_step`].
//!
//! # Boundaries and ridges
//!
//! Real logs often put the maximum on an edge or a ridge:
//!
//! - σ_w² = 0 (no white noise seen): reported in [`Fit::boundary`]. A variance that
//!   contributes less than 1e-10 of every band's σ_m² at the maximum is set to exactly 0 when
//!   that does not lower L beyond rounding (the maximum is then on the face itself).
//! - σ² = 0 (pure white noise): β then has no effect on L and is not identified; by
//!   convention the fit reports β = 1 (γ = 0) with a warning.
//! - β → 1: fractal and white noise become the same thing and only σ² + σ_w² is identified;
//!   a warning says so when |ln β| < 0.02 and σ² > 0. β stays finite and in its domain.
//! - Fewer than 3 scales: a warning says the three parameters are not all identified (with
//!   two scales a whole curve of parameters fits both bands exactly).
//! - A band with R_m = 0 next to bands with R_m > 0: the likelihood stays bounded because β is
//!   confined to [0.5, 8] (all σ_m² are then within a factor 8^(J−1) of each other), so the
//!   maximum is finite and usually on the β edge.
//! - Every R_m = 0 (a constant signal): L is unbounded (+∞ as σ_m² → 0). [`fit`] then
//!   returns σ² = σ_w² = 0, β = 1, `log_likelihood = f64::MAX` (the largest finite number,
//!   standing in for +∞ so that JSON can carry it), `converged = true`, and the warning
//!   "the signal has no variation at the fitted scales".
//!
//! In every case the per-scale variances σ_m² are identified, and the fitted values are
//! finite, never NaN.
//!
//! # Numerical scaling
//!
//! Internally every s_m is divided by a power of two close to the N-weighted mean of the s_m
//! (an exact operation), so data from subnormal to ~1e300 fit alike; σ², σ_w² and L are
//! reported in the original units. R_m itself overflows to +∞ for coefficients of about
//! 1e154 and more: [`ScaleStat::from_coeffs`] avoids intermediate overflow, but a caller with
//! such data must pre-scale them ([`fit`] rejects a non-finite `sum_sq`).
//!
//! # Consistency
//!
//! Ninness (IEEE Trans. IT 44(1), 1998, doi:10.1109/18.650986) shows that the wavelet ML
//! estimate of γ is consistent for 0 < γ < 1, and converges more slowly as γ → 1. The model
//! σ² β^(−m) is itself only approximate for real 1/f processes (it improves with more
//! vanishing moments). Rate random walk (γ = 2) is better read from the Allan deviation.
//!
//! # References
//!
//! - G. W. Wornell and A. V. Oppenheim, "Estimation of fractal signals from noisy
//!   measurements using wavelets", IEEE Trans. Signal Processing 40(3), 611–623, 1992,
//!   doi:10.1109/78.120793.
//! - G. W. Wornell, "Wavelet-based representations for the 1/f family of fractal processes",
//!   Proc. IEEE 81(10), 1428–1450, 1993, doi:10.1109/5.241506.
//! - Zhang Chuan-bin and Deng Zheng-long, "Study on wavelet filtering for signal of ring
//!   laser gyro", Acta Electronica Sinica 32(1), 2004 (the seed method).

mod em;
mod likelihood;
mod ml;
mod problem;
mod stats;

use crate::error::{unknown_name, Error, Result};
use problem::{Problem, Theta};
use std::str::FromStr;

pub use em::em_step;
pub use likelihood::log_likelihood;
#[cfg(test)]
pub(crate) use stats::sum_of_squares;
pub use stats::ScaleStat;
pub(crate) use stats::SumSq;

/// The largest scale index accepted by [`fit`] and [`em_step`] (a DWT of a signal that fits
/// in memory has fewer levels).
pub const MAX_SCALE: usize = 64;

/// The smallest β of the domain (γ = −1).
pub const BETA_MIN: f64 = 0.5;
/// The largest β of the domain (γ = 3).
pub const BETA_MAX: f64 = 8.0;

/// How [`fit`] maximises the likelihood.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// The true maximiser of L: grid over β, then a projected Newton polish (default).
    #[default]
    Ml,
    /// The seed's plain EM iteration (slow; kept as the reference algorithm).
    Em,
}

impl Method {
    /// The valid names, as accepted by [`Method::from_name`].
    pub const NAMES: [&'static str; 2] = ["em", "ml"];

    /// The method's name: `"ml"` or `"em"`.
    pub fn name(&self) -> &'static str {
        match self {
            Method::Ml => "ml",
            Method::Em => "em",
        }
    }

    /// Parses `"ml"` or `"em"` (ASCII case is ignored).
    ///
    /// # Errors
    /// [`Error::UnknownName`] with kind `"method"` and the sorted valid names.
    pub fn from_name(name: &str) -> Result<Method> {
        match name.to_ascii_lowercase().as_str() {
            "ml" => Ok(Method::Ml),
            "em" => Ok(Method::Em),
            _ => Err(unknown_name("method", name, &Self::NAMES)),
        }
    }
}

impl FromStr for Method {
    type Err = Error;
    fn from_str(s: &str) -> Result<Method> {
        Method::from_name(s)
    }
}

/// Options of [`fit`].
#[derive(Debug, Clone, PartialEq)]
pub struct FitOptions {
    /// The maximiser.
    pub method: Method,
    /// The most iterations allowed, ≥ 1. Default 1000. For [`Method::Ml`] this bounds EM
    /// warm-up steps + Newton steps (about 5 + 10 are typical); for [`Method::Em`] it bounds
    /// the EM steps, and plain EM often needs 10⁴–10⁵ (pass e.g. 100_000).
    pub max_iterations: usize,
    /// Stop when the relative change of L between iterations is below this, > 0.
    /// Default 1e-12. The change is taken relative to |L| of the internally normalised data
    /// (data divided by their mean square), so the rule does not depend on the units.
    pub tolerance: f64,
}

impl Default for FitOptions {
    fn default() -> Self {
        FitOptions {
            method: Method::Ml,
            max_iterations: 1000,
            tolerance: 1e-12,
        }
    }
}

/// The parameters θ = (β, σ², σ_w²) of the noise model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NoiseModel {
    /// β = 2^γ, in [0.5, 8] for a fitted model (dimensionless).
    pub beta: f64,
    /// σ², the fractal variance extrapolated to m = 0 (unit² of the signal), ≥ 0.
    pub sigma2: f64,
    /// σ_w², the white-noise variance (unit² of the signal), ≥ 0.
    pub sigma_w2: f64,
}

impl NoiseModel {
    /// γ = log2 β, the spectral exponent of the 1/f^γ part.
    pub fn gamma(&self) -> f64 {
        self.beta.log2()
    }

    /// σ² β^(−m), the variance of the fractal part of a coefficient at scale m.
    pub fn fractal_variance(&self, m: usize) -> f64 {
        if self.sigma2 == 0.0 {
            return 0.0;
        }
        self.sigma2 * self.beta.powf(-(m as f64))
    }

    /// σ_m² = σ² β^(−m) + σ_w², the variance of a coefficient at scale m.
    pub fn scale_variance(&self, m: usize) -> f64 {
        self.fractal_variance(m) + self.sigma_w2
    }
}

/// A parameter of [`NoiseModel`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// β.
    Beta,
    /// σ².
    Sigma2,
    /// σ_w².
    SigmaW2,
}

impl Param {
    /// `"beta"`, `"sigma2"` or `"sigmaW2"`.
    pub fn name(&self) -> &'static str {
        match self {
            Param::Beta => "beta",
            Param::Sigma2 => "sigma2",
            Param::SigmaW2 => "sigmaW2",
        }
    }
}

/// The result of [`fit`].
#[derive(Debug, Clone, PartialEq)]
pub struct Fit {
    /// The estimate.
    pub model: NoiseModel,
    /// L at the estimate, in the original units of the data (always finite; `f64::MAX`
    /// stands in for +∞ when every R_m = 0).
    pub log_likelihood: f64,
    /// EM steps + Newton steps taken. For [`Method::Ml`] the evaluations of the global search
    /// over β (grid and golden-section refinement, O(J) each, about 10⁴ in all, microseconds)
    /// are not counted.
    pub iterations: usize,
    /// True only when the stopping rule was met. For [`Method::Em`]: the relative change of L
    /// in the last step was below the tolerance (EM can meet this far from the maximum, as it
    /// crawls). For [`Method::Ml`]: the relative change of L in the last Newton step and the
    /// gain predicted for the next one (½ gᵀ(−H)⁻¹g, on the free variables) were both below
    /// the tolerance, or no representable improvement was left with that gain negligible, or
    /// L reached its absolute upper bound Σ −½ N(m) [ln(2π s_m) + 1].
    pub converged: bool,
    /// Parameters on an edge of the domain: σ² = 0, σ_w² = 0, β at 0.5 or 8.
    pub boundary: Vec<Param>,
    /// Readable notes: unidentified parameters, the β ≈ 1 ridge, no convergence, ...
    pub warnings: Vec<String>,
}

/// Fits the noise model to per-scale statistics.
///
/// `stats` may come in any order; each scale index m must appear once.
///
/// # Errors
/// [`Error::InvalidParameter`] when
/// - `stats` is empty or has fewer than 2 scales (β is then not identifiable),
/// - two entries have the same m, or an m is 0 or above [`MAX_SCALE`],
/// - a `count` is 0,
/// - a `sum_sq` is negative or not finite,
/// - `tolerance` is not finite and > 0, or `max_iterations` is 0,
/// - the fitted variances overflow f64 (data near f64::MAX spread over many scales).
pub fn fit(stats: &[ScaleStat], opts: &FitOptions) -> Result<Fit> {
    if !(opts.tolerance.is_finite() && opts.tolerance > 0.0) {
        return Err(Error::InvalidParameter {
            name: "tolerance",
            reason: format!("must be a finite number > 0, got {}", opts.tolerance),
        });
    }
    if opts.max_iterations == 0 {
        return Err(Error::InvalidParameter {
            name: "maxIterations",
            reason: "must be at least 1, got 0".into(),
        });
    }
    let p = Problem::new(stats, 2)?;
    if p.all_zero {
        return Ok(Fit {
            model: NoiseModel {
                beta: 1.0,
                sigma2: 0.0,
                sigma_w2: 0.0,
            },
            log_likelihood: f64::MAX,
            iterations: 0,
            converged: true,
            boundary: vec![Param::Sigma2, Param::SigmaW2],
            warnings: vec![
                "the signal has no variation at the fitted scales (every sum_sq is 0): the \
                 likelihood is unbounded, reported as f64::MAX; sigma2 = sigmaW2 = 0 and \
                 beta = 1 by convention"
                    .into(),
            ],
        });
    }
    let out = match opts.method {
        Method::Ml => ml::maximise(&p, opts.max_iterations, opts.tolerance),
        Method::Em => em::iterate(&p, opts.max_iterations, opts.tolerance),
    };
    finish(&p, stats, opts, out)
}

/// What a maximiser hands back, in the normalised units of [`Problem`].
pub(crate) struct Outcome {
    pub theta: Theta,
    pub iterations: usize,
    pub converged: bool,
    pub notes: Vec<String>,
}

fn finish(p: &Problem, stats: &[ScaleStat], opts: &FitOptions, out: Outcome) -> Result<Fit> {
    let th = out.theta;
    let mut warnings = out.notes;
    let mut boundary = Vec::new();
    let l_norm = likelihood::ll(p, &th);
    let fractal = th.a > 0.0;
    if fractal && (th.t <= problem::T_MIN || th.t >= problem::T_MAX) {
        boundary.push(Param::Beta);
    }
    if !fractal {
        boundary.push(Param::Sigma2);
    }
    if th.b <= 0.0 {
        boundary.push(Param::SigmaW2);
    }
    let mut model = p.to_model(&th);
    if !fractal {
        model.beta = 1.0;
    }
    if !(model.sigma2.is_finite() && model.sigma_w2.is_finite()) {
        return Err(Error::InvalidParameter {
            name: "sumSq",
            reason: "the fitted variances overflow f64; divide the signal by a constant first"
                .into(),
        });
    }
    if !fractal {
        warnings.push(
            "sigma2 = 0 (no fractal noise seen): beta and sigma2 are not identified when \
             sigma2 = 0; beta is reported as 1 (gamma = 0)"
                .into(),
        );
    } else if boundary.contains(&Param::Beta) {
        warnings.push(format!(
            "beta is at the edge of its domain [0.5, 8] (gamma = {}): the unconstrained \
             maximum lies beyond it",
            model.gamma()
        ));
    }
    if fractal && th.t.abs() < RIDGE_T {
        warnings.push(format!(
            "beta ≈ 1 (gamma = {:.4}): fractal and white noise are nearly the same here, so \
             the split of the variance between sigma2 and sigmaW2 is poorly identified (their \
             sum at each scale, sigma_m^2, is well identified)",
            model.gamma()
        ));
    }
    if p.len() < 3 {
        warnings.push(format!(
            "only {} scales for 3 parameters: beta, sigma2 and sigmaW2 are not all identified",
            p.len()
        ));
    }
    let zero: Vec<String> = stats
        .iter()
        .filter(|s| s.sum_sq == 0.0)
        .map(|s| s.m.to_string())
        .collect();
    if !zero.is_empty() {
        warnings.push(format!(
            "scales with sum_sq = 0 (m = {}): the fit keeps their variance as small as the \
             domain of beta allows",
            zero.join(", ")
        ));
    }
    if !out.converged {
        warnings.push(match opts.method {
            Method::Ml => format!(
                "the maximisation did not converge within {} iterations",
                opts.max_iterations
            ),
            Method::Em => format!(
                "EM did not converge within {} iterations: plain EM is very slow on this \
                 model and the result may be far from the maximum; use method 'ml'",
                opts.max_iterations
            ),
        });
    }
    Ok(Fit {
        model,
        log_likelihood: p.to_original_ll(l_norm),
        iterations: out.iterations,
        converged: out.converged,
        boundary,
        warnings,
    })
}

/// |ln β| below which a fit with both noises present gets the β ≈ 1 ridge warning.
const RIDGE_T: f64 = 0.02;

#[cfg(test)]
mod tests;
