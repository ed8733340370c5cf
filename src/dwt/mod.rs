//! Multilevel periodized discrete wavelet transform, equal to PyWavelets'
//! `pywt.wavedec(x, wavelet, mode='periodization', level=J)` and `pywt.waverec(...)[:n]`.
//!
//! # Conventions
//! - **Order.** Coefficients come coarsest first: `approx` is cA_J, and `details[0]` is the
//!   coarsest detail band cD_J, `details[J − 1]` the finest cD_1 — PyWavelets' list
//!   `[cA_J, cD_J, ..., cD_1]` with the approximation split off.
//! - **Scale index.** `details[m − 1]` is scale m, with m = 1 the coarsest and m = J the
//!   finest (Wornell's convention, used by the noise model). Scale m has
//!   N(m) ≈ n / 2^(J − m + 1) coefficients.
//! - **Lengths.** Level j has ceil(L_(j−1) / 2) coefficients, L_0 = n: an odd length is
//!   extended by repeating its last sample, as PyWavelets does. Reconstruction returns
//!   exactly n samples (PyWavelets returns n + 1 for odd n).
//! - **Energy.** The transform is orthonormal on the extended signal: when 2^J divides n,
//!   Σ x² equals the sum of squares of all coefficients.
//! - **Levels.** 1 ≤ J ≤ floor(log2 n). Levels above PyWavelets' `dwt_max_level` (where the
//!   filter wraps around the signal more than once) are allowed and listed in
//!   [`Dwt::warnings`].

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
mod block_portable;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod block_simd128;
mod kernel;
mod mode;
mod packed;
mod symmetric;

pub use mode::Mode;
pub use symmetric::SymmetricDwt;

use crate::error::{check_signal, Error, Result};
use crate::wavelet::Wavelet;
use kernel::{as_out, forward_level, inverse_level};

/// Wavelet coefficients of a J-level decomposition, coarsest first.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Coeffs {
    /// Approximation band cA_J.
    pub approx: Vec<f64>,
    /// Detail bands, `details[m − 1]` = scale m, m = 1 (coarsest, cD_J) .. J (finest, cD_1).
    pub details: Vec<Vec<f64>>,
}

impl Coeffs {
    /// The number of levels J.
    pub fn level(&self) -> usize {
        self.details.len()
    }
}

/// A transform plan for one wavelet, signal length and level. Plan once, run many times.
#[derive(Debug, Clone)]
pub struct Dwt {
    wavelet: Wavelet,
    length: usize,
    level: usize,
    /// `lengths[j]` = approximation length after j levels, `lengths[0]` = n.
    lengths: Vec<usize>,
    warnings: Vec<String>,
}

/// The largest level a signal of `n` samples allows here, floor(log2 n) (0 for n ≤ 1).
pub fn max_level(n: usize) -> usize {
    if n == 0 {
        0
    } else {
        n.ilog2() as usize
    }
}

impl Dwt {
    /// Plans a `level`-level transform of signals of `length` samples.
    ///
    /// # Errors
    /// [`Error::EmptySignal`] for length 0; [`Error::InvalidLevel`] when level is 0 or
    /// 2^level > length.
    pub fn new(wavelet: &Wavelet, length: usize, level: usize) -> Result<Dwt> {
        if length == 0 {
            return Err(Error::EmptySignal);
        }
        let max = max_level(length);
        if level == 0 || level > max {
            return Err(Error::InvalidLevel { level, max, length });
        }
        let mut lengths = vec![length];
        for j in 0..level {
            lengths.push(lengths[j].div_ceil(2));
        }
        let mut warnings = Vec::new();
        let pywt_max = wavelet.max_level_without_wrap(length);
        if level > pywt_max {
            warnings.push(format!(
                "level {level} is above PyWavelets' dwt_max_level ({pywt_max}) for {length} samples and the {}-tap {} filter: the filter wraps around the coarse bands more than once, so their coefficients mix distant samples",
                wavelet.len(),
                wavelet.name()
            ));
        }
        Ok(Dwt {
            wavelet: wavelet.clone(),
            length,
            level,
            lengths,
            warnings,
        })
    }

    /// The wavelet.
    pub fn wavelet(&self) -> &Wavelet {
        &self.wavelet
    }

    /// The signal length n.
    pub fn length(&self) -> usize {
        self.length
    }

    /// The number of levels J.
    pub fn level(&self) -> usize {
        self.level
    }

    /// Warnings about the plan (for example a level above PyWavelets' `dwt_max_level`).
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// N(m): number of coefficients of detail band m (1 = coarsest .. J = finest).
    /// The approximation band has `band_len(1)` coefficients too. `None` unless 1 ≤ m ≤ J.
    pub fn band_len(&self, m: usize) -> Option<usize> {
        (1..=self.level)
            .contains(&m)
            .then(|| self.lengths[self.level + 1 - m])
    }

    fn len_of(&self, m: usize) -> usize {
        self.lengths[self.level + 1 - m]
    }

    /// Length of the scratch slice the `_with_scratch` methods need: the first approximation
    /// band, ceil(n/2) values (the levels stream through small buffers of their own).
    pub fn scratch_len(&self) -> usize {
        self.length.div_ceil(2)
    }

    /// Empty coefficient arrays of the right lengths, for [`Dwt::decompose_with_scratch`].
    pub fn make_coeffs(&self) -> Coeffs {
        Coeffs {
            approx: vec![0.0; self.len_of(1)],
            details: (1..=self.level)
                .map(|m| vec![0.0; self.len_of(m)])
                .collect(),
        }
    }

