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
//! in gather form over the output phases. On x86-64 a copy compiled for AVX2 + FMA is chosen
//! at run time when the processor has them; elsewhere (and in WebAssembly, where `simd128`
//! gives f64x2) the portable copy runs.
//!
//! # Two steps per level, for in-place transforms
//! Each level is split into a *fill* (the level's input is copied into the scratch buffer)
//! and a *compute* (the scratch buffer → the outputs). Once the fill is done the input is no
//! longer read, so the outputs may overwrite it: that is how [`super::Dwt`]'s packed
//! transforms run in place with one level's worth of scratch.

/// Outputs per register block: two accumulator blocks (a and d, or e and o). 16 values are
/// 4 + 4 AVX2 registers natively. In WebAssembly (f64x2) longer blocks measured faster in
/// Node, whatever the spills: 8 → 16 → 32 outputs gave 38 → 30.5 → 27.5 ms for a 2^20
/// denoise (64: no better).
#[cfg(not(target_arch = "wasm32"))]
const BLOCK: usize = 16;
#[cfg(target_arch = "wasm32")]
const BLOCK: usize = 32;

/// The largest filter the kernels take (db20 and sym20 have 40 taps).
pub(crate) const MAX_TAPS: usize = 64;

/// Length of the wrapped buffer a level of input length `len` needs with `taps` filter taps
/// (the two polyphase halves, each padded to whole blocks).
pub(crate) fn wrapped_len(len: usize, taps: usize) -> usize {
    2 * phase_len(len.div_ceil(2), taps)
}

/// Length of one polyphase half for `half` outputs: room for whole blocks of the forward
/// windows (`half + taps/2 − 1` values) and of the inverse's padded coefficients
/// (`half + 2 (taps/2 − 1)` values).
fn phase_len(half: usize, taps: usize) -> usize {
    (half + taps / 2).div_ceil(BLOCK) * BLOCK + taps / 2
}

/// Wrapped index `(u + s) mod ne` with `s = 1 − taps/2`, without a division in the common
/// case (the loops run more than once only when the filter is longer than the signal).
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

#[inline(always)]
fn madd<const FMA: bool>(a: f64, b: f64, c: f64) -> f64 {
    if FMA {
        a.mul_add(b, c)
    } else {
        a * b + c
    }
}

/// Whether the AVX2 + FMA copies of the compute steps run on this processor.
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

/// The forward fill: the polyphase halves `E[u] = P[2u]`, `O[u] = P[2u + 1]` of `x` (length
/// L ≥ 1) into `wrapped` (at least `wrapped_len(L, taps)` values), zero-padded to whole blocks.
pub(crate) fn fill_forward(x: &[f64], taps: usize, wrapped: &mut [f64]) {
    let len = x.len();
    let ne = len + (len & 1);
    let half = ne / 2;
    let plen = phase_len(half, taps);
    let (even, odd) = wrapped[..2 * plen].split_at_mut(plen);
    let used = half + taps / 2 - 1;
    let s0 = taps / 2 - 1;
    // Interior: 2u − s0 ≥ 0 and 2u + 1 − s0 ≤ L − 1, where P[v] = x[v − s0] directly.
    let lo = s0.div_ceil(2).min(used);
    let hi = if len + s0 >= 2 {
        ((len + s0 - 2) / 2 + 1).clamp(lo, used)
    } else {
        lo
    };
    let edge = |u: usize| {
        (
            x[wrap(2 * u, taps, ne).min(len - 1)],
            x[wrap(2 * u + 1, taps, ne).min(len - 1)],
        )
    };
    for u in (0..lo).chain(hi..used) {
        (even[u], odd[u]) = edge(u);
    }
    if hi > lo {
        let src = &x[2 * lo - s0..2 * hi - s0];
        for ((e, o), p) in even[lo..hi]
            .iter_mut()
            .zip(odd[lo..hi].iter_mut())
            .zip(src.chunks_exact(2))
        {
            *e = p[0];
            *o = p[1];
        }
    }
    even[used..].fill(0.0);
    odd[used..].fill(0.0);
}

