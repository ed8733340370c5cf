//! Steps 1–2 and 5 of the pipeline: check and scale the signal, remove the trend, transform;
//! and back. The seed's transform (the periodized DWT) runs on one packed buffer in place
//! ([`crate::dwt::Dwt::decompose_packed`]): beyond the input and the output, the pipeline
//! then needs one buffer of about n values for the bands, and when the caller hands over the
//! input ([`Input::Owned`]) its buffer is the transform's chain and then holds the output.

use super::detrend;
use super::transform::Plan;
use super::EstimateOptions;
use crate::dwt::{Coeffs, Dwt};
use crate::error::Result;
use crate::threshold::ThresholdFn;
use crate::wavelet::Wavelet;

/// The signal handed to the pipeline.
pub(crate) enum Input<'a> {
    /// Borrowed: the output is a new buffer.
    Borrowed(&'a [f64]),
    /// Owned: its buffer becomes the packed coefficients, then the output.
    Owned(Vec<f64>),
}

impl Input<'_> {
    pub(crate) fn as_slice(&self) -> &[f64] {
        match self {
            Input::Borrowed(x) => x,
            Input::Owned(v) => v,
        }
    }
}

/// The coefficients the rules work on.
pub(crate) enum Bands {
    /// The periodized DWT in the packed layout; band b is `buf[offsets[b]..offsets[b + 1]]`
    /// (b = 0 the approximation, b = m the detail scale m).
    Packed {
        dwt: Dwt,
        buf: Vec<f64>,
        offsets: Vec<usize>,
    },
    /// Any other transform, one vector per band.
    Split(Coeffs),
}

impl Bands {
    /// The detail bands, mutable, scale m = 1 (coarsest) first.
    pub(crate) fn details_mut(&mut self) -> Vec<&mut [f64]> {
        match self {
            Bands::Packed { buf, offsets, .. } => {
                let end = offsets[offsets.len() - 1];
                let (_, mut rest) = buf[..end].split_at_mut(offsets[1]);
                let mut out = Vec::with_capacity(offsets.len() - 2);
                for w in offsets.windows(2).skip(1) {
                    let (band, tail) = rest.split_at_mut(w[1] - w[0]);
                    out.push(band);
                    rest = tail;
                }
                out
            }
            Bands::Split(c) => c.details.iter_mut().map(Vec::as_mut_slice).collect(),
        }
    }

    /// The detail bands, scale m = 1 (coarsest) first.
    pub(crate) fn details(&self) -> Vec<&[f64]> {
        match self {
            Bands::Packed { buf, offsets, .. } => offsets
                .windows(2)
                .skip(1)
                .map(|w| &buf[w[0]..w[1]])
                .collect(),
            Bands::Split(c) => c.details.iter().map(Vec::as_slice).collect(),
        }
    }
}

/// A transformed signal, ready for the fit and the thresholds.
pub(crate) struct Prepared {
    pub(crate) plan: Plan,
    /// The removed trend (a + b·t), to be added back.
    pub(crate) trend: (f64, f64),
    pub(crate) bands: Bands,
    /// N(m), index m − 1.
    pub(crate) counts: Vec<usize>,
    /// Scratch of at least n values (MADs); for packed bands the chain, which the inverse
    /// overwrites with the output.
    pub(crate) work: Vec<f64>,
    /// The data were divided by 2^k ([`crate::scale`]); 0 for ordinary magnitudes.
    pub(crate) k: i32,
    /// The signal length n.
    pub(crate) n: usize,
}

/// Checks, scales, detrends and transforms the signal.
///
/// # Errors
/// Bad signals, levels, names (see [`super::estimate`]).
pub(crate) fn prepare(input: Input<'_>, o: &EstimateOptions) -> Result<Prepared> {
    let x = input.as_slice();
    let n = x.len();
    let k = crate::scale::checked_exponent(x)?;
    let wavelet = Wavelet::new(&o.wavelet)?;
    let plan = Plan::new(&wavelet, n, o.level, o.transform, o.mode)?;
    let (bands, trend, work) = match &plan {
        Plan::Periodic(dwt) => {
            let total = dwt.packed_len();
            let mut bands = crate::alloc::for_filling(total);
            let slots = &mut bands.spare_capacity_mut()[..total];
            // The chain (n values) holds the signal when it is owned, scaled or detrended, and
            // each level's approximation; afterwards it is the rules' scratch, and the inverse
            // writes the output into it.
            let (chain, trend) = match input {
                Input::Borrowed(x) if k == 0 && o.detrend == detrend::Detrend::None => {
                    let mut chain = crate::alloc::zeroed(n);
                    dwt.forward_packed(Some(x), &mut chain, slots);
                    (chain, (0.0, 0.0))
                }
                input => {
                    let mut chain = match input {
                        Input::Owned(v) => v,
                        Input::Borrowed(x) => x.to_vec(),
                    };
                    crate::scale::apply(&mut chain, -k);
                    let trend = o.detrend.fit(&chain);
                    detrend::apply(&mut chain, trend, -1.0);
                    dwt.forward_packed(None, &mut chain, slots);
                    (chain, trend)
                }
            };
            // SAFETY: forward_packed wrote all `total` values (see its docs).
            unsafe { bands.set_len(total) };
            let offsets = dwt.packed_offsets();
            let dwt = dwt.clone();
            (
                Bands::Packed {
                    dwt,
                    buf: bands,
                    offsets,
                },
                trend,
                chain,
            )
        }
        _ => {
            let owned;
            let mut y: &[f64] = x;
            if k != 0 {
                owned = crate::scale::scaled(x, -k);
                y = &owned;
            }
            let trend = o.detrend.fit(y);
            let coeffs = if trend == (0.0, 0.0) {
                plan.decompose(y)?
            } else {
                let mut z = y.to_vec();
                detrend::apply(&mut z, trend, -1.0);
                plan.decompose(&z)?
            };
            let longest = coeffs.details.iter().map(Vec::len).max().unwrap_or(0);
            (Bands::Split(coeffs), trend, vec![0.0; longest])
        }
    };
    let counts = match &bands {
        Bands::Packed { offsets, .. } => offsets.windows(2).skip(1).map(|w| w[1] - w[0]).collect(),
        Bands::Split(c) => plan.counts(c),
    };
    Ok(Prepared {
        plan,
        trend,
        bands,
        counts,
        work,
        k,
        n,
    })
}

