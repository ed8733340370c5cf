//! The register blocks of [`kernel`](super::kernel) in portable Rust, which LLVM
//! vectorises (natively, and in WebAssembly without `simd128`). `FMA` chooses fused
//! multiply-adds, for the copy of the levels compiled with AVX2 + FMA.
//!
//! Windows are polyphase (see the kernel's docs): the forward reads `E`, `O` from the
//! block's first output on; the inverse reads `A`, `D` backwards from `start`.

#[inline(always)]
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// One block of forward outputs: `a[k] = Σ_l h(2l) E[k + l] + h(2l + 1) O[k + l]`, likewise
/// `d` with the high-pass filter, for `k < N`.
#[inline(always)]
pub(super) fn forward_block<const FMA: bool, const N: usize>(
    rec_lo: &[f64],
    rec_hi: &[f64],
    even: &[f64],
    odd: &[f64],
) -> ([f64; N], [f64; N]) {
    if FMA {
        return forward_block_split::<N>(rec_lo, rec_hi, even, odd);
    }
    let mut a = [0.0f64; N];
    let mut d = [0.0f64; N];
    for l in 0..rec_lo.len() / 2 {
        let (h0, h1) = (rec_lo[2 * l], rec_lo[2 * l + 1]);
        let (g0, g1) = (rec_hi[2 * l], rec_hi[2 * l + 1]);
        let e = &even[l..l + N];
        let o = &odd[l..l + N];
        for k in 0..N {
            a[k] = madd::<FMA>(h1, o[k], madd::<FMA>(h0, e[k], a[k]));
            d[k] = madd::<FMA>(g1, o[k], madd::<FMA>(g0, e[k], d[k]));
        }
    }
    (a, d)
}

/// Sub-blocks of the FMA path: 4 accumulators of this many outputs (8 AVX2 registers).
const SPLIT: usize = 8;

/// [`forward_block`] for FMA: the even and the odd taps in separate accumulators, added at
/// the end, so that each accumulator takes one FMA per tap pair instead of two in a chain (the
/// chain's latency, not the FMA units, bounded the fused form: 10.5–11.5 against 12.1–13.0
/// ms for a 2^20 denoise). Without FMA (WebAssembly) the fused form measured faster.
#[inline(always)]
fn forward_block_split<const N: usize>(
    rec_lo: &[f64],
    rec_hi: &[f64],
    even: &[f64],
    odd: &[f64],
) -> ([f64; N], [f64; N]) {
    let mut a = [0.0f64; N];
    let mut d = [0.0f64; N];
    for h in (0..N).step_by(SPLIT) {
        let mut acc = [[0.0f64; SPLIT]; 4];
        for l in 0..rec_lo.len() / 2 {
            let (h0, h1) = (rec_lo[2 * l], rec_lo[2 * l + 1]);
            let (g0, g1) = (rec_hi[2 * l], rec_hi[2 * l + 1]);
            let e = &even[h + l..h + l + SPLIT];
            let o = &odd[h + l..h + l + SPLIT];
            for k in 0..SPLIT {
                acc[0][k] = h0.mul_add(e[k], acc[0][k]);
                acc[1][k] = h1.mul_add(o[k], acc[1][k]);
                acc[2][k] = g0.mul_add(e[k], acc[2][k]);
                acc[3][k] = g1.mul_add(o[k], acc[3][k]);
            }
        }
        for k in 0..SPLIT {
            a[h + k] = acc[0][k] + acc[1][k];
            d[h + k] = acc[2][k] + acc[3][k];
        }
    }
    (a, d)
}

/// One block of inverse outputs: `e[k] = Σ_l h(2l) A[start − l + k] + g(2l) D[start − l + k]`,
/// `o[k]` with the odd taps, for `k < N` (`start` ≥ taps/2 − 1). Without `DENSE` (all the
/// window's details are zero) the detail taps are left out and `d_win` is not read.
#[inline(always)]
pub(super) fn inverse_block<const FMA: bool, const N: usize, const DENSE: bool>(
    rec_lo: &[f64],
    rec_hi: &[f64],
    a_win: &[f64],
    d_win: &[f64],
    start: usize,
) -> ([f64; N], [f64; N]) {
    let mut e = [0.0f64; N];
    let mut o = [0.0f64; N];
    for l in 0..rec_lo.len() / 2 {
        let at = start - l;
        let av = &a_win[at..at + N];
        let (h0, h1) = (rec_lo[2 * l], rec_lo[2 * l + 1]);
        if DENSE {
            let dv = &d_win[at..at + N];
            let (g0, g1) = (rec_hi[2 * l], rec_hi[2 * l + 1]);
            for k in 0..N {
                e[k] = madd::<FMA>(g0, dv[k], madd::<FMA>(h0, av[k], e[k]));
                o[k] = madd::<FMA>(g1, dv[k], madd::<FMA>(h1, av[k], o[k]));
            }
        } else {
            for k in 0..N {
                e[k] = madd::<FMA>(h0, av[k], e[k]);
                o[k] = madd::<FMA>(h1, av[k], o[k]);
            }
        }
    }
    (e, o)
}

/// The forward block from an interleaved window `pw[i] = P[2k0 + i]`: per output, the even
/// taps and the odd taps summed apart, `h(2l)·P[2k + 2l]` and `h(2l + 1)·P[2k + 2l + 1]`, and
/// added at the end (the order of the `simd128` build's lanes, which is the one that runs it;
/// this copy keeps the kernel's code the same on every target, and its tests).
#[inline(always)]
pub(super) fn forward_block_pairs<const N: usize>(
    rec_lo: &[f64],
    rec_hi: &[f64],
    pw: &[f64],
) -> ([f64; N], [f64; N]) {
    let pairs = rec_lo.len() / 2;
    assert!(rec_hi.len() == rec_lo.len() && pw.len() >= 2 * (N + pairs - 1));
    let mut a = [0.0f64; N];
    let mut d = [0.0f64; N];
    for k in 0..N {
        let (mut a_even, mut a_odd, mut d_even, mut d_odd) = (0.0, 0.0, 0.0, 0.0);
        for l in 0..pairs {
            let (e, o) = (pw[2 * (k + l)], pw[2 * (k + l) + 1]);
            a_even += rec_lo[2 * l] * e;
            a_odd += rec_lo[2 * l + 1] * o;
            d_even += rec_hi[2 * l] * e;
            d_odd += rec_hi[2 * l + 1] * o;
        }
        a[k] = a_even + a_odd;
        d[k] = d_even + d_odd;
    }
    (a, d)
}
