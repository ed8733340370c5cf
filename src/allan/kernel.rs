//! The inner loop of the Allan pass ([`super::sweep`]): Σ_i d_i² with
//! d_i = ((c_i − 2 b_i) + a_i) + offset, over slices of equal length n ≤ [`RUN`] (the
//! angle at k + 2m, k + m and k of one segment, and the segment's offset constant).
//!
//! Three copies of the same arithmetic, in the same order for each term: portable (4 lanes;
//! wasm without SIMD), AVX2 + FMA (16 lanes, the square accumulated fused) and wasm
//! simd128 (8 lanes). 2 b_i is exact, so c_i − 2 b_i is one rounding in all three. Each
//! lane adds at most RUN / 4 = 64 squares, and the lanes are added pairwise, so a call's
//! sum is within (64 + 4) u of the exact sum of its d̂² (u = 2^−53, all terms ≥ 0).

use super::sweep::RUN;

/// One term, d² (the offset added unless OFFSET is false, when it must be 0: x + 0 = x
/// but for the sign of a zero, which the square drops).
#[inline(always)]
fn square<const OFFSET: bool>(a: f64, b: f64, c: f64, offset: f64) -> f64 {
    let d = (c - 2.0 * b) + a;
    let d = if OFFSET { d + offset } else { d };
    d * d
}

/// Portable kernel: four lanes. Most segments have a zero offset (all three points in one
/// block), and scalar code saves an addition per term on those.
#[inline(always)]
pub(crate) fn sum_squares(a: &[f64], b: &[f64], c: &[f64], offset: f64) -> f64 {
    if offset == 0.0 {
        sum_squares_lanes::<false>(a, b, c, 0.0)
    } else {
        sum_squares_lanes::<true>(a, b, c, offset)
    }
}

#[inline(always)]
fn sum_squares_lanes<const OFFSET: bool>(a: &[f64], b: &[f64], c: &[f64], offset: f64) -> f64 {
    let n = a.len();
    debug_assert!(n <= RUN);
    let (b, c) = (&b[..n], &c[..n]);
    let mut acc = [0.0f64; 4];
    let (ac, bc, cc) = (a.chunks_exact(4), b.chunks_exact(4), c.chunks_exact(4));
    let (ar, br, cr) = (ac.remainder(), bc.remainder(), cc.remainder());
    for ((x, y), z) in ac.zip(bc).zip(cc) {
        acc[0] += square::<OFFSET>(x[0], y[0], z[0], offset);
        acc[1] += square::<OFFSET>(x[1], y[1], z[1], offset);
        acc[2] += square::<OFFSET>(x[2], y[2], z[2], offset);
        acc[3] += square::<OFFSET>(x[3], y[3], z[3], offset);
    }
    for (l, ((x, y), z)) in ar.iter().zip(br).zip(cr).enumerate() {
        acc[l] += square::<OFFSET>(*x, *y, *z, offset);
    }
    (acc[0] + acc[2]) + (acc[1] + acc[3])
}

/// AVX2 + FMA kernel: four vectors of four lanes.
///
/// # Safety
/// The processor must have AVX2 and FMA.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
#[inline]
pub(crate) unsafe fn sum_squares_avx2(a: &[f64], b: &[f64], c: &[f64], offset: f64) -> f64 {
    use std::arch::x86_64::*;
    let n = a.len();
    debug_assert!(n <= RUN);
    let (b, c) = (&b[..n], &c[..n]);
    let (pa, pb, pc) = (a.as_ptr(), b.as_ptr(), c.as_ptr());
    let off = _mm256_set1_pd(offset);
    let mut acc = [_mm256_setzero_pd(); 4];
    let mut i = 0;
    while i + 16 <= n {
        for (q, s) in acc.iter_mut().enumerate() {
            let j = i + 4 * q;
            // SAFETY: j + 4 ≤ n, and all three slices hold n values.
            let (x, y, z) = unsafe {
                (
                    _mm256_loadu_pd(pa.add(j)),
                    _mm256_loadu_pd(pb.add(j)),
                    _mm256_loadu_pd(pc.add(j)),
                )
            };
            let d = _mm256_add_pd(_mm256_add_pd(_mm256_sub_pd(z, _mm256_add_pd(y, y)), x), off);
            *s = _mm256_fmadd_pd(d, d, *s);
        }
        i += 16;
    }
    let mut lanes = [0.0f64; 16];
    for (q, s) in acc.iter().enumerate() {
        // SAFETY: lanes has room for four vectors of four.
        unsafe { _mm256_storeu_pd(lanes.as_mut_ptr().add(4 * q), *s) };
    }
    // The last n mod 16 terms, one per lane.
    for (l, i) in (i..n).enumerate() {
        let d = ((c[i] - 2.0 * b[i]) + a[i]) + offset;
        lanes[l] = d.mul_add(d, lanes[l]);
    }
    let mut w = 16;
    while w > 1 {
        w /= 2;
        for l in 0..w {
            lanes[l] += lanes[l + w];
        }
    }
    lanes[0]
}

