//! Error-free and compensated floating-point sums: TwoSum, a Neumaier accumulator, and the
//! double-double numbers (an unevaluated sum hi + lo of two f64) that carry the block
//! offsets of the angle exactly (see [`super::angle`]).

/// Knuth's TwoSum: s = fl(a + b) and the exact error e, a + b = s + e.
#[inline(always)]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    let e = (a - (s - bb)) + (b - bb);
    (s, e)
}

/// Neumaier-compensated sum accumulator: the result is within one rounding of the exact sum
/// plus O(n u²) Σ|v| (u = 2^−53).
#[derive(Default, Clone, Copy)]
pub(crate) struct BlockedSum {
    s: f64,
    c: f64,
}

impl BlockedSum {
    #[inline(always)]
    pub(crate) fn add(&mut self, v: f64) {
        let (s, e) = two_sum(self.s, v);
        self.s = s;
        self.c += e;
    }

    /// The running sum as a double-double (not normalized: |lo| may exceed ulp(hi)/2).
    #[inline(always)]
    pub(crate) fn parts(&self) -> Dd {
        Dd {
            hi: self.s,
            lo: self.c,
        }
    }

    pub(crate) fn value(&self) -> f64 {
        self.s + self.c
    }
}

/// A double-double: the value hi + lo, kept normalized (|lo| ≤ ulp(hi)/2) by [`Dd::add`].
/// Sums and differences of these are exact to about u² of the operands (u = 2^−53).
#[derive(Default, Clone, Copy, Debug, PartialEq)]
pub(crate) struct Dd {
    pub(crate) hi: f64,
    pub(crate) lo: f64,
}

impl Dd {
    /// The sum a + b (the "accurate" double-double addition: two TwoSums, then renormalized),
    /// with a relative error of a few u² of |a| + |b|.
    #[inline(always)]
    pub(crate) fn add(self, b: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, b.hi);
        let (t, f) = two_sum(self.lo, b.lo);
        let (s, e) = fast_two_sum(s, e + t);
        let (hi, lo) = fast_two_sum(s, e + f);
        Dd { hi, lo }
    }

    /// −a, exactly.
    #[inline(always)]
    pub(crate) fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }

    /// 2a, exactly (barring overflow).
    #[inline(always)]
    pub(crate) fn twice(self) -> Dd {
        Dd {
            hi: 2.0 * self.hi,
            lo: 2.0 * self.lo,
        }
    }

    /// hi + lo rounded to the nearest f64 (within one rounding, u |value|).
    #[inline(always)]
    pub(crate) fn value(self) -> f64 {
        self.hi + self.lo
    }
}

/// Dekker's FastTwoSum, exact when |a| ≥ |b| or a = 0.
#[inline(always)]
fn fast_two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    (s, b - (s - a))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_sum_is_exact() {
        let (s, e) = two_sum(1e16, 1.0);
        assert_eq!(s, 1e16);
        assert_eq!(e, 1.0);
        let mut acc = BlockedSum::default();
        [1e16, 1.0, -1e16].iter().for_each(|&v| acc.add(v));
        assert_eq!(acc.value(), 1.0);
    }

    #[test]
    fn double_double_cancels_exactly() {
        // (1e16 + 1) − 2 (1e16 + 0.5) + (1e16 + 0.25) = 0.25, far below ulp(1e16) = 2.
        let a = Dd { hi: 1e16, lo: 1.0 };
        let b = Dd { hi: 1e16, lo: 0.5 };
        let c = Dd { hi: 1e16, lo: 0.25 };
        let d = a.add(b.twice().neg()).add(c);
        assert_eq!(d.value(), 0.25);
        let mut acc = BlockedSum::default();
        [3.0e15, 0.125, 1.0, -3.0e15]
            .iter()
            .for_each(|&v| acc.add(v));
        assert_eq!(Dd::default().add(acc.parts()).value(), 1.125);
    }
}
