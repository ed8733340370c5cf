//! The register blocks of [`kernel`](super::kernel) written with WebAssembly `simd128`
//! intrinsics (f64x2), for the package's SIMD build.
//!
//! LLVM's autovectorised form of the portable blocks keeps the accumulators in the block's
//! arrays, i.e. in linear memory: each tap loads and stores every accumulator, and V8 cannot
//! keep them in registers. Here each block runs in sub-blocks of [`SUB`] outputs whose
//! accumulators are v128 locals (4 + 4, which with the 4 coefficient splats and 2 loads fit
//! the 15 vector registers V8 has on x86-64), the tap loop inside.
//!
//! The operations and their order are those of the portable blocks without FMA
//! (`acc + h·e` then `+ g·o`, per output), so the results are the same bits; so are those of
//! the paired forward block, [`forward_block_pairs`], which the kernel runs in this build
//! instead of [`forward_block`]. WebAssembly
//! has no FMA: `FMA` is there for the kernel's one signature and is always false.

use core::arch::wasm32::{
    f64x2_add, f64x2_mul, f64x2_splat, i64x2_shuffle, v128, v128_load, v128_store,
};

/// Outputs per sub-block: 4 f64x2 accumulators per filter.
const SUB: usize = 8;
const VECS: usize = SUB / 2;

/// The vector at `p + at`.
///
/// # Safety
/// `p[at]` and `p[at + 1]` must be in bounds of one slice (v128.load needs no alignment).
#[inline(always)]
unsafe fn load(p: *const f64, at: usize) -> v128 {
    // SAFETY: as the caller guarantees.
    unsafe { v128_load(p.add(at).cast::<v128>()) }
}

#[inline(always)]
fn store(v: &mut [f64], at: usize, x: v128) {
    let p = v[at..at + 2].as_mut_ptr();
    // SAFETY: the two values are in bounds (the slice above).
    unsafe { v128_store(p.cast::<v128>(), x) }
}

/// `acc + c0·x0 + c1·x1`, in that order.
#[inline(always)]
fn madd2(acc: v128, c0: v128, x0: v128, c1: v128, x1: v128) -> v128 {
    f64x2_add(f64x2_add(acc, f64x2_mul(c0, x0)), f64x2_mul(c1, x1))
}

/// The forward block: `a[k] = Σ_l h(2l) E[k + l] + h(2l + 1) O[k + l]`, likewise `d` with
/// the high-pass filter, for `k < N` (a multiple of [`SUB`]).
#[inline(always)]
pub(super) fn forward_block<const FMA: bool, const N: usize>(
    rec_lo: &[f64],
    rec_hi: &[f64],
    even: &[f64],
    odd: &[f64],
) -> ([f64; N], [f64; N]) {
    let pairs = rec_lo.len() / 2;
    assert!(N % SUB == 0 && rec_hi.len() == rec_lo.len());
    assert!(even.len() >= N + pairs - 1 && odd.len() >= N + pairs - 1);
    let (ep, op) = (even.as_ptr(), odd.as_ptr());
    let mut a = [0.0f64; N];
    let mut d = [0.0f64; N];
    for h in (0..N).step_by(SUB) {
        let mut acc_a = [f64x2_splat(0.0); VECS];
        let mut acc_d = [f64x2_splat(0.0); VECS];
        for l in 0..pairs {
            let (h0, h1) = (f64x2_splat(rec_lo[2 * l]), f64x2_splat(rec_lo[2 * l + 1]));
            let (g0, g1) = (f64x2_splat(rec_hi[2 * l]), f64x2_splat(rec_hi[2 * l + 1]));
            for i in 0..VECS {
                // SAFETY: h + l + 2i + 1 ≤ N − 1 + pairs − 1, within both windows (asserted).
                let (e, o) = unsafe { (load(ep, h + l + 2 * i), load(op, h + l + 2 * i)) };
                acc_a[i] = madd2(acc_a[i], h0, e, h1, o);
                acc_d[i] = madd2(acc_d[i], g0, e, g1, o);
            }
        }
        for i in 0..VECS {
            store(&mut a, h + 2 * i, acc_a[i]);
            store(&mut d, h + 2 * i, acc_d[i]);
        }
    }
    (a, d)
}

