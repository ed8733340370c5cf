//! The packed, in-place form of the periodized DWT: every band in one buffer, in PyWavelets'
//! `wavedec` order `[cA_J, cD_J, cD_(J−1), ..., cD_1]` (`pywt.coeffs_to_array` of a 1-D
//! decomposition), with one chain buffer of n values as the only scratch.
//!
//! # Layout
//! Band boundaries are [`Dwt::packed_offsets`]: `offsets[0] = 0` (cA_J starts),
//! `offsets[m]` the start of detail scale m (m = 1 the coarsest, cD_J .. m = J the finest,
//! cD_1), `offsets[J + 1]` = [`Dwt::packed_len`]. The packed length is n when no level has an
//! odd input; each odd input adds one value (the repeated last sample of PyWavelets'
//! extension), so it is at most n + J.
//!
//! # The chain buffer
//! The levels stream (see the kernel's docs): level j reads cA_(j−1) from the chain and
//! writes cA_j over its front, and cD_j straight to its place in the packed buffer. Level 1
//! reads the signal from the caller's slice or from the chain itself, so a signal handed over
//! by value is transformed with no copy. The inverse runs the other way: cA_J is copied to the
//! chain, each level expands it in place, and the chain ends holding the signal.

use super::kernel::{as_out, forward_level, inverse_level};
use super::Dwt;
use crate::error::{check_signal, Result};
use std::mem::MaybeUninit;

impl Dwt {
    /// Length of the packed buffer: all band lengths summed (n, plus one per odd level input).
    pub fn packed_len(&self) -> usize {
        self.lengths[self.level] + self.lengths[1..].iter().sum::<usize>()
    }

    /// Band boundaries in the packed buffer, J + 2 values: band b (0 = cA_J, m = 1 .. J the
    /// detail scales, coarsest first) is `offsets[b] .. offsets[b + 1]`.
    pub fn packed_offsets(&self) -> Vec<usize> {
        let mut offsets = vec![0, self.lengths[self.level]];
        for m in 1..=self.level {
            let last = offsets[m];
            offsets.push(last + self.len_of(m));
        }
        offsets
    }

    /// Length of the scratch slice the packed transforms need: the chain, n values.
    pub fn packed_scratch_len(&self) -> usize {
        self.length
    }

    /// Decomposes `x` (n samples) into `buf` ([`Dwt::packed_len`] values, layout in the
    /// module docs) using `scratch` (at least [`Dwt::packed_scratch_len`] values).
    ///
    /// # Errors
    /// [`crate::Error::LengthMismatch`] for wrongly sized slices; [`crate::Error::NonFinite`]
    /// for a NaN or infinite sample.
    pub fn decompose_packed(&self, x: &[f64], buf: &mut [f64], scratch: &mut [f64]) -> Result<()> {
        self.check_len("signal", self.length, x.len())?;
        check_signal(x)?;
        self.check_packed(buf, scratch)?;
        self.forward_packed(Some(x), scratch, as_out(buf));
        Ok(())
    }

    /// Decomposes the signal held in `buf[..n]` in place: afterwards `buf` (of
    /// [`Dwt::packed_len`] values) holds the packed bands.
    ///
    /// # Errors
    /// As [`Dwt::decompose_packed`].
    pub fn decompose_packed_in_place(&self, buf: &mut [f64], scratch: &mut [f64]) -> Result<()> {
        self.check_packed(buf, scratch)?;
        let n = self.length;
        check_signal(&buf[..n])?;
        scratch[..n].copy_from_slice(&buf[..n]);
        self.forward_packed(None, scratch, as_out(buf));
        Ok(())
    }

    /// Reconstructs in place: `buf` holds the packed bands; afterwards `buf[..n]` holds the
    /// n-sample signal (the rest of `buf` is left as scratch).
    ///
    /// # Errors
    /// [`crate::Error::LengthMismatch`] for wrongly sized slices.
    pub fn reconstruct_packed_in_place(&self, buf: &mut [f64], scratch: &mut [f64]) -> Result<()> {
        self.reconstruct_packed_in_place_mapped(buf, scratch, |_, w| w)
    }

    /// [`Dwt::reconstruct_packed_in_place`] of the bands with each detail coefficient w of
    /// scale m replaced by `map(m, w)` (for example a threshold), applied as the coefficient
    /// is read: no pass of its own, and `buf`'s bands are not modified before they are
    /// overwritten.
    ///
    /// # Errors
    /// As [`Dwt::reconstruct_packed_in_place`].
    pub fn reconstruct_packed_in_place_mapped<F: Fn(usize, f64) -> f64>(
        &self,
        buf: &mut [f64],
        scratch: &mut [f64],
        map: F,
    ) -> Result<()> {
        self.check_packed(buf, scratch)?;
        let n = self.length;
        self.inverse_packed(buf, scratch, map);
        buf[..n].copy_from_slice(&scratch[..n]);
        Ok(())
    }

    /// The forward levels: the signal is `x` when given, else `chain[..n]`; `chain` (n values)
    /// ends holding cA_J at its front, `bands` ([`Dwt::packed_len`] values) the packed bands.
    /// Every value of `bands` is written (the band slots partition it), so it may start
    /// uninitialised.
    pub(crate) fn forward_packed(
        &self,
        x: Option<&[f64]>,
        chain: &mut [f64],
        bands: &mut [MaybeUninit<f64>],
    ) {
        let (lo, hi) = (self.wavelet.rec_lo(), self.wavelet.rec_hi());
        let offsets = self.packed_offsets();
        for j in 1..=self.level {
            let m = self.level + 1 - j;
            let half = self.lengths[j];
            let cd = &mut bands[offsets[m]..offsets[m] + half];
            let src = if j == 1 { x } else { None };
            forward_level(src, chain, self.lengths[j - 1], lo, hi, cd);
        }
        let top = self.lengths[self.level];
        for (b, &v) in bands[..top].iter_mut().zip(&chain[..top]) {
            b.write(v);
        }
    }

    /// The inverse levels from the packed `bands`, each detail coefficient w of scale m read
    /// as `map(m, w)`: the n-sample signal is written to `chain[..n]`.
    pub(crate) fn inverse_packed<F: Fn(usize, f64) -> f64>(
        &self,
        bands: &[f64],
        chain: &mut [f64],
        map: F,
    ) {
        let (lo, hi) = (self.wavelet.rec_lo(), self.wavelet.rec_hi());
        let offsets = self.packed_offsets();
        let top = self.lengths[self.level];
        chain[..top].copy_from_slice(&bands[..top]);
        for j in (1..=self.level).rev() {
            let m = self.level + 1 - j;
            let half = self.lengths[j];
            let cd = &bands[offsets[m]..offsets[m] + half];
            inverse_level(chain, half, self.lengths[j - 1], lo, hi, cd, |w| map(m, w));
        }
    }

    fn check_packed(&self, buf: &[f64], scratch: &[f64]) -> Result<()> {
        self.check_len("packed buffer", self.packed_len(), buf.len())?;
        self.check_scratch(scratch, self.packed_scratch_len())
    }
}
