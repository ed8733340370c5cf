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
//! on a second difference. (Each y_i = fl(x_i − x̄) is itself one rounding, u |y_i|, as in any
//! mean removal; it is exact when x_i is within a factor 2 of x̄, as under a large bias.)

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
        #[cfg(target_arch = "x86_64")]
        let avx2 = std::arch::is_x86_feature_detected!("avx2");
        let grouped = full / GROUP * span;
        for ((out, xg), t) in head[..grouped]
            .chunks_exact_mut(span)
            .zip(x_head.chunks_exact(span))
            .zip(totals.chunks_exact_mut(GROUP))
        {
            #[cfg(target_arch = "x86_64")]
            if avx2 {
                // SAFETY: the processor has AVX2 (checked above).
                unsafe { lockstep_avx2(out, xg, t, mean) };
                continue;
            }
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

/// [`lockstep`] with the GROUP = 4 blocks as the lanes of an AVX vector: four samples of
/// each block are loaded, transposed 4 × 4, summed one step at a time, and transposed
/// back. Bit for bit the result of [`lockstep`].
///
/// # Safety
/// The processor must have AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn lockstep_avx2(out: &mut [f64], xg: &[f64], totals: &mut [Dd], mean: f64) {
    use std::arch::x86_64::*;
    #[inline(always)]
    fn transpose(r: [__m256d; 4]) -> [__m256d; 4] {
        // SAFETY: plain register shuffles; the caller has AVX2.
        unsafe {
            let t0 = _mm256_unpacklo_pd(r[0], r[1]);
            let t1 = _mm256_unpackhi_pd(r[0], r[1]);
            let t2 = _mm256_unpacklo_pd(r[2], r[3]);
            let t3 = _mm256_unpackhi_pd(r[2], r[3]);
            [
                _mm256_permute2f128_pd(t0, t2, 0x20),
                _mm256_permute2f128_pd(t1, t3, 0x20),
                _mm256_permute2f128_pd(t0, t2, 0x31),
                _mm256_permute2f128_pd(t1, t3, 0x31),
            ]
        }
    }
    const _: () = assert!(GROUP == 4 && BLOCK % 4 == 0);
    assert!(out.len() == GROUP * BLOCK && xg.len() == GROUP * BLOCK && totals.len() == GROUP);
    let (po, px) = (out.as_mut_ptr(), xg.as_ptr());
    let mu = _mm256_set1_pd(mean);
    let (mut s, mut c) = (_mm256_setzero_pd(), _mm256_setzero_pd());
    let mut t = 0;
    while t < BLOCK {
        // SAFETY: g B + t + 4 ≤ GROUP B for every g < 4 and t ≤ B − 4.
        let rows = unsafe { [0, 1, 2, 3].map(|g| _mm256_loadu_pd(px.add(g * BLOCK + t))) };
        let mut vals = transpose(rows);
        for v in vals.iter_mut() {
            // acc.add(x − mean), then acc.value(), in each lane.
            let y = _mm256_sub_pd(*v, mu);
            let sum = _mm256_add_pd(s, y);
            let bb = _mm256_sub_pd(sum, s);
            let e = _mm256_add_pd(
                _mm256_sub_pd(s, _mm256_sub_pd(sum, bb)),
                _mm256_sub_pd(y, bb),
            );
            s = sum;
            c = _mm256_add_pd(c, e);
            *v = _mm256_add_pd(s, c);
        }
        // Sample t + j of block g gives point t + j + 1; the last sample of a block only
        // completes its total (point B is the next block's first, which stays 0).
        let rows = transpose(vals);
        for (g, row) in rows.iter().enumerate() {
            let at = g * BLOCK + t + 1;
            if t + 4 < BLOCK {
                // SAFETY: at + 4 ≤ g B + B ≤ GROUP B.
                unsafe { _mm256_storeu_pd(po.add(at), *row) };
            } else {
                let mut tmp = [0.0f64; 4];
                // SAFETY: tmp holds four values.
                unsafe { _mm256_storeu_pd(tmp.as_mut_ptr(), *row) };
                out[at..at + 3].copy_from_slice(&tmp[..3]);
            }
        }
        t += 4;
    }
    let (mut hi, mut lo) = ([0.0f64; 4], [0.0f64; 4]);
    // SAFETY: both arrays hold four values.
    unsafe {
        _mm256_storeu_pd(hi.as_mut_ptr(), s);
        _mm256_storeu_pd(lo.as_mut_ptr(), c);
    }
    for (g, total) in totals.iter_mut().enumerate() {
        *total = Dd {
            hi: hi[g],
            lo: lo[g],
        };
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
    fn lockstep_paths_equal_block_by_block_sums_bit_for_bit() {
        let x: Vec<f64> = (0..GROUP * BLOCK)
            .map(|i| ((i as f64) * 0.613).sin() * 1e3 + 1e4)
            .collect();
        let mean = 1e4 + 0.123;
        let mut want = vec![0.0; GROUP * BLOCK];
        let mut want_totals = [Dd::default(); GROUP];
        for ((o, xb), t) in want
            .chunks_exact_mut(BLOCK)
            .zip(x.chunks_exact(BLOCK))
            .zip(&mut want_totals)
        {
            *t = local_sums(o, xb, mean);
        }
        let mut got = vec![0.0; GROUP * BLOCK];
        let mut totals = [Dd::default(); GROUP];
        lockstep(&mut got, &x, &mut totals, mean);
        assert_eq!((&got, &totals), (&want, &want_totals));
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            let mut got = vec![0.0; GROUP * BLOCK];
            let mut totals = [Dd::default(); GROUP];
            // SAFETY: checked just above.
            unsafe { lockstep_avx2(&mut got, &x, &mut totals, mean) };
            assert_eq!((&got, &totals), (&want, &want_totals));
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
