//! One signal denoised in segments that may run at the same time (the npm package's
//! `denoiseParallel` runs one per worker thread), with the result of [`super::denoise`].
//!
//! # Layout
//! Part i of a [`Layout`] owns the samples `[bounds[i], bounds[i + 1])`, multiples of 2^J.
//! Its segment is that range extended by [`Layout::margin`] samples on each side, taken
//! circularly (the periodized transform wraps around). The segment's own periodized DWT has
//! the signal's coefficients wherever its wrap cannot reach:
//! - forward: an output of level j reads level j − 1 within F/2 of twice its index (F taps),
//!   so at most F/2 + 2 coefficients of each level are wrong at each end of the segment;
//! - inverse: a sample of level j − 1 reads the coefficients of level j within F/2 of half
//!   its index, so the wrong region at most doubles and grows by F per level, at most
//!   2^J (3F/2 + 2) samples at each end of the reconstruction.
//!
//! The margin is 2^J (2F + 4) samples, beyond both. Every output is computed by the same
//! operations on the same values as in the whole signal's transform, so the owned
//! coefficients and samples are the same bits (`tests/segments.rs` checks it, against
//! [`super::denoise`] and [`crate::dwt::Dwt::decompose_packed`]).
//!
//! # Steps
//! 1. Each part: [`Segment::forward`] (the segment's signal check and forward levels), then
//!    [`Segment::own_bands`], its owned coefficients, which the caller copies into one packed
//!    buffer for the whole signal ([`crate::dwt::Dwt::packed_offsets`] of n samples).
//! 2. Once, on the assembled bands: [`decide`], the fit and the thresholds, as `denoise`.
//!    For the rules that need no more than each band's MAD and Σ d² (`fractal`, `universal`,
//!    `level-mad`: [`Layout::decides_from_stats`]) the parts can share this step instead:
//!    each computes [`BandStats::of`] the bands [`Layout::stats_bands`] gives it, and
//!    [`decide_from_stats`] finishes from those.
//! 3. Each part: [`Segment::reconstruct`] with the thresholds: its owned output samples.
//!
//! Configurations the segments do not cover ([`Layout::new`] returns `None`): other
//! transforms and modes, detrending, the `wiener` rule, n not a multiple of 2^J, segments
//! shorter than 4 margins, and signals that need scaling or hold a bad sample
//! ([`Segment::forward`] returns `None`). The caller runs [`super::denoise`] for those.

use super::prepared::{from_packed, inverse_thresholded};
use super::{decide as decide_bands, decision_warnings, fit_stats};
use super::{BandStats, DenoiseOptions, Detrend, Estimate, Mode, Transform};
use crate::dwt::Dwt;
use crate::error::Result;
use crate::threshold::Rule;
use crate::wavelet::Wavelet;
use std::ops::Range;

/// How an n-sample signal is cut into parts (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Layout {
    n: usize,
    level: usize,
    margin: usize,
    bounds: Vec<usize>,
    offsets: Vec<usize>,
    /// The whole signal's transform warnings (those `denoise` reports without a model).
    plan_warnings: Vec<String>,
    wavelet: Wavelet,
}

impl Layout {
    /// The layout of `parts` segments of an n-sample signal denoised with `o`, or `None` when
    /// the segments do not cover this configuration (module docs).
    ///
    /// # Errors
    /// The errors `denoise` gives for the options (unknown wavelet, bad level, …).
    pub fn new(n: usize, o: &DenoiseOptions, parts: usize) -> Result<Option<Layout>> {
        let e = &o.estimate;
        let wavelet = Wavelet::new(&e.wavelet)?;
        // The same checks and errors as the pipeline's.
        let plan = super::transform::Plan::new(&wavelet, n, e.level, e.transform, e.mode)?;
        let super::transform::Plan::Periodic(dwt) = &plan else {
            return Ok(None);
        };
        let offsets = dwt.packed_offsets();
        let plan_warnings = plan.warnings().to_vec();
        let supported = parts >= 2
            && o.rule != Rule::Wiener
            && e.transform == Transform::Dwt
            && e.mode == Mode::Periodization
            && e.detrend == Detrend::None;
        let block = 1usize << e.level;
        let margin = block * (2 * wavelet.rec_lo().len() + 4);
        if !supported || n % block != 0 || n / parts < 4 * margin {
            return Ok(None);
        }
        let blocks = n / block;
        let bounds = (0..=parts).map(|i| i * blocks / parts * block).collect();
        Ok(Some(Layout {
            n,
            level: e.level,
            margin,
            bounds,
            offsets,
            plan_warnings,
            wavelet,
        }))
    }

