//! Per-scale sufficient statistics of the detail coefficients.

/// Sufficient statistics of one detail band. m = 1 is the coarsest detail band of a J-level
/// decomposition, m = J the finest (Wornell's convention).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ScaleStat {
    /// Scale index, 1 = coarsest detail band.
    pub m: usize,
    /// N(m), the number of coefficients in the band.
    pub count: usize,
    /// R_m = Σ z², the sum of the squared coefficients (unit² of the signal).
    pub sum_sq: f64,
}

impl ScaleStat {
    /// The statistics of the detail coefficients `d` of scale `m`.
    ///
    /// R_m is accumulated with a running rescaling (as BLAS `nrm2` does), so no intermediate
    /// overflows or underflows: the result is exact to rounding whenever it is representable.
    /// It is +∞ when Σ z² itself exceeds f64::MAX (coefficients of about 1e154 and more), and
    /// NaN or +∞ when a coefficient is; [`fit`](super::fit) rejects both.
    pub fn from_coeffs(m: usize, d: &[f64]) -> Self {
        ScaleStat {
            m,
            count: d.len(),
            sum_sq: sum_of_squares(d),
        }
    }

    /// s_m = R_m / N(m), the mean square of the band (0 for an empty band).
    pub fn mean_square(&self) -> f64 {
        if self.count == 0 {
            return 0.0;
        }
        self.sum_sq / self.count as f64
    }
}

/// Σ x² without intermediate overflow: plain summation when it is safe, otherwise a scaled
/// one-pass sum (scale = running max |x|).
pub(crate) fn sum_of_squares(x: &[f64]) -> f64 {
    let mut s = SumSq::new();
    s.add(x);
    s.finish(x)
}

/// Plain summation is safe when every |x| lies in [2^-500, 2^500] or is 0 and the count
/// cannot overflow the sum.
const BIG: f64 = 3.273_390_607_896_142e150; // 2^500
const SMALL: f64 = 3.054_936_363_499_605e-151; // 2^-500
const LANES: usize = 8;

/// [`sum_of_squares`] fed in pieces: `add` the values in order, then `finish`. Pieces whose
/// lengths are multiples of 8 give the same bits as one call on the whole.
pub(crate) struct SumSq {
    acc: [f64; LANES],
    hi: [f64; LANES],
    lo: [f64; LANES],
}

impl SumSq {
    pub(crate) fn new() -> Self {
        SumSq {
            acc: [0.0; LANES],
            hi: [0.0; LANES],
            lo: [BIG; LANES],
        }
    }

    /// Sums in 8 lanes (which vectorises, and rounds no worse than one running sum) and keeps
    /// the range of the non-zero |x| on the way (selects, no branches). A NaN makes the sum
    /// NaN and is sent to the careful loop by `finish`.
    #[inline]
    pub(crate) fn add(&mut self, x: &[f64]) {
        let (acc, hi, lo) = (&mut self.acc, &mut self.hi, &mut self.lo);
        let lane = |i: usize, v: f64| {
            let a = v.abs();
            acc[i] += v * v;
            hi[i] = if a > hi[i] { a } else { hi[i] };
            let nz = if a == 0.0 { BIG } else { a };
            lo[i] = if nz < lo[i] { nz } else { lo[i] };
        };
        crate::lanes::for_each_lane::<LANES>(x, lane);
    }

    /// The sum, `all` being every value added (for the careful loop when the plain sum is not
    /// safe).
    pub(crate) fn finish(self, all: &[f64]) -> f64 {
        let sum: f64 = self.acc[..LANES / 2]
            .iter()
            .zip(&self.acc[LANES / 2..])
            .map(|(p, q)| p + q)
            .sum();
        let max = self.hi.iter().copied().fold(0.0, f64::max);
        let min = self.lo.iter().copied().fold(BIG, f64::min);
        if !sum.is_nan() && max <= BIG && min >= SMALL {
            return sum;
        }
        careful_sum_of_squares(all)
    }
}

/// Σ x² with a running rescaling (as BLAS `nrm2`).
fn careful_sum_of_squares(x: &[f64]) -> f64 {
    let mut scale = 0.0f64;
    let mut ssq = 1.0f64;
    for &v in x {
        if v.is_nan() {
            return f64::NAN;
        }
        let a = v.abs();
        if a == 0.0 {
            continue;
        }
        if a.is_infinite() {
            return f64::INFINITY;
        }
        if scale < a {
            let r = scale / a;
            ssq = 1.0 + ssq * r * r;
            scale = a;
        } else {
            let r = a / scale;
            ssq += r * r;
        }
    }
    if scale == 0.0 {
        return 0.0;
    }
    scale * scale * ssq
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_small_normal_and_huge_values() {
        let s = ScaleStat::from_coeffs(3, &[3.0, -4.0]);
        assert_eq!((s.m, s.count, s.sum_sq), (3, 2, 25.0));
        assert_eq!(s.mean_square(), 12.5);
        let big = ScaleStat::from_coeffs(1, &[3e153, 4e153]).sum_sq;
        assert!((big / 25e306 - 1.0).abs() < 1e-15, "{big}");
        let tiny = ScaleStat::from_coeffs(1, &[3e-160, 4e-160]).sum_sq;
        assert!((tiny / 2.5e-319 - 1.0).abs() < 1e-3, "{tiny}");
        assert_eq!(
            ScaleStat::from_coeffs(1, &[1e200, 1e200]).sum_sq,
            f64::INFINITY
        );
        assert!(ScaleStat::from_coeffs(1, &[1.0, f64::NAN]).sum_sq.is_nan());
        assert_eq!(ScaleStat::from_coeffs(1, &[]).mean_square(), 0.0);
        assert_eq!(ScaleStat::from_coeffs(1, &[0.0, 1e-300]).sum_sq, 0.0);
    }

    #[test]
    fn scaled_sum_matches_plain_sum() {
        let x: Vec<f64> = (0..100).map(|i| (i as f64 - 50.0) * 1e149).collect();
        let plain: f64 = (0..100).map(|i| (i as f64 - 50.0).powi(2)).sum();
        let s = ScaleStat::from_coeffs(1, &x).sum_sq;
        assert!((s / 1e298 / plain - 1.0).abs() < 1e-14, "{s}");
    }
}