/// The inverse block: `e[k] = Σ_l h(2l) A[s − l + k] + g(2l) D[s − l + k]` and `o[k]` with
/// the odd taps, `s = start` (≥ taps/2 − 1), for `k < N`. Without `DENSE` (all the window's
/// details are zero) the detail taps are left out and `d_win` is not read.
#[inline(always)]
pub(super) fn inverse_block<const FMA: bool, const N: usize, const DENSE: bool>(
    rec_lo: &[f64],
    rec_hi: &[f64],
    a_win: &[f64],
    d_win: &[f64],
    start: usize,
) -> ([f64; N], [f64; N]) {
    let pairs = rec_lo.len() / 2;
    assert!(N % SUB == 0 && rec_hi.len() == rec_lo.len() && start + 1 >= pairs);
    assert!(a_win.len() >= start + N && (!DENSE || d_win.len() >= start + N));
    let (ap, dp) = (a_win.as_ptr(), d_win.as_ptr());
    let mut e = [0.0f64; N];
    let mut o = [0.0f64; N];
    for h in (0..N).step_by(SUB) {
        let mut acc_e = [f64x2_splat(0.0); VECS];
        let mut acc_o = [f64x2_splat(0.0); VECS];
        for l in 0..pairs {
            let (h0, h1) = (f64x2_splat(rec_lo[2 * l]), f64x2_splat(rec_lo[2 * l + 1]));
            let at = start - l + h;
            if DENSE {
                let (g0, g1) = (f64x2_splat(rec_hi[2 * l]), f64x2_splat(rec_hi[2 * l + 1]));
                for i in 0..VECS {
                    // SAFETY: at + 2i + 1 ≤ start + N − 1, within both windows (asserted).
                    let (av, dv) = unsafe { (load(ap, at + 2 * i), load(dp, at + 2 * i)) };
                    acc_e[i] = madd2(acc_e[i], h0, av, g0, dv);
                    acc_o[i] = madd2(acc_o[i], h1, av, g1, dv);
                }
            } else {
                for i in 0..VECS {
                    // SAFETY: at + 2i + 1 ≤ start + N − 1, within the window (asserted).
                    let av = unsafe { load(ap, at + 2 * i) };
                    acc_e[i] = f64x2_add(acc_e[i], f64x2_mul(h0, av));
                    acc_o[i] = f64x2_add(acc_o[i], f64x2_mul(h1, av));
                }
            }
        }
        for i in 0..VECS {
            store(&mut e, h + 2 * i, acc_e[i]);
            store(&mut o, h + 2 * i, acc_o[i]);
        }
    }
    (e, o)
}

/// Outputs per sub-block of [`forward_block_pairs`]: one accumulator per output and filter,
/// 4 + 4, with the two filter pairs and the input vector: no spills in V8.
const PSUB: usize = 4;

/// The forward block from `pw[i] = P[2k0 + i]` (an interleaved window, or the input itself):
/// output k's accumulator gathers `[h(2l), h(2l + 1)] · [P[2k + 2l], P[2k + 2l + 1]]` over
/// the tap pairs l, so its lanes hold the even and the odd taps' sums, which are added at the
/// end. Against [`forward_block`]: no de-interleaved window, one vector load per output and
/// tap pair, and the filters loaded as vectors rather than splatted.
#[inline(always)]
pub(super) fn forward_block_pairs<const N: usize>(
    rec_lo: &[f64],
    rec_hi: &[f64],
    pw: &[f64],
) -> ([f64; N], [f64; N]) {
    let pairs = rec_lo.len() / 2;
    assert!(N % PSUB == 0 && rec_hi.len() == rec_lo.len());
    assert!(pw.len() >= 2 * (N + pairs - 1));
    let (p, lp, hp) = (pw.as_ptr(), rec_lo.as_ptr(), rec_hi.as_ptr());
    let mut a = [0.0f64; N];
    let mut d = [0.0f64; N];
    for h in (0..N).step_by(PSUB) {
        let mut acc_a = [f64x2_splat(0.0); PSUB];
        let mut acc_d = [f64x2_splat(0.0); PSUB];
        for l in 0..pairs {
            // SAFETY: 2l + 1 < taps (even), within both filters.
            let (cl, ch) = unsafe { (load(lp, 2 * l), load(hp, 2 * l)) };
            for b in 0..PSUB {
                // SAFETY: 2(h + b + l) + 1 ≤ 2(N + pairs − 1) − 1, within `pw` (asserted).
                let v = unsafe { load(p, 2 * (h + b + l)) };
                acc_a[b] = f64x2_add(acc_a[b], f64x2_mul(cl, v));
                acc_d[b] = f64x2_add(acc_d[b], f64x2_mul(ch, v));
            }
        }
        // [even + odd] of two outputs at once: lanes 0 of both, plus lanes 1 of both.
        for b in (0..PSUB).step_by(2) {
            let sum = |x: v128, y: v128| {
                f64x2_add(i64x2_shuffle::<0, 2>(x, y), i64x2_shuffle::<1, 3>(x, y))
            };
            store(&mut a, h + b, sum(acc_a[b], acc_a[b + 1]));
            store(&mut d, h + b, sum(acc_d[b], acc_d[b + 1]));
        }
    }
    (a, d)
}
