//! The packed, in-place form of the periodized DWT: every band in one buffer, in PyWavelets'
//! `wavedec` order `[cA_J, cD_J, cD_(J−1), ..., cD_1]` (`pywt.coeffs_to_array` of a 1-D
//! decomposition), with one level's polyphase buffer (about n values) as the only scratch.
//!
//! # Layout
//! Band boundaries are [`Dwt::packed_offsets`]: `offsets[0] = 0` (cA_J starts),
//! `offsets[m]` the start of detail scale m (m = 1 the coarsest, cD_J .. m = J the finest,
//! cD_1), `offsets[J + 1]` = [`Dwt::packed_len`]. The packed length is n when no level has an
//! odd input; each odd input adds one value (the repeated last sample of PyWavelets'
//! extension), so it is at most n + J.
//!
//! # Why in place works
//! Each level copies its input into the scratch before writing its outputs (see the kernel's
//! fill/compute split). Level j reads cA_(j−1) from the front of the buffer and writes cA_j
//! back to the front and cD_j to its final place; cD_j's slot lies beyond every value a later
//! level writes. The inverse runs the same steps backwards.

use super::kernel::{fill_forward, fill_inverse_mapped, forward_from, inverse_from, wrapped_len};
use super::Dwt;
use crate::error::{check_signal, Result};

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

    /// Length of the scratch slice the packed transforms need (one level's polyphase buffer,
    /// n values and a few filter lengths).
    pub fn packed_scratch_len(&self) -> usize {
        wrapped_len(self.length, self.wavelet.len())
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
        self.forward_packed(Some(x), buf, scratch);
        Ok(())
    }

    /// Decomposes the signal held in `buf[..n]` in place: afterwards `buf` (of
    /// [`Dwt::packed_len`] values) holds the packed bands.
    ///
    /// # Errors
    /// As [`Dwt::decompose_packed`].
    pub fn decompose_packed_in_place(&self, buf: &mut [f64], scratch: &mut [f64]) -> Result<()> {
        self.check_packed(buf, scratch)?;
        check_signal(&buf[..self.length])?;
        self.forward_packed(None, buf, scratch);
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
        let (lo, hi) = (self.wavelet.rec_lo(), self.wavelet.rec_hi());
        let offsets = self.packed_offsets();
        for j in (1..=self.level).rev() {
            let m = self.level + 1 - j;
            let half = self.lengths[j];
            let start = offsets[m];
            let (ca, cd) = (&buf[..half], &buf[start..start + half]);
            fill_inverse_mapped(ca, cd, lo.len(), scratch, |w| map(m, w));
            // cA_(j−1) (lengths[j − 1] ≤ 2·half ≤ offsets[m] values) overwrites cA_j and the
            // coarser bands, which the fill has copied.
            inverse_from(half, lo, hi, scratch, &mut buf[..self.lengths[j - 1]]);
        }
        Ok(())
    }

    /// The forward levels; level 1 reads `x` when given, else `buf[..n]`.
    pub(crate) fn forward_packed(&self, x: Option<&[f64]>, buf: &mut [f64], scratch: &mut [f64]) {
        let (lo, hi) = (self.wavelet.rec_lo(), self.wavelet.rec_hi());
        let offsets = self.packed_offsets();
        for j in 1..=self.level {
            let m = self.level + 1 - j;
            let (len_in, half) = (self.lengths[j - 1], self.lengths[j]);
            match (j, x) {
                (1, Some(x)) => fill_forward(x, lo.len(), scratch),
                _ => fill_forward(&buf[..len_in], lo.len(), scratch),
            }
            let start = offsets[m];
            // cA_j at the front, cD_j at offsets[m] ≥ half (the slots do not overlap).
            let (front, rest) = buf.split_at_mut(start);
            forward_from(
                len_in,
                lo,
                hi,
                scratch,
                &mut front[..half],
                &mut rest[..half],
            );
        }
    }

    fn check_packed(&self, buf: &[f64], scratch: &[f64]) -> Result<()> {
        self.check_len("packed buffer", self.packed_len(), buf.len())?;
        self.check_scratch(scratch, self.packed_scratch_len())
    }
}
