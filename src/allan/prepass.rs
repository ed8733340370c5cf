//! One pass over the rate samples for everything the Allan deviation needs before the
//! angle: whether every sample is finite and within ±[`MAX_MAGNITUDE`] (the condition of
//! [`crate::error::check_signal`]), the largest |sample| (for [`crate::scale`]), whether
//! the signal is constant, and its compensated sum (for the mean). Eight lanes of
//! branch-free arithmetic (running maximum, minimum and TwoSum), so it vectorizes (AVX2
//! natively when the processor has it).

use super::compensated::{two_sum, BlockedSum};
use crate::error::MAX_MAGNITUDE;

/// What [`summarize`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Summary {
    /// Every sample is finite and within ±[`MAX_MAGNITUDE`], and their sum is finite. When
    /// false, the other fields are meaningless.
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

/// [`summarize_lanes`] with the eight lanes as two AVX vectors, the same operations in the
/// same order per lane.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn summarize_avx2(x: &[f64]) -> Summary {
    use std::arch::x86_64::*;
    let first = _mm256_set1_pd(x[0]);
    let zero = _mm256_setzero_pd();
    let (mut s, mut c, mut hi, mut lo) = ([zero; 2], [zero; 2], [first; 2], [first; 2]);
    let chunks = x.chunks_exact(LANES);
    let rest = chunks.remainder();
    for ch in chunks {
        for h in 0..2 {
            // SAFETY: the chunk holds 8 values, 4h + 4 ≤ 8.
            let v = unsafe { _mm256_loadu_pd(ch.as_ptr().add(4 * h)) };
            // max/min pd return the second operand when the first is not greater/less.
            hi[h] = _mm256_max_pd(v, hi[h]);
            lo[h] = _mm256_min_pd(v, lo[h]);
            let t = _mm256_add_pd(s[h], v);
            let bb = _mm256_sub_pd(t, s[h]);
            let e = _mm256_add_pd(
                _mm256_sub_pd(s[h], _mm256_sub_pd(t, bb)),
                _mm256_sub_pd(v, bb),
            );
            s[h] = t;
            c[h] = _mm256_add_pd(c[h], e);
        }
    }
    let mut st = Lanes {
        s: [0.0; LANES],
        c: [0.0; LANES],
        hi: [0.0; LANES],
        lo: [0.0; LANES],
    };
    for h in 0..2 {
        // SAFETY: each array holds two vectors of four.
        unsafe {
            _mm256_storeu_pd(st.s.as_mut_ptr().add(4 * h), s[h]);
            _mm256_storeu_pd(st.c.as_mut_ptr().add(4 * h), c[h]);
            _mm256_storeu_pd(st.hi.as_mut_ptr().add(4 * h), hi[h]);
            _mm256_storeu_pd(st.lo.as_mut_ptr().add(4 * h), lo[h]);
        }
    }
    st.step(rest);
    st.finish(x[0])
}

/// Running per-lane state of [`summarize_lanes`].
struct Lanes {
    s: [f64; LANES],
    c: [f64; LANES],
    hi: [f64; LANES],
    lo: [f64; LANES],
}

impl Lanes {
    /// Samples into lanes 0 .. ch.len() (at most LANES).
    #[inline(always)]
    fn step(&mut self, ch: &[f64]) {
        for (l, &v) in ch.iter().enumerate() {
            // Selects, not f64::max/min: maxpd/minpd. NaN is caught by the sum instead.
            self.hi[l] = if v > self.hi[l] { v } else { self.hi[l] };
            self.lo[l] = if v < self.lo[l] { v } else { self.lo[l] };
            let (t, e) = two_sum(self.s[l], v);
            self.s[l] = t;
            self.c[l] += e;
        }
    }

    /// The summary of the samples seen (`first` being the first of them).
    fn finish(&self, first: f64) -> Summary {
        let mut sum = BlockedSum::default();
        self.s.iter().chain(&self.c).for_each(|&v| sum.add(v));
        let top = self
            .hi
            .iter()
            .fold(first, |a, &v| if v > a { v } else { a });
        let bottom = self
            .lo
            .iter()
            .fold(first, |a, &v| if v < a { v } else { a });
        let max_abs = top.abs().max(bottom.abs());
        let sum = sum.value();
        Summary {
            // A NaN or ±∞ sample makes the lane sums NaN or ±∞; so would (finite) samples
            // whose sum overflows, which `check_signal` then lets through.
            valid: max_abs <= MAX_MAGNITUDE && sum.is_finite(),
            max_abs,
            constant: top == bottom,
            sum,
        }
    }
}

#[inline(always)]
fn summarize_lanes(x: &[f64]) -> Summary {
    let first = x[0];
    let mut st = Lanes {
        s: [0.0; LANES],
        c: [0.0; LANES],
        hi: [first; LANES],
        lo: [first; LANES],
    };
    let chunks = x.chunks_exact(LANES);
    let rest = chunks.remainder();
    for ch in chunks {
        st.step(ch);
    }
    st.step(rest);
    st.finish(first)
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
