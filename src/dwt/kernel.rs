//! One level of the periodized orthonormal filter bank, forward and inverse.
//!
//! PyWavelets' `periodization` mode on an input of length L: an odd L is first extended by
//! repeating the last sample, giving the even length Ne; then
//!
//! ```text
//! cA[k] = Σ_j dec_lo[j] · xe[(2k + F/2 − j) mod Ne],   k = 0 .. Ne/2 − 1
//! cD[k] = Σ_j dec_hi[j] · xe[(2k + F/2 − j) mod Ne]
//! ```
//!
//! With `rec = reverse(dec)` and `s = 1 − F/2` this is a dot product over a window of the
//! wrapped buffer `P[u] = xe[(u + s) mod Ne]`: `cA[k] = Σ_i rec_lo[i] · P[2k + i]`.
//! The inverse is the adjoint (the transform is orthogonal on the extended signal), followed
//! by dropping the extension.
//!
//! # Layout for the vector unit (polyphase)
//! The wrapped buffer is stored de-interleaved, even samples `E[u] = P[2u]` then odd samples
//! `O[u] = P[2u + 1]`, so that
//!
//! ```text
//! cA[k] = Σ_l rec_lo[2l] · E[k + l] + rec_lo[2l + 1] · O[k + l]
//! ```
//!
//! is, for each tap pair l, a multiply-add over consecutive k: the inner loops run over
//! blocks of consecutive outputs held in registers and vectorise. The inverse is the same
//! in gather form over the output phases (see [`inverse_level`]). The blocks themselves are
//! in [`block_portable`](super::block_portable), which LLVM vectorises; on x86-64 a copy of
//! the levels compiled for AVX2 + FMA is chosen at run time when the processor has them. The
//! WebAssembly build with `simd128` uses [`block_simd128`](super::block_simd128) instead:
//! f64x2 intrinsics with the accumulators in registers, the same operations in the same order
//! in the inverse; its forward runs the paired blocks on interleaved input (see
//! [`PAIRED_BUILD`]), whose sums are rounded in another order.
//!
//! # Streaming, in place, one chunk at a time
//! A level runs over chunks of [`CHUNK`] outputs. Each chunk first copies the input window it
//! needs into two small polyphase arrays on the stack (they stay in the L1 cache), then
//! computes its outputs from them. No level-sized scratch is written or read back, and once
//! a chunk's window is copied its outputs may overwrite the level's input:
//! - [`forward_level`] compacts: cA_j overwrites the front of cA_(j−1) in the same buffer
//!   (chunk k0 writes positions [k0, k0 + C) and every later chunk reads from 2·k0 − F/2 + 1
//!   on), cD_j goes to its own slice. The few samples the last chunk reads wrapped around from
//!   the start are saved before the level begins.
//! - [`inverse_level`] expands: cA_(j−1) overwrites cA_j, the chunks running from the top down
//!   (chunk u0 writes from 2·u0 − F/2 + 1 on, the chunks below read below u0). The top values
//!   the bottom chunk reads wrapped around are saved first.
//!
//! # Zero detail coefficients cost nothing in the inverse
//! After thresholding most detail coefficients of a noise-dominated log are exactly 0. The
//! inverse checks each block's window of (thresholded) detail coefficients and, when all are
//! zero, runs the approximation taps only: half the multiply-adds. The result is the same,
//! since the skipped terms are exact zeros.

use std::mem::MaybeUninit;

#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
use super::block_portable as blocks;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use super::block_simd128 as blocks;

/// Outputs per register block: two accumulator blocks (a and d, or e and o). 16 values are
/// 4 + 4 AVX2 registers natively. In WebAssembly a block of 32 runs as 4 sub-blocks of 8
/// (`block_simd128`); with the autovectorised portable blocks 8 → 16 → 32 outputs gave
/// 38 → 30.5 → 27.5 ms for a 2^20 denoise in Node (64: no better).
#[cfg(not(target_arch = "wasm32"))]
const BLOCK: usize = 16;
#[cfg(target_arch = "wasm32")]
const BLOCK: usize = 32;
/// Outputs per register block of the inverse. In WebAssembly 16 measured faster than 32 or
/// 8 once most blocks run the approximation taps only (22.4 against 23.6 and 23.1 ms).
#[cfg(target_arch = "wasm32")]
const IBLOCK: usize = 16;
#[cfg(not(target_arch = "wasm32"))]
const IBLOCK: usize = BLOCK;