    /// The number of parts.
    pub fn parts(&self) -> usize {
        self.bounds.len() - 1
    }

    /// The samples part `i` owns.
    pub fn owned(&self, i: usize) -> Range<usize> {
        self.bounds[i]..self.bounds[i + 1]
    }

    /// Samples added on each side of an owned range to make its segment.
    pub fn margin(&self) -> usize {
        self.margin
    }

    /// The length of part `i`'s segment: its owned samples plus two margins.
    pub fn segment_len(&self, i: usize) -> usize {
        self.owned(i).len() + 2 * self.margin
    }

    /// Where part `i`'s segment comes from: `(start, len)` ranges of the signal, in the
    /// segment's order (one or two: the first and last parts wrap around).
    pub fn sources(&self, i: usize) -> Vec<Range<usize>> {
        let (n, m) = (self.n, self.margin);
        let start = (self.bounds[i] + n - m) % n;
        let len = self.segment_len(i);
        let first = start..n.min(start + len);
        let rest = 0..(start + len).saturating_sub(n);
        [first, rest]
            .into_iter()
            .filter(|r| !r.is_empty())
            .collect()
    }

    /// Part `i`'s segment copied out of the whole signal `x` (what a caller with the signal
    /// at hand passes to [`Segment::forward`]).
    pub fn segment_of(&self, x: &[f64], i: usize) -> Vec<f64> {
        // A buffer with the huge-page advice: with 4 KiB pages, the page faults of threads
        // filling their segments at once took longer than the forward levels.
        let mut seg = crate::alloc::for_filling(self.segment_len(i));
        for r in self.sources(i) {
            seg.extend_from_slice(&x[r]);
        }
        seg
    }

    /// The length of the whole signal's packed bands ([`Dwt::packed_len`]: n, since n is a
    /// multiple of 2^J).
    pub fn packed_len(&self) -> usize {
        self.n
    }

    /// Whether [`decide_from_stats`] covers `o`'s rule (`fractal`, `universal`, `level-mad`).
    pub fn decides_from_stats(o: &DenoiseOptions) -> bool {
        matches!(o.rule, Rule::Fractal | Rule::Universal | Rule::LevelMad)
    }

    /// The detail scales m (1 = coarsest .. J) whose [`BandStats`] part `i` computes: the
    /// bands dealt longest first, each to the part with the fewest values so far (with two
    /// parts, the finest band to one and the others to the other).
    pub fn stats_bands(&self, i: usize) -> Vec<usize> {
        let mut load = vec![0usize; self.parts()];
        let mut mine = Vec::new();
        for m in (1..=self.level).rev() {
            let len = self.offsets[m + 1] - self.offsets[m];
            let (p, _) = load.iter().enumerate().min_by_key(|&(_, l)| *l).unwrap();
            load[p] += len;
            if p == i {
                mine.push(m);
            }
        }
        mine
    }

    /// Where each band starts in the whole signal's packed bands ([`Dwt::packed_offsets`]).
    pub fn packed_offsets(&self) -> &[usize] {
        &self.offsets
    }
}

/// One part's segment after the forward transform.
#[derive(Debug, Clone)]
pub struct Segment {
    dwt: Dwt,
    part: usize,
    owned: Range<usize>,
    margin: usize,
    bands: Vec<f64>,
    chain: Vec<f64>,
}

impl Segment {
    /// The forward levels of part `part`'s segment `x` ([`Layout::segment_of`], length
    /// [`Layout::segment_len`]). `None` when the segment holds a NaN or infinite sample or
    /// magnitudes that `denoise` would rescale: the caller then runs `denoise` itself, which
    /// reports or handles them for the whole signal.
    ///
    /// # Errors
    /// [`crate::Error::LengthMismatch`] for a segment of the wrong length.
    pub fn forward(layout: &Layout, part: usize, x: Vec<f64>) -> Result<Option<Segment>> {
        let len = layout.segment_len(part);
        if x.len() != len {
            return Err(crate::Error::LengthMismatch {
                what: format!("segment {part}"),
                expected: len,
                got: x.len(),
            });
        }
        if crate::scale::checked_exponent(&x) != Ok(0) {
            return Ok(None);
        }
        let dwt = Dwt::new(&layout.wavelet, len, layout.level)?;
        let mut chain = x;
        let total = dwt.packed_len();
        let mut bands = crate::alloc::for_filling(total);
        dwt.forward_packed(None, &mut chain, &mut bands.spare_capacity_mut()[..total]);
        // SAFETY: forward_packed wrote all `total` values (see its docs).
        unsafe { bands.set_len(total) };
        Ok(Some(Segment {
            dwt,
            part,
            owned: layout.owned(part),
            margin: layout.margin,
            bands,
            chain,
        }))
    }

