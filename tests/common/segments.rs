//! Helpers of the tests that compare denoising in segments (`tests/segments.rs`,
//! `tests/threads.rs`) with the whole-signal pipeline.

use gyrowave::synth::{synthesize, SynthParams};

/// A seeded 1/f + white test signal with a bias (γ = 1, q = 1, σ_w² = 4, bias 0.3).
pub fn signal(n: usize, seed: u64) -> Vec<f64> {
    let p = SynthParams {
        length: n,
        gamma: 1.0,
        q: 1.0,
        sigma_w2: 4.0,
        bias: 0.3,
        seed,
    };
    synthesize(&p).unwrap()
}

/// Asserts `got == want` value for value. `==`, not the bits: an inverse block that runs the
/// detail taps adds exact zeros, which may turn a −0 into +0.
pub fn assert_same(got: &[f64], want: &[f64], what: &str) {
    assert_eq!(got.len(), want.len(), "{what}");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(g == w, "{what}: sample {i}: {g} against {w}");
    }
}