/// Outputs per chunk, a multiple of [`BLOCK`]: each chunk's two polyphase windows take
/// 2 × (CHUNK + 32) values, 8.7 KiB of stack.
const CHUNK: usize = 512;

/// The largest filter the kernels take (db20 and sym20 have 40 taps).
pub(crate) const MAX_TAPS: usize = 64;

/// Length of a chunk's polyphase window: CHUNK outputs rounded to whole blocks, plus the
/// filter's tap pairs minus one.
const WINDOW: usize = CHUNK + MAX_TAPS / 2;

/// Whether the forward level runs the paired blocks (`forward_block_pairs`: one 2-lane
/// accumulator per output, its even taps in one lane and its odd taps in the other, added at
/// the end) on an interleaved window, or on straight input, instead of the polyphase blocks on
/// de-interleaved windows. The `simd128` build does: in Node, 7.2M-sample denoise (into
/// `out`) 164 → 151 ms, with the straight input half of that (median of 40 paired runs).
/// Its sums are rounded in another order, so its bits differ from the portable blocks' (by
/// about an ulp; the FMA copy's differ too).
const PAIRED_BUILD: bool = cfg!(all(target_arch = "wasm32", target_feature = "simd128"));

/// Copies `src` into the (possibly uninitialised) `dst` of the same length.
#[inline(always)]
fn write(dst: &mut [MaybeUninit<f64>], src: &[f64]) {
    for (d, &v) in dst.iter_mut().zip(src) {
        d.write(v);
    }
}

/// `s` as a slice the forward level may write to (it only ever writes initialised values).
pub(crate) fn as_out(s: &mut [f64]) -> &mut [MaybeUninit<f64>] {
    // SAFETY: MaybeUninit<f64> has the layout of f64, and the kernels only store initialised
    // f64 values through the returned slice, so `s` stays initialised.
    unsafe { &mut *(s as *mut [f64] as *mut [MaybeUninit<f64>]) }
}

/// Wrapped index `(u + s) mod ne` with `s = 1 − taps/2`, without a division in the common
/// case (the loops run more than once only when the filter is longer than the signal). The
/// period `ne` is a level's extended length (the forward's input, the inverse's output) or,
/// for the inverse's bands, half of it.
#[inline]
fn wrap(u: usize, taps: usize, ne: usize) -> usize {
    let mut t = u as isize - (taps / 2 - 1) as isize;
    let ne = ne as isize;
    while t < 0 {
        t += ne;
    }
    while t >= ne {
        t -= ne;
    }
    t as usize
}