impl Prepared {
    /// Thresholds the detail bands when asked (`thresholds[m − 1]` with `f` for scale m), then
    /// the inverse transform, the trend added back and the scale undone: the output signal
    /// (for packed bands, in the same buffer).
    ///
    /// # Errors
    /// Only on an internal length mismatch.
    pub(crate) fn reconstruct(self, threshold: Option<(ThresholdFn, &[f64])>) -> Result<Vec<f64>> {
        let mut signal = match self.bands {
            Bands::Packed { dwt, buf, .. } => {
                let mut out = self.work;
                inverse_thresholded(&dwt, &buf, &mut out, threshold);
                drop(buf);
                out.truncate(self.n);
                out
            }
            Bands::Split(mut c) => {
                if let Some((f, thresholds)) = threshold {
                    for (band, &t) in c.details.iter_mut().zip(thresholds) {
                        f.apply_band(band, t);
                    }
                }
                self.plan.reconstruct(&c)?
            }
        };
        detrend::apply(&mut signal, self.trend, 1.0);
        crate::scale::apply(&mut signal, self.k);
        Ok(signal)
    }
}

/// The inverse of packed bands into `out` (the chain, at least n values), each detail
/// coefficient of scale m thresholded with `t[m − 1]` as it is read when a threshold is given:
/// no pass of its own, one monomorphised loop per threshold function.
pub(crate) fn inverse_thresholded(
    dwt: &Dwt,
    bands: &[f64],
    out: &mut [f64],
    threshold: Option<(ThresholdFn, &[f64])>,
) {
    match threshold {
        None => dwt.inverse_packed(bands, out, |_, w| w),
        Some((f, t)) => match f {
            ThresholdFn::Soft => {
                dwt.inverse_packed(bands, out, |m, w| ThresholdFn::Soft.apply(w, t[m - 1]))
            }
            ThresholdFn::Hard => {
                dwt.inverse_packed(bands, out, |m, w| ThresholdFn::Hard.apply(w, t[m - 1]))
            }
            ThresholdFn::Garrote => {
                dwt.inverse_packed(bands, out, |m, w| ThresholdFn::Garrote.apply(w, t[m - 1]))
            }
        },
    }
}

/// The prepared form of bands made elsewhere: the packed periodized DWT of an n-sample signal
/// of ordinary magnitude (k = 0) with no trend removed, as [`super::segments`] assembles it.
///
/// # Errors
/// The options' errors (see [`super::estimate`]); [`crate::Error::LengthMismatch`] when
/// `bands` does not have the packed length.
pub(crate) fn from_packed(bands: Vec<f64>, n: usize, o: &EstimateOptions) -> Result<Prepared> {
    let wavelet = Wavelet::new(&o.wavelet)?;
    let plan = Plan::new(&wavelet, n, o.level, o.transform, o.mode)?;
    let Plan::Periodic(dwt) = &plan else {
        return Err(crate::Error::InvalidParameter {
            name: "mode",
            reason: "bands assembled from segments are those of the periodized DWT".into(),
        });
    };
    if bands.len() != dwt.packed_len() {
        return Err(crate::Error::LengthMismatch {
            what: "packed bands".into(),
            expected: dwt.packed_len(),
            got: bands.len(),
        });
    }
    let offsets = dwt.packed_offsets();
    let counts = offsets.windows(2).skip(1).map(|w| w[1] - w[0]).collect();
    let dwt = dwt.clone();
    Ok(Prepared {
        plan,
        trend: (0.0, 0.0),
        bands: Bands::Packed {
            dwt,
            buf: bands,
            offsets,
        },
        counts,
        work: vec![0.0; n.div_ceil(2)],
        k: 0,
        n,
    })
}
