//! The cumulative angle of the mean-removed rate, block-local: a single f64 per point for
//! the angle since the start of its block, plus one exact (double-double) offset per block.
//!
//! # Representation
//!
//! With y_i = x_i − x̄ (i = 1 .. N, x̄ the compensated mean rounded to f64) and the angle in
//! units of τ0, θ_0 = 0 and θ_j = Σ_(i=1..j) y_i (N + 1 points). The points are cut into
//! blocks of [`BLOCK`] consecutive indices, block b holding j = bB .. bB + B − 1, and
//!
//! ```text
//! θ_j = O_b + L_j,   O_b = θ_(bB) (a double-double),   L_j = Σ_(i=bB+1..j) y_i (an f64)
//! ```
//!
//! so L restarts from 0 at every block start. Each L_j is a compensated sum rounded once, so
//! |L̂_j − L_j| ≤ u |L_j| + O(B u²) Σ|y| with u = 2^−53, and every |L_j| ≤ Λ, the largest
//! block-local partial sum, at most (B − 1) max|y| (about 4 √B σ for white noise of
//! deviation σ). The offsets are running double-double sums of the exact block totals, so
//! they carry no error that matters (O(N u²) Σ|y|): what a large bias or a long record
//! costs a plain cumulative sum is confined to O. See [`super::sweep`] for what this gives
//! on a second difference.

use super::compensated::{compensated_sum, BlockedSum, Dd};

/// Points per block (a power of two). Smaller blocks bound the local sums tighter; larger
/// ones cut a pass over τ into fewer segments.
pub(crate) const BLOCK: usize = 1024;

/// The block-local angle (see the module docs).
pub(crate) struct BlockAngle {
    /// L_j for j = 0 ..= N (N + 1 values); L_(bB) = 0.
    pub(crate) local: Vec<f64>,
    /// O_b = θ_(bB) for every block b that holds a point.
    pub(crate) offset: Vec<Dd>,
}

impl BlockAngle {
    /// The angle of `x` (at least one sample, all finite) with its mean removed.
    pub(crate) fn new(x: &[f64]) -> BlockAngle {
        // A constant signal has its own value as the exact mean (so the ADEV is exactly 0).
        let constant = x.iter().all(|&v| v == x[0]);
        let mean = if constant {
            x[0]
        } else {
            compensated_sum(x.iter().copied()) / x.len() as f64
        };
        let points = x.len() + 1;
        let mut local = vec![0.0f64; points];
        let mut offset = Vec::with_capacity(points.div_ceil(BLOCK));
        let mut start = Dd::default();
        offset.push(start);
        // Point j = bB + t is the sum of samples x[bB .. bB + t) (x is 0-based: y_i = x[i−1]).
        for (b, out) in local.chunks_mut(BLOCK).enumerate() {
            let first = b * BLOCK;
            let samples = &x[first..(first + BLOCK - 1).min(x.len())];
            let mut acc = BlockedSum::default();
            for (l, &v) in out[1..].iter_mut().zip(samples) {
                acc.add(v - mean);
                *l = acc.value();
            }
            // The block total, through the first point of the next block.
            if let Some(&v) = x.get(first + BLOCK - 1) {
                acc.add(v - mean);
                start = start.add(acc.parts());
                offset.push(start);
            }
        }
        BlockAngle { local, offset }
    }

    /// Number of points, N + 1.
    pub(crate) fn len(&self) -> usize {
        self.local.len()
    }

    /// θ_j as a double-double (for tests and re-synchronisation).
    #[cfg(test)]
    pub(crate) fn at(&self, j: usize) -> Dd {
        self.offset[j / BLOCK].add(Dd {
            hi: self.local[j],
            lo: 0.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_sums_restart_at_block_starts_and_offsets_are_exact() {
        // Integers with an integer mean: every sum is exact, so the block-local angle must
        // reproduce the plain cumulative sum bit for bit.
        let n = 3 * BLOCK + 17;
        let mut x: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 * 1e6).collect();
        let head: f64 = x[..n - 1].iter().sum();
        let mean = (head / (n - 1) as f64).ceil();
        x[n - 1] = mean * n as f64 - head;
        let a = BlockAngle::new(&x);
        assert_eq!(a.len(), n + 1);
        assert_eq!(a.offset.len(), n / BLOCK + 1);
        let mut theta = 0.0f64;
        for (j, &l) in a.local.iter().enumerate() {
            assert_eq!(a.at(j).value(), theta, "{j}");
            assert_eq!(l, theta - a.offset[j / BLOCK].value(), "{j}");
            if let Some(v) = x.get(j) {
                theta += v - mean;
            }
        }
    }

    #[test]
    fn a_constant_signal_has_a_zero_angle() {
        let a = BlockAngle::new(&vec![1e4 + 0.1; 2 * BLOCK + 5]);
        assert!(a.local.iter().all(|&v| v == 0.0));
        assert!(a.offset.iter().all(|o| o.value() == 0.0));
    }
}