/// Whether the AVX2 + FMA copies of the levels run on this processor.
#[inline]
fn has_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// One forward level. The input (length `len` ≥ 1) is `x` when given, else `chain[..len]`;
/// cA (ceil(len/2) values) is written to `chain[..ceil(len/2)]` (over the input when it is
/// there) and cD to `cd` (ceil(len/2) values). `rec_lo`, `rec_hi`: the reconstruction
/// filters (even length ≤ [`MAX_TAPS`]).
pub(crate) fn forward_level(
    x: Option<&[f64]>,
    chain: &mut [f64],
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    cd: &mut [MaybeUninit<f64>],
) {
    #[cfg(target_arch = "x86_64")]
    if has_fma() {
        // SAFETY: the processor has AVX2 and FMA (checked just above).
        unsafe { forward_avx2(x, chain, len, rec_lo, rec_hi, cd) };
        return;
    }
    let _ = has_fma;
    forward_generic::<false, PAIRED_BUILD>(x, chain, len, rec_lo, rec_hi, cd);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn forward_avx2(
    x: Option<&[f64]>,
    chain: &mut [f64],
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    cd: &mut [MaybeUninit<f64>],
) {
    forward_generic::<true, false>(x, chain, len, rec_lo, rec_hi, cd);
}

#[inline(always)]
fn forward_generic<const FMA: bool, const PAIRED: bool>(
    x: Option<&[f64]>,
    chain: &mut [f64],
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    cd: &mut [MaybeUninit<f64>],
) {
    let taps = rec_lo.len();
    assert!(taps <= MAX_TAPS, "filters have at most {MAX_TAPS} taps");
    let pairs = taps / 2;
    let s0 = pairs - 1;
    let ne = len + (len & 1);
    let half = ne / 2;
    assert!(len >= 1 && cd.len() == half && chain.len() >= half);
    // The samples the last chunk reads wrapped around (at most the first taps − 1; all of a
    // short signal), saved before the chunks overwrite them.
    let head_len = len.min(MAX_TAPS);
    let mut head = [0.0f64; MAX_TAPS];
    head[..head_len].copy_from_slice(match x {
        Some(x) => &x[..head_len],
        None => &chain[..head_len],
    });
    // The window of output k: E[u] = P[2u], O[u] = P[2u + 1] for u = k .. k + pairs − 1, with
    // P[v] = xe[(v − s0) mod ne]. Interior u (lo ≤ u < hi) read x[2u − s0], x[2u + 1 − s0]
    // directly; the others wrap around or repeat the last sample of an odd-length input.
    let used = half + pairs - 1;
    let lo = s0.div_ceil(2).min(used);
    let hi = if len + s0 >= 2 {
        ((len + s0 - 2) / 2 + 1).clamp(lo, used)
    } else {
        lo
    };
    // The chunk's window: interleaved for the paired blocks, else even | odd.
    let mut win = [0.0f64; 2 * WINDOW];
    let mut k0 = 0;
    while k0 < half {
        let cnt = CHUNK.min(half - k0);
        let end = k0 + cnt + pairs - 1;
        // The paired blocks read a chunk that is all interior (and whole blocks) straight
        // from the input: the window would be a plain copy of it.
        let direct;
        {
            let src: &[f64] = match x {
                Some(x) => x,
                None => &chain[..len],
            };
            // An edge position is either among the saved first samples or the last sample
            // (position len − 1 ≥ half, which cA never overwrites).
            let at = |v: usize| {
                let t = wrap(v, taps, ne).min(len - 1);
                if t < head_len {
                    head[t]
                } else {
                    src[t]
                }
            };
            let (a, b) = (lo.clamp(k0, end), hi.clamp(k0, end));
            direct = PAIRED && a == k0 && b == end && cnt % BLOCK == 0;
            if PAIRED && !direct {
                // win[2i + p] = P[2(k0 + i) + p].
                for u in (k0..a).chain(b..end) {
                    win[2 * (u - k0)] = at(2 * u);
                    win[2 * (u - k0) + 1] = at(2 * u + 1);
                }
                if b > a {
                    win[2 * (a - k0)..2 * (b - k0)].copy_from_slice(&src[2 * a - s0..2 * b - s0]);
                }
            } else if !PAIRED {
                let (even, odd) = win.split_at_mut(WINDOW);
                for u in (k0..a).chain(b..end) {
                    even[u - k0] = at(2 * u);
                    odd[u - k0] = at(2 * u + 1);
                }
                if b > a {
                    let pairs_in = src[2 * a - s0..2 * b - s0].chunks_exact(2);
                    for ((e, o), p) in even[a - k0..b - k0]
                        .iter_mut()
                        .zip(odd[a - k0..b - k0].iter_mut())
                        .zip(pairs_in)
                    {
                        *e = p[0];
                        *o = p[1];
                    }
                }
            }
        }
        let mut b0 = 0;
        while b0 < cnt {
            let (a, d) = if PAIRED {
                let w: &[f64] = if direct {
                    let src: &[f64] = match x {
                        Some(x) => x,
                        None => &chain[..len],
                    };
                    // Block b0 reads P[2(k0 + b0) ..], input position 2(k0 + b0) − s0 on.
                    let at = 2 * (k0 + b0) - s0;
                    &src[at..at + 2 * (BLOCK + pairs - 1)]
                } else {
                    &win[2 * b0..]
                };
                blocks::forward_block_pairs::<BLOCK>(rec_lo, rec_hi, w)
            } else {
                let (even, odd) = win.split_at(WINDOW);
                blocks::forward_block::<FMA, BLOCK>(rec_lo, rec_hi, &even[b0..], &odd[b0..])
            };
            let m = BLOCK.min(cnt - b0);
            let k = k0 + b0;
            if m == BLOCK {
                // A fixed-size copy: stores, not a call to memcpy.
                chain[k..k + BLOCK].copy_from_slice(&a);
                write(&mut cd[k..k + BLOCK], &d);
            } else {
                chain[k..k + m].copy_from_slice(&a[..m]);
                write(&mut cd[k..k + m], &d[..m]);
            }
            b0 += BLOCK;
        }
        k0 += cnt;
    }
}

/// One inverse level: cA_j in `chain[..half]` and cD_j in `cd` (half values, each mapped by
/// `map` as it is read, e.g. a threshold) → the level's input, `len` = 2·half or 2·half − 1
/// values, written to `chain[..len]` over cA_j.
///
/// The adjoint of the forward level, in periodic gather form over the output phases: with
/// indices taken mod half,
///
/// ```text
/// E[u] = Σ_l rec_lo[2l] a[u − l] + rec_hi[2l] d[u − l]            u = 0 .. half − 1
/// O[u] = Σ_l rec_lo[2l + 1] a[u − l] + rec_hi[2l + 1] d[u − l]
/// out[(2u − s0) mod ne] = E[u],  out[(2u + 1 − s0) mod ne] = O[u],  s0 = taps/2 − 1
/// ```
///
/// (the repeated last sample of an odd-length input, position ne − 1, is dropped).
pub(crate) fn inverse_level<F: Fn(f64) -> f64>(
    chain: &mut [f64],
    half: usize,
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    cd: &[f64],
    map: F,
) {
    #[cfg(target_arch = "x86_64")]
    if has_fma() {
        // SAFETY: the processor has AVX2 and FMA (checked just above).
        unsafe { inverse_avx2(chain, half, len, rec_lo, rec_hi, cd, map) };
        return;
    }
    inverse_generic::<false, F>(chain, half, len, rec_lo, rec_hi, cd, map);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn inverse_avx2<F: Fn(f64) -> f64>(
    chain: &mut [f64],
    half: usize,
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    cd: &[f64],
    map: F,
) {
    inverse_generic::<true, F>(chain, half, len, rec_lo, rec_hi, cd, map);
}

#[inline(always)]
fn inverse_generic<const FMA: bool, F: Fn(f64) -> f64>(
    chain: &mut [f64],
    half: usize,
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    cd: &[f64],
    map: F,
) {
    let taps = rec_lo.len();
    assert!(taps <= MAX_TAPS, "filters have at most {MAX_TAPS} taps");
    let pairs = taps / 2;
    let s0 = pairs - 1;
    let ne = 2 * half;
    assert!(half >= 1 && cd.len() == half && (len == ne || len + 1 == ne) && chain.len() >= len);
    // The top of cA_j, which the bottom chunk reads wrapped around after the chunks above
    // have overwritten it (all of a short band).
    let tail_len = half.min(MAX_TAPS);
    let tail_start = half - tail_len;
    let mut tail = [0.0f64; MAX_TAPS];
    tail[..tail_len].copy_from_slice(&chain[tail_start..half]);
    let mut a_win = [0.0f64; WINDOW];
    let mut d_win = [0.0f64; WINDOW];
    // nonzero[s]: whether d_win[s·IBLOCK .. (s + 1)·IBLOCK] (within the chunk's width) holds a
    // nonzero value (a bitwise OR, which vectorises; the shift drops the sign of −0).
    let mut nonzero = [false; WINDOW.div_ceil(IBLOCK)];
    let mut u0 = (half - 1) / CHUNK * CHUNK;
    loop {
        let cnt = CHUNK.min(half - u0);
        let width = cnt + s0;
        // a_win[i] = a[(u0 − s0 + i) mod half], d_win likewise (mapped).
        if u0 >= s0 {
            a_win[..width].copy_from_slice(&chain[u0 - s0..u0 - s0 + width]);
            for (w, &c) in d_win[..width].iter_mut().zip(&cd[u0 - s0..u0 - s0 + width]) {
                *w = map(c);
            }
        } else {
            for i in 0..width {
                let t = wrap(u0 + i, taps, half);
                a_win[i] = if u0 + i < s0 && t >= tail_start {
                    tail[t - tail_start]
                } else {
                    chain[t]
                };
                d_win[i] = map(cd[t]);
            }
        }
        for (flag, seg) in nonzero.iter_mut().zip(d_win[..width].chunks(IBLOCK)) {
            *flag = seg.iter().fold(0u64, |acc, v| acc | (v.to_bits() << 1)) != 0;
        }
        let mut b0 = 0;
        while b0 < cnt {
            let window_end = (b0 + IBLOCK + s0).min(width);
            let dense = nonzero[b0 / IBLOCK..window_end.div_ceil(IBLOCK)].contains(&true);
            let (e, o) = if dense {
                blocks::inverse_block::<FMA, IBLOCK, true>(rec_lo, rec_hi, &a_win, &d_win, b0 + s0)
            } else {
                blocks::inverse_block::<FMA, IBLOCK, false>(rec_lo, rec_hi, &a_win, &d_win, b0 + s0)
            };
            // Keeps the accumulators in their natural layout: without it LLVM moves the
            // interleave below into the tap loop as shuffles, and the approximation-only
            // blocks run at half speed.
            #[cfg(not(target_arch = "wasm32"))]
            let (e, o) = std::hint::black_box((e, o));
            let m = IBLOCK.min(cnt - b0);
            let u = u0 + b0;
            let (v_first, v_last) = (2 * u, 2 * (u + m) - 1);
            if v_first >= s0 && v_last - s0 < len {
                // The whole block lands in order: interleave E and O into the output.
                let dst = &mut chain[v_first - s0..=v_last - s0];
                for (k, p) in dst.chunks_exact_mut(2).enumerate() {
                    p[0] = e[k];
                    p[1] = o[k];
                }
            } else {
                for k in 0..m {
                    for (v, val) in [(2 * (u + k), e[k]), (2 * (u + k) + 1, o[k])] {
                        let t = wrap(v, taps, ne);
                        if t < len {
                            chain[t] = val;
                        }
                    }
                }
            }
            b0 += IBLOCK;
        }
        if u0 == 0 {
            break;
        }
        u0 -= CHUNK;
    }
}
#[cfg(test)]
mod tests {
    use super::*;
    use crate::wavelet::Wavelet;

    /// The literal formula with a modulo on every tap.
    fn naive_forward(x: &[f64], lo: &[f64], hi: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let (n, f) = (x.len(), lo.len());
        let ne = n + n % 2;
        let xe = |t: usize| x[t.min(n - 1)];
        let mut a = vec![0.0; ne / 2];
        let mut d = vec![0.0; ne / 2];
        for k in 0..ne / 2 {
            for i in 0..f {
                let t = wrap(2 * k + i, f, ne);
                a[k] += lo[i] * xe(t);
                d[k] += hi[i] * xe(t);
            }
        }
        (a, d)
    }

    /// The adjoint of [`naive_forward`] with the extension dropped: `out[t] += lo[i] a[k] +
    /// hi[i] d[k]` at `t = (2k + i − taps/2 + 1) mod ne`, for t < n.
    fn naive_inverse(a: &[f64], d: &[f64], lo: &[f64], hi: &[f64], n: usize) -> Vec<f64> {
        let (h, f) = (a.len(), lo.len());
        let ne = 2 * h;
        let mut out = vec![0.0; ne];
        for k in 0..h {
            for i in 0..f {
                out[wrap(2 * k + i, f, ne)] += lo[i] * a[k] + hi[i] * d[k];
            }
        }
        out.truncate(n);
        out
    }

    /// The forward level: the FMA copy, or the portable one with the polyphase blocks or
    /// (`paired`, as the `simd128` build runs it) the paired blocks.
    fn forward(
        (fma, paired): (bool, bool),
        x: Option<&[f64]>,
        chain: &mut [f64],
        n: usize,
        w: &Wavelet,
    ) -> Vec<f64> {
        let mut d = vec![f64::NAN; n.div_ceil(2)];
        let (lo, hi) = (w.rec_lo(), w.rec_hi());
        match (fma, paired) {
            (true, _) => forward_generic::<true, false>(x, chain, n, lo, hi, as_out(&mut d)),
            (false, false) => forward_generic::<false, false>(x, chain, n, lo, hi, as_out(&mut d)),
            (false, true) => forward_generic::<false, true>(x, chain, n, lo, hi, as_out(&mut d)),
        }
        d
    }

    fn inverse(fma: bool, chain: &mut [f64], n: usize, d: &[f64], w: &Wavelet) {
        let (lo, hi) = (w.rec_lo(), w.rec_hi());
        if fma {
            inverse_generic::<true, _>(chain, d.len(), n, lo, hi, d, |v| v);
        } else {
            inverse_generic::<false, _>(chain, d.len(), n, lo, hi, d, |v| v);
        }
    }

    /// Both copies of each level (portable and FMA; the portable forward also with the
    /// paired blocks of the `simd128` build) agree with the literal formulas, reading
    /// the input from a separate slice or in place, on lengths from 1 to several chunks, and
    /// with detail bands that are mostly zero (the inverse's skipped blocks).
    #[test]
    fn portable_and_fma_copies_agree_with_the_formula() {
        let sizes = (1usize..=41).chain([
            64,
            65,
            100,
            257,
            1023,
            1024,
            1025,
            2 * CHUNK + 37,
            4 * CHUNK + 1,
            // Chunks whose whole window is interior: the paired blocks read the input itself.
            6 * CHUNK + 3,
            8 * CHUNK,
        ]);
        for n in sizes {
            for name in ["haar", "db2", "db10", "coif5", "db20"] {
                let w = Wavelet::new(name).unwrap();
                let (lo, hi) = (w.rec_lo(), w.rec_hi());
                let x: Vec<f64> = (0..n).map(|i| ((i * 37 % 11) as f64 - 5.0) / 3.0).collect();
                let (na, nd) = naive_forward(&x, lo, hi);
                let h = n.div_ceil(2);
                for (fma, paired) in [(false, false), (false, true), (true, false)] {
                    let mut chain = vec![f64::NAN; h];
                    let d = forward((fma, paired), Some(&x), &mut chain, n, &w);
                    let mut in_place = x.clone();
                    let d2 = forward((fma, paired), None, &mut in_place, n, &w);
                    for k in 0..h {
                        let ok = |a: f64, b: f64| (a - b).abs() < 1e-13;
                        assert!(
                            ok(chain[k], na[k]) && ok(d[k], nd[k]),
                            "{name} n={n} fma={fma} paired={paired}"
                        );
                        assert!(chain[k] == in_place[k] && d[k] == d2[k]);
                    }
                    // Perfect reconstruction, and the naive adjoint on sparse details.
                    let mut y = vec![f64::NAN; n];
                    y[..h].copy_from_slice(&chain[..h]);
                    inverse(fma, &mut y, n, &d, &w);
                    for t in 0..n {
                        assert!((y[t] - x[t]).abs() < 1e-12, "{name} n={n} fma={fma}");
                    }
                    let sparse: Vec<f64> = (0..h)
                        .map(|k| if k % 97 == 3 || k + 1 == h { d[k] } else { 0.0 })
                        .collect();
                    let want = naive_inverse(&chain[..h], &sparse, lo, hi, n);
                    let mut y = vec![f64::NAN; n];
                    y[..h].copy_from_slice(&chain[..h]);
                    inverse(fma, &mut y, n, &sparse, &w);
                    for t in 0..n {
                        assert!(
                            (y[t] - want[t]).abs() < 1e-12,
                            "{name} n={n} fma={fma} sparse"
                        );
                    }
                }
            }
        }
    }
}
