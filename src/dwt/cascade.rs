//! All J forward levels in one pass over the signal ("cascaded"), for long signals.
//!
//! Level by level, each level reads its whole input from memory and writes its approximation
//! back: at 7.2M samples the bands are far larger than the caches, so levels 2..J read and
//! write about as much memory again as level 1. Here the levels take turns instead: level 1
//! computes one chunk, and every coarser level computes as many whole chunks as the outputs
//! of the level below now allow. A level's input is then read shortly after it was written,
//! from the cache.
//!
//! Each output is computed by the same block kernel on the same window values as in
//! [`forward_level`](super::kernel::forward_level), so the bands are the same bits; only the
//! order in which the outputs are computed differs.
//!
//! # What waits for the end
//! The periodized level reads its input wrapped around, and a coarser level's input is only
//! complete when the finer level has finished. So each level streams the outputs that read
//! neither wrapped positions nor its input's not yet computed first values, and two small
//! groups wait until every level has streamed ("the post-pass", level 1 first):
//! - the front, outputs k < d_j, with d_0 = 0 and d_j = ceil((d_(j−1) + s0) / 2), s0 =
//!   taps/2 − 1 (5, 7, 8, 9, 9 for db10): they read the input's last samples wrapped around
//!   and its first d_(j−1) values, which are the finer level's own front;
//! - the back, from where the streaming stopped to the end: they read the input's first
//!   samples wrapped around and, for j > 1, the finer level's back.
//!
//! # Where the values live
//! As level by level, cA_j overwrites the front of the chain and cD_j goes to its band: at
//! any moment position k holds the approximation of the coarsest level that has reached k,
//! and each level reads its input at positions above its own outputs. A level's first
//! [`HEAD`] input values are overwritten by its own outputs but read again by its back and
//! front, so they are saved: the streamed ones just before the level's first chunk, the
//! finer level's front after that level's post-pass.

use super::kernel::{forward_range, has_fma, CHUNK, MAX_TAPS};
use std::mem::MaybeUninit;

/// Input values saved per level: every position the front reads unwrapped (below
/// 2·d_j + taps/2 < 2·MAX_TAPS) and every position the back reads wrapped around.
const HEAD: usize = 2 * MAX_TAPS;

/// Whether [`forward_cascade`] takes these level lengths (`lengths[j]` = the approximation
/// length after j levels, `lengths[0]` = n): every level must stream at least two whole
/// chunks, so that the saved heads and the streamed ranges are as the module docs say.
pub(crate) fn fits(lengths: &[usize]) -> bool {
    lengths.len() >= 2 && lengths[lengths.len() - 1] >= 4 * CHUNK
}

/// The number of outputs a level can stream when its input is known up to (not including)
/// position `avail`: output k reads positions 2k − s0 ..= 2k + taps/2.
fn stream_end(avail: usize, pairs: usize) -> usize {
    (avail + 1).saturating_sub(pairs) / 2
}

