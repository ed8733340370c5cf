//! Lane-wise loops that vectorise: a reduction written as `f(lane, value)` on `LANES`
//! independent accumulators (each lane its own array element) needs no reassociation, so
//! the compiler keeps the lanes in vector registers.

/// Calls `f(i % LANES, x[i])` for every i, in order, in whole chunks of `LANES` first.
#[inline(always)]
pub(crate) fn for_each_lane<const LANES: usize>(x: &[f64], mut f: impl FnMut(usize, f64)) {
    let chunks = x.chunks_exact(LANES);
    let tail = chunks.remainder();
    for c in chunks {
        for (i, &v) in c.iter().enumerate() {
            f(i, v);
        }
    }
    for (i, &v) in tail.iter().enumerate() {
        f(i, v);
    }
}
