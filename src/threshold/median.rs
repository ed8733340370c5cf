//! The median of magnitudes, median(|d|), exactly, in about one pass over a long band.
//!
//! A plain selection (`select_nth_unstable`) touches each value three to four times. For long
//! bands a deterministic sample first brackets the median: [`SAMPLE`] values at an even
//! stride give two of their order statistics, [`MARGIN`] ranks either side of the sample's
//! median. One pass over the band then counts the values below the bracket and copies those
//! inside it (about 6 % of a band whose sample is representative), and the selection runs on
//! that copy. When the counts show that the median is not inside the bracket (an
//! unrepresentative sample: a periodic band whose period divides the stride, say), the plain
//! selection runs instead. Either way the result is the exact order statistic.

use crate::noise::SumSq;
use std::cmp::Ordering;

/// Bands shorter than this use the plain selection.
const BRACKET_MIN: usize = 1 << 14;
/// Values in the sample.
const SAMPLE: usize = 4096;
/// Half-width of the bracket in sample ranks: 4 standard deviations (√SAMPLE / 2 = 32) of
/// the rank of the band's median in a random sample.
const MARGIN: usize = 128;

/// `<` as an order on values that are ≥ 0 and not NaN (|d| of finite coefficients), where it
/// is the total order: a plain comparison, cheaper than `total_cmp`.
fn order(x: &f64, y: &f64) -> Ordering {
    x.partial_cmp(y).unwrap_or(Ordering::Equal)
}

/// median(|d|), not centred (the mean of the two middle values for an even count); 0 for an
/// empty band. `work` (at least `d.len()` values) is overwritten.
///
/// # Panics
/// When `work` is shorter than `d`.
pub(crate) fn median_abs(d: &[f64], work: &mut [f64]) -> f64 {
    run(d, work, None)
}

/// [`median_abs`] and Σ d² (the bits of [`crate::noise::ScaleStat::from_coeffs`]) with one read
/// of a long band from memory: it is taken in blocks of [`FUSE`] values, each summed and
/// then counted for the bracket while it is in the cache.
///
/// # Panics
/// When `work` is shorter than `d`.
pub(crate) fn median_abs_and_sum_sq(d: &[f64], work: &mut [f64]) -> (f64, f64) {
    let mut sums = SumSq::new();
    let median = run(d, work, Some(&mut sums));
    (median, sums.finish(d))
}

/// Values per block of the fused pass: a multiple of the sum's 8 lanes (so the sum has the
/// bits of one unblocked pass), 32 KiB.
const FUSE: usize = 4096;

/// The median; when `sums` is given every value of `d` is also added to it, in order.
fn run(d: &[f64], work: &mut [f64], mut sums: Option<&mut SumSq>) -> f64 {
    if d.is_empty() {
        return 0.0;
    }
    let work = &mut work[..d.len()];
    if d.len() >= BRACKET_MIN {
        let (lo, hi) = bracket(d);
        // One pass, no branches: count the values below lo, copy those in [lo, hi] to the
        // front of `work` (the write position never passes the read position).
        let (mut below, mut inside) = (0usize, 0usize);
        for (b, block) in d.chunks(FUSE).enumerate() {
            // The values the vector pass leaves (all of them without it), from position i0.
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            let (i0, rest) = {
                let done =
                    split_pass_simd128(block, work, lo, hi, &mut below, &mut inside, b * FUSE);
                (b * FUSE + done, &block[done..])
            };
            #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
            let (i0, rest) = (b * FUSE, block);
            for (i, v) in (i0..).zip(rest) {
                let a = v.abs();
                below += usize::from(a < lo);
                debug_assert!(inside <= i && i < work.len());
                // SAFETY: inside counts values among the i before this one, so inside ≤ i,
                // and i < d.len() = work.len().
                unsafe { *work.get_unchecked_mut(inside) = a };
                inside += usize::from(a >= lo && a <= hi);
            }
            if let Some(s) = sums.as_deref_mut() {
                s.add(block);
            }
        }
        let (r, pair) = (d.len() / 2, d.len() % 2 == 0);
        // Ranks r (and r − 1 for a pair) must fall among the copied values.
        let first = if pair { r - 1 } else { r };
        if first >= below && r < below + inside {
            return middle(&mut work[..inside], r - below, pair);
        }
    } else if let Some(s) = sums {
        s.add(d);
    }
    for (w, v) in work.iter_mut().zip(d) {
        *w = v.abs();
    }
    middle(work, d.len() / 2, d.len() % 2 == 0)
}

