//! One pass over the rate samples for everything the Allan deviation needs before the
//! angle: whether every sample is finite and within ±[`MAX_MAGNITUDE`] (the condition of
//! [`crate::error::check_signal`]), the largest |sample| (for [`crate::scale`]), whether
//! the signal is constant, and its compensated sum (for the mean). Eight lanes of
//! branch-free arithmetic, so it vectorizes (AVX2 natively when the processor has it).

use super::compensated::{two_sum, BlockedSum};
use crate::error::MAX_MAGNITUDE;

/// What [`summarize`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Summary {
    /// Every sample is finite and within ±[`MAX_MAGNITUDE`]. When false, the other fields
    /// are meaningless.
    pub(crate) valid: bool,
    /// The largest |sample|.
    pub(crate) max_abs: f64,
    /// Every sample equals the first.
    pub(crate) constant: bool,
    /// The sum, Neumaier-compensated in each lane and over the lanes: within u |Σx| +
    /// O(N u²) Σ|x| of exact (u = 2^−53).
    pub(crate) sum: f64,
}

const LANES: usize = 8;

/// Summarizes a non-empty signal.
pub(crate) fn summarize(x: &[f64]) -> Summary {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the processor has AVX2 (checked just above).
        return unsafe { summarize_avx2(x) };
    }
    summarize_lanes(x)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn summarize_avx2(x: &[f64]) -> Summary {
    summarize_lanes(x)
}

#[inline(always)]
fn summarize_lanes(x: &[f64]) -> Summary {
    let first = x[0];
    let mut s = [0.0f64; LANES];
    let mut c = [0.0f64; LANES];
    let mut top = [0.0f64; LANES];
    // Flags as 0.0 / 1.0 maxima, which vectorize where bool arrays may not.
    let mut bad = [0.0f64; LANES];
    let mut differs = [0.0f64; LANES];
    let chunks = x.chunks_exact(LANES);
    let rest = chunks.remainder();
    let mut step = |l: usize, v: f64| {
        let a = v.abs();
        // NaN fails `a <= MAX_MAGNITUDE`, so it is caught here whatever `top` does with it.
        bad[l] = if a <= MAX_MAGNITUDE { bad[l] } else { 1.0 };
        differs[l] = if v == first { differs[l] } else { 1.0 };
        top[l] = if a > top[l] { a } else { top[l] };
        let (t, e) = two_sum(s[l], v);
        s[l] = t;
        c[l] += e;
    };
    for ch in chunks {
        for (l, &v) in ch.iter().enumerate() {
            step(l, v);
        }
    }
    for (l, &v) in rest.iter().enumerate() {
        step(l, v);
    }
    let mut sum = BlockedSum::default();
    s.iter().chain(&c).for_each(|&v| sum.add(v));
    Summary {
        valid: bad.iter().all(|&b| b == 0.0),
        max_abs: top.iter().fold(0.0f64, |a, &v| if v > a { v } else { a }),
        constant: differs.iter().all(|&d| d == 0.0),
        sum: sum.value(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_extremes_and_sums() {
        let x: Vec<f64> = (0..37).map(|i| i as f64 - 20.0).collect();
        let s = summarize(&x);
        assert!(s.valid && !s.constant);
        assert_eq!(
            (s.max_abs, s.sum),
            (20.0, (0..37).map(|i| i - 20).sum::<i32>() as f64)
        );
        assert!(summarize(&[3.5; 11]).constant);
        for bad in [f64::NAN, f64::INFINITY, -f64::INFINITY, -2e300] {
            for at in [0, 5, 8, 12] {
                let mut y = x[..13].to_vec();
                y[at] = bad;
                assert!(!summarize(&y).valid, "{bad} at {at}");
            }
        }
        assert!(summarize(&[1e300, -1e300, 5e-324]).valid);
        // Compensated: the 1.0 survives between ±1e16 in every lane arrangement.
        for pad in 0..9 {
            let mut y = vec![0.0; pad];
            y.extend([1e16, 1.0, -1e16, 0.5]);
            assert_eq!(summarize(&y).sum, 1.5, "{pad}");
        }
    }
}
