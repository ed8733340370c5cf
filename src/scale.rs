//! Exact power-of-two scaling, so that squares and sums of squares of the signal can neither
//! overflow nor underflow (issue 7: values near the limits of f64).
//!
//! A signal whose largest |sample| lies outside [2^−300, 2^300] (about 5e−91 .. 2e90) is divided
//! by 2^k, with k the binary exponent of that largest |sample|, before the kernels run; the
//! results are multiplied back (variances by 4^k). Multiplying by a power of two is exact for
//! every normal result, so only samples more than ~2^1000 times smaller than the largest one
//! (far below the rounding of any sum over the signal) lose bits. Ordinary data (|x| between
//! 5e−91 and 2e90) are not touched at all: their results are bit for bit those of the kernels.

/// Smallest max |x| left unscaled: 2^−300.
const RANGE_MIN: f64 = 4.909093465297727e-91;
/// Largest max |x| left unscaled: 2^300.
const RANGE_MAX: f64 = 2.037035976334486e90;

/// The k by which `x` is to be divided (as x · 2^−k): 0 when max |x| is in
/// [2^−300, 2^300] or the signal is all zeros, otherwise the binary exponent of max |x|.
/// `x` must be finite.
pub(crate) fn exponent(x: &[f64]) -> i32 {
    exponent_of_max(x.iter().fold(0.0f64, |a, v| a.max(v.abs())))
}

/// [`exponent`] from the largest |sample| `m` when it is already known.
pub(crate) fn exponent_of_max(m: f64) -> i32 {
    if m == 0.0 || !m.is_finite() || (RANGE_MIN..=RANGE_MAX).contains(&m) {
        return 0;
    }
    binary_exponent(m)
}

/// [`crate::error::check_signal`] and [`exponent`] in one pass over `x`: the k by which `x`
/// is to be divided, or the error naming the first bad sample.
///
/// # Errors
/// As [`crate::error::check_signal`].
pub(crate) fn checked_exponent(x: &[f64]) -> crate::Result<i32> {
    const LANES: usize = 8;
    // Lane-wise maxima of |x| and lane-wise sums of x · 0, which are NaN exactly when a sample
    // is NaN or infinite: selects and adds only, so the loop vectorises.
    let mut max = [0.0f64; LANES];
    let mut zero = [0.0f64; LANES];
    let mut lane = |i: usize, v: f64| {
        let a = v.abs();
        max[i] = if a > max[i] { a } else { max[i] };
        zero[i] += v * 0.0;
    };
    crate::lanes::for_each_lane::<LANES>(x, &mut lane);
    let bad =
        zero.iter().any(|z| z.is_nan()) || max.iter().any(|&m| m > crate::error::MAX_MAGNITUDE);
    if bad || x.is_empty() {
        crate::error::check_signal(x)?;
    }
    Ok(exponent_of_max(max.iter().copied().fold(0.0f64, f64::max)))
}

/// floor(log2 m) for a finite m > 0, subnormals included.
fn binary_exponent(m: f64) -> i32 {
    let bits = m.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i32;
    if e == 0 {
        // Subnormal: 2^64 · m is normal and exact.
        binary_exponent(m * f64::from_bits(0x43f0_0000_0000_0000)) - 64
    } else {
        e - 1023
    }
}

/// 2^e for −1022 ≤ e ≤ 1023 (a normal number).
fn pow2(e: i32) -> f64 {
    debug_assert!((-1022..=1023).contains(&e));
    f64::from_bits(((e + 1023) as u64) << 52)
}

/// v · 2^k, in steps whose factors are normal numbers (exact unless the result is subnormal,
/// overflows to ±∞ or underflows to 0).
pub(crate) fn ldexp(v: f64, k: i32) -> f64 {
    let mut v = v;
    let mut k = k;
    while k > 1000 {
        v *= pow2(1000);
        k -= 1000;
    }
    while k < -1000 {
        v *= pow2(-1000);
        k += 1000;
    }
    v * pow2(k)
}

/// A copy of `x` multiplied by 2^k.
pub(crate) fn scaled(x: &[f64], k: i32) -> Vec<f64> {
    x.iter().map(|&v| ldexp(v, k)).collect()
}

/// Multiplies every element of `x` by 2^k in place.
pub(crate) fn apply(x: &mut [f64], k: i32) {
    if k != 0 {
        x.iter_mut().for_each(|v| *v = ldexp(*v, k));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checked_exponent_agrees_with_the_two_passes() {
        let cases: [&[f64]; 7] = [
            &[1.0, -3.0, 1e90],
            &[0.0; 17],
            &[
                1e-200, -3e-200, 5e-201, 0.0, 1e-250, 2e-199, 7e-300, 1e-220, -4e-199,
            ],
            &[1e295, -2e299, 1.0],
            &[3.0, 2.0, f64::NAN, 1.0],
            &[
                1.0,
                2.0,
                3.0,
                4.0,
                5.0,
                6.0,
                7.0,
                8.0,
                9.0,
                f64::NEG_INFINITY,
            ],
            &[1.0, 2e300],
        ];
        for x in cases {
            match crate::error::check_signal(x) {
                Ok(()) => assert_eq!(checked_exponent(x).unwrap(), exponent(x), "{x:?}"),
                Err(e) => assert_eq!(checked_exponent(x).unwrap_err().to_string(), e.to_string()),
            }
        }
        assert_eq!(
            checked_exponent(&[]).unwrap_err(),
            crate::Error::EmptySignal
        );
    }

    #[test]
    fn exponent_and_ldexp_are_exact() {
        assert_eq!(exponent(&[1.0, -3.0, 1e90]), 0);
        assert_eq!(exponent(&[0.0, 0.0]), 0);
        assert_eq!(exponent(&[1e300]), 996);
        assert_eq!(exponent(&[-1e-300]), -997);
        assert_eq!(exponent(&[5e-324]), -1074);
        assert_eq!(exponent(&[f64::MIN_POSITIVE]), -1022);
        assert_eq!(binary_exponent(f64::MAX), 1023);
        assert_eq!(RANGE_MIN, pow2(-300));
        assert_eq!(RANGE_MAX, pow2(300));
        for v in [5e-324, 1e-310, 1e-300, 3.7, 1e300, f64::MAX] {
            let k = exponent(&[v]);
            let s = ldexp(v, -k);
            assert!((1.0..2.0).contains(&s) || k == 0, "{v} {k} {s}");
            assert_eq!(ldexp(s, k), v);
        }
    }
}