    /// Decomposes `x` (allocating).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] when `x.len()` is not the planned length;
    /// [`Error::NonFinite`] for a NaN or infinite sample.
    pub fn decompose(&self, x: &[f64]) -> Result<Coeffs> {
        let mut out = self.make_coeffs();
        let mut scratch = vec![0.0; self.scratch_len()];
        self.decompose_with_scratch(x, &mut out, &mut scratch)?;
        Ok(out)
    }

    /// Decomposes `x` into `out` (from [`Dwt::make_coeffs`]) using `scratch`
    /// (at least [`Dwt::scratch_len`] values; contents overwritten).
    ///
    /// # Errors
    /// As [`Dwt::decompose`], and [`Error::LengthMismatch`] for wrongly sized `out`/`scratch`.
    pub fn decompose_with_scratch(
        &self,
        x: &[f64],
        out: &mut Coeffs,
        scratch: &mut [f64],
    ) -> Result<()> {
        self.check_len("signal", self.length, x.len())?;
        check_signal(x)?;
        self.check_coeffs(out)?;
        self.check_scratch(scratch, self.scratch_len())?;
        let (lo, hi) = (self.wavelet.rec_lo(), self.wavelet.rec_hi());
        // Level 1 reads x; each level writes its approximation over its input in `scratch`.
        for j in 1..=self.level {
            let m = self.level + 1 - j; // detail of level j is scale m
            let src = (j == 1).then_some(x);
            forward_level(
                src,
                scratch,
                self.lengths[j - 1],
                lo,
                hi,
                as_out(&mut out.details[m - 1]),
            );
        }
        out.approx
            .copy_from_slice(&scratch[..self.lengths[self.level]]);
        Ok(())
    }

    /// Reconstructs the n-sample signal from `coeffs` (allocating).
    ///
    /// # Errors
    /// [`Error::LengthMismatch`] when a band does not have the planned length.
    pub fn reconstruct(&self, coeffs: &Coeffs) -> Result<Vec<f64>> {
        self.check_coeffs(coeffs)?;
        let mut out = vec![0.0; self.length];
        self.inverse_into(coeffs, &mut out);
        Ok(out)
    }

    /// Reconstructs into `out` (n values). `scratch` (at least [`Dwt::scratch_len`] values) is
    /// checked but no longer used: the levels run in place in `out`.
    ///
    /// # Errors
    /// As [`Dwt::reconstruct`].
    pub fn reconstruct_with_scratch(
        &self,
        coeffs: &Coeffs,
        out: &mut [f64],
        scratch: &mut [f64],
    ) -> Result<()> {
        self.check_coeffs(coeffs)?;
        self.check_len("output", self.length, out.len())?;
        self.check_scratch(scratch, self.scratch_len())?;
        self.inverse_into(coeffs, out);
        Ok(())
    }

    /// The inverse levels, in place in `out` (n values; `coeffs` checked).
    fn inverse_into(&self, coeffs: &Coeffs, out: &mut [f64]) {
        let (lo, hi) = (self.wavelet.rec_lo(), self.wavelet.rec_hi());
        // The levels expand in place in `out`: cA_J, then cA_(J−1) over it, ... the signal.
        out[..self.lengths[self.level]].copy_from_slice(&coeffs.approx);
        for j in (1..=self.level).rev() {
            let m = self.level + 1 - j;
            inverse_level(
                out,
                self.lengths[j],
                self.lengths[j - 1],
                lo,
                hi,
                &coeffs.details[m - 1],
                |w| w,
            );
        }
    }

    fn check_scratch(&self, scratch: &[f64], needed: usize) -> Result<()> {
        if scratch.len() < needed {
            return Err(Error::LengthMismatch {
                what: "scratch".into(),
                expected: needed,
                got: scratch.len(),
            });
        }
        Ok(())
    }

    fn check_coeffs(&self, c: &Coeffs) -> Result<()> {
        if c.details.len() != self.level {
            return Err(Error::LengthMismatch {
                what: "number of detail bands".into(),
                expected: self.level,
                got: c.details.len(),
            });
        }
        self.check_len("approximation band", self.len_of(1), c.approx.len())?;
        for m in 1..=self.level {
            let what = format!("detail band m = {m}");
            let (expected, got) = (self.len_of(m), c.details[m - 1].len());
            if expected != got {
                return Err(Error::LengthMismatch {
                    what,
                    expected,
                    got,
                });
            }
        }
        Ok(())
    }

    fn check_len(&self, what: &str, expected: usize, got: usize) -> Result<()> {
        if expected != got {
            return Err(Error::LengthMismatch {
                what: what.to_string(),
                expected,
                got,
            });
        }
        Ok(())
    }
}

/// `pywt.wavedec(x, wavelet, mode='periodization', level)` in one call.
///
/// # Errors
/// As [`Dwt::new`] and [`Dwt::decompose`].
pub fn wavedec(x: &[f64], wavelet: &Wavelet, level: usize) -> Result<Coeffs> {
    Dwt::new(wavelet, x.len(), level)?.decompose(x)
}

/// `pywt.waverec(coeffs, wavelet, mode='periodization')[:length]` in one call.
///
/// # Errors
/// As [`Dwt::new`] and [`Dwt::reconstruct`].
pub fn waverec(coeffs: &Coeffs, wavelet: &Wavelet, length: usize) -> Result<Vec<f64>> {
    Dwt::new(wavelet, length, coeffs.level())?.reconstruct(coeffs)
}