/// wasm simd128 kernel: four vectors of two lanes.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
#[inline(always)]
pub(crate) fn sum_squares_simd128(a: &[f64], b: &[f64], c: &[f64], offset: f64) -> f64 {
    use core::arch::wasm32::*;
    let n = a.len();
    debug_assert!(n <= RUN);
    let (b, c) = (&b[..n], &c[..n]);
    let (pa, pb, pc) = (a.as_ptr(), b.as_ptr(), c.as_ptr());
    let off = f64x2_splat(offset);
    let mut acc = [f64x2_splat(0.0); 4];
    let mut i = 0;
    while i + 8 <= n {
        for (q, s) in acc.iter_mut().enumerate() {
            let j = i + 2 * q;
            // SAFETY: j + 2 ≤ n, all three slices hold n values; v128_load is unaligned.
            let (x, y, z) = unsafe {
                (
                    v128_load(pa.add(j) as *const v128),
                    v128_load(pb.add(j) as *const v128),
                    v128_load(pc.add(j) as *const v128),
                )
            };
            let d = f64x2_add(f64x2_add(f64x2_sub(z, f64x2_add(y, y)), x), off);
            *s = f64x2_add(*s, f64x2_mul(d, d));
        }
        i += 8;
    }
    let mut lanes = [0.0f64; 8];
    for (q, s) in acc.iter().enumerate() {
        lanes[2 * q] = f64x2_extract_lane::<0>(*s);
        lanes[2 * q + 1] = f64x2_extract_lane::<1>(*s);
    }
    for (l, i) in (i..n).enumerate() {
        lanes[l] += square::<true>(a[i], b[i], c[i], offset);
    }
    ((lanes[0] + lanes[4]) + (lanes[2] + lanes[6]))
        + ((lanes[1] + lanes[5]) + (lanes[3] + lanes[7]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_agree_with_the_plain_sum() {
        let v: Vec<f64> = (0..3 * RUN)
            .map(|i| ((i * 7919) % 1013) as f64 / 7.0 - 70.0)
            .collect();
        for n in [0, 1, 3, 4, 15, 16, 17, 100, RUN] {
            let (a, b, c) = (&v[..n], &v[RUN..RUN + n], &v[2 * RUN..2 * RUN + n]);
            let want: f64 = (0..n).map(|i| square::<true>(a[i], b[i], c[i], 0.3)).sum();
            let zero: f64 = (0..n).map(|i| square::<false>(a[i], b[i], c[i], 0.0)).sum();
            assert!(
                (sum_squares(a, b, c, 0.0) - zero).abs() <= 1e-13 * zero,
                "{n}"
            );
            let tol = 1e-13 * want;
            assert!((sum_squares(a, b, c, 0.3) - want).abs() <= tol, "{n}");
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                // SAFETY: checked just above.
                let got = unsafe { sum_squares_avx2(a, b, c, 0.3) };
                assert!((got - want).abs() <= tol, "avx2 {n}");
            }
            #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
            assert!(
                (sum_squares_simd128(a, b, c, 0.3) - want).abs() <= tol,
                "simd128 {n}"
            );
        }
    }
}
