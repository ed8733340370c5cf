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

use super::compensated::{BlockedSum, Dd};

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
    /// The angle of `x` (at least one sample, all finite) with `mean` removed: y_i =
    /// x_i − mean. `mean` should be the compensated mean (x_0 for a constant signal, so that
    /// y is exactly 0).
    pub(crate) fn new(x: &[f64], mean: f64) -> BlockAngle {
        let n = x.len();
        // Blocks 0 .. full have all B samples x[bB .. bB + B) (B − 1 local points and the
        // total carried to the next block); block `full` is the last, with the rest.
        let full = n / BLOCK;
        let mut local = vec![0.0f64; n + 1];
        let mut totals = vec![Dd::default(); full];
        let (head, tail) = local.split_at_mut(full * BLOCK);
        let (x_head, x_tail) = x.split_at(full * BLOCK);
        // GROUP blocks at a time in lockstep (their running sums are independent chains),
        // then the full blocks left over, then the last one.
        let span = GROUP * BLOCK;
        let grouped = full / GROUP * span;
        for ((out, xg), t) in head[..grouped]
            .chunks_exact_mut(span)
            .zip(x_head.chunks_exact(span))
            .zip(totals.chunks_exact_mut(GROUP))
        {
            lockstep(out, xg, t, mean);
        }
        for ((out, xb), t) in head[grouped..]
            .chunks_exact_mut(BLOCK)
            .zip(x_head[grouped..].chunks_exact(BLOCK))
            .zip(&mut totals[grouped / BLOCK..])
        {
            *t = local_sums(out, xb, mean);
        }
        local_sums(tail, x_tail, mean);
        let mut offset = Vec::with_capacity(full + 1);
        let mut start = Dd::default();
        offset.push(start);
        for t in totals {
            start = start.add(t);
            offset.push(start);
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

/// Blocks summed side by side by [`lockstep`].
const GROUP: usize = 4;

/// One block: out[t] = fl(Σ_(i<t) (x_i − mean)) for t = 1 .. out.len() (out[0] stays 0),
/// compensated, with `xb` holding at least out.len() − 1 samples; returns the compensated
/// sum of all of `xb` (the block total when it holds B samples).
fn local_sums(out: &mut [f64], xb: &[f64], mean: f64) -> Dd {
    let mut acc = BlockedSum::default();
    for (l, &v) in out.iter_mut().skip(1).zip(xb) {
        acc.add(v - mean);
        *l = acc.value();
    }
    for &v in xb.get(out.len().saturating_sub(1)..).unwrap_or(&[]) {
        acc.add(v - mean);
    }
    acc.parts()
}

/// [`local_sums`] on GROUP full blocks side by side (the same operations in the same order
/// for each): `out` and `xg` hold GROUP · B values, `totals` GROUP.
fn lockstep(out: &mut [f64], xg: &[f64], totals: &mut [Dd], mean: f64) {
    let out: &mut [f64; GROUP * BLOCK] = out.try_into().expect("GROUP blocks");
    let xg: &[f64; GROUP * BLOCK] = xg.try_into().expect("GROUP blocks");
    let mut acc = [BlockedSum::default(); GROUP];
    for t in 1..BLOCK {
        for (g, a) in acc.iter_mut().enumerate() {
            a.add(xg[g * BLOCK + t - 1] - mean);
            out[g * BLOCK + t] = a.value();
        }
    }
    for ((g, a), total) in acc.iter_mut().enumerate().zip(totals) {
        a.add(xg[g * BLOCK + BLOCK - 1] - mean);
        *total = a.parts();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn local_sums_restart_at_block_starts_and_offsets_are_exact() {
        // Integers with an integer mean: every sum is exact, so the block-local angle must
        // reproduce the plain cumulative sum bit for bit.
        let n = 9 * BLOCK + 17;
        let mut x: Vec<f64> = (0..n).map(|i| ((i * 7919) % 13) as f64 * 1e6).collect();
        let head: f64 = x[..n - 1].iter().sum();
        let mean = (head / (n - 1) as f64).ceil();
        x[n - 1] = mean * n as f64 - head;
        let a = BlockAngle::new(&x, mean);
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
        let x = vec![1e4 + 0.1; 2 * BLOCK + 5];
        let a = BlockAngle::new(&x, x[0]);
        assert!(a.local.iter().all(|&v| v == 0.0));
        assert!(a.offset.iter().all(|o| o.value() == 0.0));
    }
}