    /// The part this segment belongs to.
    pub fn part(&self) -> usize {
        self.part
    }

    /// The owned coefficients of each band b (0 = cA_J, m = 1 .. J the detail scales, coarsest
    /// first): `(b, index, values)`, to be copied to `offsets[b] + index` of the whole
    /// signal's packed bands ([`Layout::packed_offsets`]).
    pub fn own_bands(&self) -> Vec<(usize, usize, &[f64])> {
        let level = self.dwt.level();
        let offsets = self.dwt.packed_offsets();
        (0..=level)
            .map(|b| {
                // Band b holds level j's coefficients: cA_J and cD_J (b ≤ 1), else cD_(J+1−b).
                let j = if b == 0 { level } else { level + 1 - b };
                let (lo, hi) = (self.margin >> j, (self.margin + self.owned.len()) >> j);
                (
                    b,
                    self.owned.start >> j,
                    &self.bands[offsets[b] + lo..offsets[b] + hi],
                )
            })
            .collect()
    }

    /// The inverse of the segment with each detail coefficient of scale m thresholded by
    /// `o.threshold` at `thresholds[m − 1]` ([`Decision::thresholds`]): the segment's
    /// samples, of which the returned range is the owned part.
    pub fn reconstruct(self, o: &DenoiseOptions, thresholds: &[f64]) -> (Vec<f64>, Range<usize>) {
        let Segment {
            dwt,
            bands,
            mut chain,
            margin,
            owned,
            ..
        } = self;
        inverse_thresholded(&dwt, &bands, &mut chain, Some((o.threshold, thresholds)));
        (chain, margin..margin + owned.len())
    }
}

/// What [`decide`] finds: `denoise`'s result without the signal.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    /// The fitted model, as [`super::Denoised::model`].
    pub model: Option<Estimate>,
    /// t_m, index m − 1, as [`super::Denoised::thresholds`] and for [`Segment::reconstruct`].
    pub thresholds: Vec<f64>,
    /// As [`super::Denoised::warnings`].
    pub warnings: Vec<String>,
}

/// Step 2: the fit and the thresholds from the whole signal's packed bands (`bands`, of
/// [`Layout::packed_len`] values, assembled from every part's [`Segment::own_bands`]).
///
/// # Errors
/// The fit's errors, as `denoise`; [`crate::Error::LengthMismatch`] for a wrong `bands`.
pub fn decide(layout: &Layout, bands: Vec<f64>, o: &DenoiseOptions) -> Result<Decision> {
    let mut p = from_packed(bands, layout.n, &o.estimate)?;
    let (model, thresholds, warnings) = decide_bands(&mut p, o)?;
    Ok(Decision {
        model,
        thresholds,
        warnings,
    })
}

/// Step 2 from each detail band's statistics (`stats[m − 1]`, [`BandStats::of`] the band of
/// scale m in the assembled bands), for the rules [`Layout::decides_from_stats`] covers; the
/// same decision as [`decide`].
///
/// # Errors
/// The fit's errors, as `denoise`; [`crate::Error::InvalidParameter`] for another rule or a
/// wrong number of bands.
pub fn decide_from_stats(
    layout: &Layout,
    stats: &[BandStats],
    o: &DenoiseOptions,
) -> Result<Decision> {
    let level = layout.level;
    let counts: Vec<usize> = layout
        .offsets
        .windows(2)
        .skip(1)
        .map(|w| w[1] - w[0])
        .collect();
    let lens_match = stats.len() == level && stats.iter().zip(&counts).all(|(s, &c)| s.len == c);
    if !Layout::decides_from_stats(o) || !lens_match {
        return Err(crate::Error::InvalidParameter {
            name: "stats",
            reason: "the statistics path covers the fractal, universal and level-mad rules, one entry per detail band".into(),
        });
    }
    // k = 0 (Segment::forward declines data that need scaling): nothing to unscale.
    let model = if o.rule.needs_model() {
        Some(fit_stats(
            stats,
            &counts,
            layout.n,
            &layout.plan_warnings,
            &o.estimate,
        )?)
    } else {
        None
    };
    let mads: Vec<f64> = stats.iter().map(|s| s.mad).collect();
    let thresholds = super::rules::from_mads(o.rule, &mads, level, layout.n, model.as_ref())
        .expect("a rule decides_from_stats covers");
    let warnings = decision_warnings(&model, &layout.plan_warnings);
    Ok(Decision {
        model,
        thresholds,
        warnings,
    })
}
