//! [`denoise`] of one signal on several threads (not on wasm32, whose standard library has no
//! threads): the segments of [`super::segments`], one per thread of a `std::thread::scope`.
//! The result is `denoise`'s, bit for bit (`tests/threads.rs`).
//!
//! Each thread runs its segment's forward levels and copies its owned coefficients into its
//! own pieces of the whole signal's packed bands; then, for the rules that decide from each
//! band's MAD and Σ d², the threads compute the statistics of the bands
//! [`Layout::stats_bands`] deals them (the other rules decide on the calling thread); last,
//! each reconstructs its segment and copies its owned samples into the output, which on the
//! statistics path is the assembled bands' buffer, free by then (a fresh buffer costs its
//! page faults: without the reuse the two threads were no faster than one on the 2-core
//! machine of the README's table).

use super::segments::{decide, decide_from_stats, Decision, Layout, Segment};
use super::{denoise, BandStats, DenoiseOptions, Denoised};
use crate::error::Result;
use std::thread;

/// The fewest samples a thread takes: a signal of n samples uses at most n / 2^16 threads
/// (the npm package's `denoiseParallel` uses the same bound).
pub const MIN_PER_THREAD: usize = 1 << 16;

/// [`denoise`] on up to `threads` threads (0: [`thread::available_parallelism`]), with the
/// same result.
///
/// It runs [`denoise`] on the calling thread when one thread is asked for or the signal is
/// shorter than 2 × [`MIN_PER_THREAD`] samples, and for what the segments do not cover
/// (see [`super::segments`]: other transforms and modes, detrending, the `wiener` rule,
/// n not a multiple of 2^J, data that need rescaling, a NaN or infinite sample); errors are
/// therefore `denoise`'s own.
///
/// # Errors
/// As [`denoise`].
pub fn denoise_parallel(x: &[f64], o: &DenoiseOptions, threads: usize) -> Result<Denoised> {
    let threads = match threads {
        0 => thread::available_parallelism().map_or(1, |p| p.get()),
        t => t,
    };
    let parts = threads.min(x.len() / MIN_PER_THREAD);
    let Some(layout) = Layout::new(x.len(), o, parts)? else {
        return denoise(x, o);
    };
    let Some((segments, bands)) = forward(&layout, x)? else {
        return denoise(x, o);
    };
    // The stats path leaves the assembled bands free: they become the output buffer.
    let (decision, out) = if Layout::decides_from_stats(o) {
        let stats = band_stats(&layout, &bands);
        (decide_from_stats(&layout, &stats, o)?, bands)
    } else {
        (decide(&layout, bands, o)?, crate::alloc::zeroed(x.len()))
    };
    let Decision {
        model,
        thresholds,
        warnings,
    } = decision;
    let signal = reconstruct(&layout, segments, o, &thresholds, out);
    Ok(Denoised {
        signal,
        model,
        thresholds,
        warnings,
    })
}

/// Step 1 on one thread per part: the segments and the assembled packed bands, or `None`
/// when a segment declines (a bad sample, data that need rescaling).
fn forward(layout: &Layout, x: &[f64]) -> Result<Option<(Vec<Segment>, Vec<f64>)>> {
    let n = layout.packed_len();
    // Zeros from the allocator's fresh pages (no pass), each faulted in by the thread that
    // first writes it.
    let mut bands = crate::alloc::zeroed(n);
    let pieces = band_pieces(layout, &mut bands);
    let segments = thread::scope(|s| {
        let handles: Vec<_> = pieces
            .into_iter()
            .enumerate()
            .map(|(i, mut mine)| {
                s.spawn(move || -> Result<Option<Segment>> {
                    let Some(seg) = Segment::forward(layout, i, layout.segment_of(x, i))? else {
                        return Ok(None);
                    };
                    for ((_, _, v), dst) in seg.own_bands().into_iter().zip(&mut mine) {
                        dst.copy_from_slice(v);
                    }
                    Ok(Some(seg))
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().expect("a segment thread panicked"))
            .collect::<Result<Vec<_>>>()
    })?;
    Ok(segments
        .into_iter()
        .collect::<Option<Vec<_>>>()
        .map(|s| (s, bands)))
}

/// The whole signal's packed bands cut into each part's owned pieces: `[part][band]`, band
/// 0 = cA_J, then the detail scales coarsest first (the order of [`Segment::own_bands`]).
fn band_pieces<'a>(layout: &Layout, bands: &'a mut [f64]) -> Vec<Vec<&'a mut [f64]>> {
    let parts = layout.parts();
    let offsets = layout.packed_offsets();
    let level = offsets.len() - 2;
    let mut pieces: Vec<Vec<&mut [f64]>> = (0..parts).map(|_| Vec::new()).collect();
    let mut rest = bands;
    for b in 0..=level {
        let j = if b == 0 { level } else { level + 1 - b };
        let (mut band, tail) = rest.split_at_mut(offsets[b + 1] - offsets[b]);
        rest = tail;
        for (i, piece) in pieces.iter_mut().enumerate() {
            let owned = layout.owned(i);
            let (mine, later) = band.split_at_mut((owned.end - owned.start) >> j);
            piece.push(mine);
            band = later;
        }
    }
    pieces
}

/// Step 2's statistics, each part's dealt bands on its own thread; `[m − 1]` for scale m.
fn band_stats(layout: &Layout, bands: &[f64]) -> Vec<BandStats> {
    let offsets = layout.packed_offsets();
    let band = |m: usize| &bands[offsets[m]..offsets[m + 1]];
    let dealt: Vec<(usize, BandStats)> = thread::scope(|s| {
        let handles: Vec<_> = (0..layout.parts())
            .map(|i| {
                s.spawn(move || {
                    let mine = layout.stats_bands(i);
                    let longest = mine.iter().map(|&m| band(m).len()).max().unwrap_or(0);
                    let mut work = vec![0.0; longest];
                    mine.into_iter()
                        .map(|m| (m, BandStats::of(band(m), &mut work)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().expect("a statistics thread panicked"))
            .collect()
    });
    let mut stats = dealt;
    stats.sort_by_key(|&(m, _)| m);
    stats.into_iter().map(|(_, s)| s).collect()
}

/// Step 3 on one thread per part: each segment's owned samples into `out` (n values, each
/// overwritten).
fn reconstruct(
    layout: &Layout,
    segments: Vec<Segment>,
    o: &DenoiseOptions,
    thresholds: &[f64],
    mut out: Vec<f64>,
) -> Vec<f64> {
    thread::scope(|s| {
        let mut rest = out.as_mut_slice();
        for seg in segments {
            let (mine, later) = rest.split_at_mut(layout.owned(seg.part()).len());
            rest = later;
            s.spawn(move || {
                let (y, r) = seg.reconstruct(o, thresholds);
                mine.copy_from_slice(&y[r]);
            });
        }
    });
    out
}
