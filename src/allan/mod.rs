//! Allan deviation and the IEEE Std 952-1997 / IEEE Std 647 noise terms of a gyro.
//!
//! Two steps, each a free function:
//!
//! 1. [`overlapping_adev`]: the overlapping Allan deviation of rate samples at fs Hz, for a
//!    [`TauSet`] (octave, decade, all, or explicit τ in seconds). It equals
//!    `allantools.oadev(x, rate=fs, data_type='freq', taus=...)` (method.md §8): mean
//!    removed, angle θ_0 = 0, θ_k = τ0 Σ Ω_i, σ²(τ) = Σ (θ_(k+2m) − 2θ_(k+m) + θ_k)² /
//!    (2τ² (N + 1 − 2m)), points with fewer than 2 terms dropped, error = σ/√count.
//! 2. [`noise_terms`]: quantization Q, angle random walk N, bias instability B, rate random
//!    walk K and rate ramp R, both as classic slope readings and as a weighted non-negative
//!    least-squares fit of σ²(τ) = 3Q²/τ² + N²/τ + (2 ln2/π)B² + K²τ/3 + R²τ²/2. How the
//!    regions are chosen and how the points are weighted is in [`terms`].
//!
//! # Units
//!
//! τ is always in seconds. σ is in the unit of the input rate. Terms are reported in data
//! sheet units chosen by [`RateUnit`]: for deg/s or deg/h input, Q in deg, N in deg/√h, B in
//! deg/h, K in deg/h/√h, R in deg/h²; for rad/s input everything stays SI (rad, rad/√s,
//! rad/s, rad/s/√s, rad/s²). The table of factors is in [`units`].
//!
//! Nothing returned is ever NaN: a constant signal gives an all-zero deviation and every
//! term absent (`present = false`, value 0).
//!
//! # Example
//!
//! ```
//! use gyrowave::allan::{noise_terms, overlapping_adev, RateUnit, TauSet};
//! // A rate log in deg/s at 100 Hz (here a deterministic stand-in).
//! let rate: Vec<f64> = (0..10_000).map(|i| ((i * 7919) % 1000) as f64 * 1e-5).collect();
//! let a = overlapping_adev(&rate, 100.0, &TauSet::Octave)?;
//! assert_eq!(a.tau[0], 0.01);
//! let report = noise_terms(&a, RateUnit::DegPerS)?;
//! assert!(report.fit.n.value.is_finite() && report.fit.n.unit == "deg/√h");
//! # Ok::<(), gyrowave::Error>(())
//! ```

pub mod adev;
mod angle;
mod compensated;
mod kernel;
mod nnls;
mod prepass;
mod sweep;
pub mod terms;
pub mod units;

pub use adev::{overlapping_adev, AllanDeviation, TauSet};
pub use terms::{
    noise_terms, NoiseReport, NoiseTerms, Term, BIAS_FLOOR, MIN_INDEPENDENT, MIN_SPAN, SLOPE_BAND,
};
pub use units::{arw_from_white_variance, RateUnit};