/// The forward compute: `wrapped` (filled by [`fill_forward`] for an input of length `len`)
/// → `ca`, `cd` (each of length ceil(len/2)).
pub(crate) fn forward_from(
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    wrapped: &[f64],
    ca: &mut [f64],
    cd: &mut [f64],
) {
    #[cfg(target_arch = "x86_64")]
    if has_fma() {
        // SAFETY: the processor has AVX2 and FMA (checked just above).
        unsafe { forward_avx2(len, rec_lo, rec_hi, wrapped, ca, cd) };
        return;
    }
    let _ = has_fma;
    forward_generic::<false>(len, rec_lo, rec_hi, wrapped, ca, cd);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn forward_avx2(
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    wrapped: &[f64],
    ca: &mut [f64],
    cd: &mut [f64],
) {
    forward_generic::<true>(len, rec_lo, rec_hi, wrapped, ca, cd);
}

#[inline(always)]
fn forward_generic<const FMA: bool>(
    len: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    wrapped: &[f64],
    ca: &mut [f64],
    cd: &mut [f64],
) {
    let taps = rec_lo.len();
    let half = len.div_ceil(2);
    let plen = phase_len(half, taps);
    let (even, odd) = wrapped[..2 * plen].split_at(plen);
    let pairs = taps / 2;
    let mut k0 = 0;
    while k0 < half {
        let mut a = [0.0f64; BLOCK];
        let mut d = [0.0f64; BLOCK];
        for l in 0..pairs {
            let (h0, h1) = (rec_lo[2 * l], rec_lo[2 * l + 1]);
            let (g0, g1) = (rec_hi[2 * l], rec_hi[2 * l + 1]);
            let e = &even[k0 + l..k0 + l + BLOCK];
            let o = &odd[k0 + l..k0 + l + BLOCK];
            for k in 0..BLOCK {
                a[k] = madd::<FMA>(h1, o[k], madd::<FMA>(h0, e[k], a[k]));
                d[k] = madd::<FMA>(g1, o[k], madd::<FMA>(g0, e[k], d[k]));
            }
        }
        let m = BLOCK.min(half - k0);
        ca[k0..k0 + m].copy_from_slice(&a[..m]);
        cd[k0..k0 + m].copy_from_slice(&d[..m]);
        k0 += BLOCK;
    }
}

/// Lengths of the inverse's padded coefficient arrays, and the number of output pairs:
/// `(pad_len, used)`.
fn inverse_sizes(half: usize, taps: usize) -> (usize, usize) {
    let pairs = taps / 2;
    let used = half + pairs - 1;
    let blocks = used.div_ceil(BLOCK) * BLOCK;
    (blocks + pairs - 1, used)
}

/// The inverse fill: `ca`, `cd` (each of length h) copied into `wrapped` (at least
/// `wrapped_len(2h, taps)` values) with `taps/2 − 1` leading zeros and trailing zeros up to
/// whole blocks, so that the compute step needs no bounds logic.
pub(crate) fn fill_inverse(ca: &[f64], cd: &[f64], taps: usize, wrapped: &mut [f64]) {
    fill_inverse_mapped(ca, cd, taps, wrapped, |w| w);
}

/// [`fill_inverse`] with `map` applied to each detail coefficient on its way into the scratch
/// (a threshold, so that thresholding costs no pass of its own).
#[inline]
pub(crate) fn fill_inverse_mapped<F: Fn(f64) -> f64>(
    ca: &[f64],
    cd: &[f64],
    taps: usize,
    wrapped: &mut [f64],
    map: F,
) {
    let half = ca.len();
    let (pad_len, _) = inverse_sizes(half, taps);
    debug_assert!(phase_len(half, taps) >= pad_len);
    let (a_pad, rest) = wrapped.split_at_mut(pad_len);
    let d_pad = &mut rest[..pad_len];
    let lead = taps / 2 - 1;
    for pad in [&mut *a_pad, &mut *d_pad] {
        pad[..lead].fill(0.0);
        pad[lead + half..].fill(0.0);
    }
    a_pad[lead..lead + half].copy_from_slice(ca);
    for (p, &c) in d_pad[lead..lead + half].iter_mut().zip(cd) {
        *p = map(c);
    }
}

/// The inverse compute: `wrapped` (filled by [`fill_inverse`] for bands of length `half`)
/// → `out` (length 2·half or 2·half − 1).
pub(crate) fn inverse_from(
    half: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    wrapped: &[f64],
    out: &mut [f64],
) {
    #[cfg(target_arch = "x86_64")]
    if has_fma() {
        // SAFETY: the processor has AVX2 and FMA (checked just above).
        unsafe { inverse_avx2(half, rec_lo, rec_hi, wrapped, out) };
        return;
    }
    inverse_generic::<false>(half, rec_lo, rec_hi, wrapped, out);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn inverse_avx2(
    half: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    wrapped: &[f64],
    out: &mut [f64],
) {
    inverse_generic::<true>(half, rec_lo, rec_hi, wrapped, out);
}

#[inline(always)]
fn inverse_generic<const FMA: bool>(
    half: usize,
    rec_lo: &[f64],
    rec_hi: &[f64],
    wrapped: &[f64],
    out: &mut [f64],
) {
    let ne = 2 * half;
    let taps = rec_lo.len();
    assert!(taps <= MAX_TAPS, "filters have at most {MAX_TAPS} taps");
    let pairs = taps / 2;
    // The adjoint: P̄[2k + i] += rec_lo[i] a[k] + rec_hi[i] d[k]. In polyphase gather form,
    // with E/O the even/odd positions of P̄ (u = 0 .. half + pairs − 2):
    //   E[u] = Σ_l rec_lo[2l] a[u − l] + rec_hi[2l] d[u − l]
    //   O[u] = Σ_l rec_lo[2l + 1] a[u − l] + rec_hi[2l + 1] d[u − l]
    // with a, d zero outside 0 .. half: a_pad[t] = a[t − (pairs − 1)] (see fill_inverse).
    let (pad_len, used) = inverse_sizes(half, taps);
    let (a_pad, rest) = wrapped.split_at(pad_len);
    let d_pad = &rest[..pad_len];
    let lead = pairs - 1;
    let len = out.len();
    debug_assert!(len == ne || len + 1 == ne);
    // P̄[v] lands on xe[(v − s0) mod Ne], s0 = pairs − 1. The Ne positions v in
    // [s0, Ne + s0) map one to one onto 0 .. Ne and are stored directly; the 2·s0 others wrap
    // around and are added afterwards (from `stash`). The repeated last sample of an
    // odd-length signal (t = len) is dropped.
    let s0 = lead;
    let mut stash = [0.0f64; MAX_TAPS];
    let mut u0 = 0;
    while u0 < used {
        let mut e = [0.0f64; BLOCK];
        let mut o = [0.0f64; BLOCK];
        for l in 0..pairs {
            // a[u − l] = a_pad[u − l + lead]
            let start = u0 + lead - l;
            let av = &a_pad[start..start + BLOCK];
            let dv = &d_pad[start..start + BLOCK];
            let (h0, h1) = (rec_lo[2 * l], rec_lo[2 * l + 1]);
            let (g0, g1) = (rec_hi[2 * l], rec_hi[2 * l + 1]);
            for k in 0..BLOCK {
                e[k] = madd::<FMA>(g0, dv[k], madd::<FMA>(h0, av[k], e[k]));
                o[k] = madd::<FMA>(g1, dv[k], madd::<FMA>(h1, av[k], o[k]));
            }
        }
        let m = BLOCK.min(used - u0);
        let (v_first, v_last) = (2 * u0, 2 * (u0 + m) - 1);
        if v_first >= s0 && v_last < ne + s0 && v_last - s0 < len {
            // The whole block is interior: interleave E and O into the output.
            let dst = &mut out[v_first - s0..=v_last - s0];
            for (k, p) in dst.chunks_exact_mut(2).enumerate() {
                p[0] = e[k];
                p[1] = o[k];
            }
        } else {
            for k in 0..m {
                for (v, val) in [(2 * (u0 + k), e[k]), (2 * (u0 + k) + 1, o[k])] {
                    if v < s0 {
                        stash[v] = val;
                    } else if v >= ne + s0 {
                        stash[s0 + v - (ne + s0)] = val;
                    } else if v - s0 < len {
                        out[v - s0] = val;
                    }
                }
            }
        }
        u0 += BLOCK;
    }
    for (i, &val) in stash[..2 * s0].iter().enumerate() {
        let v = if i < s0 { i } else { ne + i };
        let t = wrap(v, taps, ne);
        if t < len {
            out[t] += val;
        }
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

    /// Both copies of each kernel (portable and FMA) agree with the formula and each other,
    /// whichever the processor would pick.
    #[test]
    fn portable_and_fma_copies_agree_with_the_formula() {
        for name in ["haar", "db2", "db10", "coif5", "db20"] {
            let w = Wavelet::new(name).unwrap();
            let (lo, hi) = (w.rec_lo(), w.rec_hi());
            for n in [
                1usize, 2, 3, 4, 5, 7, 9, 16, 17, 19, 20, 21, 33, 38, 39, 40, 41, 100, 257,
            ] {
                let x: Vec<f64> = (0..n).map(|i| ((i * 37 % 11) as f64 - 5.0) / 3.0).collect();
                let (na, nd) = naive_forward(&x, lo, hi);
                let h = n.div_ceil(2);
                let mut scratch = vec![f64::NAN; wrapped_len(n, lo.len())];
                for fma in [false, true] {
                    let (mut a, mut d) = (vec![0.0; h], vec![0.0; h]);
                    fill_forward(&x, lo.len(), &mut scratch);
                    if fma {
                        forward_generic::<true>(n, lo, hi, &scratch, &mut a, &mut d);
                    } else {
                        forward_generic::<false>(n, lo, hi, &scratch, &mut a, &mut d);
                    }
                    for k in 0..h {
                        assert!((a[k] - na[k]).abs() < 1e-13 && (d[k] - nd[k]).abs() < 1e-13);
                    }
                    let mut y = vec![f64::NAN; n];
                    let mut s2 = vec![f64::NAN; wrapped_len(2 * h, lo.len())];
                    fill_inverse(&a, &d, lo.len(), &mut s2);
                    if fma {
                        inverse_generic::<true>(h, lo, hi, &s2, &mut y);
                    } else {
                        inverse_generic::<false>(h, lo, hi, &s2, &mut y);
                    }
                    for t in 0..n {
                        assert!((y[t] - x[t]).abs() < 1e-12, "{name} n={n} fma={fma}");
                    }
                }
            }
        }
    }
}