/// The forward levels of [`super::Dwt::forward_packed`], cascaded: the signal is `x` when
/// given, else `chain[..n]`; `chain` ends holding cA_J at its front and `cds[j − 1]` cD_j.
/// `lengths` as in [`fits`], which must hold.
pub(crate) fn forward_cascade(
    x: Option<&[f64]>,
    chain: &mut [f64],
    lengths: &[usize],
    rec_lo: &[f64],
    rec_hi: &[f64],
    cds: &mut [&mut [MaybeUninit<f64>]],
) {
    #[cfg(target_arch = "x86_64")]
    if has_fma() {
        // SAFETY: the processor has AVX2 and FMA (checked just above).
        unsafe { cascade_avx2(x, chain, lengths, rec_lo, rec_hi, cds) };
        return;
    }
    let _ = has_fma;
    cascade_generic::<false>(x, chain, lengths, rec_lo, rec_hi, cds);
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn cascade_avx2(
    x: Option<&[f64]>,
    chain: &mut [f64],
    lengths: &[usize],
    rec_lo: &[f64],
    rec_hi: &[f64],
    cds: &mut [&mut [MaybeUninit<f64>]],
) {
    cascade_generic::<true>(x, chain, lengths, rec_lo, rec_hi, cds);
}

/// One level's progress.
struct Level {
    /// Input length.
    len: usize,
    /// Outputs (ceil(len / 2)).
    half: usize,
    /// The front: outputs below it wait for the post-pass.
    front: usize,
    /// The next output to stream.
    next: usize,
    /// The input's first [`HEAD`] values (see the module docs).
    head: [f64; HEAD],
    started: bool,
}

#[inline(always)]
fn cascade_generic<const FMA: bool>(
    x: Option<&[f64]>,
    chain: &mut [f64],
    lengths: &[usize],
    rec_lo: &[f64],
    rec_hi: &[f64],
    cds: &mut [&mut [MaybeUninit<f64>]],
) {
    assert!(fits(lengths) && cds.len() + 1 == lengths.len());
    let pairs = rec_lo.len() / 2;
    let s0 = pairs - 1;
    let mut front = 0;
    let mut levels: Vec<Level> = lengths
        .windows(2)
        .map(|w| {
            front = (front + s0).div_ceil(2);
            Level {
                len: w[0],
                half: w[1],
                front,
                next: front,
                head: [0.0; HEAD],
                started: false,
            }
        })
        .collect();
    let depth = levels.len();
    // Streams outputs [next, next + cnt) of level j (0-based), saving its head first.
    let mut stream = |levels: &mut [Level], j: usize, cnt: usize, chain: &mut [f64]| {
        let src = if j == 0 { x } else { None };
        // The input's values from the finer level's front up: the finer level has streamed
        // well past HEAD (a whole chunk of this level needs 2·CHUNK inputs).
        let from = if j == 0 { 0 } else { levels[j - 1].front };
        debug_assert!(j == 0 || levels[j - 1].next >= HEAD);
        let lv = &mut levels[j];
        if !lv.started {
            let input = src.unwrap_or(&*chain);
            lv.head[from..].copy_from_slice(&input[from..HEAD]);
            lv.started = true;
        }
        let range = lv.next..lv.next + cnt;
        let cd = &mut *cds[j];
        forward_range::<FMA>(src, chain, lv.len, rec_lo, rec_hi, cd, &lv.head, range);
        lv.next += cnt;
    };
    let top = stream_end(levels[0].len, pairs).min(levels[0].half);
    while levels[0].next < top {
        let cnt = CHUNK.min(top - levels[0].next);
        stream(&mut levels, 0, cnt, chain);
        for j in 1..depth {
            let end = stream_end(levels[j - 1].next, pairs).min(levels[j].half);
            while end >= levels[j].next + CHUNK {
                stream(&mut levels, j, CHUNK, chain);
            }
        }
    }
    for j in 1..depth {
        let end = stream_end(levels[j - 1].next, pairs).min(levels[j].half);
        while levels[j].next < end {
            let cnt = CHUNK.min(end - levels[j].next);
            stream(&mut levels, j, cnt, chain);
        }
    }
    // The post-pass, level 1 first: each level's input is complete once the finer level's
    // back and front are in.
    for j in 0..depth {
        let src = if j == 0 { x } else { None };
        let (lv, coarser) = levels[j..].split_first_mut().expect("level j exists");
        let (len, half, front) = (lv.len, lv.half, lv.front);
        let back = lv.next..half;
        let cd = &mut *cds[j];
        forward_range::<FMA>(src, chain, len, rec_lo, rec_hi, cd, &lv.head, back);
        forward_range::<FMA>(src, chain, len, rec_lo, rec_hi, cd, &lv.head, 0..front);
        if let Some(next) = coarser.first_mut() {
            next.head[..front].copy_from_slice(&chain[..front]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dwt::kernel::{as_out, forward_level};
    use crate::dwt::Dwt;
    use crate::wavelet::Wavelet;

    /// The bands level by level: (chain's cA_J, cD_1 .. cD_J).
    fn level_by_level(x: &[f64], dwt: &Dwt, w: &Wavelet) -> (Vec<f64>, Vec<Vec<f64>>) {
        let lengths = dwt_lengths(dwt);
        let mut chain = vec![f64::NAN; x.len()];
        let mut cds = Vec::new();
        for j in 1..lengths.len() {
            let mut cd = vec![f64::NAN; lengths[j]];
            let src = (j == 1).then_some(x);
            forward_level(
                src,
                &mut chain,
                lengths[j - 1],
                w.rec_lo(),
                w.rec_hi(),
                as_out(&mut cd),
            );
            cds.push(cd);
        }
        chain.truncate(lengths[lengths.len() - 1]);
        (chain, cds)
    }

    fn dwt_lengths(dwt: &Dwt) -> Vec<usize> {
        dwt.lengths.clone()
    }

    /// The cascade computes the same bits as the levels one by one, with the signal in a
    /// separate slice or in the chain, on even and odd lengths (odd inputs at several
    /// levels), for short and long filters, and at the smallest lengths it takes.
    #[test]
    fn cascade_equals_level_by_level_bit_for_bit() {
        let mut checked = 0;
        for (name, level) in [
            ("db10", 5),
            ("haar", 3),
            ("db20", 4),
            ("sym8", 1),
            ("db10", 7),
        ] {
            let w = Wavelet::new(name).unwrap();
            let smallest = (4 * CHUNK - 1) << level;
            for n in [
                smallest - 2_usize.pow(level as u32) + 1,
                smallest,
                smallest + 1,
                smallest + 333,
                3 * smallest + 12_345,
            ] {
                let dwt = Dwt::new(&w, n, level).unwrap();
                let lengths = dwt_lengths(&dwt);
                if !fits(&lengths) {
                    continue;
                }
                let x: Vec<f64> = (0..n)
                    .map(|i| (i as f64 * 0.013).sin() + ((i * 7919) % 1009) as f64 / 1009.0)
                    .collect();
                let (want_a, want_d) = level_by_level(&x, &dwt, &w);
                for in_place in [false, true] {
                    let mut chain = if in_place {
                        x.clone()
                    } else {
                        vec![f64::NAN; n]
                    };
                    let mut cds: Vec<Vec<f64>> =
                        lengths[1..].iter().map(|&h| vec![f64::NAN; h]).collect();
                    let mut outs: Vec<&mut [MaybeUninit<f64>]> =
                        cds.iter_mut().map(|c| as_out(c)).collect();
                    let src = (!in_place).then_some(&x[..]);
                    forward_cascade(src, &mut chain, &lengths, w.rec_lo(), w.rec_hi(), &mut outs);
                    let bits = |v: &[f64]| v.iter().map(|f| f.to_bits()).collect::<Vec<_>>();
                    let top = lengths[level];
                    assert_eq!(
                        bits(&chain[..top]),
                        bits(&want_a),
                        "{name} J={level} n={n} in place {in_place}: cA"
                    );
                    for j in 0..level {
                        assert_eq!(
                            bits(&cds[j]),
                            bits(&want_d[j]),
                            "{name} J={level} n={n} in place {in_place}: cD_{}",
                            j + 1
                        );
                    }
                    checked += 1;
                }
            }
        }
        assert!(checked >= 30, "only {checked} cases took the cascade");
    }
}