/// The pairs of `block` (at `offset` in the band) through the bracket pass with f64x2
/// comparisons and counts; returns how many values it took (the even part).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
fn split_pass_simd128(
    block: &[f64],
    work: &mut [f64],
    lo: f64,
    hi: f64,
    below: &mut usize,
    inside: &mut usize,
    offset: usize,
) -> usize {
    use core::arch::wasm32::*;
    let (lo_v, hi_v) = (f64x2_splat(lo), f64x2_splat(hi));
    let mut below_v = i64x2_splat(0);
    let mut at = *inside;
    let pairs = block.chunks_exact(2);
    let done = block.len() - pairs.remainder().len();
    assert!(offset + done <= work.len());
    for (k, p) in pairs.enumerate() {
        // SAFETY: p has 2 values; v128.load needs no alignment.
        let a = f64x2_abs(unsafe { v128_load(p.as_ptr().cast::<v128>()) });
        // Masks are all ones (−1) where true.
        below_v = i64x2_sub(below_v, f64x2_lt(a, lo_v));
        let keep = v128_and(f64x2_ge(a, lo_v), f64x2_le(a, hi_v));
        debug_assert!(at <= offset + 2 * k);
        // SAFETY: at counts kept values before position offset + 2k, so at ≤ offset + 2k and
        // at + 1 ≤ offset + 2k + 1 < work.len() (asserted above).
        unsafe {
            *work.get_unchecked_mut(at) = f64x2_extract_lane::<0>(a);
            at += (i64x2_extract_lane::<0>(keep) & 1) as usize;
            *work.get_unchecked_mut(at) = f64x2_extract_lane::<1>(a);
            at += (i64x2_extract_lane::<1>(keep) & 1) as usize;
        }
    }
    *below += (i64x2_extract_lane::<0>(below_v) + i64x2_extract_lane::<1>(below_v)) as usize;
    *inside = at;
    done
}

/// The order statistic of rank `r` (0-based) of `a`, or the mean of ranks r − 1 and r when
/// `pair` (r ≥ 1); `a` is reordered.
fn middle(a: &mut [f64], r: usize, pair: bool) -> f64 {
    let (below, &mut upper, _) = a.select_nth_unstable_by(r, order);
    if !pair {
        return upper;
    }
    let lower = below.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    0.5 * (lower + upper)
}

/// The bracket [lo, hi] of a long band: two order statistics of its strided sample.
fn bracket(d: &[f64]) -> (f64, f64) {
    let n = d.len();
    let mut sample = [0.0f64; SAMPLE];
    for (i, s) in sample.iter_mut().enumerate() {
        *s = d[i * n / SAMPLE].abs();
    }
    let (lo_rank, hi_rank) = (SAMPLE / 2 - MARGIN, SAMPLE / 2 + MARGIN);
    let (_, &mut hi, _) = sample.select_nth_unstable_by(hi_rank, order);
    let (_, &mut lo, _) = sample[..hi_rank].select_nth_unstable_by(lo_rank, order);
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::super::tests::mad_by_sorting as by_sorting;
    use super::*;

    /// Bands the sample misjudges (so the fallback runs) and bands it brackets, each equal
    /// to the sorted definition bit for bit; the bracket path is seen to be taken.
    #[test]
    fn bracketed_and_fallback_paths_equal_the_sorted_median() {
        let n = 40_000;
        // Every sampled position holds 100, every other value is below 1: the bracket sits
        // far above the median.
        let mut spiky: Vec<f64> = (0..n).map(|i| (i % 7) as f64 / 7.0).collect();
        for i in 0..SAMPLE {
            spiky[i * n / SAMPLE] = 100.0;
        }
        let cases: Vec<(Vec<f64>, bool)> = vec![
            (spiky, false),
            // Sorted and reversed magnitudes: the strided sample is representative.
            ((0..n).map(|i| i as f64 * 1e-3).collect(), true),
            ((0..n).rev().map(|i| -(i as f64)).collect(), true),
            // One odd length, all equal values (the bracket is a point).
            (vec![2.5; n + 1], true),
        ];
        for (d, representative) in cases {
            let mut work = vec![f64::NAN; d.len()];
            let (lo, hi) = bracket(&d);
            let mut a: Vec<f64> = d.iter().map(|v| v.abs()).collect();
            a.sort_by(f64::total_cmp);
            let held =
                (lo..=hi).contains(&a[d.len() / 2]) && (lo..=hi).contains(&a[(d.len() - 1) / 2]);
            assert_eq!(held, representative);
            let (m, sum) = median_abs_and_sum_sq(&d, &mut work);
            assert_eq!(m.to_bits(), by_sorting(&d).to_bits());
            assert_eq!(sum.to_bits(), crate::noise::sum_of_squares(&d).to_bits());
            assert_eq!(
                median_abs(&d, &mut work).to_bits(),
                by_sorting(&d).to_bits()
            );
        }
    }
}
