//! The sums of squared second differences of the angle for every averaging factor, in one
//! cache-blocked pass over the block-local angle of [`super::angle`].
//!
//! # The pass
//!
//! For τ = m τ0 the sum is S(m) = Σ_(k=0)^(n−1) d_k², d_k = θ_(k+2m) − 2θ_(k+m) + θ_k,
//! n = N + 1 − 2m. Instead of one pass over the record per τ, the k axis is walked once in
//! chunks of [`BLOCK`] (a block of the angle), and each chunk adds its terms to every S(m):
//! the chunk at k and the windows at k + m and k + 2m it reads are each a few kB, so a
//! window read for one τ is often still in cache when another τ (or the next chunk) wants
//! it, instead of the whole record streaming through the cache once per τ.
//!
//! Within a chunk and for one m, the three points fall in blocks b0, b1, b2 that change only
//! where k + m or k + 2m crosses a block start, so the chunk splits into at most three
//! segments; on each, with C = O_(b2) − 2 O_(b1) + O_(b0) (double-double, then rounded),
//!
//! ```text
//! d̂_k = fl(fl(fl(L_(k+2m) − 2 L_(k+m)) + L_k) + fl(C))
//! ```
//!
//! and C = 0 exactly when the three blocks coincide.
//!
//! # Error bound
//!
//! With u = 2^−53 and Λ the largest block-local partial sum ([`super::angle`]; at most
//! (B − 1) max|y|, B = [`BLOCK`]): the three L̂ carry at most 4uΛ (weights 1, 2, 1), the
//! two roundings of the L combination (magnitudes ≤ 3Λ, 4Λ) at most 7uΛ, fl(C) at most
//! u(|d| + 4Λ) since |C| ≤ |d| + 4Λ, and the last addition u|d|, so
//!
//! ```text
//! |d̂_k − d_k| ≤ u (15 Λ + 2 |d_k|) + O(u²)
//! ```
//!
//! whatever the record length and whatever the bias (both only enter the exact offsets).
//! Squared and summed (|d̂² − d²| ≤ |d̂ − d| (2|d| + |d̂ − d|), then Cauchy–Schwarz,
//! Σ|d| ≤ √(n S)), with d_rms = √(S/n):
//!
//! ```text
//! |Ŝ − S| / S ≤ 30 u Λ / d_rms + 4u + 70u
//! ```
//!
//! the last term being the sum of squares itself: runs of at most [`RUN`] terms summed in
//! lanes of at most 64 ([`super::kernel`]), the runs added with Neumaier compensation. For
//! white noise Λ ≈ 4√B σ = 128σ and d_rms ≥ √2 σ (m = 1): about 3e−13 on S, 1.5e−13 on σ.
//! The observed errors are far below the bound (~1e−16 against the exact oracle of
//! `tests/allan.rs`, ≤ 5e−15 against allantools, whose own cumulative sum rounds). The
//! bound is large only where d_rms ≪ Λ: a rate random walk read at small m, whose steps are
//! tiny next to its excursion over a block (the oracle test has one, γ = 2: 2.3e−14).
//! The previous kernel (a double-double angle, one pass per τ) was accurate to a few ulps
//! of each d outright, at twice the memory and several times the arithmetic and memory
//! traffic per term.

use super::angle::{BlockAngle, BLOCK};
use super::compensated::BlockedSum;

/// S(m) (in units of τ0², i.e. of the angle L) for every m of `factors`, which must be
/// sorted increasing, ≥ 1, and leave at least one term: 2m < `angle.len()`.
pub(crate) fn second_difference_sums(angle: &BlockAngle, factors: &[usize]) -> Vec<f64> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
        // SAFETY: the processor has AVX2 and FMA (checked just above).
        return unsafe { sums_avx2(angle, factors) };
    }
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    return sums(angle, factors, super::kernel::sum_squares_simd128);
    #[allow(unreachable_code)]
    sums(angle, factors, super::kernel::sum_squares)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn sums_avx2(angle: &BlockAngle, factors: &[usize]) -> Vec<f64> {
    // SAFETY: this function only runs where AVX2 and FMA are available.
    sums(angle, factors, |a, b, c, o| unsafe {
        super::kernel::sum_squares_avx2(a, b, c, o)
    })
}

/// The pass, with `kernel(a, b, c, offset)` = Σ_i ((c_i − 2 b_i) + a_i + offset)² over
/// slices of equal length at most [`RUN`].
#[inline(always)]
fn sums(
    angle: &BlockAngle,
    factors: &[usize],
    kernel: impl Fn(&[f64], &[f64], &[f64], f64) -> f64,
) -> Vec<f64> {
    let (l, offset) = (&angle.local[..], &angle.offset[..]);
    let len = l.len();
    let mut sums = vec![BlockedSum::default(); factors.len()];
    let Some(&shortest) = factors.first() else {
        return Vec::new();
    };
    let longest = len - 2 * shortest;
    let mut k0 = 0;
    while k0 < longest {
        let o0 = offset[k0 / BLOCK];
        for (sum, &m) in sums.iter_mut().zip(factors) {
            let count = len - 2 * m;
            if count <= k0 {
                break; // the factors increase, so the counts decrease
            }
            let end = count.min(k0 + BLOCK);
            let mut k = k0;
            while k < end {
                let (b1, b2) = ((k + m) / BLOCK, (k + 2 * m) / BLOCK);
                let e = end.min((b1 + 1) * BLOCK - m).min((b2 + 1) * BLOCK - 2 * m);
                let c = offset[b2].add(offset[b1].twice().neg()).add(o0).value();
                while k < e {
                    let r = e.min(k + RUN);
                    sum.add(kernel(
                        &l[k..r],
                        &l[k + m..r + m],
                        &l[k + 2 * m..r + 2 * m],
                        c,
                    ));
                    k = r;
                }
            }
        }
        k0 += BLOCK;
    }
    sums.iter().map(BlockedSum::value).collect()
}

/// Terms per kernel call: each call's plain sum is added to S(m) with compensation.
pub(crate) const RUN: usize = 256;
