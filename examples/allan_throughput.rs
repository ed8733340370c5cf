//! Native throughput of the overlapping Allan deviation, for the side-by-side figures of
//! `benches/allan-bench.mjs`: prints one JSON line per size with the best of `repeat`
//! wall-clock runs of `overlapping_adev(x, 100 Hz, Octave)` (`seconds`), timed as the Node
//! bench times the package, the same for `Decade` (`decade_seconds`), and the noise-term fit
//! on the octave curve (`terms_seconds`).
//!
//! `cargo run --release --example allan_throughput -- 1048576 7200000`

use gyrowave::allan::{noise_terms, overlapping_adev, RateUnit, TauSet};
use gyrowave::synth::{synthesize, SynthParams};
use std::time::Instant;

fn main() {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .filter_map(|a| a.parse().ok())
        .collect();
    let sizes = if sizes.is_empty() {
        vec![1 << 20, 7_200_000]
    } else {
        sizes
    };
    for n in sizes {
        let p = SynthParams {
            length: n,
            gamma: 0.0,
            q: 0.0,
            sigma_w2: 1.0,
            bias: 0.0,
            seed: 1,
        };
        let x = synthesize(&p).expect("valid parameters");
        let repeat = if n <= 2_000_000 { 7 } else { 3 };
        let mut best = f64::INFINITY;
        let mut taus = 0;
        let mut last = None;
        for _ in 0..repeat {
            let t0 = Instant::now();
            let a = overlapping_adev(&x, 100.0, &TauSet::Octave).expect("valid signal");
            best = best.min(t0.elapsed().as_secs_f64());
            taus = a.len();
            last = Some(std::hint::black_box(a));
        }
        let a = last.expect("at least one run");
        let mut decade = f64::INFINITY;
        for _ in 0..repeat {
            let t0 = Instant::now();
            let d = overlapping_adev(&x, 100.0, &TauSet::Decade).expect("valid signal");
            decade = decade.min(t0.elapsed().as_secs_f64());
            std::hint::black_box(d);
        }
        let t0 = Instant::now();
        let r = noise_terms(&a, RateUnit::DegPerS).expect("valid curve");
        let terms = t0.elapsed().as_secs_f64();
        std::hint::black_box(r);
        println!(
            "{{\"n\":{n},\"seconds\":{best},\"decade_seconds\":{decade},\"repeat\":{repeat},\"taus\":{taus},\"terms_seconds\":{terms}}}"
        );
    }
}
